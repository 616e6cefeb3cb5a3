"""A sensor's white noise: unit Gaussian samples held each period, from a seed.

Sample ``k``, held over ``[k h, (k + 1) h)``, is a pure function of the seed
(a numeric parameter of the Context, ``set_seed``) and ``k``: blocks of
``BLOCK`` samples are drawn with numpy's ``default_rng([seed, block])``. The
current block's index is the system's discrete state, set at initialization
and again every ``BLOCK`` periods; the block itself is a Drake cache entry
of the seed and that index, drawn when either changes. So a copy of the
Context continues the same sequence, and a sample costs a row's read. At
the update's own instant, or in a Context that was not initialized, the
output draws the sample's block itself (the same numbers).

Why not Drake's ``RandomSource``: it keeps its generator in abstract state,
which takes a periodic unrestricted update, after which the Simulator
re-collects every system's witness functions and every state-dependent cache
is invalidated.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

BLOCK = 1024  # samples drawn at once


def block_of(seed: int, block: int, size: int) -> np.ndarray:
    """Block ``block`` of ``seed``'s sequence (``BLOCK`` x ``size``)."""
    return np.random.default_rng([seed, block]).standard_normal((BLOCK, size))


class GaussianNoise(LeafSystem):
    """``output`` (``size``): unit Gaussian samples, a fresh one each ``period``.

    State: the current block's index (-1 before initialization).

    .. pydrake_system::

        name: ft_noise
        output_ports:
        - output
    """

    def __init__(self, size: int, period: float):
        super().__init__()
        self._size, self._period = size, period
        self._seed = self.DeclareNumericParameter(BasicVector([0.0]))
        self._index_state = self.DeclareDiscreteState([-1.0])
        self._block = self.DeclareCacheEntry(
            "block", ValueProducer(
                allocate=AbstractValue.Make(np.zeros((BLOCK, size))).Clone,
                calc=self._calc_block),
            prerequisites_of_calc={self.all_parameters_ticket(),
                                   self.discrete_state_ticket(self._index_state)})
        self.DeclareVectorOutputPort(
            "output", size, self._calc,
            prerequisites_of_calc={self.time_ticket(),
                                   self.all_parameters_ticket(),
                                   self.all_state_ticket()})
        self.DeclareInitializationDiscreteUpdateEvent(self._set_index)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=BLOCK * period, offset_sec=BLOCK * period,
            update=self._set_index)

    def set_seed(self, context, seed: int) -> None:
        context.get_mutable_numeric_parameter(self._seed).SetAtIndex(
            0, float(seed))

    def sample(self, seed: int, k: int) -> np.ndarray:
        """Sample ``k`` of ``seed``'s sequence."""
        block, row = divmod(k, BLOCK)
        return block_of(seed, block, self._size)[row]

    def _index(self, context) -> int:
        # The sample times are multiples of the period up to round-off.
        return math.floor(context.get_time() / self._period + 1e-6)

    def _seed_of(self, context) -> int:
        return int(context.get_numeric_parameter(self._seed).GetAtIndex(0))

    def _set_index(self, context, discrete_state):
        discrete_state.set_value(self._index_state,
                                 [float(self._index(context) // BLOCK)])

    def _calc_block(self, context, value):
        block = int(context.get_discrete_state(self._index_state).GetAtIndex(0))
        value.set_value(block_of(self._seed_of(context), max(block, 0), self._size))

    def _calc(self, context, output):
        k = math.floor(context.get_time() / self._period + 1e-6)  # _index, inlined
        block, row = divmod(k, BLOCK)
        if context.get_discrete_state(self._index_state).GetAtIndex(0) == block:
            output.SetFromVector(self._block.Eval(context)[row])
        else:
            output.SetFromVector(self.sample(self._seed_of(context), k))
