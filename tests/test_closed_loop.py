"""Closed-loop checks of the paper's claims, on short simulations.

The reference starts at the foot's home position moving in +x at its largest
speed (0.0314 m/s) and keeps moving in +x until psi = 2.5 s, so a push at
t = 1 s for 0.75 s meets a reference moving in +x.
"""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.systems.framework import Diagram

from trajadv_drake.method.core.path import PathPoint, ReferencePath
from trajadv_drake.robots.icub_leg import make_leg_plant
from trajadv_drake.runs.closed_loop import build_closed_loop, simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse

PUSH = dict(start=1.0, duration=0.75)


def pushed(wrench, duration=4.0, **kwargs) -> Scenario:
    return Scenario(duration=duration, wrenches=[WrenchPulse(
        wrench=[float(w) for w in wrench], **PUSH)], **kwargs)


@pytest.fixture(scope="module")
def no_wrench():
    return simulate(Scenario(duration=20.0))


@pytest.fixture(scope="module")
def along():
    return simulate(pushed([10, 0, 0, 0, 0, 0]))


def feedthrough_edges(diagram, extra=()):
    """The same-instant dependency graph of ``diagram``, subdiagrams flattened.

    Nodes are (system, "u", i) and (system, "y", j) of leaf systems and of
    the (sub)diagrams' own ports; edges are the connections (y -> u), each
    exported port to or from what it forwards, and each leaf system's direct
    feedthrough (u -> y), plus ``extra`` ((system, i, j): pretend input i
    feeds output j through).
    """
    edges = {}

    def add(a, b):
        edges.setdefault(a, []).append(b)

    def walk(d):
        for system in d.GetSystems():
            if isinstance(system, Diagram):
                walk(system)
                continue
            for i in range(system.num_input_ports()):
                for j in range(system.num_output_ports()):
                    if system.HasDirectFeedthrough(i, j):
                        add((system, "u", i), (system, "y", j))
        for (target, i), (source, j) in d.connection_map().items():
            add((source, "y", int(j)), (target, "u", int(i)))
        for k in range(d.num_input_ports()):
            for target, i in d.GetInputPortLocators(d.get_input_port(k).get_index()):
                add((d, "u", k), (target, "u", int(i)))
        for k in range(d.num_output_ports()):
            source, j = d.get_output_port_locator(d.get_output_port(k).get_index())
            add((source, "y", int(j)), (d, "y", k))

    walk(diagram)
    for system, i, j in extra:
        add((system, "u", int(i)), (system, "y", int(j)))
    return edges


def feedthrough_cycle(diagram, extra=()):
    """A cycle of same-instant dependencies through the diagram, or None.

    This is the algebraic-loop check, done here independently of Drake's.
    """
    edges = feedthrough_edges(diagram, extra)
    state, path = {}, []

    def visit(node):
        state[node] = "open"
        path.append(node)
        for nxt in edges.get(node, ()):
            if state.get(nxt) == "open":
                return path[path.index(nxt):]
            if nxt not in state and (found := visit(nxt)):
                return found
        state[node] = "done"
        path.pop()
        return None

    for node in list(edges):
        if node not in state and (found := visit(node)):
            return found
    return None


def cycle_through(diagram, start, extra=()):
    """A dependency path from node ``start`` back to itself, or None (BFS)."""
    edges = feedthrough_edges(diagram, extra)
    parent, frontier = {}, [start]
    while frontier:
        node = frontier.pop(0)
        for nxt in edges.get(node, ()):
            if nxt == start:
                path = [node]
                while path[-1] != start:
                    path.append(parent[path[-1]])
                return path[::-1]
            if nxt not in parent:
                parent[nxt] = node
                frontier.append(nxt)
    return None


def test_diagram_has_no_algebraic_loop_and_the_delay_is_what_breaks_it():
    loop = build_closed_loop(Scenario(duration=1.0))
    assert feedthrough_cycle(loop.diagram) is None
    # The Remark's loop, literally: psi_dot from the current xdot, psi_ddot its
    # undelayed derivative, tau from the current reference, and xdot from the
    # current tau. With those feedthroughs the check finds the cycle, so the
    # check above can fail; the state outputs of advancement, psi_ddot_delay,
    # the controller's held tau and the discrete plant are what break it.
    method, plant = loop.method, loop.plant
    def index(system, name):
        return system.GetInputPort(name).get_index()
    def out(system, name):
        return system.GetOutputPort(name).get_index()
    remark = [
        (method.advancement, index(method.advancement, "xdot"),
         out(method.advancement, "psi_dot")),
        (method.psi_ddot_delay, 0, 0),
        *((method.controller, i, out(method.controller, "tau"))
          for i in range(method.controller.num_input_ports())),
        (plant, plant.get_actuation_input_port().get_index(),
         plant.get_state_output_port().get_index()),
    ]
    assert feedthrough_cycle(loop.diagram, remark) is not None
    cycle = cycle_through(loop.diagram, (method.psi_ddot_delay, "u", 0), remark)
    assert cycle is not None
    names = {node[0].get_name() for node in cycle}
    assert {"advancement", "psi_ddot_delay", "reference", "controller",
            "plant", "task_space"} <= names
    for name in ("advancement", "psi_ddot_delay"):
        assert not loop.system(name).HasAnyDirectFeedthrough(), name
    controller = method.controller
    for i in range(controller.num_input_ports()):
        assert not controller.HasDirectFeedthrough(i, out(controller, "tau"))


@pytest.mark.parametrize("sensor, human", [("ft", "scripted"),
                                           ("ideal", "scripted"),
                                           ("ft", "spring")])
def test_no_block_holds_abstract_state(sensor, human):
    """Every update is discrete: no abstract state, so no unrestricted update.

    After an unrestricted update the Simulator re-collects every system's
    witness functions and every state-dependent cache is invalidated (what
    Drake's RandomSource and an abstract-valued ZeroOrderHold would bring
    each period), and nothing but a Python call per physics step would run
    between control steps.
    """
    from trajadv_drake.runs.scenario import HumanConfig, SensorConfig

    loop = build_closed_loop(Scenario(sensor=SensorConfig(kind=sensor),
                                      human=HumanConfig(model=human)))
    context = loop.diagram.CreateDefaultContext()
    assert context.num_abstract_states() == 0
    assert context.num_continuous_states() == 0
    assert context.num_discrete_state_groups() > 0


def test_no_wrench_keeps_psi_equal_to_t_and_tracks(no_wrench):
    t = no_wrench["t"]
    assert t[-1] == pytest.approx(20.0)
    # psi is a sum of 2000 steps of 10 ms: its rounding error is ~1e-13.
    assert np.abs(no_wrench["psi"] - t).max() < 1e-9
    assert np.all(no_wrench["psi_dot"] == 1.0)
    # The loop starts on the reference, so there is no start transient; the
    # error comes from the torque held over each 10 ms control period.
    assert no_wrench.tracking_error().max() < 1e-3
    # And the foot really moved along the sinusoid.
    assert np.ptp(no_wrench["x"][:, 0]) == pytest.approx(0.1, rel=0.01)


def test_push_along_the_motion_advances_and_the_lead_stays(along):
    t, lead = along["t"], along["psi"] - along["t"]
    end = t >= PUSH["start"] + PUSH["duration"]
    assert lead[~end].min() > -1e-9  # psi never falls behind t
    assert lead[end][0] > 0.1
    # After the push psi_dot returns to 1, so the lead it gained stays.
    assert np.ptp(lead[end]) < 1e-9
    assert np.all(along["psi_dot"][end] == 1.0)


# The rejected push's tracking error: the controller cancels the wrench of the
# sensor's last sample, one control period old, so the part it misses grows
# with the period: under 1 mm at 1 kHz, ~1.3 mm at the authors' 10 ms (the
# paper calls the error under an agnostic push "of low order"). 3 mm is 6 %
# of the path's amplitude and a fifth of an assistive push's 16 mm.
REJECTED_ERROR_M = {0.01: 3e-3, 0.001: 1e-3}


@pytest.mark.parametrize("wrench, period", [
    ([-10, 0, 0, 0, 0, 0], 0.01), ([0, 10, 0, 0, 0, 0], 0.01),
    ([0, -10, 0, 0, 0, 0], 0.01), ([0, 0, 10, 0, 0, 0], 0.01),
    ([-10, 0, 0, 0, 0, 0], 0.001)],
    ids=["against", "left", "right", "up", "against-1kHz"])
def test_push_against_or_across_the_motion_does_not_advance(wrench, period):
    log = simulate(pushed(wrench, control_period=period))
    assert abs(log.summary()["advancement_s"]) < 1e-3
    assert np.all(log["psi_dot"] == 1.0)
    # Rejected: the foot stays on the reference within a few mm.
    assert log.tracking_error().max() < REJECTED_ERROR_M[period]


@pytest.mark.parametrize("force", [10.0, 200.0])
def test_psi_dot_stays_in_bounds_and_logs_are_finite(force):
    log = simulate(pushed([force, 0, 0, 0, 0, 0], duration=3.0))
    psi_dot = log["psi_dot"]
    assert psi_dot.min() >= 1.0
    assert psi_dot.max() <= log.scenario.psi_dot_upper
    for name, array in log.arrays.items():
        assert np.all(np.isfinite(array)), name


def test_a_lower_psi_dot_upper_caps_advancement(along):
    capped = simulate(pushed([10, 0, 0, 0, 0, 0], psi_dot_upper=2.0))
    assert capped["psi_dot"].max() <= 2.0
    assert 0 < capped.summary()["advancement_s"] < along.summary()["advancement_s"]


def test_same_scenario_gives_identical_logs():
    scenario = pushed([10, 0, 0, 0, 0, 0], duration=2.0)
    first, second = simulate(scenario), simulate(scenario)
    assert first.arrays.keys() == second.arrays.keys()
    for name in first.arrays:
        np.testing.assert_array_equal(first[name], second[name], err_msg=name)


def test_log_contract(along):
    n = len(along["t"])
    nv = 6
    shapes = {"t": (n,), "psi": (n,), "psi_dot": (n,), "psi_ddot": (n,),
              "x": (n, 3), "x_d": (n, 3), "xdot": (n, 6), "xdot_d": (n, 6),
              "wrench_applied": (n, 6), "wrench_measured": (n, 6),
              "alpha": (n,), "correction": (n, 6), "tau": (n, nv),
              "q": (n, nv), "v": (n, nv), "lyapunov": (n,)}
    for name, shape in shapes.items():
        assert along[name].shape == shape, name
    # One sample per control period (10 ms), not per 1 ms physics step.
    np.testing.assert_allclose(np.diff(along["t"]), 1e-2, atol=1e-12)
    # User-facing 6-vectors are [linear; angular]: the +x push is column 0.
    assert along["wrench_applied"][:, 0].max() == pytest.approx(10.0, rel=1e-3)
    assert np.all(along["wrench_applied"][:, 1:] == 0.0)
    # The reference moves along x only, so xdot_d has only a vx component.
    assert np.all(along["xdot_d"][:, 1:] == 0.0)


def test_meshcat_shows_every_link_of_the_leg():
    from pydrake.geometry import Meshcat

    meshcat = Meshcat()  # serves on localhost only
    log = simulate(Scenario(duration=0.05), meshcat=meshcat)
    assert len(log["t"]) == 6  # t = 0, 0.01, ..., 0.05
    for link in ("root_link", "r_upper_leg", "r_lower_leg", "r_foot"):
        assert meshcat.HasPath(f"/drake/illustration/icub_right_leg/{link}"), link


class TiltingCircle(ReferencePath):
    """A 3D path with an orientation profile: a 2 cm circle in the y-z plane
    while the foot yaws by up to 0.1 rad, starting at rest at the given pose."""

    def __init__(self, position, rotation):
        self._p0, self._R0 = np.asarray(position), np.asarray(rotation)

    def evaluate(self, psi):
        # s(psi) eases in from rest: s = psi^3 / (1 + psi^2), so d_psi x_d(0) = 0.
        s = psi**3 / (1 + psi**2)
        ds = (3 * psi**2 + psi**4) / (1 + psi**2) ** 2
        dds = (6 * psi - 2 * psi**3) / (1 + psi**2) ** 3
        r, w, yaw_max = 0.02, 2.0, 0.1
        c, si = np.cos(w * s), np.sin(w * s)
        offset = r * np.array([0.0, c - 1.0, si])
        d_offset = r * w * np.array([0.0, -si, c])
        dd_offset = -r * w**2 * np.array([0.0, c, si])
        yaw = yaw_max * si
        d_yaw, dd_yaw = yaw_max * w * c, -yaw_max * w**2 * si
        R = RotationMatrix.MakeZRotation(yaw).matrix() @ self._R0
        d_psi = np.concatenate([[0, 0, d_yaw * ds], d_offset * ds])
        d_psi2 = np.concatenate([[0, 0, dd_yaw * ds**2 + d_yaw * dds],
                                 dd_offset * ds**2 + d_offset * dds])
        return PathPoint(self._p0 + offset, RotationMatrix(R).ToQuaternion().wxyz(),
                         d_psi, d_psi2)


def test_a_new_path_needs_no_system_change_and_is_tracked_in_pose():
    scenario = Scenario(duration=4.0)
    plant = make_leg_plant()
    context = plant.CreateDefaultContext()
    X_WF = plant.GetFrameByName("r_foot").CalcPoseInWorld(context)
    path = TiltingCircle(X_WF.translation(), X_WF.rotation().matrix())
    log = simulate(scenario, path=path)
    # The foot went around: 4 cm across in y and z, and turned.
    assert np.ptp(log["x"][:, 1]) > 0.03 and np.ptp(log["x"][:, 2]) > 0.03
    # Position and orientation both tracked to well under a millimetre and a
    # milliradian: the same controller, now with a moving orientation.
    assert log.tracking_error().max() < 1e-3
    q_final = log["q"][-1]
    plant.SetPositions(context, q_final)
    R_final = plant.GetFrameByName("r_foot").CalcPoseInWorld(context).rotation()
    R_d = RotationMatrix(Quaternion(path.evaluate(log["psi"][-1]).quaternion))
    assert R_d.InvertAndCompose(R_final).ToAngleAxis().angle() < 1e-3
    assert abs(RollPitchYaw(R_d.multiply(X_WF.rotation().inverse())).yaw_angle()) > 0.05
