"""Quasi-static moment model of the stage-2 constrained state (paper 002, Section II-C).

Everything here lives in the equivalent plane X_p O_p Z_p, where the two hull pegs project onto a
single peg of radius r in a hole of radius R. Coordinates are 2-D ``(x, z)`` pairs:

- ``_h``: hole frame axes, origin O_h at the centre of the hole's top face, x outward, z up.
- ``_pbar``: nominal peg frame {p̄}: hole-aligned axes (the flange stays aligned with the hole
  plate), origin O_p (the peg roots' midpoint). The measured wrench is expressed here.
- ``_p``: true peg frame {p}: origin O_p, axes rotated by the grasp tilt θ about Y_p,
  X_p = (cos θ, −sin θ)_h, Z_p = (sin θ, cos θ)_h.

Sign of the wrench everywhere in this module: the wrench the environment (the hole plate's
contacts) exerts on the peg plate, reduced to O_p. Pressing the pegs down onto the holes with 5 N
reads f_z = +5 N; pressing them outward (+X) reads f_x < 0.

The contact model (derived in ``docs/statics.md``):

- N1: the hole's outward top rim (R, 0)_h on the peg's outward side; normal −X_p.
- N2, wall regime (θ ≤ arccos(r/R)): the peg's inward bottom corner on the inward hole wall;
  normal +X_h.
- N2, edge regime (θ > arccos(r/R)): the peg's bottom rim crosses the hole's top edge at two
  points ±y off the plane; both circles lie on one sphere centred at C_o (where the axes cross),
  so each contact normal points at C_o. In projection N2 is where the tip-face line meets the
  top-face line.
- Friction at each contact is at the Coulomb limit and opposes the impending motion of the one
  rigid in-plane motion that keeps both contacts (a rotation about the instant centre where the
  two normal lines cross). ``sense=+1`` is the rotation of increasing θ (tips swing further
  inward), the motion an outward press tends to cause; ``sense=-1`` is the opposite.
- ``wedge=True`` accounts for the out-of-plane tilt of the two N2 edge contacts: their 3-D
  normals sum to an in-plane force ρ times smaller than their magnitudes, while their friction
  stays in-plane, so the in-plane friction coefficient at N2 is μ/ρ. ``wedge=False`` is the
  paper's planar assumption.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import numpy.typing as npt
from scipy.optimize import brentq

from multipih._validate import check_positive
from multipih.exceptions import ConfigError, EstimationError

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

__all__ = [
    "ContactForces",
    "ContactGeometry",
    "PegHoleGeometry",
    "contact_geometry",
    "moment_coefficients_p",
    "moment_coefficients_pbar",
    "moment_small_angle_p",
    "predict_moment_y_p",
    "predict_moment_y_pbar",
    "root_offset_m",
    "solve_contact_forces_pbar",
    "tip_offset_m",
    "wrench_p_from_pbar",
    "wrench_pbar_from_p",
]


@dataclass(frozen=True)
class PegHoleGeometry:
    """Peg-hole geometry of the contacting pair, as seen in the equivalent plane.

    Attributes:
        peg_radius_m: r = d/2 [m].
        hole_radius_m: R = D/2 [m], must exceed ``peg_radius_m``.
        peg_length_m: l, from the peg roots (O_p) to the tip face [m].
    """

    peg_radius_m: float
    hole_radius_m: float
    peg_length_m: float

    def __post_init__(self) -> None:
        for name in ("peg_radius_m", "hole_radius_m", "peg_length_m"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        if self.hole_radius_m <= self.peg_radius_m:
            raise ConfigError(
                f"hole_radius_m: expected a value > peg_radius_m ({self.peg_radius_m!r}), "
                f"got {self.hole_radius_m!r}"
            )

    @classmethod
    def from_diameters(
        cls, peg_diameter_m: float, hole_diameter_m: float, peg_length_m: float
    ) -> PegHoleGeometry:
        """Build from d, D and l [m]."""
        d = check_positive("peg_diameter_m", peg_diameter_m)
        D = check_positive("hole_diameter_m", hole_diameter_m)
        if D <= d:
            raise ConfigError(
                f"hole_diameter_m: expected a value > peg_diameter_m ({d!r}), got {D!r}"
            )
        return cls(peg_radius_m=d / 2.0, hole_radius_m=D / 2.0, peg_length_m=peg_length_m)

    @property
    def radial_clearance_m(self) -> float:
        """R − r [m]."""
        return self.hole_radius_m - self.peg_radius_m

    @property
    def critical_tilt_rad(self) -> float:
        """arccos(r/R): below it N2 is on the hole wall, above it on the hole's top edge."""
        return math.acos(self.peg_radius_m / self.hole_radius_m)

    @cached_property
    def min_tilt_rad(self) -> float:
        """Smallest θ for which N1 lies on the peg's side (2·a1 ≤ l); below it the peg is in."""
        r, R, ell = self.peg_radius_m, self.hole_radius_m, self.peg_length_m

        def excess(t: float) -> float:
            return 2.0 * (R - r * math.cos(t)) / math.sin(t) - ell

        lo, hi = 1e-12, math.pi / 2.0
        if excess(hi) > 0.0:  # so short a peg that no tilt keeps N1 on its side
            return hi
        return float(brentq(excess, lo, hi, xtol=1e-15))

    @property
    def max_tilt_rad(self) -> float:
        """Largest θ the model accepts (π/2, exclusive)."""
        return math.pi / 2.0


def _as_array(name: str, value: Any) -> FloatArray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise EstimationError(f"{name}: expected numbers, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise EstimationError(f"{name}: expected finite values, got non-finite entries")
    return arr


def _check_theta(theta_rad: Any, geometry: PegHoleGeometry) -> FloatArray:
    th = _as_array("theta_rad", theta_rad)
    lo, hi = geometry.min_tilt_rad, geometry.max_tilt_rad
    bad = (th < lo) | (th >= hi)
    if np.any(bad):
        worst = float(np.ravel(th)[np.argmax(np.ravel(bad))])
        raise EstimationError(
            f"theta_rad: the two-point contact model needs {lo:.6g} <= theta < {hi:.6g} rad "
            f"(N1 on the peg's side, below 90 deg), got {worst!r}"
        )
    return th


@dataclass(frozen=True)
class ContactGeometry:
    """Contact geometry of the constrained state at one or more tilts θ (arrays broadcast).

    Points and vectors are ``(..., 2)`` arrays of (x, z). ``_h`` = hole frame (origin O_h on the
    hole's top face), ``_p`` = true peg frame, ``_pbar`` = hole-aligned axes at O_p.
    Normals are the directions of the force the hole exerts on the peg.

    Attributes:
        theta_rad: the tilt θ.
        on_edge: True where N2 is on the hole's top edge (θ > arccos(r/R)).
        a1_m: |C_o O_p'| = (R − r cos θ)/sin θ (Eq. 1), signed along Z_p.
        a2_m: z of C_o in {h}, (r − R cos θ)/sin θ (Eq. 1; negative when C_o is in the hole).
        k1_m: edge regime: |N2 O_h| in projection (Eq. 2).
        k2_m: edge regime: signed distance of N2 from O_p' along −X_p (Eq. 2).
        k3_m: edge regime: in-plane |N2 C_o| (Eq. 2).
        n2_half_spread_m: edge regime: |y| of the two 3-D N2 points; 0 in the wall regime.
        in_plane_fraction: ρ = in-plane / 3-D length of the N2 normal (1 in the wall regime).
        tip_centre_h: O_p', the centre of the peg's tip face.
        origin_p_h: O_p, the peg roots' midpoint.
        axes_cross_h: C_o.
        n1_h, n2_h: contact points.
        normal1_h, normal2_h: unit contact normals (force on the peg).
        instant_centre_h: where the two normal lines cross (centre of the wedge rotation).
    """

    theta_rad: FloatArray
    on_edge: BoolArray
    a1_m: FloatArray
    a2_m: FloatArray
    k1_m: FloatArray
    k2_m: FloatArray
    k3_m: FloatArray
    n2_half_spread_m: FloatArray
    in_plane_fraction: FloatArray
    tip_centre_h: FloatArray
    origin_p_h: FloatArray
    axes_cross_h: FloatArray
    n1_h: FloatArray
    n2_h: FloatArray
    normal1_h: FloatArray
    normal2_h: FloatArray
    instant_centre_h: FloatArray

    def point_p(self, point_h: FloatArray) -> FloatArray:
        """A point given in {h} expressed in the true peg frame {p}."""
        return self.vector_p(np.asarray(point_h) - self.origin_p_h)

    def point_pbar(self, point_h: FloatArray) -> FloatArray:
        """A point given in {h} expressed in {p̄} (hole-aligned axes at O_p)."""
        return np.asarray(point_h) - self.origin_p_h

    def vector_p(self, vector_h: FloatArray) -> FloatArray:
        """A free vector given in {h} (or {p̄}) expressed in {p}."""
        v = np.asarray(vector_h, dtype=float)
        s, c = np.sin(self.theta_rad), np.cos(self.theta_rad)
        return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1]], axis=-1)


def contact_geometry(theta_rad: Any, geometry: PegHoleGeometry) -> ContactGeometry:
    """Contact points, normals and the wedge rotation centre at tilt(s) θ [rad]."""
    th = _check_theta(theta_rad, geometry)
    r, R, ell = geometry.peg_radius_m, geometry.hole_radius_m, geometry.peg_length_m
    s, c = np.sin(th), np.cos(th)
    b3 = R - r * c
    b2 = r * (1.0 + c * c) - 2.0 * R * c
    a1 = b3 / s
    a2 = (r - R * c) / s
    k1 = (a1 - a2 * c) / s
    k2 = (a1 * c - a2) / s
    k3 = np.hypot(k1, a2)
    on_edge = th > geometry.critical_tilt_rad
    zero = np.zeros_like(th)
    one = np.ones_like(th)

    tip = np.stack([-b3, b2 / s], axis=-1)
    origin_p = tip + ell * np.stack([s, c], axis=-1)
    c_o = np.stack([zero, a2], axis=-1)
    n1 = np.stack([R * one, zero], axis=-1)
    normal1 = np.stack([-c, s], axis=-1)

    n2_wall = np.stack([-R * one, b2 / s + r * s], axis=-1)
    n2_edge = np.stack([-k1, zero], axis=-1)
    k3_safe = np.where(k3 > 0.0, k3, 1.0)
    normal2_edge = np.stack([k1 / k3_safe, a2 / k3_safe], axis=-1)
    normal2_wall = np.stack([one, zero], axis=-1)
    edge = on_edge[..., None]
    n2 = np.where(edge, n2_edge, n2_wall)
    normal2 = np.where(edge, normal2_edge, normal2_wall)

    spread = np.where(on_edge, np.sqrt(np.clip(R * R - k1 * k1, 0.0, None)), 0.0)
    rho = np.where(on_edge, k3 / np.sqrt(k3 * k3 + spread * spread), 1.0)

    # instant centre: n1 + alpha*normal1 = n2 + beta*normal2
    rhs = n2 - n1
    det = normal1[..., 0] * (-normal2[..., 1]) - (-normal2[..., 0]) * normal1[..., 1]
    alpha = (rhs[..., 0] * (-normal2[..., 1]) - (-normal2[..., 0]) * rhs[..., 1]) / det
    ic = n1 + alpha[..., None] * normal1

    return ContactGeometry(
        theta_rad=th,
        on_edge=np.asarray(on_edge),
        a1_m=a1,
        a2_m=a2,
        k1_m=np.where(on_edge, k1, np.nan),
        k2_m=np.where(on_edge, k2, np.nan),
        k3_m=np.where(on_edge, k3, np.nan),
        n2_half_spread_m=spread,
        in_plane_fraction=rho,
        tip_centre_h=tip,
        origin_p_h=origin_p,
        axes_cross_h=c_o,
        n1_h=n1,
        n2_h=n2,
        normal1_h=normal1,
        normal2_h=normal2,
        instant_centre_h=ic,
    )


def tip_offset_m(theta_rad: Any, geometry: PegHoleGeometry) -> FloatArray:
    """Eq. 9: Δd = R − r cos θ, the tip centre O_p' lies this far inward of the hole axis [m].

    Exact for the tip centre in both regimes (it is |C_o O_p'| sin θ).
    """
    th = _check_theta(theta_rad, geometry)
    return geometry.hole_radius_m - geometry.peg_radius_m * np.cos(th)


def root_offset_m(theta_rad: Any, geometry: PegHoleGeometry) -> FloatArray:
    """x of O_p in {h}: l sin θ − (R − r cos θ) [m] (positive: outward of the hole axis).

    This is the lateral offset of the peg frame origin; after rotating the plate by −θ about
    Y_p through O_p the peg axis is vertical at this x, so the translation that centres it is
    −root_offset_m along X_h.
    """
    th = _check_theta(theta_rad, geometry)
    return geometry.peg_length_m * np.sin(th) - (
        geometry.hole_radius_m - geometry.peg_radius_m * np.cos(th)
    )


def _check_sense(sense: int) -> float:
    if sense not in (1, -1):
        raise ConfigError(f"sense: expected +1 or -1, got {sense!r}")
    return float(sense)


def _check_mu(mu: Any) -> FloatArray:
    m = _as_array("mu", mu)
    if np.any(m < 0.0):
        raise EstimationError(f"mu: expected a friction coefficient >= 0, got {m.min()!r}")
    return m


def _columns(
    cg: ContactGeometry, mu: FloatArray, sense: float, wedge: bool
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per-unit-normal force columns d1, d2 (in h axes), friction dirs t1, t2, mu1, mu2."""

    def friction_dir(point: FloatArray) -> FloatArray:
        rel = point - cg.instant_centre_h
        v = sense * np.stack([rel[..., 1], -rel[..., 0]], axis=-1)  # ω ŷ × rel, ω = sense
        return -v / np.linalg.norm(v, axis=-1, keepdims=True)

    t1 = friction_dir(cg.n1_h)
    t2 = friction_dir(cg.n2_h)
    mu1 = mu
    mu2 = mu / cg.in_plane_fraction if wedge else mu * np.ones_like(cg.in_plane_fraction)
    d1 = cg.normal1_h + mu1[..., None] * t1
    d2 = cg.normal2_h + mu2[..., None] * t2
    return d1, d2, t1, t2, np.broadcast_to(mu1, mu2.shape), mu2


def _kernel(
    th: FloatArray, mu: FloatArray | float, geometry: PegHoleGeometry, sense: float, wedge: bool
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Unchecked fast path: (A, B) for {p̄} and the force columns d1, d2 (x, z parts).

    Same maths as :func:`contact_geometry` + :func:`_columns`, written on components so the
    estimators can score many θ at once; the public functions validate and call it.
    """
    r, R, ell = geometry.peg_radius_m, geometry.hole_radius_m, geometry.peg_length_m
    s, c = np.sin(th), np.cos(th)
    b3 = R - r * c
    b2 = r * (1.0 + c * c) - 2.0 * R * c
    a1 = b3 / s
    a2 = (r - R * c) / s
    k1 = (a1 - a2 * c) / s
    k3 = np.hypot(k1, a2)
    edge = th > geometry.critical_tilt_rad
    ox, oz = -b3 + ell * s, b2 / s + ell * c  # O_p in {h}
    # N1 and its normal
    p1x, p1z, n1x, n1z = R, 0.0, -c, s
    # N2 and its normal
    k3s = np.where(k3 > 0.0, k3, 1.0)
    p2x = np.where(edge, -k1, -R)
    p2z = np.where(edge, 0.0, b2 / s + r * s)
    n2x = np.where(edge, k1 / k3s, 1.0)
    n2z = np.where(edge, a2 / k3s, 0.0)
    # instant centre: p1 + alpha n1 = p2 + beta n2
    det_n = -n1x * n2z + n2x * n1z
    alpha = ((p2x - p1x) * (-n2z) + n2x * (p2z - p1z)) / det_n
    icx, icz = p1x + alpha * n1x, p1z + alpha * n1z
    # friction opposes v = sense * (z_rel, -x_rel)
    v1x, v1z = sense * (p1z - icz), -sense * (p1x - icx)
    v2x, v2z = sense * (p2z - icz), -sense * (p2x - icx)
    v1 = np.hypot(v1x, v1z)
    v2 = np.hypot(v2x, v2z)
    mu2 = mu
    if wedge:
        spread2 = np.clip(R * R - k1 * k1, 0.0, None)
        rho = np.where(edge, k3 / np.sqrt(k3 * k3 + spread2), 1.0)
        mu2 = mu / rho
    d1x, d1z = n1x - mu * v1x / v1, n1z - mu * v1z / v1
    d2x, d2z = n2x - mu2 * v2x / v2, n2z - mu2 * v2z / v2
    g1 = (p1z - oz) * d1x - (p1x - ox) * d1z
    g2 = (p2z - oz) * d2x - (p2x - ox) * d2z
    det = d1x * d2z - d2x * d1z
    return (g1 * d2z - g2 * d1z) / det, (-g1 * d2x + g2 * d1x) / det, d1x, d1z, d2x, d2z


def moment_coefficients_pbar(
    theta_rad: Any,
    mu: Any,
    geometry: PegHoleGeometry,
    *,
    sense: int = 1,
    wedge: bool = True,
) -> tuple[FloatArray, FloatArray]:
    """(A, B) with m_y = A·f_x + B·f_z for a contact wrench given in {p̄} [m].

    Args:
        theta_rad: tilt θ [rad], scalar or array.
        mu: Coulomb friction coefficient, broadcast with θ.
        geometry: peg-hole geometry.
        sense: +1 impending rotation of increasing θ (outward press), −1 the opposite.
        wedge: account for the out-of-plane N2 edge contacts (μ/ρ at N2); False = planar.
    """
    sg = _check_sense(sense)
    th = _check_theta(theta_rad, geometry)
    m = _check_mu(mu)
    shape = np.broadcast_shapes(th.shape, m.shape)
    th_b = np.broadcast_to(th, shape).astype(float)
    m_b = np.broadcast_to(m, shape).astype(float)
    a, b, *_ = _kernel(th_b, m_b, geometry, sg, wedge)
    return np.asarray(a), np.asarray(b)


def moment_coefficients_p(
    theta_rad: Any, mu: Any, geometry: PegHoleGeometry, *, sense: int = 1, wedge: bool = True
) -> tuple[FloatArray, FloatArray]:
    """(A, B) with m_y = A·f_x + B·f_z for a contact wrench given in the true peg frame {p}."""
    a_pbar, b_pbar = moment_coefficients_pbar(theta_rad, mu, geometry, sense=sense, wedge=wedge)
    th = np.asarray(theta_rad, dtype=float)
    s, c = np.sin(th), np.cos(th)
    return a_pbar * c - b_pbar * s, a_pbar * s + b_pbar * c


def wrench_p_from_pbar(f_x_pbar_N: Any, f_z_pbar_N: Any, theta_rad: Any) -> FloatArray:
    """In-plane force (f_x, f_z) from {p̄} to the true peg frame {p}; shape (..., 2) [N]."""
    fx, fz, th = np.broadcast_arrays(
        np.asarray(f_x_pbar_N, float), np.asarray(f_z_pbar_N, float), np.asarray(theta_rad, float)
    )
    s, c = np.sin(th), np.cos(th)
    return np.stack([c * fx - s * fz, s * fx + c * fz], axis=-1)


def wrench_pbar_from_p(f_x_p_N: Any, f_z_p_N: Any, theta_rad: Any) -> FloatArray:
    """In-plane force (f_x, f_z) from the true peg frame {p} to {p̄}; shape (..., 2) [N]."""
    fx, fz, th = np.broadcast_arrays(
        np.asarray(f_x_p_N, float), np.asarray(f_z_p_N, float), np.asarray(theta_rad, float)
    )
    s, c = np.sin(th), np.cos(th)
    return np.stack([c * fx + s * fz, -s * fx + c * fz], axis=-1)


def predict_moment_y_pbar(
    f_x_pbar_N: Any,
    f_z_pbar_N: Any,
    theta_rad: Any,
    mu: Any,
    geometry: PegHoleGeometry,
    *,
    sense: int = 1,
    wedge: bool = True,
) -> FloatArray:
    """Predicted contact moment m_y about O_p [N·m] from the contact force in {p̄} [N]."""
    fx = _as_array("f_x_pbar_N", f_x_pbar_N)
    fz = _as_array("f_z_pbar_N", f_z_pbar_N)
    a, b = moment_coefficients_pbar(theta_rad, mu, geometry, sense=sense, wedge=wedge)
    return np.asarray(a * fx + b * fz)


def predict_moment_y_p(
    f_x_p_N: Any,
    f_z_p_N: Any,
    theta_rad: Any,
    mu: Any,
    geometry: PegHoleGeometry,
    *,
    sense: int = 1,
    wedge: bool = True,
) -> FloatArray:
    """Predicted contact moment m_y about O_p [N·m] from the contact force in {p} [N]."""
    fx = _as_array("f_x_p_N", f_x_p_N)
    fz = _as_array("f_z_p_N", f_z_p_N)
    a, b = moment_coefficients_p(theta_rad, mu, geometry, sense=sense, wedge=wedge)
    return np.asarray(a * fx + b * fz)


@dataclass(frozen=True)
class ContactForces:
    """Solved contact forces (in-plane resultants of both hull pegs).

    Attributes:
        normal_n1_N: T_N1, normal force at N1 [N].
        normal_n2_N: T_N2, in-plane normal resultant at N2 [N].
        normal_n2_3d_N: sum of the 3-D normal magnitudes at N2 (T_N2/ρ with wedge, else T_N2).
        force_n1_pbar_N, force_n2_pbar_N: total force at each contact in {p̄}, (..., 2) [N].
        moment_y_Nm: the moment about O_p they produce [N·m].
        in_regime: True where both normal forces are ≥ 0 (the contacts push, the model holds).
    """

    normal_n1_N: FloatArray
    normal_n2_N: FloatArray
    normal_n2_3d_N: FloatArray
    force_n1_pbar_N: FloatArray
    force_n2_pbar_N: FloatArray
    moment_y_Nm: FloatArray
    in_regime: BoolArray


def solve_contact_forces_pbar(
    f_x_pbar_N: Any,
    f_z_pbar_N: Any,
    theta_rad: Any,
    mu: Any,
    geometry: PegHoleGeometry,
    *,
    sense: int = 1,
    wedge: bool = True,
) -> ContactForces:
    """Solve the 2×2 force balance for (T_N1, T_N2), then take the moment about O_p."""
    sg = _check_sense(sense)
    fx = _as_array("f_x_pbar_N", f_x_pbar_N)
    fz = _as_array("f_z_pbar_N", f_z_pbar_N)
    cg = contact_geometry(theta_rad, geometry)
    shape = np.broadcast_shapes(fx.shape, fz.shape, cg.theta_rad.shape)
    if shape != cg.theta_rad.shape:
        cg = contact_geometry(np.broadcast_to(cg.theta_rad, shape), geometry)
    m = np.broadcast_to(_check_mu(mu), shape).astype(float)
    d1, d2, *_ = _columns(cg, m, sg, wedge)
    det = d1[..., 0] * d2[..., 1] - d2[..., 0] * d1[..., 1]
    t1 = (d2[..., 1] * fx - d2[..., 0] * fz) / det
    t2 = (-d1[..., 1] * fx + d1[..., 0] * fz) / det
    f1 = t1[..., None] * d1
    f2 = t2[..., None] * d2
    r1 = cg.n1_h - cg.origin_p_h
    r2 = cg.n2_h - cg.origin_p_h
    moment = (r1[..., 1] * f1[..., 0] - r1[..., 0] * f1[..., 1]) + (
        r2[..., 1] * f2[..., 0] - r2[..., 0] * f2[..., 1]
    )
    n2_3d = t2 / cg.in_plane_fraction if wedge else t2
    return ContactForces(
        normal_n1_N=t1,
        normal_n2_N=t2,
        normal_n2_3d_N=n2_3d,
        force_n1_pbar_N=f1,
        force_n2_pbar_N=f2,
        moment_y_Nm=moment,
        in_regime=(t1 >= 0.0) & (t2 >= 0.0),
    )


def moment_small_angle_p(
    f_x_p_N: Any,
    f_z_p_N: Any,
    theta_rad: Any,
    mu: Any,
    geometry: PegHoleGeometry,
    *,
    printed: bool = False,
) -> FloatArray:
    """Eq. 6, the paper's small-(cos θ − 1)² form, edge regime, planar friction, sense +1.

    With b3 = R − r cos θ and the wrench in {p} (this module's signs, X_p outward):

    corrected (default): m_y = [f_x (2 b3/sin θ − l + μ r − μ² l) − f_z (2 μ b3/sin θ + μ² r)]
    / (1 + μ²), the limit of the exact model as b2 → 0 (N2 at the tip centre, normal along Z_p).

    ``printed=True`` gives Eq. 6 exactly as printed, mapped to these axes (the paper's X_p
    points inward: f_x → −f_x, m_y → −m_y): m_y = [f_x (2 b3/sin θ − l + μ r + μ² l)
    − f_z (2 μ b3/sin θ − 2 μ l + μ² r)] / (1 + μ²). Its N2 friction term has the sign opposite
    to the one in its own force balance; no consistent friction direction reproduces it.
    """
    fx = _as_array("f_x_p_N", f_x_p_N)
    fz = _as_array("f_z_p_N", f_z_p_N)
    th = _check_theta(theta_rad, geometry)
    m = _check_mu(mu)
    r, R, ell = geometry.peg_radius_m, geometry.hole_radius_m, geometry.peg_length_m
    b3_over_s = (R - r * np.cos(th)) / np.sin(th)
    if printed:
        cx = 2.0 * b3_over_s - ell + m * r + m * m * ell
        cz = -(2.0 * m * b3_over_s - 2.0 * m * ell + m * m * r)
    else:
        cx = 2.0 * b3_over_s - ell + m * r - m * m * ell
        cz = -(2.0 * m * b3_over_s + m * m * r)
    return np.asarray((cx * fx + cz * fz) / (1.0 + m * m))
