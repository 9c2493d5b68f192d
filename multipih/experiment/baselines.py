"""One episode of one of seed 004's conventional baselines: ``run_baseline_episode``.

The part starts aligned, 2 mm above its nominal assembly pose (seed 004, Section 3.2: "the
electronic part's assembly pose 2 mm above the PCB surface"); the hole plate's **truth** is
perturbed the way seed 004's scenarios do it — position U(−a, a) mm in x and y, rotation
U(−b, b)° about the hole axis (:func:`multipih.scenario.draw_hole_pose`, the hole part of the
pipeline's scenario drawer; the rotation turns about the hole frame's origin O_h, the hull pair's
midpoint, as in ``multipih experiment pipeline --scenario``). The baseline sees only the belief:
the nominal (CAD) hole frame, the nominal clearance and the cell's position tolerance a (its
search range, at least 1 mm).

An episode ends on the simulator's truth test (every peg at full depth: success), on the
controller's completion claim (scored against the truth: a claim short of full depth is a
``false_completion``), on its time budget, or when a limit trips — always with a recorded reason.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import Any

import numpy as np

from multipih._validate import check_range, check_seed
from multipih.control.baseline import METHODS, BaselineConfig, BaselineController, BaselinePrior
from multipih.control.search import SpiralPath
from multipih.control.upright import UprightStrategy
from multipih.exceptions import ConfigError
from multipih.geometry import PegHoleSet, load_set
from multipih.model import SceneConfig
from multipih.scenario import SEED004_SCENARIOS, TruthSpread, draw_hole_pose
from multipih.sim import InitialDeviation, SensorConfig, Sim, SimConfig

#: the baselines' simulator: the episode ends at full depth (the truth test); the 120 s limit is
#: a backstop behind the controller's own budget
BASELINE_SIM = SimConfig(time_limit_s=120.0, stop_on_success=True)
#: the start: the tips this far above the nominal top face [m] (seed 004: 2 mm above the PCB)
START_GAP_M = 0.002
#: the least search range a cell uses, whatever its position tolerance [m]
MIN_SEARCH_HALF_RANGE_M = 0.001

_SIMS: dict[tuple[str, str], Sim] = {}


def baseline_sim(peg_set: PegHoleSet | str, drive: str = "ur5e") -> Sim:
    """A simulator for the baselines (one per process and set, reused across episodes)."""
    spec = load_set(peg_set) if isinstance(peg_set, str) else peg_set
    key = (spec.name, drive)
    cached = _SIMS.get(key)
    if cached is None or cached.peg_set != spec:
        _SIMS.clear()
        cached = Sim(spec, SceneConfig(drive=drive), BASELINE_SIM, SensorConfig())
        _SIMS[key] = cached
    return cached


def start_above(peg_set: PegHoleSet, hole_pose: InitialDeviation) -> InitialDeviation:
    """A baseline episode's truth: the hole plate's pose, the part upright with its tips
    :data:`START_GAP_M` above the nominal top face (seed 004's start)."""
    return InitialDeviation(
        hole_offset_h_m=hole_pose.hole_offset_h_m,
        hole_rot_h_rad=hole_pose.hole_rot_h_rad,
        start_h_m=(0.0, 0.0, peg_set.peg_length_m + START_GAP_M),
    )


def scenario_spread(scenario: str | tuple[float, float]) -> tuple[float, float]:
    """(a [mm], b [deg]) of a scenario: one of seed 004's by name
    (:data:`multipih.scenario.SEED004_SCENARIOS`) or the pair itself."""
    if isinstance(scenario, str):
        if scenario not in SEED004_SCENARIOS:
            raise ConfigError(
                f"scenario: expected one of {list(SEED004_SCENARIOS)} or (offset_mm, yaw_deg), "
                f"got {scenario!r}"
            )
        return SEED004_SCENARIOS[scenario]
    try:
        a, b = (float(v) for v in scenario)
    except (TypeError, ValueError):
        raise ConfigError(
            f"scenario: expected a name or (offset_mm, yaw_deg), got {scenario!r}"
        ) from None
    check_range("scenario offset_mm", a, 0.0, 10.0)
    check_range("scenario yaw_deg", b, 0.0, 15.0)
    return a, b


#: the least time a search gets in the plane [s] (seed 004's searches on a ±2 mm tolerance)
SEARCH_MIN_S = 10.0
#: the search's time: this times the spiral's time to sweep the whole tolerance square
SEARCH_COVER_MARGIN = 1.2
#: the most time a search gets [s]: a cell's cycle has a limit, and the episode stays inside
#: the simulator's 120 s backstop (Q1's 0.036 mm pitch would take 1047 s to sweep ±5 mm)
SEARCH_MAX_S = 60.0


def search_budget_s(peg_set: PegHoleSet, cfg: BaselineConfig) -> float:
    """A search's time in the plane, from the belief: the spiral's time to sweep the tolerance
    square (radius √2·a, at the pitch from the nominal clearance, at the search speed) ×
    :data:`SEARCH_COVER_MARGIN`, at least :data:`SEARCH_MIN_S` and at most
    :data:`SEARCH_MAX_S` — the random search gets the same. (A fixed 10 s ended ±5 mm searches
    long before the spiral could reach the corners: THT4's 0.18 mm pitch sweeps ±5 mm in
    175 s.)"""
    pitch = cfg.pitch_fraction * 2.0 * peg_set.radial_clearance_mm * 1e-3
    radius = math.sqrt(2.0) * cfg.search_half_range_m
    cover = SpiralPath.length_to_cover_m(radius, pitch) / cfg.search_speed_m_s
    return min(SEARCH_MAX_S, max(SEARCH_MIN_S, SEARCH_COVER_MARGIN * cover))


def default_budget_s(peg_set: PegHoleSet, cfg: BaselineConfig) -> float:
    """An episode's budget: the start gap and the peg length at the insertion speed (straight
    down: its descent; the searches: the press's free speed press / D) with 50 % to spare,
    plus :func:`search_budget_s` for a search, plus 1 s."""
    travel = peg_set.peg_length_m + START_GAP_M
    if cfg.method == "straight_down":
        return 1.5 * travel / cfg.descent_speed_m_s + 1.0
    v = min(cfg.press_n / cfg.press_damping_ns_m, cfg.press_max_speed_m_s)
    return 1.5 * travel / v + search_budget_s(peg_set, cfg) + 1.0


def make_baseline(
    sim: Sim, method: str, *, position_tol_mm: float, seed: int = 0, **overrides: Any
) -> BaselineController:
    """The baseline for a simulator's set, from the belief: the nominal hole frame and
    clearance, and a search range of the position tolerance (at least 1 mm)."""
    half = max(position_tol_mm * 1e-3, MIN_SEARCH_HALF_RANGE_M)
    cfg = BaselineConfig(method=method, search_half_range_m=half, seed=seed, **overrides)
    if "budget_s" not in overrides:
        cfg = replace(cfg, budget_s=default_budget_s(sim.peg_set, cfg))
    prior = BaselinePrior(
        T_world_h=sim.info.T_world_h,
        radial_clearance_m=sim.peg_set.radial_clearance_mm * 1e-3,
        friction=sim.peg_set.friction,
    )
    return BaselineController(cfg, prior)


def run_baseline_episode(
    peg_set: PegHoleSet | str,
    method: str,
    scenario: str | tuple[float, float],
    seed: int,
    *,
    drive: str = "ur5e",
    sim: Sim | None = None,
    hole_pose: InitialDeviation | None = None,
    **overrides: Any,
) -> dict[str, Any]:
    """One episode of a baseline on a set in a scenario; returns its row.

    Args:
        peg_set: the set (or its name / TOML path).
        method: ``"straight_down"``, ``"random"`` or ``"spiral"``.
        scenario: seed 004's scenario by name (``"none"``, ``"pos2"``, ``"pos5"``, ``"rot3"``,
            ``"rot7"``, ``"pos2rot3"``, ``"pos5rot7"``) or (a [mm], b [deg]).
        seed: draws the truth (and seeds the sensor noise and the random search).
        drive: the robot drive (``"ur5e"`` default, ``"wrist"`` for fast sweeps).
        sim: a simulator to reuse (default: one cached per set and drive).
        hole_pose: the hole plate's truth (its ``hole_offset_h_m`` and ``hole_rot_h_rad``; the
            rest is ignored), drawn by the caller from the scenario's spread — ``experiment
            robustness`` gives every method the hole plate ``experiment pipeline`` draws for the
            seed; default: :func:`~multipih.scenario.draw_hole_pose` from ``default_rng(seed)``.
        **overrides: :class:`BaselineConfig` fields (``budget_s``, ``search_speed_m_s``, ...).

    Returns:
        ``success`` (the truth), ``outcome`` and ``message`` (the simulator's), ``status`` and
        ``claimed_inserted`` (the controller's), ``assembly_time_s`` (NaN unless success),
        ``max_force_n`` (the largest measured |f|), ``failure_reason`` ("" on success), the
        drawn truth and the settings.
    """
    if method not in METHODS:
        raise ConfigError(f"method: expected one of {list(METHODS)}, got {method!r}")
    check_seed("seed", seed)
    a_mm, b_deg = scenario_spread(scenario)
    sim = sim or baseline_sim(peg_set, drive)
    spec = sim.peg_set
    if hole_pose is None:
        rng = np.random.default_rng(seed)
        spread = TruthSpread(
            tilt_deg=0.0, rot_x_deg=0.0, rot_z_deg=0.0, offset_mm=a_mm, yaw_deg=b_deg
        )
        hole_pose = draw_hole_pose(spread, rng)
    elif not isinstance(hole_pose, InitialDeviation):
        raise ConfigError(
            f"hole_pose: expected an InitialDeviation, got {type(hole_pose).__name__}"
        )
    truth = start_above(spec, hole_pose)
    ctrl = make_baseline(sim, method, position_tol_mm=a_mm, seed=seed, **overrides)
    row = run_baseline(sim, ctrl, truth, seed)
    row.update(
        {
            "scenario": scenario if isinstance(scenario, str) else f"pos{a_mm:g}rot{b_deg:g}",
            "offset_tol_mm": a_mm,
            "yaw_tol_deg": b_deg,
        }
    )
    return row


def run_baseline(
    sim: Sim, ctrl: BaselineController | UprightStrategy, truth: InitialDeviation, seed: int
) -> dict[str, Any]:
    """Run one baseline episode from ``truth`` (the simulator's reset) to its end; its row.
    Also runs multipih's upright strategy (:class:`~multipih.control.upright.UprightStrategy`,
    the same interface)."""
    method = ctrl.config.method
    t0 = time.perf_counter()
    obs = sim.reset(seed, truth)
    ctrl.reset(obs)
    max_f = 0.0
    while not sim.done:
        cmd = ctrl.step(obs)
        if ctrl.done:
            if ctrl.claimed_inserted:
                sim.declare_inserted(f"{method}: seated on the nominal top face")
            else:
                sim.abort(f"{method}: {ctrl.failure}")
            break
        obs = sim.step(cmd)
        max_f = max(max_f, float(np.linalg.norm(obs.wrench_pbar[:3])))
    out = sim.outcome
    success = out.success
    if success:
        reason = ""
    elif ctrl.done and ctrl.failure:
        reason = f"{ctrl.status.value}: {ctrl.failure}"
    else:
        reason = f"{out.kind.value}: {out.message}"
    return {
        "set": sim.peg_set.name,
        "method": method,
        "seed": seed,
        "drive": sim.setup.scene.drive,
        "success": success,
        "outcome": out.kind.value,
        "message": out.message,
        "status": ctrl.status.value,
        "claimed_inserted": ctrl.claimed_inserted,
        "assembly_time_s": out.t_s if success else math.nan,
        "time_s": out.t_s,
        "search_time_s": ctrl.search_time_s,
        "catches_missed": ctrl.catches_missed,
        "max_force_n": max_f,
        "max_force_filtered_n": ctrl.max_force_n,
        "failure_reason": reason,
        "offset_x_mm": truth.hole_offset_h_m[0] * 1e3,
        "offset_y_mm": truth.hole_offset_h_m[1] * 1e3,
        "yaw_deg": math.degrees(truth.hole_rot_h_rad[2]),
        "config": ctrl.config.as_dict(),
        "wall_s": time.perf_counter() - t0,
    }
