"""A human who wants it faster, slower or elsewhere (``human.model: spring``).

The person holds the task frame through a translational spring-damper,
pulling it towards where they want it: the same path run ``speed`` times
as fast from the moment they take hold (``speed < 1``: slower), displaced by
``offset`` (m, world), which they reach along a minimum-jerk ramp over
``offset_time`` s,

``x_h(t) = x_d(psi_h) + offset s(tau)``, ``psi_h = start + speed (t - start)``,
``f = K (x_h - p_WF) + D (speed d_psi x_d(psi_h) + offset s'(tau) / T - v_WF)``

with ``tau = min{(t - start) / T, 1}``, ``T = offset_time`` and
``s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5`` (Flash and Hogan's minimum-jerk
profile)

(linear parts; no torque: the hand holds the frame's origin) for
``start <= t < start + duration``, and nothing outside that window: they
take hold at ``start`` and let go. ``p_WF``, ``v_WF`` are the frame origin's
position and velocity in world. Their wrench so depends on how the robot
responds, which makes the effort of different controllers comparable. Like
the scripted ``human.Human``, it is sampled and held every control period
by ``human_hold`` and applied by ``human_force``.

``spring_target`` and ``spring_force`` are that formula, ``SpringPerson``
the system of any spring person (the plan a Context parameter, the plant
state in, the wrench out); ``SpringHuman`` holds one frame, and
``hands_human.SpringPull`` the CoM through the hands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame
from pydrake.systems.framework import DiagramBuilder, LeafSystem, ValueProducer

from ..method.core.path import ReferencePath
from .human import AddHumanHold


@dataclass(frozen=True)
class Spring:
    """The person's grip and plan: N/m, N s/m, a speed factor, a window (s)
    and the displacement they want (m, world) with its ramp time (s)."""

    stiffness: float
    damping: float
    speed: float
    start: float
    duration: float
    offset: tuple[float, float, float]
    offset_time: float


def spring_plan(human) -> Spring:
    """The spring person's plan of a scenario's ``human`` section."""
    return Spring(human.stiffness, human.damping, human.speed, human.start,
                  human.duration, tuple(human.offset), human.offset_time)


def minimum_jerk(tau: float) -> tuple[float, float]:
    """``s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5`` and ``ds/dtau``, tau clipped to [0, 1]."""
    tau = min(max(tau, 0.0), 1.0)
    return (tau**3 * (10.0 - 15.0 * tau + 6.0 * tau * tau),
            30.0 * tau * tau * (1.0 - tau) ** 2)


def spring_target(spring: Spring, path: ReferencePath,
                  t: float) -> tuple[np.ndarray, np.ndarray]:
    """Where the person of ``spring`` wants the point on ``path`` at ``t``,
    and how fast (m, m/s): ``x_h``, ``v_h`` of the module docstring."""
    s = spring
    point = path.evaluate(s.start + s.speed * (t - s.start))
    ramp, rate = minimum_jerk((t - s.start) / s.offset_time)
    offset = np.asarray(s.offset, dtype=float)
    return (point.position + ramp * offset,
            s.speed * point.d_psi[3:] + rate / s.offset_time * offset)


def spring_force(spring: Spring, path: ReferencePath, t: float,
                 position: np.ndarray, velocity: np.ndarray) -> np.ndarray:
    """The pull (3, world) of the person of ``spring`` at ``t`` on a point at
    ``position`` moving at ``velocity``: ``K (x_h - p) + D (v_h - v)``."""
    x_h, v_h = spring_target(spring, path, t)
    return spring.stiffness * (x_h - position) + spring.damping * (v_h - velocity)


def holds(spring: Spring, t: float) -> bool:
    """Whether the person of ``spring`` holds at ``t`` (``[start, start + duration)``)."""
    return spring.start <= t < spring.start + spring.duration


class SpringPerson(LeafSystem):
    """What every spring person's system has: ``plant_state`` ``[q; v]`` in,
    ``wrench`` (``size``) out, zero while nobody holds (the plant state is not
    read then), else ``_wrench_at(spring, plant_context, t)`` of the subclass.

    The person's plan is a parameter of the Context (``set_spring``), as the
    scripted human's pushes are: one diagram serves every person. The plant
    context for the kinematics is a cache entry, per Context (as task_space).
    """

    def __init__(self, plant: MultibodyPlant, path: ReferencePath, spring: Spring,
                 size: int):
        super().__init__()
        self._plant, self._path = plant, path
        self._spring = self.DeclareAbstractParameter(AbstractValue.Make(spring))
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        self._plant_context = self.DeclareCacheEntry(
            "plant_context", ValueProducer(
                allocate=AbstractValue.Make(plant.CreateDefaultContext()).Clone,
                calc=self._set_plant_state),
            prerequisites_of_calc={self._state.ticket()})
        self.DeclareVectorOutputPort(
            "wrench", size, self._calc_wrench,
            prerequisites_of_calc={self.time_ticket(), self._state.ticket(),
                                   self.all_parameters_ticket()})

    def spring(self, context) -> Spring:
        """The person's plan in ``context`` (this system's)."""
        return context.get_abstract_parameter(self._spring).get_value()

    def set_spring(self, context, spring: Spring) -> None:
        context.get_mutable_abstract_parameter(self._spring).set_value(spring)

    def _wrench_at(self, spring: Spring, plant_context, t: float) -> np.ndarray:
        raise NotImplementedError

    def _set_plant_state(self, context, value):
        self._plant.SetPositionsAndVelocities(value.get_mutable_value(),
                                              self._state.Eval(context))

    def _calc_wrench(self, context, output):
        spring, t = self.spring(context), context.get_time()
        if not holds(spring, t):
            output.SetFromVector(np.zeros(output.size()))  # not holding: no kinematics
            return
        output.SetFromVector(self._wrench_at(
            spring, self._plant_context.Eval(context), t))


class SpringHuman(SpringPerson):
    """The spring-damper wrench on ``frame``, from time and the plant's state.

    ``plant_state`` is the plant's ``[q; v]``. ``wrench`` (6) is
    ``[torque; force]`` (Drake order) at the frame's origin with world
    orientation (its torque is zero).

    .. pydrake_system::

        name: human
        input_ports:
        - plant_state
        output_ports:
        - wrench
    """

    def __init__(self, plant: MultibodyPlant, frame: Frame,
                 path: ReferencePath, spring: Spring):
        super().__init__(plant, path, spring, 6)
        self._frame = frame

    def target(self, spring: Spring, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Where the person of ``spring`` wants the frame at ``t``, and how fast
        (m, m/s)."""
        return spring_target(spring, self._path, t)

    def _wrench_at(self, spring: Spring, plant_context, t: float) -> np.ndarray:
        position = self._frame.CalcPoseInWorld(plant_context).translation()
        velocity = self._frame.CalcSpatialVelocityInWorld(
            plant_context).translational()
        force = spring_force(spring, self._path, t, position, velocity)
        return np.concatenate([np.zeros(3), force])


def AddSpringHuman(builder: DiagramBuilder, *, plant: MultibodyPlant,
                   frame: Frame, path: ReferencePath, spring: Spring,
                   period: float) -> SpringHuman:
    """Adds ``human`` holding ``frame`` of ``plant``, its force held each ``period``.

    Its ``plant_state`` input is the plant's state output; ``human_hold``
    samples it and ``human_force`` applies it as for the scripted human
    (``human.AddHumanHold``).
    """
    human = builder.AddNamedSystem("human", SpringHuman(plant, frame, path,
                                                        spring))
    builder.Connect(plant.get_state_output_port(),
                    human.GetInputPort("plant_state"))
    AddHumanHold(builder, wrench=human.GetOutputPort("wrench"), plant=plant,
                 body=frame.body(),
                 p_BoBq_B=frame.GetFixedPoseInBodyFrame().translation(),
                 period=period)
    return human
