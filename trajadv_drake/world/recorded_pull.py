"""A recorded pull, replayed (``human.model: recorded``).

A person's (or a robot helper's) measured wrenches at the interaction
frames, as a time series: ``read_recording`` reads it from an ``.npz`` file
with ``t`` (N, s, increasing) and ``wrench`` (N x 6k: ``[torque; force]``
per frame, Drake order, at each frame's origin, world orientation, N m and
N). ``RecordedPull`` plays it back, linearly interpolated between the
samples and zero outside them; ``write_recording`` writes one (staged).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem

from ..common.errors import InputError


@dataclass(frozen=True, eq=False)
class Recording:
    """Samples ``t`` (N) and ``wrench`` (N x m) of a pull."""

    t: np.ndarray
    wrench: np.ndarray

    def at(self, time: float) -> np.ndarray:
        """The wrench at ``time``: linear between samples, zero outside them."""
        if not self.t[0] <= time <= self.t[-1]:
            return np.zeros(self.wrench.shape[1])
        i = int(np.clip(np.searchsorted(self.t, time, side="right"), 1, len(self.t) - 1))
        s = (time - self.t[i - 1]) / (self.t[i] - self.t[i - 1])
        return self.wrench[i - 1] + s * (self.wrench[i] - self.wrench[i - 1])

    @property
    def span(self) -> tuple[float, float]:
        """When the recording starts and ends (s)."""
        return float(self.t[0]), float(self.t[-1])


def read_recording(path: str | Path, size: int, key: str = "human.recording") -> Recording:
    """The recording at ``path`` for ``size`` wrench values a sample; InputError,
    one line naming ``key``, for a missing or malformed file."""
    path = Path(path)
    try:
        with np.load(path) as data:
            t, wrench = np.asarray(data["t"], float), np.asarray(data["wrench"], float)
    except (OSError, ValueError, KeyError) as e:
        raise InputError(f"{key} {str(path)!r}: not a recording with t and wrench "
                         f"({str(e).splitlines()[0]})") from None
    if t.ndim != 1 or len(t) < 2 or wrench.shape != (len(t), size):
        raise InputError(f"{key} {str(path)!r}: needs t (N >= 2) and wrench (N x {size}), "
                         f"got {t.shape} and {wrench.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(wrench))):
        raise InputError(f"{key} {str(path)!r}: has a non-finite sample")
    if not np.all(np.diff(t) > 0.0):
        raise InputError(f"{key} {str(path)!r}: t must increase")
    return Recording(t, wrench)


def write_recording(path: str | Path, t: np.ndarray, wrench: np.ndarray) -> Path:
    """Writes a recording to ``path`` (a temporary file, then moved into place)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, t=np.asarray(t, float), wrench=np.asarray(wrench, float))
    tmp.replace(path)
    return path


class RecordedPull(LeafSystem):
    """Plays back a ``Recording`` (its own per Context: ``set_recording``).

    ``wrench`` (m): the recording at the context's time (``Recording.at``).

    .. pydrake_system::

        name: human
        output_ports:
        - wrench
    """

    def __init__(self, recording: Recording):
        super().__init__()
        self._recording = self.DeclareAbstractParameter(AbstractValue.Make(recording))
        self.DeclareVectorOutputPort("wrench", recording.wrench.shape[1], self._output)

    def set_recording(self, context, recording: Recording) -> None:
        """Replays ``recording`` (the same size) in ``context``."""
        context.get_mutable_abstract_parameter(self._recording).set_value(recording)

    def _output(self, context, output: BasicVector) -> None:
        recording = context.get_abstract_parameter(self._recording).get_value()
        output.SetFromVector(recording.at(context.get_time()))
