"""Stage 1's search for the holes on the hole plate's top face, at a constant contact force.

With a belief error in the grasp tilt the hull tips land millimetres beside their holes. The
start (:func:`multipih.scenario.start_position_h_m`) aims them inward of their constrained-state
position by the most the tolerances can put them outward, so they land *in* their holes or
*inward* of them on the top face — never outward. The search then knows its direction:

- ``"directed"`` (default): slide outward (+X of {p̄} across the hole axis) at a constant press
  along the hole axis, compliant across (Y follows the lateral force: a tip whose rim rests on
  a hole's side edge is pushed towards the hole's axis and drops in — held at its Y, a tilted tip
  cannot fit the hole's mouth) and, when the tolerances put the tips further aside than the hole
  can catch, sweeping across the whole span at the landing and at every step of 0.8 R outward
  (a comb), until the force against the motion says the tips are **blocked** by a
  hole's outward rim (the constrained state's N1 contact). A tip on the top face slides freely
  (friction
  only), drops along the axis where its lowest (outward) edge passes into the hole, and is then
  blocked; a tip already in its hole is blocked at once. Either way stage 1's adjustment takes
  over from there.
- ``"spiral"``: seed 004's industry baseline — an Archimedean spiral in the plane of the top
  face around the landing point at a constant press, ending at the first **drop** along the
  axis (or a block).

The in-plane paths are small classes of their own, shared with seed 004's conventional baselines
(:mod:`multipih.control.baseline`): :class:`SpiralPath` (the Archimedean spiral) and
:class:`RandomPath` (seeded uniform random waypoints). Each is advanced by arc length and returns
the new position in the plane.

Every decision is made from measurements: the F/T reading (press along the axis, lateral
force) and the robot's own pose (height along the nominal hole axis, travel). The search has a
time budget and a travel limit from the belief (:class:`Stage1Prior`); running out of either
ends it with a typed :class:`SearchStatus`.
"""

from __future__ import annotations

import enum
import math
from dataclasses import asdict, dataclass

import numpy as np

from multipih._validate import check_nonneg, check_positive, check_range
from multipih.exceptions import ConfigError

PATTERNS = ("directed", "spiral", "off")


class SearchStatus(enum.Enum):
    RUNNING = "running"
    BLOCKED = "blocked"  # a hole's rim stops the lateral motion: the tips are in their holes
    DROPPED = "dropped"  # the plate dropped along the axis (the spiral's end)
    EXHAUSTED = "exhausted"  # travelled the whole span the belief allows without a block
    TIMEOUT = "timeout"  # the search's time budget ran out


@dataclass(frozen=True)
class Stage1Prior:
    """What stage 1 plans its search with: nominal geometry and the belief's tolerances.

    Built by :meth:`multipih.scenario.CellBelief.stage1_prior`; nothing here is drawn truth.

    Attributes:
        peg_radius_m, hole_radius_m: nominal r and R [m].
        span_x_m: how far the hull tips' landing can spread along X_h over the tolerances [m].
        span_y_m: the same across, along Y_h [m].
        friction: the nominal (spec) friction coefficient, for the block test.
    """

    peg_radius_m: float
    hole_radius_m: float
    span_x_m: float
    span_y_m: float
    friction: float = 0.4

    def __post_init__(self) -> None:
        check_positive("peg_radius_m", self.peg_radius_m)
        check_positive("hole_radius_m", self.hole_radius_m)
        if self.hole_radius_m <= self.peg_radius_m:
            raise ConfigError(
                f"hole_radius_m: expected > peg_radius_m = {self.peg_radius_m}, "
                f"got {self.hole_radius_m!r}"
            )
        check_range("span_x_m", self.span_x_m, 0.0, 0.1)
        check_range("span_y_m", self.span_y_m, 0.0, 0.1)
        check_range("friction", self.friction, 0.0, 2.0)

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class SearchConfig:
    """Parameters of the top-face search.

    Attributes:
        pattern: ``"directed"``, ``"spiral"`` (seed 004's baseline) or ``"off"``.
        speed_m_s: lateral speed on the top face [m/s].
        speed_after_drop_m_s: lateral speed once a drop was seen (the tips are in the hole
            mouths and will meet a rim) [m/s].
        press_n: the press along the hole axis [N].
        mass_kg, damping_ns_m: the axial force-tracking admittance [kg, N·s/m].
        max_axial_speed_m_s: its speed limit [m/s]: the approach speed, at which the robot is
            known to make contact safely. A tip that slides off the face into its hole makes the
            press lose its contact; at 5 mm/s the plate then met the constrained state's wedge
            with 67 N (seed 004's ±5 mm scenario, Q1 seed 4017).
        settle_s: hold still this long at the start so the press settles [s].
        damping_across_ns_m: the directed search's compliance across its motion (force
            tracking f_y = 0 with this damping) [N·s/m].
        block_margin_n: the force against the motion (directed; the whole lateral force for the
            spiral) counts as a block when it exceeds the sliding friction μ·press by this much
            [N].
        block_filter_s: low-pass time constant of the lateral force for the block test [s].
        drop_m: a fall along the axis below the search's start height by more than this is a
            drop [m] (the top face is flat: a tip that slides on it keeps its height).
        pitch_fraction: the spiral's pitch and the weave's advance between sweeps, as a
            fraction of the hole radius (a hole disc of radius R cannot slip between two passes).
        budget_s: the search's time budget [s]; ``None`` = the time to cover the belief's
            span at ``speed_m_s`` (directed: the outward travel, weaving included; spiral: the
            area) × 1.5 + 3 s.
    """

    pattern: str = "directed"
    speed_m_s: float = 0.002
    speed_after_drop_m_s: float = 0.001
    press_n: float = 5.0
    mass_kg: float = 3.0
    damping_ns_m: float = 1500.0
    max_axial_speed_m_s: float = 0.002
    damping_across_ns_m: float = 1500.0
    settle_s: float = 0.3
    block_margin_n: float = 2.5
    block_filter_s: float = 0.01
    drop_m: float = 3e-4
    pitch_fraction: float = 0.8
    budget_s: float | None = None

    def __post_init__(self) -> None:
        if self.pattern not in PATTERNS:
            raise ConfigError(f"pattern: expected one of {list(PATTERNS)}, got {self.pattern!r}")
        check_range("speed_m_s", self.speed_m_s, 0.0, 0.02, lo_open=True)
        check_range("speed_after_drop_m_s", self.speed_after_drop_m_s, 0.0, 0.02, lo_open=True)
        check_range("press_n", self.press_n, 0.0, 30.0, lo_open=True)
        for name in (
            "mass_kg",
            "damping_ns_m",
            "damping_across_ns_m",
            "block_margin_n",
            "block_filter_s",
            "drop_m",
        ):
            check_positive(name, getattr(self, name))
        check_range("max_axial_speed_m_s", self.max_axial_speed_m_s, 0.0, 0.02, lo_open=True)
        check_nonneg("settle_s", self.settle_s)
        check_range("pitch_fraction", self.pitch_fraction, 0.05, 1.0)
        if self.budget_s is not None:
            check_positive("budget_s", self.budget_s)


class SpiralPath:
    """An Archimedean spiral r = b·φ around the origin, b = pitch / 2π, walked by arc length.

    Every point of the plane within the swept disc lies within half a pitch of the path.

    Args:
        pitch_m: the distance between two turns [m].
    """

    def __init__(self, pitch_m: float) -> None:
        self.pitch_m = check_positive("pitch_m", pitch_m)
        self.reset()

    def reset(self) -> None:
        self.phi_rad = 0.0
        self.length_m = 0.0

    @property
    def radius_m(self) -> float:
        """The spiral's radius at the current point [m]."""
        return self.pitch_m / (2.0 * math.pi) * self.phi_rad

    def advance(self, ds_m: float) -> np.ndarray:
        """Walk ``ds_m`` further along the spiral; returns the new (x, y) [m]."""
        b = self.pitch_m / (2.0 * math.pi)
        r = b * self.phi_rad
        self.phi_rad += ds_m / math.hypot(r, b) if r > 0.0 or b > 0.0 else 0.0
        r = b * self.phi_rad
        self.length_m += ds_m
        return np.array([r * math.cos(self.phi_rad), r * math.sin(self.phi_rad)])

    @staticmethod
    def length_to_cover_m(radius_m: float, pitch_m: float) -> float:
        """The path length that sweeps a disc of ``radius_m``: its area over the pitch [m]."""
        return math.pi * radius_m * radius_m / pitch_m


class RandomPath:
    """Straight legs between waypoints drawn uniformly in the square ±``half_range_m`` about the
    origin (seed 004's random search: displacements in the plane from a uniform distribution),
    walked by arc length. Reproducible: the waypoints come from the generator given.

    Args:
        half_range_m: the square's half width [m].
        rng: the generator the waypoints are drawn from (seeded by the caller).
    """

    def __init__(self, half_range_m: float, rng: np.random.Generator) -> None:
        self.half_range_m = check_positive("half_range_m", half_range_m)
        if not isinstance(rng, np.random.Generator):
            raise ConfigError(f"rng: expected a numpy Generator, got {type(rng).__name__}")
        self._rng = rng
        self.reset()

    def reset(self) -> None:
        self.length_m = 0.0
        self.legs = 0
        self._pos = np.zeros(2)
        self._goal = self._draw()

    def _draw(self) -> np.ndarray:
        self.legs += 1
        return self._rng.uniform(-self.half_range_m, self.half_range_m, 2)

    def advance(self, ds_m: float) -> np.ndarray:
        """Walk ``ds_m`` further (to the next waypoint, then on towards a new one); returns the
        new (x, y) [m]."""
        self.length_m += ds_m
        while ds_m > 1e-15:
            d = self._goal - self._pos
            n = float(np.linalg.norm(d))
            if n <= ds_m:
                self._pos = self._goal.copy()
                ds_m -= n
                self._goal = self._draw()
            else:
                self._pos = self._pos + d * (ds_m / n)
                ds_m = 0.0
        return self._pos.copy()


class TopFaceSearch:
    """The search's state machine; the stage-1 controller runs it from the first contact.

    :meth:`start` at contact, then :meth:`step` each period returns the pose increment (in
    {p̄}, a pure translation) and the status. Positions are of O_p̄ in the plane of the nominal
    top face, relative to where the search started.
    """

    def __init__(self, config: SearchConfig, prior: Stage1Prior, dt_s: float) -> None:
        if not isinstance(config, SearchConfig):
            raise ConfigError(f"config: expected SearchConfig, got {type(config).__name__}")
        if not isinstance(prior, Stage1Prior):
            raise ConfigError(f"prior: expected Stage1Prior, got {type(prior).__name__}")
        self.config = config
        self.prior = prior
        self.dt_s = check_positive("dt_s", dt_s)
        R = prior.hole_radius_m
        self.pitch_m = config.pitch_fraction * R
        # the weave covers what the hole's catch does not: a lowest edge within R/2 of the
        # hole's axis line along X is caught for sure
        self.weave_m = max(0.0, 0.5 * prior.span_y_m - 0.5 * R)
        # outward travel: from the inward-most landing to the outward rim of the hole
        self.max_travel_m = prior.span_x_m + 2.0 * R
        self._comb = self._comb_vertices() if self.weave_m > 0.0 else np.zeros((0, 2))
        self.budget_s = config.budget_s if config.budget_s is not None else self._budget()
        self._alpha = 1.0 - math.exp(-dt_s / config.block_filter_s)
        self.reset()

    def _budget(self) -> float:
        c = self.config
        if c.pattern == "spiral":
            # area of a disc that holds the span's box, swept at pitch p: A / p / v
            r = 0.5 * math.hypot(self.max_travel_m, self.prior.span_y_m) + self.pitch_m
            length = SpiralPath.length_to_cover_m(r, self.pitch_m)
        elif self.weave_m > 0.0:
            length = float(np.sum(np.linalg.norm(np.diff(self._comb, axis=0), axis=1)))
            length += self.weave_m
        else:
            length = self.max_travel_m
        return 1.5 * length / c.speed_m_s + c.settle_s + 3.0

    def reset(self) -> None:
        self.status = SearchStatus.RUNNING
        self.t_start_s: float | None = None
        self.t_end_s: float | None = None
        self.t_drop_s: float | None = None
        self._t = 0.0
        self.travel_m = 0.0  # outward progress (directed) or arc length (spiral)
        self.path_m = 0.0
        self.lateral_n = 0.0
        self._f_lat = np.zeros(3)
        self._v_ax = 0.0
        self._h0: float | None = None
        self._pos = np.zeros(2)
        self._spiral = SpiralPath(self.pitch_m)
        self._leg = 0
        self._ex = np.array([1.0, 0.0, 0.0])
        self._ey = np.array([0.0, 1.0, 0.0])

    @property
    def dropped(self) -> bool:
        return self.t_drop_s is not None

    @property
    def elapsed_s(self) -> float:
        if self.t_start_s is None:
            return 0.0
        end = self.t_end_s if self.t_end_s is not None else math.inf
        return min(end, self._t) - self.t_start_s

    def start(self, t_s: float, up_pbar: np.ndarray) -> None:
        """Begin at contact; ``up_pbar`` is the nominal hole axis in {p̄} (unit)."""
        self.reset()
        self.t_start_s = float(t_s)
        self._t = float(t_s)
        up = np.asarray(up_pbar, dtype=float)
        ex = np.array([1.0, 0.0, 0.0]) - up[0] * up
        self._ex = ex / np.linalg.norm(ex)
        self._ey = np.cross(up, self._ex)

    def _target(self, ds: float) -> np.ndarray:
        """Advance the path by arc length ``ds``; returns the new in-plane position."""
        c = self.config
        if c.pattern == "spiral":
            self.travel_m += ds
            return self._spiral.advance(ds)
        if self.weave_m <= 0.0:
            self.travel_m += ds
            return np.array([self.travel_m, 0.0])
        # the comb: a full sweep across at each station, then a step of pitch_m outward
        p = self._pos.copy()
        while ds > 1e-15 and self._leg < len(self._comb):
            goal = self._comb[self._leg]
            d = goal - p
            n = float(np.linalg.norm(d))
            if n <= ds:
                p, ds = goal.copy(), ds - n
                self._leg += 1
            else:
                p, ds = p + d * (ds / n), 0.0
        self.travel_m = float(p[0])
        return p

    def _comb_vertices(self) -> np.ndarray:
        """(0, 0) → (0, +A) → (0, −A) → (Δ, −A) → (Δ, +A) → (2Δ, +A) → …: every station
        swept across the whole span (the landing station included, both ways)."""
        A, step = self.weave_m, self.pitch_m
        n = math.ceil(self.max_travel_m / step)
        pts = [(0.0, A), (0.0, -A)]
        side = -A
        for k in range(1, n + 1):
            x = min(k * step, self.max_travel_m)
            pts.append((x, side))
            side = -side
            pts.append((x, side))
        return np.array(pts)

    def step(
        self, t_s: float, wrench_pbar: np.ndarray, height_m: float, up_pbar: np.ndarray
    ) -> tuple[np.ndarray, SearchStatus]:
        """One period: the {p̄} increment (6) and the status after it.

        Args:
            t_s: time [s].
            wrench_pbar: the reading (f, m) in {p̄} [N, N·m].
            height_m: O_p̄'s height along the nominal hole axis [m] (the robot's own pose).
            up_pbar: the nominal hole axis in {p̄}.
        """
        c = self.config
        if self.t_start_s is None:
            raise ConfigError("search: step() before start()")
        self._t = float(t_s)
        inc = np.zeros(6)
        if self.status is not SearchStatus.RUNNING:
            return inc, self.status
        up = np.asarray(up_pbar, dtype=float)
        f = np.asarray(wrench_pbar[:3], dtype=float)
        f_up = float(f @ up)
        # the axial press: force tracking with mass and damping (semi-implicit Euler)
        e = c.press_n - f_up  # > 0: too little push from the plate: go down
        self._v_ax += self.dt_s * (e - c.damping_ns_m * self._v_ax) / c.mass_kg
        self._v_ax = float(np.clip(self._v_ax, -c.max_axial_speed_m_s, c.max_axial_speed_m_s))
        inc[:3] = -up * self._v_ax * self.dt_s
        self._f_lat += self._alpha * ((f - f_up * up) - self._f_lat)
        directed = c.pattern == "directed"
        # the force against the motion: directed along −X (outward motion), spiral all of it
        self.lateral_n = (
            max(0.0, -float(self._f_lat @ self._ex))
            if directed
            else float(np.linalg.norm(self._f_lat))
        )
        tau = t_s - self.t_start_s
        if tau < c.settle_s:
            return inc, self.status
        if self._h0 is None:
            self._h0 = float(height_m)
        if self.t_drop_s is None and self._h0 - height_m > c.drop_m:
            self.t_drop_s = float(t_s)
            if c.pattern == "spiral":
                return self._end(SearchStatus.DROPPED, t_s, inc)
        if self.lateral_n > self.prior.friction * c.press_n + c.block_margin_n:
            return self._end(SearchStatus.BLOCKED, t_s, inc)
        if tau > self.budget_s:
            return self._end(SearchStatus.TIMEOUT, t_s, inc)
        if directed and self.travel_m >= self.max_travel_m:
            return self._end(SearchStatus.EXHAUSTED, t_s, inc)
        v = c.speed_after_drop_m_s if self.dropped else c.speed_m_s
        new = self._target(v * self.dt_s)
        d = new - self._pos
        self._pos = new
        self.path_m += float(np.linalg.norm(d))
        inc[:3] += d[0] * self._ex + d[1] * self._ey
        if directed:
            # compliant across: move along the measured push of a hole's edge (f_y → 0), less
            # the friction the path's own motion across makes (it opposes the sweep: followed,
            # it would shrink the weave)
            n = float(np.linalg.norm(d))
            f_fric = -self.prior.friction * c.press_n * (d[1] / n) if n > 0.0 else 0.0
            f_y = float(f @ self._ey) - f_fric
            v_y = float(np.clip(f_y / c.damping_across_ns_m, -c.speed_m_s, c.speed_m_s))
            inc[:3] += self._ey * v_y * self.dt_s
        return inc, self.status

    def _end(
        self, status: SearchStatus, t_s: float, inc: np.ndarray
    ) -> tuple[np.ndarray, SearchStatus]:
        self.status = status
        self.t_end_s = float(t_s)
        return inc, status
