"""The reference trajectory in time (eqs. trajectory-first/second-derivative).

``xdot_d = d_psi x_d(psi) psi_dot`` and
``xddot_d = d_psi^2 x_d(psi) psi_dot^2 + d_psi x_d(psi) psi_ddot``.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Demultiplexer

from .path import PathPoint, ReferencePath


def pose_vector(point: PathPoint) -> np.ndarray:
    """``x_d`` as ``[qw, qx, qy, qz, x, y, z]``."""
    return np.concatenate([point.quaternion, point.position])


def velocity(point: PathPoint, psi_dot: float) -> np.ndarray:
    """``xdot_d``, eq. trajectory-first-derivative."""
    return point.d_psi * psi_dot


def acceleration(point: PathPoint, psi_dot: float, psi_ddot: float
                 ) -> np.ndarray:
    """``xddot_d``, eq. trajectory-second-derivative."""
    return point.d_psi2 * psi_dot**2 + point.d_psi * psi_ddot


# The reference's outputs, in the order of ReferenceSignals' vector.
OUTPUTS = (("x_d", 7), ("xdot_d", 6), ("xddot_d", 6), ("d_psi_x_d", 6))


class ReferenceSignals(LeafSystem):
    """The four signals of ``Reference`` stacked in one vector, one callback.

    ``signals`` (25) is ``[x_d (7); xdot_d (6); xddot_d (6); d_psi_x_d (6)]``
    (see ``Reference``) at the inputs' psi, psi_dot and psi_ddot.

    .. pydrake_system::

        name: reference_signals
        input_ports:
        - psi
        - psi_dot
        - psi_ddot
        output_ports:
        - signals
    """

    def __init__(self, path: ReferencePath, *,
                 psi_ddot_feedforward: bool = True):
        super().__init__()
        self._path = path
        self._feedforward = psi_ddot_feedforward
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._psi_dot = self.DeclareVectorInputPort("psi_dot", 1)
        self._psi_ddot = self.DeclareVectorInputPort("psi_ddot", 1)
        self.DeclareVectorOutputPort(
            "signals", sum(size for _, size in OUTPUTS), self._calc_signals,
            prerequisites_of_calc={self.all_input_ports_ticket()})

    def _calc_signals(self, context, output):
        point = self._path.evaluate(self._psi.Eval(context)[0])
        psi_dot = self._psi_dot.Eval(context)[0]
        psi_ddot = self._psi_ddot.Eval(context)[0] if self._feedforward else 0.0
        output.SetFromVector(np.concatenate([
            pose_vector(point), velocity(point, psi_dot),
            acceleration(point, psi_dot, psi_ddot), point.d_psi]))


class Reference(Diagram):
    """Samples a ``ReferencePath`` at psi and scales it into time derivatives.

    ``x_d`` is the pose as ``[qw, qx, qy, qz, x, y, z]`` (Drake's free-body
    order: R_WD and p_WD, 7); ``xdot_d``, ``xddot_d`` and ``d_psi_x_d``
    (``d_psi x_d(psi)``, for the advancement law) are ``[angular; linear]``
    in world (6). ``ReferenceSignals`` computes all four in one Python call
    per value of the inputs and Drake's Demultiplexer splits them into the
    four ports, so a reader of any of them costs no further Python. The
    inputs come from state outputs (``advancement``, ``psi_ddot_delay``; the
    optional ``psi_ddot_filter`` feeds through from the delay's state), so
    no loop. With ``psi_ddot_feedforward=False`` (the Remark's psi_ddot law)
    the reference acceleration is not compensated: ``xddot_d`` leaves out
    the ``d_psi x_d psi_ddot`` term and ``psi_ddot`` is not read.

    .. pydrake_system::

        name: reference
        input_ports:
        - psi
        - psi_dot
        - psi_ddot
        output_ports:
        - x_d
        - xdot_d
        - xddot_d
        - d_psi_x_d
    """

    def __init__(self, path: ReferencePath, *,
                 psi_ddot_feedforward: bool = True):
        super().__init__()
        builder = DiagramBuilder()
        signals = builder.AddNamedSystem("reference_signals", ReferenceSignals(
            path, psi_ddot_feedforward=psi_ddot_feedforward))
        split = builder.AddNamedSystem("reference_split", Demultiplexer(
            [size for _, size in OUTPUTS]))
        builder.Connect(signals.get_output_port(), split.get_input_port())
        for name in ("psi", "psi_dot", "psi_ddot"):
            builder.ExportInput(signals.GetInputPort(name), name)
        for i, (name, _) in enumerate(OUTPUTS):
            builder.ExportOutput(split.get_output_port(i), name)
        builder.BuildInto(self)
