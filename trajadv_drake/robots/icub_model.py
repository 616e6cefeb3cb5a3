"""Generate the iCub limb models used by the simulation (``models/``).

The source is the full-body ``iCubGazeboV2_5`` URDF shipped by the
``icub-models`` package (robotology, Istituto Italiano di Tecnologia,
CC BY-SA 4.0).  :func:`generate` derives from it a small, self-contained
model of one limb (a ``Limb``: the right leg of ``icub_leg``, the right arm
of ``icub_arm``) that Drake loads directly:

* only the limb's serial chain from its root link to its tip link is kept
  (found by walking the source joint tree), plus its frame links (the
  leg's ``r_sole``), each attached to a link of the chain;
* inertials, joints (origins, axes, limits, dynamics) and visual origins and
  colours are copied verbatim, i.e. with the very same attribute strings;
* every ``<collision>`` and every ``<gazebo>`` tag is dropped (the limb
  touches nothing);
* each visual binary STL is converted to a Wavefront OBJ (Drake's viewer
  cannot show STL), in the limb's own mesh folder.  The URDF ``scale`` is
  baked into the vertices, so the OBJ files are in meters and the generated
  ``<mesh>`` has no ``scale``;
* one ``SimpleTransmission`` per revolute joint is added, so that
  MultibodyPlant creates the actuators ``<joint>_motor`` (in chain order)
  with the effort limit of the joint's ``<limit effort=...>``.

The output is deterministic: rerunning produces byte-identical files.
"""

from __future__ import annotations

import copy
import importlib.metadata
import pathlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib.resources import files
from pathlib import Path

import icub_models
import numpy as np

from ..common.errors import InputError
from ..common.output import staged_dir

SOURCE_ROBOT = "iCubGazeboV2_5"


@dataclass(frozen=True)
class Limb:
    """What of the source model one limb's model keeps, and how it is named."""

    urdf: str  # the generated file, e.g. "icub_right_leg.urdf"
    robot: str  # the generated <robot name>
    root: str  # the chain's first link (welded to the world by the station)
    tip: str  # the chain's last link
    frames: tuple[str, ...]  # frame links kept, each attached to a chain link
    meshes: str  # its own folder of OBJ meshes, beside the URDF
    subset: str  # for the header: "the right leg"
    options: str  # for the header: the CLI options that regenerate it
    # For the header: the Python statements that regenerate it, with a
    # {robot_arg} placeholder for a source robot other than SOURCE_ROBOT.
    command: str


def committed_model(name: str) -> Path:
    """A model of ``models/`` (e.g. ``icub_right_leg.urdf``).

    In a source checkout it sits beside the package; an installed wheel
    carries it as the package ``trajadv_drake.models``.
    """
    checkout = Path(__file__).resolve().parents[2] / "models" / name
    if checkout.is_file():
        return checkout
    try:
        return Path(str(files("trajadv_drake.models") / name))
    except ModuleNotFoundError:  # neither: add_robot_plant says it is missing
        return checkout


_PACKAGE_PREFIX = "package://iCub/"

# Binary STL: 80-byte header, uint32 triangle count, then 50-byte records.
_STL_RECORD = np.dtype(
    [("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attr", "<u2")]
)


def generate(out_dir: pathlib.Path, limb: Limb, robot: str = SOURCE_ROBOT
             ) -> pathlib.Path:
    """Write ``out_dir/<limb.urdf>`` and ``out_dir/<limb.meshes>/*.obj``.

    Everything is first written to a temporary sibling directory of
    ``out_dir``; only when that succeeded are the URDF and the limb's mesh
    folder moved into ``out_dir`` (other files in ``out_dir``, such as the
    other limb's model, are left alone).  A failure therefore never leaves
    a half-written model.

    Args:
        out_dir: destination folder (created if missing).
        limb: the chain to keep.
        robot: name of an ``icub-models`` robot.

    Returns:
        The path of the generated URDF.

    Raises:
        ValueError: unknown robot, or a source model lacking the chain.
        FileNotFoundError: a source file (URDF or mesh) does not exist.
    """
    out_dir = pathlib.Path(out_dir)
    robots = sorted(icub_models.get_robot_names())
    if robot not in robots:
        raise InputError(
            f"unknown robot {robot!r}; available: {', '.join(robots)}"
        )
    # Same file as icub_models.get_model_file(robot), with our error message.
    source = icub_models.get_models_path() / robot / "model.urdf"
    require_file(source)
    version = importlib.metadata.version("icub-models")
    robot_xml, meshes = _build_limb(ET.parse(source).getroot(), limb)

    # Only the URDF and the limb's meshes are replaced; the other limb's
    # model and LICENSE.md stay.
    with staged_dir(out_dir) as tmp:
        (tmp / limb.meshes).mkdir()
        provenance = f"icub-models {version} {robot}"
        for obj_name, (stl_path, scale) in meshes.items():
            _stl_to_obj(stl_path, scale, tmp / limb.meshes / obj_name, provenance)
        ET.indent(robot_xml, space="  ")
        body = ET.tostring(robot_xml, encoding="unicode")
        text = _header(version, robot, limb) + body + "\n"
        (tmp / limb.urdf).write_bytes(text.encode("utf-8"))
    return out_dir / limb.urdf


def _build_limb(src: ET.Element, limb: Limb) -> tuple[ET.Element, dict]:
    """Return the limb's ``<robot>`` element and its meshes to convert.

    The meshes are a dict ``obj file name -> (stl path, scale)``, in the
    order the visuals appear.
    """
    links = {link.get("name"): link for link in src.findall("link")}
    # child link name -> the joint attaching it to its parent
    joint_to_child = {j.find("child").get("link"): j for j in src.findall("joint")}

    # Walk up from the tip to the root, then reverse to get chain order.
    joints = []
    link = limb.tip
    while link != limb.root:
        if link not in joint_to_child:
            raise InputError(
                f"source model has no joint chain {limb.root} -> {limb.tip}"
                f" (no parent joint for {link!r})"
            )
        joints.append(joint_to_child[link])
        link = joints[-1].find("parent").get("link")
    joints.reverse()
    chain = {limb.root} | {j.find("child").get("link") for j in joints}
    for frame in limb.frames:
        extra = joint_to_child.get(frame)
        if extra is None or extra.find("parent").get("link") not in chain:
            raise InputError(
                f"source model has no link {frame!r} attached to the chain"
                f" {limb.root} -> {limb.tip}"
            )
        joints.append(extra)

    robot = ET.Element("robot", {"name": limb.robot})
    meshes = {}
    robot.append(_copy_link(links[limb.root], meshes, limb.meshes))
    for joint in joints:
        robot.append(_copy_link(links[joint.find("child").get("link")], meshes,
                                limb.meshes))
        robot.append(copy.deepcopy(joint))
    for joint in joints:
        if joint.get("type") == "revolute":
            robot.append(transmission(joint.get("name")))
    return robot, meshes


def _copy_link(src: ET.Element, meshes: dict, mesh_dir: str) -> ET.Element:
    """Copy a link's inertial and visuals; re-point meshes to local OBJs."""
    link = ET.Element("link", {"name": src.get("name")})
    for child in src:
        if child.tag not in ("inertial", "visual"):
            continue  # drops <collision> (and anything else)
        child = copy.deepcopy(child)
        for mesh in child.iter("mesh"):
            stl_path = resolve(mesh.get("filename", ""))
            scale = tuple(float(s) for s in mesh.get("scale", "1 1 1").split())
            obj_name = stl_path.stem + ".obj"
            if meshes.setdefault(obj_name, (stl_path, scale)) != (stl_path, scale):
                raise InputError(
                    f"mesh {obj_name} is used with two different files or scales"
                )
            mesh.attrib = {"filename": f"{mesh_dir}/{obj_name}"}
        link.append(child)
    return link


def transmission(joint_name: str) -> ET.Element:
    """A SimpleTransmission, which Drake's parser turns into an actuator."""
    trans = ET.Element("transmission", {"name": f"{joint_name}_transmission"})
    ET.SubElement(trans, "type").text = "transmission_interface/SimpleTransmission"
    joint = ET.SubElement(trans, "joint", {"name": joint_name})
    ET.SubElement(joint, "hardwareInterface").text = (
        "hardware_interface/EffortJointInterface"
    )
    actuator = ET.SubElement(trans, "actuator", {"name": f"{joint_name}_motor"})
    ET.SubElement(actuator, "mechanicalReduction").text = "1"
    return trans


# Every generated model's provenance and licence, in its header comment.
DERIVED_FROM = (
    "  Derived from the iCub model of the robotology/icub-models project,\n"
    "  Copyright Istituto Italiano di Tecnologia (IIT), licensed under the\n"
    "  Creative Commons Attribution-ShareAlike 4.0 International licence\n"
    "  (CC BY-SA 4.0, https://creativecommons.org/licenses/by-sa/4.0/).\n")


def _header(version: str, robot: str, limb: Limb) -> str:
    """XML declaration and the provenance / licence comment."""
    robot_arg = "" if robot == SOURCE_ROBOT else f", {robot!r}"
    # An XML comment may not contain "--", so the CLI options are spelled
    # out and the equivalent Python command is given verbatim.
    return (
        '<?xml version="1.0" encoding="utf-8"?>\n'
        "<!--\n"
        f"  Generated from icub-models {version} {robot} by `trajadv model`\n"
        f"  with {limb.options} (see models/LICENSE.md), i.e.\n"
        '    python -c "from pathlib import Path; '
        f"{limb.command.format(robot_arg=robot_arg)}\"\n"
        "  Do not edit by hand.\n"
        "\n"
        f"{DERIVED_FROM}"
        f"  Changes: subset to {limb.subset}, collisions and gazebo tags removed,\n"
        "  meshes converted from STL to OBJ, transmissions added.\n"
        "  This derived model is released under the same licence.\n"
        "-->\n"
    )


def resolve(uri: str) -> pathlib.Path:
    """Map ``package://iCub/...`` to the file installed by icub-models."""
    if not uri.startswith(_PACKAGE_PREFIX):
        raise InputError(
            f"unsupported mesh URI {uri!r} (expected {_PACKAGE_PREFIX}...)"
        )
    path = icub_models.get_models_path().parent / uri[len(_PACKAGE_PREFIX):]
    require_file(path)
    return path


def require_file(path: pathlib.Path) -> None:
    if not path.is_file():
        raise FileNotFoundError(f"source file not found: {path}")


def read_binary_stl(path: pathlib.Path) -> np.ndarray:
    """Return the triangles of a binary STL as a (n, 3, 3) float32 array."""
    data = path.read_bytes()
    count = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
    if count < 0 or len(data) != 84 + count * _STL_RECORD.itemsize:
        raise InputError(f"not a binary STL file: {path}")
    return np.frombuffer(data, _STL_RECORD, count, offset=84)["vertices"]


def _stl_to_obj(
    stl_path: pathlib.Path, scale: tuple, obj_path: pathlib.Path, provenance: str
) -> None:
    """Convert a binary STL into a compact OBJ with ``scale`` applied."""
    corners = read_binary_stl(stl_path).reshape(-1, 3)
    # Merge identical corners; keep first-occurrence order for locality.
    unique, first, inverse = np.unique(
        corners, axis=0, return_index=True, return_inverse=True
    )
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    vertices = unique[order].astype(np.float64) * np.asarray(scale)
    faces = rank[inverse.reshape(-1)].reshape(-1, 3)
    # Drop triangles that collapsed to a segment or a point.
    a, b, c = faces.T
    faces = faces[(a != b) & (b != c) & (a != c)]
    write_obj(obj_path, vertices, faces, scale,
              f"{stl_path.name} from {provenance}, scaled by "
              f"{' '.join(f'{s:g}' for s in scale)} (meters).")


def write_obj(obj_path: pathlib.Path, vertices: np.ndarray, faces: np.ndarray,
              scale: tuple, description: str) -> None:
    """Writes an OBJ mesh: ``description`` and the licence note as its header,
    the vertices (m) and the faces (0-based), wound back where ``scale``
    mirrors the mesh."""
    if np.prod(scale) < 0:
        faces = faces[:, ::-1]  # a mirroring scale flips the winding
    header = (f"# {description}\n"
              "# CC BY-SA 4.0, Istituto Italiano di Tecnologia; see LICENSE.md.\n")
    with open(obj_path, "wb") as f:
        f.write(header.encode("utf-8"))
        np.savetxt(f, vertices, fmt="v %.6g %.6g %.6g")
        np.savetxt(f, faces + 1, fmt="f %d %d %d")


