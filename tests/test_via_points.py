"""Via-point paths (``reference.kind: via_points``): the spline, its psi-derivatives,
the smooth start both path kinds share, and ``time_to_goal_s``."""

import numpy as np
import pytest
from pydrake.math import RollPitchYaw, RotationMatrix

from trajadv_drake.method.core.path import Sinusoid, ViaPoints
from trajadv_drake.method.core.rotations import rotation_from_wxyz, rotation_log
from trajadv_drake.runs.closed_loop import build_closed_loop, simulate
from trajadv_drake.runs.scenario import ScenarioError, load_scenario

START = np.array([0.1, -0.2, 0.3])
R0 = RotationMatrix(RollPitchYaw(0.2, -0.1, 0.4))
POINTS = START + np.array([[0.02, 0.0, 0.01], [0.03, 0.04, 0.0], [0.0, 0.0, 0.0]])
TIMES = [1.0, 2.5, 3.0]
ROTATIONS = [RotationMatrix(RollPitchYaw(rpy)) @ R0
             for rpy in ([0.1, 0, 0], [0.1, 0.2, -0.1], [0, 0, 0])]


@pytest.fixture(params=["position", "pose"])
def path(request):
    rotations = ROTATIONS if request.param == "pose" else None
    return ViaPoints(START, R0, POINTS, TIMES, rotations)


def _R(point):
    return rotation_from_wxyz(point.quaternion)


def test_passes_through_the_points_starting_and_ending_at_rest(path):
    start = path.evaluate(0.0)
    np.testing.assert_allclose(start.position, START, atol=1e-15)
    np.testing.assert_allclose(_R(start), R0.matrix(), atol=1e-12)
    np.testing.assert_array_equal(start.d_psi, np.zeros(6))  # smooth start
    for k, (psi, p) in enumerate(zip(TIMES, POINTS)):
        point = path.evaluate(psi)
        np.testing.assert_allclose(point.position, p, atol=1e-12)
        if path._slerp is not None:
            np.testing.assert_allclose(_R(point), ROTATIONS[k].matrix(),
                                       atol=1e-12)
            # The orientation is at rest at each point.
            np.testing.assert_allclose(point.d_psi[:3], 0.0, atol=1e-12)
    end = path.evaluate(TIMES[-1])
    np.testing.assert_allclose(end.d_psi, 0.0, atol=1e-12)
    # After the goal the path holds it, at rest.
    later = path.evaluate(TIMES[-1] + 5.0)
    np.testing.assert_allclose(later.position, POINTS[-1], atol=1e-12)
    np.testing.assert_array_equal(later.d_psi, np.zeros(6))
    np.testing.assert_array_equal(later.d_psi2, np.zeros(6))
    assert path.end == TIMES[-1]


def test_psi_derivatives_are_the_finite_differences(path):
    # Central differences of the pose: the linear part of the position, the
    # angular part of log(R(psi + e) R(psi - e)^T) / 2e, and the same of the
    # first derivative for the second. O(e^2) errors: ~1e-6 here.
    e = 1e-4
    for psi in (0.3, 1.4, 2.7, 2.95):
        a, b, c = (path.evaluate(psi + s) for s in (-e, 0.0, e))
        d_linear = (c.position - a.position) / (2 * e)
        d_angular = rotation_log(_R(c) @ _R(a).T) / (2 * e)
        np.testing.assert_allclose(b.d_psi[3:], d_linear, atol=1e-6)
        np.testing.assert_allclose(b.d_psi[:3], d_angular, atol=1e-6)
        np.testing.assert_allclose(b.d_psi2, (c.d_psi - a.d_psi) / (2 * e),
                                   atol=1e-5)
    # The path does move (the checks above are not on zeros).
    assert np.abs(path.evaluate(0.5).d_psi[3:]).max() > 0.01
    if path._slerp is not None:
        assert np.abs(path.evaluate(0.5).d_psi[:3]).max() > 0.05


def test_bad_times_are_one_line_errors():
    with pytest.raises(ValueError, match="increase"):
        ViaPoints(START, R0, POINTS, [1.0, 0.5, 3.0])
    bad = {
        "reference: {kind: spiral}": "reference.kind",
        "reference: {kind: via_points}": "reference.points",
        "reference: {kind: via_points, points: [[0, 0]], times: [1]}":
            "reference.points[0]",
        "reference: {kind: via_points, points: [[0, 0, 0.01]], times: [1, 2]}":
            "reference.times",
        "reference: {kind: via_points, points: [[0, 0, 0.01], [0, 0, 0]], "
        "times: [1, 1]}": "reference.times[1]",
        "reference: {kind: via_points, points: [[0, 0, 0.01]], times: [1], "
        "orientations: [[0, 0]]}": "reference.orientations[0]",
    }
    for text, field in bad.items():
        with pytest.raises(ScenarioError, match=field.replace("[", r"\[")):
            load_scenario(data=text)


@pytest.mark.parametrize("reference", [
    "{kind: sinusoid}",
    "{kind: via_points, points: [[0.02, 0, 0.01]], times: [0.5],"
    " orientations: [[0.1, 0, 0]]}"], ids=["sinusoid", "via_points"])
def test_both_kinds_start_on_the_reference_with_no_step(reference):
    # The paper's smooth start: the frame starts at the reference's pose
    # with the reference's velocity, so xdot_d has no step at t = 0. A
    # via-point path starts at rest; the sinusoid at its top speed, which
    # the initial joint velocities give the frame.
    loop = build_closed_loop(load_scenario(data=f"reference: {reference}"))
    plant, frame = loop.plant, loop.station.frame
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, loop.initial_state)
    start = loop.path.evaluate(0.0)
    X_WF = frame.CalcPoseInWorld(context)
    np.testing.assert_allclose(X_WF.translation(), start.position, atol=1e-15)
    np.testing.assert_allclose(X_WF.rotation().matrix(), _R(start), atol=1e-12)
    twist = frame.CalcSpatialVelocityInWorld(context).get_coeffs()
    np.testing.assert_allclose(twist, start.d_psi, atol=1e-12)
    if isinstance(loop.path, ViaPoints):
        np.testing.assert_array_equal(loop.initial_state[6:], np.zeros(6))
    else:
        assert isinstance(loop.path, Sinusoid)
        assert np.abs(start.d_psi).max() > 0.03  # 2 pi 0.1 Hz 5 cm


def test_time_to_goal_is_when_the_reference_reaches_its_last_point():
    # The leg's foot 2 cm forward and 1 cm up, its roll turned by 0.1 rad,
    # in psi = 0.5 s, then held. No push: psi = t, the goal at 0.5 s.
    log = simulate(load_scenario(data=(
        "duration: 1.0\nreference: {kind: via_points, points: [[0.02, 0, 0.01]],"
        " times: [0.5], orientations: [[0.1, 0, 0]]}\n")))
    summary = log.summary()
    assert summary["time_to_goal_s"] == pytest.approx(0.5, abs=1e-9)
    # The controller follows it (pose task): within 0.5 mm, at rest at the
    # goal by the end.
    assert summary["max_tracking_error_m"] < 5e-4
    np.testing.assert_allclose(log["x"][-1] - log["x"][0], [0.02, 0, 0.01],
                               atol=1e-4)
    assert np.abs(log["xdot"][-1]).max() < 1e-3
    # A sinusoid has no goal.
    assert simulate(load_scenario(data="duration: 0.1")).summary()[
        "time_to_goal_s"] is None
