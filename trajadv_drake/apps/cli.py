"""The ``trajadv`` command line: a thin layer over the library's entry points."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import __version__

# What `trajadv run` (and `trajadv export` into its folder) writes: its --out
# holds these and nothing else, one run.
RUN_OUTPUTS = {"log.npz", "summary.json", "scenario.yaml", "run.png",
               "run.svg", "recording.html", "log.mat", "log.csv"}  # and trajadv export


def _run(args) -> None:
    from ..common.output import check_own_output_dir, staged_dir
    from ..common.progress import Progress
    from ..runs.closed_loop import simulate
    from ..runs.scenario import load_scenario
    from ..runs.verdict import run_line

    check_own_output_dir(args.out, RUN_OUTPUTS)
    scenario = load_scenario(args.scenario)
    progress = None
    if not args.quiet and sys.stderr.isatty():
        progress = Progress(scenario.duration, sys.stderr)
    try:
        log = simulate(scenario, monitor=progress)
    finally:
        if progress is not None:
            progress.close()
    with staged_dir(args.out, whole=True) as tmp:
        log.write(tmp)
        if args.html:
            from .recording import write_recording
            write_recording(log, tmp)
        if args.plot:
            from ..studies.figures import plot_run
            plot_run(log, tmp)
    summary = log.summary()
    if summary["time_to_goal_s"] is not None:
        print(f"{args.out}: the reference reached its goal at "
              f"{summary['time_to_goal_s']:.3f} s")
    if summary["sensor_kind"] == "ideal":
        print(f"{args.out}: ideal sensor (sensor.kind: ideal): the measured "
              "wrench is the applied one")
    for warning in summary["warnings"]:
        print(f"trajadv run: warning: {warning}", file=sys.stderr)
    if summary.get("error"):
        print(f"trajadv run: warning: {summary['error']}", file=sys.stderr)
    print(f"{args.out}: {run_line(log)}")


def _authors_extract(args) -> None:
    """``trajadv authors-extract``: the authors' logs, downsampled, for the tests."""
    from ..studies.authors_logs import EXTRACT, write_extract

    out = write_extract(args.logs, args.out, every=args.every)
    print(f"{out}: {len(args.logs)} logs in {', '.join(EXTRACT)}")


def _validate(args) -> None:
    """``trajadv validate``: the authors' logs run again in simulation, compared."""
    from ..studies.validation import validate_logs

    result = validate_logs(args.logs, args.out)
    for name, row in result["conditions"].items():
        rise = row["rise_time_s"]
        print(f"{name}: {row['trials']} trials, rise time real {rise['real']:.2f} s, "
              f"simulated {rise['sim']:.2f} s; CoM RMS {1000 * row['com_rms_m']:.1f} mm")
    print(f"{args.out}: validation.json, validation.md, validation.png")


def _standup_figure(args) -> None:
    """``trajadv standup-figure``: a stand-up run and its figure, ``standup.png``."""
    from ..common.errors import InputError
    from ..common.output import staged_dir
    from ..robots.icub_standup import DEFAULT_SCENARIO
    from ..robots.registry import robot_entry
    from ..runs.closed_loop import simulate
    from ..runs.scenario import load_scenario
    from ..studies.standup_figure import plot_standup

    if args.scenario is None:
        scenario = load_scenario(data=DEFAULT_SCENARIO)
    else:
        scenario = load_scenario(args.scenario)
        if robot_entry(scenario.model.robot).scene != "standup":
            raise InputError(f"scenario {args.scenario}: model.robot must be a "
                             f"standing-up robot (icub), got {scenario.model.robot!r}")
    log = simulate(scenario)
    with staged_dir(args.out) as tmp:
        path = plot_standup(log.arrays, log.summary(), tmp)[0]
    print(Path(args.out) / path.name)


def _standup_study(args) -> None:
    """``trajadv standup``: the stand-up with and without help, both controllers."""
    from ..common.output import staged_dir
    from ..studies.standup_study import standup_study

    with staged_dir(args.out) as tmp:
        rows = standup_study(Path(tmp))
    holding = sum(r["holds"] == "pass" for r in rows)
    print(f"{Path(args.out) / 'standup.md'}: {holding} of {len(rows)} claims hold")


def _reproduce(args) -> None:
    from ..studies.reproduction import reproduce
    from .recording import write_recording

    reproduce(Path(args.out), jobs=args.jobs,
              per_run=write_recording if args.html else None)


def _live(args) -> int:
    import signal
    import threading

    from ..runs.scenario import load_scenario

    stop = threading.Event()
    previous = signal.signal(signal.SIGINT, lambda *_: stop.set())
    try:
        scenario = load_scenario(args.scenario)
        session = _live_session(scenario, args.port)
        print(f"trajadv live: open {session.meshcat.web_url()} in a browser "
              f"(Ctrl-C stops)", flush=True)
        session.run(stop=stop)
    finally:
        signal.signal(signal.SIGINT, previous)
    t, psi = session.latest
    print(f"trajadv live: stopped at t = {t:.2f} s, psi - t = {psi - t:+.3f} s",
          file=sys.stderr)
    return 130  # the shell's code for a stop by Ctrl-C (SIGINT)


def _live_session(scenario, port):
    from ..common.errors import InputError
    from ..world.scene import new_meshcat
    from .live import LiveSession

    if port is not None and not (port == 0 or 1024 <= port <= 65535):
        raise InputError(f"--port {port}: must be 0 (any free port) or 1024 to 65535")
    try:
        meshcat = new_meshcat(port)
    except RuntimeError as e:
        raise InputError(f"--port {port}: {str(e).splitlines()[0]}") from None
    return LiveSession(scenario, meshcat)


def _compare(args) -> None:
    from ..studies.comparison import compare

    compare(Path(args.out), jobs=args.jobs)


def _sweep(args) -> int:
    from ..common.interrupts import Interrupted
    from ..sweeps.sweep import run_sweep
    from ..sweeps.sweep_file import load_sweep

    try:
        rows = run_sweep(load_sweep(args.sweep), args.out, jobs=args.jobs,
                         scheduler=args.scheduler, keep_logs=args.keep_logs)
    except Interrupted as e:
        print(f"\ntrajadv sweep: interrupted by {e}; the finished cases are kept, "
              "run the same command again to resume", file=sys.stderr)
        return e.exit_code
    if all(row["diverged"] or row["error"] for row in rows):
        print(f"trajadv sweep: every case failed; see {Path(args.out) / 'sweep.csv'}",
              file=sys.stderr)
        return 1
    return 0


def _diagram(args) -> None:
    from .render import render_diagram

    for path in render_diagram(Path(args.out)):
        print(path)


def _model(args) -> None:
    from ..common.errors import InputError
    from ..robots.registry import ROBOTS

    made = [name for name, entry in ROBOTS.items() if entry.generate is not None]
    if args.robot not in made:
        raise InputError(f"--robot must be one of {', '.join(made)}, got {args.robot!r}")
    print(ROBOTS[args.robot].generate(Path(args.out), args.source))


def _scenario_reference(args) -> None:
    from ..runs.plugins import use_plugins
    from ..runs.scenario_reference import markdown

    use_plugins(args.plugin, "--plugin")
    if args.out is None:
        print(markdown(), end="")
    else:
        from ..common.output import write_text_whole
        write_text_whole(args.out, markdown())
        print(args.out)


def _export(args) -> None:
    from .export import export_run

    print(export_run(args.run_dir, args.format, args.out))


def _info(args) -> None:
    from pydrake.systems.framework import DiagramBuilder

    from ..common.errors import InputError
    from ..robots.registry import ROBOTS
    from ..world.robot import add_robot_plant, summary

    fixed = {name: entry.robot for name, entry in ROBOTS.items() if entry.robot}
    if args.robot not in fixed:
        raise InputError(f"--robot must be one of {', '.join(fixed)}, got {args.robot!r}")
    robot = fixed[args.robot]
    print(summary(add_robot_plant(DiagramBuilder(), robot), robot))


class _Parser(argparse.ArgumentParser):
    """argparse's, with its errors on one line, as every other input error."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def parser() -> argparse.ArgumentParser:
    top = _Parser(
        prog="trajadv",
        description="Trajectory advancement during human-robot collaboration "
                    "(Tirupachuri et al., RO-MAN 2019) on Drake's iCub leg.")
    top.add_argument("--version", action="version",
                     version=f"%(prog)s {__version__}")
    sub = top.add_subparsers(dest="command", required=True)
    for add in (_add_run_commands, _add_study_commands, _add_tool_commands):
        add(sub)
    return top


def _add_run_commands(sub) -> None:
    """``run``, ``standup-figure``, ``standup``, ``reproduce`` and ``live``."""
    run = sub.add_parser("run", help="run one scenario, write log.npz and summary.json")
    run.add_argument("scenario", nargs="?", default=None,
                     help="scenario YAML (default: the built-in defaults, no push)")
    run.add_argument("--out", required=True, help="output folder")
    run.add_argument("--plot", action="store_true",
                     help="also write run.png and run.svg (Fig. 5's panels; for "
                          "model.robot: icub, the stand-up figure)")
    run.add_argument("--quiet", action="store_true",
                     help="no progress line (shown only when stderr is a terminal)")
    run.add_argument("--html", action="store_true",
                     help="also write recording.html (Meshcat, opens offline)")
    run.set_defaults(func=_run)

    fig = sub.add_parser("standup-figure",
                         help="run the whole-body stand-up, write standup.png")
    fig.add_argument("scenario", nargs="?", default=None,
                     help="a model.robot: icub scenario (default: scenarios/standup.yaml's)")
    fig.add_argument("--out", default="diagrams", help="output folder (default: diagrams)")
    fig.set_defaults(func=_standup_figure)

    sta = sub.add_parser("standup", help="the stand-up helped, opposed, pulled "
                         "across, by a spring person, and with sensor noise, under "
                         "advancement and time: standup.csv and standup.md")
    sta.add_argument("--out", required=True, help="output folder")
    sta.set_defaults(func=_standup_study)

    rep = sub.add_parser("reproduce", help="the paper's experiments: figures and table")
    rep.add_argument("--out", required=True, help="output folder")
    rep.add_argument("--jobs", type=int, default=None,
                     help="parallel runs (default: the number of cores)")
    rep.add_argument("--html", action="store_true",
                     help="also write each run's recording.html")
    rep.set_defaults(func=_reproduce)

    live = sub.add_parser(
        "live", help="run one scenario in real time in Meshcat; push it from the page")
    live.add_argument("scenario", nargs="?", default=None,
                      help="scenario YAML (default: the built-in defaults); it "
                           "runs until Ctrl-C, its duration is not used")
    live.add_argument("--port", type=int, default=None,
                      help="Meshcat's port (default: the first free from 7000)")
    live.set_defaults(func=_live)


def _add_study_commands(sub) -> None:
    """``compare``, ``sweep`` and ``diagram``."""
    com = sub.add_parser("compare", help="every law and mode against push (a) "
                                         "and people who want it faster, "
                                         "slower or elsewhere")
    com.add_argument("--out", required=True, help="output folder")
    com.add_argument("--jobs", type=int, default=None,
                     help="parallel runs (default: the number of cores)")
    com.set_defaults(func=_compare)

    swp = sub.add_parser("sweep", help="run every case of a sweep file (resumable)")
    swp.add_argument("sweep", help="sweep YAML: a base scenario and the keys to vary")
    swp.add_argument("--out", required=True, help="output folder (re-run to resume)")
    where = swp.add_mutually_exclusive_group()
    where.add_argument("--jobs", type=int, default=None,
                       help="local processes (default: the number of cores)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="a Dask scheduler, tcp://HOST:PORT (needs .[cluster])")
    swp.add_argument("--keep-logs", action="store_true",
                     help="also write each case's log.npz")
    swp.set_defaults(func=_sweep)

    dia = sub.add_parser("diagram", help="render the closed-loop diagram (DOT, SVG, PNG)")
    dia.add_argument("--out", default="diagrams", help="output folder")
    dia.set_defaults(func=_diagram)


def _add_tool_commands(sub) -> None:
    """``authors-extract``, ``validate``, ``model``, ``scenario-reference``,
    ``export`` and ``info``."""
    ext = sub.add_parser("authors-extract", help="the authors' real-robot stand-up "
                         "logs (.mat), downsampled with their configurations")
    ext.add_argument("logs", nargs="+", help="the authors' .mat logs")
    ext.add_argument("--out", required=True, type=Path, help="the extract's folder")
    ext.add_argument("--every", type=int, default=5, help="keep every N-th sample")
    ext.set_defaults(func=_authors_extract)
    val = sub.add_parser("validate", help="the authors' real-robot stand-up logs run "
                         "again in simulation and compared (validation.json, .png)")
    val.add_argument("logs", nargs="+", help="the authors' .mat logs, or extract folders "
                     "(trajadv authors-extract)")
    val.add_argument("--out", required=True, type=Path, help="output folder")
    val.set_defaults(func=_validate)
    mod = sub.add_parser("model", help="regenerate a robot's model in models/ "
                                       "from icub-models")
    mod.add_argument("--out", default="models", help="output folder")
    mod.add_argument("--robot", default="leg",
                     help="a robot with a model of its own: leg, arm or icub "
                          "(the whole body; default: leg)")
    mod.add_argument("--source", default=None,
                     help="the icub-models robot it is taken from (default: "
                          "iCubGazeboV2_5 for leg and arm, iCubGenova04 for icub)")
    mod.set_defaults(func=_model)

    ref = sub.add_parser("scenario-reference",
                         help="every scenario key, its unit, default and range "
                              "(the docs/scenario.md table)")
    ref.add_argument("--out", default=None,
                     help="file to write (default: print it)")
    ref.add_argument("--plugin", action="append", default=[], metavar="MODULE",
                     help="a module to import first, as a scenario's plugins: "
                          "its laws' settings and controllers' sections are "
                          "listed too (repeatable)")
    ref.set_defaults(func=_scenario_reference, out_is_file=True)

    exp = sub.add_parser("export", help="a run's log.npz as a MATLAB .mat file "
                                        "or one CSV")
    exp.add_argument("run_dir", metavar="RUN_DIR",
                     help="a run's folder (trajadv run, reproduce, compare, or a "
                          "case of sweep --keep-logs)")
    exp.add_argument("--format", required=True, choices=["mat", "csv"],
                     help="mat: one variable per log field (needs .[export]); "
                          "csv: one column per component")
    exp.add_argument("--out", default=None, metavar="FILE",
                     help="file to write (default: RUN_DIR/log.mat or log.csv)")
    exp.set_defaults(func=_export, out_is_file=True)

    info = sub.add_parser("info", help="summarize the plant at its home posture")
    info.add_argument("--robot", default="leg", help="leg or arm (default: leg)")
    info.set_defaults(func=_info)


def _check_options(args) -> None:
    """What the command line alone can show wrong, before any work."""
    from ..common.output import check_output_dir, check_output_file
    from ..common.processes import check_jobs

    if getattr(args, "jobs", None) is not None:
        check_jobs(args.jobs)
    if getattr(args, "out", None) is not None:
        check = check_output_file if getattr(args, "out_is_file", False) \
            else check_output_dir
        check(args.out, "--out")


def main(argv: list[str] | None = None) -> int:
    # The handlers first: a signal during the imports and the build below
    # ends the command as one at any later time does.
    from ..common.interrupts import Interrupted, interrupts_raise, received

    with interrupts_raise():
        try:
            return _main(argv)
        except Interrupted as e:
            return _interrupted(argv, e)
        except Exception:
            interrupt = received()  # the signal's exception, converted on its way
            if interrupt is None:
                raise
            return _interrupted(argv, interrupt)


def _main(argv: list[str] | None) -> int:
    from ..common.errors import InputError
    from ..common.interrupts import deferred_interrupts, received

    args = parser().parse_args(argv)
    with deferred_interrupts():
        # Drake's first module reports an exception in its C++ initialization
        # on stderr (a traceback) before passing it on: a signal waits for it.
        import pydrake.common  # noqa: F401
    try:
        _check_options(args)
        return args.func(args) or 0
    except (InputError, OSError) as e:
        if received() is not None:
            raise
        print(f"trajadv {args.command}: error: {e}", file=sys.stderr)
        return 2


def _interrupted(argv: list[str] | None, e) -> int:
    """The one line of an interrupted command; its exit code, 128 + signal."""
    words = [a for a in (sys.argv[1:] if argv is None else argv)
             if not a.startswith("-")]
    command = f"trajadv {words[0]}" if words else "trajadv"
    print(f"{command}: interrupted by {e}; nothing left half-written",
          file=sys.stderr)
    return e.exit_code


if __name__ == "__main__":
    sys.exit(main())
