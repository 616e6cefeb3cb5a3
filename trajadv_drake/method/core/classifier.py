"""The helpful-wrench classifier (METHOD, Interaction Exploitation).

``Omega f`` is the task acceleration that the measured wrench ``f`` causes,
with ``Omega = J M^-1 J_c^T``. Its component along the desired velocity is
``alpha = xdot_d^T Omega f / ||xdot_d||``; the *correction wrench* is
``alpha xdot_d / ||xdot_d||`` when ``alpha > 0`` (assistive), else zero
(agnostic). The wrench is measured at the task frame (its origin with world
orientation), so ``J_c = J``.

A measured wrench is never exactly zero: sensor noise, and the cross-coupling
of ``Omega`` (a sideways push accelerates the frame slightly along the path),
give small positive alphas. The paper "tunes out" such noisy wrenches; here
two dead bands do, and the correction is ``c(alpha) xdot_d / ||xdot_d||`` with

``c(alpha) = max{0, alpha - b^2 / alpha - alpha_min}`` for ``alpha > 0``,

zero otherwise. It is continuous in alpha; ``b = alpha_min = 0`` is the
paper's classifier.

- ``alpha_min`` (m/s^2) is a soft dead band, a floor for the cross-coupling:
  with ``b = 0``, ``c = alpha - alpha_min`` above it.
- ``b`` (``noise_band``) follows the noise the sensor states: ``b = k
  sigma_alpha``, ``k = NOISE_SIGMAS``, with ``sigma_alpha`` the standard
  deviation of the alpha that the reading's noise ``n`` gives through
  ``Omega``. With ``n`` independent per axis of standard deviation ``s_i``,
  ``alpha = u^T Omega (f + n)`` (``u`` the unit desired direction) has the
  noise ``u^T Omega n``, of variance ``sum_i (Omega^T u)_i^2 s_i^2``, so
  ``sigma_alpha = ||s * (Omega^T u)||``. ``alpha - b^2 / alpha`` (for
  ``alpha > b``, else 0) is the non-negative garrote (Breiman 1995; Gao
  1998, wavelet denoising): an alpha within the noise gives nothing, one
  well above it nearly all of itself, where a soft dead band (``alpha - b``)
  would take ``b`` off every push. Every sample of the reading is tested
  against ``b``, so its width in standard deviations is the same whatever
  the sample rate.

Only the rows the task constrains count (``rows``, the task's mask,
``task.task_rows``): ``xdot_d`` and ``Omega f`` are taken with the other
rows zero, so a push along an unconstrained row is no push, and the
correction is zero there.

Two-sided (``two_sided=True``, for two-sided advancement and phase stopping,
``MethodSettings.lets_hindering_through``): a hindering push along the path
is let through like a helpful one, mirrored: for ``alpha < 0`` the
correction is ``-c(|alpha|) xdot_d / ||xdot_d||`` (against the motion), so
the person can hold the frame back, past the same two dead bands.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from ...common.errors import InputError
from ..tasks.task import TaskTerms
from .config import MethodSettings

NOT_CONNECTED = ("wrench_measured_input is not connected: connect the measured "
                 "wrench ([torque; force] at the task frame, 6) to it")

# The noise band's width in standard deviations of alpha's noise. A
# Gaussian exceeds 4 sigma on one side in 1 sample of 31,600: the gate opens
# on noise about once in 5 min at 100 Hz and twice a minute at 1 kHz, each
# time by a small fraction of sigma.
NOISE_SIGMAS = 4.0


def noise_band(Omega: np.ndarray, direction: np.ndarray,
               noise_std: np.ndarray | None) -> float:
    """``b = NOISE_SIGMAS ||s * (Omega^T u)||``, 0 without a stated noise.

    ``direction`` is ``u``, the unit desired direction; ``noise_std`` is
    ``s``, the reading's noise per axis (6, ``[torque; force]``), or None.
    """
    if noise_std is None:
        return 0.0
    return NOISE_SIGMAS * math.sqrt(
        float(np.square(noise_std * (Omega.T @ direction)).sum()))


def classify(omega_f: np.ndarray, xdot_d: np.ndarray, alpha_min: float = 0.0,
             two_sided: bool = False, *, Omega: np.ndarray | None = None,
             noise_std: np.ndarray | None = None) -> tuple[float, np.ndarray]:
    """``(alpha, correction)`` from ``Omega f`` and ``xdot_d``.

    ``c(alpha)`` of the module docstring, with ``b = noise_band(Omega, u,
    noise_std)`` (0 without ``noise_std``).
    Both are zero when ``||xdot_d|| = 0``: there is no desired direction;
    and when ``Omega f`` is not finite: a sensor dropout, no push.
    """
    speed = math.sqrt(xdot_d @ xdot_d)
    if speed == 0.0:
        return 0.0, np.zeros(omega_f.shape)
    direction = xdot_d / speed
    alpha = float(direction @ omega_f)  # not finite if Omega f is not
    if not math.isfinite(alpha):
        return 0.0, np.zeros(omega_f.shape)
    size = abs(alpha)
    if size > alpha_min and (alpha > 0.0 or two_sided):  # c > 0 needs it, whatever b
        band = noise_band(Omega, direction, noise_std)
        magnitude = size - alpha_min - band * band / size
        if magnitude > 0.0:
            return alpha, math.copysign(magnitude, alpha) * direction
    return alpha, np.zeros(omega_f.shape)


class Classifier(LeafSystem):
    """Splits the measured wrench's acceleration ``Omega f`` into helpful and not.

    ``wrench_measured`` (``k``: 6 per interaction frame) is ``[torque;
    force]`` at the task's interaction frames' origins, world orientation
    (NaN, a sensor dropout: no push); ``xdot_d`` and ``correction`` (6) are
    ``[angular; linear]``; ``alpha`` (1) is in m/s^2 (or rad/s^2).
    ``omega_f`` (6, ``[angular; linear]``) is ``Omega f`` itself, for the
    authors' advancement law. ``task_terms`` is ``task_space``'s output.
    ``alpha`` and ``correction`` share one cache entry: ``classify`` runs
    once per step for both.

    Its settings are numeric parameters of the Context (``set_parameters``):
    ``alpha_min``, ``two_sided`` and ``noise_std`` (``k``, ``[torque;
    force]`` per interaction frame, N m and N), the reading's stated noise
    per axis, which sets the noise band (``noise_band``); zero: the dead band
    is ``alpha_min`` alone. ``rows`` (default all six) are the task's: the
    other rows of ``xdot_d`` and ``Omega f`` (``omega_f`` too) are zeroed.

    .. pydrake_system::

        name: classifier
        input_ports:
        - task_terms
        - wrench_measured
        - xdot_d
        output_ports:
        - alpha
        - correction
        - omega_f
    """

    def __init__(self, *, alpha_min: float = MethodSettings().alpha_min,
                 two_sided: bool = False,
                 noise_std=None, wrench_size: int = 6, rows=range(6)):
        super().__init__()
        self._size = wrench_size
        kept = np.isin(np.arange(6), rows)
        # None: every row counts, and nothing is masked per step.
        self._kept = None if kept.all() else kept.astype(float)
        self._terms = self.DeclareAbstractInputPort(
            "task_terms", AbstractValue.Make(TaskTerms()))
        self._wrench = self.DeclareVectorInputPort("wrench_measured", wrench_size)
        self._xdot_d = self.DeclareVectorInputPort("xdot_d", 6)
        self._parameters = self.DeclareNumericParameter(BasicVector(
            self._vector(alpha_min, two_sided, noise_std)))
        self._classification = self.DeclareCacheEntry(
            "classification", ValueProducer(
                allocate=AbstractValue.Make((0.0, np.zeros(6))).Clone,
                calc=self._calc_classification),
            prerequisites_of_calc={self.all_input_ports_ticket(),
                                   self.all_parameters_ticket()})
        self.DeclareVectorOutputPort(
            "alpha", 1, self._calc_alpha,
            prerequisites_of_calc={self._classification.ticket()})
        self.DeclareVectorOutputPort(
            "correction", 6, self._calc_correction,
            prerequisites_of_calc={self._classification.ticket()})
        self.DeclareVectorOutputPort(
            "omega_f", 6, self._calc_omega_f,
            prerequisites_of_calc={self._terms.ticket(), self._wrench.ticket()})
        self.DeclareInitializationPublishEvent(self._check_connected)

    def _vector(self, alpha_min: float, two_sided: bool, noise_std) -> np.ndarray:
        """``[alpha_min; two_sided; any noise; noise_std]``."""
        noise = (np.zeros(self._size) if noise_std is None
                 else np.asarray(noise_std, dtype=float))
        if noise.shape != (self._size,):
            raise InputError(f"classifier: noise_std must have {self._size} "
                             f"values, got {noise.shape[0] if noise.ndim else 1}")
        return np.concatenate([[alpha_min, float(two_sided), float(noise.any())],
                               noise])

    def set_parameters(self, context, *, alpha_min: float, two_sided: bool,
                       noise_std=None) -> None:
        """Sets the dead band, the sides and the stated noise in ``context``."""
        context.get_mutable_numeric_parameter(self._parameters) \
            .SetFromVector(self._vector(alpha_min, two_sided, noise_std))

    def _check_connected(self, context):
        """At the simulation's start: the measured wrench must be connected
        (else every step would raise deep in Drake's port evaluation)."""
        if not self._wrench.HasValue(context):
            raise InputError(NOT_CONNECTED)

    def _calc_classification(self, context, value):
        terms: TaskTerms = self._terms.Eval(context)
        p = context.get_numeric_parameter(self._parameters).get_value()
        omega_f = terms.Omega @ self._wrench.Eval(context)
        xdot_d = self._xdot_d.Eval(context)
        if self._kept is not None:  # zero the rows the task does not constrain
            omega_f, xdot_d = omega_f * self._kept, xdot_d * self._kept
        value.set_value(classify(
            omega_f, xdot_d, float(p[0]), p[1] != 0.0, Omega=terms.Omega,
            noise_std=p[3:] if p[2] != 0.0 else None))

    def _calc_alpha(self, context, output):
        output.SetAtIndex(0, self._classification.Eval(context)[0])

    def _calc_correction(self, context, output):
        output.SetFromVector(self._classification.Eval(context)[1])

    def _calc_omega_f(self, context, output):
        terms: TaskTerms = self._terms.Eval(context)
        omega_f = terms.Omega @ self._wrench.Eval(context)
        output.SetFromVector(omega_f if self._kept is None
                             else omega_f * self._kept)
