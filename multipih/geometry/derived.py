"""Geometry derived from a :class:`PegHoleSet`: hull pair, equivalent plane, peg frame.

Frames (see the package docstring): the *plate frame* {b} of the peg plate has its origin at the
centre of the plate's bottom face (the peg roots), z up (away from the tips), and the layout
coordinates in its xy plane. The *peg frame* {p} has its origin O_p at the hull pair's midpoint on
that face, X_p the outward normal of the hull edge, Y_p along the edge, Z_p = z_b. The hole plate
frame mirrors it: {hb} at the hole plate's top-face centre, {h} at the hull pair's hole midpoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from multipih.exceptions import SpecError
from multipih.geometry.spec import PegHoleSet


def convex_hull_indices(points: np.ndarray) -> list[int]:
    """Indices of the convex hull vertices in counter-clockwise order (Andrew's monotone chain).

    Collinear points on an edge are not vertices.
    """
    pts = np.asarray(points, dtype=float)
    order = sorted(range(len(pts)), key=lambda i: (pts[i, 0], pts[i, 1]))

    def cross(o: int, a: int, b: int) -> float:
        return float(
            (pts[a, 0] - pts[o, 0]) * (pts[b, 1] - pts[o, 1])
            - (pts[a, 1] - pts[o, 1]) * (pts[b, 0] - pts[o, 0])
        )

    lower: list[int] = []
    for i in order:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], i) <= 1e-12:
            lower.pop()
        lower.append(i)
    upper: list[int] = []
    for i in reversed(order):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], i) <= 1e-12:
            upper.pop()
        upper.append(i)
    return lower[:-1] + upper[:-1]


def _edge_frame(xy: np.ndarray, i: int, j: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Midpoint, outward normal and edge direction for hull edge (i, j) of a CCW hull."""
    mid = 0.5 * (xy[i] + xy[j])
    e = xy[j] - xy[i]
    e = e / np.linalg.norm(e)
    n = np.array([e[1], -e[0]])  # right of a CCW edge = outward
    centroid = xy.mean(axis=0)
    if np.dot(mid - centroid, n) < 0:  # degenerate (two pegs): point away from the centroid anyway
        n = -n
    return mid, n, e


def hull_pair(spec: PegHoleSet) -> tuple[int, int]:
    """The constrained-state pair: two adjacent convex-hull vertices.

    Uses ``spec.hull_pair`` if given; otherwise the hull edge whose nearest other peg lies
    farthest inside the edge line (so every other peg lifts most for a given tilt), ties broken by
    the lower indices. For two pegs it is (0, 1).
    """
    if spec.hull_pair is not None:
        return spec.hull_pair
    xy = np.asarray(spec.layout_mm, dtype=float)
    if len(xy) == 2:
        return (0, 1)
    hull = convex_hull_indices(xy)
    best: tuple[float, tuple[int, int]] | None = None
    for k in range(len(hull)):
        i, j = hull[k], hull[(k + 1) % len(hull)]
        mid, n, _ = _edge_frame(xy, i, j)
        others = [m for m in range(len(xy)) if m not in (i, j)]
        depth = min(float(np.dot(mid - xy[m], n)) for m in others)
        key = (i, j) if i < j else (j, i)
        if (
            best is None
            or depth > best[0] + 1e-9
            or (abs(depth - best[0]) <= 1e-9 and key < best[1])
        ):
            best = (depth, key)
    if best is None:
        raise AssertionError("a hull of >= 3 points has edges")  # pragma: no cover
    return best[1]


@dataclass(frozen=True)
class EquivalentPlane:
    """The constrained state's symmetry plane and the peg frame, in the plate frame [m].

    Attributes:
        pair: the hull pair's peg indices (i, j), ordered so that +Y_p points from i to j.
        origin_b_m: O_p in the plate frame, shape (3,) [m] (on the bottom face, z = 0).
        R_b_p: rotation of {p} in {b}: columns X_p, Y_p, Z_p.
        half_spacing_m: half the distance between the pair's centres [m] (|y_p| of each).
        inner_depth_m: distance of the nearest other peg inside the hull edge [m] (inf for 2 pegs).
    """

    pair: tuple[int, int]
    origin_b_m: np.ndarray
    R_b_p: np.ndarray
    half_spacing_m: float
    inner_depth_m: float

    @property
    def T_b_p(self) -> np.ndarray:
        """Pose of {p} in the plate frame {b}, 4x4."""
        T = np.eye(4)
        T[:3, :3] = self.R_b_p
        T[:3, 3] = self.origin_b_m
        return T

    def layout_p_m(self, spec: PegHoleSet) -> np.ndarray:
        """Peg centres (roots) in the peg frame, shape (n, 3) [m]."""
        pts = np.column_stack([spec.layout_m, np.zeros(spec.n_pegs)])
        return (pts - self.origin_b_m) @ self.R_b_p


def equivalent_plane(spec: PegHoleSet) -> EquivalentPlane:
    """The equivalent plane X_p O_p Z_p of the spec's hull pair."""
    i, j = hull_pair(spec)
    xy = spec.layout_m
    mid, n, _ = _edge_frame(xy, i, j) if len(xy) > 2 else _two_peg_frame(xy)
    x_p = np.array([n[0], n[1], 0.0])
    z_p = np.array([0.0, 0.0, 1.0])
    y_p = np.cross(z_p, x_p)
    # order the pair along +Y_p
    if np.dot(xy[j] - xy[i], y_p[:2]) < 0:
        i, j = j, i
    R = np.column_stack([x_p, y_p, z_p])
    others = [m for m in range(len(xy)) if m not in (i, j)]
    depth = min((float(np.dot(mid - xy[m], n)) for m in others), default=float("inf"))
    return EquivalentPlane(
        pair=(i, j),
        origin_b_m=np.array([mid[0], mid[1], 0.0]),
        R_b_p=R,
        half_spacing_m=float(np.linalg.norm(xy[j] - xy[i]) / 2),
        inner_depth_m=depth,
    )


def _two_peg_frame(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    mid = 0.5 * (xy[0] + xy[1])
    e = (xy[1] - xy[0]) / np.linalg.norm(xy[1] - xy[0])
    n = np.array([e[1], -e[0]])
    return mid, n, e


def peg_plate_overhang_m(spec: PegHoleSet) -> float:
    """How far the peg plate reaches outward past the hull pair's line (along X_p) [m]."""
    ep = equivalent_plane(spec)
    centre_to_line = float(ep.origin_b_m[:2] @ ep.R_b_p[:2, 0])
    return spec.peg_plate_radius_mm / 1000.0 - centre_to_line


def peg_plate_height_m(spec: PegHoleSet, tilt_rad: float) -> float:
    """Height of the peg plate's lowest point above the hole plate's top face in the ideal
    constrained state at grasp tilt θ [m] (negative: the plates meet before the pegs get there).

    In the tilt plane the hull tips seat with their outward-low rim point
    δ = 2 (R − r cos θ) cos θ / sin θ below the top face (the side on the outward rim corner,
    the high tip edge on the inward wall), and the plate's bottom edge, d past the hull line,
    sits l cos θ − (d − r) sin θ above that point (docs/sets.md).
    """
    th = float(tilt_rad)
    if not 0.0 < th < math.pi / 2:
        raise SpecError(f"tilt_rad: expected a value in (0, pi/2), got {tilt_rad!r}")
    r, R, l = spec.peg_radius_m, spec.hole_radius_m, spec.peg_length_m
    d = peg_plate_overhang_m(spec)
    depth = 2.0 * (R - r * math.cos(th)) * math.cos(th) / math.sin(th)
    return l * math.cos(th) - (d - r) * math.sin(th) - depth


def tip_entry_dip_m(spec: PegHoleSet, tilt_rad: float) -> float:
    """How far below the hole plate's top face a peg tilted by θ can reach, at its lowest tip
    point, while its tip is still at the hole's mouth [m]: the chamfer's depth plus d·|sin θ|.

    A tilted tip is lower at one rim point than at the opposite one by d·|sin θ|. While that
    high edge is at or above the chamfer's foot, a first contact is an entry contact (the tip
    on the top face, the chamfer or the bore's top edge), so the lowest point is at most this
    deep; a first contact deeper than this has the whole tip face in the bore: the peg is in
    its hole. (In the tilt plane the exact deepest entry contact, without a chamfer, is
    min(D/2 · sin 2θ, d sin θ) while the high edge stays above the face: never more.)
    """
    a = float(tilt_rad)
    if not (math.isfinite(a) and abs(a) < math.pi / 2):
        raise SpecError(f"tilt_rad: expected a finite value in (-pi/2, pi/2), got {tilt_rad!r}")
    return spec.chamfer_mm / 1000.0 + 2.0 * spec.peg_radius_m * abs(math.sin(a))
