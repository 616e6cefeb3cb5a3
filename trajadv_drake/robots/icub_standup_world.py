"""The whole-body iCub's world: seated, helped at the hands, to stand up.

``add_standup_world`` builds, for a scenario's ``standup`` section, what
the stand-up has besides the method: the seated iCub (``icub_seated``, a
discrete plant with the seat and the ground), the plan (``make_plan``: the
CoM's minimum-jerk path through the authors' phases and the posture
profile), the task (``CoMTask`` with the hands as its interaction frames),
the helper at the hands and their reading (``world.hands_help``: the
scenario's ``wrenches``, half on each hand, ``human.model: spring``, or a
recorded pull replayed at the hands, ``human.model: recorded``; no helper
pulls nothing), and the force plates under the feet and the thighs
(``ContactLoad``). What the momentum-based controller reads of the robot
is its ``WholeBody``: the contacts (soles, thighs), the plan's postures,
the authors' postural stiffness, the seat-off rule on the feet's measured
load and the seat's gradual unload (``contact_switch``), the joints kept
off their limits.

The log adds the stand-up's columns (``icub_standup_verdict``) and its
verdict to the summary. A run the physics cannot finish is recorded, not
raised: its log up to there and why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from ..common.spatial import paper_to_drake
from ..method.core.minimum_jerk import MinimumJerk, MinimumJerkProfile
from ..method.tasks.com_task import CoMTask
from ..method.whole_body.contact_switch import ContactSwitch
from ..method.whole_body.momentum_choice import WholeBody
from ..world.contact_depth import ContactDepth
from ..world.contact_load import ContactLoad
from ..world.hands_help import Help, add_help
from ..world.human import Human, pushes
from ..world.recorded_pull import RecordedPull, read_recording
from ..world.spring_human import spring_plan
from ..world.world import Columns, World
from . import icub_seated, icub_standup, icub_standup_verdict, icub_variants
from . import icub_whole_body as wb

THIGH_BODIES = ("l_upper_leg", "r_upper_leg")  # the bodies the thigh contacts are on


@dataclass
class Plan:
    """The CoM path, the posture profile and the targets of one stand-up."""

    phases: icub_standup.Phases
    q_start: np.ndarray
    q_stand: np.ndarray
    com_start: np.ndarray
    com_stand: np.ndarray
    path: MinimumJerk
    posture: MinimumJerkProfile


def make_plan(plant, seat_height: float, phases: icub_standup.Phases) -> Plan:
    """The stand-up plan for ``plant`` (finalized) from the seated start."""
    q0 = icub_standup.seated_start(plant, seat_height)
    q1 = icub_standup.standing_posture(plant, q0)
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q0)
    c0 = plant.CalcCenterOfMassPositionInWorld(ctx)
    heel = min(plant.GetFrameByName(f).CalcPoseInWorld(ctx).translation()[0]
               for f in icub_standup.SOLES) + wb.SOLE_X[0]
    plant.SetPositions(ctx, q1)
    c1 = plant.CalcCenterOfMassPositionInWorld(ctx)
    forward = c0 + icub_standup.FORWARD_COM
    transfer = forward.copy()
    transfer[0] = max(forward[0], heel + icub_standup.TRANSFER_X)
    p = phases
    path = MinimumJerk(c0, np.eye(3), [c0, forward, transfer, c1],
                       [p.balance, p.forward, p.seat_off, p.rise])
    seated = icub_standup.actuated(plant, q0)
    lean = icub_standup.with_offsets(plant, seated, icub_standup.LEAN)
    posture = MinimumJerkProfile(
        [0.0, p.balance, p.forward, p.seat_off, p.rise],
        [seated, seated, lean, lean, icub_standup.actuated(plant, q1)],
        name="standup posture")
    return Plan(phases, q0, q1, c0, c1, path, posture)


def recording_of(scenario):
    """The recorded pull of ``human.model: recorded`` (both hands'), or None."""
    if scenario.human.model != "recorded":
        return None
    return read_recording(scenario.human.recording, 6 * len(icub_standup.HANDS))


def help_of(scenario) -> Help:
    """The scenario's helper at the hands and the hands' reading (``sensor``):
    ``human.model: spring`` or ``recorded``, or the scripted ``wrenches``
    (none: no pull)."""
    sensor = scenario.sensor
    spring = scenario.human.model == "spring"
    return Help(pushes=pushes(scenario.wrenches),
                spring=spring_plan(scenario.human) if spring else None,
                recording=recording_of(scenario),
                ideal=sensor.kind == "ideal", noise_std=paper_to_drake(sensor.noise_std),
                bias=paper_to_drake(sensor.bias), cutoff=sensor.cutoff,
                dropouts=list(sensor.dropouts))


def whole_body(plant, plan: Plan, standup) -> WholeBody:
    """What the momentum-based controller reads of the seated iCub
    (``standup``: the scenario's section, the seat-off's rule)."""
    names = [plant.get_joint_actuator(a).joint().name()
             for a in plant.GetJointActuatorIndices()]
    return WholeBody(
        contacts=tuple(icub_standup.contacts(standup.friction)), posture=plan.posture,
        posture_stiffness=np.array([icub_standup.POSTURE_STIFFNESS[n] for n in names],
                                   dtype=float),
        switch=ContactSwitch(kept=len(icub_standup.SOLES), released=len(icub_standup.THIGHS),
                             load=standup.seat_off_load, psi_off=plan.phases.seat_off,
                             measured=len(icub_standup.FOOT_BODIES),
                             dwell=standup.seat_off_dwell, psi_on=plan.phases.balance,
                             release_time=standup.unload_time),
        posture_start=plan.q_start, joint_limits=icub_standup.LIMITED_JOINTS)


def add_standup_world(builder: DiagramBuilder, scenario, path_for=None) -> World:
    """Adds the seated iCub's world for ``scenario`` (its ``standup`` section).

    ``path_for`` is unused: the task's path is the plan's.
    """
    s = scenario.standup
    period = scenario.control_period
    plant = icub_seated.add_standup_plant(
        builder, s.seat_height, time_step=scenario.plant_time_step,
        model_file=icub_variants.variant_model(scenario.model.variant))
    if s.reflected_inertia:
        icub_standup.add_reflected_inertia(plant, s.reflected_inertia)
    plant.Finalize()
    plan = make_plan(plant, s.seat_height, icub_standup.Phases.of_section(s))
    plant.SetDefaultPositions(plan.q_start)
    hands = [plant.GetFrameByName(n) for n in icub_standup.HANDS]
    added = add_help(builder, plant, hands, plan.path, help_of(scenario), period,
                     icub_standup.MAX_HELP)
    feet = builder.AddNamedSystem("foot_load", ContactLoad(plant, icub_standup.FOOT_BODIES))
    # Only the thighs touch the seat: their contact force is the seat's load.
    seat = builder.AddNamedSystem("seat_load", ContactLoad(plant, THIGH_BODIES))
    for load in (feet, seat):
        builder.Connect(plant.get_contact_results_output_port(),
                        load.GetInputPort("contact_results"))
    human, noise = added.human, added.noise

    def set_person(root_context, scenario) -> None:
        context = human.GetMyMutableContextFromRoot(root_context)
        if isinstance(human, Human):
            human.set_pushes(context, pushes(scenario.wrenches))
        elif isinstance(human, RecordedPull):
            human.set_recording(context, recording_of(scenario))
        else:
            human.set_spring(context, spring_plan(scenario.human))

    def seed(root_context, value: int) -> None:
        if noise is not None:
            noise.set_seed(noise.GetMyMutableContextFromRoot(root_context), value)

    depth = builder.AddNamedSystem("contact_depth", ContactDepth())
    builder.Connect(plant.get_contact_results_output_port(),
                    depth.GetInputPort("contact_results"))
    verdict = icub_standup_verdict.Verdict(plant, plan, hands)
    return World(
        plant=plant, task=CoMTask(plant, hands), path=plan.path,
        wrench_applied=added.applied, wrench_measured=added.measured,
        set_person=set_person, seed=seed, initial_positions=plan.q_start,
        # The feet's and thighs' forces for the seat-off; the contacts for a viewer.
        outputs={"contact_forces": feet.GetOutputPort("force"),
                 "released_forces": seat.GetOutputPort("force"),
                 "contact_results": plant.get_contact_results_output_port()},
        columns=Columns(recorded={"foot_force": feet.GetOutputPort("force"),
                                  "foot_cop_world": feet.GetOutputPort("cop"),
                                  "seat_force": seat.GetOutputPort("force"),
                                  "contact_depth": depth.GetOutputPort("depth")},
                        derive=verdict.columns, summarize=verdict.summarize),
        controller_data=whole_body(plant, plan, s),
        failure="record",
        parts={"plan": plan, "hands": hands, "human": human, "help": added, "foot_load": feet,
               "seat_load": seat})
