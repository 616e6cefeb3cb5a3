"""How deep the contacts go: the plant's deepest point-contact penetration.

A measurement of the simulated world (the plant's ``ContactResults``), the
depth SceneGraph's point-pair query gave each contact the plant resolved:
``depth = max_i d_i`` over the point pairs ``i`` (m, 0 without contact).
"""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults
from pydrake.systems.framework import LeafSystem


def deepest(results: ContactResults) -> float:
    """The largest penetration depth of ``results``' point pairs (m, 0 without)."""
    return max((results.point_pair_contact_info(i).point_pair().depth
                for i in range(results.num_point_pair_contacts())), default=0.0)


class ContactDepth(LeafSystem):
    """The deepest penetration of the plant's point contacts.

    ``contact_results`` is the plant's ``ContactResults`` output; ``depth``
    (1, m) the largest of its point pairs' penetration depths.

    .. pydrake_system::

        name: contact_depth
        input_ports:
        - contact_results
        output_ports:
        - depth
    """

    def __init__(self):
        super().__init__()
        self._results = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults()))
        self.DeclareVectorOutputPort(
            "depth", 1, lambda c, o: o.SetAtIndex(0, deepest(self._results.Eval(c))))
