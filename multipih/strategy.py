"""The three-stage strategy as one controller: stage 1 → stage 2 → stage 3.

1. **Contact adjustment** (:class:`~multipih.control.ContactAdjustmentController`): approach,
   search the top face for the holes from the belief's prior (:mod:`multipih.control.search`),
   adjust to the symmetric constrained state, declare it from measurements.
2. **Estimation and compensation** (the protocol measured in docs/estimation.md): press 10 N
   straight down in {p̄}, then *rock* — turn slowly about Y_p̄ (0.1 rad/s) so the two contacts
   slide at their friction limit — and estimate the plate tilt from the window's wrench rotated
   into hole-aligned axes by the robot's own rotation β (:func:`~multipih.estimation.estimate_tilt`
   with the calibrated μ*); θ̂ = plate tilt − β. Then lift straight up far enough for the tips to
   clear the plate while turning, turn back by β and −θ̂ about O_p̄, shift by the statics' offset
   of O_p from the hole axis — one jerk-limited ruckig move each — and come down to just above the
   holes.
3. **Insertion** (:class:`~multipih.control.InsertionController`, Algorithm 1).

Every switch happens on what the robot measures (the stage-1 declaration, time, the estimate,
the end of a planned move); per-stage timeouts and an estimate that failed end the episode with a
retract (a jerk-limited lift). The strategy never sees the simulator; the episode loop asks
:attr:`ThreeStageStrategy.finished` and records :attr:`events`.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Generator, Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from multipih._validate import check_nonneg, check_positive, check_range
from multipih.control.admittance import AdmittanceController, force_tracking_config
from multipih.control.base import Controller
from multipih.control.completion import CompletionConfig, CompletionDetector
from multipih.control.contact_adjustment import ContactAdjustmentConfig, ContactAdjustmentController
from multipih.control.insertion import InsertionConfig, InsertionController, Regressor
from multipih.control.search import SearchConfig, Stage1Prior
from multipih.estimation import (
    PegHoleGeometry,
    TiltEstimate,
    TiltGrid,
    estimate_tilt_steps,
    root_offset_m,
    tilt_grid,
    wrench_pbar_from_p,
)
from multipih.exceptions import ConfigError, EstimationError
from multipih.geometry import PegHoleSet
from multipih.geometry.derived import tip_entry_dip_m
from multipih.geometry.transforms import inv_T, make_T, rot_y_angle_rad, roty, rotz
from multipih.model.scene import SceneInfo
from multipih.monitoring.jam import JamConfig, JamDetector
from multipih.monitoring.labels import STATE_NAMES
from multipih.sim._floats import increment_T
from multipih.sim.motion import CartesianMove, MotionLimits
from multipih.sim.types import Command, Observation, PoseIncrement, PoseTarget

if TYPE_CHECKING:
    from multipih.monitoring.online import OnlineMonitor


class Stage(enum.Enum):
    STAGE1 = "stage1"
    STAGE2 = "stage2"
    STAGE3 = "stage3"
    RETRACT = "retract"
    DONE = "done"


#: the hole axes stages 2 and 3 can work in (StrategyConfig.hole_axes)
HOLE_AXES = ("measured", "nominal")


@dataclass(frozen=True)
class StrategyConfig:
    """Parameters of the whole strategy.

    Attributes:
        stage1: the contact adjustment.
        search: stage 1's top-face search (runs when the strategy has a
            :class:`~multipih.control.search.Stage1Prior`).
        mu: the calibrated friction coefficient μ* (from the calibration protocol).
        probe_press_n: the stage-2 press straight down in {p̄} [N].
        probe_settle_s: press this long after the declaration before the rock [s].
        probe_rock_rate_rad_s: the rock's rate about Y_p̄ (> 0: the tilt grows) [rad/s].
        probe_rock_s: the rock's duration [s]; the window is its last ``probe_window_s``.
        probe_window_s: the estimation window [s] (one sample per control period).
        probe_damping_ns_m: the press admittance's damping on translations [N·s/m].
        probe_approach_vel_m_s, probe_rock_vel_m_s: its speed limits while settling / rocking.
        probe_contact_vel_m_s: the press's speed limit once the plate is within
            ``probe_slow_zone_m`` of the height (along the nominal hole axis) at which stage 1
            declared the constrained state — the last stretch of the return from the tare
            lift, and the whole press without one. The constrained state can hold a hull
            peg's tilted tip across its hole's mouth (the tip's chord spans the mouth's:
            three rim points); pressed on at ``probe_approach_vel_m_s`` the tip wedges
            within a few µm (6 → 55–73 N in 6 ms, faster than the press can turn round:
            docs/strategy.md) [m/s].
        probe_slow_zone_m: how far above the declared height the slow stretch starts [m].
        tare_lift_m: before the press, lift this far off the contact to zero the sensor in free
            space (its bias drifts through stage 1); 0 skips it [m].
        tare_wait_s: hold still this long in free space before zeroing [s].
        tare_before_stage3: zero the sensor again after the compensating moves, in free
            space above the holes, before stage 3.
        spread_estimate: stage 2's estimate-and-plan over seven control steps — the tilt
            estimate's five chunks (:func:`~multipih.estimation.estimate_tilt_steps`: the
            coarse grid, two refinements, θ̂ and its σ, the contact-cone check); its event
            and the compensation's poses; the first move — the robot holding still for six of
            them (12 ms at 500 Hz), instead of in the one step that ends the rock
            (~1.4 ms here, over a 2 ms period's 1 ms budget: docs/performance.md); off by
            default (the results so far were made without it).
        wedge: use the 3-D edge-friction statics (see docs/statics.md).
        fit_moment_bias: fit a constant moment bias with θ (needs a varying press).
        theta_bounds_deg: θ search interval [deg].
        lift_clearance_m: how far the tips clear the plate during the compensating turn [m].
        return_gap_m: tips above the hole plate when stage 3 starts [m], plus room for a
            residual tilt of ``return_tilt_margin_deg`` across the layout (the estimate's error
            tilts the innermost peg lower than the hull pair).
        entry_tilt_deg: the compensation leaves this much of the tilt, in its own sense: the
            plate turns by −(θ̂ − entry_tilt), not −θ̂. An upright plate whose position is off
            by more than the clearance lands flat on the hole plate's top face, where no force
            says which way the holes are; a slightly tilted one drops its lowest tip edges into
            the hole mouths and stage 3 rights it (the paper's stage 3 starts from a residual
            tilt) [deg].
        entry_offset_m: where the tips are put along X_h, relative to their position in the
            constrained state at ``entry_tilt_deg`` (negative: inward). The tilted tip's lowest
            edge is its outward one; the constrained state is the outward limit at which that
            edge still drops into the hole, so inward is the forgiving side: the lowest edge
            drops in, the high inward edge may rest on the inward rim, and stage 3's outward
            entry press (``InsertionConfig.press_out_n``) slides the plate off it into the
            two-point contact. The default covers the compensation's lateral error (~0.1–0.3
            mm from a 0.5° error of θ̂) [m].
        hole_axes: which hole axes stages 2 and 3 work in. ``"measured"`` (default): the CAD
            hole frame turned about its Z by the yaw the robot reads off its own flange in the
            constrained state (stage 1 turns the plate until both hull pegs sit on their
            outward rims, so the plate's Y axis lies along the real holes' row; the flange's Y
            is the plate's up to the grasp's out-of-plane error). ``"nominal"``: the CAD frame
            as it is (a hole plate yawed by ψ then gets a compensation turn about the wrong
            axis and a stage-3 frame off by ψ).
        motion: limits of the free-space moves.
        stage3: Algorithm 1's configuration.
        completion: stage 3's own completion rule (:mod:`multipih.control.completion`): when it
            holds, the strategy declares the insertion complete (:attr:`inserted`) and stops.
            ``None``: the strategy never declares it (something else must end the episode, e.g.
            a simulator that stops on its truth).
        timeout_stage1_s, timeout_stage2_s, timeout_stage3_s: per-stage time limits [s].
        stage1_search_extends_timeout: stage 1's limit is ``timeout_stage1_s`` plus the top-face
            search's own budget (derived from the belief: a wider belief plans a longer search,
            ~22 s for ±2 mm, ~90 s for Q3's ±5 mm ±7°); ``False``: ``timeout_stage1_s`` alone
            (a fixed limit then cuts a planned search short).
        retract_m: lift on an abort [m].
        stage2_retries: how many times a refused or flagged stage-2 estimate sends the plate back
            to stage 1 (lifted ``retry_lift_m`` off the contact, a fresh adjustment, a fresh
            estimate) before the strategy aborts. A flagged estimate usually means the
            constrained state was not the symmetric one.
        retry_lift_m: that lift [m].
        dt_s: control period [s].
    """

    stage1: ContactAdjustmentConfig = field(default_factory=ContactAdjustmentConfig)
    search: SearchConfig = field(default_factory=SearchConfig)
    mu: float = 0.39
    probe_press_n: float = 10.0
    probe_settle_s: float = 0.6
    probe_rock_rate_rad_s: float = 0.1
    probe_rock_s: float = 0.5
    probe_window_s: float = 0.3
    probe_damping_ns_m: float = 1500.0
    probe_approach_vel_m_s: float = 0.002
    probe_rock_vel_m_s: float = 0.006
    probe_contact_vel_m_s: float = 0.0003
    probe_slow_zone_m: float = 0.0002
    tare_lift_m: float = 0.0015
    tare_wait_s: float = 0.3
    tare_before_stage3: bool = True
    spread_estimate: bool = False
    wedge: bool = True
    fit_moment_bias: bool = False
    theta_bounds_deg: tuple[float, float] = (5.0, 70.0)
    lift_clearance_m: float = 0.004
    return_gap_m: float = 0.0005
    return_tilt_margin_deg: float = 2.5
    entry_tilt_deg: float = 3.0
    entry_offset_m: float = -0.0003
    hole_axes: str = "measured"
    motion: MotionLimits = field(default_factory=lambda: MotionLimits(v_lin=0.03, v_rot=0.4))
    stage3: InsertionConfig = field(default_factory=lambda: InsertionConfig(press_out_n=2.0))
    completion: CompletionConfig | None = field(default_factory=CompletionConfig)
    jam: JamConfig | None = None
    timeout_stage1_s: float = 45.0
    stage1_search_extends_timeout: bool = True
    timeout_stage2_s: float = 20.0
    timeout_stage3_s: float = 60.0
    retract_m: float = 0.02
    stage2_retries: int = 1
    retry_lift_m: float = 0.002
    dt_s: float = 0.002

    def __post_init__(self) -> None:
        if not isinstance(self.stage1, ContactAdjustmentConfig):
            raise ConfigError(
                f"stage1: expected ContactAdjustmentConfig, got {type(self.stage1).__name__}"
            )
        if not isinstance(self.search, SearchConfig):
            raise ConfigError(f"search: expected SearchConfig, got {type(self.search).__name__}")
        if self.completion is not None and not isinstance(self.completion, CompletionConfig):
            raise ConfigError(
                "completion: expected CompletionConfig or None, "
                f"got {type(self.completion).__name__}"
            )
        if not isinstance(self.stage3, InsertionConfig):
            raise ConfigError(f"stage3: expected InsertionConfig, got {type(self.stage3).__name__}")
        if self.jam is not None and not isinstance(self.jam, JamConfig):
            raise ConfigError(f"jam: expected JamConfig or None, got {type(self.jam).__name__}")
        check_range("mu", self.mu, 0.0, 2.0, lo_open=True, hi_open=True)
        for name in (
            "probe_press_n",
            "probe_rock_s",
            "probe_window_s",
            "probe_damping_ns_m",
            "probe_approach_vel_m_s",
            "probe_rock_vel_m_s",
            "probe_contact_vel_m_s",
        ):
            check_positive(name, getattr(self, name))
        check_nonneg("probe_slow_zone_m", self.probe_slow_zone_m)
        check_nonneg("probe_settle_s", self.probe_settle_s)
        check_range("tare_lift_m", self.tare_lift_m, 0.0, 0.01)
        check_nonneg("tare_wait_s", self.tare_wait_s)
        if (
            not isinstance(self.stage2_retries, int)
            or isinstance(self.stage2_retries, bool)
            or not 0 <= self.stage2_retries <= 5
        ):
            raise ConfigError(
                f"stage2_retries: expected an int in [0, 5], got {self.stage2_retries!r}"
            )
        if not isinstance(self.stage1_search_extends_timeout, bool):
            raise ConfigError(
                "stage1_search_extends_timeout: expected a bool, "
                f"got {self.stage1_search_extends_timeout!r}"
            )
        if not isinstance(self.tare_before_stage3, bool):
            raise ConfigError(
                f"tare_before_stage3: expected a bool, got {self.tare_before_stage3!r}"
            )
        check_range("probe_rock_rate_rad_s", self.probe_rock_rate_rad_s, -0.5, 0.5)
        if self.probe_window_s > self.probe_rock_s:
            raise ConfigError(
                f"probe_window_s: expected a value <= probe_rock_s ({self.probe_rock_s}), "
                f"got {self.probe_window_s!r}"
            )
        lo, hi = (float(v) for v in self.theta_bounds_deg)
        if not 0.0 < lo < hi < 85.0:
            raise ConfigError(
                f"theta_bounds_deg: expected 0 < lo < hi < 85, got {self.theta_bounds_deg!r}"
            )
        check_nonneg("lift_clearance_m", self.lift_clearance_m)
        check_nonneg("return_gap_m", self.return_gap_m)
        check_range("return_tilt_margin_deg", self.return_tilt_margin_deg, 0.0, 10.0)
        check_range("entry_tilt_deg", self.entry_tilt_deg, 0.0, 10.0)
        check_range("entry_offset_m", self.entry_offset_m, -0.005, 0.005)
        if self.hole_axes not in HOLE_AXES:
            raise ConfigError(f"hole_axes: expected one of {HOLE_AXES}, got {self.hole_axes!r}")
        for name in (
            "timeout_stage1_s",
            "timeout_stage2_s",
            "timeout_stage3_s",
            "retract_m",
            "retry_lift_m",
            "dt_s",
        ):
            check_positive(name, getattr(self, name))


def check_fits_part(
    config: StrategyConfig, peg_set: PegHoleSet, contact_within_m: float | None = None
) -> None:
    """Refuse a part whose size the strategy's fixed lengths do not fit (docs/constants.md).

    The fixed lengths were tuned on Q1–Q3; those that are not derived from the spec are checked
    against it here (every packaged set passes; a test keeps it so).

    Raises:
        ConfigError: naming the constant, what the part needs and what it is.
    """
    R = peg_set.hole_radius_m
    if abs(config.entry_offset_m) > 0.5 * R:
        raise ConfigError(
            f"entry_offset_m: expected |value| <= half the hole radius ({0.5 * R * 1e3:.3f} mm "
            f"for set {peg_set.name!r}: the tilted tip's low edge must still drop into its "
            f"hole), got {config.entry_offset_m * 1e3:.3f} mm"
        )
    l = peg_set.peg_length_m
    if contact_within_m is not None and contact_within_m > 0.5 * l:
        raise ConfigError(
            f"stage3.contact_within_m: expected the stage-3 contact window (return gap + the "
            f"layout's tilt allowance + the tip's dip + 1 mm) <= half the peg length "
            f"({0.5 * l * 1e3:.2f} mm for set {peg_set.name!r}), got "
            f"{contact_within_m * 1e3:.2f} mm: a wide layout with short pegs; lower "
            "return_tilt_margin_deg"
        )
    slide = config.stage3.slide_after_m
    if slide >= l:
        raise ConfigError(
            f"stage3.slide_after_m: expected a value < the peg length ({l * 1e3:.2f} mm for set "
            f"{peg_set.name!r}), got {slide * 1e3:.2f} mm"
        )
    drop = 2.0 * peg_set.peg_radius_m * math.sin(math.radians(config.entry_tilt_deg))
    if drop > config.lift_clearance_m:
        raise ConfigError(
            f"lift_clearance_m: expected >= the entry tilt's drop across a peg, d·sin(entry "
            f"tilt) = {drop * 1e3:.2f} mm for set {peg_set.name!r}, got "
            f"{config.lift_clearance_m * 1e3:.2f} mm"
        )


class JamGuard:
    """Stage 3's jam detection and its back-off: each period feeds the detector (and the
    monitor's state, when given) and, when it says jammed, backs the insertion controller off,
    at most ``detector.config.max_retries`` times until :meth:`reset`.

    Args:
        detector: the jam rule (:class:`~multipih.monitoring.jam.JamDetector`).
        monitor: the in-loop contact-state monitor, stepped here (only while not backing off);
            None: the rule without the monitor's state.
    """

    def __init__(self, detector: JamDetector, monitor: OnlineMonitor | None = None) -> None:
        self.detector = detector
        self.monitor = monitor
        self.backoffs = 0

    def reset(self) -> None:
        """A new episode: the window and the back-off count forgotten (not the monitor's: its
        owner resets it)."""
        self.detector.reset()
        self.backoffs = 0

    def watch(
        self, obs: Observation, f_axial_n: float, insertion: InsertionController
    ) -> dict[str, Any] | None:
        """One period before ``insertion.step``: the back-off's event fields when it backs
        off now, else None (also while a back-off is under way)."""
        if insertion.backing_off:
            return None
        jam = self.detector.config
        state = None
        if self.monitor is not None:
            state = STATE_NAMES[int(self.monitor.update(obs).state)]
        if not self.detector.update(obs, f_axial_n, state) or self.backoffs >= jam.max_retries:
            return None
        self.backoffs += 1
        event = {
            "height_m": self.detector.height_m,
            "state": state,
            "n": self.backoffs,
            "lift_m": jam.backoff_m,
        }
        insertion.back_off(jam.backoff_m)
        self.detector.reset()
        return event


class ThreeStageStrategy(Controller):
    """Runs the three stages on measurements only.

    Args:
        config: the strategy's parameters.
        peg_set: the nominal (CAD) spec.
        info: what the cell knows of the scene (nominal hole frame, tool transform, pair).
        regressor: the stage-3 GMR (anything with ``predict``; see InsertionController).
        S: the compliant component indices for Algorithm 1.
        prior: what the cell's belief says about where the tips land
            (:meth:`multipih.scenario.CellBelief.stage1_prior`); stage 1 searches the top face
            with it. ``None``: no search.
        monitor: the in-loop contact-state monitor whose state jam detection also asks
            (``config.jam``; stepped in stage 3 only, by the strategy); ``None``: jam
            detection from the measurements alone.
    """

    def __init__(
        self,
        config: StrategyConfig,
        peg_set: PegHoleSet,
        info: SceneInfo,
        regressor: Regressor | None = None,
        S: Sequence[int] | np.ndarray | None = None,
        prior: Stage1Prior | None = None,
        monitor: OnlineMonitor | None = None,
    ) -> None:
        self.config = config
        self.prior = prior
        self.monitor = monitor
        self.peg_set = peg_set
        self.info = info
        self.geometry = PegHoleGeometry.from_diameters(
            peg_set.peg_diameter_mm / 1000.0,
            peg_set.hole_diameter_mm / 1000.0,
            peg_set.peg_length_m,
        )
        from multipih.geometry import equivalent_plane

        ep = equivalent_plane(peg_set)
        # how far the layout reaches inward of the hull edge: a residual tilt lowers the
        # innermost peg by this times sin(tilt) below the hull pair
        self._inner_extent_m = float(-ep.layout_p_m(peg_set)[:, 0].min()) + peg_set.peg_radius_m
        self._regressor = regressor
        self._S = S
        self._grid: TiltGrid | None = None
        self.reset()

    # -- state -----------------------------------------------------------------------------

    def reset(self, obs: Observation | None = None) -> None:
        c = self.config
        # the tilt estimator's grids (a few ms, once): here, not in the control step that
        # estimates
        self._tilt_grid()
        self.stage = Stage.STAGE1
        self.substate = "approach"
        self.events: list[dict[str, Any]] = []
        self.estimate: TiltEstimate | None = None
        self.theta_hat_rad: float | None = None
        self.failure: str | None = None
        s3 = c.stage3
        if s3.contact_within_m is None:
            # stage 3 starts with the lowest tip return_gap_m above the plate, up to the gap's
            # tilt allowance (twice: the margin is on either side) lower or higher, plus how far
            # a tip tilted by the entry tilt and the margin dips into its hole's mouth before it
            # touches, + 1 mm: a first contact deeper than that came in the holes (loose pegs
            # fall in untouched)
            margin = math.radians(c.return_tilt_margin_deg)
            dip = tip_entry_dip_m(self.peg_set, math.radians(c.entry_tilt_deg) + margin)
            within = c.return_gap_m + 2.0 * self._inner_extent_m * math.sin(margin) + dip + 1e-3
            s3 = replace(s3, contact_within_m=within)
        check_fits_part(c, self.peg_set, s3.contact_within_m)
        self._stage3 = InsertionController(s3, self._regressor, self._S)
        self._completion = (
            CompletionDetector(c.completion, self.info.T_world_h, c.dt_s)
            if c.completion is not None
            else None
        )
        self._jam = (
            JamGuard(
                JamDetector(c.jam, self.info.T_world_h, c.dt_s, self.peg_set.peg_length_m),
                self.monitor,
            )
            if c.jam is not None
            else None
        )
        if self.monitor is not None:
            self.monitor.reset()
        self.inserted = False
        self._t_stage = 0.0 if obs is None else obs.t_s
        self._search_before_s = 0.0
        self._fresh_stages_1_2()
        self._t_settle = 0.0
        self._set_hole_frame(self.info.T_world_h)
        self.hole_yaw_hat_rad = 0.0
        self._moves: Iterator[PoseTarget] | None = None
        self._stage3_started = False
        self._R_pbar_phat = np.eye(3)
        self._t_moves_done: float | None = None
        self._retries_left = c.stage2_retries
        self._started = False
        if obs is not None:
            self._start(obs)

    def _fresh_stages_1_2(self) -> None:
        """A new stage-1 controller and an empty stage-2 window (at reset and on a retry)."""
        self._stage1 = ContactAdjustmentController(
            self.config.stage1, self.info.T_world_h, prior=self.prior, search=self.config.search
        )
        self._window: list[np.ndarray] = []
        self._betas: list[float] = []
        self._press: AdmittanceController | None = None
        self._press_slow = False  # the press at probe_contact_vel_m_s (its last stretch)
        self._h_declared_m = 0.0  # O_p̄ along the nominal hole axis at the declaration [m]
        self._lift_done: float | None = None
        # the estimate-and-plan under way (its chunks, :meth:`_estimate_chunk`)
        self._pending: Generator[None, Observation, Command] | None = None

    def _lift(self, height_m: float) -> None:
        """Plan a ruckig move of the commanded pose up the nominal hole axis by ``height_m``."""
        T0 = self._T_cmd.copy()
        T1 = T0.copy()
        T1[:3, 3] = T1[:3, 3] + self.info.T_world_h[:3, 2] * height_m
        self._moves = CartesianMove(T0, T1, self.config.motion).targets(self.config.dt_s)

    def _start(self, obs: Observation) -> None:
        self._T_cmd = obs.T_world_pbar.copy()
        self._started = True
        self._t_stage = obs.t_s
        self._event(obs.t_s, "stage", name=Stage.STAGE1.value, substate="approach")

    @property
    def finished(self) -> bool:
        """The strategy has nothing more to do: it declared the insertion complete
        (:attr:`inserted`) or retracted after an abort."""
        return self.stage is Stage.DONE

    @property
    def stage1_timeout_s(self) -> float:
        """Stage 1's time limit: ``timeout_stage1_s`` plus the search's budget (by default)."""
        c = self.config
        extra = self._stage1.search_budget_s if c.stage1_search_extends_timeout else 0.0
        return c.timeout_stage1_s + extra

    @property
    def search_time_s(self) -> float:
        """Time stage 1 spent searching the top face, over every entry of stage 1 [s]."""
        return self._search_before_s + self._stage1.search_time_s

    @property
    def stage3_log(self) -> Any:
        return self._stage3.log if self._stage3_started else None

    @property
    def last_s_p(self) -> tuple[float, int]:
        """(s_p, branch) of the last stage-3 step, (nan, -1) otherwise."""
        ctl = self._stage3
        if not self._stage3_started or self.stage is not Stage.STAGE3 or ctl._n == 0:
            return math.nan, -1
        # the controller's preallocated log (its public ``log`` copies: too slow per step)
        k = min(ctl._n, len(ctl._log_sp)) - 1
        return float(ctl._log_sp[k]), int(ctl._log_branch[k])

    def _event(self, t_s: float, kind: str, **values: Any) -> None:
        self.events.append({"t_s": float(t_s), "kind": kind, **values})

    def _enter(self, stage: Stage, t_s: float, substate: str) -> None:
        self._event(t_s, "stage", name=stage.value, substate=substate)
        self.stage = stage
        self.substate = substate
        self._t_stage = t_s

    def _abort(self, obs: Observation, reason: str) -> Command:
        self.failure = reason
        self._event(obs.t_s, "abort", stage=self.stage.value, reason=reason)
        self.stage = Stage.RETRACT
        self.substate = "retract"
        self._lift(self.config.retract_m)
        return self._next_move(obs)

    def _retry_or_abort(self, obs: Observation, reason: str) -> Command:
        """Back to stage 1 from a lift off the contact, or abort when no retry is left."""
        if self._retries_left <= 0:
            return self._abort(obs, reason)
        self._retries_left -= 1
        self._event(obs.t_s, "retry", stage=self.stage.value, reason=reason)
        self._lift(self.config.retry_lift_m)
        self._search_before_s += self._stage1.search_time_s
        self._fresh_stages_1_2()
        self._enter(Stage.STAGE1, obs.t_s, "retry_lift")
        return self._next_move(obs)

    def _next_move(self, obs: Observation) -> Command:
        if self._moves is None:
            return PoseIncrement.zero()
        nxt = next(self._moves, None)
        if nxt is None:
            self._moves = None
            return PoseIncrement.zero()
        return nxt

    # -- the loop --------------------------------------------------------------------------

    def step(self, obs: Observation) -> Command:
        cmd = self._step(obs)
        # keep the robot's set point as the strategy commanded it (a retract starts from it)
        if isinstance(cmd, PoseTarget):
            self._T_cmd = np.array(cmd.T_world_pbar)
        else:
            # the simulator's own 4x4 of an increment (so3_exp's numbers, without its arrays)
            self._T_cmd = self._T_cmd @ increment_T(cmd.delta_pbar)
        return cmd

    def _step(self, obs: Observation) -> Command:
        c = self.config
        if not self._started:
            self._start(obs)
        t = obs.t_s
        if self.stage is Stage.STAGE1:
            if t - self._t_stage > self.stage1_timeout_s:
                return self._abort(
                    obs, f"stage 1: no constrained state within {self.stage1_timeout_s:.1f} s"
                )
            if self.substate == "retry_lift":
                if self._moves is not None:
                    return self._next_move(obs)
                self._stage1.reset(obs)
                self._t_stage = t
            cmd: Command = self._stage1.step(obs)
            self.substate = self._stage1.phase.value
            if self._stage1.failed:
                return self._abort(obs, f"stage 1: {self._stage1.failure}")
            if self._stage1.reached:
                self._event(t, "constrained_state", residuals=self._stage1.residuals.tolist())
                self._h_declared_m = self._height_m(obs)
                if c.hole_axes == "measured":
                    self._measure_hole_yaw(obs)
                self._enter(Stage.STAGE2, t, "lift" if c.tare_lift_m > 0 else "settle")
                self._t_settle = t
            return cmd
        if self.stage is Stage.STAGE2:
            return self._stage2(obs)
        if self.stage is Stage.STAGE3:
            if t - self._t_stage > c.timeout_stage3_s:
                return self._abort(obs, f"stage 3: not inserted within {c.timeout_stage3_s} s")
            if not self._stage3_started:
                # Algorithm 1 runs in the estimated peg frame {p̂}: after the compensation the
                # plate is believed upright, so {p̂} takes the nominal hole axes (the paper's {p}
                # there) with the origin O_p̄; {p̄} itself is turned by −θ̂ (and stage 1's
                # out-of-plane corrections) from them. The reading is rotated into {p̂}, the
                # commands back into {p̄}.
                R_world_pbar = obs.T_world_pbar[:3, :3]
                self._R_pbar_phat = R_world_pbar.T @ self._T_world_hhat[:3, :3]
                self._stage3.reset(self._in_phat(obs))
                self._stage3_started = True
                if (
                    self.monitor is not None
                    and self.monitor.needs_grasp_tilt
                    and self.theta_hat_rad is not None
                ):
                    self.monitor.set_grasp_tilt(self.theta_hat_rad)  # its believed frame
            obs_phat = self._in_phat(obs)
            if self._completion is not None and self._completion.update(
                obs, float(obs_phat.wrench_pbar[2])
            ):
                self._event(t, "inserted", height_m=self._completion.height_m)
                self.inserted = True
                self.stage = Stage.DONE
                self.substate = "inserted"
                return PoseIncrement.zero()
            if self._jam is not None:
                event = self._jam.watch(obs, float(obs_phat.wrench_pbar[2]), self._stage3)
                if event is not None:
                    self._event(t, "jam_backoff", **event)
            return self._from_phat(self._stage3.step(obs_phat))
        if self.stage is Stage.RETRACT:
            cmd = self._next_move(obs)
            if self._moves is None:
                self.stage = Stage.DONE
                self.substate = "done"
            return cmd
        return PoseIncrement.zero()

    @property
    def jam_backoffs(self) -> int:
        """Stage 3's jam back-offs this episode (0 without ``config.jam``)."""
        return 0 if self._jam is None else self._jam.backoffs

    def _in_phat(self, obs: Observation) -> Observation:
        """The observation with the reading in {p̂} (same origin O_p̄, axes turned by θ̂)."""
        R = self._R_pbar_phat
        w = obs.wrench_pbar
        w_phat = np.concatenate([R.T @ w[:3], R.T @ w[3:]])
        T = obs.T_world_pbar.copy()
        T[:3, :3] = T[:3, :3] @ R
        return replace(obs, wrench_pbar=w_phat, T_world_pbar=T)

    def _from_phat(self, cmd: Command) -> Command:
        """A {p̂} increment as the {p̄} increment it is (T R (exp(δr), δp) Rᵀ)."""
        if not isinstance(cmd, PoseIncrement):
            return cmd
        R = self._R_pbar_phat
        d = cmd.delta_pbar
        return PoseIncrement(np.concatenate([R @ d[:3], R @ d[3:]]), tare=cmd.tare)

    def _press_controller(self, v_lin: float) -> AdmittanceController:
        c = self.config
        return AdmittanceController(
            force_tracking_config(
                (0.0, 0.0, c.probe_press_n, 0.0, 0.0, 0.0),
                damping_lin=c.probe_damping_ns_m,
                max_vel_lin=v_lin,
                dt_s=c.dt_s,
            )
        )

    def _switch_press(self, obs: Observation, v_lin: float, now: AdmittanceController) -> None:
        """The press again with another speed limit, from ``now``'s velocity (bumpless)."""
        press = self._press_controller(v_lin)
        press.reset(obs)
        press.set_velocity(now.v)
        self._press = press

    def _set_hole_frame(self, T_world_hhat: np.ndarray) -> None:
        """The hole frame stages 2 and 3 work in (the CAD frame until a yaw is measured)."""
        self._T_world_hhat = T_world_hhat.copy()
        self._T_h_world = inv_T(self._T_world_hhat)

    def _measure_hole_yaw(self, obs: Observation) -> None:
        """Read the holes' yaw off the flange in the constrained state (see ``hole_axes``).

        In the constrained state both hull pegs sit on their outward rims, so the plate's Y
        axis runs along the real hull holes; the grasp tilts the plate about the flange's Y,
        so Y_p̄ is that axis up to the grasp's out-of-plane error. Its heading in the CAD hole
        plane is the yaw ψ̂; the frame keeps the CAD origin and Z.
        """
        T_h = self.info.T_world_h
        y_h = T_h[:3, :3].T @ obs.T_world_pbar[:3, 1]
        psi = math.atan2(-float(y_h[0]), float(y_h[1]))
        self.hole_yaw_hat_rad = psi
        self._set_hole_frame(T_h @ make_T(rotz(psi)))
        self._event(obs.t_s, "hole_yaw", yaw_rad=psi)

    def _height_m(self, obs: Observation) -> float:
        """O_p̄ along the nominal hole axis (the tare lift's axis) [m] (the robot's own pose)."""
        return float(self.info.T_world_h[:3, 2] @ obs.T_world_pbar[:3, 3])

    def _beta(self, obs: Observation) -> float:
        """The robot's own rotation of {p̄} about Y relative to the hole axes [rad]."""
        return rot_y_angle_rad((self._T_h_world @ obs.T_world_pbar)[:3, :3])

    def _stage2(self, obs: Observation) -> Command:
        c = self.config
        t = obs.t_s
        if t - self._t_stage > c.timeout_stage2_s:
            return self._abort(obs, f"stage 2: not done within {c.timeout_stage2_s} s")
        if self.substate == "estimate" and self._pending is not None:
            return self._estimate_chunk(self._pending, obs)  # spread_estimate: the robot still
        if self.substate == "lift":
            # leave contact, hold still in free space, zero the sensor (its bias has drifted
            # through stage 1), come back down under force control to the same state
            if self._moves is None and self._lift_done is None:
                self._lift(c.tare_lift_m)
                self._lift_done = -1.0
            if self._moves is not None:
                cmd = self._next_move(obs)
                if self._moves is None:
                    self._lift_done = t
                return cmd
            if self._lift_done is not None and t - self._lift_done < c.tare_wait_s:
                return PoseIncrement.zero()
            self._event(t, "tare")
            self.substate = "settle"
            self._t_settle = t
            return PoseIncrement(np.zeros(6), tare=True)
        if self.substate in ("settle", "rock"):
            if self._press is None:
                self._press = self._press_controller(c.probe_approach_vel_m_s)
                self._press.reset(obs)
            if (
                self.substate == "settle"
                and not self._press_slow
                and self._height_m(obs) - self._h_declared_m <= c.probe_slow_zone_m
            ):
                # the last stretch to the constrained state: slowly (see probe_contact_vel_m_s)
                self._switch_press(obs, c.probe_contact_vel_m_s, self._press)
                self._press_slow = True
            v = self._press.velocity(obs.wrench_pbar)
            v[3:] = 0.0  # rotations held, except the rock
            in_contact = obs.wrench_pbar[2] > 0.5 * c.probe_press_n
            if self.substate == "settle" and not in_contact:
                self._t_settle = t  # the settling time counts from contact
            if self.substate == "settle" and t - self._t_settle >= c.probe_settle_s:
                self._switch_press(obs, c.probe_rock_vel_m_s, self._press)
                self.substate = "rock"
                self._t_rock = t
            if self.substate == "rock":
                v[4] = c.probe_rock_rate_rad_s
                if t - self._t_rock >= c.probe_rock_s - c.probe_window_s:
                    self._window.append(obs.wrench_pbar.copy())
                    self._betas.append(self._beta(obs))
                if t - self._t_rock >= c.probe_rock_s:
                    pending = self._estimate_and_plan()
                    next(pending)  # to its first yield: it waits for this step's observation
                    self._pending = pending
                    if c.spread_estimate:
                        self.substate = "estimate"
                        return self._estimate_chunk(pending, obs)
                    while True:  # all chunks in this step
                        cmd = self._estimate_chunk(pending, obs)
                        if self._pending is None:
                            return cmd
            return PoseIncrement(v * c.dt_s)
        # the compensating moves, then (in free space, above the holes) a fresh zero of the
        # sensor: its bias has walked since the zero before the press
        if self._moves is not None:
            cmd = self._next_move(obs)
            if self._moves is None:
                self._t_moves_done = t
            return cmd
        if self._t_moves_done is None:
            self._t_moves_done = t
        if c.tare_before_stage3 and t - self._t_moves_done < c.tare_wait_s:
            return PoseIncrement.zero()
        self._enter(Stage.STAGE3, t, "insert")
        if c.tare_before_stage3:
            self._event(t, "tare")
        return PoseIncrement(np.zeros(6), tare=c.tare_before_stage3)

    def _estimate_chunk(
        self, pending: Generator[None, Observation, Command], obs: Observation
    ) -> Command:
        """Run the pending estimate-and-plan's next chunk on this step's observation: hold
        still after it, or (its last) the command it ends with."""
        try:
            pending.send(obs)
        except StopIteration as done:
            self._pending = None
            cmd: Command = done.value
            return cmd
        return PoseIncrement.zero()

    def _estimate_and_plan(self) -> Generator[None, Observation, Command]:
        """Estimate θ from the window and plan the compensation, in chunks: each ``yield``
        takes the next control step's observation (``spread_estimate``: the robot holds still
        in between), the first before any work; the return value is the step's command."""
        obs = yield
        c = self.config
        lo, hi = (math.radians(v) for v in c.theta_bounds_deg)
        W = np.asarray(self._window)
        beta = np.asarray(self._betas)
        # the reading is in the rocked {p̄}: rotate it into hole-aligned axes by the measured β
        f_h = wrench_pbar_from_p(W[:, 0], W[:, 2], beta)
        W_h = W.copy()
        W_h[:, 0], W_h[:, 2] = f_h[:, 0], f_h[:, 1]
        tilt = estimate_tilt_steps(
            W_h,
            c.mu,
            self.geometry,
            theta_bounds_rad=(lo, hi),
            sense=1 if c.probe_rock_rate_rad_s >= 0 else -1,
            wedge=c.wedge,
            fit_moment_bias=c.fit_moment_bias,
            grid=self._tilt_grid(),
        )
        while True:  # the estimator's chunks, one per step (a few hundred µs each)
            try:
                next(tilt)
            except StopIteration as done:
                est: TiltEstimate = done.value
                break
            except EstimationError as exc:
                return self._retry_or_abort(obs, f"stage 2: estimation refused its window: {exc}")
            obs = yield
        obs = yield
        self.estimate = est
        theta_grasp = est.theta_rad - float(beta.mean())
        self.theta_hat_rad = theta_grasp
        self._event(
            obs.t_s,
            "tilt_estimate",
            theta_rad=theta_grasp,
            plate_tilt_rad=est.theta_rad,
            beta_mean_rad=float(beta.mean()),
            theta_std_rad=est.theta_std_rad,
            delta_d_m=est.delta_d_m,
            success=est.success,
            message=est.message,
            n_samples=est.n_samples,
        )
        if not est.success:
            return self._retry_or_abort(obs, f"stage 2: estimate failed: {est.message}")
        poses = self._plan_compensation(obs, theta_grasp)
        obs = yield
        self._start_compensation(*poses)
        self.substate = "compensate"
        return self._next_move(obs)

    def _tilt_grid(self) -> TiltGrid | None:
        """The estimator's grids for this configuration, computed once (before the first
        estimate, off the control loop: see :meth:`reset`); None if the settings are refused
        (the estimate then says why)."""
        if self._grid is None:
            c = self.config
            lo, hi = (math.radians(v) for v in c.theta_bounds_deg)
            try:
                self._grid = tilt_grid(
                    c.mu,
                    self.geometry,
                    theta_bounds_rad=(lo, hi),
                    sense=1 if c.probe_rock_rate_rad_s >= 0 else -1,
                    wedge=c.wedge,
                )
            except EstimationError:
                return None
        return self._grid

    def _plan_compensation(
        self, obs: Observation, theta_grasp: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The compensation's poses: lift, turn the plate upright about O_p̄ and centre it,
        return above the holes (T0 → T1 → T2 → T3)."""
        c = self.config
        beta_now = self._beta(obs)
        plate = theta_grasp + beta_now  # the plate's tilt now (estimated)
        l = self.peg_set.peg_length_m
        T_h = self._T_world_hhat
        T0 = self._T_cmd.copy()
        # 1. lift along the hole axis so that the tips clear the plate through the turn
        lift = (
            l * (1.0 - math.cos(plate))
            + self.peg_set.peg_radius_m * abs(math.sin(plate))
            + c.lift_clearance_m
        )
        T1 = T0.copy()
        T1[:3, 3] = T1[:3, 3] + T_h[:3, 2] * lift
        # 2. turn by -(plate tilt - entry tilt) about O_p̄ (the grasp pivot) and shift O_p̄
        #    from the statics' offset of O_p at the plate tilt to the one at the entry tilt
        #    (plus the entry offset outward)
        entry = math.radians(c.entry_tilt_deg)
        g = self.geometry
        offset = float(root_offset_m(min(max(plate, g.min_tilt_rad), 1.5), g))
        if entry > 0.0:
            offset -= float(root_offset_m(entry, self.geometry)) + c.entry_offset_m
        else:
            offset -= c.entry_offset_m
        # the turn is about the hole's Y axis (the plate tilts about it in the constrained
        # state; {p̄}'s own Y differs from it by the out-of-plane corrections of stage 1)
        R_h = T_h[:3, :3]
        T2 = T1.copy()
        T2[:3, :3] = R_h @ roty(entry - plate) @ R_h.T @ T1[:3, :3]
        T2[:3, 3] = T2[:3, 3] - T_h[:3, 0] * offset
        # 3. come down to just above the holes: O_p̄ at l + gap over the nominal hole plane
        p_h = (self._T_h_world @ np.append(T2[:3, 3], 1.0))[:3]
        T3 = T2.copy()
        gap = c.return_gap_m + self._inner_extent_m * math.sin(
            math.radians(c.return_tilt_margin_deg)
        )
        T3[:3, 3] = T3[:3, 3] + T_h[:3, 2] * (l + gap - p_h[2])
        self._event(obs.t_s, "compensation", lift_m=lift, turn_rad=entry - plate, shift_m=-offset)
        return T0, T1, T2, T3

    def _start_compensation(
        self, T0: np.ndarray, T1: np.ndarray, T2: np.ndarray, T3: np.ndarray
    ) -> None:
        """The compensating moves: the first planned now, the others when the chain reaches
        them (a move depends on its two poses only, so its targets are the same; it keeps the
        estimating control step short)."""
        c = self.config
        first = CartesianMove(T0, T1, c.motion)

        def chain() -> Iterator[PoseTarget]:
            yield from first.targets(c.dt_s)
            for a, b in ((T1, T2), (T2, T3)):
                yield from CartesianMove(a, b, c.motion).targets(c.dt_s)

        self._moves = chain()
