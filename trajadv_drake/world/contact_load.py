"""What the contacts carry: the force on given bodies and its centre of pressure.

A measurement of the simulated world (the plant's ``ContactResults``), as a
force plate under each body would give it: for body ``b``, the sum of the
point-contact forces on it, ``F_b = sum_i f_i`` (world), and the centre of
pressure of its contact points, ``p_b = sum_i f_z,i p_i / sum_i f_z,i``
(world; the contact point when there is one), with ``f_z`` the vertical
component. A body with no contact reads zero force and a NaN centre.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults, MultibodyPlant
from pydrake.systems.framework import LeafSystem, ValueProducer

from ..common.errors import InputError


def body_loads(plant: MultibodyPlant, results: ContactResults,
               bodies: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """``(F, p)``: per body (rows, in ``bodies``' order) the force (3) and CoP (3)."""
    row = {int(b): k for k, b in enumerate(bodies)}
    force = np.zeros((len(bodies), 3))
    moment = np.zeros((len(bodies), 3))
    for i in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(i)
        # contact_force() acts on body B; -f on body A.
        for body, sign in ((int(info.bodyB_index()), 1.0), (int(info.bodyA_index()), -1.0)):
            k = row.get(body)
            if k is not None:
                f = sign * info.contact_force()
                force[k] += f
                moment[k] += f[2] * info.contact_point()
    with np.errstate(invalid="ignore", divide="ignore"):
        cop = np.where(force[:, 2:3] != 0.0, moment / force[:, 2:3], np.nan)
    return force, cop


class ContactLoad(LeafSystem):
    """The contact force and centre of pressure on each of ``bodies``.

    ``contact_results`` is the plant's ``ContactResults`` output; ``force``
    is ``[F_b1; F_b2; ...]`` (3 per body, world, N) and ``cop``
    ``[p_b1; ...]`` (3 per body, world, m; NaN without contact), eq. above.

    .. pydrake_system::

        name: contact_load
        input_ports:
        - contact_results
        output_ports:
        - force
        - cop
    """

    def __init__(self, plant: MultibodyPlant, body_names: Sequence[str]):
        super().__init__()
        if not body_names:
            raise InputError("contact load: body_names must name at least one body")
        for name in body_names:
            if not plant.HasBodyNamed(name):
                raise InputError(f"contact load: the plant has no body named {name!r}")
        self._plant = plant
        self._bodies = [int(plant.GetBodyByName(n).index()) for n in body_names]
        self._results = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults()))
        n = 3 * len(body_names)
        self._loads = self.DeclareCacheEntry(
            "loads", ValueProducer(
                allocate=AbstractValue.Make((np.zeros(n), np.zeros(n))).Clone,
                calc=self._calc_loads),
            prerequisites_of_calc={self._results.ticket()})
        self.DeclareVectorOutputPort(
            "force", n, lambda c, o: o.SetFromVector(self._loads.Eval(c)[0]),
            prerequisites_of_calc={self._loads.ticket()})
        self.DeclareVectorOutputPort(
            "cop", n, lambda c, o: o.SetFromVector(self._loads.Eval(c)[1]),
            prerequisites_of_calc={self._loads.ticket()})

    def _calc_loads(self, context, value):
        force, cop = body_loads(self._plant, self._results.Eval(context), self._bodies)
        value.set_value((force.ravel(), cop.ravel()))
