"""The closed loop's pictures: the Diagrams of docs/design.md, their edges, the
committed copies, and a shape a person can read."""

import re
import struct
from pathlib import Path

import pytest

from trajadv_drake.apps.render import INPUTS, OUTPUTS, PICTURES, graphviz_text, render_diagram
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.scenario import Scenario

DIAGRAMS = Path(__file__).resolve().parents[1] / "diagrams"
# docs/design.md's closed loop, (source, output port, target, input port),
# each in the Diagram that holds it.
EDGES = {
    "closed_loop": {
        ("station", "plant_state", "trajectory_advancement", "plant_state"),
        ("station", "wrench_measured", "trajectory_advancement", "wrench_measured"),
        ("trajectory_advancement", "tau", "station", "actuation"),
    },
    "station": {
        ("human", "wrench", "human_hold", "u"),
        ("human_hold", "y", "human_force", "wrench"),
        ("human_force", "applied_spatial_force", "plant", "applied_spatial_force"),
        ("plant", "reaction_forces", "ft_sensor", "reaction_forces"),
        ("ft_sensor", "wrench", "ft_inputs", "u0"),
        ("ft_noise", "output", "ft_inputs", "u1"),
        ("ft_inputs", "y0", "ft_reading", "u0"),
        ("ft_reading", "y0", OUTPUTS, "wrench_measured"),
        ("human_hold", "y", OUTPUTS, "wrench_applied"),
        ("plant", "state", OUTPUTS, "plant_state"),
        (INPUTS, "actuation", "plant", "actuation"),
    },
    "method": {
        (INPUTS, "plant_state", "task_space", "plant_state"),
        ("task_space", "twist", "advancement", "xdot"),
        ("reference", "d_psi_x_d", "advancement", "d_psi_x_d"),
        ("advancement", "psi_dot", "psi_ddot_delay", "u"),
        ("advancement", "psi", "reference", "psi"),
        ("advancement", "psi_dot", "reference", "psi_dot"),
        ("psi_ddot_delay", "dudt", "reference", "psi_ddot"),
        ("task_space", "task_terms", "classifier", "task_terms"),
        ("reference", "xdot_d", "classifier", "xdot_d"),
        ("task_space", "task_terms", "controller", "task_terms"),
        ("reference", "x_d", "controller", "x_d"),
        ("reference", "xdot_d", "controller", "xdot_d"),
        ("reference", "xddot_d", "controller", "xddot_d"),
        ("classifier", "correction", "controller", "correction"),
        ("classifier", "correction", "advancement", "correction"),
        # One input for the measured wrench, read by both consumers.
        (INPUTS, "wrench_measured", "classifier", "wrench_measured"),
        (INPUTS, "wrench_measured", "controller", "wrench_measured"),
        ("controller", "tau", OUTPUTS, "tau"),
    },
}
DOT_EDGE = re.compile(r'^"(\w+)":"y_(\w+)":e -> "(\w+)":"u_(\w+)":w;$', re.M)


@pytest.fixture(scope="module")
def loop():
    return build_closed_loop(Scenario())


def wired(diagram) -> set[tuple[str, str, str, str]]:
    """The Diagram's connections and exported ports, by name, from Drake."""
    found = {(s.get_name(), s.get_output_port(j).get_name(),
              t.get_name(), t.get_input_port(i).get_name())
             for (t, i), (s, j) in diagram.connection_map().items()}
    for k in range(diagram.num_input_ports()):
        port = diagram.get_input_port(k)
        found |= {(INPUTS, port.get_name(), t.get_name(), t.get_input_port(i).get_name())
                  for t, i in diagram.GetInputPortLocators(port.get_index())}
    for k in range(diagram.num_output_ports()):
        port = diagram.get_output_port(k)
        s, j = diagram.get_output_port_locator(port.get_index())
        found.add((s.get_name(), s.get_output_port(j).get_name(), OUTPUTS, port.get_name()))
    return found


@pytest.mark.parametrize("stem", PICTURES)
def test_each_picture_shows_exactly_its_diagram_s_signals(loop, stem):
    diagram = PICTURES[stem](loop)
    dot = graphviz_text(diagram, stem)
    connected = wired(diagram)
    assert EDGES[stem] <= connected, EDGES[stem] - connected
    assert set(DOT_EDGE.findall(dot)) == connected
    for system in diagram.GetSystems():
        assert f'"{system.get_name()}" [label=' in dot, system.get_name()
    # No memory addresses or Drake system ids, which change from run to run.
    assert not re.search(r"@[0-9a-f]{8}|\bs\d+\b", dot)


def test_no_unused_plant_port_is_drawn(loop):
    dot = graphviz_text(loop.station.diagram, "station")
    plant = dot[dot.index('"plant" [label='):]
    plant = plant[:plant.index("\n")]
    shown = set(re.findall(r'PORT="[uy]_(\w+)"', plant))
    used = {p for s, p, t, q in wired(loop.station.diagram) if s == "plant"} | {
        q for s, p, t, q in wired(loop.station.diagram) if t == "plant"}
    assert shown == used
    assert "contact_results" not in shown and "WorldModelInstance_state" not in shown


def png_size(path: Path) -> tuple[int, int]:
    width, height = struct.unpack(">II", path.read_bytes()[16:24])
    return width, height


def test_pictures_are_reproducible_current_and_readable(loop, tmp_path):
    written = render_diagram(tmp_path / "diagrams")
    # A second build in this process has new system ids; the text must not.
    again = build_closed_loop(Scenario())
    for stem, diagram_of in PICTURES.items():
        dot = (tmp_path / "diagrams" / f"{stem}.dot").read_text()
        assert graphviz_text(diagram_of(again), stem) == dot
        assert (DIAGRAMS / f"{stem}.dot").read_text() == dot, (
            f"diagrams/{stem}.dot is stale: run `trajadv diagram --out diagrams/`")
    for png in (p for p in written if p.suffix == ".png"):
        width, height = png_size(png)
        assert width <= 3.5 * height, (png.name, width, height)
    assert {p.suffix for p in written} == {".dot", ".svg", ".png"}


def test_without_dot_the_dot_files_are_still_written(monkeypatch, capsys, tmp_path):
    monkeypatch.setenv("PATH", "")  # pydot runs `dot` through PATH
    out = tmp_path / "out"
    written = render_diagram(out)
    assert written == [out / f"{stem}.dot" for stem in PICTURES]
    assert sorted(p.name for p in out.iterdir()) == sorted(f"{s}.dot" for s in PICTURES)
    assert written[0].read_text().startswith("digraph closed_loop {")
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "apt-get install graphviz" in err
    assert not list(tmp_path.glob(".out.*"))  # the temporary folder is gone
