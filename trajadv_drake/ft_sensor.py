"""A six-axis force/torque sensor at a weld, as the robot sees an external wrench.

iCub reads its foot sensor at the ``r_foot_ft_sensor`` weld, between
``r_ankle_2`` and ``r_foot``. Here a weld's reaction force (the plant's
``reaction_forces`` output: the force of the parent on the child body, at
the child's origin, in the child frame) plays the sensor. What the child
body's dynamics do not explain is external (paper, Wrench Classification,
expressed at the body origin with world orientation):

``F_ext = F_net - F_weld - F_gravity``

with ``F_net`` the body's Newton-Euler wrench at its origin, from its spatial
acceleration ``A`` (the plant's ``body_spatial_accelerations`` output) and
angular velocity ``w``: ``F_net = M_Bo A + [w x (I_Bo w); m w x (w x p)]``, with
``M_Bo`` the body's spatial inertia about its origin and ``p`` the offset of its
centre of mass; its weight is ``F_gravity = M_Bo [0; g]``. Without this
compensation the iCub foot's sensor would read the foot's 3.76 N weight and
its inertial force as a push.

``compensation`` is ``full`` (the above), ``weight`` (gravity only, no
inertial force) or ``none`` (the bare weld force), to study the sensor.

The noise model (``AddForceTorqueSensor``, all Drake C++ systems) adds white
Gaussian noise (``noise_std`` times a unit sample from Drake's
``RandomSource``) and a constant ``bias``, then an optional first-order
low-pass with cutoff ``cutoff`` (Hz): ``y_k = (1 - a) y_{k-1} + a u_k``,
``a = 1 - exp(-2 pi f_c h)``, sampled every period ``h``.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common import RandomDistribution
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Joint
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort
from pydrake.systems.primitives import AffineSystem, Multiplexer, RandomSource

from .errors import InputError

COMPENSATIONS = ("full", "weight", "none")


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` for 3-vectors (``np.cross`` costs ~15 us a call, this ~0.6 us)."""
    (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()  # floats: faster math
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


class ForceTorqueSensor(LeafSystem):
    """The external wrench on a weld's child body from the weld's reaction force.

    All 6-vectors are Drake's ``[torque; force]``, world orientation, at the
    child body's origin. ``wrench`` (6) is the noise-free compensated wrench
    at the plant's current outputs (the inputs, of the same names);
    ``AddForceTorqueSensor`` adds the noise, the bias, the filter and the
    sampling as Drake systems.

    .. pydrake_system::

        name: ft_sensor
        input_ports:
        - reaction_forces
        - body_poses
        - body_spatial_velocities
        - body_spatial_accelerations
        output_ports:
        - wrench
    """

    def __init__(self, plant: MultibodyPlant, joint: Joint, *,
                 compensation: str = "full"):
        super().__init__()
        if compensation not in COMPENSATIONS:
            raise InputError(f"compensation must be one of {COMPENSATIONS}, "
                             f"got {compensation!r}")
        self._joint = int(joint.index())
        body = joint.child_body()
        self._body = int(body.index())
        inertia = body.default_spatial_inertia()
        self._mass = inertia.get_mass()
        self._p_BoBcm_B = inertia.get_com()
        self._I_Bo_B = inertia.CalcRotationalInertia().CopyToFullMatrix3()
        self._M_Bo_B = inertia.CopyToFullMatrix6()
        # [0; g], a spatial acceleration in world, if the weight is compensated.
        self._G_W = np.zeros(6)
        if compensation in ("full", "weight"):
            self._G_W[3:] = plant.gravity_field().gravity_vector()
        self._inertial = compensation == "full"

        def abstract_input(name, port):
            return self.DeclareAbstractInputPort(name, port.Allocate())

        self._reactions = abstract_input(
            "reaction_forces", plant.get_reaction_forces_output_port())
        self._poses = abstract_input(
            "body_poses", plant.get_body_poses_output_port())
        self._velocities = abstract_input(
            "body_spatial_velocities",
            plant.get_body_spatial_velocities_output_port())
        self._accelerations = abstract_input(
            "body_spatial_accelerations",
            plant.get_body_spatial_accelerations_output_port())
        self.DeclareVectorOutputPort(
            "wrench", 6, self._calc_wrench, prerequisites_of_calc={
                port.ticket() for port in (self._reactions, self._poses,
                                           self._velocities,
                                           self._accelerations)})

    def external_wrench(self, context) -> np.ndarray:
        """The compensated wrench ``F_net - F_weld - F_gravity``."""
        R_WB = self._poses.Eval(context)[self._body].rotation().matrix()
        # The body's acceleration less gravity's, world; both halves to B at
        # once: rows [t; f] of a (2 x 3) times R_WB are (R_BW t)^T, (R_BW f)^T.
        acceleration = -self._G_W
        if self._inertial:
            acceleration = acceleration + self._accelerations.Eval(
                context)[self._body].get_coeffs()
        a_B = (acceleration.reshape(2, 3) @ R_WB).ravel()
        # get_coeffs() is [torque; force], in B, about the body origin.
        wrench_B = (self._M_Bo_B @ a_B
                    - self._reactions.Eval(context)[self._joint].get_coeffs())
        if self._inertial:
            w_W = self._velocities.Eval(context)[self._body].rotational()
            w = w_W @ R_WB  # (R_BW w_W)^T
            wrench_B[:3] += _cross(w, self._I_Bo_B @ w)
            wrench_B[3:] += self._mass * _cross(w, _cross(w, self._p_BoBcm_B))
        return (wrench_B.reshape(2, 3) @ R_WB.T).ravel()

    def _calc_wrench(self, context, output):
        output.SetFromVector(self.external_wrench(context))


def AddForceTorqueSensor(builder: DiagramBuilder, *, plant: MultibodyPlant,
                         joint: Joint, period: float, noise_std=np.zeros(6),
                         bias=np.zeros(6), cutoff: float = 0.0,
                         compensation: str = "full") -> OutputPort:
    """Adds the sensor at ``joint`` of ``plant`` read every ``period``.

    Returns the reading, ``wrench_measured`` (6): ``ft_sensor``'s wrench
    plus ``noise_std`` times a unit Gaussian sample (Drake's RandomSource
    ``ft_noise``, a fresh sample each period) plus ``bias``, through the
    first-order low-pass above, sampled every period by ``ft_reading``, a
    discrete AffineSystem whose state is the reading: ``y_k = (1 - a)
    y_{k-1} + a (F_ext + noise + bias)`` (``a = 1`` without a filter: a
    sample and hold). The reading is state, zero before the first sample.
    """
    sensor = builder.AddNamedSystem("ft_sensor", ForceTorqueSensor(
        plant, joint, compensation=compensation))
    for name, port in (
            ("reaction_forces", plant.get_reaction_forces_output_port()),
            ("body_poses", plant.get_body_poses_output_port()),
            ("body_spatial_velocities",
             plant.get_body_spatial_velocities_output_port()),
            ("body_spatial_accelerations",
             plant.get_body_spatial_accelerations_output_port())):
        builder.Connect(port, sensor.GetInputPort(name))
    noise = builder.AddNamedSystem("ft_noise", RandomSource(
        RandomDistribution.kGaussian, 6, period))
    inputs = builder.AddNamedSystem("ft_inputs", Multiplexer([6, 6]))
    builder.Connect(sensor.get_output_port(), inputs.get_input_port(0))
    builder.Connect(noise.get_output_port(), inputs.get_input_port(1))
    a = 1.0 - math.exp(-2.0 * math.pi * cutoff * period) if cutoff > 0 else 1.0
    identity = np.eye(6)
    reading = builder.AddNamedSystem("ft_reading", AffineSystem(
        A=(1.0 - a) * identity,
        B=a * np.hstack([identity, np.diag(np.asarray(noise_std, float))]),
        f0=a * np.asarray(bias, float), C=identity, D=np.zeros((6, 12)),
        y0=np.zeros(6), time_period=period))
    builder.Connect(inputs.get_output_port(), reading.get_input_port())
    return reading.get_output_port()
