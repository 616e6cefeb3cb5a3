"""The trajectory-advancement law: the psi integrator (Proposition, eq. update-rule).

``Advancement`` integrates psi with one of the registered laws of ``laws``
(``law``): eq. update-rule (``paper``), the authors' model (``authors``),
the Remark's psi_ddot rule (``psi_ddot``) or phase stopping
(``phase_stopping``, which has no gate: the tracking error slows the phase
whatever the push).

A gated law applies while the classifier's correction is active, and
``psi_dot = 1`` otherwise. This is the premise of the paper's proof: the
condition ``psi_dot >= xdot^T d_psi x_d / ||d_psi x_d||^2`` (eq. sdot-condition)
is what keeps ``dV/dt <= 0`` only when ``alpha > 0``; with no correction,
``dV/dt = -xdot~^T K_D xdot~ <= 0`` already at ``psi_dot = 1``. Without the gate,
the frame's recoil after a push that overshoots a turning point reads as help
and advances psi while the reference moves against the push (see the
continuous-push scenario). ``gate=False`` gives the literal law.

With two-sided advancement (``psi_dot_lower < 1``) the gate also sets the
side: a hindering correction (against ``d_psi x_d``) gives the law's
``hindering`` rate, in ``[psi_dot_lower, 1]``, a helpful one the law clamped
to ``[1, psi_dot_upper]``, so the frame's recoil at the end of a push that
held it back does not read as a lead. Where the Proposition's premise holds
for each sign of alpha is in ``laws``.

Only the rows the task constrains count (``rows``, its mask,
``task.task_rows``): the twist, ``d_psi x_d`` and ``Omega f`` are read with
the other rows zero, and phase stopping's position error only on the
constrained linear rows, so a free row neither advances nor slows psi.

The bounds, the regularization and the law's own settings are numeric
parameters of the Context (``set_parameters``), so runs that differ only in
them share one diagram.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem

from ...common.errors import InputError
from ..tasks.task import TaskTerms
from .config import MethodSettings
from .laws import LAWS, Law, Step

DEFAULTS = MethodSettings()
# The numeric parameter's layout: the bounds and the regularization, then
# the law's own settings in the order of ``Law.settings``.
UPPER, LOWER, REGULARIZATION, OWN = 0, 1, 2, 3


class Advancement(LeafSystem):
    """Integrates psi with the chosen law once per control period.

    The state is ``[psi, psi_dot]``, starting at ``[0, 1]``. At each update,
    the law's ``psi_dot`` is computed from the task's twist ``xdot`` (6) and
    ``d_psi x_d(psi)`` (6), and for ``law="authors"`` the wrench's task
    acceleration ``omega_f`` (6, the classifier's ``Omega f``), all
    ``[angular; linear]`` (it is 1 while the gate is closed: no
    ``correction``, 6); then ``psi += h psi_dot`` (forward Euler, ``h`` the
    period). For ``law="psi_ddot"`` that value is the target of
    ``laws.psi_ddot_rate``: ``psi_dot += h psi_ddot``, then
    ``psi += h psi_dot``. For ``law="phase_stopping"`` psi_dot is
    ``laws.phase_stopping_rate`` of ``p_WF - p_WD``, from ``task_terms``
    (``task_space``'s) and ``x_d`` (7, the reference's), gate or not. Both
    outputs (1 each) read only state, so no input feeds through; an input the
    law does not use is never evaluated.

    .. pydrake_system::

        name: advancement
        input_ports:
        - xdot
        - d_psi_x_d
        - correction
        - omega_f
        - task_terms
        - x_d
        output_ports:
        - psi
        - psi_dot
    """

    def __init__(self, *, period: float, psi_dot_upper: float,
                 regularization: float, psi_dot_lower: float = DEFAULTS.psi_dot_lower,
                 gate: bool = DEFAULTS.advance_only_when_assistive,
                 law: str = DEFAULTS.law, rows=range(6), **own: float):
        """``own`` are the law's own settings by name (``law.settings``);
        an omitted setting takes its declared default (``config``'s);
        ``rows`` the task's."""
        super().__init__()
        if law not in LAWS:
            raise InputError(f"law must be one of {tuple(LAWS)}, got {law!r}")
        self._law: Law = LAWS[law]
        self._period = period
        self._gate = gate
        self._xdot = self.DeclareVectorInputPort("xdot", 6)
        self._tangent = self.DeclareVectorInputPort("d_psi_x_d", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self._omega_f = self.DeclareVectorInputPort("omega_f", 6)
        self._terms = self.DeclareAbstractInputPort(
            "task_terms", AbstractValue.Make(TaskTerms()))
        self._x_d = self.DeclareVectorInputPort("x_d", 7)
        self._ports = _Ports(self, np.isin(np.arange(6), rows))
        self._parameters = self.DeclareNumericParameter(BasicVector(
            self._vector(psi_dot_upper, psi_dot_lower, regularization, own)))
        self._psi = self.DeclareDiscreteState([0.0])
        self._psi_dot = self.DeclareDiscreteState([1.0])
        self.DeclareStateOutputPort("psi", self._psi)
        self.DeclareStateOutputPort("psi_dot", self._psi_dot)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    @property
    def law(self) -> Law:
        return self._law

    def _vector(self, upper: float, lower: float, regularization: float,
                own: dict) -> np.ndarray:
        unknown = set(own) - set(self._law.settings)
        if unknown:
            raise InputError(f"law {self._law.name!r} has no setting "
                             f"{sorted(unknown)[0]!r}")
        return np.array([upper, lower, regularization, *(
            own.get(name, declared.default)
            for name, declared in self._law.settings.items())], dtype=float)

    def set_parameters(self, context, *, psi_dot_upper: float,
                       psi_dot_lower: float, regularization: float,
                       **own: float) -> None:
        """Sets the bounds, the regularization and the law's own settings in ``context``."""
        context.get_mutable_numeric_parameter(self._parameters) \
            .SetFromVector(self._vector(psi_dot_upper, psi_dot_lower,
                                        regularization, own))

    def _update(self, context, discrete_state):
        psi = context.get_discrete_state(self._psi).GetAtIndex(0)
        parameters = context.get_numeric_parameter(
            self._parameters).get_value()
        psi_dot = self._rate(context, parameters)
        if psi_dot is None:  # the gate is closed
            psi_dot = 1.0
        if self._law.integrates_psi_ddot:
            previous = context.get_discrete_state(self._psi_dot).GetAtIndex(0)
            psi_dot = self._law.next_psi_dot(previous, psi_dot, self._period,
                                             parameters[OWN:])
        discrete_state.set_value(self._psi, [psi + self._period * psi_dot])
        discrete_state.set_value(self._psi_dot, [psi_dot])

    def _step(self, context, parameters, lower: float, upper: float) -> Step:
        return Step(self._ports, context, lower=lower, upper=upper,
                    regularization=parameters[REGULARIZATION],
                    own=parameters[OWN:])

    def _rate(self, context, parameters) -> float | None:
        """The law's psi_dot (the psi_ddot law's target); None if the gate is closed."""
        law = self._law
        lower, upper = parameters[LOWER], parameters[UPPER]
        if not law.gated:
            return law.rate(self._step(context, parameters, lower, upper))
        if not self._gate:
            return law.rate(self._step(context, parameters, lower, upper))
        correction = self._correction.Eval(context)
        if not correction.any():
            return None  # nothing else is evaluated
        # A hindering push only slows the task, a helpful one only hurries it.
        tangent = self._ports.d_psi_x_d(context)
        if correction @ tangent < 0.0:
            return law.hindering(self._step(context, parameters, lower, 1.0))
        return law.rate(self._step(context, parameters, 1.0, upper))


class _Ports:
    """The inputs a law's ``Step`` evaluates, by name, the 6-vectors with the
    rows not ``kept`` (6 booleans) zero, and ``position_error``, ``p_WF -
    p_WD`` on the kept linear rows."""

    __slots__ = ("xdot", "d_psi_x_d", "omega_f", "terms", "x_d",
                 "position_error")

    def __init__(self, system: Advancement, kept: np.ndarray):
        port = system.GetInputPort
        self.terms = port("task_terms").Eval
        self.x_d = port("x_d").Eval
        if kept.all():  # the ports' own Evals: nothing masked per step
            self.xdot = port("xdot").Eval
            self.d_psi_x_d = port("d_psi_x_d").Eval
            self.omega_f = port("omega_f").Eval
            self.position_error = self._position_error
            return
        weights = kept.astype(float)
        self.xdot, self.d_psi_x_d, self.omega_f = (
            _masked(port(name).Eval, weights)
            for name in ("xdot", "d_psi_x_d", "omega_f"))
        self.position_error = _masked(self._position_error, weights[3:])

    def _position_error(self, context) -> np.ndarray:
        return self.terms(context).position - self.x_d(context)[4:]


def _masked(evaluate, weights: np.ndarray):
    """``evaluate(context) * weights``: the rows weighted 0 read as zero."""
    return lambda context: evaluate(context) * weights
