"""The iCub right leg as a discrete MultibodyPlant, its base welded to the pole.

World frame ``A`` (docs/design.md): origin at the pelvis (``root_link``), x forward,
y left, z up. iCub's own ``root_link`` has x backward, so the weld to the pole
turns it by pi about z.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (AddMultibodyPlant, MultibodyPlant,
                                     MultibodyPlantConfig)
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import Context, DiagramBuilder

from .errors import InputError

MODEL_FILE = "icub_right_leg.urdf"
JOINTS = ("r_hip_pitch", "r_hip_roll", "r_hip_yaw", "r_knee", "r_ankle_pitch",
          "r_ankle_roll")
BASE = "root_link"
FOOT = "r_foot"
FT_SENSOR_JOINT = "r_foot_ft_sensor"
HOME = (0.35, 0.1, 0.0, -0.7, -0.35, -0.1)  # rad, bent knee, foot level
X_WRoot = RigidTransform(RotationMatrix.MakeZRotation(np.pi), [0.0, 0.0, 0.0])


def default_model_file() -> Path:
    """The committed right-leg URDF, ``models/icub_right_leg.urdf``.

    In a source checkout it sits beside the package; an installed wheel
    carries it as the package ``trajadv_drake.models``.
    """
    checkout = Path(__file__).resolve().parents[1] / "models" / MODEL_FILE
    if checkout.is_file():
        return checkout
    return Path(str(files("trajadv_drake.models") / MODEL_FILE))


def add_leg_plant(builder: DiagramBuilder, *, time_step: float = 0.001,
                  model_file: str | Path | None = None,
                  home: tuple[float, ...] = HOME) -> MultibodyPlant:
    """Adds the leg on its pole to ``builder``, finalized, at ``home``.

    A discrete plant (``time_step`` s), gravity on, ``root_link`` welded to
    the world with the pi turn about z. Its scene graph is added alongside.
    Its outputs are not sampled (``use_sampled_output_ports=False``): a step
    is then a discrete update, not an unrestricted one, which spares the
    Simulator re-collecting every system's witness functions at each step
    (a Python call per LeafSystem per step); outputs such as the reaction
    forces are computed from the current state and inputs when read.
    """
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=time_step, use_sampled_output_ports=False), builder)
    model_file = Path(model_file) if model_file else default_model_file()
    if not model_file.is_file():
        raise FileNotFoundError(f"robot model not found: {model_file}")
    Parser(plant).AddModels(str(model_file))
    base = _require_frame(plant, BASE, model_file)
    _require_frame(plant, FOOT, model_file)
    plant.WeldFrames(plant.world_frame(), base, X_WRoot)
    plant.Finalize()
    if len(home) != plant.num_positions():
        raise InputError(f"home posture has {len(home)} angles, the model "
                         f"{plant.num_positions()}")
    lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
    for i, (name, angle) in enumerate(zip(joint_names(plant), home)):
        if not lower[i] <= angle <= upper[i]:
            raise InputError(f"home posture: {name} = {angle} rad is outside "
                             f"its limits [{lower[i]:.3f}, {upper[i]:.3f}]")
    plant.SetDefaultPositions(np.asarray(home, dtype=float))
    return plant


def make_leg_plant(**kwargs) -> MultibodyPlant:
    """A standalone leg plant (for analysis); see ``add_leg_plant``."""
    return add_leg_plant(DiagramBuilder(), **kwargs)


def _require_frame(plant: MultibodyPlant, name: str, model_file: Path):
    if not plant.HasFrameNamed(name):
        raise InputError(f"frame '{name}' is not in the model {model_file.name}")
    return plant.GetFrameByName(name)


def joint_names(plant: MultibodyPlant) -> list[str]:
    """The actuated joints in the plant's velocity order."""
    names = [""] * plant.num_velocities()
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_velocities() == 1:
            names[joint.velocity_start()] = joint.name()
    return names


def gravity_compensation(plant: MultibodyPlant, context: Context,
                         q: np.ndarray) -> np.ndarray:
    """The actuation that holds the leg still at posture ``q``.

    Solves ``B u = -tau_g(q)`` with Drake's gravity generalized forces; the
    plant's own context is set to ``(q, 0)``.
    """
    plant.SetPositions(context, q)
    plant.SetVelocities(context, np.zeros(plant.num_velocities()))
    tau_g = plant.CalcGravityGeneralizedForces(context)
    return np.linalg.lstsq(plant.MakeActuationMatrix(), -tau_g, rcond=None)[0]


def foot_jacobian(plant: MultibodyPlant, context: Context) -> np.ndarray:
    """The foot's 6D Jacobian at its origin, world-expressed, [angular; linear]."""
    foot = plant.GetFrameByName(FOOT)
    return plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, foot, np.zeros(3),
        plant.world_frame(), plant.world_frame())


def summary(plant: MultibodyPlant) -> str:
    """A short human-readable description of the plant at its home posture."""
    context = plant.CreateDefaultContext()
    q = plant.GetPositions(context)
    X_WF = plant.GetFrameByName(FOOT).CalcPoseInWorld(context)
    J = foot_jacobian(plant, context)
    mass = plant.CalcTotalMass(context)
    tau = gravity_compensation(plant, context, q)
    lines = [
        f"iCub right leg: {plant.num_bodies() - 1} bodies, mass {mass:.3f} kg, "
        f"time step {plant.time_step() * 1e3:g} ms, gravity "
        f"{plant.gravity_field().gravity_vector()} m/s^2",
        "joints (rad): " + ", ".join(
            f"{n}={v:+.3f}" for n, v in zip(joint_names(plant), q)),
        f"foot origin in world at home (m): {np.round(X_WF.translation(), 4)}",
        f"cond(J) of the foot's 6D Jacobian at home: {np.linalg.cond(J):.1f}",
        "gravity-compensation torques at home (N m): "
        + np.array2string(tau, precision=3),
    ]
    return "\n".join(lines)
