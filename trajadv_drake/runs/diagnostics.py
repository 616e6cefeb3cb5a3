"""What went wrong in a run, said in one line each: ``summary.json``'s ``warnings``.

The rules read only a run's logs (the ``RunLog`` arrays and its scenario),
never the systems:

- torque saturation: any joint torque at ``controller.torque_limit``;
- tracking: ``||x - x_d||`` above the scenario's ``tracking_error_warning``;
- sensor dropouts: control steps where the F/T sensor gave no reading
  (``sensor_valid`` false), which the method treated as no push;
- unexplained advancement: psi gaining more than ``MIN_UNEXPLAINED_S`` on
  the steps with ``psi_dot > 1`` and no measured push above the sensor's
  noise within ``PUSH_WINDOW_S`` of the step. The noise band of an
  axis is ``3 noise_std + |bias|`` plus ``COMPENSATION_FLOOR``, a margin
  for the compensation's error when the robot moves hard (a push that helps
  starts advancing psi at ~0.15 N, and a 10 N push's reading passes 0.5 N
  within 0.06 s). The window covers the
  one-step delay of psi_dot and those first, weak samples of a push's
  ``sin^2`` ramp; with ``law: psi_ddot`` it extends ``RELAXATION_TIMES``
  time constants past a push, while psi_dot relaxes back to 1 (the push's
  own lead, not a drift), and a psi_dot within ``RATE_ROUNDING`` of 1 is 1
  (that law's exponential approach stops a few ulp above it). A push whose
  reading never leaves the band but that advances psi is reported too: the
  method cannot tell it from noise.
"""

from __future__ import annotations

import numpy as np

# [fx, fy, fz, tx, ty, tz] (N, N m), added to the sensor's noise band.
COMPENSATION_FLOOR = np.array([0.5, 0.5, 0.5, 0.02, 0.02, 0.02])
PUSH_WINDOW_S = 0.1
# s: less unexplained advancement is not reported. With the reproduction's
# realistic noise, a push every 20 s for an hour gave 1 or 2 such steps a
# minute, at psi_dot <= 1.05: under 1 ms each.
MIN_UNEXPLAINED_S = 0.005
# The psi_ddot law's psi_dot after a push, (psi_dot - 1) exp(-t / T): after
# 5 T, under 1 % of it is left.
RELAXATION_TIMES = 5.0
RATE_ROUNDING = 1e-12


def run_warnings(log) -> list[str]:
    """The one-line warnings of a ``RunLog``, in the order of the rules above."""
    t = log["t"]
    found = []
    flags = np.asarray(log["tau_saturated"]).reshape(len(t), -1)
    saturated = flags.any(axis=1)
    if saturated.any():
        # The limits the torques met, as the log has them (one per joint).
        met = np.abs(np.asarray(log["tau"]).reshape(len(t), -1)[flags])
        limit = (f"{met.min():g} N m" if np.ptp(met) < 1e-9
                 else f"{met.min():g} to {met.max():g} N m")
        found.append(
            f"torque at its limit ({limit}) on {saturated.sum()} of {len(t)} "
            f"control steps, first at t = {t[saturated.argmax()]:.2f} s")
    error = log.tracking_error()
    limit = log.scenario.tracking_error_warning
    if np.nanmax(error) > limit:
        worst = int(np.nanargmax(error))
        found.append(
            f"tracking error reached {error[worst] * 1e3:.1f} mm at "
            f"t = {t[worst]:.2f} s, above tracking_error_warning "
            f"({limit * 1e3:g} mm)")
    missing = ~sensor_valid(log)
    if missing.any():
        starts = np.flatnonzero(missing & ~np.concatenate([[False], missing[:-1]]))
        found.append(
            f"the F/T sensor gave no reading on {missing.sum()} control steps "
            f"in {starts.size} dropout{'s' if starts.size > 1 else ''}, the "
            f"first at t = {t[starts[0]]:.2f} s; treated as no push")
    unexplained = advancing_without_push(log)
    gain = float((log["psi_dot"][unexplained] - 1.0).sum()
                 * log.scenario.control_period)
    if gain > MIN_UNEXPLAINED_S:
        found.append(
            f"psi gained {gain * 1e3:.1f} ms on {unexplained.sum()} control "
            "steps with no measured push above the sensor's noise, the first "
            f"at t = {t[unexplained.argmax()]:.2f} s (psi_dot up to "
            f"{log['psi_dot'][unexplained].max():.2f})")
    return found


def sensor_valid(log) -> np.ndarray:
    """Per control step: the F/T sensor's reading is a number (all six axes)."""
    if "sensor_valid" in log.arrays:
        return np.asarray(log["sensor_valid"], dtype=bool)
    return np.isfinite(log["wrench_measured"]).all(axis=1)


def noise_band(sensor) -> np.ndarray:
    """Per axis (paper order), the largest reading noise and bias explain."""
    return (3.0 * np.asarray(sensor.noise_std) + np.abs(sensor.bias)
            + COMPENSATION_FLOOR)


def advancing_without_push(log) -> np.ndarray:
    """Per control step: psi_dot > 1 and no push seen within the window."""
    wrench = np.nan_to_num(log["wrench_measured"], nan=0.0)
    band = np.tile(noise_band(log.scenario.sensor), wrench.shape[1] // 6)  # 6 per frame
    seen = (np.abs(wrench) > band).any(axis=1)
    t = log["t"]
    scenario = log.scenario
    half = int(round(PUSH_WINDOW_S / scenario.control_period))
    after = half + (int(round(RELAXATION_TIMES * scenario.psi_ddot_time_constant
                              / scenario.control_period))
                    if scenario.law == "psi_ddot" else 0)
    # Any push seen in [k - after, k + half]: a running count over the window.
    counts = np.concatenate([[0], np.cumsum(seen)])
    k = np.arange(len(t))
    near = counts[np.minimum(k + half + 1, len(t))] - counts[np.maximum(k - after, 0)]
    return (log["psi_dot"] > 1.0 + RATE_ROUNDING) & (near == 0)
