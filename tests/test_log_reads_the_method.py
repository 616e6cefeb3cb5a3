"""The log is what the method computed: every computed column of ``log.npz``
equals the method's own port in the run's Context, at sampled times, in
every controller mode and under the two-sided and the authors' laws."""

import dataclasses

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from trajadv_drake.common.spatial import drake_to_paper
from trajadv_drake.runs.closed_loop import build_closed_loop, finish
from trajadv_drake.runs.scenario import Gains, Scenario, WrenchPulse
from trajadv_drake.studies.paper import REALISTIC_SENSOR

PUSH = WrenchPulse(start=0.3, duration=0.5, wrench=[10.0, 0, 0, 0, 0, 0])
BASE = Scenario(duration=1.2, wrenches=[PUSH], sensor=REALISTIC_SENSOR)
# Before, during and after the push; the deformation's window is 1 s.
TIMES = (0.2, 0.45, 0.62, 0.81, 1.1)
CASES = {
    "advancement": BASE,
    "two_sided": dataclasses.replace(BASE, psi_dot_lower=0.3),
    "authors": dataclasses.replace(BASE, law="authors"),
    "time": dataclasses.replace(BASE, controller=Gains(mode="time")),
    "impedance": dataclasses.replace(BASE, controller=Gains(mode="impedance")),
    "deformation": dataclasses.replace(BASE, controller=Gains(mode="deformation")),
}


def ports_at(loop, context) -> dict[str, np.ndarray]:
    """The method's own outputs in the run's Context, as the log names them."""
    method = loop.method

    def port(system, name):
        return system.GetOutputPort(name).Eval(system.GetMyContextFromRoot(context))

    terms = port(method.task_space, "task_terms")
    return {
        "x": terms.position, "xdot": drake_to_paper(terms.twist[None])[0],
        "x_d": port(method.diagram, "x_d")[4:],
        "xdot_d": drake_to_paper(port(method.diagram, "xdot_d")[None])[0],
        "x_path": port(method.reference, "x_d")[4:],
        "alpha": port(method.classifier, "alpha")[0],
        "correction": drake_to_paper(port(method.classifier, "correction")[None])[0],
        "lyapunov": port(method.controller, "lyapunov")[0],
        "tau": port(method.diagram, "tau"),
    }


@pytest.mark.parametrize("name", CASES)
def test_every_computed_column_is_the_method_s_port(name):
    scenario = CASES[name]
    loop = build_closed_loop(scenario)
    simulator = Simulator(loop.diagram)
    context = simulator.get_mutable_context()
    loop.start(context, scenario)
    simulator.Initialize()
    seen = {}
    for t in TIMES:
        simulator.AdvanceTo(t)  # ends with the log's sample at t
        seen[t] = {k: np.copy(v) for k, v in ports_at(loop, context).items()}
    simulator.AdvanceTo(scenario.duration)
    log = finish(loop, scenario, context)
    active = 0
    for t, expected in seen.items():
        k = int(np.flatnonzero(np.isclose(log["t"], t, atol=1e-9))[-1])
        for column, value in expected.items():
            np.testing.assert_array_equal(log[column][k], value,
                                          err_msg=f"{name}: {column} at t = {t}")
        active += bool(np.any(expected["correction"]))
    if name not in ("time", "impedance", "deformation"):
        assert active >= 2, name  # the push's correction was sampled
    if name == "deformation":  # the controller tracked the deformed trajectory
        assert np.abs(log["x_d"] - log["x_path"]).max() > 1e-3
