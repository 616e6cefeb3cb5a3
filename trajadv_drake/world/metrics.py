"""The interaction protocol's metrics, from a run's logged arrays (``summary.json``).

Every function takes arrays sampled every control period (first axis time),
as ``log.npz`` has them; the human's wrench ``wrench_applied`` is held over
``[t_k, t_{k+1})``.

- ``hold``: the samples where the human acts (a nonzero wrench).
- ``rms_force`` and ``peak_force``: of ``||f||``, over the hold and the run.
- ``work_steps``: the human's work over each period,
  ``f_k . (p_{k+1} - p_k) + tau_k . omega_k h``, exact for the frame
  origin's path under the held force; its positive and negative parts are
  ``human_work_positive_j`` and ``human_work_negative_j``.
- ``path_deviation``: the task frame's largest distance from the undeformed
  path at the same psi.
- ``log_dimensionless_jerk``: the smoothness of the frame's motion over the
  hold, Balasubramanian, Melendez-Calderon and Burdet, "A robust and
  sensitive metric for quantifying movement smoothness", IEEE TBME 59(8),
  2012, the speed-based variant:
  ``LDLJ = -ln( (t2 - t1)^3 / v_peak^2 * int_t1^t2 |d^2 v / dt^2|^2 dt )``
  with ``v = ||pdot||`` the frame origin's speed, ``v_peak`` its largest
  value over ``[t1, t2]`` (the first and the last sample of the hold), the
  second derivative by central differences (``numpy.gradient`` twice,
  second-order at the ends too) and
  the integral by the trapezoid rule. A minimum-jerk movement gives
  ``-ln(204.8) = -5.32``; jerkier ones are more negative.
"""

from __future__ import annotations

import math

import numpy as np


def hold(wrench_applied: np.ndarray) -> np.ndarray:
    """Samples where the human's wrench is nonzero."""
    return np.any(wrench_applied != 0.0, axis=1)


def _force(wrench_applied: np.ndarray) -> np.ndarray:
    return np.linalg.norm(wrench_applied[:, :3], axis=1)


def rms_force(wrench_applied: np.ndarray) -> float:
    """The RMS of ``||f||`` over the hold, N; 0 with no human."""
    on = hold(wrench_applied)
    force = _force(wrench_applied)[on]
    return float(math.sqrt(np.mean(force**2))) if on.any() else 0.0


def peak_force(wrench_applied: np.ndarray) -> float:
    """The largest ``||f||``, N."""
    return float(_force(wrench_applied).max())


def work_steps(t: np.ndarray, x: np.ndarray, xdot: np.ndarray,
               wrench_applied: np.ndarray) -> np.ndarray:
    """The human's work over each period, J (one fewer than the samples).

    ``x`` (3, m) and ``xdot`` (6, paper order ``[linear; angular]``) the task
    frame's; ``wrench_applied`` (6, ``[force; torque]``).
    """
    force = np.einsum("ij,ij->i", wrench_applied[:-1, :3], np.diff(x, axis=0))
    torque = np.einsum("ij,ij->i", wrench_applied[:-1, 3:], xdot[:-1, 3:])
    return force + torque * np.diff(t)


def path_deviation(x: np.ndarray, x_path: np.ndarray) -> float:
    """The largest ``||x - x_path||``, m."""
    return float(np.linalg.norm(x - x_path, axis=1).max())


def log_dimensionless_jerk(t: np.ndarray, speed: np.ndarray,
                           on: np.ndarray) -> float | None:
    """LDLJ of ``speed`` over ``[t1, t2]``, the first and last samples of ``on``.

    None where it is undefined: a hold of fewer than 3 samples, or no motion.
    """
    samples = np.flatnonzero(on)
    if samples.size < 3:
        return None
    window = slice(samples[0], samples[-1] + 1)
    t, v = t[window], speed[window]
    peak = float(v.max())
    if peak <= 0.0:
        return None
    second = np.gradient(np.gradient(v, t, edge_order=2), t, edge_order=2)
    integral = float(np.trapezoid(second**2, t))
    value = (t[-1] - t[0]) ** 3 / peak**2 * integral
    return -math.log(value) if value > 0.0 else None
