"""Random valid peg-hole sets, deterministic from a seed (numpy only).

:func:`random_set` draws a part within :class:`SetRanges` — peg count, diameter, length, radial
clearance, friction — with an irregular layout (no grid, no ring: points drawn one by one in a
disc, each at least the hole diameter plus a drawn wall from every other) and plates sized to the
layout. Every set it returns passes the spec's own checks (:class:`PegHoleSet`) and has a
supported grasp-tilt range (:func:`supported_tilt_range_deg`) at least ``2 · tilt_tol_deg``
wide, so the honest protocol's θ₀ ± δ lies inside it.

The supported range is the geometry's: the tilt must be past the jamming angle arccos(d/D) by a
margin (stage 2's statics has no peg on a hole wall), and the peg plate must clear the hole
plate by ≥ 1 mm in the constrained state (:func:`~multipih.geometry.derived.peg_plate_height_m`),
within the 20°–60° the strategy was validated over.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from multipih.exceptions import ConfigError, SpecError
from multipih.geometry.derived import peg_plate_height_m
from multipih.geometry.spec import PegHoleSet

#: the grasp tilt range the strategy was validated over (Q1, Q3) [deg]
TILT_LIMITS_DEG = (20.0, 60.0)
#: how far past the jamming angle the lowest supported tilt lies [deg]
JAM_MARGIN_DEG = 8.0
#: the least clearance between the plates in the constrained state [m] (stage1.check_tilt_range)
PLATE_CLEARANCE_M = 1e-3


def supported_tilt_range_deg(
    peg_set: PegHoleSet,
    limits_deg: tuple[float, float] = TILT_LIMITS_DEG,
    step_deg: float = 0.5,
) -> tuple[float, float] | None:
    """The grasp tilts the geometry supports [deg]: from max(20°, arccos(d/D) + 8°) up to the
    last tilt (in ``step_deg``) at which the peg plate still clears the hole plate by 1 mm, at
    most 60°; None if that is empty."""
    lo = max(limits_deg[0], math.degrees(peg_set.jamming_angle_rad) + JAM_MARGIN_DEG)
    lo = math.ceil(lo / step_deg) * step_deg
    hi = None
    th = lo
    while th <= limits_deg[1] + 1e-9:
        if peg_plate_height_m(peg_set, math.radians(th)) < PLATE_CLEARANCE_M:
            break
        hi = th
        th += step_deg
    if hi is None or hi <= lo:
        return None
    return (float(lo), float(hi))


@dataclass(frozen=True)
class SetRanges:
    """What :func:`random_set` draws from (uniform within each ``(lo, hi)``).

    Attributes:
        n_pegs: peg count, inclusive.
        peg_diameter_mm: peg diameter d [mm].
        peg_length_mm: peg length l [mm].
        clearance_mm: radial clearance (D − d) / 2 [mm].
        friction: the nominal μ.
        wall_mm: wall between neighbouring holes, beyond the spec's 1 mm minimum [mm].
        tilt_tol_deg: the supported tilt range must be at least twice this wide [deg].
    """

    n_pegs: tuple[int, int] = (2, 9)
    peg_diameter_mm: tuple[float, float] = (4.0, 25.0)
    peg_length_mm: tuple[float, float] = (15.0, 60.0)
    clearance_mm: tuple[float, float] = (0.01, 0.1)
    friction: tuple[float, float] = (0.15, 0.6)
    wall_mm: tuple[float, float] = (2.0, 8.0)
    tilt_tol_deg: float = 10.0

    def __post_init__(self) -> None:
        for name in ("peg_diameter_mm", "peg_length_mm", "clearance_mm", "friction", "wall_mm"):
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo <= hi):
                raise ConfigError(f"{name}: expected 0 < lo <= hi, got {(lo, hi)!r}")
        lo_n, hi_n = self.n_pegs
        if not (isinstance(lo_n, int) and isinstance(hi_n, int) and 2 <= lo_n <= hi_n <= 20):
            raise ConfigError(f"n_pegs: expected ints 2 <= lo <= hi <= 20, got {self.n_pegs!r}")
        if self.friction[1] >= 2.0:
            raise ConfigError(f"friction: expected hi < 2, got {self.friction!r}")
        if not 0.0 <= self.tilt_tol_deg <= 20.0:
            raise ConfigError(f"tilt_tol_deg: expected a value in [0, 20], got {self.tilt_tol_deg}")


def _layout(rng: np.random.Generator, n: int, spacing_mm: float) -> np.ndarray:
    """n points in a disc, each ≥ ``spacing_mm`` from the others, centred on their mean."""
    radius = spacing_mm * (0.6 + 0.55 * math.sqrt(n))
    for _ in range(200):
        pts: list[np.ndarray] = []
        for _ in range(2000):
            if len(pts) == n:
                break
            rho = radius * math.sqrt(float(rng.uniform()))
            phi = float(rng.uniform(0.0, 2.0 * math.pi))
            p = np.array([rho * math.cos(phi), rho * math.sin(phi)])
            if all(float(np.linalg.norm(p - q)) >= spacing_mm for q in pts):
                pts.append(p)
        if len(pts) == n:
            xy = np.asarray(pts)
            return np.round(xy - xy.mean(axis=0), 2)
        radius *= 1.1
    raise SpecError(f"layout: could not place {n} holes {spacing_mm:.2f} mm apart")  # unreachable


def random_set(
    seed: int, ranges: SetRanges | None = None, name: str | None = None, max_tries: int = 100
) -> PegHoleSet:
    """A random valid part (module docstring), the same for the same seed and ranges.

    Raises:
        SpecError: no valid part in ``max_tries`` draws (ranges that admit none).
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigError(f"seed: expected an int >= 0, got {seed!r}")
    rg = ranges or SetRanges()
    rng = np.random.default_rng([int(seed), 0x5E7])
    last = ""
    for _ in range(max_tries):
        n = int(rng.integers(rg.n_pegs[0], rg.n_pegs[1] + 1))
        d = round(float(rng.uniform(*rg.peg_diameter_mm)), 2)
        c = round(float(rng.uniform(*rg.clearance_mm)), 3)
        l = round(float(rng.uniform(*rg.peg_length_mm)), 1)
        mu = round(float(rng.uniform(*rg.friction)), 3)
        wall = float(rng.uniform(*rg.wall_mm))
        D = round(d + 2.0 * c, 3)
        xy = _layout(rng, n, D + 1.0 + wall)
        rho = float(np.linalg.norm(xy, axis=1).max())
        margin = round(float(rng.uniform(3.0, 6.0)), 1)
        try:
            ps = PegHoleSet(
                name=name or f"R{int(seed):04d}",
                peg_diameter_mm=d,
                hole_diameter_mm=D,
                peg_length_mm=l,
                hole_depth_mm=round(l + 4.0, 1),
                layout_mm=tuple((float(x), float(y)) for x, y in xy),
                peg_plate_radius_mm=round(rho + d / 2 + margin, 1),
                peg_plate_thickness_mm=round(float(rng.uniform(8.0, 12.0)), 1),
                hole_plate_radius_mm=round(rho + D / 2 + 10.0, 1),
                friction=mu,
                density_kg_m3=float(rng.choice([1200.0, 2700.0])),
                material="generated",
                description=f"multipih.geometry.random_set(seed={int(seed)})",
            )
        except SpecError as exc:  # pragma: no cover - the draw is built to be valid
            last = str(exc)
            continue
        rng_deg = supported_tilt_range_deg(ps)
        if rng_deg is not None and rng_deg[1] - rng_deg[0] >= 2.0 * rg.tilt_tol_deg:
            return ps
        last = f"supported tilt range {rng_deg} narrower than 2 × {rg.tilt_tol_deg}°"
    raise SpecError(f"random_set(seed={seed}): no valid part in {max_tries} draws ({last})")
