"""``trajadv export``: a run's ``log.npz`` as a MATLAB ``.mat`` file or one CSV.

A run folder is what a run writes (docs/design.md): ``log.npz``,
``summary.json`` and ``scenario.yaml``; ``trajadv run``, ``reproduce`` and
``compare`` write one per run, ``trajadv sweep --keep-logs`` one per case.
Both formats keep the log's field names, units and values; nothing is
resampled or converted.

- ``.mat`` (MATLAB 5, scipy's ``savemat``): one variable per log field,
  time down the rows (a field of one value per sample is a column), the
  boolean fields as logical; and ``scenario`` (the YAML) and ``summary``
  (the JSON, for ``jsondecode``) as char arrays.
- ``.csv``: a header row, then one row per sample. A field of one value per
  sample is one column of its name; a field of n is n columns
  ``<field>_<component>`` (``COMPONENTS``; by index from 0, the plant's
  order, for the joints' ``q``, ``v``, ``tau`` and ``tau_saturated``).
  A field of m x n per sample is m x n columns ``<field>_<row>_<component>``;
  docs/design.md's table lists every column.
  Booleans are 1 and 0; a lost reading is ``NaN``; each number is written
  with as many digits as read back to the same double.

A stand-up's log (``model.robot: icub``) has the same time axis ``t`` and
every run's fields (its task is the CoM: ``x`` and ``x_d`` are the CoM and
its reference; ``wrench_applied`` and ``wrench_measured`` are 6 per hand,
left then right, ``_0_fx`` ... ``_1_tz``), and its own, exported the same
way: ``com`` and ``com_d`` (``_x``, ``_y``, ``_z``: the CoM and its
reference, m), ``seat_force`` (``_fx``, ``_fy``, ``_fz``, N: on both thighs),
``foot_force`` (``_l_fx`` ... ``_r_fz``, N: each foot's, left then right),
``foot_cop`` (``_l_x``, ``_l_y``, ``_r_x``, ``_r_y``, m: each foot's centre
of pressure in its sole frame, NaN without contact), ``contact_wrenches``
(``_l_sole_tx`` ... ``_r_thigh_fz``: the controller's wrench, moment then
force, N m and N, world axes, at each contact frame: the soles, then the
thighs), ``tau`` (``_0`` ... ``_22``, N m, in the actuators' order: torso,
left arm, right arm, left leg, right leg), ``q`` (``_0`` ... : the plant's
positions, the base's quaternion ``w x y z`` and position, then the joints
in the plant's order) and ``human_power`` (W). In the ``.mat`` file
``foot_force`` and ``foot_cop`` keep their N x 2 x 3 and N x 2 x 2 shapes.
"""

from __future__ import annotations

import csv
import io
import json
import math
import zipfile
from pathlib import Path

import numpy as np

from ..common.errors import InputError
from ..common.output import check_output_file, write_bytes_whole, write_text_whole

FORMATS = ("mat", "csv")
RUN_FILES = ("log.npz", "summary.json", "scenario.yaml")

_WRENCH = ("fx", "fy", "fz", "tx", "ty", "tz")
_TWIST = ("vx", "vy", "vz", "wx", "wy", "wz")
_POSITION = ("x", "y", "z")
# The log's named components; the 6-vectors are in the paper's order
# [linear; angular]. The correction is the classifier's task acceleration;
# the deformation is the displacement, its rate and its acceleration.
COMPONENTS = {
    "x": _POSITION, "x_d": _POSITION, "x_path": _POSITION,
    "xdot": _TWIST, "xdot_d": _TWIST,
    "wrench_applied": _WRENCH, "wrench_measured": _WRENCH,
    "correction": ("ax", "ay", "az", "alphax", "alphay", "alphaz"),
    "deformation": (*_POSITION, "vx", "vy", "vz", "ax", "ay", "az"),
    # A stand-up's (model.robot: icub); a 2-level tuple is rows x components.
    "com": ("x", "y", "z"), "com_d": ("x", "y", "z"),
    "seat_force": _WRENCH[:3],
    "foot_force": (("l", "r"), _WRENCH[:3]),
    "foot_cop": (("l", "r"), ("x", "y")),
    "contact_wrenches": tuple(f"{c}_{p}" for c in ("l_sole", "r_sole", "l_thigh", "r_thigh")
                              for p in ("tx", "ty", "tz", "fx", "fy", "fz")),
}


def export_run(run_dir: str | Path, fmt: str, out: str | Path | None = None) -> Path:
    """Writes the run's log as ``fmt`` (``mat`` or ``csv``) to ``out``; returns it.

    ``out`` defaults to ``run_dir/log.mat`` or ``run_dir/log.csv``. Raises
    InputError, one line naming the folder or file, for a folder that is not
    a run, and before writing anything.
    """
    if fmt not in FORMATS:
        raise InputError(f"--format {fmt}: must be one of {', '.join(FORMATS)}")
    run_dir = Path(run_dir)
    arrays = read_log(run_dir)
    out = Path(out) if out is not None else run_dir / f"log.{fmt}"
    check_output_file(out)
    scenario = (run_dir / "scenario.yaml").read_text()
    summary = (run_dir / "summary.json").read_text()
    if fmt == "mat":
        write_bytes_whole(out, mat_bytes(arrays, scenario=scenario, summary=summary))
    else:
        write_text_whole(out, csv_text(arrays))
    return out


def read_log(run_dir: Path) -> dict[str, np.ndarray]:
    """The arrays of ``run_dir/log.npz``, checked to be a run's log."""
    if not run_dir.is_dir():
        raise InputError(f"{run_dir}: not a run folder (no such folder)")
    missing = [name for name in RUN_FILES if not (run_dir / name).is_file()]
    if missing:
        raise InputError(f"{run_dir}: not a run folder: no {', '.join(missing)}"
                         f"{_why_no_log(run_dir) if 'log.npz' in missing else ''}")
    try:
        with np.load(run_dir / "log.npz") as data:
            arrays = {name: data[name] for name in data.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
        raise InputError(f"{run_dir / 'log.npz'}: not a NumPy archive "
                         f"({str(e).splitlines()[0] if str(e) else type(e).__name__})"
                         ) from None
    axis = "t"
    if axis not in arrays or arrays[axis].ndim != 1:
        raise InputError(f"{run_dir / 'log.npz'}: not a run's log (no time axis t)")
    n = len(arrays[axis])
    for name, array in arrays.items():
        if array.ndim not in (1, 2, 3) or array.shape[0] != n:
            raise InputError(f"{run_dir / 'log.npz'}: not a run's log ({name} has "
                             f"shape {array.shape}, {axis} has {n} samples)")
    return arrays


def _why_no_log(run_dir: Path) -> str:
    """Why a sweep case, say, has a summary but no log, as a clause."""
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, ValueError):
        return ""
    if isinstance(summary, dict) and "diverged" in summary:
        return " (the case diverged)"
    return " (a sweep keeps its cases' logs only with --keep-logs)"


def mat_bytes(arrays: dict[str, np.ndarray], *, scenario: str, summary: str) -> bytes:
    """The ``.mat`` file: every log field, and the scenario and summary as text."""
    try:
        from scipy.io import savemat
    except ImportError:
        raise InputError("--format mat needs scipy: pip install -e \".[export]\""
                         ) from None
    buffer = io.BytesIO()
    savemat(buffer, {**arrays, "scenario": scenario, "summary": summary},
            oned_as="column", do_compression=True)
    return buffer.getvalue()


def columns(arrays: dict[str, np.ndarray]) -> list[tuple[str, np.ndarray]]:
    """(header, values) for each CSV column, the log's fields in its order."""
    out = []
    for name, array in arrays.items():
        if array.ndim == 1:
            out.append((name, array))
            continue
        parts = _parts(COMPONENTS.get(name), array.shape[1:])
        flat = array.reshape(len(array), -1)
        out += [(f"{name}_{part}", flat[:, i]) for i, part in enumerate(parts)]
    return out


def _parts(names, shape: tuple) -> list[str]:
    """The column suffixes of a field of ``shape`` per sample: its names or indices."""
    if len(shape) == 2:
        rows, cols = names if names is not None and len(names) == 2 else ((), ())
        rows = rows if len(rows) == shape[0] else [str(i) for i in range(shape[0])]
        cols = cols if len(cols) == shape[1] else [str(i) for i in range(shape[1])]
        return [f"{r}_{c}" for r in rows for c in cols]
    if names is None or not all(isinstance(n, str) for n in names) \
            or shape[0] % len(names):
        return [str(i) for i in range(shape[0])]
    if shape[0] > len(names):  # one block of names per frame: ``<frame>_<name>``
        return [f"{i}_{n}" for i in range(shape[0] // len(names)) for n in names]
    return list(names)


def csv_text(arrays: dict[str, np.ndarray]) -> str:
    """The CSV: a header row and a row per sample."""
    cols = columns(arrays)
    cells = [[_cell(v) for v in values.tolist()] for _, values in cols]
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow([header for header, _ in cols])
    writer.writerows(zip(*cells))
    return text.getvalue()


def _cell(value) -> str:
    """One value: booleans as 1 and 0, floats exactly, NaN and Inf as MATLAB reads them."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        if math.isinf(value):
            return "Inf" if value > 0 else "-Inf"
        return repr(value)
    return str(value)
