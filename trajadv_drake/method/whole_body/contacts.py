"""Contact descriptions for the momentum-based controller, and their wrench constraints.

A contact is a plant frame ``C`` whose origin is the point where its wrench
is applied and whose +z axis is the contact normal (into the robot), with a
rectangle of the frame's xy plane that the centre of pressure must stay in.
The wrench is Drake's spatial-force order ``[tau; f]`` (moment about C's
origin, then force). The linear inequalities ``G w_C <= g`` on the wrench in
the contact frame are those of the authors' library (``library/matlab/
constraints.m`` of Yeshasvitvs/whole-body-controllers, used by
``balancingControllerStandup.m``; ``computeRigidContactConstraints.m`` of
robotology/whole-body-controllers, after Nava et al. 2016):

* a linearized friction cone: the polygon inscribed in the circle
  ``|f_t| = mu f_z`` with vertices at angles ``2 pi k / facets`` (the
  authors' chords between points on the circle; their ``numberOfPoints = 4``
  per quadrant makes 12 facets, the default here), i.e. the planes
  ``n_k . f_t <= mu cos(pi / facets) f_z`` with normals ``n_k`` at the
  angles ``(2 k + 1) pi / facets``;
* the unilateral normal force ``f_z >= f_min`` (``fZmin``);
* the centre of pressure inside the rectangle: the pressure at ``p`` gives
  ``tau = p x f_z e_z``, so ``x_cop = -tau_y / f_z`` and ``y_cop = tau_x / f_z``,
  and ``x_min <= x_cop <= x_max``, ``y_min <= y_cop <= y_max`` are linear in
  the wrench once multiplied by ``f_z > 0``;
* the torsional friction ``|tau_z| <= mu_torsion f_z``.

The controller uses wrenches expressed in the world at C's origin, so the
rows become ``G blkdiag(R_CW, R_CW)`` (the authors' ``ConstraintsMatrix *
blkdiag(w_R_c', w_R_c')``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...common.errors import InputError


@dataclass(frozen=True)
class Contact:
    """One contact: its frame (by name), its CoP rectangle and its friction."""

    frame: str  # a frame of the plant; origin on the surface, +z the normal into the robot
    x_range: tuple[float, float]  # CoP rectangle along the frame's x (min, max), m
    y_range: tuple[float, float]  # CoP rectangle along the frame's y (min, max), m
    mu: float = 1.0 / 3.0  # Coulomb friction coefficient (the authors' Gazebo value)
    mu_torsion: float = 1.0 / 75.0  # torsional friction, m (|tau_z| <= mu_torsion f_z)
    f_min: float = 10.0  # least normal force while active, N (the authors' fZmin)
    facets: int = 12  # planes of the linearized friction cone (the authors' 12)

    def __post_init__(self):
        if not isinstance(self.frame, str) or not self.frame:
            raise InputError(f"Contact.frame must be a frame name, got {self.frame!r}")
        for name in ("x_range", "y_range"):
            lo, hi = (float(v) for v in getattr(self, name))
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise InputError(f"Contact.{name} must be finite (min, max) with min < max, "
                                 f"got {getattr(self, name)!r}")
            if not lo <= 0.0 <= hi:
                raise InputError(f"Contact.{name} must contain the frame origin (0), "
                                 f"got {getattr(self, name)!r}")
        if not (math.isfinite(self.mu) and self.mu > 0.0):
            raise InputError(f"Contact.mu must be positive, got {self.mu!r}")
        if not (math.isfinite(self.mu_torsion) and self.mu_torsion >= 0.0):
            raise InputError(f"Contact.mu_torsion must be >= 0, got {self.mu_torsion!r}")
        if not (math.isfinite(self.f_min) and self.f_min >= 0.0):
            raise InputError(f"Contact.f_min must be >= 0, got {self.f_min!r}")
        if not (isinstance(self.facets, int) and self.facets >= 3):
            raise InputError(f"Contact.facets must be an integer >= 3, got {self.facets!r}")

    @property
    def num_rows(self) -> int:
        """Rows of ``G``: the facets, the normal bound, 4 CoP and 2 torsional."""
        return self.facets + 7

    def local_constraints(self) -> tuple[np.ndarray, np.ndarray]:
        """``(G, g)`` with ``G w_C <= g`` for the wrench ``w_C = [tau; f]`` in C."""
        G = np.zeros((self.num_rows, 6))
        g = np.zeros(self.num_rows)
        TX, TY, TZ, FX, FY, FZ = range(6)
        mu_in = self.mu * math.cos(math.pi / self.facets)  # the inscribed polygon
        for k in range(self.facets):
            theta = (2 * k + 1) * math.pi / self.facets  # the facet's normal
            G[k, FX], G[k, FY], G[k, FZ] = math.cos(theta), math.sin(theta), -mu_in
        r = self.facets
        G[r, FZ], g[r] = -1.0, -self.f_min  # f_z >= f_min
        (x_min, x_max), (y_min, y_max) = self.x_range, self.y_range
        G[r + 1, TY], G[r + 1, FZ] = -1.0, -x_max  # x_cop <= x_max
        G[r + 2, TY], G[r + 2, FZ] = 1.0, x_min  # x_cop >= x_min
        G[r + 3, TX], G[r + 3, FZ] = 1.0, -y_max  # y_cop <= y_max
        G[r + 4, TX], G[r + 4, FZ] = -1.0, y_min  # y_cop >= y_min
        G[r + 5, TZ], G[r + 5, FZ] = 1.0, -self.mu_torsion
        G[r + 6, TZ], G[r + 6, FZ] = -1.0, -self.mu_torsion
        return G, g


def world_constraints(G: np.ndarray, R_WC: np.ndarray) -> np.ndarray:
    """``G blkdiag(R_CW, R_CW)``: the rows for a wrench expressed in the world."""
    R_CW = R_WC.T
    return np.hstack([G[:, :3] @ R_CW, G[:, 3:] @ R_CW])


def wrench_in_frame(w_W: np.ndarray, R_WC: np.ndarray) -> np.ndarray:
    """The world-expressed wrench ``[tau; f]`` re-expressed in C (same point)."""
    return np.concatenate([R_WC.T @ w_W[:3], R_WC.T @ w_W[3:]])


def centre_of_pressure(w_C: np.ndarray) -> np.ndarray:
    """``(x, y)`` of the CoP in C of a wrench expressed in C (``f_z > 0``)."""
    return np.array([-w_C[1] / w_C[5], w_C[0] / w_C[5]])
