"""The paper's world for a fixed-base robot: a limb on its pole, pushed at the task frame.

``add_limb_world`` builds, for any ``world.robot.Robot`` (iCub's right leg
on its pole, its right arm, a user's URDF), what the paper's experiment has
besides the method: the robot as a discrete MultibodyPlant stepping every
``plant_time_step``, its base welded; the human pushing the task frame
(``human.model``: scripted pushes, or a spring-damper towards the path run
faster, ``spring_human``), its force held over each control period; the
F/T sensor at the robot's sensor weld with its noise, read every control
period, or an ideal sensor (``sensor.kind: ideal``: the human's held
wrench, as it acts); either loses its reading during ``sensor.dropouts``
(``sensor_dropouts``). The task is the paper's, ``FrameTask`` at the
robot's task frame, its rows those ``controller.task`` names (``masks``);
the scenario's user-facing 6-vectors (paper order) become Drake's order
here, where the scenario enters the diagram.

Its log adds the human's interaction with the task frame to the summary
(``interaction_summary``: the force, the work, the path's deviation, the
smoothness of the motion; ``world.metrics``).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from ..common.spatial import paper_to_drake
from ..method.tasks.frame_task import FrameTask
from ..method.tasks.masks import MASKS
from ..world import metrics
from ..world.ft_sensor import AddForceTorqueSensor
from ..world.human import AddHuman, pushes
from ..world.robot import Robot, add_robot_plant, ft_joint, task_frame
from ..world.sensor_dropouts import AddSensorDropouts
from ..world.spring_human import AddSpringHuman, SpringHuman, spring_plan
from ..world.world import Columns, World


def add_limb_world(builder: DiagramBuilder, scenario, robot: Robot, path_for) -> World:
    """Adds ``robot``'s world for ``scenario``; ``path_for(X_WF)`` is the task
    frame's reference about its home pose ``X_WF``."""
    period = scenario.control_period
    plant = add_robot_plant(builder, robot, time_step=scenario.plant_time_step,
                            home=tuple(scenario.model.home) or None)
    plant.set_name("plant")
    frame = task_frame(plant, robot)
    home = plant.CreateDefaultContext()
    path = path_for(frame.CalcPoseInWorld(home))
    h = scenario.human
    if h.model == "spring":
        human = AddSpringHuman(builder, plant=plant, frame=frame, path=path,
                               spring=spring_plan(h), period=period)
    else:
        human = AddHuman(builder, plant=plant, body=frame.body(),
                         pushes=pushes(scenario.wrenches), period=period,
                         p_BoBq_B=frame.GetFixedPoseInBodyFrame().translation())
    wrench_applied = builder.GetSubsystemByName("human_hold").get_output_port()
    s = scenario.sensor
    noise = None
    if s.kind == "ideal":  # the held wrench, as it acts on the plant
        wrench_measured = wrench_applied
    else:
        wrench_measured = AddForceTorqueSensor(
            builder, plant=plant, joint=ft_joint(plant, robot), period=period,
            noise_std=paper_to_drake(s.noise_std), bias=paper_to_drake(s.bias),
            cutoff=s.cutoff, compensation=s.compensation, frame=frame)
        noise = builder.GetSubsystemByName("ft_noise")
    if s.dropouts:
        wrench_measured = AddSensorDropouts(builder, wrench_measured, s.dropouts, period)

    def set_person(root_context, scenario) -> None:
        context = human.GetMyMutableContextFromRoot(root_context)
        if isinstance(human, SpringHuman):
            human.set_spring(context, spring_plan(scenario.human))
        else:
            human.set_pushes(context, pushes(scenario.wrenches))

    def seed(root_context, value: int) -> None:
        if noise is not None:
            noise.set_seed(noise.GetMyMutableContextFromRoot(root_context), value)

    parts = {"frame": frame, "human": human, "noise": noise,
             "ft_sensor": None if s.kind == "ideal" else builder.GetSubsystemByName("ft_sensor")}
    task = FrameTask(plant, frame, mask=MASKS[scenario.controller.task])
    return World(plant=plant, task=task, path=path,
                 wrench_applied=wrench_applied, wrench_measured=wrench_measured,
                 set_person=set_person, seed=seed,
                 initial_positions=plant.GetPositions(home),
                 columns=Columns(summarize=interaction_summary), parts=parts)


def interaction_summary(arrays: dict, summary: dict) -> dict:
    """The human's interaction with the task frame (``metrics``)."""
    t, wrench = arrays["t"], arrays["wrench_applied"]
    work = metrics.work_steps(t, arrays["x"], arrays["xdot"], wrench)
    speed = np.linalg.norm(arrays["xdot"][:, :3], axis=1)
    return {
        "rms_force_n": metrics.rms_force(wrench),
        "peak_force_n": metrics.peak_force(wrench),
        "human_work_positive_j": float(work[work > 0.0].sum()),
        "human_work_negative_j": float(work[work < 0.0].sum()),
        "path_deviation_m": metrics.path_deviation(arrays["x"], arrays["x_path"]),
        "log_dimensionless_jerk": metrics.log_dimensionless_jerk(
            t, speed, metrics.hold(wrench)),
    }
