"""Keyframes of a stand-up drawn from the robot's visual meshes (a side view).

Each visual mesh of the run's whole-body model is placed at its body's pose
for the keyframe's ``q`` (MultibodyPlant's forward kinematics) and drawn as
the convex hull of its vertices projected on the world's x-z plane (of its
extreme vertices, ``support_points``): the
robot seen from its right, the far (left) side first and paler, with the
seat's box and the ground. Enough to see the torso's lean and where the arms
are against the legs; not a rendering.

The keyframes (``keyframes``): seated (the first sample), leaning (psi at
the end of the plan's lean), seat-off (the measured ``seat_off_s``) and
standing (the last sample).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from matplotlib.patches import Polygon, Rectangle
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.framework import DiagramBuilder

from ..robots import icub_seated, icub_standup, icub_variants
from ..runs.scenario import load_scenario

SIDE_COLORS = {"l": "#c9ced6", "r": "#5c6b7a", "": "#8a96a3"}  # far, near, middle


def mesh_visuals(urdf: Path) -> list[tuple[str, RigidTransform, np.ndarray]]:
    """``(link, X_LG, vertices in G)`` of each ``<visual><mesh>`` of ``urdf``."""
    out = []
    for link in ET.parse(urdf).getroot().findall("link"):
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None:
                continue
            origin = visual.find("origin")
            xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None
                                      else "0 0 0").split()]
            rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None
                                      else "0 0 0").split()]
            lines = (urdf.parent / mesh.get("filename")).read_text().splitlines()
            vertices = np.array([[float(x) for x in line.split()[1:4]]
                                 for line in lines if line.startswith("v ")])
            out.append((link.get("name"), RigidTransform(RollPitchYaw(rpy), xyz),
                        support_points(vertices)))
    return out


def support_points(vertices: np.ndarray, count: int = 256) -> np.ndarray:
    """The mesh's extreme vertices along ``count`` directions spread over the
    sphere (a Fibonacci lattice): points of its convex hull, whose projected
    hull is the mesh's silhouette to within their spacing."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    phi = np.pi * (1.0 + 5.0**0.5) * k
    r = np.sqrt(1.0 - z**2)
    directions = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)
    return vertices[np.unique(np.argmax(vertices @ directions.T, axis=0))]


def convex_hull(points: np.ndarray) -> np.ndarray:
    """The 2-D convex hull of ``points`` (n x 2), counter-clockwise (monotone chain)."""
    pts = sorted(set(map(tuple, np.round(points, 6))))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and _turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    return np.array(half(pts) + half(reversed(pts)))


def _turn(o, a, b) -> float:
    """The z of ``(a - o) x (b - o)``: > 0 for a counter-clockwise turn."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def keyframes(arrays: Mapping[str, np.ndarray], summary: Mapping) -> list[tuple[str, int]]:
    """``(label, sample)`` of the module docstring's keyframes."""
    t, psi = arrays["t"], arrays["psi"]
    s = load_scenario(data=summary["scenario"]).standup
    lean_end = icub_standup.Phases.of_section(s).forward
    frames = [("seated", 0), ("leaning", int(min(np.searchsorted(psi, lean_end), len(t) - 1)))]
    if summary.get("seat_off_s") is not None:
        frames.append(("seat-off", int(np.searchsorted(t, summary["seat_off_s"] - 1e-9))))
    frames.append(("standing" if summary.get("stood_up") else "end", len(t) - 1))
    return frames


class KeyframeDrawer:
    """Draws a run's postures; built once per run (its plant and meshes)."""

    def __init__(self, summary: Mapping):
        scenario = load_scenario(data=summary["scenario"])
        urdf = icub_variants.variant_model(scenario.model.variant)
        self._seat = icub_seated.standup_seat(scenario.standup.seat_height)
        self._plant = icub_seated.add_standup_plant(
            DiagramBuilder(), scenario.standup.seat_height, model_file=urdf)
        self._plant.Finalize()
        self._context = self._plant.CreateDefaultContext()
        self._visuals = [(self._plant.GetBodyByName(link), X_LG, v)
                         for link, X_LG, v in mesh_visuals(urdf)]

    def draw(self, ax, q: np.ndarray, title: str) -> None:
        """The posture ``q`` (the plant's positions) on ``ax``, side view."""
        plant, context = self._plant, self._context
        plant.SetPositions(context, q)
        shapes = []
        for body, X_BG, vertices in self._visuals:
            X_WG = plant.EvalBodyPoseInWorld(context, body) @ X_BG
            world = (X_WG.rotation().matrix() @ vertices.T).T + X_WG.translation()
            side = body.name()[:2] if body.name()[:2] in ("l_", "r_") else ""
            shapes.append((world[:, 1].mean(), convex_hull(world[:, [0, 2]]), side[:1]))
        for _, hull, side in sorted(shapes, key=lambda s: -s[0]):
            ax.add_patch(Polygon(hull, closed=True, facecolor=SIDE_COLORS[side],
                                 edgecolor="#2b2d30", lw=0.4))
        seat = self._seat
        ax.add_patch(Rectangle((seat.front - seat.depth, 0.0), seat.depth, seat.height,
                               facecolor="#9db3d9", edgecolor="none", alpha=0.6))
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlim(-0.35, 0.45)
        ax.set_ylim(-0.02, 1.05)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(title, fontsize=10)

