"""Generate the whole-body iCub (``models/icub_whole_body.urdf``) for the stand-up.

The source is ``iCubGenova04`` of ``icub-models``: the same kinematics, joint
limits, link masses and centres of mass as the authors' ``iCubGazeboV2_5``,
but with the CAD inertias where V2_5 (and V2_7) set 18 small links to the
inflated ``diag(0.01, 0.01, 0.01)`` kg m^2 that Gazebo needed (a 0.25 kg
hand with a 20 cm radius of gyration). :func:`generate` writes a model with

* a floating ``root_link`` and the authors' 23 actuated joints
  (``ACTUATED``, their ``ControlledJoints`` order): one ``SimpleTransmission``
  each, so MultibodyPlant makes the actuators ``<joint>_motor`` in that order
  with the effort limit of the joint's ``<limit effort>``;
* every other revolute joint (neck, wrists) welded at ``WELDED_POSTURE``;
* every link attached by a weld merged into the body it is welded to: the
  masses add, the inertias are combined about the common centre of mass
  (Drake's ``SpatialInertia``), the visuals move along, and the link stays as
  a Drake ``<frame>`` (``r_sole``, ``r_foot``, ``r_hand_dh_frame``, ...).
  Bodies keeping only their own inertial copy it verbatim;
* contact spheres only at the soles' corners and under the thighs, with the
  frames ``*_sole_contact`` and ``*_upper_leg_contact`` (``CONTACT_FRAMES``);
* visual meshes as OBJ, simplified by vertex clustering on a ``MESH_GRID``
  grid (the full meshes would add 10 MB to the repository).

The output is deterministic: rerunning produces byte-identical files.
"""

from __future__ import annotations

import copy
import importlib.metadata
import xml.etree.ElementTree as ET
from pathlib import Path

import icub_models
import numpy as np
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.tree import RotationalInertia, SpatialInertia

from ..common.errors import InputError
from ..common.output import staged_dir
from .icub_model import (
    DERIVED_FROM,
    read_binary_stl,
    require_file,
    resolve,
    transmission,
    write_obj,
)

SOURCE_ROBOT = "iCubGenova04"
MODEL_FILE = "icub_whole_body.urdf"
MESHES = "meshes_body"
BASE = "root_link"
LEG = ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")
ARM = ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow")
ACTUATED = (("torso_pitch", "torso_roll", "torso_yaw")
            + tuple(f"{s}_{j}" for s in "lr" for j in ARM)
            + tuple(f"{s}_{j}" for s in "lr" for j in LEG))
# The joints the authors do not control, welded at these angles (rad).
WELDED_POSTURE = {j: 0.0 for j in (
    "neck_pitch", "neck_roll", "neck_yaw",
    "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw",
    "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw")}

# The foot mesh's flat bottom lies SOLE_DROP below ``*_sole`` (along its -z);
# its extent there, in the right sole's frame (the left one is mirrored).
SOLE_DROP = 0.0105
SOLE_X = (-0.066, 0.129)
SOLE_Y_RIGHT = (-0.0515, 0.0435)
SOLE_RADIUS = 0.005
# The thigh's underside near the hip (0.04 to 0.09 m from it along the thigh)
# is 0.052 m from the thigh axis, on its -x side; the frame's z points into
# the thigh, its x along it to the knee. THIGH_X: the two rows of spheres.
THIGH_OFFSET = 0.052
THIGH_X = (-0.045, 0.0)
THIGH_Y = (-0.02, 0.02)
THIGH_RADIUS = 0.01
# name -> (link it is attached to, xyz, rpy)
CONTACT_FRAMES = {
    f"{s}_sole_contact": (f"{s}_sole", (0.0, 0.0, -SOLE_DROP), (0.0, 0.0, 0.0))
    for s in "lr"} | {
    f"{s}_upper_leg_contact": (f"{s}_upper_leg", (-THIGH_OFFSET, 0.0, 0.0),
                               (0.0, np.pi / 2, 0.0)) for s in "lr"}
MU = 1.0  # Coulomb friction of every robot contact (Gazebo's chair: 1)
STIFFNESS = 1.0e5  # N/m, point contact stiffness of the robot's spheres
MESH_GRID = 0.004  # m, vertex clustering cell of the visual meshes


def sole_y(side: str) -> tuple[float, float]:
    """The sole's lateral extent in ``<side>_sole`` (m)."""
    lo, hi = SOLE_Y_RIGHT
    return (lo, hi) if side == "r" else (-hi, -lo)


def contact_spheres() -> list[tuple[str, str, tuple, float]]:
    """``(name, contact frame, centre in that frame, radius)`` of each sphere."""
    spheres = []
    for s in "lr":
        for i, (x, y) in enumerate((x, y) for x in SOLE_X for y in sole_y(s)):
            spheres.append((f"{s}_sole_{i}", f"{s}_sole_contact",
                            (x, y, SOLE_RADIUS), SOLE_RADIUS))
        for i, (x, y) in enumerate((x, y) for x in THIGH_X for y in THIGH_Y):
            spheres.append((f"{s}_thigh_{i}", f"{s}_upper_leg_contact",
                            (x, y, THIGH_RADIUS), THIGH_RADIUS))
    return spheres


def generate(out_dir: Path, robot: str = SOURCE_ROBOT) -> Path:
    """Write ``out_dir/icub_whole_body.urdf`` and ``out_dir/meshes_body/*.obj``.

    Staged like ``icub_model.generate``: nothing else of ``out_dir`` changes,
    and a failure leaves the previous model in place.
    """
    robots = sorted(icub_models.get_robot_names())
    if robot not in robots:
        raise InputError(f"--source: unknown robot {robot!r}; available: "
                         f"{', '.join(robots)}")
    source = icub_models.get_models_path() / robot / "model.urdf"
    require_file(source)
    version = importlib.metadata.version("icub-models")
    robot_xml, meshes = _build(ET.parse(source).getroot())
    with staged_dir(Path(out_dir)) as tmp:
        (tmp / MESHES).mkdir()
        provenance = f"icub-models {version} {robot}"
        for obj_name, (stl_path, scale) in meshes.items():
            _stl_to_obj_clustered(stl_path, scale, tmp / MESHES / obj_name,
                                  provenance)
        ET.indent(robot_xml, space="  ")
        text = (_header(version, robot) + ET.tostring(robot_xml, encoding="unicode")
                + "\n")
        (tmp / MODEL_FILE).write_bytes(text.encode("utf-8"))
    return Path(out_dir) / MODEL_FILE


def _pose(elem: ET.Element | None) -> RigidTransform:
    """The ``<origin>`` child of ``elem`` (identity if absent)."""
    origin = None if elem is None else elem.find("origin")
    if origin is None:
        return RigidTransform()
    xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
    return RigidTransform(RollPitchYaw(rpy), xyz)


def _num(x: float) -> str:
    """A computed number, to 12 significant digits: the last bits of a sum or
    an atan2 may differ between platforms, the written file may not."""
    x = float(x)
    return "0" if abs(x) < 1e-13 else format(x, ".12g")


def _origin(X: RigidTransform) -> ET.Element:
    rpy = RollPitchYaw(X.rotation()).vector()
    return ET.Element("origin", {"xyz": " ".join(map(_num, X.translation())),
                                 "rpy": " ".join(map(_num, rpy))})


def _build(src: ET.Element) -> tuple[ET.Element, dict]:
    """The model's ``<robot>`` and its meshes ``obj name -> (stl, scale)``."""
    links = {link.get("name"): link for link in src.findall("link")}
    joints = src.findall("joint")
    moving = {j.get("name"): j for j in joints if j.get("name") in ACTUATED}
    missing = [j for j in (*ACTUATED, *WELDED_POSTURE)
               if j not in {k.get("name") for k in joints}]
    if missing:
        raise InputError(f"--source: the model has no joint {missing[0]!r}")
    parent_of = {j.find("child").get("link"): j for j in joints}
    # Each link's body and its pose in that body, walking down from the base.
    body_of = {BASE: (BASE, RigidTransform())}
    order = [BASE]
    for link in order:
        for j in joints:
            if j.find("parent").get("link") != link:
                continue
            child = j.find("child").get("link")
            if j.get("name") in moving:
                body_of[child] = (child, RigidTransform())
            else:
                body, X_BP = body_of[link]
                body_of[child] = (body, X_BP @ _weld_pose(j))
            order.append(child)
    unmovable = [j.get("type") for j in joints
                 if j.get("type") not in ("fixed", "revolute")]
    if unmovable or len(order) != len(links):
        raise InputError("--source: the model is not a tree of revolute and "
                         "fixed joints")
    bodies = [name for name in order if body_of[name][0] == name]

    robot = ET.Element("robot", {"name": "icub", "xmlns:drake": "http://drake.mit.edu"})
    meshes = {}
    for body in bodies:
        members = [n for n in order if body_of[n][0] == body]
        robot.append(_body_link(body, members, links, body_of, meshes))
    for name in order:
        joint = parent_of.get(name)
        if joint is not None and joint.get("name") in moving:
            robot.append(_moving_joint(joint, body_of))
    for name in order:
        body, X_BL = body_of[name]
        if body != name:
            robot.append(_frame(name, body, X_BL))
    for name, (link, xyz, rpy) in CONTACT_FRAMES.items():
        body, X_BL = body_of[link]
        robot.append(_frame(name, body, X_BL @ RigidTransform(RollPitchYaw(rpy), xyz)))
    for name in ACTUATED:
        robot.append(transmission(name))
    return robot, meshes


def _weld_pose(joint: ET.Element) -> RigidTransform:
    """Child in parent for a fixed joint, or a revolute one at its posture."""
    X = _pose(joint)
    if joint.get("type") == "revolute":
        axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])
        angle = WELDED_POSTURE.get(joint.get("name"), 0.0)
        X = X @ RigidTransform(RotationMatrix(AngleAxis(angle, axis / np.linalg.norm(axis))),
                               np.zeros(3))
    return X


def _body_link(body: str, members: list[str], links: dict, body_of: dict,
               meshes: dict) -> ET.Element:
    """One body: its members' inertials lumped, their visuals, its spheres."""
    out = ET.Element("link", {"name": body})
    inertials = [(n, links[n].find("inertial")) for n in members
                 if links[n].find("inertial") is not None]
    if len(inertials) == 1 and inertials[0][0] == body:
        out.append(copy.deepcopy(inertials[0][1]))
    elif inertials:
        out.append(_lumped(inertials, body_of))
    for name in members:
        X_BL = body_of[name][1]
        for visual in links[name].findall("visual"):
            visual = copy.deepcopy(visual)
            if name != body:
                X_BV = X_BL @ _pose(visual)
                visual.remove(visual.find("origin"))
                visual.insert(0, _origin(X_BV))
            for mesh in visual.iter("mesh"):
                stl = resolve(mesh.get("filename", ""))
                scale = tuple(float(s) for s in mesh.get("scale", "1 1 1").split())
                obj = stl.stem + ".obj"
                if meshes.setdefault(obj, (stl, scale)) != (stl, scale):
                    raise InputError(f"--source: mesh {obj} is used with two "
                                     "different files or scales")
                mesh.attrib = {"filename": f"{MESHES}/{obj}"}
            out.append(visual)
    for name, frame, centre, radius in contact_spheres():
        link, xyz, rpy = CONTACT_FRAMES[frame]
        owner, X_BL = body_of[link]
        if owner == body:
            X = X_BL @ RigidTransform(RollPitchYaw(rpy), xyz) @ RigidTransform(centre)
            out.append(_sphere(name, X, radius))
    return out


def _lumped(inertials: list, body_of: dict) -> ET.Element:
    """The members' inertials as one, about their common CoM in the body frame."""
    total = SpatialInertia.Zero()
    for name, inertial in inertials:
        X_BI = body_of[name][1] @ _pose(inertial)
        a = inertial.find("inertia").attrib
        I_C = RotationalInertia(*(float(a[k]) for k in ("ixx", "iyy", "izz", "ixy",
                                                      "ixz", "iyz")))
        m = float(inertial.find("mass").get("value"))
        M = SpatialInertia.MakeFromCentralInertia(m, np.zeros(3), I_C)
        M = M.ReExpress(X_BI.rotation()).Shift(-X_BI.translation())
        total += M
    com = total.get_com()
    central = total.Shift(com).CalcRotationalInertia()
    moments = central.get_moments()
    products = central.get_products()
    out = ET.Element("inertial")
    out.append(_origin(RigidTransform(com)))
    ET.SubElement(out, "mass", {"value": _num(total.get_mass())})
    ET.SubElement(out, "inertia", {
        "ixx": _num(moments[0]), "ixy": _num(products[0]), "ixz": _num(products[1]),
        "iyy": _num(moments[1]), "iyz": _num(products[2]), "izz": _num(moments[2])})
    return out


def _moving_joint(joint: ET.Element, body_of: dict) -> ET.Element:
    """An actuated joint, re-attached to its parent's body if that is merged."""
    joint = copy.deepcopy(joint)
    parent = joint.find("parent")
    body, X_BP = body_of[parent.get("link")]
    if body != parent.get("link"):
        X_BJ = X_BP @ _pose(joint)
        origin = joint.find("origin")
        index = list(joint).index(origin)
        joint.remove(origin)
        joint.insert(index, _origin(X_BJ))
        parent.set("link", body)
    return joint


def _frame(name: str, body: str, X: RigidTransform) -> ET.Element:
    rpy = RollPitchYaw(X.rotation()).vector()
    return ET.Element("frame", {"name": name, "link": body,
                                "xyz": " ".join(map(_num, X.translation())),
                                "rpy": " ".join(map(_num, rpy))})


def _sphere(name: str, X: RigidTransform, radius: float) -> ET.Element:
    collision = ET.Element("collision", {"name": name})
    collision.append(_origin(X))
    ET.SubElement(ET.SubElement(collision, "geometry"), "sphere",
                  {"radius": _num(radius)})
    props = ET.SubElement(collision, "drake:proximity_properties")
    ET.SubElement(props, "drake:mu_dynamic", {"value": _num(MU)})
    ET.SubElement(props, "drake:mu_static", {"value": _num(MU)})
    ET.SubElement(props, "drake:point_contact_stiffness", {"value": _num(STIFFNESS)})
    return collision


def _header(version: str, robot: str) -> str:
    """XML declaration and the provenance / licence comment."""
    robot_arg = "" if robot == SOURCE_ROBOT else f", {robot!r}"
    return (
        '<?xml version="1.0" encoding="utf-8"?>\n'
        "<!--\n"
        f"  Generated from icub-models {version} {robot} by `trajadv model`\n"
        "  with the robot option set to icub (see models/LICENSE.md), i.e.\n"
        '    python -c "from pathlib import Path; '
        "from trajadv_drake.robots import icub_whole_body; "
        f"icub_whole_body.generate(Path('models'){robot_arg})\"\n"
        "  Do not edit by hand.\n"
        "\n"
        f"{DERIVED_FROM}"
        "  Changes: neck and wrists welded, links on welds merged into their\n"
        "  body (inertias lumped) and kept as frames, collisions replaced by\n"
        "  contact spheres at the soles and thighs, gazebo and sensor tags\n"
        "  removed, meshes simplified and converted from STL to OBJ,\n"
        "  transmissions added. This derived model is released under the same\n"
        "  licence.\n"
        "-->\n"
    )


def _stl_to_obj_clustered(stl_path: Path, scale: tuple, obj_path: Path,
                          provenance: str) -> None:
    """A binary STL as an OBJ in meters, simplified by vertex clustering.

    The corners falling in one ``MESH_GRID`` cell become one vertex (their
    mean); triangles left with fewer than three distinct vertices, and
    repeated triangles, are dropped.
    """
    corners = read_binary_stl(stl_path).reshape(-1, 3).astype(np.float64)
    corners = corners * np.asarray(scale)
    cells = np.floor(corners / MESH_GRID).astype(np.int64)
    _, first, inverse = np.unique(cells, axis=0, return_index=True,
                                  return_inverse=True)
    inverse = inverse.reshape(-1)
    order = np.argsort(first)  # vertices in first-occurrence order
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    ids = rank[inverse]
    counts = np.bincount(ids, minlength=order.size)[:, None]
    vertices = np.zeros((order.size, 3))
    np.add.at(vertices, ids, corners)
    vertices /= counts
    faces = ids.reshape(-1, 3)
    a, b, c = faces.T
    faces = faces[(a != b) & (b != c) & (a != c)]
    _, keep = np.unique(np.sort(faces, axis=1), axis=0, return_index=True)
    faces = faces[np.sort(keep)]
    write_obj(obj_path, vertices, faces, scale,
              f"{stl_path.name} from {provenance}, scaled by "
              f"{' '.join(f'{s:g}' for s in scale)} (meters), vertices clustered"
              f" on a {MESH_GRID * 1000:g} mm grid.")
