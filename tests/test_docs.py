"""README.md and docs/: links that resolve, commands that exist, and numbers that are
the ones the code, the stored data or a run give (README.md's own in test_readme.py)."""

import csv
import dataclasses
import json
import math
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from trajadv_drake.apps.cli import parser
from trajadv_drake.method.core.config import Gains
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import (
    Scenario,
    SensorConfig,
    dump_scenario,
    load_scenario,
)
from trajadv_drake.studies.comparison import (
    OFFSET,
    SLOWER,
    SPRING,
    TWO_SIDED_LOWER,
    compare_scenarios,
)
from trajadv_drake.studies.paper import (
    CONTINUOUS_FORCE,
    CONTINUOUS_START,
    PUSH_START,
    REALISTIC_SENSOR,
    TABLE_DURATION,
    paper_scenarios,
)
from trajadv_drake.sweeps.sweep_file import Stability, build_sweep

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
PAGES = [ROOT / "README.md", *sorted(DOCS.glob("*.md"))]


def text_of(name: str) -> str:
    return (ROOT / name).read_text()


def flat(text: str) -> str:
    """The text with every run of whitespace as one space (prose wraps anywhere)."""
    return re.sub(r"\s+", " ", text)


def block(text: str, name: str) -> str:
    """What is between ``<!-- name:begin -->`` and ``<!-- name:end -->``."""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    assert text.count(begin) == 1 and text.count(end) == 1, name
    return text[text.index(begin) + len(begin):text.index(end)]


def numbers(text: str) -> set[str]:
    """The numbers written in prose: code spans and directions (xy:45) left out."""
    text = re.sub(r"`[^`]*`", " ", text)
    text = re.sub(r"\b[xyz]{2}:\d+", " ", text)
    return set(re.findall(r"(?<![\w^.])\d+(?:\.\d+)?(?:e-\d+)?(?![\w])", text))


def assert_stated(text: str, expected: list[str]) -> None:
    """Each expected phrase is in the text, and the text has no other number."""
    prose = flat(text)
    missing = [phrase for phrase in expected if phrase not in prose]
    assert not missing, f"not in the text, or not these values: {missing}"
    allowed = set().union(*(numbers(phrase) for phrase in expected))
    assert numbers(prose) <= allowed, (
        f"numbers no test checks: {sorted(numbers(prose) - allowed)}")


# Links, paths and commands ------------------------------------------------


def headings(page: Path) -> set[str]:
    """GitHub's anchors for the page's headings."""
    titles = re.findall(r"^#+ (.+)$", re.sub(r"```.*?```", "", page.read_text(), flags=re.S),
                        flags=re.M)
    return {re.sub(r"[^\w\- ]", "", t.strip().lower()).replace(" ", "-") for t in titles}


def test_every_link_and_image_resolves():
    for page in PAGES:
        text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+://", target):
                continue
            path, _, anchor = target.partition("#")
            file = (page.parent / path).resolve() if path else page
            assert file.exists(), (page.name, target)
            assert ROOT in file.parents or file == ROOT, (page.name, target)
            if anchor:
                assert file.suffix == ".md", (page.name, target)
                assert anchor in headings(file), (page.name, target)


def test_every_path_in_code_exists():
    tops = "trajadv_drake|docs|diagrams|scenarios|benchmarks|models|tests|sweeps"
    for page in PAGES:
        for path in re.findall(rf"`((?:{tops})/[^`\s*<]*)`", page.read_text()):
            assert (ROOT / path).exists(), (page.name, path)


def test_the_readme_is_at_most_200_lines():
    assert len(text_of("README.md").splitlines()) <= 200


def command_lines() -> list[tuple[str, str]]:
    """(page, command) for each line of every bash block of README.md and docs/."""
    out = []
    for page in PAGES:
        for code in re.findall(r"```bash\n(.*?)```", page.read_text(), flags=re.S):
            out += [(page.name, line.split("  #")[0].strip())
                    for line in code.splitlines() if line.strip()]
    return out


def test_every_command_runs_from_the_venv_as_written():
    scripts = {}
    steps = [(page, step) for page, command in command_lines()
             for step in command.split(" && ")]
    for page, command in steps:
        program, *args = shlex.split(command)
        if program in ("python3", "sudo"):  # the new venv and apt
            continue
        if program == ".venv/bin/pip":  # the installs
            assert args[:2] == ["install", "-e"], (page, command)
            continue
        # Nothing activates .venv, so a bare `trajadv` or `python` would fail.
        assert program in (".venv/bin/trajadv", ".venv/bin/python"), (page, command)
        if program == ".venv/bin/trajadv":
            if args != ["--version"]:
                parser().parse_args(args)  # exits (fails the test) on a bad command
            continue
        if args[:2] == ["-m", "pytest"]:
            continue
        script, *options = args
        assert (ROOT / script).is_file(), (page, command)
        scripts.setdefault(script, set()).update(o for o in options if o.startswith("--"))
    assert scripts
    for script, options in scripts.items():
        done = subprocess.run([sys.executable, str(ROOT / script), "--help"],
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        for option in options:
            assert option in done.stdout, (script, option)


def test_every_trajadv_command_named_exists():
    (commands,) = [a for a in parser()._actions if a.choices and "run" in a.choices]
    for page in PAGES:
        text = page.read_text()
        code = re.findall(r"```.*?```", text, flags=re.S) + re.findall(r"`[^`\n]+`", text)
        for snippet in code:
            for name in re.findall(r"\btrajadv ([a-z][\w-]*)", snippet):
                assert name in commands.choices, (page.name, snippet)


def test_nothing_refers_outside_the_repository():
    listed = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True,
                            text=True, check=True).stdout.split()
    names = set(listed) | {str(p.relative_to(ROOT)) for p in PAGES}
    for name in sorted(names):
        path = ROOT / name
        if path.suffix in (".py", ".md", ".toml", ".yaml", ".dot", ".txt", ".urdf") \
                and path.is_file():
            text = path.read_text()
            for needle in ("../" + "shared", "/work/" + "shared", "DESIGN" + ".md"):
                assert needle not in text, (name, needle)


# docs/design.md -------------------------------------------------------------


def test_the_contracts_example_is_the_defaults_but_its_push():
    (example,) = re.findall(r"```yaml\n(.*?)```", text_of("docs/design.md"), flags=re.S)
    scenario = load_scenario(data=example)
    assert scenario.wrenches  # the example push
    assert dump_scenario(dataclasses.replace(scenario, wrenches=[])) == \
        dump_scenario(Scenario())


# docs/sweeps.md -------------------------------------------------------------


def test_the_sweep_files_example_loads_with_the_default_thresholds():
    (example,) = re.findall(r"```yaml\n(.*?)```", text_of("docs/sweeps.md"), flags=re.S)
    spec = yaml.safe_load(example)
    sweep = build_sweep(spec, root=ROOT / "sweeps")
    sizes = [len(v) for v in spec["grid"].values()]
    sizes += [len(spec["polar"]["magnitude"]), len(spec["polar"]["direction"])]
    assert len(sweep.cases) == math.prod(sizes) * spec["random"]["n"]
    # The example's thresholds are the defaults it says they are.
    assert dataclasses.asdict(Stability()) == spec["stability"]


@pytest.fixture(scope="module")
def stability():
    """docs/sweeps/stability/sweep.csv as rows, and sweeps/stability.yaml."""
    with open(DOCS / "sweeps" / "stability" / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    spec = yaml.safe_load(text_of("sweeps/stability.yaml"))
    return rows, spec


def test_the_stored_sweep_is_the_sweep_file(stability):
    rows, spec = stability
    axes = {**spec["grid"], "polar.magnitude": spec["polar"]["magnitude"],
            "polar.direction": spec["polar"]["direction"]}
    assert len(rows) == math.prod(len(v) for v in axes.values())
    for key, values in axes.items():
        assert {r[key] for r in rows} == {str(v) for v in values}, key


def test_the_stability_findings_are_the_stored_sweeps(stability):
    rows, spec = stability
    f = float
    mm = 1e3

    def where(**values):
        return [r for r in rows if all(f(r[k]) == v for k, v in values.items())]

    def along(direction, cap=10.0, reg=1e-4):
        out = {int(r["polar.magnitude"]): r for r in where(psi_dot_upper=cap,
                                                            regularization=reg)
               if r["polar.direction"] == direction}
        return dict(sorted(out.items()))

    def e(value):  # 1e-05 as the text writes it
        return f"{value:.0e}".replace("e-0", "e-")

    grid, polar = spec["grid"], spec["polar"]
    magnitudes, directions = polar["magnitude"], polar["direction"]
    caps, regs = grid["psi_dot_upper"], grid["regularization"]
    stable = [r for r in rows if r["stable"] == "True"]
    expected = [
        f"{len(rows)} runs of {spec['base']['duration']:g} s",
        f"`psi_dot_upper` {caps[0]:g}, {caps[1]:g} and {caps[2]:g}",
        f"`regularization` {e(regs[0])}, {e(regs[1])} and {e(regs[2])} m^2",
        f"pushes of {magnitudes[0]} to {magnitudes[-1]} N",
        f"at t = {spec['base']['wrenches'][0]['start']:g} s",
    ]

    # Direction: the pushes with a +x component and the one straight down.
    def plus_x(direction):
        plane, degrees = direction.split(":")
        return math.cos(math.radians(float(degrees))) > 1e-9

    advancing = {d for d in directions
                 if max(f(r["advancement_s"]) for r in stable
                        if r["polar.direction"] == d) > 0.05}
    forward = [d for d in directions if plus_x(d)]
    assert advancing == set(forward) | {"xz:270"}
    rejected = [abs(f(r["advancement_s"])) for r in stable
                if r["polar.direction"] not in advancing]
    assert max(rejected) < 0.05
    default_reg = Scenario().regularization
    assert max(abs(f(r["advancement_s"])) for r in stable if r["polar.direction"]
               not in advancing and f(r["regularization"]) == default_reg) < 1e-9
    expected += [f"({', '.join(forward)})", "(xz:270)", "within 0.05 s of t"]

    # Stability: the unstable runs are the saturated ones, at the largest push.
    unstable = [r for r in rows if r["stable"] != "True"]
    saturated = [r for r in rows if int(r["saturated_steps"]) > 0]
    assert unstable == saturated
    biggest_runs = [r for r in unstable if f(r["polar.magnitude"]) == magnitudes[-1]]
    assert {r["polar.direction"] for r in biggest_runs} == {
        "xy:0", "xy:90", "xy:180", "xy:270"}
    # The others touch the limit on one step, at the lowest regularization,
    # where psi_dot jumps to the cap.
    touched = [r for r in unstable if r not in biggest_runs]
    assert all(f(r["regularization"]) == regs[0] and int(r["saturated_steps"]) == 1
               and f(r["psi_dot_upper"]) == caps[-1] for r in touched)
    assert not any(r["diverged"] for r in rows)
    assert not any(r["polar.direction"].startswith("xz") for r in biggest_runs)
    minus_x = [r for r in unstable if r["polar.direction"] == "xy:180"]
    plus_y = [r for r in unstable if r["polar.direction"] == "xy:90"]
    expected += [
        f"the {magnitudes[-1]} N pushes", f"the {len(biggest_runs)} runs",
        f"and {len(touched)} runs at {e(regs[0])} m^2 and `psi_dot_upper` {caps[-1]:g}",
        "pushes of " + " and ".join(sorted(
            {f"{f(r['polar.magnitude']):g} N" for r in touched},
            key=lambda text: float(text.split()[0]))),
        f"by up to {max(f(r['max_tracking_error_m']) for r in minus_x) * mm:.0f} mm",
        (f"psi advances although the push opposes the motion (by up to "
         f"{lead:.2f} s)" if (lead := max(f(r['advancement_s']) for r in minus_x)) > 0.05
         else "psi stays at t"),
        f"V up to {max(f(r['max_lyapunov']) for r in plus_y):.0f}",
    ]
    ahead, back = along("xy:0"), along("xy:180")
    biggest = magnitudes[-1]
    expected += [
        f"with `psi_dot_upper` {10:g}",
        f"about {f(ahead[biggest]['max_tracking_error_m']) * mm / biggest:.1f} mm per N",
        f"({f(ahead[biggest]['max_tracking_error_m']) * mm:.0f} mm at {biggest} N)",
        f"({f(back[30]['max_tracking_error_m']) * mm:.1f} mm at 30 N)",
    ]

    # Where advancement saturates: from the first push that reaches the cap.
    first, leads = [], []
    for cap in caps:
        runs = along("xy:0", cap=cap)
        at_cap = [m for m, r in runs.items() if f(r["max_psi_dot"]) == cap]
        first.append(at_cap[0])
        leads.append(f"from {f(runs[at_cap[0]]['advancement_s']):.2f} to "
                     f"{f(runs[biggest]['advancement_s']):.2f} s")
    assert first[0] == first[1] != first[2]
    expected += [
        f"from {first[0]} N for caps of {caps[0]:g} and {caps[1]:g}",
        f"from {first[2]} N for a cap of {caps[2]:g}",
        f"to {biggest} N the lead grows {leads[0]}, {leads[1]} and {leads[2]}",
    ]

    # Regularization, with psi_dot_upper 10 along +x.
    low, default, high = (along("xy:0", reg=reg) for reg in regs)
    noise_low = max(abs(f(r["advancement_s"])) for r in stable
                    if r["polar.direction"] not in advancing
                    and f(r["regularization"]) == regs[0])
    assert abs(f(default[1]["advancement_s"])) < 1e-9
    moving = [m for m, r in high.items() if f(r["advancement_s"]) > 1e-9]
    expected += [
        f"at {e(regs[0])} m^2 a 1 N push advances psi by "
        f"{f(low[1]['advancement_s']):.2f} s",
        f"by up to {noise_low:.2f} s",
        f"at the default {e(regs[1])} m^2",
        f"10 N {f(default[10]['advancement_s']):.2f} s and {biggest} N "
        f"{f(default[biggest]['advancement_s']):.2f} s",
        f"at {e(regs[2])} m^2 it takes {moving[0]} N to advance psi at all "
        f"({f(high[moving[0]]['advancement_s']):.2f} s; {biggest} N gives "
        f"{f(high[biggest]['advancement_s']):.2f} s)",
    ]
    assert_stated(block(text_of("docs/sweeps.md"), "stability"), expected)


# docs/results.md ------------------------------------------------------------


def readme_results() -> dict[str, dict[str, str]]:
    """The README's results table (test_reproduction checks it is the reproduction's)."""
    lines = block(text_of("README.md"), "results").strip().splitlines()
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = [dict(zip(header, (c.strip() for c in line.strip("|").split("|")), strict=True))
            for line in lines[2:]]
    return {row["run"]: row for row in rows}


def test_the_results_page_states_the_reproductions_settings_and_rows():
    page = flat(text_of("docs/results.md"))
    rows = readme_results()
    defaults = Scenario()
    noise = REALISTIC_SENSOR.noise_std
    for phrase in [
        f"for {load_scenario(ROOT / 'scenarios' / 'a.yaml').wrenches[0].duration:g} s",
        f"at t = {PUSH_START:g} s",
        f"`psi_dot_upper` at {defaults.psi_dot_upper:g}",
        f"a {CONTINUOUS_FORCE:g} N push along +x from t = {CONTINUOUS_START:g} s",
        f"white noise of {noise[0]:g} N and {noise[3]:g} N m",
        f"a {REALISTIC_SENSOR.cutoff:g} Hz low-pass",
        f"a {1 / defaults.control_period:g} Hz loop",
        f"({PUSH_START:g} s for Table I's, {CONTINUOUS_START:g} s for the continuous push)",
        f"(a) the most: {float(rows['a']['advancement (s)']):.2f} s",
        f"is {rows['none_ideal']['max tracking error (mm)']} mm with an ideal sensor",
        f"and {float(rows['none']['max tracking error (mm)']):.2f} mm with the assumed",
        f"({Gains().impedance.stiffness_linear[0]:g} N/m;",
    ]:
        assert phrase in page, phrase


@pytest.fixture(scope="module")
def compared(compare_study):
    """`trajadv compare`'s rows, compare.md and serves.md (``conftest``)."""
    out, rows = compare_study
    return ({row.run: row for row in rows}, (out / "compare.md").read_text(),
            (out / "serves.md").read_text())


def test_the_compare_table_is_the_comparisons(compared):
    _, markdown, serves = compared
    shown = block(text_of("docs/results.md"), "compare").lstrip("\n")
    assert shown == markdown, "docs/results.md's table is stale: paste compare.md"
    shown = block(text_of("docs/results.md"), "serves").lstrip("\n")
    assert shown == serves, "docs/results.md's serves table is stale: paste serves.md"


def test_the_compare_text_is_the_comparisons(compared):
    rows, _, _ = compared
    page = flat(text_of("docs/results.md"))
    scenario = compare_scenarios()["paper_a"]
    assert f"with a {scenario.psi_ddot_time_constant * 1e3:g} ms time constant" in page
    assert (f"through a {SPRING.stiffness:g} N/m, {SPRING.damping:g} N s/m spring "
            f"from t = {SPRING.start:g} s for {SPRING.duration:g} s and wants the path "
            f"run {SPRING.speed:g} times faster") in page
    assert f"Each run is {TABLE_DURATION:g} s" in page
    for phrase in (f"(`psi_dot_lower: {TWO_SIDED_LOWER:g}`",
                   f"`human.speed: {SLOWER.speed:g}`",
                   f"`human.offset: [0, {OFFSET.offset[1]:g}, 0]`",
                   f"over {OFFSET.offset_time:g} s along a minimum-jerk ramp",
                   f"a minimum-jerk movement has {-math.log(204.8):.2f}"):
        assert phrase in page, phrase

    # This text weighs the paper's three laws and its two baselines; the
    # field's other answers are the serves text's (test below).
    paper_and_baselines = ("paper", "authors", "psi_ddot", "time", "impedance")
    spring = {name.rsplit("_", 1)[0]: row for name, row in rows.items()
              if name.endswith("_faster")
              and name.rsplit("_", 1)[0] in paper_and_baselines}
    push = {name.rsplit("_", 1)[0]: row for name, row in rows.items()
            if name.endswith("_a")
            and name.rsplit("_", 1)[0] in paper_and_baselines}
    laws = ("paper", "authors", "psi_ddot")
    # What the text says without a number.
    assert spring["time"].peak_force_n == max(r.peak_force_n for r in spring.values())
    assert spring["time"].mean_abs_force_n == max(r.mean_abs_force_n
                                                   for r in spring.values())
    assert spring["impedance"].peak_force_n < spring["time"].peak_force_n
    assert spring["authors"].human_work_j < 0
    for baseline in ("time", "impedance"):
        assert abs(spring[baseline].advancement_s) < 1e-9
        assert abs(push[baseline].advancement_s) < 1e-9
    speed = abs(math.cos(2 * math.pi * scenario.reference.frequency * PUSH_START))
    mm = 1e3
    asked = (SPRING.speed - 1) * SPRING.duration
    expected = [
        f"{spring['time'].peak_force_n:.1f} N at the end of the {SPRING.duration:g} s",
        f"{spring['time'].mean_abs_force_n:.1f} N on average",
        f"lowers the peak to {spring['impedance'].peak_force_n:.1f} N",
        f"by {spring['impedance'].max_tracking_error_m * mm:.1f} mm",
        f"gains {spring['paper'].advancement_s:.2f} s of the {asked:g} s",
        f"at {spring['paper'].mean_abs_force_n:.1f} N on average",
        f"at t = {PUSH_START:g} s the path moves at {speed * 100:.0f} %",
        f"({spring['authors'].advancement_s:.2f} s at "
        f"{spring['authors'].mean_abs_force_n:.2f} N",
        f"between {1} and the bound",
        f"the {Gains().torque_limit:g} N m limit on "
        f"{spring['authors'].saturated_steps} steps",
        f"(from {min(push[k].advancement_s for k in laws):.2f} s to "
        f"{max(push[k].advancement_s for k in laws):.2f} s)",
        f"({min(push[k].human_work_j for k in laws):.2f} J to "
        f"{max(push[k].human_work_j for k in laws):.2f} J)",
        f"({push['time'].human_work_j:.2f} J)",
        f"needs {push['authors'].max_abs_tau:.1f} N m of torque where the paper's "
        f"needs {push['paper'].max_abs_tau:.1f} N m",
    ]
    assert max(r.max_abs_tau for r in spring.values()) == Gains().torque_limit
    assert_stated(block(text_of("docs/results.md"), "compare-text"), expected)


def test_the_serves_text_is_the_comparisons(compared):
    rows, _, _ = compared

    def row(variant, human):
        return rows[f"{variant}_{human}"]

    one_sided = ("paper", "authors", "psi_ddot")
    # What the text says without a number (2 %: the sensor noise).
    for variant in one_sided:
        assert row(variant, "slower").rms_force_n == pytest.approx(
            row("time", "slower").rms_force_n, rel=0.02)
    for variant in (*one_sided, "paper_two_sided"):
        assert row(variant, "offset").rms_force_n == pytest.approx(
            row("time", "offset").rms_force_n, rel=0.02)
    best = {human: min((r for name, r in rows.items() if name.endswith(f"_{human}")),
                       key=lambda r: r.rms_force_n).run
            for human in ("faster", "slower", "offset")}
    assert best == {"faster": "authors_faster", "slower": "paper_two_sided_slower",
                    "offset": "deformation_offset"}
    assert row("phase_stopping", "faster").rms_force_n > row("time", "faster").rms_force_n
    asked = (1 - SLOWER.speed) * SLOWER.duration
    expected = [
        f"as against the rejecting controller, {row('time', 'slower').rms_force_n:.1f} N",
        f"at {row('paper_two_sided', 'slower').rms_force_n:.2f} N",
        f"gives them {-row('paper_two_sided', 'slower').advancement_s:.2f} s of "
        f"the {asked:g} s they asked for",
        f"at {row('phase_stopping', 'slower').rms_force_n:.2f} N "
        f"({-row('phase_stopping', 'slower').advancement_s:.2f} s)",
        f"({row('phase_stopping', 'faster').rms_force_n:.1f} N)",
        f"({row('time', 'faster').rms_force_n:.1f} N)",
        f"pulls {row('time', 'offset').rms_force_n:.1f} N against each law",
        f"{row('impedance', 'offset').rms_force_n:.1f} N against the impedance",
        f"{row('deformation', 'offset').rms_force_n:.1f} N against the deformation",
        f"up to {row('deformation', 'offset').path_deviation_m * 1e3:.0f} mm",
        f"({row('authors', 'faster').rms_force_n:.2f} N",
        f"the {Gains().torque_limit:g} N m limit",
    ]
    assert_stated(block(text_of("docs/results.md"), "serves-text"), expected)


# docs/robots.md -------------------------------------------------------------


def test_the_arms_numbers_are_its_runs():
    path = ROOT / "scenarios" / "arm_pick_place.yaml"
    scenario = load_scenario(path)
    pushed = simulate(scenario)
    alone = simulate(dataclasses.replace(scenario, wrenches=[])).summary()
    rejecting = simulate(dataclasses.replace(scenario, controller=dataclasses.replace(
        scenario.controller, mode="time"))).summary()
    ideal = simulate(dataclasses.replace(scenario, sensor=SensorConfig(kind="ideal")))
    summary = pushed.summary()
    ref, push = scenario.reference, scenario.wrenches[0]
    times = ref.times
    t, psi = pushed["t"], pushed["psi"]
    at_place = t[np.argmax(psi >= times[1])]
    assert summary["saturated_steps"] == 0
    mm = 1e3
    expected = [
        f"{ref.points[1][1] * 100:g} cm to its left",
        f"psi = {times[0]:g} s (lift), {times[1]:g} s (place",
        f"{times[2]:g} s (lift) and {times[3]:g} s (back",
        f"A {push.wrench[1]:g} N push to the left from t = {push.start:g} s "
        f"(for {push.duration:g} s",
        f"psi_dot rises to {summary['max_psi_dot']:.1f}",
        f"at t = {at_place:.2f} s instead of {times[1]:g} s",
        f"at t = {summary['time_to_goal_s']:.2f} s instead of {alone['time_to_goal_s']:g} s",
        f"{alone['time_to_goal_s'] - summary['time_to_goal_s']:.2f} s earlier",
        f"reaches the goal at {rejecting['time_to_goal_s']:g} s with the push too",
        f"peaks at {summary['max_tracking_error_m'] * mm:.1f} mm",
        f"({alone['max_tracking_error_m'] * mm:.2f} mm without it)",
        f"({summary['max_abs_tau']:.1f} N m at most)",
        f"the goal at {ideal.summary()['time_to_goal_s']:.2f} s too",
    ]
    assert_stated(block(text_of("docs/robots.md"), "arm"), expected)


# docs/performance.md --------------------------------------------------------


def table_rows(text: str) -> list[list[str]]:
    lines = [line for line in text.strip().splitlines() if line.startswith("|")]
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]]


def shown_as(value: float, shown: str) -> str:
    """``value`` rounded to as many decimals as ``shown`` has."""
    decimals = len(shown.partition(".")[2])
    return f"{value:.{decimals}f}"


def test_the_performance_tables_are_the_stored_benchmarks():
    page = text_of("docs/performance.md")
    bench = json.loads(text_of("docs/performance/bench.json"))
    fused = json.loads(text_of("docs/performance/fused.json"))
    for name, data in (("bench", bench), ("fused", fused)):
        rows = table_rows(block(page, name))
        assert rows, name
        for _, key, value in rows:
            stored = shown_as(data[key.strip("`")], value)
            assert stored == value, f"{name} table, {key}: the JSON has {stored}"
    goals = table_rows(block(page, "goals"))
    assert [row[1].strip("`") for row in goals] == list(bench["goals"])
    for goal, key, value, met in goals:
        stored = bench["goals"][key.strip("`")]
        assert goal == stored["goal"]
        assert shown_as(stored["value"], value) == value, key
        assert met == ("yes" if stored["pass"] else "no"), key
    push = bench["breakdown_us_per_control_step"]["push"]
    for _, key, value in table_rows(block(page, "breakdown")):
        key = key.strip("`")
        stored = push["per_callback"][key] if key in push["per_callback"] else push[key]
        assert shown_as(stored, value) == value, key
    machine = bench["machine"]
    assert block(page, "machine").strip() == (
        f"{machine['cores']} cores ({machine['processor']}), Python {machine['python']}, "
        f"Drake {machine['drake']}; load average {machine['load_average_before'][0]:.1f} "
        f"before the run and {machine['load_average_after'][0]:.1f} after it.")


def test_the_many_runs_table_is_the_stored_benchmark():
    page = text_of("docs/performance.md")
    many = json.loads(text_of("docs/performance/many_runs.json"))
    rows = table_rows(block(page, "many"))
    assert rows
    for _, key, value in rows:
        part, name = key.strip("`").split(".")
        stored = shown_as(many[part][name], value)
        assert stored == value, f"many-runs table, {key}: the JSON has {stored}"
    from trajadv_drake.studies.comparison import HUMANS, VARIANTS

    scenarios = paper_scenarios()
    longest = max(s.duration for s in scenarios.values())
    runs, controllers = len(VARIANTS) * len(HUMANS), len(VARIANTS)
    left = (controllers * PUSH_START + runs * (TABLE_DURATION - PUSH_START)) / 2
    reproduce_goal = json.loads(text_of("docs/performance/bench.json"))[
        "goals"]["reproduce_wall_s"]["threshold"]
    assert many["commands"]["reproduce_wall_s"] > reproduce_goal
    assert many["memory"]["sweep_rss_mb_per_case"] <= 0.05 >= many["memory"][
        "dask_rss_mb_per_case"]
    assert_stated(block(page, "many-text"), [
        f"takes {many['stability']['shared_over_alone']:.2f} of the time",
        f"the push-only sweep {many['push']['shared_over_alone']:.2f}",
        f"the continuous push's {longest:g} s",
        f"runs {runs} runs of {TABLE_DURATION:g} s, {controllers} controllers",
        f"their first {PUSH_START:g} s",
        f"{left:g} s of simulated time",
        f"by {many['memory']['alone_rss_mb_per_case']:.0f} MB a case", "(its goal: 0.3)",
        "(goal: 0.45)", "for each of the 2 cores",
        # reproduce's one goal is bench.py's, as the speed goals' table has it.
        f"`reproduce` takes {many['commands']['reproduce_wall_s']:.1f} s against its "
        f"{reproduce_goal:g} s goal",
        f"alone over the 2 workers ({many['commands']['reproduce_runs_over_jobs_s']:.1f} s)",
        f"alone takes {many['commands']['reproduce_longest_run_s']:.1f} s",
        "`compare`'s 5 s goal",
    ])
    assert page.count(" s goal") == 2  # one for each command


def test_the_speed_goals_argument_holds_for_the_stored_benchmarks():
    bench = json.loads(text_of("docs/performance/bench.json"))
    fused = json.loads(text_of("docs/performance/fused.json"))
    goals = bench["goals"]
    ten_ms = goals["closed_loop_over_bare"]["threshold"]
    # At 10 ms the framework floor and the fused block are under the goal...
    assert bench["framework_floor_over_bare"] < ten_ms
    assert fused["fused_over_bare_10ms"] < ten_ms
    # ... and at 1 kHz what the goal leaves for Python is less than any design spends.
    step = bench["bare_plant_us_per_step"] / goals["khz_over_bare"]["threshold"]
    left = step - bench["drake_calls_floor_khz_us_per_step"]
    assert left < min(fused["fused_python_us_per_control_step_median"],
                      bench["python_us_per_control_step_median"])
    assert f"leaves about {left:.0f} us for every block's Python call" in \
        flat(text_of("docs/performance.md"))
