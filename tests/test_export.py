"""``trajadv export``: a run's log.npz as a .mat file and as one CSV, every field
read back (scipy.io.loadmat, the csv module) equal to log.npz's; folders that
are not runs exit 2 with one line and write nothing."""

import csv
import json
import os
import stat
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.cli import main
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import load_scenario

loadmat = pytest.importorskip("scipy.io", reason="scipy (the export extra) not installed")

# A push, and a dropout so that wrench_measured has NaNs and sensor_valid falses.
SCENARIO = """\
duration: 0.4
wrenches: [{start: 0.05, duration: 0.3, wrench: [10, 0, 0, 0, 0, 0]}]
sensor: {dropouts: [{start: 0.2, duration: 0.05}]}
"""


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("run")
    simulate(load_scenario(data=SCENARIO)).write(folder)
    return folder


@pytest.fixture(scope="module")
def sweep_case(tmp_path_factory) -> Path:
    """A case folder of ``trajadv sweep --keep-logs``, as the sweep writes it."""
    folder = tmp_path_factory.mktemp("sweep")
    (folder / "s.yaml").write_text("base: {duration: 0.2}\n")
    assert main(["sweep", str(folder / "s.yaml"), "--out", str(folder / "o"),
                 "--keep-logs", "--jobs", "1"]) == 0
    return folder / "o" / "cases" / "0000"


def npz(folder: Path) -> dict[str, np.ndarray]:
    with np.load(folder / "log.npz") as data:
        return {name: data[name] for name in data.files}


def assert_mat_is_the_log(mat_file: Path, folder: Path) -> None:
    log = npz(folder)
    mat = loadmat.loadmat(mat_file)
    variables = {name for name in mat if not name.startswith("__")}
    assert variables == set(log) | {"scenario", "summary"}
    classes = {name: cls for name, _, cls in loadmat.whosmat(mat_file)}
    for name, array in log.items():
        # Time down the rows: a field of one value per sample is a column.
        expected = array.reshape(len(log["t"]), -1)
        assert mat[name].shape == expected.shape, name
        # NaNs (lost readings) compare equal; the values are the same doubles.
        np.testing.assert_array_equal(mat[name], expected, err_msg=name)
        assert classes[name] == ("logical" if array.dtype == bool else "double"), name
    (scenario,) = mat["scenario"]
    assert scenario == (folder / "scenario.yaml").read_text()
    (summary,) = mat["summary"]
    assert json.loads(summary) == json.loads((folder / "summary.json").read_text())


WRENCH = ["fx", "fy", "fz", "tx", "ty", "tz"]
TWIST = ["vx", "vy", "vz", "wx", "wy", "wz"]
# The issue's column names: the 6-vectors' components in the paper's order
# [linear; angular], positions by axis, the joints by index.
PARTS = {"x": ["x", "y", "z"], "x_d": ["x", "y", "z"], "x_path": ["x", "y", "z"],
         "xdot": TWIST, "xdot_d": TWIST,
         "wrench_applied": WRENCH, "wrench_measured": WRENCH,
         "correction": ["ax", "ay", "az", "alphax", "alphay", "alphaz"],
         "deformation": ["x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"]}


def assert_csv_is_the_log(csv_file: Path, folder: Path) -> None:
    log = npz(folder)
    with csv_file.open(newline="") as f:
        header, *rows = list(csv.reader(f))
    assert len(rows) == len(log["t"])
    expected_header, expected = [], []
    for name, array in log.items():
        if array.ndim == 1:
            expected_header.append(name)
            expected.append(array)
            continue
        parts = PARTS.get(name, [str(i) for i in range(array.shape[1])])
        expected_header += [f"{name}_{part}" for part in parts]
        expected += list(array.T)
    assert header == expected_header
    for i, (column, values) in enumerate(zip(header, expected)):
        # Every value reads back as the same double (NaNs equal); booleans are 1/0.
        got = np.array([float(row[i]) for row in rows])
        np.testing.assert_array_equal(got, values.astype(float), err_msg=column)


def test_the_mat_file_is_the_log_npz(run_dir, tmp_path, capsys):
    out = tmp_path / "run.mat"
    assert main(["export", str(run_dir), "--format", "mat", "--out", str(out)]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    assert_mat_is_the_log(out, run_dir)
    assert not np.isfinite(npz(run_dir)["wrench_measured"]).all()  # NaNs exported


def test_the_csv_is_the_log_npz_with_named_columns(run_dir, tmp_path):
    out = tmp_path / "run.csv"
    assert main(["export", str(run_dir), "--format", "csv", "--out", str(out)]) == 0
    assert_csv_is_the_log(out, run_dir)
    header = out.read_text().splitlines()[0].split(",")
    assert header[0] == "t"
    for column in ("wrench_measured_fx", "wrench_measured_tz", "wrench_applied_fy",
                   "xdot_vx", "xdot_d_wz", "x_d_z", "x_path_x", "x_path_z",
                   "correction_ax", "q_0", "q_5",
                   "tau_saturated_5", "sensor_valid"):
        assert column in header, column
    assert "NaN" in out.read_text()  # a lost reading, as MATLAB reads it


def test_the_default_out_is_in_the_run_folder(run_dir, tmp_path):
    folder = tmp_path / "copy"
    folder.mkdir()
    for name in ("log.npz", "summary.json", "scenario.yaml"):
        (folder / name).write_bytes((run_dir / name).read_bytes())
    assert main(["export", str(folder), "--format", "csv"]) == 0
    assert_csv_is_the_log(folder / "log.csv", folder)
    assert main(["export", str(folder), "--format", "mat"]) == 0
    assert_mat_is_the_log(folder / "log.mat", folder)
    # Written through a private temporary file, but readable as any new file is.
    umask = os.umask(0)
    os.umask(umask)
    for name in ("log.csv", "log.mat"):
        assert stat.S_IMODE((folder / name).stat().st_mode) == 0o666 & ~umask, name


def test_a_run_into_a_folder_with_its_exports_replaces_them(tmp_path):
    """The exports are a run's own outputs: a new run replaces them, stale."""
    (tmp_path / "s.yaml").write_text("duration: 0.1\n")
    out = tmp_path / "o"
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(out)]) == 0
    assert main(["export", str(out), "--format", "csv"]) == 0
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(out)]) == 0
    assert not (out / "log.csv").exists() and (out / "log.npz").exists()


def test_a_sweep_case_with_its_log_exports(sweep_case, tmp_path):
    assert main(["export", str(sweep_case), "--format", "mat",
                 "--out", str(tmp_path / "c.mat")]) == 0
    assert_mat_is_the_log(tmp_path / "c.mat", sweep_case)
    assert main(["export", str(sweep_case), "--format", "csv",
                 "--out", str(tmp_path / "c.csv")]) == 0
    assert_csv_is_the_log(tmp_path / "c.csv", sweep_case)


def not_a_run(tmp_path: Path, run_dir: Path) -> dict[str, tuple[Path, str]]:
    """Folders that are not runs, and what the error names."""
    empty = tmp_path / "empty"
    empty.mkdir()
    case = tmp_path / "case"  # a sweep case without --keep-logs
    case.mkdir()
    for name in ("summary.json", "scenario.yaml"):
        (case / name).write_text((run_dir / name).read_text())
    diverged = tmp_path / "diverged"
    diverged.mkdir()
    (diverged / "summary.json").write_text('{"diverged": "at t = 1 s"}\n')
    (diverged / "scenario.yaml").write_text("{}\n")
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    for name in ("summary.json", "scenario.yaml"):
        (corrupt / name).write_text((run_dir / name).read_text())
    (corrupt / "log.npz").write_bytes(b"not a zip")
    ragged = tmp_path / "ragged"
    ragged.mkdir()
    for name in ("summary.json", "scenario.yaml"):
        (ragged / name).write_text((run_dir / name).read_text())
    np.savez(ragged / "log.npz", t=np.arange(3.0), psi=np.arange(2.0))
    file = tmp_path / "file.txt"
    file.write_text("x")
    return {
        "no such folder": (tmp_path / "nope", "no such folder"),
        "a file": (file, "not a run folder"),
        "an empty folder": (empty, "no log.npz, summary.json, scenario.yaml"),
        "a case without its log": (case, "--keep-logs"),
        "a diverged case": (diverged, "the case diverged"),
        "a corrupt log": (corrupt, "not a NumPy archive"),
        "a log of another shape": (ragged, "psi has shape (2,), t has 3 samples"),
    }


@pytest.mark.parametrize("fmt", ["mat", "csv"])
def test_a_folder_that_is_not_a_run_exits_2_with_one_line(fmt, run_dir, tmp_path,
                                                          capsys):
    for what, (folder, message) in not_a_run(tmp_path, run_dir).items():
        before = sorted(tmp_path.rglob("*"))
        assert main(["export", str(folder), "--format", fmt]) == 2, what
        err = capsys.readouterr().err
        assert len(err.strip().splitlines()) == 1, (what, err)
        assert str(folder) in err and message in err, (what, err)
        assert sorted(tmp_path.rglob("*")) == before, what  # nothing written


def test_a_bad_format_or_out_exits_2(run_dir, tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["export", str(run_dir), "--format", "xlsx"])
    assert exit_.value.code == 2
    assert "xlsx" in capsys.readouterr().err
    assert main(["export", str(run_dir), "--format", "csv", "--out", str(tmp_path)]) == 2
    assert "is a folder, not a file" in capsys.readouterr().err


def test_without_scipy_the_mat_export_names_the_extra(run_dir, tmp_path, capsys,
                                                      monkeypatch):
    monkeypatch.setitem(__import__("sys").modules, "scipy.io", None)
    assert main(["export", str(run_dir), "--format", "mat",
                 "--out", str(tmp_path / "x.mat")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and ".[export]" in err, err
    assert not (tmp_path / "x.mat").exists()
    # The CSV needs only the base install.
    assert main(["export", str(run_dir), "--format", "csv",
                 "--out", str(tmp_path / "x.csv")]) == 0


def test_csv_cells_read_back_in_python_and_as_matlab_spells_them():
    from trajadv_drake.apps.export import csv_text

    values = np.array([0.1, 1 / 3, np.nan, np.inf, -np.inf, -0.0, 1e-300])
    text = csv_text({"t": np.arange(7.0), "a": values,
                     "ok": np.array([True, False] * 3 + [True])})
    header, *rows = list(csv.reader(text.splitlines()))
    assert header == ["t", "a", "ok"]
    assert [row[1] for row in rows][2:5] == ["NaN", "Inf", "-Inf"]
    np.testing.assert_array_equal([float(row[1]) for row in rows], values)
    assert [row[2] for row in rows] == ["1", "0", "1", "0", "1", "0", "1"]


JOINT_FIELDS = ("tau", "tau_saturated", "q", "v")


def documented_columns(name: str, array: np.ndarray) -> str:
    """The columns cell of docs/design.md's log.csv table for a log field."""
    if array.ndim == 1:
        return f"`{name}`"
    if name in JOINT_FIELDS:
        return f"`{name}_0`, `{name}_1`, ... (one per joint)"
    first, *rest = PARTS[name]
    cell = ", ".join([f"`{name}_{first}`", *(f"`_{p}`" for p in rest)])
    return cell + (" (`controller.mode: deformation` only)"
                   if name == "deformation" else "")


def test_design_md_lists_every_csv_column(run_dir):
    """The table names each field's columns as the export writes them, in
    the file's order, with a unit; a deformation run's file has one more."""
    from trajadv_drake.apps.export import columns

    text = (Path(__file__).resolve().parents[1] / "docs/design.md").read_text()
    table = text.split("<!-- csv-columns:begin -->")[1].split("<!-- csv-columns:end -->")[0]
    rows = [[cell.strip() for cell in line.strip("|").split("|")]
            for line in table.strip().splitlines()[2:]]
    deformed = simulate(load_scenario(data="duration: 0.2\ncontroller: {mode: deformation}\n"))
    logs = [npz(run_dir), deformed.arrays]
    assert "deformation" in logs[1] and "deformation" not in logs[0]
    fields = logs[1]
    assert [name for name in fields if name != "deformation"] == list(logs[0])
    assert [row[0] for row in rows] == [f"`{name}`" for name in fields]
    for (_, cell, unit), (name, array) in zip(rows, fields.items(), strict=True):
        assert cell == documented_columns(name, array), name
        assert unit, name
    # What the export writes is what the table says: the named components,
    # and the joints by index from 0.
    for log in logs:
        headers = [header for header, _ in columns(log)]
        expected = []
        for name, array in log.items():
            if array.ndim == 1:
                expected.append(name)
            elif name in JOINT_FIELDS:
                expected += [f"{name}_{i}" for i in range(array.shape[1])]
            else:
                expected += [f"{name}_{p}" for p in PARTS[name]]
        assert headers == expected
