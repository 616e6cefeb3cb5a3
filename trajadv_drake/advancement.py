"""The trajectory-advancement law: the psi integrator (Proposition, eq. update-rule).

``psi_dot = min{psi_dot_upper, max{1, xdot^T d_psi x_d / (||d_psi x_d||^2 + reg)}}``

The paper's law has ``reg = 0``. It is 0/0 at the path's turning points, where
``d_psi x_d -> 0``, so any tracking error or sensor noise there drives psi_dot
to its upper bound. The paper's real-robot runs mention "a regularization
parameter"; here it is ``reg`` (m^2 for a position path, since
``d_psi x_d`` is in m per unit psi). With the frame on the reference,
``xdot = d_psi x_d psi_dot`` and the ratio is ``psi_dot * r / (r + reg)`` with
``r = ||d_psi x_d||^2``: the regularization makes advancement decay back to
``psi = t`` once the push is gone, at a rate set by ``reg / r``.

The law applies while the classifier's correction is active, and
``psi_dot = 1`` otherwise. This is the premise of the paper's proof: the
condition ``psi_dot >= xdot^T d_psi x_d / ||d_psi x_d||^2`` (eq. sdot-condition)
is what keeps ``dV/dt <= 0`` only when ``alpha > 0``; with no correction,
``dV/dt = -xdot~^T K_D xdot~ <= 0`` already at ``psi_dot = 1``. Without the gate,
the frame's recoil after a push that overshoots a turning point reads as help
and advances psi while the reference moves against the push (see the
continuous-push scenario). ``gate=False`` gives the literal law.
"""

from __future__ import annotations

from pydrake.systems.framework import LeafSystem


def advancement_rate(xdot, d_psi_xd, *, psi_dot_upper: float,
                     regularization: float) -> float:
    """Eq. update-rule with the regularization ``reg`` in the denominator.

    Returns 1 where the denominator vanishes (``reg = 0`` at a turning point).
    """
    denominator = float(d_psi_xd @ d_psi_xd) + regularization
    if denominator <= 0.0:
        return 1.0
    ratio = float(xdot @ d_psi_xd) / denominator
    return min(psi_dot_upper, max(1.0, ratio))


class Advancement(LeafSystem):
    """Integrates psi with eq. update-rule once per control period.

    The state is ``[psi, psi_dot]``, starting at ``[0, 1]``. At each update,
    ``psi_dot`` is computed from the task frame's twist ``xdot`` (6) and
    ``d_psi x_d(psi)`` (6), both ``[angular; linear]`` (or is 1 while the
    gate is closed: no ``correction``, 6), then ``psi += h psi_dot``
    (forward Euler, ``h`` the period). Both outputs (1 each) read only state,
    so no input feeds through.

    .. pydrake_system::

        name: advancement
        input_ports:
        - xdot
        - d_psi_x_d
        - correction
        output_ports:
        - psi
        - psi_dot
    """

    def __init__(self, *, period: float, psi_dot_upper: float,
                 regularization: float, gate: bool = True):
        super().__init__()
        self._period = period
        self._upper = psi_dot_upper
        self._reg = regularization
        self._gate = gate
        self._xdot = self.DeclareVectorInputPort("xdot", 6)
        self._tangent = self.DeclareVectorInputPort("d_psi_x_d", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self._psi = self.DeclareDiscreteState([0.0])
        self._psi_dot = self.DeclareDiscreteState([1.0])
        self.DeclareStateOutputPort("psi", self._psi)
        self.DeclareStateOutputPort("psi_dot", self._psi_dot)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    def _update(self, context, discrete_state):
        psi = context.get_discrete_state(self._psi).GetAtIndex(0)
        if self._gate and not self._correction.Eval(context).any():
            psi_dot = 1.0
        else:
            psi_dot = advancement_rate(
                self._xdot.Eval(context), self._tangent.Eval(context),
                psi_dot_upper=self._upper, regularization=self._reg)
        discrete_state.set_value(self._psi, [psi + self._period * psi_dot])
        discrete_state.set_value(self._psi_dot, [psi_dot])
