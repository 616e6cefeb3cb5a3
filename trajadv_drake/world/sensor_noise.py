"""A sensor's white noise: unit Gaussian samples held each period, from a seed.

Sample ``k``, held over ``[k h, (k + 1) h)``, is a pure function of the seed
(a numeric parameter of the Context, ``set_seed``) and ``k``: blocks of
``BLOCK`` samples are drawn with numpy's ``default_rng([seed, block])``. The
current block is the system's discrete state, drawn at initialization and
again each ``BLOCK`` periods (a discrete update: no Python call between), so
a copy of the Context continues the same sequence and the output reads one
row of the state. At the update's own instant, or in a Context that was not
initialized, the output draws the sample's block itself (the same numbers).

Why not Drake's ``RandomSource``: it keeps its generator in abstract state,
which takes a periodic unrestricted update, after which the Simulator
re-collects every system's witness functions and every state-dependent cache
is invalidated.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

BLOCK = 1024  # samples drawn at once


def block_of(seed: int, block: int, size: int) -> np.ndarray:
    """Block ``block`` of ``seed``'s sequence (``BLOCK`` x ``size``)."""
    return np.random.default_rng([seed, block]).standard_normal((BLOCK, size))


class GaussianNoise(LeafSystem):
    """``output`` (``size``): unit Gaussian samples, a fresh one each ``period``.

    State: ``[block index; the block's samples, row by row]``.

    .. pydrake_system::

        name: ft_noise
        output_ports:
        - output
    """

    def __init__(self, size: int, period: float):
        super().__init__()
        self._size, self._period = size, period
        self._seed = self.DeclareNumericParameter(BasicVector([0.0]))
        self._block = self.DeclareDiscreteState(
            np.concatenate([[-1.0], np.zeros(BLOCK * size)]))
        self.DeclareVectorOutputPort(
            "output", size, self._calc,
            prerequisites_of_calc={self.time_ticket(),
                                   self.all_parameters_ticket(),
                                   self.all_state_ticket()})
        self.DeclareInitializationDiscreteUpdateEvent(self._draw)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=BLOCK * period, offset_sec=BLOCK * period, update=self._draw)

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

    def _draw(self, context, discrete_state):
        block = self._index(context) // BLOCK
        discrete_state.set_value(self._block, np.concatenate([
            [float(block)],
            block_of(self._seed_of(context), block, self._size).reshape(-1)]))

    def _calc(self, context, output):
        block, row = divmod(self._index(context), BLOCK)
        state = context.get_discrete_state(self._block).get_value()
        if state[0] == block:
            start = 1 + row * self._size
            output.SetFromVector(state[start:start + self._size])
        else:
            output.SetFromVector(block_of(self._seed_of(context), block,
                                          self._size)[row])
