"""The bare whole-body iCub seated on the chair: its speed and its rest.

    python benchmarks/standup_bare.py --out standup_bare.json [--duration 5]
                                      [--seat-height 0.20] [--repeats 3]

The robot of ``robots.icub_seated`` (1 ms, SAP, point contact) starts at rest
in ``seated_posture`` and is held there by the plant's own PD-controlled
actuators (``JointActuator.set_controller_gains``, desired state a fixed
input, zero feed-forward actuation): no Python in the loop. Written:

``bare_rtf``
    simulated seconds over the wall seconds of ``Simulator.AdvanceTo``
    alone (the diagram built and the simulator initialized before the clock
    starts), the median of ``--repeats`` runs (the machine is shared; each
    run's value is in ``bare_rtf_runs``): the denominator of "the closed loop
    at least 0.3x the bare humanoid".
``seat_normal_N``, ``feet_normal_N``, ``weight_N``, ``force_balance``
    the vertical contact forces on the seat and on the ground at the end,
    m g, and their sum over m g (1 at rest).
``com_drift_m``, ``seat_slip_m``, ``root_drift_m``
    how far the CoM, the rear thigh contact points and the pelvis moved from
    the start (after the first ``SETTLE`` s, in which the contacts take the
    load) to the end.
and the model's size: bodies, nq, nv, nu, total mass.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
from pydrake.multibody.tree import PdControllerGains
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from trajadv_drake.robots import icub_seated

KP = 300.0  # N m/rad, every joint
KD = 10.0  # N m s/rad
SETTLE = 0.2  # s


def build(seat_height: float, kp: float = KP, kd: float = KD):
    """The diagram, its context, the plant and the seated q, held by PD actuators."""
    builder = DiagramBuilder()
    plant = icub_seated.add_standup_plant(builder, seat_height)
    for index in plant.GetJointActuatorIndices():
        plant.get_joint_actuator(index).set_controller_gains(
            PdControllerGains(p=kp, d=kd))
    plant.Finalize()
    diagram = builder.Build()
    q = icub_seated.seated_posture(plant, seat_height)
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, q)
    robot = plant.GetModelInstanceByName("icub")
    q_joints = np.array([
        q[plant.get_joint_actuator(i).joint().position_start()]
        for i in plant.GetJointActuatorIndices(robot)])
    plant.get_desired_state_input_port(robot).FixValue(
        plant_context, np.concatenate([q_joints, np.zeros_like(q_joints)]))
    plant.get_actuation_input_port().FixValue(plant_context,
                                              np.zeros(plant.num_actuators()))
    return diagram, context, plant, q


def contact_loads(plant, plant_context) -> tuple[float, float]:
    """Vertical force on the robot from the seat and from the ground (N)."""
    results = plant.get_contact_results_output_port().Eval(plant_context)
    seat = feet = 0.0
    for i in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(i)
        # The force is on body B, applied by body A; one of them is the world.
        fz = info.contact_force()[2]
        if plant.get_body(info.bodyA_index()).index() != plant.world_body().index():
            fz = -fz
        if info.contact_point()[2] > 0.02:
            seat += fz
        else:
            feet += fz
    return seat, feet


def rear_thigh_points(plant, plant_context) -> np.ndarray:
    """World positions of the rear thigh spheres' bottoms, one row each."""
    rows = []
    for side in "lr":
        frame = plant.GetFrameByName(f"{side}_upper_leg_contact")
        X = frame.CalcPoseInWorld(plant_context)
        for point, rear in icub_seated._thigh_points(side):
            if rear:
                rows.append(X @ point)
    return np.array(rows)


def measure(seat_height: float = icub_seated.DEFAULT_SEAT_HEIGHT,
            duration: float = 5.0) -> dict:
    diagram, context, plant, _ = build(seat_height)
    plant_context = plant.GetMyMutableContextFromRoot(context)
    simulator = Simulator(diagram, context)
    simulator.Initialize()
    simulator.AdvanceTo(SETTLE)

    def snapshot():
        return (plant.CalcCenterOfMassPositionInWorld(plant_context),
                rear_thigh_points(plant, plant_context),
                plant.GetFrameByName("root_link").CalcPoseInWorld(plant_context)
                .translation())

    com0, thigh0, root0 = snapshot()
    wall = time.perf_counter()
    simulator.AdvanceTo(SETTLE + duration)
    wall = time.perf_counter() - wall
    com1, thigh1, root1 = snapshot()
    seat, feet = contact_loads(plant, plant_context)
    mass = plant.CalcTotalMass(plant_context)
    weight = mass * 9.81
    return {
        "seat_height_m": seat_height,
        "duration_s": duration,
        "bare_rtf": duration / wall,
        "bodies": plant.num_bodies() - 1,  # without the world
        "nq": plant.num_positions(),
        "nv": plant.num_velocities(),
        "nu": plant.num_actuators(),
        "mass_kg": mass,
        "seat_normal_N": seat,
        "feet_normal_N": feet,
        "weight_N": weight,
        "force_balance": (seat + feet) / weight,
        "com_drift_m": float(np.linalg.norm(com1 - com0)),
        "seat_slip_m": float(np.linalg.norm(thigh1 - thigh0, axis=1).max()),
        "root_drift_m": float(np.linalg.norm(root1 - root0)),
        "gains": {"kp": KP, "kd": KD},
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="JSON file to write")
    parser.add_argument("--duration", type=float, default=5.0, help="simulated s")
    parser.add_argument("--seat-height", type=float,
                        default=icub_seated.DEFAULT_SEAT_HEIGHT, help="m")
    parser.add_argument("--repeats", type=int, default=3, help="runs, median RTF")
    args = parser.parse_args(argv)
    runs = [measure(args.seat_height, args.duration)
            for _ in range(max(1, args.repeats))]
    result = runs[0] | {"bare_rtf": float(np.median([r["bare_rtf"] for r in runs])),
                        "bare_rtf_runs": [r["bare_rtf"] for r in runs]}
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
