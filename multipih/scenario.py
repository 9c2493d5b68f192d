"""Scenarios: what the cell believes, the truth drawn around it, and the start pose from the belief.

A real cell knows the **nominal** grasp (the fixture sets the plate to a nominal tilt θ₀, no
out-of-plane error), the **nominal** hole pose (CAD, ``SceneInfo.T_world_h``) and the tolerances
its fixtures are specified to. That is a :class:`CellBelief`. The truth (an
:class:`~multipih.sim.InitialDeviation`: the true tilt, the out-of-plane grasp errors, the hole
plate's offset and yaw) is drawn *around* the belief by the experiment (:class:`TruthSpread`) and
seen only by the simulator and the scoring.

Everything the robot does before its first measurement is a function of the belief alone:
:func:`start_position_h_m` (where the robot starts) and :meth:`CellBelief.stage1_prior` (the
numbers stage 1's search plans with). :func:`draw_scenario` puts the two together; a test checks
that two truths drawn around one belief start from the identical commanded pose.

The protocols (docs/strategy.md, "What the robot knows"):

- **honest** (the default of ``experiment stage1``, ``experiment pipeline`` and ``multipih
  demo``): θ₀ in the middle of the set's supported range, true θ = θ₀ + U(−δ, δ) (δ = 10° by
  default), out-of-plane grasp errors U(−2°, 2°), hole position U(−2, 2) mm in x and y, hole yaw
  U(−3°, 3°);
- **seed 004's** robustness scenarios (its Section 3.2: no noise, ±2 mm, ±5 mm, ±3°, ±7°,
  ±2 mm ±3°, ±5 mm ±7° on the hole pose), applied on top of the θ belief error
  (:data:`SEED004_SCENARIOS`).

In every protocol the cell's tolerances (the belief) are the spread the truth is drawn from: the
cell is specified to the errors it meets.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from multipih._validate import check_positive, check_range
from multipih.control.search import Stage1Prior
from multipih.exceptions import ConfigError
from multipih.geometry import PegHoleSet, equivalent_plane
from multipih.geometry.transforms import rotx, roty, rotz
from multipih.sim.types import InitialDeviation

#: the θ range stage 2 supports per set [deg] (docs/statics.md; Q2's tall pegs meet the plate
#: above 50°): the nominal grasp θ₀ is its middle
SUPPORTED_RANGE_DEG: dict[str, tuple[float, float]] = {
    "Q1": (20.0, 60.0),
    "Q2": (24.0, 50.0),
    "Q3": (20.0, 60.0),
}
DEFAULT_RANGE_DEG = (20.0, 60.0)


def nominal_tilt_deg(peg_set: PegHoleSet) -> float:
    """θ₀ for a set: the middle of the range stage 2 supports (Q1, Q3: 40°; Q2: 37°)."""
    lo, hi = SUPPORTED_RANGE_DEG.get(peg_set.name, DEFAULT_RANGE_DEG)
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class TruthSpread:
    """How far the truth lies from the belief (uniform draws, ± each value).

    Attributes:
        tilt_deg: δ, the grasp tilt's error about θ₀ [deg].
        rot_x_deg, rot_z_deg: out-of-plane grasp errors about X_p, Z_p [deg].
        offset_mm: hole plate position error along X_h and along Y_h [mm].
        yaw_deg: hole plate rotation about Z_h [deg].
    """

    tilt_deg: float = 10.0
    rot_x_deg: float = 2.0
    rot_z_deg: float = 2.0
    offset_mm: float = 2.0
    yaw_deg: float = 3.0

    def __post_init__(self) -> None:
        check_range("tilt_deg", self.tilt_deg, 0.0, 30.0)
        check_range("rot_x_deg", self.rot_x_deg, 0.0, 10.0)
        check_range("rot_z_deg", self.rot_z_deg, 0.0, 10.0)
        check_range("offset_mm", self.offset_mm, 0.0, 10.0)
        check_range("yaw_deg", self.yaw_deg, 0.0, 15.0)


#: seed 004's seven robustness scenarios (its Section 3.2) as hole-pose spreads; the grasp's
#: θ belief error and out-of-plane errors of the honest protocol come on top
SEED004_SCENARIOS: dict[str, tuple[float, float]] = {
    # name: (offset_mm, yaw_deg)
    "none": (0.0, 0.0),
    "pos2": (2.0, 0.0),
    "pos5": (5.0, 0.0),
    "rot3": (0.0, 3.0),
    "rot7": (0.0, 7.0),
    "pos2rot3": (2.0, 3.0),
    "pos5rot7": (5.0, 7.0),
}
#: the scenarios' names as seed 004's tables head their columns
SEED004_LABELS: dict[str, str] = {
    "none": "no noise",
    "pos2": "±2 mm",
    "pos5": "±5 mm",
    "rot3": "±3°",
    "rot7": "±7°",
    "pos2rot3": "±2 mm ±3°",
    "pos5rot7": "±5 mm ±7°",
}
#: SAC-SV's success rates in seed 004's Table 2 [%], the paper's best method, per scenario
SEED004_SAC_SV_SR = {
    "none": 100,
    "pos2": 100,
    "pos5": 70,
    "rot3": 100,
    "rot7": 100,
    "pos2rot3": 100,
    "pos5rot7": 62,
}


def seed004_spread(name: str, tilt_deg: float = 10.0) -> TruthSpread:
    """The :class:`TruthSpread` of one of seed 004's scenarios (``SEED004_SCENARIOS``)."""
    if name not in SEED004_SCENARIOS:
        raise ConfigError(f"scenario: expected one of {list(SEED004_SCENARIOS)}, got {name!r}")
    off, yaw = SEED004_SCENARIOS[name]
    return TruthSpread(tilt_deg=tilt_deg, offset_mm=off, yaw_deg=yaw)


@dataclass(frozen=True)
class CellBelief:
    """What the cell knows before the episode: nominal values and the tolerances around them.

    The nominal out-of-plane grasp is zero and the nominal hole pose is the CAD one; both are
    implied. Tolerances are what the cell is specified to (± each), not the drawn truth.

    Attributes:
        grasp_tilt_deg: θ₀, the fixture's nominal grasp tilt about Y_p [deg].
        tilt_tol_deg: the tilt tolerance ±δ [deg].
        out_of_plane_tol_deg: the out-of-plane grasp tolerance (about X_p and Z_p) [deg].
        position_tol_mm: the hole plate's position tolerance along X_h and Y_h [mm].
        yaw_tol_deg: the hole plate's yaw tolerance [deg].
        start_gap_mm: the lowest tip clears the nominal top face by at least this at the start,
            for every grasp within the tolerances [mm].
    """

    grasp_tilt_deg: float
    tilt_tol_deg: float = 10.0
    out_of_plane_tol_deg: float = 2.0
    position_tol_mm: float = 2.0
    yaw_tol_deg: float = 3.0
    start_gap_mm: float = 1.0

    def __post_init__(self) -> None:
        check_range("grasp_tilt_deg", self.grasp_tilt_deg, 1.0, 75.0)
        check_range("tilt_tol_deg", self.tilt_tol_deg, 0.0, 30.0)
        if self.grasp_tilt_deg - self.tilt_tol_deg <= 0.5:
            raise ConfigError(
                f"tilt_tol_deg: expected θ₀ − tolerance > 0.5° (θ₀ = {self.grasp_tilt_deg}°), "
                f"got {self.tilt_tol_deg!r}"
            )
        check_range("out_of_plane_tol_deg", self.out_of_plane_tol_deg, 0.0, 10.0)
        check_range("position_tol_mm", self.position_tol_mm, 0.0, 10.0)
        check_range("yaw_tol_deg", self.yaw_tol_deg, 0.0, 15.0)
        check_positive("start_gap_mm", self.start_gap_mm)

    @classmethod
    def for_set(
        cls,
        peg_set: PegHoleSet,
        spread: TruthSpread | None = None,
        grasp_tilt_deg: float | None = None,
    ) -> CellBelief:
        """The belief of a cell specified to ``spread`` (default: the honest protocol's), with
        θ₀ = ``grasp_tilt_deg`` (a commissioned part's) or :func:`nominal_tilt_deg`."""
        s = spread or TruthSpread()
        return cls(
            grasp_tilt_deg=nominal_tilt_deg(peg_set) if grasp_tilt_deg is None else grasp_tilt_deg,
            tilt_tol_deg=s.tilt_deg,
            out_of_plane_tol_deg=max(s.rot_x_deg, s.rot_z_deg),
            position_tol_mm=s.offset_mm,
            yaw_tol_deg=s.yaw_deg,
        )

    def stage1_prior(self, peg_set: PegHoleSet) -> Stage1Prior:
        """The numbers stage 1's search plans with: nominal geometry and these tolerances."""
        ep = equivalent_plane(peg_set)
        th0 = math.radians(self.grasp_tilt_deg)
        dth = math.radians(self.tilt_tol_deg)
        l = peg_set.peg_length_m
        # the tips' spread along X_h over the tolerances: tilt (l·sin θ over θ₀ ± δ, about the
        # start's aim) and hole position; across: hole position, the out-of-plane roll (l·sin e)
        # and the yaw (the hull tips sit s from the plane's origin)
        oop = math.radians(self.out_of_plane_tol_deg)
        yaw = math.radians(self.yaw_tol_deg)
        x_tilt = l * (math.sin(th0 + dth) - math.sin(max(th0 - dth, 0.0)))
        return Stage1Prior(
            peg_radius_m=peg_set.peg_radius_m,
            hole_radius_m=peg_set.hole_radius_m,
            span_x_m=x_tilt + 2.0 * self.position_tol_mm * 1e-3 + 2.0 * ep.half_spacing_m * yaw,
            span_y_m=2.0 * (self.position_tol_mm * 1e-3 + l * math.sin(oop))
            + 2.0 * ep.half_spacing_m * (1.0 - math.cos(yaw)),
            friction=peg_set.friction,
        )

    def inward_aim_m(self, peg_set: PegHoleSet) -> float:
        """How far inward (−X_h) of the nominal constrained-state position the start aims the
        tips: the outward side is the unforgiving one (a tip outward of its constrained-state
        position puts its lowest edge on the top face beyond the hole), so the aim covers the
        outward-most tip the tolerances allow — a tilt δ below θ₀ (l·(sin θ₀ − sin(θ₀ − δ)))
        and the hole position tolerance. Tips then land in their holes or inward of them, never
        outward, and stage 1's search knows which way to go."""
        th0 = math.radians(self.grasp_tilt_deg)
        lo = max(th0 - math.radians(self.tilt_tol_deg), 0.0)
        l = peg_set.peg_length_m
        s = equivalent_plane(peg_set).half_spacing_m
        # the hole yaw and the grasp's yaw turn one hull tip outward by s·sin(angle)
        turn = math.radians(self.yaw_tol_deg) + math.radians(self.out_of_plane_tol_deg)
        return l * (math.sin(th0) - math.sin(lo)) + self.position_tol_mm * 1e-3 + s * math.sin(turn)


def _lowest_rim_z_m(peg_set: PegHoleSet, R_err: np.ndarray) -> float:
    """The lowest point of the hull pegs' tip rims, relative to O_p̄ along Z [m]."""
    s, l, r = equivalent_plane(peg_set).half_spacing_m, peg_set.peg_length_m, peg_set.peg_radius_m
    phi = np.linspace(0.0, 2.0 * math.pi, 73)
    z_low = math.inf
    for y in (-s, s):
        tip = R_err @ np.array([0.0, y, -l])
        rim = tip[2] + r * (np.cos(phi) * R_err[2, 0] + np.sin(phi) * R_err[2, 1])
        z_low = min(z_low, float(rim.min()))
    return z_low


def start_position_h_m(peg_set: PegHoleSet, belief: CellBelief) -> tuple[float, float, float]:
    """Where the robot starts O_p̄ in the nominal {h}, from the belief alone.

    Along X_h: the hull tips at their constrained-state offset −(R − r cos θ₀) for the nominal
    tilt, moved :meth:`CellBelief.inward_aim_m` further inward. Along Z_h: the lowest rim point
    of either hull tip at least ``start_gap_mm`` above the top face for every grasp within the
    tolerances (tilt θ₀ ± δ, out-of-plane ± the tolerance on both axes).
    """
    th0 = math.radians(belief.grasp_tilt_deg)
    r, R, l = peg_set.peg_radius_m, peg_set.hole_radius_m, peg_set.peg_length_m
    x0 = l * math.sin(th0) - (R - r * math.cos(th0)) - belief.inward_aim_m(peg_set)
    dth = math.radians(belief.tilt_tol_deg)
    oop = math.radians(belief.out_of_plane_tol_deg)
    z_low = math.inf
    for th in np.linspace(max(th0 - dth, 0.0), th0 + dth, 21):
        for ex in (-oop, 0.0, oop):
            for ez in (-oop, 0.0, oop):
                z_low = min(z_low, _lowest_rim_z_m(peg_set, roty(th) @ rotx(ex) @ rotz(ez)))
    return (x0, 0.0, -z_low + belief.start_gap_mm * 1e-3)


@dataclass(frozen=True)
class Scenario:
    """One episode's setting: the cell's belief and the truth the simulator is reset with.

    ``truth.start_h_m`` is the robot's start, computed from the belief (it lives in
    :class:`InitialDeviation` because the simulator places the robot there at reset).
    """

    belief: CellBelief
    truth: InitialDeviation

    @property
    def theta_true_deg(self) -> float:
        return math.degrees(self.truth.grasp_tilt_rad)


def draw_hole_pose(spread: TruthSpread, rng: np.random.Generator) -> InitialDeviation:
    """The hole plate's pose error alone, drawn around the nominal (CAD) pose: position
    U(−a, a) along X_h and Y_h, yaw U(−b, b) about Z_h (through O_h), with a =
    ``spread.offset_mm``, b = ``spread.yaw_deg``; no grasp error. Seed 004's scenario
    perturbation, and the hole part of :func:`draw_truth`."""
    off = rng.uniform(-spread.offset_mm, spread.offset_mm, 2) * 1e-3
    yaw = rng.uniform(-spread.yaw_deg, spread.yaw_deg)
    return InitialDeviation(
        hole_offset_h_m=(float(off[0]), float(off[1]), 0.0),
        hole_rot_h_rad=(0.0, 0.0, math.radians(yaw)),
    )


def draw_truth(
    belief: CellBelief, spread: TruthSpread, rng: np.random.Generator
) -> InitialDeviation:
    """The unknowns drawn around the belief (no start pose: see :func:`draw_scenario`): the
    grasp (tilt θ₀ ± δ, out-of-plane errors), then the hole pose (:func:`draw_hole_pose`)."""
    th = belief.grasp_tilt_deg + rng.uniform(-spread.tilt_deg, spread.tilt_deg)
    ex = rng.uniform(-spread.rot_x_deg, spread.rot_x_deg)
    ez = rng.uniform(-spread.rot_z_deg, spread.rot_z_deg)
    return replace(
        draw_hole_pose(spread, rng),
        grasp_tilt_rad=math.radians(th),
        grasp_rot_x_rad=math.radians(ex),
        grasp_rot_z_rad=math.radians(ez),
    )


def draw_scenario(
    peg_set: PegHoleSet,
    rng: np.random.Generator,
    spread: TruthSpread | None = None,
    belief: CellBelief | None = None,
) -> Scenario:
    """A belief (default: :meth:`CellBelief.for_set` with ``spread``), a truth drawn around it
    with ``spread`` (default the honest protocol's) and the start from the belief."""
    spread = spread or TruthSpread()
    belief = belief or CellBelief.for_set(peg_set, spread)
    truth = draw_truth(belief, spread, rng)
    return Scenario(belief, replace(truth, start_h_m=start_position_h_m(peg_set, belief)))


def cell_friction(peg_set: PegHoleSet, seed: int, spread: float) -> float | None:
    """The true friction of one simulated cell: the spec's nominal μ × U(1 − spread, 1 +
    spread), drawn from ``seed`` (its own stream: nothing else's draws move); None for
    ``spread = 0`` (the cell simulates the spec's μ, as every run before this option).

    A real part's μ is not its handbook value: with a spread the calibrated μ* is the cell's,
    and the spec's stays what the cell believes (the stage-1 search's prior).
    """
    check_range("friction spread", spread, 0.0, 0.5)
    if spread == 0.0:
        return None
    rng = np.random.default_rng([int(seed), 0x6D75])  # "mu"
    mu = peg_set.friction * float(rng.uniform(1.0 - spread, 1.0 + spread))
    return float(min(max(mu, 0.01), 1.99))
