"""The psi_ddot delay block, which breaks the paper's algebraic loop (Remark).

``x_ddot_d`` needs ``psi_ddot = d psi_dot / dt``, and ``psi_dot`` depends on
the foot velocity, hence on the torques. The paper resolves the loop "by
computing the numerical derivative with one time step of delay, and/or by
low-pass filtering". This block does both:

``psi_ddot_k = (psi_dot_{k-1} - psi_dot_{k-2}) / h``, then optionally a
first-order low-pass ``y_k = y_{k-1} + a (psi_ddot_k - y_{k-1})`` with
``a = 1 - exp(-2 pi f_c h)`` (the exact discretization of ``1 / (s / (2 pi f_c) + 1)``).
"""

from __future__ import annotations

import math

from pydrake.systems.framework import LeafSystem


class PsiDdotDelay(LeafSystem):
    """A one-step-delayed difference of psi_dot, with an optional low-pass.

    The state is ``[psi_dot_{k-1}, psi_dot_{k-2}, psi_ddot]``, starting at
    rest (``psi_dot = 1``, ``psi_ddot = 0``). The output reads only state.
    ``cutoff = 0`` disables the filter.

    .. pydrake_system::

        name: psi_ddot_delay
        input_ports:
        - psi_dot
        output_ports:
        - psi_ddot
    """

    def __init__(self, *, period: float, cutoff: float = 0.0):
        super().__init__()
        self._period = period
        self._gain = 1.0 - math.exp(-2.0 * math.pi * cutoff * period) \
            if cutoff > 0 else 1.0
        self._input = self.DeclareVectorInputPort("psi_dot", 1)
        self._history = self.DeclareDiscreteState([1.0, 1.0])
        self._psi_ddot = self.DeclareDiscreteState([0.0])
        self.DeclareStateOutputPort("psi_ddot", self._psi_ddot)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    def _update(self, context, discrete_state):
        previous = context.get_discrete_state(self._history).GetAtIndex(0)
        filtered = context.get_discrete_state(self._psi_ddot).GetAtIndex(0)
        psi_dot = self._input.Eval(context)[0]
        raw = (psi_dot - previous) / self._period
        discrete_state.set_value(self._history, [psi_dot, previous])
        discrete_state.set_value(
            self._psi_ddot, [filtered + self._gain * (raw - filtered)])
