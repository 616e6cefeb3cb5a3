"""Speed of the momentum-based controller per 10 ms step, and its QP solvers compared.

    python benchmarks/momentum_qp.py --out F [--steps N]

The plant is the raw whole-body ``iCubGazeboV2_5`` of the icub-models package
with a floating base (:func:`floating_icub`, also the fixture of
``tests/test_momentum_qp.py``), standing on both feet at a bent-knee posture;
the contacts are the two soles (and an inactive seat contact under the
pelvis). Each step perturbs the state a little (velocities, CoM reference), so
the solver does not see one problem twice. Per solver it reports the medians of
``control_ms`` (the whole step: dynamics terms, QP update and solve) and
``qp_ms`` (the solver calls), and the accuracy against Clarabel's optimum.
The JSON file holds the numbers; medians and ratios come from one run, on a
shared machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
import xml.etree.ElementTree as ET
from importlib.metadata import version

import icub_models
import numpy as np
from pydrake.geometry import Box, HalfSpace, ProximityProperties, Sphere
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    CoulombFriction,
    MultibodyPlantConfig,
)
from pydrake.multibody.tree import FixedOffsetFrame
from pydrake.systems.framework import DiagramBuilder

from trajadv_drake.method.whole_body.contacts import Contact
from trajadv_drake.method.whole_body.momentum_controller import MomentumController

SOLE = dict(x_range=(-0.04, 0.09), y_range=(-0.02, 0.02))  # CoP rectangle, inside the spheres
SPHERE_X, SPHERE_Y, RADIUS = (-0.05, 0.10), (-0.03, 0.03), 0.002  # point contacts per sole
TORQUE_LIMIT = 60.0  # Nm, the authors' Sat.torque (the URDF's 50000 are placeholders)
# A bent-knee standing posture, both legs alike (hip pitch, knee; ankle levels the sole).
STANCE = {"hip_pitch": 0.3, "knee": -0.6, "shoulder_pitch": -0.3, "shoulder_roll": 0.3,
          "elbow": 0.5}
SEATED = {"hip_pitch": 1.4, "knee": -1.4, "shoulder_pitch": -0.3, "shoulder_roll": 0.3,
          "elbow": 0.5}
# The pelvis's contact plane below root_link, and its spheres (root_link x points backward).
SEAT_DEPTH, SEAT_SPHERE_X, SEAT_SPHERE_Y = 0.1, (-0.04, 0.06), (-0.03, 0.03)


def _urdf_text() -> str:
    """The source URDF without Gazebo tags, visuals and collisions, with actuators.

    The neck and wrist joints are welded: the authors control 23 joints (torso,
    arms to the elbow, legs; ``ROBOT_DOF = 23`` in their ``configRobot.m``), and
    the wrists' tiny inertias would need a faster loop than 10 ms.
    """
    root = ET.parse(icub_models.get_model_file("iCubGazeboV2_5")).getroot()
    for parent in list(root.iter()):
        for child in list(parent):
            if child.tag in ("gazebo", "visual", "collision"):
                parent.remove(child)
    for joint in root.findall("joint"):
        if joint.get("type") != "revolute":
            continue
        if any(part in joint.get("name") for part in ("neck", "wrist")):
            joint.set("type", "fixed")  # the authors' 23 controlled joints, as their model
            continue
        limit = joint.find("limit")
        limit.set("effort", str(min(float(limit.get("effort")), TORQUE_LIMIT)))
        name = joint.get("name")
        trans = ET.SubElement(root, "transmission", {"name": f"{name}_tr"})
        ET.SubElement(trans, "type").text = "transmission_interface/SimpleTransmission"
        ET.SubElement(ET.SubElement(trans, "joint", {"name": name}), "hardwareInterface").text = (
            "hardware_interface/EffortJointInterface")
        ET.SubElement(ET.SubElement(trans, "actuator", {"name": f"{name}_motor"}),
                      "mechanicalReduction").text = "1"
    return ET.tostring(root, encoding="unicode")


def floating_icub(time_step: float = 0.0, ground: bool = False, seated: bool = False):
    """``(builder, plant, q0)``: the floating-base iCub with soles at z = 0.

    Standing at a bent-knee posture, or ``seated`` (thighs about horizontal)
    with its pelvis on a stool. Frames ``l_contact``/``r_contact`` are on the
    soles' ground plane (below the point-contact spheres); ``seat_contact``
    is under the pelvis (below its spheres). With ``ground`` the soles and
    the pelvis get four spheres each, the world a half space and, seated, a
    stool whose top is at ``seat_contact``.
    """
    stool = None
    if seated and ground:  # where the pelvis is at the seated posture
        _, plant, q0 = _build(time_step, False, True, None)
        ctx = plant.CreateDefaultContext()
        plant.SetPositions(ctx, q0)
        stool = plant.GetFrameByName("seat_contact").CalcPoseInWorld(ctx).translation()
    return _build(time_step, ground, seated, stool)


def _build(time_step, ground, seated, stool):
    builder = DiagramBuilder()
    config = MultibodyPlantConfig(time_step=time_step, discrete_contact_approximation="sap",
                                  contact_model="point")
    plant, scene = AddMultibodyPlant(config, builder)
    Parser(plant).AddModelsFromString(_urdf_text(), "urdf")
    friction = ProximityProperties()
    friction.AddProperty("material", "coulomb_friction", CoulombFriction(1.0, 1.0))
    for side in "lr":
        sole = plant.GetFrameByName(f"{side}_sole")
        plant.AddFrame(FixedOffsetFrame(f"{side}_contact", sole,
                                        RigidTransform([0.0, 0.0, -2 * RADIUS])))
        if ground:
            for x in SPHERE_X:
                for y in SPHERE_Y:
                    X = sole.GetFixedPoseInBodyFrame() @ RigidTransform([x, y, -RADIUS])
                    plant.RegisterCollisionGeometry(sole.body(), X, Sphere(RADIUS),
                                                    f"{side}_{x}_{y}", friction)
    pelvis = plant.GetBodyByName("root_link")
    plant.AddFrame(FixedOffsetFrame("seat_contact", pelvis.body_frame(),
                                    RigidTransform([0.0, 0.0, -SEAT_DEPTH])))
    if ground:
        plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform(), HalfSpace(),
                                        "ground", friction)
        for x in SEAT_SPHERE_X:
            for y in SEAT_SPHERE_Y:
                plant.RegisterCollisionGeometry(
                    pelvis, RigidTransform([x, y, -SEAT_DEPTH + RADIUS]), Sphere(RADIUS),
                    f"seat_{x}_{y}", friction)
    if stool is not None:  # a 0.2 m box whose top is the seated pelvis's contact plane
        plant.RegisterCollisionGeometry(
            plant.world_body(), RigidTransform([stool[0], stool[1], stool[2] - 0.1]),
            Box(0.2, 0.2, 0.2), "stool", friction)
    plant.Finalize()
    ctx = plant.CreateDefaultContext()
    posture = SEATED if seated else STANCE
    for side in "lr":
        for joint, angle in posture.items():
            plant.GetJointByName(f"{side}_{joint}").set_angle(ctx, angle)
        # The ankle pitch axis is the hip's and knee's, reversed: this levels the sole.
        plant.GetJointByName(f"{side}_ankle_pitch").set_angle(
            ctx, posture["hip_pitch"] + posture["knee"])
    base = plant.GetBodyByName("root_link")
    X_WS = plant.GetFrameByName("l_contact").CalcPoseInWorld(ctx)
    X_WB = plant.EvalBodyPoseInWorld(ctx, base)
    # Rotate and shift the base so that the left contact frame is the world's
    # xy plane, z up (the right one follows, the legs being symmetric).
    X_target = RigidTransform(RotationMatrix.MakeZRotation(0.0),
                              [X_WS.translation()[0], X_WS.translation()[1], 0.0])
    plant.SetFreeBodyPose(ctx, base, X_target @ X_WS.inverse() @ X_WB)
    return builder, plant, plant.GetPositions(ctx)


def contacts(mu: float = 1.0 / 3.0):
    """The two soles and the seat contact (under the pelvis), generic Contacts."""
    return [Contact("l_contact", mu=mu, **SOLE), Contact("r_contact", mu=mu, **SOLE),
            Contact("seat_contact", x_range=(-0.025, 0.05), y_range=(-0.025, 0.025), mu=mu)]


def _run(solvers, steps: int, seed: int = 0):
    """Per solver: timings and per-step torques and momentum residuals.

    The solvers take turns on the same perturbed states, so the machine's
    load falls on them alike and their answers are to the same problems.
    """
    _, plant, q0 = floating_icub()
    ctrls = {s: MomentumController(plant, contacts(), solver=s) for s in solvers}
    ctx = plant.CreateDefaultContext()
    rng = np.random.default_rng(seed)
    plant.SetPositions(ctx, q0)
    com0 = plant.CalcCenterOfMassPositionInWorld(ctx)
    posture = q0[ctrls[solvers[0]].dynamics.act_q]
    active = np.array([True, True, False])
    logs = {s: {"control": [], "qp": [], "tau": [], "residual": [], "ok": 0} for s in solvers}
    for k in range(steps):
        v = 0.02 * rng.standard_normal(plant.num_velocities())
        ref = np.concatenate([com0 + 0.01 * rng.standard_normal(3), np.zeros(6)])
        for solver in solvers[k % 2:] + solvers[:k % 2]:
            plant.SetPositions(ctx, q0)
            plant.SetVelocities(ctx, v)  # new values: the plant's caches recompute
            start = time.perf_counter()
            tau, sol, terms, target = ctrls[solver].compute(ctx, ref, active, posture,
                                                            np.zeros(3))
            log = logs[solver]
            log["control"].append(1e3 * (time.perf_counter() - start))
            log["qp"].append(1e3 * sol.solve_time_s)
            log["tau"].append(tau)
            log["residual"].append(np.linalg.norm(
                terms.A @ sol.wrenches + terms.gravity_wrench - target))
            log["ok"] += sol.success
    report = {s: dict(control_ms_median=float(np.median(log["control"])),
                      qp_ms_median=float(np.median(log["qp"])),
                      control_ms_p90=float(np.percentile(log["control"], 90)),
                      qp_ms_p90=float(np.percentile(log["qp"], 90)),
                      momentum_residual_median=float(np.median(log["residual"])),
                      successes=log["ok"], steps=steps) for s, log in logs.items()}
    return report, {s: np.array(log["tau"]) for s, log in logs.items()}, \
        {s: np.array(log["residual"]) for s, log in logs.items()}


def _closed_loop(seconds: float = 1.0):
    """Wall time of the standing loop (SAP at 1 ms, the controller at 10 ms)."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.primitives import ConstantVectorSource

    builder, plant, q0 = floating_icub(time_step=1e-3, ground=True)
    ctrl = builder.AddSystem(MomentumController(plant, contacts()))
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q0)
    com0 = plant.CalcCenterOfMassPositionInWorld(ctx)
    for port, value in (("com_reference", np.concatenate([com0, np.zeros(6)])),
                        ("contacts_active", [1.0, 1.0, 0.0]),
                        ("posture_reference", q0[ctrl.dynamics.act_q])):
        src = builder.AddSystem(ConstantVectorSource(np.asarray(value, dtype=float)))
        builder.Connect(src.get_output_port(), ctrl.GetInputPort(port))
    builder.Connect(plant.get_state_output_port(), ctrl.GetInputPort("plant_state"))
    builder.Connect(ctrl.GetOutputPort("tau"), plant.get_actuation_input_port())
    sim = Simulator(builder.Build())
    plant.SetPositions(plant.GetMyMutableContextFromRoot(sim.get_mutable_context()), q0)
    sim.Initialize()
    start = time.perf_counter()
    sim.AdvanceTo(seconds)
    wall = time.perf_counter() - start
    com = plant.CalcCenterOfMassPositionInWorld(
        plant.GetMyContextFromRoot(sim.get_context()))
    return dict(simulated_s=seconds, wall_s=wall, realtime_factor=seconds / wall,
                com_drift_m=float(np.linalg.norm(com - com0)))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="the JSON file to write")
    parser.add_argument("--steps", type=int, default=300)
    args = parser.parse_args(argv)
    report = {"machine": {"cores": os.cpu_count(), "python": platform.python_version(),
                          "drake": version("drake"),
                          "load_average_before": list(os.getloadavg())},
              "steps": args.steps}
    timings, taus, residuals = _run(("clarabel", "osqp"), args.steps)
    report.update(timings)
    # Accuracy against Clarabel's (interior-point) optimum: the torques and the
    # momentum residual |A f + W_g - Hdot*| the solutions give.
    report["osqp"]["max_tau_diff_vs_clarabel_Nm"] = float(
        np.max(np.abs(taus["osqp"] - taus["clarabel"])))
    report["osqp"]["max_momentum_residual_diff_vs_clarabel"] = float(
        np.max(np.abs(residuals["osqp"] - residuals["clarabel"])))
    report["qp_ms_ratio_osqp_over_clarabel"] = (report["osqp"]["qp_ms_median"]
                                                / report["clarabel"]["qp_ms_median"])
    report["closed_loop_standing"] = _closed_loop()
    report["machine"]["load_average_after"] = list(os.getloadavg())
    with open(args.out, "w") as f:
        json.dump(report, f, indent=2)
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
