"""The sweep file: a base scenario, the keys to vary, and every case it gives.

.. code-block:: yaml

    base: ../scenarios/a.yaml     # a scenario file (relative to this file) or an
                                  # inline scenario mapping; default {}
    grid:                         # every combination of these values
      psi_dot_upper: [2.5, 5, 10]
      wrenches[0].wrench[0]: [2, 5, 10]
    polar:                        # optional: a 3-vector by magnitude and direction
      key: wrenches[0].wrench     # its components 0, 1, 2 are set
      magnitude: [1, 10, 50]      # grid axis polar.magnitude
      direction: [xy:0, xy:90, xz:90]   # grid axis polar.direction: PLANE:DEGREES,
                                  # from the plane's first axis toward its second
    random:                       # optional: n draws, crossed with the grid
      n: 20
      seed: 0
      uniform:
        sensor.bias[0]: [-0.5, 0.5]
    stability:                    # optional: the thresholds of ``stable``
      max_tracking_error_m: 0.02
      max_lyapunov: 1.0

Keys are dotted paths with list indices into the scenario's YAML
(``overrides``). The cases are the product of the grid axes (grid keys in file
order, then ``polar.magnitude`` and ``polar.direction``), each crossed with the
``random`` draws; with neither, the sweep is the base alone. Draws are
``numpy.random.default_rng(seed).uniform(low, high, n)`` per key in file
order, the same draws at every grid point. Every case is built by setting its
values in the complete YAML dump of the base and loading that with
``load_scenario``, so a case is checked exactly as ``trajadv run`` checks a
file, before anything runs. The base's ``plugins`` are imported as it is
loaded, before any key is set: a grid may vary a plugin's law's settings or
its controller's section, and every case carries the plugins, so a worker
that unpickles it imports them too.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np
import yaml

from ..common.errors import InputError
from ..runs.scenario import Scenario, ScenarioError, dump_scenario, load_scenario
from ..runs.scenario_yaml import parse_yaml, read_text
from .overrides import apply, parse_key

PLANES = {"xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}
SECTIONS = ("base", "grid", "polar", "random", "stability")
POLAR_KEYS = ("key", "magnitude", "direction")


_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # LibYAML's, when built in


class SweepError(InputError):
    """A sweep file that cannot be run; the message is one line naming the key."""


@dataclass(frozen=True)
class Stability:
    """When a case counts as ``stable`` (besides finite and unsaturated)."""

    # The reproduction's bound on the tracking error while a push is on.
    max_tracking_error_m: float = 0.02
    # V of eq. lyapunov-function, m^2/s^2: 0.5 kp e^2 of a 7 cm error at kp = 400.
    max_lyapunov: float = 1.0


@dataclass
class Case:
    """One run of the sweep: its id, its varied values and its scenario."""

    id: str
    values: dict[str, object]
    scenario: Scenario


@dataclass
class Sweep:
    """The cases of a sweep file, all validated, and what the outputs need."""

    axes: dict[str, list]  # the grid axes and their values, in order
    random_keys: list[str]
    cases: list[Case]
    stability: Stability = field(default_factory=Stability)
    name: str = ""  # the sweep file's name, for titles


def load_sweep(path: str | Path) -> Sweep:
    """Reads a sweep file and builds and validates every case."""
    path = Path(path)
    try:  # unreadable, not UTF-8, not YAML, a key given twice: one line
        spec = parse_yaml(read_text(path, "sweep"), f"sweep {path}")
    except ScenarioError as e:
        raise SweepError(str(e)) from None
    sweep = build_sweep({} if spec is None else spec, root=path.parent)
    sweep.name = path.name
    return sweep


def build_sweep(spec: dict, *, root: Path = Path(".")) -> Sweep:
    """The sweep of a parsed sweep file; ``root`` resolves a relative ``base``."""
    _require(isinstance(spec, dict), "sweep", "must be a mapping", spec)
    for key in spec:
        if key not in SECTIONS:
            raise SweepError(f"sweep: unknown key '{key}' (expected one of "
                             f"{', '.join(SECTIONS)})")
    tree = _base_tree(spec.get("base", {}), root)
    axes = _grid(spec.get("grid", {}))
    polar_axes, polar_keys = _polar(spec.get("polar"))
    axes.update(polar_axes)
    draws = _random(spec.get("random"))
    _no_overlap(list(spec.get("grid", {})) + polar_keys + list(draws))
    stability = _stability(spec.get("stability", {}))

    points = list(itertools.product(*axes.values()))
    n_draws = len(next(iter(draws.values()))) if draws else 1
    width = max(4, len(str(len(points) * n_draws - 1)))
    cases = []
    for i, (point, draw) in enumerate(itertools.product(points, range(n_draws))):
        case_id = f"{i:0{width}d}"
        values = dict(zip(axes, point))
        values.update((key, column[draw]) for key, column in draws.items())
        overrides = {k: v for k, v in values.items() if k not in polar_axes}
        if polar_keys:
            vector = float(values["polar.magnitude"]) * _unit(
                values["polar.direction"])
            overrides.update(zip(polar_keys, (float(c) for c in vector)))
        cases.append(Case(case_id, values, _case_scenario(case_id, tree,
                                                          overrides, values, root)))
    return Sweep(axes, list(draws), cases, stability)


def _require(ok: bool, where: str, message: str, value) -> None:
    if not ok:
        raise SweepError(f"{where} {message}, got {value!r}")


def _base_tree(base, root: Path) -> dict:
    """The complete YAML tree of the base scenario (every field present)."""
    try:
        if isinstance(base, str):
            scenario = load_scenario(root / base)
        else:
            _require(isinstance(base, dict), "sweep base",
                     "must be a scenario path or mapping", base)
            scenario = load_scenario(data=yaml.safe_dump(base), folder=root)
    except ScenarioError as e:
        raise SweepError(f"sweep base: {e}") from None
    return yaml.safe_load(dump_scenario(scenario))


def _check_key(key, where: str) -> str:
    try:
        parse_key(key)
    except InputError as e:
        raise SweepError(f"{where}: {e}") from None
    return key


def _values(values, where: str) -> list:
    _require(isinstance(values, list) and values, where,
             "must be a non-empty list of values", values)
    for i, value in enumerate(values):
        _require(value not in values[:i], where, "must not repeat a value", value)
    return values


def _grid(grid) -> dict[str, list]:
    _require(isinstance(grid, dict), "sweep grid", "must be a mapping of "
             "key: [values]", grid)
    for key, values in grid.items():
        _check_key(key, "sweep grid")
        _values(values, f"sweep grid: {key}")
    return dict(grid)


def _polar(polar) -> tuple[dict[str, list], list[str]]:
    """The polar axes and the 3 keys they set."""
    if polar is None:
        return {}, []
    _require(isinstance(polar, dict), "sweep polar", "must be a mapping", polar)
    for key in polar:
        if key not in POLAR_KEYS:
            raise SweepError(f"sweep polar: unknown key '{key}' (expected key, "
                             "magnitude, direction)")
    for key in POLAR_KEYS:
        if key not in polar:
            raise SweepError(f"sweep polar: missing key '{key}'")
    target = _check_key(polar["key"], "sweep polar: key")
    magnitudes = _values(polar["magnitude"], "sweep polar: magnitude")
    for m in magnitudes:
        _require(_is_number(m) and math.isfinite(m) and m >= 0,
                 "sweep polar: magnitude", "must be finite numbers >= 0", m)
    directions = _values(polar["direction"], "sweep polar: direction")
    for d in directions:
        _direction(d)
    return ({"polar.magnitude": magnitudes, "polar.direction": directions},
            [f"{target}[{i}]" for i in range(3)])


def _direction(text) -> tuple[str, float]:
    plane, _, degrees = str(text).partition(":")
    try:
        angle = float(degrees)
    except ValueError:
        angle = math.nan
    _require(plane in PLANES and math.isfinite(angle), "sweep polar: direction",
             "must be PLANE:DEGREES with PLANE xy, xz or yz", text)
    return plane, angle


def _unit(text) -> np.ndarray:
    """The unit vector of ``PLANE:DEGREES``, exact at multiples of 90 degrees."""
    plane, angle = _direction(text)
    first, second = PLANES[plane]
    unit = np.zeros(3)
    quarter = angle / 90.0
    if quarter == round(quarter):
        unit[first], unit[second] = [(1, 0), (0, 1), (-1, 0), (0, -1)][
            int(round(quarter)) % 4]
    else:
        unit[first], unit[second] = math.cos(math.radians(angle)), math.sin(
            math.radians(angle))
    return unit


def _random(random) -> dict[str, list[float]]:
    """The draws of each ``random.uniform`` key, in file order."""
    if random is None:
        return {}
    _require(isinstance(random, dict), "sweep random", "must be a mapping", random)
    for key in random:
        if key not in ("n", "seed", "uniform"):
            raise SweepError(f"sweep random: unknown key '{key}' (expected n, "
                             "seed, uniform)")
    n, seed = random.get("n"), random.get("seed", 0)
    _require(isinstance(n, int) and not isinstance(n, bool) and n >= 1,
             "sweep random: n", "must be an integer >= 1", n)
    _require(isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0,
             "sweep random: seed", "must be an integer >= 0", seed)
    uniform = random.get("uniform")
    _require(isinstance(uniform, dict) and uniform, "sweep random: uniform",
             "must be a mapping of key: [low, high]", uniform)
    rng = np.random.default_rng(seed)
    draws = {}
    for key, bounds in uniform.items():
        _check_key(key, "sweep random: uniform")
        _require(isinstance(bounds, list) and len(bounds) == 2
                 and all(_is_number(b) and math.isfinite(b) for b in bounds)
                 and bounds[0] <= bounds[1], f"sweep random: uniform: {key}",
                 "must be [low, high] with low <= high", bounds)
        draws[key] = [float(v) for v in rng.uniform(bounds[0], bounds[1], n)]
    return draws


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _no_overlap(keys: list[str]) -> None:
    """No two keys name the same place, or one a place inside the other."""
    parsed = [(key, parse_key(key)) for key in keys]
    for (a, pa), (b, pb) in itertools.combinations(parsed, 2):
        if pa[:len(pb)] == pb or pb[:len(pa)] == pa:
            raise SweepError(f"sweep: keys '{a}' and '{b}' set the same value")


def _stability(spec) -> Stability:
    _require(isinstance(spec, dict), "sweep stability", "must be a mapping", spec)
    names = [f.name for f in fields(Stability)]
    for key, value in spec.items():
        if key not in names:
            raise SweepError(f"sweep stability: unknown key '{key}' (expected "
                             f"{', '.join(names)})")
        _require(_is_number(value) and value > 0, f"sweep stability: {key}",
                 "must be a number > 0", value)
    return Stability(**{k: float(v) for k, v in spec.items()})


def _case_scenario(case_id: str, tree: dict, overrides: dict,
                   values: dict, root: Path) -> Scenario:
    """A case's scenario; a relative ``model.urdf`` it sets is the sweep file's."""
    label = ", ".join(f"{k}={v}" for k, v in values.items())
    where = f"sweep case {case_id}" + (f" ({label})" if label else "")
    try:
        scenario = load_scenario(data=yaml.dump(apply(tree, overrides), Dumper=_DUMPER),
                                 folder=root)
    except InputError as e:
        raise SweepError(f"{where}: {e}") from None
    return scenario
