"""The stand-up figure: diagrams/standup.png is what `trajadv standup-figure` makes, its
panels show what the reader needs, and `trajadv run --plot` writes it for an icub run."""

import struct
from pathlib import Path

import numpy as np
import pytest
from matplotlib.patches import Rectangle

from trajadv_drake.apps.cli import main
from trajadv_drake.robots import icub_whole_body as wb
from trajadv_drake.robots.icub_standup import DEFAULT_SCENARIO
from trajadv_drake.runs.scenario import load_scenario
from trajadv_drake.studies.standup_figure import load_run, plt, standup_figure

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "diagrams" / "standup.png"


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_the_default_scenario_is_scenarios_standup_yaml():
    assert load_scenario(data=DEFAULT_SCENARIO) == load_scenario(
        ROOT / "scenarios" / "standup.yaml")


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    """A 3 s stand-up by `trajadv run --plot`: its folder."""
    tmp = tmp_path_factory.mktemp("standup_plot")
    scenario = tmp / "standup.yaml"
    scenario.write_text("duration: 3.0\npsi_dot_upper: 1.0\nmodel: {robot: icub}\n"
                        "standup: {start: 0.3, rise_time: 2.2}\n")
    assert main(["run", str(scenario), "--out", str(tmp / "out"), "--quiet",
                 "--plot"]) == 0
    return tmp / "out"


def test_the_committed_figure_is_what_the_command_makes(tmp_path, capsys):
    assert main(["standup-figure", "--out", str(tmp_path)]) == 0
    assert capsys.readouterr().out.strip() == str(tmp_path / "standup.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["standup.png"]
    made = tmp_path / "standup.png"
    width, height = png_size(made)
    assert 1200 <= width <= 2.5 * height, (width, height)
    assert made.read_bytes() == COMMITTED.read_bytes(), (
        "diagrams/standup.png is stale: run `trajadv standup-figure --out diagrams/`")


def test_run_plot_writes_the_standup_figure(short_run):
    names = sorted(p.name for p in short_run.iterdir())
    assert names == ["log.npz", "run.png", "run.svg", "scenario.yaml", "summary.json"]
    png_size(short_run / "run.png")
    svg = (short_run / "run.svg").read_text()
    assert "<svg" in svg and "matplotlib" not in svg.split("<svg")[0].lower()


def test_the_panels_show_the_com_forces_cops_and_torques(short_run):
    arrays, summary = load_run(short_run)
    fig = standup_figure(arrays, summary)
    titles = [ax.get_title() for ax in fig.axes]
    for title in ("CoM forward (world x)", "CoM up (world z)",
                  "Normal contact forces (measured)",
                  "Left foot: centre of pressure in the sole",
                  "Right foot: centre of pressure in the sole",
                  "Leg torques (left wide and pale, right thin)"):
        assert title in titles
    by_title = dict(zip(titles, fig.axes, strict=False))
    # Every time panel marks the seat-off at the summary's time.
    assert summary["seat_off_s"] is not None
    for title in titles[:4]:
        xs = [line.get_xdata() for line in by_title[title].get_lines()
              if line.get_linestyle() == "--" and len(line.get_xdata()) == 2]
        assert any(np.allclose(x, summary["seat_off_s"]) for x in xs), title
    # The CoM and its reference are the log's.
    lines = by_title["CoM up (world z)"].get_lines()
    assert np.array_equal(lines[0].get_ydata(), arrays["com"][:, 2])
    assert np.array_equal(lines[1].get_ydata(), arrays["com_d"][:, 2])
    # The seat's load falls to zero after the seat-off; the forces add to m g seated.
    forces = {line.get_label(): line.get_ydata()
              for line in by_title["Normal contact forces (measured)"].get_lines()}
    after = arrays["t"] > summary["seat_off_s"] + 0.1
    assert np.all(forces["seat (both thighs)"][after] == 0.0)
    seated = arrays["t"] > 0.2
    seated &= arrays["t"] < 0.3
    assert np.allclose(forces["sum"][seated], 33.0617 * 9.81, rtol=0.02)
    # Each sole is drawn at its extent, and its loaded CoPs lie inside it.
    for k, side in enumerate("lr"):
        ax = by_title[f"{('Left', 'Right')[k]} foot: centre of pressure in the sole"]
        sole = [p for p in ax.patches if isinstance(p, Rectangle)
                and p.get_label() == "sole (contact spheres)"]
        assert len(sole) == 1
        (x0, x1), (y0, y1) = wb.SOLE_X, wb.sole_y(side)
        assert np.allclose(sole[0].get_xy(), (x0, y0))
        assert np.isclose(sole[0].get_width(), x1 - x0)
        assert np.isclose(sole[0].get_height(), y1 - y0)
        points = ax.collections[0].get_offsets()
        assert len(points) > 100
        assert np.all((points[:, 0] > x0) & (points[:, 0] < x1))
        assert np.all((points[:, 1] > y0) & (points[:, 1] < y1))
    # Twelve leg torques, the log's columns.
    torques = [line for line in by_title["Leg torques (left wide and pale, right thin)"].get_lines()
               if len(line.get_xdata()) == len(arrays["t"])]
    assert len(torques) == 12
    knee = wb.ACTUATED.index("l_knee")
    assert any(np.array_equal(line.get_ydata(), arrays["tau"][:, knee]) for line in torques)
    plt.close(fig)


def test_html_records_an_icub_run_without_changing_it(tmp_path):
    """``--html`` writes the stand-up's Meshcat recording beside the same run:
    the recording replays the run's log, which is bit for bit the one without."""
    scenario = tmp_path / "standup.yaml"
    # A short rise: seated, leaning, seat-off, standing within 1.5 s.
    scenario.write_text("duration: 1.5\nmodel: {robot: icub}\n"
                        "standup: {start: 0.1, rise_time: 1.2, seat_height: 0.215}\n")
    assert main(["run", str(scenario), "--out", str(tmp_path / "plain")]) == 0
    assert main(["run", str(scenario), "--out", str(tmp_path / "drawn"), "--html"]) == 0
    page = (tmp_path / "drawn" / "recording.html").read_text()
    assert page.startswith("<!DOCTYPE html>") or "<html" in page[:200]
    assert "animation" in page and len(page) > 100_000  # the meshes and the frames
    assert not (tmp_path / "plain" / "recording.html").exists()
    plain = np.load(tmp_path / "plain" / "log.npz")
    drawn = np.load(tmp_path / "drawn" / "log.npz")
    assert plain.files == drawn.files
    for key in plain.files:
        np.testing.assert_array_equal(plain[key], drawn[key], err_msg=key)


def test_standup_figure_refuses_a_scenario_that_is_not_icub(tmp_path, capsys):
    scenario = tmp_path / "leg.yaml"
    scenario.write_text("duration: 1.0\n")
    assert main(["standup-figure", str(scenario), "--out", str(tmp_path / "d")]) == 2
    err = capsys.readouterr().err
    assert "model.robot" in err and err.count("\n") == 1
    assert not (tmp_path / "d").exists()


def test_the_keyframes_are_the_runs_postures_drawn_from_the_meshes(short_run):
    """Seated, leaning, seat-off and standing, at the samples the run says; each
    a patch per visual mesh, the convex hull of its projected extreme vertices."""
    from trajadv_drake.robots import icub_seated
    from trajadv_drake.studies.standup_keyframes import (
        convex_hull,
        keyframes,
        mesh_visuals,
        support_points,
    )

    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.2, 0.7]])
    hull = convex_hull(square)
    assert sorted(map(tuple, hull)) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    inside = np.vstack([cube, 0.25 + 0.5 * np.random.default_rng(0).random((50, 3))])
    assert sorted(map(tuple, support_points(inside))) == sorted(map(tuple, cube))
    visuals = mesh_visuals(icub_seated.MODEL_FILE)
    assert len(visuals) == text_of_model().count("<visual>")
    arrays, summary = load_run(short_run)
    frames = keyframes(arrays, summary)
    assert [label for label, _ in frames] == ["seated", "leaning", "seat-off", "standing"]
    t = arrays["t"]
    assert frames[0][1] == 0 and frames[-1][1] == len(t) - 1
    assert t[frames[2][1]] == pytest.approx(summary["seat_off_s"])
    fig = standup_figure(arrays, summary)
    drawn = [ax for ax in fig.axes if ax.get_title().split(" at ")[0] in
             ("seated", "leaning", "seat-off", "standing")]
    assert len(drawn) == 4
    # One patch per visual mesh, and the seat's.
    assert all(len(ax.patches) == len(visuals) + 1 for ax in drawn)


def text_of_model() -> str:
    from trajadv_drake.robots import icub_seated

    return icub_seated.MODEL_FILE.read_text()
