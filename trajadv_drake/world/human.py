"""The human: scripted wrench pushes on a body (EXPERIMENTS, Wrench Classification).

Each push is applied at a point of the body (its origin, or the task frame's
origin) in world orientation, through the plant's ``applied_spatial_force``
port. Its profile is smooth at both ends,
``sin^2(pi (t - start) / duration)``, as the paper's "smooth profile rather
than an impulse". A continuous push (``duration = inf``) rises over ``ramp``
seconds with the same ``sin^2`` edge and then stays.

The human acts at the control period: ``AddHuman`` samples its wrench at
each period (half a plant step before the control step) and holds it
(Drake's ZeroOrderHold, ``human_hold``) over the plant's steps until the
next; ``human_force`` (``applied_force.AppliedForce``) hands the held wrench
to the plant.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import RigidBody
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort
from pydrake.systems.primitives import ZeroOrderHold

from ..common.spatial import paper_to_drake
from .applied_force import AppliedForce


@dataclass(frozen=True, eq=False)  # eq=False: compared by identity (ndarray field)
class Push:
    """One push: ``wrench`` is ``[torque; force]`` (Drake order), N m and N."""

    start: float
    duration: float
    wrench: np.ndarray
    ramp: float = 0.0

    def profile(self, t: float) -> float:
        """The push's magnitude in [0, 1] at time ``t``."""
        elapsed = t - self.start
        if elapsed <= 0.0 or elapsed >= self.duration:
            return 0.0
        if math.isinf(self.duration):
            if self.ramp <= 0.0:
                return 1.0
            return math.sin(0.5 * math.pi * min(elapsed / self.ramp, 1.0)) ** 2
        return math.sin(math.pi * elapsed / self.duration) ** 2


def pushes(pulses) -> list[Push]:
    """A scenario's ``wrenches`` (paper order, ``[force; torque]``) as pushes
    (Drake order)."""
    return [Push(start=p.start, duration=p.duration, ramp=p.ramp,
                 wrench=paper_to_drake(p.wrench)) for p in pulses]


def peak_during(pulls, start: float, duration: float) -> float:
    """The most force (N) ``pulls``, ``(start, duration, force)`` triples, can
    make together in ``[start, start + duration)``, each counted at its peak:
    the largest sum of the peaks of the pulls acting at once there. The set
    acting grows only where a pull starts, so the sums at ``start`` and at the
    starts inside the window are all there is to compare."""
    times = [start] + [s for s, _, _ in pulls if start < s < start + duration]
    return max(sum(float(np.linalg.norm(force)) for s, d, force in pulls if s <= t < s + d)
               for t in times)


def wrench_at(pushes: Sequence[Push], t: float) -> np.ndarray:
    """The sum of the pushes' wrenches ``[torque; force]`` at time ``t``."""
    total = np.zeros(6)
    for push in pushes:
        scale = push.profile(t)
        if scale:
            total += scale * push.wrench
    return total


class Human(LeafSystem):
    """Sums the scripted pushes into one wrench on a body, at the context's time.

    ``wrench`` (6) is ``[torque; force]`` (Drake order) at a point of the
    body with world orientation: the ground truth that a sensor measures. It
    depends on time and the pushes only. The pushes are a parameter of the
    Context (``set_pushes``), so one diagram runs any schedule. ``AddHuman``
    holds the wrench over each control period with Drake's ZeroOrderHold and
    applies it at the point, so the plant reads it with no Python call per
    physics step.

    .. pydrake_system::

        name: human
        output_ports:
        - wrench
    """

    def __init__(self, pushes: Sequence[Push]):
        super().__init__()
        self._pushes = self.DeclareAbstractParameter(
            AbstractValue.Make(tuple(pushes)))
        self.DeclareVectorOutputPort(
            "wrench", 6, self._calc_wrench,
            prerequisites_of_calc={self.time_ticket(),
                                   self.all_parameters_ticket()})

    def pushes(self, context) -> tuple[Push, ...]:
        return context.get_abstract_parameter(self._pushes).get_value()

    def set_pushes(self, context, pushes: Sequence[Push]) -> None:
        context.get_mutable_abstract_parameter(self._pushes).set_value(
            tuple(pushes))

    def _calc_wrench(self, context, output):
        output.SetFromVector(wrench_at(self.pushes(context), context.get_time()))


def AddHuman(builder: DiagramBuilder, *, plant: MultibodyPlant, body: RigidBody,
             pushes: Sequence[Push], period: float, p_BoBq_B=np.zeros(3)
             ) -> Human:
    """Adds ``human`` pushing ``body`` of ``plant``, its wrench held each ``period``.

    The pushes act at the point ``p_BoBq_B`` of the body (default its origin).

    The wrench is sampled every ``period`` s by a ZeroOrderHold named
    ``human_hold`` and drives the plant's ``applied_spatial_force`` input
    until the next sample (``AddHumanHold``: each sample is taken half a
    plant step before the control step it acts from). With the 10 ms
    default, the held wrench of a 10 N, 0.75 s push is within
    ``10 N pi / 0.75 s * 10.5 ms = 0.44 N`` of the smooth profile.
    """
    human = builder.AddNamedSystem("human", Human(pushes))
    AddHumanHold(builder, wrench=human.GetOutputPort("wrench"), plant=plant,
                 body=body, p_BoBq_B=p_BoBq_B, period=period)
    return human


def AddHumanHold(builder: DiagramBuilder, *, wrench: OutputPort,
                 plant: MultibodyPlant, body: RigidBody, p_BoBq_B,
                 period: float) -> None:
    """Holds a human's ``wrench`` every ``period`` and applies it to ``plant``.

    ``human_hold`` (Drake's ZeroOrderHold, 6; zero before its first sample)
    samples it half a plant step ``h`` before each control step ``t_k``,
    between two plant steps, so that the held value acts from the control
    step on: over ``[t_k, t_k + period)`` the plant feels the human's wrench
    at time ``t_k - h/2`` and the plant state of ``t_k`` (the one the
    control step reads). (A sample at ``t_k`` itself would act only from
    ``t_k + h``, as every discrete update at ``t_k`` reads the values before
    the updates, and a sensor read at ``t_k`` would see the wrench of the
    period before. Half a step, not a whole one: a sample time that ties
    with a plant step up to round-off would fall on either side of it.)
    ``human_force`` applies the held wrench at the point ``p_BoBq_B`` of
    ``body``; it reads only the hold's state, so Drake computes it once per
    period.
    """
    hold = builder.AddNamedSystem("human_hold", ZeroOrderHold(
        period, 6, offset_sec=period - 0.5 * plant.time_step()))
    force = builder.AddNamedSystem("human_force", AppliedForce(
        body.index(), p_BoBq_B))
    builder.Connect(wrench, hold.get_input_port())
    builder.Connect(hold.get_output_port(), force.get_input_port())
    builder.Connect(force.get_output_port(),
                    plant.get_applied_spatial_force_input_port())
