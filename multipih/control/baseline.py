"""Seed 004's conventional baselines (its Section 3.3) behind the controller interface.

Three methods, one controller (:class:`BaselineController`, ``method`` in its config):

- ``"straight_down"``: the spring's rest moves straight down along the nominal hole axis from
  the start at ``descent_speed_m_s`` until the insertion succeeds or the (filtered) contact
  force exceeds ``contact_limit_n`` = 2 N — then it stops (:attr:`BaselineStatus.CONTACT_LIMIT`).
- ``"random"``: down to contact, then random moves in the plane of the hole plate (straight legs
  between waypoints drawn uniformly in ±``search_half_range_m``, :class:`RandomPath`, seeded by
  ``seed``) while holding ``press_n`` = 2 N along the hole axis.
- ``"spiral"``: the same with an Archimedean spiral (:class:`SpiralPath`, stage 1's spiral) of
  pitch ``pitch_fraction`` × 2 × the nominal radial clearance, so that a peg passes within the
  clearance of every point it sweeps.

Both searches stop moving in the plane at the first **drop** (the measured height falls
``drop_m`` below the height at the search's start: the pegs are in their holes) and keep pressing
until the pegs are in. The motion law is seed 004's admittance, eq. (6):
M ẍ + D ẋ + K (x − x_d) = W_ext with K = diag(1000, 1000, 1000, 20, 20, 20),
M = diag(3, 3, 3, 0.04, 0.04, 0.04), ζ = 2.8, 0.1 m/s and 1 rad/s (:func:`seed004_admittance`), on
the F/T reading through a 25 Hz first-order low-pass, the path moving x_d in the plane. Along the
hole axis the searches hold the 2 N press with stage 1's force tracking (damping 1500 N·s/m,
2 mm/s): with seed 004's D = 307 N·s/m there the press bounced on the simulated plate
(``press_damping_ns_m``).

Every episode ends in a recorded :class:`BaselineStatus`: on the controller's own completion claim
(``INSERTED``: O_p̄ within ``seated_tol_m`` of its seated height on the nominal top face while
pressed), on its time budget (``TIMEOUT``), when its search has swept the whole range
(``EXHAUSTED``), on straight down's contact limit, or when the safety stop on the wrench trips
(``FORCE_LIMIT``). The simulator's truth test scores the episode independently (a runner:
:mod:`multipih.experiment.baselines`). Seed 004's 5 N / 1 N·m constraints limit the F/T data the
admittance acts on (``max_wrench_error``).

Belief only: the controller knows the nominal hole frame (CAD) and clearance
(:class:`BaselinePrior`) and measures the F/T reading and its own pose; it never sees the truth.
"""

from __future__ import annotations

import enum
import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from multipih._validate import check_nonneg, check_positive, check_range, check_seed
from multipih.control.admittance import (
    AdmittanceConfig,
    AdmittanceController,
    force_tracking_config,
)
from multipih.control.base import Controller
from multipih.control.search import RandomPath, SpiralPath
from multipih.exceptions import ConfigError
from multipih.sim.types import Observation, PoseIncrement

METHODS = ("straight_down", "random", "spiral")
#: the random search draws from ``default_rng([seed, this])``, a stream apart from
#: ``default_rng(seed)`` (the experiments draw the truth and the sensor noise from that)
_RANDOM_SEARCH_STREAM = 40_017


def seed004_admittance(dt_s: float = 0.002) -> AdmittanceConfig:
    """Seed 004's admittance settings (its Section 3.2): K = diag(1000, 1000, 1000, 20, 20, 20),
    M = diag(3, 3, 3, 0.04, 0.04, 0.04), ζ = 2.8 on every axis, velocities limited to 0.1 m/s
    and 1 rad/s, the wrench error limited to 5 N and 1 N·m."""
    return AdmittanceConfig(
        mass=(3.0, 3.0, 3.0, 0.04, 0.04, 0.04),
        stiffness=(1000.0, 1000.0, 1000.0, 20.0, 20.0, 20.0),
        damping=None,
        damping_ratio=2.8,
        wrench_des=0.0,
        max_vel=(0.1, 0.1, 0.1, 1.0, 1.0, 1.0),
        max_wrench_error=(5.0, 5.0, 5.0, 1.0, 1.0, 1.0),
        dt_s=dt_s,
    )


class BaselineStatus(enum.Enum):
    APPROACH = "approach"  # moving down towards the hole plate (searches: until contact)
    SEARCH = "search"  # pressing, moving in the plane
    CAUGHT = "caught"  # the motion in the plane was stopped: compliant, waiting for a drop
    INSERTING = "inserting"  # dropped: pressing, compliant in the plane
    INSERTED = "inserted"  # the controller's completion claim
    CONTACT_LIMIT = "contact_limit"  # straight down met more than its contact limit
    FORCE_LIMIT = "force_limit"  # the safety stop on the filtered wrench tripped
    EXHAUSTED = "exhausted"  # the spiral swept the whole range without a drop
    TIMEOUT = "timeout"  # the time budget ran out

    @property
    def ended(self) -> bool:
        return self not in _RUNNING


_RUNNING = (
    BaselineStatus.APPROACH,
    BaselineStatus.SEARCH,
    BaselineStatus.CAUGHT,
    BaselineStatus.INSERTING,
)


@dataclass(frozen=True)
class BaselineConfig:
    """Parameters of seed 004's conventional baselines.

    Attributes:
        method: ``"straight_down"``, ``"random"`` or ``"spiral"``.
        admittance: the motion law (default :func:`seed004_admittance`); its ``dt_s`` is the
            control period.
        filter_cutoff_hz: the F/T reading's first-order low-pass cut-off [Hz].
        contact_limit_n: straight down stops when the filtered |f| exceeds this [N].
        press_n: the searches' constant press along the hole axis [N].
        force_limit_n, torque_limit_nm: the filtered |f| and |m| that stop every method
            (a safety stop) [N, N·m]. Seed 004's "constraints: 5 N for forces and 1 Nm for
            torques" are read as limits on the F/T data the admittance acts on (its
            ``max_wrench_error``, :func:`seed004_admittance`): as a stop, 5 N tripped on every
            first contact — M = 3 kg behind a 25 Hz filter meets a stiff plate with 10–13 N
            (filtered 6 N) even at 2 mm/s.
        descent_speed_m_s: straight down's speed of the rest pose [m/s].
        press_damping_ns_m, press_max_speed_m_s: the searches' press along the hole axis, from
            the start: force tracking (K = 0) with this damping and speed limit [N·s/m, m/s]
            (stage 1's press, :class:`multipih.control.search.SearchConfig`). Seed 004's
            z axis (D = 2ζ√(MK) = 307 N·s/m) pressing on the simulated plate bounced between
            0 and 12 N at 40 Hz (THT4, both drives): its loop is too lightly damped against a
            stiff contact. In free space the press approaches at press / D = 1.3 mm/s.
        search_speed_m_s: the searches' speed along their path [m/s].
        pitch_fraction: the spiral's pitch as a fraction of twice the radial clearance (≤ 1:
            every point of the swept disc within the clearance of the path).
        search_half_range_m: the random waypoints' square and the spiral's extent, ± about the
            start [m] (the cell's position tolerance; see :class:`BaselinePrior`).
        contact_n: the filtered press that counts as contact (the search starts) [N].
        settle_s: time after contact before the search moves (the press settles) [s].
        drop_m: a fall of the measured height below the search's start height by more than
            this is a drop [m].
        catch_margin_n: the lateral force (filtered) above the sliding friction μ·press that
            counts as a catch: the path stops, the plane turns compliant [N].
        catch_wait_s: a catch without a drop within this resumes the search [s].
        seated_tol_m: the completion claim: O_p̄ at most this above its seated height [m].
        budget_s: the time budget from reset [s].
        seed: the random search's seed (its waypoints come from ``default_rng([seed, 40017])``,
            independent of anything drawn from ``default_rng(seed)``).
    """

    method: str = "spiral"
    admittance: AdmittanceConfig = field(default_factory=seed004_admittance)
    filter_cutoff_hz: float = 25.0
    contact_limit_n: float = 2.0
    press_n: float = 2.0
    force_limit_n: float = 15.0
    torque_limit_nm: float = 3.0
    descent_speed_m_s: float = 0.005
    press_damping_ns_m: float = 1500.0
    press_max_speed_m_s: float = 0.002
    search_speed_m_s: float = 0.005
    pitch_fraction: float = 0.6
    search_half_range_m: float = 0.002
    contact_n: float = 1.0
    settle_s: float = 0.2
    drop_m: float = 3e-4
    catch_margin_n: float = 1.0
    catch_wait_s: float = 0.3
    seated_tol_m: float = 2e-4
    budget_s: float = 10.0
    seed: int = 0

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ConfigError(f"method: expected one of {list(METHODS)}, got {self.method!r}")
        if not isinstance(self.admittance, AdmittanceConfig):
            raise ConfigError(
                f"admittance: expected AdmittanceConfig, got {type(self.admittance).__name__}"
            )
        self.admittance.check_stable()
        if float(np.asarray(self.admittance.stiffness)[2]) <= 0.0:
            raise ConfigError(
                "admittance: expected stiffness > 0 along z (straight down moves its rest), "
                f"got {np.asarray(self.admittance.stiffness).tolist()}"
            )
        dt = self.admittance.dt_s
        check_range("filter_cutoff_hz", self.filter_cutoff_hz, 0.0, 0.5 / dt, lo_open=True)
        for name in ("contact_limit_n", "press_n", "force_limit_n", "torque_limit_nm"):
            check_positive(name, getattr(self, name))
        if self.press_n >= self.force_limit_n:
            raise ConfigError(
                f"press_n: expected a value < force_limit_n = {self.force_limit_n}, "
                f"got {self.press_n!r}"
            )
        check_range("descent_speed_m_s", self.descent_speed_m_s, 0.0, 0.1, lo_open=True)
        check_positive("press_damping_ns_m", self.press_damping_ns_m)
        check_range("press_max_speed_m_s", self.press_max_speed_m_s, 0.0, 0.1, lo_open=True)
        check_range("search_speed_m_s", self.search_speed_m_s, 0.0, 0.1, lo_open=True)
        check_range("pitch_fraction", self.pitch_fraction, 0.05, 1.0)
        check_range("search_half_range_m", self.search_half_range_m, 0.0, 0.05, lo_open=True)
        check_range("contact_n", self.contact_n, 0.0, self.press_n, lo_open=True)
        check_nonneg("settle_s", self.settle_s)
        check_positive("drop_m", self.drop_m)
        check_positive("catch_margin_n", self.catch_margin_n)
        check_positive("catch_wait_s", self.catch_wait_s)
        check_positive("seated_tol_m", self.seated_tol_m)
        check_positive("budget_s", self.budget_s)
        check_seed("seed", self.seed)

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["admittance"] = {
            k: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else v)
            for k, v in d["admittance"].items()
        }
        return d


@dataclass(frozen=True)
class BaselinePrior:
    """What a baseline knows of the cell: CAD and tolerances, never the drawn truth.

    Attributes:
        T_world_h: the nominal hole frame (CAD; Z_h the hole axis, the top face at z = 0).
        radial_clearance_m: the nominal R − r [m].
        friction: the nominal (spec) friction coefficient, for the catch test.
    """

    T_world_h: np.ndarray
    radial_clearance_m: float
    friction: float = 0.4

    def __post_init__(self) -> None:
        T = np.array(self.T_world_h, dtype=float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ConfigError(f"T_world_h: expected a finite 4x4 pose, got shape {T.shape}")
        T.setflags(write=False)
        object.__setattr__(self, "T_world_h", T)
        check_range("radial_clearance_m", self.radial_clearance_m, 0.0, 0.01, lo_open=True)
        check_range("friction", self.friction, 0.0, 2.0)


class BaselineController(Controller):
    """One of seed 004's conventional baselines (``config.method``); see the module docstring.

    After each :meth:`step`, :attr:`status` says where it is; :attr:`failure` is the reason
    it ended without its completion claim ("" while running or after the claim).
    """

    def __init__(self, config: BaselineConfig, prior: BaselinePrior) -> None:
        if not isinstance(config, BaselineConfig):
            raise ConfigError(f"config: expected BaselineConfig, got {type(config).__name__}")
        if not isinstance(prior, BaselinePrior):
            raise ConfigError(f"prior: expected BaselinePrior, got {type(prior).__name__}")
        self.config = config
        self.prior = prior
        self.dt_s = config.admittance.dt_s
        self._alpha = 1.0 - math.exp(-2.0 * math.pi * config.filter_cutoff_hz * self.dt_s)
        self.pitch_m = config.pitch_fraction * 2.0 * prior.radial_clearance_m
        self.adm = AdmittanceController(config.admittance)
        self.press = AdmittanceController(
            force_tracking_config(
                (0.0, 0.0, config.press_n, 0.0, 0.0, 0.0),
                damping_lin=config.press_damping_ns_m,
                max_vel_lin=config.press_max_speed_m_s,
                dt_s=self.dt_s,
            )
        )
        self._T_h_world = np.linalg.inv(prior.T_world_h)
        self.status = BaselineStatus.APPROACH
        self.failure = ""

    # -- state --------------------------------------------------------------------------------

    def reset(self, obs: Observation) -> None:
        c = self.config
        self.adm.reset(obs)
        self.press.reset(obs)
        self.status = BaselineStatus.APPROACH
        self.failure = ""
        self.t0_s = float(obs.t_s)
        self._t = self.t0_s
        self.t_contact_s: float | None = None
        self.t_drop_s: float | None = None
        self.t_end_s: float | None = None
        self.max_force_n = 0.0
        self.max_torque_nm = 0.0
        self._w = np.asarray(obs.wrench_pbar, dtype=float).copy()
        self._h0: float | None = None
        self._xy_rest = np.zeros(2)
        self._path_xy = np.zeros(2)
        self._path_origin = np.zeros(2)
        self._t_caught = 0.0
        self.catches_missed = 0
        self._path: SpiralPath | RandomPath | None = None
        if c.method == "spiral":
            self._path = SpiralPath(self.pitch_m)
        elif c.method == "random":
            # a stream of its own: a truth drawn with default_rng(seed) and the waypoints must not
            # share one (they did: the first waypoint was the drawn hole offset)
            rng = np.random.default_rng([c.seed, _RANDOM_SEARCH_STREAM])
            self._path = RandomPath(c.search_half_range_m, rng)

    @property
    def done(self) -> bool:
        return self.status.ended

    @property
    def claimed_inserted(self) -> bool:
        return self.status is BaselineStatus.INSERTED

    @property
    def search_time_s(self) -> float:
        """Time from the first contact to the drop (or to now/the end) [s]; 0 before contact."""
        if self.t_contact_s is None:
            return 0.0
        end = self.t_drop_s if self.t_drop_s is not None else self.t_end_s
        return (end if end is not None else self._t) - self.t_contact_s

    def height_m(self, obs: Observation) -> float:
        """O_p̄'s height above the nominal top face along the nominal hole axis [m] (from the
        robot's own pose; 0 when the peg plate is seated)."""
        p = self._T_h_world[:3, :3] @ obs.T_world_pbar[:3, 3] + self._T_h_world[:3, 3]
        return float(p[2])

    def _end(self, status: BaselineStatus, why: str) -> PoseIncrement:
        self.status = status
        self.t_end_s = self._t
        self.failure = "" if status is BaselineStatus.INSERTED else why
        return PoseIncrement.zero()

    # -- the control period -------------------------------------------------------------------

    def step(self, obs: Observation) -> PoseIncrement:
        c = self.config
        self._t = float(obs.t_s)
        if self.status.ended:
            return PoseIncrement.zero()
        self._w += self._alpha * (np.asarray(obs.wrench_pbar, dtype=float) - self._w)
        w = self._w
        f_n = float(np.linalg.norm(w[:3]))
        m_nm = float(np.linalg.norm(w[3:]))
        self.max_force_n = max(self.max_force_n, f_n)
        self.max_torque_nm = max(self.max_torque_nm, m_nm)
        t = self._t - self.t0_s
        if f_n > c.force_limit_n or m_nm > c.torque_limit_nm:
            return self._end(
                BaselineStatus.FORCE_LIMIT,
                f"wrench limit: |f| = {f_n:.2f} N (limit {c.force_limit_n} N), "
                f"|m| = {m_nm:.3f} N·m (limit {c.torque_limit_nm} N·m)",
            )
        height = self.height_m(obs)
        f_up = float(w[2])  # the environment's push along Z_p̄ (the hole axis, aligned part)
        if height <= c.seated_tol_m and f_up >= 0.5 * c.press_n:
            return self._end(BaselineStatus.INSERTED, "")
        if t > c.budget_s:
            return self._end(BaselineStatus.TIMEOUT, f"time budget {c.budget_s} s")
        x_rest = np.zeros(6)
        on_path = False
        if c.method == "straight_down":
            if f_n > c.contact_limit_n:
                return self._end(
                    BaselineStatus.CONTACT_LIMIT,
                    f"contact limit: |f| = {f_n:.2f} N > {c.contact_limit_n} N",
                )
            x_rest[2] = -c.descent_speed_m_s * t
        else:
            if self.status is BaselineStatus.APPROACH and f_up > c.contact_n:
                self.status = BaselineStatus.SEARCH
                self.t_contact_s = self._t
            settled = self.t_contact_s is not None and self._t - self.t_contact_s >= c.settle_s
            if settled and self._h0 is None:
                self._h0 = height
            dropped = self._h0 is not None and self._h0 - height > c.drop_m
            f_lat = float(np.linalg.norm(w[:2]))
            if self.status in (BaselineStatus.SEARCH, BaselineStatus.CAUGHT) and dropped:
                # compliant in the plane from here (seed 004's admittance about the drop
                # point): the hole walls guide the pegs in
                self.status = BaselineStatus.INSERTING
                self.t_drop_s = self._t
                self._xy_rest = self.adm.x[:2].copy()
                self.adm.v[:2] = 0.0
            elif self.status is BaselineStatus.CAUGHT:
                if self._t - self._t_caught > c.catch_wait_s:  # no drop: search on from here
                    self.status = BaselineStatus.SEARCH
                    self.catches_missed += 1
                    self._path_origin = self.adm.x[:2] - self._path_xy
            elif self.status is BaselineStatus.SEARCH and settled:
                if f_lat > self.prior.friction * c.press_n + c.catch_margin_n:
                    # something stops the motion in the plane (a peg dipping into a hole meets
                    # its wall): stop, compliant, and see whether it drops
                    self.status = BaselineStatus.CAUGHT
                    self._t_caught = self._t
                    self._xy_rest = self.adm.x[:2].copy()
                    self.adm.v[:2] = 0.0
                elif self._path is not None:
                    on_path = True
                    self._path_xy = self._path.advance(c.search_speed_m_s * self.dt_s)
                    self._xy_rest = self._path_origin + self._path_xy
                    if (
                        isinstance(self._path, SpiralPath)
                        and self._path.radius_m > math.sqrt(2.0) * c.search_half_range_m
                    ):
                        return self._end(
                            BaselineStatus.EXHAUSTED,
                            f"spiral swept ±{c.search_half_range_m * 1e3:.2f} mm without a drop",
                        )
            x_rest[2] = self.adm.x[2]  # z is the press's (below)
            x_rest[:2] = self._xy_rest
        self.adm.set_rest(x_rest)
        x_old = self.adm.x.copy()
        v = self.adm.velocity(w)
        if c.method != "straight_down":
            # along the axis the press, in the plane the path (position control) while searching;
            # the virtual state follows what is commanded, so a switch is bumpless
            v[2] = self.press.velocity(w)[2]
            if on_path:
                v[:2] = (self._xy_rest - x_old[:2]) / self.dt_s
            self.adm.x[:3] = x_old[:3] + v[:3] * self.dt_s
            self.adm.v[:3] = v[:3]
        return PoseIncrement(v * self.dt_s)
