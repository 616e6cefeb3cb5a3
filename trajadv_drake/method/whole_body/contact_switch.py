"""Which contacts a whole-body controller uses: the gradual switch from seated to standing.

``ContactSwitch`` is the rule, the authors' state machine's move from the
seat to the feet (``stateMachineStandup.m``: state 2 ends once the feet's
measured vertical forces exceed 75 + 75 N and the state has lasted 1.5 s).
Some contacts are always active (the soles); the others (the thighs on a
seat) are released. The release starts at the first control update where

* ``load``: the measured vertical load on the kept contacts' bodies exceeds
  ``load`` N, at least ``dwell`` s after psi passed ``psi_on`` (the lean's
  start); or
* ``plan``: psi passes ``psi_off - release_time``, whichever the load: the
  unload then ends by the plan's seat-off ``psi_off``, where its rise starts.

psi schedules the plan; the release's start is measured forces and time.
The unload is gradual: each released contact's normal force is bounded by
its measured force at the release's start times ``1 - s``, after which
(``s = 1``) the contact is inactive. ``s`` is psi's way from the release
``psi_r`` to the plan's seat-off, ``(psi - psi_r) / max(psi_off - psi_r,
release_time)``: the seat's load passes to the feet as the plan brings the
CoM over them, over at least ``release_time`` of psi (that time at
``psi_dot = 1``), and is gone where the plan's rise starts.

The released contacts leave the controller's rigid-contact projection
gradually too: their rows' weight there falls geometrically from 1 to
``WEIGHT_END`` across the ramp, so the torques stay continuous
(``momentum_dynamics``) where dropping the rows at once steps them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ...common.errors import InputError

RULES = ("none", "load", "plan")  # the release's rule, its index in ``release``
WEIGHT_END = 1e-3  # a released contact's weight at its ramp's end


@dataclass(frozen=True)
class ContactSwitch:
    """``kept``/``released``: how many contacts (in the controller's order,
    kept first) stay or go; ``load`` (N), ``dwell`` (s), ``psi_on`` and
    ``psi_off`` (s) the release's rules, ``release_time`` (s of psi) its least unload;
    ``measured``: how many bodies' forces (3 each, world) the
    ``contact_forces`` input carries (the kept contacts' bodies)."""

    kept: int
    released: int
    load: float
    psi_off: float
    measured: int
    dwell: float = 0.0
    psi_on: float = 0.0
    release_time: float = 0.0

    def __post_init__(self):
        for name in ("load", "dwell", "psi_on", "release_time"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0.0):
                raise InputError(f"ContactSwitch.{name} must be a finite number >= 0, "
                                 f"got {value!r}")
        if not self.psi_on <= self.psi_off:
            raise InputError(f"ContactSwitch.psi_off must be >= psi_on ({self.psi_on!r}), "
                             f"got {self.psi_off!r}")


class SeatOff(LeafSystem):
    """The contacts the controller uses and the released ones' force bounds.

    Inputs: ``psi``; ``contact_forces`` (3 per measured kept body, world);
    ``released_forces`` (3 per released contact's body, world: their
    measured force, the bound's start). Outputs, with ``s`` the unload's
    fraction (module docstring): ``contacts_active``, each contact's weight
    in the controller's projection (> 0: in the QP), ``[1] * kept + [a] *
    released`` with ``a = 1`` until the release, ``WEIGHT_END^s`` during
    the unload and 0 after it; ``force_limits`` (N), the most normal force
    each contact may carry, ``inf`` but for a released contact during the
    unload, ``f_z0 (1 - s)``; ``release`` ``[t_r, rule]``, ``t_r`` the
    release's start (-1 before) and ``rule`` its index in ``RULES``. The
    rules are latched in the discrete state at periodic updates.

    .. pydrake_system::

        name: contact_switch
        input_ports:
        - psi
        - contact_forces
        - released_forces
        output_ports:
        - contacts_active
        - force_limits
        - release
    """

    def __init__(self, switch: ContactSwitch, period: float):
        super().__init__()
        self._switch = s = switch
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._force = self.DeclareVectorInputPort("contact_forces", 3 * s.measured)
        self._released = self.DeclareVectorInputPort("released_forces", 3 * s.released)
        # [t_on (psi passed psi_on), t_r, rule, psi_r, f_z0 of each released contact]
        self._state = self.DeclareDiscreteState(
            BasicVector([-1.0, -1.0, 0.0, 0.0] + [0.0] * s.released))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        n = s.kept + s.released
        depends = {self.xd_ticket(), self._psi.ticket()}
        self.DeclareVectorOutputPort("contacts_active", n, self._calc_active,
                                     prerequisites_of_calc=depends)
        self.DeclareVectorOutputPort("force_limits", n, self._calc_limits,
                                     prerequisites_of_calc=depends)
        self.DeclareVectorOutputPort(
            "release", 2, lambda c, o: o.SetFromVector(
                c.get_discrete_state(self._state).get_value()[1:3]),
            prerequisites_of_calc={self.xd_ticket()})

    def _update(self, context, discrete_state):
        x = context.get_discrete_state(self._state).get_value().copy()
        if x[1] >= 0.0:
            return
        t, psi, s = context.get_time(), self._psi.Eval(context)[0], self._switch
        if x[0] < 0.0 and psi >= s.psi_on:
            x[0] = t
        load = self._force.Eval(context)[2::3].sum()
        rule = 0
        if x[0] >= 0.0 and t - x[0] >= s.dwell and load > s.load:
            rule = RULES.index("load")
        elif psi >= s.psi_off - s.release_time:
            rule = RULES.index("plan")
        if rule:
            x[1], x[2], x[3] = t, rule, psi
            x[4:] = np.maximum(self._released.Eval(context)[2::3], 0.0)
        discrete_state.get_mutable_vector(self._state).SetFromVector(x)

    def _ramp(self, context) -> float | None:
        """``1 - s``, the released contacts' share of their bound, 1 to 0
        (None before the release)."""
        x = context.get_discrete_state(self._state).get_value()
        if x[1] < 0.0:
            return None
        s, psi = self._switch, self._psi.Eval(context)[0]
        span = max(s.psi_off - x[3], s.release_time)
        return 1.0 - float(np.clip((psi - x[3]) / span, 0.0, 1.0)) if span > 0 else 0.0

    def _calc_active(self, context, output):
        ramp, s = self._ramp(context), self._switch
        # The released contacts' weight falls geometrically, 1 to WEIGHT_END,
        # over the ramp: their rows leave the controller's damped projection
        # across the ramp rather than in its last few periods.
        released = 1.0 if ramp is None else (WEIGHT_END ** (1.0 - ramp) if ramp > 0.0 else 0.0)
        output.SetFromVector([1.0] * s.kept + [released] * s.released)

    def _calc_limits(self, context, output):
        ramp, s = self._ramp(context), self._switch
        released = (np.full(s.released, np.inf) if ramp is None else
                    ramp * context.get_discrete_state(self._state).get_value()[4:])
        output.SetFromVector(np.concatenate([np.full(s.kept, np.inf), released]))
