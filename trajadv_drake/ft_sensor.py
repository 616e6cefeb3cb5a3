"""The foot's six-axis force/torque sensor, as the robot sees the human's wrench.

iCub reads its foot sensor at the ``r_foot_ft_sensor`` weld, between
``r_ankle_2`` and ``r_foot``. Here the weld's reaction force (the plant's
``reaction_forces`` output: the force of the ankle on the foot, at the foot
origin, in the foot frame) plays the sensor. What the foot's dynamics do not
explain is external (paper, Wrench Classification, expressed at the foot
origin with world orientation):

``F_ext = F_net - F_weld - F_gravity``

with ``F_net`` the foot's Newton-Euler wrench at its origin, from its spatial
acceleration ``A`` (the plant's ``body_spatial_accelerations`` output) and
angular velocity ``w``: ``F_net = M_Fo A + [w x (I_Fo w); m w x (w x p)]``, with
``M_Fo`` the foot's spatial inertia about its origin and ``p`` the offset of its
centre of mass; its weight is ``F_gravity = M_Fo [0; g]``. Without this
compensation the sensor would read the foot's 3.76 N weight and its inertial
force as a push.

``compensation`` is ``full`` (the above), ``weight`` (gravity only, no
inertial force) or ``none`` (the bare weld force), to study the sensor.

The noise model adds white Gaussian noise (``noise_std`` times a unit sample
from Drake's ``RandomSource`` on the ``noise`` port) and a constant ``bias``,
then an optional first-order low-pass with cutoff ``cutoff`` (Hz):
``y_k = (1 - a) y_{k-1} + a u_k``, ``a = 1 - exp(-2 pi f_c h)``.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import LeafSystem

from .plant import FOOT, FT_SENSOR_JOINT
from .task_dynamics import TaskDynamics


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` for 3-vectors (``np.cross`` costs ~15 us a call, this ~0.6 us)."""
    (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()  # floats: faster math
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


class ForceTorqueSensor(LeafSystem):
    """The external wrench at the foot from the sensor weld's reaction force.

    All 6-vectors are Drake's ``[torque; force]``, world orientation, at the
    foot origin. The sensor is sampled once per control period, right after
    the plant's step, and ``wrench_measured`` is its latest (filtered) sample:
    discrete state, zero before the first step, with no feedthrough.

    .. pydrake_system::

        name: ft_sensor
        input_ports:
        - plant_state
        - reaction_forces
        - body_spatial_accelerations
        - noise
        output_ports:
        - wrench_measured
    """

    def __init__(self, dynamics: TaskDynamics, *, period: float,
                 noise_std: np.ndarray, bias: np.ndarray, cutoff: float = 0.0,
                 compensation: str = "full"):
        super().__init__()
        plant: MultibodyPlant = dynamics.plant
        self._dynamics = dynamics
        self._joint = int(plant.GetJointByName(FT_SENSOR_JOINT).index())
        foot = plant.GetBodyByName(FOOT)
        self._foot = int(foot.index())
        inertia = foot.default_spatial_inertia()
        self._mass = inertia.get_mass()
        self._p_FoFcm_F = inertia.get_com()
        self._I_Fo_F = inertia.CalcRotationalInertia().CopyToFullMatrix3()
        self._M_Fo_F = inertia.CopyToFullMatrix6()
        # [0; g], a spatial acceleration in world, if the weight is compensated.
        self._G_W = np.zeros(6)
        if compensation in ("full", "weight"):
            self._G_W[3:] = plant.gravity_field().gravity_vector()
        self._inertial = compensation == "full"
        self._R6 = np.zeros((6, 6))  # filled in place each sample
        self._noise_std = np.asarray(noise_std, dtype=float)
        self._bias = np.asarray(bias, dtype=float)
        self._gain = 1.0 - math.exp(-2.0 * math.pi * cutoff * period) \
            if cutoff > 0 else 1.0

        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        self._reactions = self.DeclareAbstractInputPort(
            "reaction_forces",
            plant.get_reaction_forces_output_port().Allocate())
        self._accelerations = self.DeclareAbstractInputPort(
            "body_spatial_accelerations",
            plant.get_body_spatial_accelerations_output_port().Allocate())
        self._noise = self.DeclareVectorInputPort("noise", 6)
        self._reading = self.DeclareDiscreteState(6)
        self.DeclareStateOutputPort("wrench_measured", self._reading)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    def external_wrench(self, context) -> np.ndarray:
        """The noise-free compensated wrench ``F_net - F_weld - F_gravity``."""
        terms = self._dynamics.at(self._state.Eval(context))
        R = terms.rotation
        R6 = self._R6  # blockdiag(R_WF, R_WF): F to world, [torque; force]
        R6[:3, :3] = R6[3:, 3:] = R
        # get_coeffs() is [torque; force], in F, about the foot origin.
        wrench = -self._reactions.Eval(context)[self._joint].get_coeffs()
        acceleration = -self._G_W  # the foot's, less gravity's, in world
        if self._inertial:
            acceleration = acceleration + self._accelerations.Eval(
                context)[self._foot].get_coeffs()
            w = R.T @ terms.twist[:3]
            wrench += np.concatenate([
                _cross(w, self._I_Fo_F @ w),
                self._mass * _cross(w, _cross(w, self._p_FoFcm_F))])
        # M_Fo times the acceleration in F: F_net - F_gravity, less the
        # velocity terms above.
        wrench += self._M_Fo_F @ (R6.T @ acceleration)
        return R6 @ wrench

    def _update(self, context, discrete_state):
        raw = (self.external_wrench(context) + self._bias
               + self._noise_std * self._noise.Eval(context))
        previous = context.get_discrete_state(self._reading).value()
        discrete_state.set_value(self._reading,
                                 previous + self._gain * (raw - previous))
