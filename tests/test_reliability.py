"""Bad input, faults and interrupts: one line, the right exit code, nothing half-written."""

import dataclasses
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.cli import main
from trajadv_drake.method.core.config import Gains
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.diagnostics import advancing_without_push, run_warnings
from trajadv_drake.runs.run_log import RunLog
from trajadv_drake.runs.scenario import Scenario, ScenarioError, load_scenario

WRITERS = {  # every command that writes, with arguments that would run it
    "run": ["run"],
    "reproduce": ["reproduce"],
    "diagram": ["diagram"],
    "model": ["model"],
}


def test_scientific_notation_is_a_number():
    s = load_scenario(data="regularization: 1e-4\nduration: 2.5E+1\n"
                           "alpha_min: 1.0e-1\n")
    assert (s.regularization, s.duration, s.alpha_min) == (1e-4, 25.0, 0.1)


@pytest.mark.parametrize("text, field, words", [
    ("duration: 1e9\n", "duration", "(0, 3600] s"),
    ("duration: 1.0e+9\n", "duration", "(0, 3600] s"),
    ("duration: 2\nwrenches: [{start: 2.0}]\n", "wrenches[0].start",
     "before the end of the run"),
    ("duration: 2\nwrenches: [{start: 0.5}, {start: 3.0}]\n",
     "wrenches[1].start", "before the end of the run"),
    ("tracking_error_warning: 0\n", "tracking_error_warning", "> 0 m"),
])
def test_scenario_values_that_cannot_make_sense(text, field, words, tmp_path,
                                                capsys):
    with pytest.raises(ScenarioError, match=r"^" + field.replace("[", r"\[")
                       .replace("]", r"\]")) as e:
        load_scenario(data=text)
    assert words in str(e.value)
    (tmp_path / "s.yaml").write_text(text)
    assert main(["run", str(tmp_path / "s.yaml"), "--out",
                 str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field in err[0]
    assert not (tmp_path / "out").exists()


URDF_HEAD = ("model: {robot: urdf, urdf: robot.urdf, base: a, frame: a}\n"
             "sensor: {kind: ideal}\n")


@pytest.mark.parametrize("text, urdf, words", [
    ("# only a comment\n", None, "has no keys"),
    ("~\n", None, "has no keys"),
    ("---\n", None, "has no keys"),
    ("", None, "has no keys"),
    (b"\x89PNG\r\n\x1a\n\x00\xff\xfe", None, "not UTF-8 text"),
    ("duration: 2\nseed: 1\nduration: 3\n", None,
     "duplicate key 'duration' (line 3)"),
    ("controller: {kp_linear: [1, 1, 1], kp_linear: [2, 2, 2]}\n", None,
     "duplicate key 'kp_linear'"),
    # LibYAML takes the tab, Drake's loader (PyYAML's own parser) does not.
    ("duration: 2\nseed:\t3\n", None,
     "is not valid YAML: found character '\\t' that cannot start any token (line 2)"),
    (URDF_HEAD, '<robot name="x"><link name="a"/>', "model.urdf: cannot load"),
    (URDF_HEAD, "<html><body>not a robot</body></html>",
     "model.urdf: cannot load"),
])
def test_malformed_files_are_one_line(text, urdf, words, tmp_path, capsys):
    """Empty, binary, repeating a key, or naming a URDF Drake cannot parse:
    exit 2, one line naming the file or the key, no output folder."""
    scenario = tmp_path / "s.yaml"
    if isinstance(text, bytes):
        scenario.write_bytes(text)
    else:
        scenario.write_text(text)
    if urdf is not None:
        (tmp_path / "robot.urdf").write_text(urdf)
    assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err
    assert "s.yaml" in err[0] or "model.urdf" in err[0], err
    assert not (tmp_path / "out").exists()


def _only(path: Path, names: list[str]) -> None:
    assert sorted(p.name for p in path.iterdir()) == sorted(names)


@pytest.mark.parametrize("command", WRITERS)
def test_out_is_checked_before_any_work(command, tmp_path, capsys,
                                        monkeypatch):
    """An existing file, or a path under one: exit 2, one line naming --out."""
    import trajadv_drake.runs.closed_loop as simulation

    def no_simulation(*args, **kwargs):
        raise AssertionError("simulated before checking --out")

    import trajadv_drake.runs.branching as branching

    # Every run, alone or branched, advances its Simulator with ``advance``.
    monkeypatch.setattr(simulation, "advance", no_simulation)
    monkeypatch.setattr(branching, "advance", no_simulation)
    (tmp_path / "taken").write_text("x")
    for out in (tmp_path / "taken", tmp_path / "taken" / "sub" / "dir"):
        assert main(WRITERS[command] + ["--out", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--out" in err[0] and "taken" in err[0], err
    assert (tmp_path / "taken").read_text() == "x"
    _only(tmp_path, ["taken"])


def _unwritable_folder(tmp_path: Path) -> Path:
    """A folder this process cannot create entries in (root ignores modes)."""
    folder = tmp_path / "locked"
    folder.mkdir()
    folder.chmod(0o500)
    for candidate in (folder, Path("/sys")):
        try:
            os.rmdir(tempfile.mkdtemp(dir=candidate))
        except OSError:
            return candidate
    pytest.skip("no unwritable folder to test with")


def test_out_under_an_unwritable_folder(tmp_path, capsys):
    folder = _unwritable_folder(tmp_path)
    assert main(["run", "--out", str(folder / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out" in err[0] and "cannot write" in err[0]
    assert not (folder / "out").exists()
    (tmp_path / "locked").chmod(0o700)


def test_scenario_reference_out_is_a_file(tmp_path, capsys):
    (tmp_path / "folder").mkdir()
    (tmp_path / "taken").write_text("x")
    for out in (tmp_path / "folder", tmp_path / "taken" / "ref.md",
                tmp_path / "missing" / "ref.md"):
        assert main(["scenario-reference", "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--out" in err[0], err
    assert main(["scenario-reference", "--out", str(tmp_path / "ref.md")]) == 0
    assert (tmp_path / "ref.md").read_text().startswith("#")
    _only(tmp_path, ["folder", "taken", "ref.md"])


@pytest.mark.parametrize("jobs", ["0", "-3"])
def test_jobs_below_one(jobs, tmp_path, capsys):
    assert main(["reproduce", "--jobs", jobs, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--jobs" in err[0] and jobs in err[0]
    _only(tmp_path, [])


# --- interrupts ---------------------------------------------------------

# `trajadv` as installed, with the reproduction's first push moved to 0.5 s:
# its shared prefix is short, so the process pool starts early and
# the 20 s branches keep it busy while the signal arrives (the run with an
# ideal sensor, which shares no prefix, runs alone in a side process).
REPRODUCE_SOON = ("import sys; import trajadv_drake.studies.paper as p; "
                  "p.PUSH_START = 0.5; from trajadv_drake.apps.cli import main; "
                  "sys.exit(main(sys.argv[1:]))")


def _children(pid: int) -> list[int]:
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(entry))
    return found


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _catches(pid: int, signum: int) -> bool:
    """Whether process ``pid`` has a handler for ``signum`` (its SigCgt mask)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    caught = int(re.search(r"^SigCgt:\s*([0-9a-f]+)$", status, re.M).group(1), 16)
    return bool(caught >> (signum - 1) & 1)


def _has_loaded_drake(pid: int) -> bool:
    try:
        return "libdrake" in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


def _wait_until(condition, what: str, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.02)


def _interrupt(argv, cwd: Path, signum: int, *, ready, to_group: bool,
               timeout: float = 60.0):
    """Starts ``argv``, waits until ``ready(process)``, sends ``signum``.

    Returns (exit code, stderr, the process's children at the signal).
    """
    process = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True,
                               start_new_session=True)
    deadline = time.monotonic() + timeout
    children = []
    while not ready(process, children):
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "never got ready"
        time.sleep(0.02)
        children = _children(process.pid)
    (os.killpg if to_group else os.kill)(process.pid, signum)
    _, err = process.communicate(timeout=timeout)
    return process.returncode, err, children


@pytest.mark.parametrize("signum, to_group", [
    (signal.SIGTERM, False),  # `kill PID`
    (signal.SIGINT, True),  # Ctrl-C: the whole process group
], ids=["SIGTERM", "SIGINT"])
def test_interrupted_reproduce_leaves_nothing(signum, to_group, tmp_path):
    code, err, workers = _interrupt(
        [sys.executable, "-c", REPRODUCE_SOON, "reproduce", "--jobs", "2",
         "--out", "results"], tmp_path, signum, to_group=to_group,
        ready=lambda process, children: len(children) >= 2)
    assert code == 128 + signum, err
    lines = err.strip().splitlines()
    # The progress line, perhaps a finished run's, and one line saying so.
    assert lines[-1] == (f"trajadv reproduce: interrupted by "
                         f"{signal.Signals(signum).name}; nothing left "
                         "half-written"), err
    assert not [line for line in lines if "Traceback" in line], err
    assert len(lines) <= 3, err
    assert workers
    # The workers' exit is reaped by the pool's parent, as it ends.
    _wait_until(lambda: not [pid for pid in workers if _alive(pid)],
                "the workers to end")
    _only(tmp_path, [])  # neither results/ nor a hidden .results.* folder


@pytest.mark.parametrize("ready", [
    # As soon as the handler is in: the package's imports are still to come.
    lambda pid: _catches(pid, signal.SIGTERM),
    # Drake is loaded: the imports, the closed loop's build or its run.
    lambda pid: _catches(pid, signal.SIGTERM) and _has_loaded_drake(pid),
], ids=["during_imports", "drake_loaded"])
def test_interrupted_run_leaves_nothing(ready, tmp_path):
    (tmp_path / "s.yaml").write_text("duration: 600\n")
    code, err, _ = _interrupt(
        [sys.executable, "-m", "trajadv_drake.apps.cli", "run", "s.yaml", "--out",
         "out"], tmp_path, signal.SIGTERM, to_group=False,
        ready=lambda process, children: ready(process.pid))
    assert code == 143, err
    assert err.strip().splitlines() == [
        "trajadv run: interrupted by SIGTERM; nothing left half-written"], err
    _only(tmp_path, ["s.yaml"])


def test_the_command_line_loads_no_drake_before_its_handlers():
    """``trajadv`` imports its module, whose ``main`` sets the handlers
    first: a signal from then on is reported. Before them nothing of Drake
    (the package's seconds of imports) may load."""
    check = subprocess.run(
        [sys.executable, "-c", "import sys; import trajadv_drake.apps.cli; "
         "print(sorted({m.split('.')[0] for m in sys.modules} & "
         "{'pydrake', 'numpy', 'matplotlib', 'yaml'}))"],
        capture_output=True, text=True, check=True)
    assert check.stdout.strip() == "[]", check


def test_a_signal_that_drake_converts_is_still_the_interrupt(tmp_path, monkeypatch,
                                                              capsys):
    """An ``Interrupted`` raised while pybind11 converts a Drake call's
    arguments comes out as ``TypeError`` (it tries the next overload): the
    CLI still says it was interrupted, with the signal's exit code."""
    from pydrake.systems.framework import BasicVector

    import trajadv_drake.runs.closed_loop as closed_loop

    class SignalsWhenRead:
        def __float__(self):
            os.kill(os.getpid(), signal.SIGTERM)
            return 1.0

    def simulate(scenario, monitor=None):
        with pytest.raises(TypeError, match="incompatible"):
            BasicVector([SignalsWhenRead()])
        raise TypeError("as Drake raises it")

    monkeypatch.setattr(closed_loop, "simulate", simulate)
    assert main(["run", "--out", str(tmp_path / "out")]) == 143
    assert capsys.readouterr().err.strip().splitlines() == [
        "trajadv run: interrupted by SIGTERM; nothing left half-written"]
    _only(tmp_path, [])
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL


def test_an_error_without_a_signal_is_still_an_error(tmp_path, monkeypatch):
    import trajadv_drake.runs.closed_loop as closed_loop

    def simulate(scenario, monitor=None):
        raise TypeError("a bug")

    monkeypatch.setattr(closed_loop, "simulate", simulate)
    with pytest.raises(TypeError, match="a bug"):
        main(["run", "--out", str(tmp_path / "out")])


def test_a_signal_during_the_final_moves_waits_for_them(tmp_path, monkeypatch):
    """SIGTERM while staged_dir moves the finished entries: all of them land."""
    from trajadv_drake.common.interrupts import Interrupted, interrupts_raise
    from trajadv_drake.common.output import staged_dir

    real_replace = os.replace
    moved = []

    def replace_and_signal(source, target):
        if not moved:
            os.kill(os.getpid(), signal.SIGTERM)
        real_replace(source, target)
        moved.append(Path(target).name)

    monkeypatch.setattr(os, "replace", replace_and_signal)
    with interrupts_raise(), pytest.raises(Interrupted) as e, \
            staged_dir(tmp_path / "out") as tmp:
        for name in "abc":
            (tmp / name).write_text(name)
    assert e.value.exit_code == 143
    assert moved == list("abc")
    _only(tmp_path, ["out"])
    _only(tmp_path / "out", list("abc"))
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL


# --- warnings -----------------------------------------------------------

def test_a_500_N_push_says_what_happened(tmp_path, capsys):
    """The issue's example: the torque saturates and the error is large."""
    (tmp_path / "s.yaml").write_text(
        "duration: 3.0\nwrenches: [{start: 1.0, duration: 0.75, "
        "wrench: [500, 0, 0, 0, 0, 0]}]\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out",
                 str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    log = RunLog.load(tmp_path / "out")
    summary = log.summary()
    assert err == [f"trajadv run: warning: {w}" for w in summary["warnings"]]
    # Independently of the logged flags: a torque at the 20 N m limit.
    at_limit = np.isclose(np.abs(log["tau"]), 20.0, rtol=0, atol=1e-12).any(axis=1)
    assert summary["saturated_steps"] == at_limit.sum() > 0
    error = np.linalg.norm(log["x"] - log["x_d"], axis=1)
    saturation, tracking = summary["warnings"]
    assert saturation == (f"torque at its limit (20 N m) on {at_limit.sum()} "
                          f"of {len(log['t'])} control steps, first at "
                          f"t = {log['t'][at_limit.argmax()]:.2f} s")
    assert f"reached {error.max() * 1e3:.1f} mm" in tracking
    assert "above tracking_error_warning (50 mm)" in tracking
    # psi did not advance once the push was over, so no third warning.
    assert (log["psi_dot"][log["t"] > 1.75 + 0.02] == 1.0).all()


def test_psi_advancing_on_a_push_within_the_noise_is_a_warning():
    """A 0.45 N push read by a noise-free sensor clears the classifier's
    dead band (alpha_min: the stated noise is zero) and, with a small
    regularization, advances psi; its reading stays inside the noise band
    (the compensation's margin alone), so the method cannot tell it from noise."""
    from trajadv_drake.runs.scenario import WrenchPulse

    log = simulate(Scenario(duration=2.0, regularization=1e-6, wrenches=[
        WrenchPulse(start=1.0, duration=0.2, wrench=[0.45, 0, 0, 0, 0, 0])]))
    band = [0.5, 0.5, 0.5, 0.02, 0.02, 0.02]  # noise_std and bias are zero
    assert (np.abs(log["wrench_measured"]) <= band).all()
    assert log.summary()["advancement_s"] > 0.01
    (warning,) = log.summary()["warnings"]
    advanced = np.flatnonzero(log["psi_dot"] > 1.0)
    gain = (log["psi_dot"][advanced] - 1).sum() * 0.01
    assert warning == (
        f"psi gained {gain * 1e3:.1f} ms on {advanced.size} control steps with "
        f"no measured push above the sensor's noise, the first at "
        f"t = {log['t'][advanced[0]]:.2f} s (psi_dot up to "
        f"{log['psi_dot'].max():.2f})")


def test_reproduce_prints_each_run_s_warnings(tmp_path):
    import io

    from trajadv_drake.runs.scenario import WrenchPulse
    from trajadv_drake.studies.batch import run_all

    progress = io.StringIO()
    push = WrenchPulse(start=0.5, duration=0.2, wrench=[60, 0, 0, 0, 0, 0])
    logs = run_all({"hard": Scenario(duration=1.0, wrenches=[push]),
                    "calm": Scenario(duration=1.0)}, tmp_path, jobs=1,
                   progress=progress)
    warnings = logs["hard"].summary()["warnings"]
    assert warnings and logs["calm"].summary()["warnings"] == []
    printed = [line.strip() for line in progress.getvalue().splitlines()
               if "warning:" in line]
    assert printed == [f"hard: warning: {w}" for w in warnings]


def test_a_table_push_gives_no_warning():
    from trajadv_drake.runs.scenario import WrenchPulse
    from trajadv_drake.studies.paper import REALISTIC_SENSOR

    log = simulate(Scenario(duration=3.0, sensor=REALISTIC_SENSOR, wrenches=[
        WrenchPulse(start=1.0, duration=0.75, wrench=[10, 0, 0, 0, 0, 0])]))
    assert log.summary()["advancement_s"] > 0.5
    assert log.summary()["warnings"] == []


def _synthetic_log(**arrays) -> RunLog:
    n = len(arrays["psi_dot"])
    base = {"t": np.arange(n) * 0.01, "wrench_measured": np.zeros((n, 6)),
            "tau_saturated": np.zeros((n, 6)), "x": np.zeros((n, 3)),
            "x_d": np.zeros((n, 3))}
    return RunLog(arrays.pop("scenario", Scenario()), base | arrays)


def test_advancing_without_push_looks_around_each_step():
    psi_dot = np.ones(101)
    psi_dot[[45, 58, 80]] = 2.0
    wrench = np.zeros((101, 6))
    wrench[50, 0] = 0.51  # above the ideal sensor's 0.5 N band
    wrench[70:75, 4] = 0.019  # a torque inside its 0.02 N m band
    log = _synthetic_log(psi_dot=psi_dot, wrench_measured=wrench)
    # 45 and 58 are within 0.1 s (10 steps) of the push seen at 50; 80 is not.
    assert np.flatnonzero(advancing_without_push(log)).tolist() == [80]
    assert run_warnings(log) == [
        "psi gained 10.0 ms on 1 control steps with no measured push above "
        "the sensor's noise, the first at t = 0.80 s (psi_dot up to 2.00)"]
    # Less than 5 ms of such advancement is not reported.
    psi_dot[80] = 1.4
    assert run_warnings(_synthetic_log(psi_dot=psi_dot,
                                       wrench_measured=wrench)) == []
    psi_dot[80] = 2.0
    # With 0.2 N noise on fx the band is 3 * 0.2 + 0.5 N: 0.51 N is noise.
    noisy = Scenario()
    noisy.sensor.noise_std[0] = 0.2
    assert advancing_without_push(_synthetic_log(
        psi_dot=psi_dot, wrench_measured=wrench, scenario=noisy)).sum() == 3


def test_the_psi_ddot_laws_relaxation_after_a_push_is_the_push_s():
    """psi_dot relaxing back to 1 with the law's time constant T after a
    push, then resting a few ulp above 1: explained by the push under
    ``law: psi_ddot``, unexplained under the paper's law (which has no
    relaxation)."""
    n, seen_at = 400, 50
    T = Scenario().psi_ddot_time_constant
    t = np.arange(n) * 0.01
    psi_dot = 1.0 + 0.5 * np.exp(-(t - t[seen_at]) / T)
    psi_dot[:seen_at] = 1.0
    psi_dot[psi_dot - 1 < 1e-15] = 1.0 + 4.4e-16  # the rounding floor
    wrench = np.zeros((n, 6))
    wrench[seen_at, 0] = 5.0
    relaxed = _synthetic_log(psi_dot=psi_dot, wrench_measured=wrench,
                             scenario=Scenario(law="psi_ddot"))
    assert run_warnings(relaxed) == []
    # Past 5 T and the 0.1 s window, exp(-7) of the relaxation's 0.5 T is left.
    left = (psi_dot[advancing_without_push(relaxed)] - 1).sum() * 0.01
    assert left == pytest.approx(0.5 * T * math.exp(-5 - 0.1 / T), rel=0.15)
    paper = _synthetic_log(psi_dot=psi_dot, wrench_measured=wrench)
    unexplained = advancing_without_push(paper)
    # From 0.1 s after the push on, up to where the decay is below rounding.
    first = seen_at + 11
    assert np.flatnonzero(unexplained)[0] == first
    assert (psi_dot[unexplained] - 1 > 1e-12).all()
    gain = (psi_dot[unexplained] - 1).sum() * 0.01
    assert gain == pytest.approx(0.5 * T * math.exp(-0.11 / T), rel=0.15)


def test_tracking_warning_threshold_is_the_scenario_key():
    x_d = np.zeros((5, 3))
    x = x_d.copy()
    x[3] = [0.0, 0.03, 0.04]  # 50 mm
    at = Scenario(tracking_error_warning=0.05)
    assert run_warnings(_synthetic_log(psi_dot=np.ones(5), x=x, x_d=x_d,
                                       scenario=at)) == []
    below = Scenario(tracking_error_warning=0.049)
    assert run_warnings(_synthetic_log(psi_dot=np.ones(5), x=x, x_d=x_d,
                                       scenario=below)) == [
        "tracking error reached 50.0 mm at t = 0.03 s, above "
        "tracking_error_warning (49 mm)"]


# --- the reference, checked before running ------------------------------

def test_a_reference_out_of_reach_is_refused_before_running(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text("reference: {amplitude: 0.5}\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out",
                 str(tmp_path / "out")]) == 2
    (err,) = capsys.readouterr().err.strip().splitlines()
    assert err.startswith("trajadv run: error: reference.amplitude: ")
    # 0.5 sin(2 pi 0.1 psi) passes 0.14 m (the reach, below) before psi = 0.5.
    assert "psi = 0.50 s" in err and "out of reach" in err
    _only(tmp_path, ["s.yaml"])


def _closed_loop_without_check(text: str) -> RunLog:
    from pydrake.systems.analysis import Simulator

    from trajadv_drake.runs.closed_loop import build_closed_loop

    scenario = load_scenario(data=text)
    loop = build_closed_loop(scenario)
    simulator = Simulator(loop.diagram)
    loop.set_initial_state(simulator.get_mutable_context(), scenario.seed)
    simulator.AdvanceTo(scenario.duration)
    return RunLog(scenario, loop.logs(simulator.get_context()))


def test_the_check_predicts_where_the_closed_loop_fails():
    """x amplitude 0.15 m: refused at psi ~ 1.9, where the loop saturates."""
    from trajadv_drake.runs.reachability import UnreachableError

    text = "duration: 2.5\nreference: {amplitude: 0.15}\n"
    with pytest.raises(UnreachableError, match=r"psi = (\d\.\d\d)") as e:
        simulate(load_scenario(data=text))
    psi = float(re.search(r"psi = (\d\.\d\d)", str(e.value)).group(1))
    assert 1.5 <= psi <= 2.0
    log = _closed_loop_without_check(text)
    t, error = log["t"], log.tracking_error()
    saturated = log["tau_saturated"].any(axis=1)
    # psi = t here (no push): tracked to 1 mm until just before that psi,
    # and the torque saturates within 0.2 s of it.
    assert error[t < psi - 0.1].max() < 1e-3
    assert not saturated[t < psi - 0.1].any()
    assert saturated[(t >= psi - 0.1) & (t < psi + 0.2)].any()


def test_a_reference_within_reach_runs_as_before():
    text = "duration: 2.5\nreference: {amplitude: 0.13}\n"
    log = simulate(load_scenario(data=text))
    assert log.tracking_error().max() < 1e-3
    assert log.summary()["saturated_steps"] == 0


@pytest.mark.parametrize("text, key, psi", [
    # The 3 cm z reference: the knee straightens at the trough
    # (psi = 7.5 s), out of reach just before it.
    ("reference: {axis: z, amplitude: 0.03}", "reference.amplitude", (6.5, 7.5)),
    ("{reference: {amplitude: 0.5}, controller: {task: position}}",
     "reference.amplitude", (0.3, 0.5)),
    # 0.2 m along x: the leg nears a singularity at psi = 1.2 (the closed
    # loop saturates from t = 1.24 s).
    ("reference: {amplitude: 0.2}", "reference.amplitude", (1.0, 1.3)),
    # Via points: the key at fault is reference.points.
    ("reference: {kind: via_points, points: [[0.3, 0, 0]], times: [4.0]}",
     "reference.points", (0.1, 4.0)),
])
def test_unreachable_references_name_the_key_and_psi(text, key, psi):
    from trajadv_drake.runs.reachability import UnreachableError

    with pytest.raises(UnreachableError, match=r"psi = (\d+\.\d\d)") as e:
        simulate(load_scenario(data=text))
    assert str(e.value).startswith(f"{key}: ")
    found = float(re.search(r"psi = (\d+\.\d\d)", str(e.value)).group(1))
    assert psi[0] <= found <= psi[1]


def test_reachable_references_pass():
    from trajadv_drake.runs.closed_loop import build_closed_loop
    from trajadv_drake.runs.reachability import check_scenario_reference, scenario_psi_end

    for text in ("{}", "reference: {axis: z, amplitude: 0.025}",
                 "controller: {task: position}", "reference: {axis: y}"):
        scenario = load_scenario(data=text)
        loop = build_closed_loop(scenario)
        check_scenario_reference(loop.plant, loop.station.frame, loop.path,
                                 [scenario])
    s = load_scenario(data="duration: 10\npsi_dot_upper: 4\nwrenches: "
                           "[{start: 2, duration: 1}, {start: 9, duration: 5}]")
    assert scenario_psi_end(s) == 10 + 4 * (1 + 1)
    # The baselines hold psi = t whatever psi_dot_upper says (the method's
    # psi_dot_bound), so their reference is checked only up to the duration
    # plus the pushes' time at psi_dot = 1.
    for mode in ("time", "impedance"):
        baseline = dataclasses.replace(s, controller=Gains(mode=mode))
        assert scenario_psi_end(baseline) == 10 + 1 * (1 + 1)
    # The spring human acts from human.start for human.duration.
    spring = load_scenario(data="duration: 10\npsi_dot_upper: 4\n"
                                "human: {model: spring, start: 2, duration: 3}")
    assert scenario_psi_end(spring) == 10 + 4 * 3


# --- sensor dropouts ----------------------------------------------------

DROPOUT_RUN = """duration: 2.5
wrenches: [{start: 1.0, duration: 0.75, wrench: [10, 0, 0, 0, 0, 0]}]
sensor: {noise_std: [0.2, 0.2, 0.2, 0.005, 0.005, 0.005], cutoff: 20.0,
         dropouts: [{start: 1.2, duration: 0.3}, {start: 2.2, duration: .inf}]}
"""


@pytest.fixture(scope="module")
def dropout_runs():
    """The same assistive push with and without the sensor's dropouts."""
    with_dropouts = load_scenario(data=DROPOUT_RUN)
    import dataclasses
    sensor = dataclasses.replace(with_dropouts.sensor, dropouts=[])
    return (simulate(with_dropouts),
            simulate(dataclasses.replace(with_dropouts, sensor=sensor)))


def test_a_dropout_is_no_reading_and_no_push(dropout_runs):
    log, _ = dropout_runs
    t = log["t"]
    # The control steps in [1.2, 1.5) and from 2.2 on (t is a sum of 10 ms).
    lost = ((t > 1.2 - 1e-9) & (t < 1.5 - 1e-9)) | (t > 2.2 - 1e-9)
    assert lost.sum() == 30 + 31
    assert (log["sensor_valid"] == ~lost).all()
    assert np.isnan(log["wrench_measured"][lost]).all()
    assert np.isfinite(log["wrench_measured"][~lost]).all()  # the filter recovers
    summary = log.summary()
    assert summary["dropout_steps"] == 61
    assert summary["warnings"] == [
        "the F/T sensor gave no reading on 61 control steps in 2 dropouts, the "
        "first at t = 1.20 s; treated as no push"]
    # No push seen: no alpha, no correction, and psi_dot = 1 on the next step
    # (psi_dot logged at k was computed at k - 1).
    assert (log["alpha"][lost] == 0).all() and (log["correction"][lost] == 0).all()
    after = np.flatnonzero(lost)[:-1] + 1
    assert (log["psi_dot"][after] == 1.0).all()
    for name in ("psi", "psi_dot", "tau", "q", "v", "x", "lyapunov"):
        assert np.isfinite(log[name]).all(), name


def test_a_dropout_removes_the_wrench_feed_forward(dropout_runs):
    """At the first lost step the torque lacks exactly Delta^-1 (c - Omega f)."""
    from trajadv_drake.common.spatial import paper_to_drake
    from trajadv_drake.robots.icub_leg import FOOT, make_leg_plant
    from trajadv_drake.world.robot import frame_jacobian

    lost_run, kept_run = dropout_runs
    t = lost_run["t"]
    k = int(np.flatnonzero(~lost_run["sensor_valid"])[0])
    # Alike until then; the held torque logged at k + 1 is the one computed at k.
    assert np.array_equal(lost_run["q"][: k + 1], kept_run["q"][: k + 1])
    assert np.array_equal(lost_run["tau"][: k + 1], kept_run["tau"][: k + 1])
    assert kept_run["psi_dot"][k + 1] > 1.0  # the push was helping there
    plant = make_leg_plant()
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, kept_run["q"][k])
    plant.SetVelocities(context, kept_run["v"][k])
    J = frame_jacobian(plant, context, plant.GetFrameByName(FOOT))
    M_inv = np.linalg.inv(plant.CalcMassMatrix(context))
    Delta = J @ M_inv @ plant.MakeActuationMatrix()
    Omega = J @ M_inv @ J.T
    f = paper_to_drake(kept_run["wrench_measured"][k])
    c = paper_to_drake(kept_run["correction"][k])
    expected = np.linalg.solve(Delta, c - Omega @ f)
    difference = kept_run["tau"][k + 1] - lost_run["tau"][k + 1]
    assert np.abs(difference).max() > 0.1  # N m: the push's share is not small
    np.testing.assert_allclose(difference, expected, rtol=1e-6, atol=1e-9)
    assert t[k] == pytest.approx(1.2)


def test_dropouts_in_the_cli(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text(
        "duration: 1.0\nsensor: {dropouts: [{start: 0.5, duration: 0.1}]}\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out",
                 str(tmp_path / "out"), "--plot"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["trajadv run: warning: the F/T sensor gave no reading on 10 "
                   "control steps in 1 dropout, the first at t = 0.50 s; "
                   "treated as no push"]
    with np.load(tmp_path / "out" / "log.npz") as data:
        assert (~data["sensor_valid"]).sum() == 10
    (tmp_path / "bad.yaml").write_text(
        "duration: 1.0\nsensor: {dropouts: [{start: 1.0}]}\n")
    assert main(["run", str(tmp_path / "bad.yaml"), "--out",
                 str(tmp_path / "out2")]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "sensor.dropouts[0].start" in line


def test_run_into_an_earlier_run_replaces_it_whole(tmp_path, capsys):
    """Nothing of the earlier run stays (its figure would contradict the new
    summary); a folder holding anything else is refused before any work."""
    out = tmp_path / "out"
    (tmp_path / "s.yaml").write_text("duration: 0.1\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(out),
                 "--plot"]) == 0
    _only(out, ["log.npz", "summary.json", "scenario.yaml", "run.png", "run.svg"])
    (tmp_path / "s.yaml").write_text("duration: 0.2\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(out)]) == 0
    _only(out, ["log.npz", "summary.json", "scenario.yaml"])
    assert RunLog.load(out).scenario.duration == 0.2
    (tmp_path / "fresh").mkdir()  # the mode a new folder gets
    assert out.stat().st_mode & 0o777 == (tmp_path / "fresh").stat().st_mode & 0o777
    _only(tmp_path, ["s.yaml", "out", "fresh"])  # no staging folder left
    (out / "notes.txt").write_text("mine")
    capsys.readouterr()
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(out)]) == 2
    (err,) = capsys.readouterr().err.strip().splitlines()
    assert "--out" in err and "'notes.txt'" in err and "not empty" in err
    assert (out / "notes.txt").read_text() == "mine"
