"""multipih's strategy for a part held upright: stage 1's spiral search, then stage 3.

The three-stage strategy (:mod:`multipih.strategy`) starts from a tilted grasp (θ₀ ≈ 40°): stage
1 brings the hull tips into their holes' outward rims, stage 2 estimates the tilt, stage 3 rights
the plate and inserts. A part held upright (seed 004's THT parts: the gripper holds the body
level, the leads pointing down) has no tilt to use — and THT4 cannot be tilted at all: at 40° its
13 mm body meets the board before the leads reach the constrained state
(:func:`multipih.experiment.stage1.check_tilt_range`). What remains sensible of the strategy:

1. **stage 1's search** with the only pattern that suits an upright part, the spiral
   (:class:`~multipih.control.search.SpiralPath`, the path stage 1's ``"spiral"`` pattern walks):
   a constant press along the hole axis, an Archimedean spiral in the plane around the start,
   until the pegs **drop** into their holes. The directed search needs the tilted tips' outward
   rims to block it, and its pitch (0.8 R) lets an upright part's pegs pass over holes that
   catch them only within the radial clearance; the spiral here is the one seed 004's spiral
   baseline walks (pitch 0.6 × 2 × the clearance, :class:`~multipih.control.baseline.
   BaselineController` — the same search, run by that controller up to the drop);
2. **stage 3's insertion** from the drop: Algorithm 1 (:class:`~multipih.control.
   InsertionController`; method A, impedance on every axis but z, as the strategy runs it for a
   set without a learned skill) pressing ``force_z_n`` along the axis, and stage 3's own
   completion rule (:class:`~multipih.control.completion.CompletionDetector`) as the claim.

Stage 2 (the tilt estimate and the compensating turn) has nothing to estimate and is left out.
The baseline's safety stop (the filtered wrench) and time budget hold through both phases.

**The hole plate's yaw.** The spiral moves in the plane only; an upright part's pegs meet their
holes together only within about (c − pitch/2)·2 / r_max of the plate's rotation about the hole
axis (c the radial clearance, r_max the farthest peg from O_p̄: THT4 ±0.75°). For a cell whose
hole yaw is known only to ±b, :func:`yaw_offsets_rad` spaces yaw candidates that far apart over
±b, nearest first; when a spiral ends without a drop (swept, or out of its budget) the strategy
lifts the part ``retreat_m``, returns it to its start, turned about the hole axis by the next
candidate (ruckig moves, ``motion``), and searches again with a fresh budget. With one
candidate (0, the default) it is the search above, unchanged.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from multipih.control.base import Controller
from multipih.control.baseline import (
    BaselineConfig,
    BaselineController,
    BaselinePrior,
    BaselineStatus,
)
from multipih.control.completion import CompletionConfig, CompletionDetector
from multipih.control.insertion import InsertionConfig, InsertionController
from multipih.exceptions import ConfigError
from multipih.geometry.spec import PegHoleSet
from multipih.geometry.transforms import rotz
from multipih.sim.motion import CartesianMove, MotionLimits
from multipih.sim.types import Command, Observation, PoseIncrement, PoseTarget

#: the method's name in the experiments' rows and tables
METHOD = "multipih"


@dataclass(frozen=True)
class UprightConfig:
    """Parameters of the upright strategy.

    Attributes:
        search: the spiral search up to the drop (a :class:`BaselineConfig` with ``method``
            ``"spiral"``); its safety stop (``force_limit_n``, ``torque_limit_nm``, on the
            wrench through its low-pass) and ``budget_s`` (from reset) hold for the whole
            episode.
        insertion: stage 3's Algorithm 1 after the drop (method A: no learned regressor).
        completion: stage 3's completion rule (the controller's claim).
        yaw_offsets_rad: the turns about the hole axis, from the start orientation, to search
            at, in order (:func:`yaw_offsets_rad`); ``(0.0,)``: one search, no turn [rad].
        retreat_m: before a turn, the lift off the hole plate along its axis [m].
        motion: the limits of the moves between searches.
        catch_trial_s: stage 3 also takes over at a *catch* (the search stopped in the plane,
            waiting for a drop), on trial: if within this time the pegs have not gone the
            search's ``drop_m`` deeper than at the catch, the part goes back to where it was
            caught and the search goes on [s]; None: stage 3 only from the drop.
        start_in_m: a catch is also the pegs *starting in*: the measured height this far
            below the height of the search's first contact (before the search would see a
            catch or a drop: leads that line up at contact go in while the search's in-plane
            admittance swings between the hole walls, docs/robustness.md) [m]; None: off.
            Needs ``catch_trial_s``.
    """

    search: BaselineConfig = field(default_factory=BaselineConfig)
    insertion: InsertionConfig = field(default_factory=lambda: InsertionConfig(method="A"))
    completion: CompletionConfig = field(default_factory=CompletionConfig)
    yaw_offsets_rad: tuple[float, ...] = (0.0,)
    retreat_m: float = 1e-3
    motion: MotionLimits = field(
        default_factory=lambda: MotionLimits(v_lin=0.01, a_lin=0.1, j_lin=1.0, v_rot=0.2)
    )
    catch_trial_s: float | None = None
    start_in_m: float | None = None

    def __post_init__(self) -> None:
        offsets = tuple(float(v) for v in self.yaw_offsets_rad)
        if not offsets or not all(math.isfinite(v) and abs(v) < math.pi for v in offsets):
            raise ConfigError(
                f"yaw_offsets_rad: expected one or more finite turns in (−π, π) [rad], got "
                f"{self.yaw_offsets_rad!r}"
            )
        object.__setattr__(self, "yaw_offsets_rad", offsets)
        if not (math.isfinite(self.retreat_m) and 0.0 < self.retreat_m <= 0.05):
            raise ConfigError(f"retreat_m: expected a lift in (0, 0.05] m, got {self.retreat_m!r}")
        if not isinstance(self.motion, MotionLimits):
            raise ConfigError(f"motion: expected MotionLimits, got {type(self.motion).__name__}")
        if self.catch_trial_s is not None and not (
            math.isfinite(self.catch_trial_s) and self.catch_trial_s > 0.0
        ):
            raise ConfigError(
                f"catch_trial_s: expected a time > 0 [s] or None, got {self.catch_trial_s!r}"
            )
        if self.start_in_m is not None and not (
            math.isfinite(self.start_in_m) and 0.0 < self.start_in_m < self.search.drop_m
        ):
            raise ConfigError(
                f"start_in_m: expected a depth in (0, search.drop_m = {self.search.drop_m}) [m] "
                f"or None, got {self.start_in_m!r}"
            )
        if self.start_in_m is not None and self.catch_trial_s is None:
            raise ConfigError("start_in_m: needs catch_trial_s (the trial it starts)")
        if not isinstance(self.search, BaselineConfig):
            raise ConfigError(f"search: expected BaselineConfig, got {type(self.search).__name__}")
        if self.search.method != "spiral":
            raise ConfigError(f"search.method: expected 'spiral', got {self.search.method!r}")
        if not isinstance(self.insertion, InsertionConfig):
            raise ConfigError(
                f"insertion: expected InsertionConfig, got {type(self.insertion).__name__}"
            )
        if self.insertion.needs_regressor:
            raise ConfigError(
                f"insertion.method: expected 'A' (no learned regressor), got "
                f"{self.insertion.method!r}"
            )
        if not math.isclose(self.insertion.dt_s, self.search.admittance.dt_s):
            raise ConfigError(
                f"insertion.dt_s: expected the search's control period "
                f"{self.search.admittance.dt_s}, got {self.insertion.dt_s!r}"
            )
        if not isinstance(self.completion, CompletionConfig):
            raise ConfigError(
                f"completion: expected CompletionConfig, got {type(self.completion).__name__}"
            )

    @property
    def method(self) -> str:
        return METHOD

    def as_dict(self) -> dict[str, Any]:
        ins = asdict(self.insertion)
        ins["impedance"] = {
            k: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else v)
            for k, v in ins["impedance"].items()
        }
        return {
            "method": METHOD,
            "search": self.search.as_dict(),
            "insertion": ins,
            "completion": asdict(self.completion),
            "yaw_offsets_rad": list(self.yaw_offsets_rad),
            "retreat_m": self.retreat_m,
            "motion": asdict(self.motion),
            "catch_trial_s": self.catch_trial_s,
        }


def yaw_step_rad(peg_set: PegHoleSet, search: BaselineConfig) -> float:
    """The spacing of the yaw candidates [rad]: twice the turn about O_p̄ that moves the
    farthest peg by what the spiral's pitch leaves of the radial clearance, (c − pitch/2)."""
    c = peg_set.radial_clearance_mm * 1e-3
    pitch = search.pitch_fraction * 2.0 * c
    r_max = float(np.hypot(*np.asarray(peg_set.layout_mm, dtype=float).T).max()) * 1e-3
    slack = c - 0.5 * pitch
    if slack <= 0.0 or r_max <= 0.0:
        raise ConfigError(
            f"search.pitch_fraction: a pitch of {pitch * 1e3:.3f} mm leaves no clearance "
            f"({c * 1e3:.3f} mm) for a yaw error; expected a pitch below twice the clearance"
        )
    return 2.0 * math.atan2(slack, r_max)


def yaw_offsets_rad(
    peg_set: PegHoleSet, search: BaselineConfig, yaw_tol_rad: float
) -> tuple[float, ...]:
    """Yaw candidates covering ±``yaw_tol_rad`` (the cell's hole-yaw tolerance), each covering
    ±half :func:`yaw_step_rad`: 0, +δ, −δ, +2δ, −2δ, … up to the first that covers the
    tolerance; ``(0.0,)`` when the one candidate covers it."""
    if not (math.isfinite(yaw_tol_rad) and 0.0 <= yaw_tol_rad < math.pi / 2):
        raise ConfigError(f"yaw_tol_rad: expected a tolerance in [0, π/2), got {yaw_tol_rad!r}")
    step = yaw_step_rad(peg_set, search)
    out = [0.0]
    covered, k = 0.5 * step, 1
    while covered < yaw_tol_rad:
        out += [k * step, -k * step]
        covered = k * step + 0.5 * step
        k += 1
    return tuple(out)


class UprightStrategy(Controller):
    """Stage 1's spiral search, then stage 3's insertion (see the module docstring).

    The interface of :class:`BaselineController` (``status``, ``done``, ``claimed_inserted``,
    ``failure``, ``search_time_s``, ``catches_missed``, ``max_force_n``), so that one episode
    loop (:func:`multipih.experiment.baselines.run_baseline`) runs both. ``status`` is
    :attr:`BaselineStatus.INSERTING` from the drop on.
    """

    def __init__(self, config: UprightConfig, prior: BaselinePrior) -> None:
        if not isinstance(config, UprightConfig):
            raise ConfigError(f"config: expected UprightConfig, got {type(config).__name__}")
        self.config = config
        self.prior = prior
        self.search = BaselineController(config.search, prior)
        self.insertion = InsertionController(config.insertion)
        self.completion = CompletionDetector(
            config.completion, prior.T_world_h, config.insertion.dt_s
        )
        dt = config.search.admittance.dt_s
        self._alpha = 1.0 - math.exp(-2.0 * math.pi * config.search.filter_cutoff_hz * dt)
        self.inserting = False
        self.t_insert_s: float | None = None
        self._status_end: BaselineStatus | None = None
        self._failure = ""
        self._w = np.zeros(6)
        self._max_f = 0.0
        self._moves: Iterator[PoseTarget] | None = None
        self._resume_after_moves = False
        self._trial: tuple[float, float, np.ndarray] | None = None
        self._tried_at: list[np.ndarray] = []
        self.candidate = 0
        self.catch_trials = 0
        self._h_contact: float | None = None

    def reset(self, obs: Observation) -> None:
        self.search.reset(obs)
        self.completion.reset()
        self.inserting = False
        self.t_insert_s = None
        self._status_end = None
        self._failure = ""
        self._t0 = float(obs.t_s)
        self._w = np.asarray(obs.wrench_pbar, dtype=float).copy()
        self._max_f = 0.0
        self._T_start = np.array(obs.T_world_pbar, dtype=float)
        self._moves = None
        self._resume_after_moves = False  # the moves end back at a catch: the search goes on
        self._trial = None  # stage 3 on trial at a catch: (t, height, pose) at the catch
        self._tried_at = []  # where trials found nothing (O_p̄, world)
        self.candidate = 0  # the index of the yaw candidate searched now
        self.catch_trials = 0  # stage 3 trials at a catch that went back to the search
        self._h_contact = None  # the height at this search's first contact
        self._search_s_before = 0.0
        self._catches_before = 0
        self._search_f_before = 0.0

    # -- the BaselineController interface ------------------------------------------------------

    @property
    def status(self) -> BaselineStatus:
        if self._status_end is not None:
            return self._status_end
        if self._moves is not None:
            return BaselineStatus.SEARCH  # between two searches: the search goes on
        return BaselineStatus.INSERTING if self.inserting else self.search.status

    @property
    def done(self) -> bool:
        return self.status.ended

    @property
    def claimed_inserted(self) -> bool:
        return self.status is BaselineStatus.INSERTED

    @property
    def failure(self) -> str:
        return self._failure if self._status_end is not None else self.search.failure

    @property
    def search_time_s(self) -> float:
        """The searches' time in contact, summed over the yaw candidates [s]."""
        return self._search_s_before + self.search.search_time_s

    @property
    def catches_missed(self) -> int:
        return self._catches_before + self.search.catches_missed

    @property
    def max_force_n(self) -> float:
        """The largest filtered |f| so far [N] (the search's low-pass, both phases)."""
        return max(self._search_f_before, self.search.max_force_n, self._max_f)

    # -- the control period ----------------------------------------------------------------------

    def _end(self, status: BaselineStatus, why: str) -> PoseIncrement:
        self._status_end = status
        self._failure = "" if status is BaselineStatus.INSERTED else why
        return PoseIncrement.zero()

    def _check_wrench(self) -> PoseIncrement | None:
        """The safety stop on the filtered wrench (outside the search's own): the end's
        command, or None."""
        c = self.config.search
        f_n = float(np.linalg.norm(self._w[:3]))
        m_nm = float(np.linalg.norm(self._w[3:]))
        self._max_f = max(self._max_f, f_n)
        if f_n > c.force_limit_n or m_nm > c.torque_limit_nm:
            return self._end(
                BaselineStatus.FORCE_LIMIT,
                f"wrench limit: |f| = {f_n:.2f} N (limit {c.force_limit_n} N), "
                f"|m| = {m_nm:.3f} N·m (limit {c.torque_limit_nm} N·m)",
            )
        return None

    def _via(self, *poses: np.ndarray) -> Iterator[PoseTarget]:
        """Ruckig moves (``motion``) through ``poses``, one target per control period."""
        c = self.config
        for a, b in itertools.pairwise(poses):
            yield from CartesianMove(a, b, c.motion).targets(c.insertion.dt_s)

    def _lifted(self, T_world_pbar: np.ndarray) -> np.ndarray:
        """The pose ``retreat_m`` higher along the hole axis."""
        T = np.array(T_world_pbar, dtype=float)
        T[:3, 3] += self.prior.T_world_h[:3, 2] * self.config.retreat_m
        return T

    def _turn_to_next(self, obs: Observation) -> Iterator[PoseTarget]:
        """Up ``retreat_m`` along the hole axis, then to the start pose turned about the hole
        axis (through O_p̄) by the next yaw candidate."""
        R_h = self.prior.T_world_h[:3, :3]
        R_turn = R_h @ rotz(self.config.yaw_offsets_rad[self.candidate]) @ R_h.T
        T_goal = self._T_start.copy()
        T_goal[:3, :3] = R_turn @ self._T_start[:3, :3]
        T_now = np.array(obs.T_world_pbar, dtype=float)
        return self._via(T_now, self._lifted(T_now), T_goal)

    def _may_trial(self, obs: Observation) -> bool:
        """A catch is tried with stage 3 (``catch_trial_s``) unless it is within one spiral
        pitch of a catch tried before without success (the search must move on from it)."""
        if self.config.catch_trial_s is None:
            return False
        p = np.asarray(obs.T_world_pbar, dtype=float)[:3, 3]
        return all(float(np.linalg.norm(p - q)) > self.search.pitch_m for q in self._tried_at)

    def _starting_in(self, obs: Observation) -> bool:
        """The pegs are going in before the search saw a catch or a drop (``start_in_m``)."""
        d = self.config.start_in_m
        if d is None or self._h_contact is None:
            return False
        status = self.search.status
        if status not in (BaselineStatus.SEARCH, BaselineStatus.CAUGHT):
            return False
        return self._h_contact - self.search.height_m(obs) > d

    def _back_to_catch(self, obs: Observation, T_catch: np.ndarray) -> Command:
        """Stage 3's trial at a catch found nothing: up ``retreat_m``, back over the pose of
        the catch and down to it; the search then goes on from its catch."""
        T_now = np.array(obs.T_world_pbar, dtype=float)
        self._trial = None
        self.inserting = False
        self.t_insert_s = None
        self.catch_trials += 1
        self._tried_at.append(T_catch[:3, 3].copy())
        self._resume_after_moves = True
        self._moves = self._via(T_now, self._lifted(T_now), self._lifted(T_catch), T_catch)
        return next(self._moves)

    def step(self, obs: Observation) -> Command:
        if self.done:
            return PoseIncrement.zero()
        # the search's low-pass of the wrench, kept for the safety stop after the drop
        self._w += self._alpha * (np.asarray(obs.wrench_pbar, dtype=float) - self._w)
        if self._moves is not None:  # between two searches
            move = next(self._moves, None)
            if move is not None:
                return self._check_wrench() or move
            self._moves = None
            if self._resume_after_moves:  # back where it was caught: the same spiral goes on
                self._resume_after_moves = False
            else:
                self.search.reset(obs)  # a fresh spiral (and budget) around the turned start
                self._t0 = float(obs.t_s)
                self._h_contact = None
        if not self.inserting:
            cmd = self.search.step(obs)
            status = self.search.status
            if status in (
                BaselineStatus.EXHAUSTED,
                BaselineStatus.TIMEOUT,
            ) and self.candidate + 1 < len(self.config.yaw_offsets_rad):
                self._search_s_before += self.search.search_time_s
                self._catches_before += self.search.catches_missed
                self._search_f_before = max(self._search_f_before, self.search.max_force_n)
                self.candidate += 1
                self._moves = self._turn_to_next(obs)
                return next(self._moves)
            if self._h_contact is None and self.search.t_contact_s is not None:
                self._h_contact = self.search.height_m(obs)
            if (status is BaselineStatus.CAUGHT or self._starting_in(obs)) and self._may_trial(obs):
                # stage 3 on trial from the catch (the search is not stepped meanwhile)
                h = self.search.height_m(obs)
                self._trial = (float(obs.t_s), h, np.array(obs.T_world_pbar, dtype=float))
            elif status is not BaselineStatus.INSERTING:
                return cmd  # searching, caught, or ended (the search's own end)
            # the drop (or a catch, on trial): stage 3 takes over from here
            self.inserting = True
            self.t_insert_s = float(obs.t_s)
            self.insertion.reset(obs)
            self.completion.reset()
            return self.insertion.step(obs)
        c = self.config.search
        stop = self._check_wrench()
        if stop is not None:
            return stop
        if self._trial is not None:
            t_catch, h_catch, T_catch = self._trial
            if h_catch - self.search.height_m(obs) >= c.drop_m:
                self._trial = None  # the pegs went in: stage 3 keeps it
            elif float(obs.t_s) - t_catch > float(self.config.catch_trial_s or 0.0):
                return self._back_to_catch(obs, T_catch)
        if float(obs.t_s) - self._t0 > c.budget_s:
            return self._end(BaselineStatus.TIMEOUT, f"time budget {c.budget_s} s")
        if self.completion.update(obs, float(obs.wrench_pbar[2])):
            return self._end(BaselineStatus.INSERTED, "")
        return self.insertion.step(obs)
