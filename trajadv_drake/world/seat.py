"""A seat and the ground, welded to the world of a MultibodyPlant; no robot in it.

World frame: z up, the ground is the plane z = 0 (a half-space), the seat a
box whose top face is at ``Seat.height`` and whose front edge is the plane
x = ``Seat.front`` (the box reaches ``Seat.depth`` behind it, towards -x),
centred on y = 0. Both collide with point contact (the robot's own geometry
brings its own friction and stiffness; Drake combines the two sides).
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.geometry import (
    AddContactMaterial,
    Box,
    HalfSpace,
    ProximityProperties,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant

from ..common.errors import InputError

GROUND_RGBA = (0.75, 0.75, 0.72, 1.0)
SEAT_RGBA = (0.2, 0.3, 0.7, 1.0)
GROUND_SIZE = 4.0  # m, side of the drawn ground tile (the half-space is infinite)


@dataclass(frozen=True)
class Seat:
    """A box seat: where its top and front are, how big it is, its contact."""

    height: float  # m, top face above the ground
    front: float = 0.1  # m, x of the front edge
    depth: float = 0.35  # m, along x
    width: float = 0.5  # m, along y
    mu: float = 1.0  # Coulomb friction (static and dynamic)
    stiffness: float = 1.0e6  # N/m, point contact stiffness


def contact_properties(mu: float, stiffness: float) -> ProximityProperties:
    """Point-contact properties: friction ``mu`` and stiffness (N/m)."""
    props = ProximityProperties()
    AddContactMaterial(point_stiffness=stiffness,
                       friction=CoulombFriction(mu, mu), properties=props)
    return props


def add_ground(plant: MultibodyPlant, mu: float = 1.0,
               stiffness: float = 1.0e6) -> None:
    """The half-space z <= 0, welded to the world, and a drawn tile on it."""
    X = HalfSpace.MakePose([0.0, 0.0, 1.0], [0.0, 0.0, 0.0])
    plant.RegisterCollisionGeometry(plant.world_body(), X, HalfSpace(), "ground",
                                    contact_properties(mu, stiffness))
    plant.RegisterVisualGeometry(
        plant.world_body(), RigidTransform([0.0, 0.0, -0.005]),
        Box(GROUND_SIZE, GROUND_SIZE, 0.01), "ground", GROUND_RGBA)


def add_seat(plant: MultibodyPlant, seat: Seat, key: str = "standup.seat_height"
             ) -> None:
    """The seat's box, welded to the world; ``key`` names the height in errors."""
    if not seat.height > 0.0:
        raise InputError(f"{key} must be > 0 m, got {seat.height}")
    X = RigidTransform([seat.front - seat.depth / 2, 0.0, seat.height / 2])
    box = Box(seat.depth, seat.width, seat.height)
    plant.RegisterCollisionGeometry(plant.world_body(), X, box, "seat",
                                    contact_properties(seat.mu, seat.stiffness))
    plant.RegisterVisualGeometry(plant.world_body(), X, box, "seat", SEAT_RGBA)
