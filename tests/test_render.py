"""The rendered closed loop: its systems, docs/design.md's edges, the committed DOT."""

import re
from pathlib import Path

import pytest

from trajadv_drake.apps.render import STEM, graphviz_text, node_ids, render_diagram
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.run_log import LOGGING
from trajadv_drake.runs.scenario import Scenario

COMMITTED = Path(__file__).resolve().parents[1] / "diagrams" / f"{STEM}.dot"
SYSTEMS = ("plant", "human", "human_hold", "human_force", "ft_sensor", "ft_noise",
           "ft_inputs", "ft_reading", "task_space", "advancement",
           "psi_ddot_delay", "reference", "classifier", "controller",
           "tau_hold", "wrench_measured")
# docs/design.md's closed loop, (source, output port, target, input port).
EDGES = {
    ("human", "wrench", "human_hold", "u"),
    ("human_hold", "y", "human_force", "wrench"),
    ("human_force", "applied_spatial_force", "plant", "applied_spatial_force"),
    ("plant", "reaction_forces", "ft_sensor", "reaction_forces"),
    ("ft_sensor", "wrench", "ft_inputs", "u0"),
    ("ft_noise", "output", "ft_inputs", "u1"),
    ("ft_inputs", "y0", "ft_reading", "u0"),
    ("ft_reading", "y0", "wrench_measured", "u"),
    ("plant", "state", "task_space", "plant_state"),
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
    ("controller", "tau", "tau_hold", "u"),
    ("tau_hold", "y", "plant", "actuation"),
}
DOT_EDGE = re.compile(r"^(\w+):y(\d+):e -> (\w+):u(\d+):w$", re.M)


@pytest.fixture(scope="module")
def diagram():
    return build_closed_loop(Scenario()).diagram


@pytest.fixture(scope="module")
def dot(diagram):
    return graphviz_text(diagram)


def connections(diagram) -> set[tuple[str, str, str, str]]:
    """Every port-to-port connection, loggers left out, by name."""
    found = set()
    for (target, i), (source, j) in diagram.connection_map().items():
        if target.get_name() in LOGGING:
            continue
        found.add((source.get_name(), source.get_output_port(j).get_name(),
                   target.get_name(), target.get_input_port(i).get_name()))
    return found


def dot_edges(dot: str, diagram) -> set[tuple[str, str, str, str]]:
    """The DOT's edges, with node ids and port indices turned back into names."""
    system_of = {node: name for name, node in node_ids(diagram).items()}

    def system(node: str):
        return diagram.GetSubsystemByName(
            system_of[re.sub(r"_(in|out)$", "", node)])

    found = set()
    for source, j, target, i in DOT_EDGE.findall(dot):
        s, t = system(source), system(target)
        found.add((s.get_name(), s.get_output_port(int(j)).get_name(),
                   t.get_name(), t.get_input_port(int(i)).get_name()))
    return found


def test_dot_has_the_systems_and_no_loggers(diagram, dot):
    ids = node_ids(diagram)
    for name in SYSTEMS:
        assert f"name={name}\n" in dot, name
        assert re.search(rf"^{ids[name]}(_in|_out)? \[", dot, re.M), name
    assert "VectorLogSink" not in dot
    for name in LOGGING:
        assert f"name={name}\n" not in dot, name
    # No memory addresses or Drake system ids, which change from run to run.
    assert not re.search(r"@[0-9a-f]{8}|^s\d+|_\d+ \{", dot, re.M)


def test_design_edges_are_port_to_port_connections(diagram, dot):
    wired = connections(diagram)
    assert EDGES <= wired, EDGES - wired
    # Both consumers of wrench_measured read the one input's fan-out, which
    # the sensor (fed by the plant's reaction forces) drives.
    measured = {(s, out, t) for s, out, t, port in wired
                if port == "wrench_measured"}
    assert measured == {("wrench_measured", "y", "classifier"),
                        ("wrench_measured", "y", "controller")}
    # The picture shows exactly the diagram's connections.
    assert dot_edges(dot, diagram) == wired


def test_dot_is_reproducible_and_committed_copy_is_current(dot, tmp_path):
    # A second build in this process has new system ids; the text must not.
    assert graphviz_text(build_closed_loop(Scenario()).diagram) == dot
    written = render_diagram(tmp_path / "diagrams")
    assert written[0] == tmp_path / "diagrams" / f"{STEM}.dot"
    assert written[0].read_text() == dot
    assert COMMITTED.read_text() == dot, (
        "diagrams/closed_loop.dot is stale: run `trajadv diagram --out diagrams/`")


def test_without_dot_the_dot_file_is_still_written(monkeypatch, capsys, tmp_path):
    monkeypatch.setenv("PATH", "")  # pydot runs `dot` through PATH
    out = tmp_path / "out"
    written = render_diagram(out)
    assert written == [out / f"{STEM}.dot"]
    assert sorted(p.name for p in out.iterdir()) == [f"{STEM}.dot"]
    assert written[0].read_text().startswith("digraph closed_loop {")
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "apt-get install graphviz" in err
    assert not list(tmp_path.glob(".out.*"))  # the temporary folder is gone
