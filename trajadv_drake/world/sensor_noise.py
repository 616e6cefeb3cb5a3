"""A sensor's white noise: unit Gaussian samples held each period, from a seed.

Sample ``k``, held over ``[k h, (k + 1) h)``, is a pure function of the seed
(a numeric parameter of the Context, ``set_seed``) and ``k``: blocks of
``BLOCK`` samples are drawn with numpy's ``default_rng([seed, block])``. A
copy of the Context so continues the same sequence, and no state is updated.

Why not Drake's ``RandomSource``: it keeps its generator in abstract state,
which takes a periodic unrestricted update, after which the Simulator
re-collects every system's witness functions and every state-dependent cache
is invalidated. This block has no state and costs one Python call per sample
read.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

BLOCK = 1024  # samples drawn at once


class GaussianNoise(LeafSystem):
    """``output`` (``size``): unit Gaussian samples, a fresh one each ``period``.

    .. pydrake_system::

        name: ft_noise
        output_ports:
        - output
    """

    def __init__(self, size: int, period: float):
        super().__init__()
        self._size, self._period = size, period
        self._blocks: dict[tuple[int, int], np.ndarray] = {}
        self._seed = self.DeclareNumericParameter(BasicVector([0.0]))
        self.DeclareVectorOutputPort(
            "output", size, self._calc,
            prerequisites_of_calc={self.time_ticket(),
                                   self.all_parameters_ticket()})

    def set_seed(self, context, seed: int) -> None:
        context.get_mutable_numeric_parameter(self._seed).SetAtIndex(
            0, float(seed))

    def sample(self, seed: int, k: int) -> np.ndarray:
        """Sample ``k`` of ``seed``'s sequence."""
        block, row = divmod(k, BLOCK)
        samples = self._blocks.get((seed, block))
        if samples is None:
            if len(self._blocks) > 4:  # a run reads its blocks in order
                self._blocks.clear()
            samples = np.random.default_rng([seed, block]).standard_normal(
                (BLOCK, self._size))
            self._blocks[(seed, block)] = samples
        return samples[row]

    def _calc(self, context, output):
        # The sample times are multiples of the period up to round-off.
        k = math.floor(context.get_time() / self._period + 1e-6)
        seed = int(context.get_numeric_parameter(self._seed).GetAtIndex(0))
        output.SetFromVector(self.sample(seed, k))
