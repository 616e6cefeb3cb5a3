"""Property test: random human pushes never break the method's guarantees.

Hypothesis draws 1 to 3 pushes (any start in a 3 s run, 0.05 to 2 s long,
up to 50 N and 2 N m per axis). Whatever the pushes: every logged signal is
finite, ``1 <= psi_dot <= psi_dot_upper`` (eq. update-rule's clamp), psi
never decreases, and the tracking error stays within what the unsaturated
closed loop allows (``guarantees.error_bound``: the correction and the
uncancelled wrench through the critically damped error dynamics), unless a
torque saturated and the run's warnings say so.
``benchmarks/fuzz.py --n N`` runs many more of these.
"""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.studies import guarantees as fuzz

DURATION = fuzz.DURATION
force = st.floats(-fuzz.MAX_FORCE, fuzz.MAX_FORCE)
torque = st.floats(-fuzz.MAX_TORQUE, fuzz.MAX_TORQUE)
push = st.builds(
    lambda start, duration, f, t: WrenchPulse(start=start, duration=duration,
                                              wrench=[*f, *t]),
    st.floats(0.0, DURATION - 0.05), st.floats(0.05, 2.0),
    st.lists(force, min_size=3, max_size=3),
    st.lists(torque, min_size=3, max_size=3))


@settings(max_examples=6, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(pushes=st.lists(push, min_size=1, max_size=3),
       seed=st.integers(0, 2**31 - 1))
def test_random_pushes_keep_the_guarantees(pushes, seed):
    scenario = Scenario(duration=DURATION, wrenches=pushes, seed=seed)
    # The log as it is, finite or not: the assert below is the check.
    log = simulate(scenario, require_finite=False)
    for name, array in log.arrays.items():
        if name != "wrench_measured":  # NaN there is a sensor dropout (none here)
            assert np.isfinite(array).all(), name
    assert np.isfinite(log["wrench_measured"]).all()
    psi_dot = log["psi_dot"]
    assert psi_dot.min() >= 1.0 and psi_dot.max() <= scenario.psi_dot_upper
    assert np.diff(log["psi"]).min() >= 0.0
    warnings = log.summary()["warnings"]
    if log["tau_saturated"].any():
        assert any(w.startswith("torque at its limit") for w in warnings)
    else:
        assert log.tracking_error().max() <= fuzz.error_bound(log)
