"""Which contacts a whole-body controller uses: the switch from seated to standing.

``ContactSwitch`` is the rule: some contacts are always active (the
soles), the others (the thighs on a seat) until the switch, which latches
at the first control update where the measured vertical load on the
always-active ones exceeds ``load`` N or psi passes ``psi_off``.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.systems.framework import BasicVector, LeafSystem


@dataclass(frozen=True)
class ContactSwitch:
    """``kept``/``released``: how many contacts (in the controller's order,
    kept first) stay or go at the switch; ``load`` (N) and ``psi_off`` (s)
    its rule; ``measured``: how many bodies' forces (3 each, world) the
    ``contact_forces`` input carries."""

    kept: int
    released: int
    load: float
    psi_off: float
    measured: int


class SeatOff(LeafSystem):
    """The contacts the controller uses: ``kept`` always, ``released`` until the switch.

    ``contacts_active`` = ``[1] * kept + [t] * released``, ``t = 1`` until
    the switch, latched (discrete state) at the first update where the
    measured vertical load ``sum f_z`` (``contact_forces``, 3 per measured
    body) exceeds ``load`` N or ``psi`` passes ``psi_off``;
    ``seat_off_time`` is that update's time (-1 before).

    .. pydrake_system::

        name: contact_switch
        input_ports:
        - psi
        - contact_forces
        output_ports:
        - contacts_active
        - seat_off_time
    """

    def __init__(self, switch: ContactSwitch, period: float):
        super().__init__()
        self._switch = switch
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._force = self.DeclareVectorInputPort("contact_forces", 3 * switch.measured)
        self._off = self.DeclareDiscreteState(BasicVector([-1.0]))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "contacts_active", switch.kept + switch.released, self._calc_active,
            prerequisites_of_calc={self.xd_ticket()})
        self.DeclareStateOutputPort("seat_off_time", self._off)

    def _update(self, context, discrete_state):
        if context.get_discrete_state(self._off).GetAtIndex(0) >= 0.0:
            return
        fz = self._force.Eval(context)[2::3].sum()
        if fz > self._switch.load or self._psi.Eval(context)[0] >= self._switch.psi_off:
            discrete_state.get_mutable_vector(self._off).SetAtIndex(0, context.get_time())

    def _calc_active(self, context, output):
        seated = context.get_discrete_state(self._off).GetAtIndex(0) < 0.0
        s = self._switch
        output.SetFromVector([1.0] * s.kept + [float(seated)] * s.released)
