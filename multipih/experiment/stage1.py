"""Stage 1: passive contact adjustment to the symmetric constrained state, over random starts.

``multipih experiment stage1 --sets Q1 [Q2 Q3] --trials 100 --out results/stage1
[--drive ur5e|wrist] [--processes P]`` (``--set Q1`` is the deprecated one-set spelling)

Each trial draws the truth around the cell's belief (:mod:`multipih.scenario`: θ = θ₀ ± δ,
out-of-plane grasp errors, hole offset and yaw), starts the robot where the *belief* puts the
tips (inward of their holes by the most the tolerances can put them outward), runs
:class:`~multipih.control.contact_adjustment.
ContactAdjustmentController` until it declares the constrained state (or a time budget runs
out), and scores the declaration against the simulator's truth:

- both hull pegs in two-point contact with their own holes (ground-truth contacts between
  ``peg<i>`` and ``hole<i>_*``): at least one contact on the hole's outward rim (N1: x in the
  true {h} more than R/2 outward of the hole's centre) and at least one on the inward part of
  the rim (N2: the peg's bottom rim on the hole's top edge);
- out-of-plane angles below 0.3°: with R_h_p = R_y(β) R_x(α) R_z(γ) (the grasp error's own
  order), |α| and |γ| — Y_p is parallel to Y_h exactly when both are zero;
- lateral offset below 0.1 mm: |y| of O_p in the true {h}.

Outputs, for one set in ``--out``, for several in ``<out>/<set>/``: ``results.jsonl`` (the
runner's, resumable), ``settings.json``, ``trials.csv`` (one row per trial, failures with their
typed reason), ``summary.json``, ``summary.md``, ``residuals.png`` (out-of-plane residuals and true
angles over time for a few trials). At the end it prints each set's ``summary.md``, the files
written and, last, one JSON line: the headline numbers (keyed by set for several sets).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.control.contact_adjustment import (
    ContactAdjustmentConfig,
    ContactAdjustmentController,
    Phase,
)
from multipih.control.search import PATTERNS, SearchConfig
from multipih.exceptions import ConfigError
from multipih.experiment.options import (
    add_sets_argument,
    json_text,
    run_sets,
    set_folders,
    sets_of,
)
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
)
from multipih.geometry import PegHoleSet, equivalent_plane, load_set
from multipih.geometry.derived import peg_plate_height_m
from multipih.geometry.transforms import inv_T
from multipih.model import SceneConfig
from multipih.scenario import (
    SEED004_SCENARIOS,
    CellBelief,
    TruthSpread,
    draw_truth,
    seed004_spread,
    start_position_h_m,
)
from multipih.sim import GroundTruth, InitialDeviation, SensorConfig, Sim, SimConfig

#: failure reasons (typed): the first that applies is recorded
REASONS = (
    "ok",
    "false_reached",  # declared, but the truth says the constrained state is not there
    "not_declared",  # the time budget ran out without a declaration
    "sim_force_limit",
    "sim_unstable",
    "sim_ik_failure",
    "sim_joint_limit",
    "sim_sensor_fault",
    "sim_timeout",
    "sim_other",
    "search_exhausted",  # the top-face search travelled the belief's whole span, no hole
    "search_timeout",  # the search's time budget ran out
    "error",
)


@dataclass(frozen=True)
class Stage1Criteria:
    """The ground-truth test of the constrained state.

    Attributes:
        max_angle_deg: |α|, |γ| below this [deg].
        max_lateral_mm: |y of O_p in {h}| below this [mm].
    """

    max_angle_deg: float = 0.3
    max_lateral_mm: float = 0.1


# -- geometry of the start and of the truth ---------------------------------------------------


def out_of_plane_angles_rad(R_h_p: np.ndarray) -> tuple[float, float, float]:
    """(β, α, γ) with R_h_p = R_y(β) R_x(α) R_z(γ); α, γ are the out-of-plane errors."""
    a = math.asin(max(-1.0, min(1.0, -float(R_h_p[1, 2]))))
    b = math.atan2(float(R_h_p[0, 2]), float(R_h_p[2, 2]))
    c = math.atan2(float(R_h_p[1, 0]), float(R_h_p[1, 1]))
    return b, a, c


@dataclass(frozen=True)
class TruthCheck:
    """The ground-truth verdict on the constrained state."""

    ok: bool
    n1: tuple[int, int]  # per hull peg: contacts on the outward rim
    n2: tuple[int, int]  # per hull peg: contacts on the inward rim / top edge
    angle_x_deg: float
    angle_z_deg: float
    tilt_deg: float
    lateral_mm: float
    why: str


def check_truth(
    gt: GroundTruth,
    peg_set: PegHoleSet,
    pair: tuple[int, int],
    criteria: Stage1Criteria,
) -> TruthCheck:
    """Score the constrained state from the simulator's truth (needs ``with_contacts=True``)."""
    T_h_world = inv_T(gt.T_world_h)
    ep = equivalent_plane(peg_set)
    holes_h = ep.layout_p_m(peg_set)  # hole centres in {h} (the hole frame mirrors {p})
    R = peg_set.hole_radius_m
    n1 = [0, 0]
    n2 = [0, 0]
    for c in gt.contacts:
        for k, i in enumerate(pair):
            names = (c.geom1, c.geom2)
            if f"peg{i}" not in names:
                continue
            other = c.geom2 if c.geom1 == f"peg{i}" else c.geom1
            if not other.startswith(f"hole{i}_"):
                continue
            p_h = T_h_world[:3, :3] @ c.pos_world_m + T_h_world[:3, 3]
            x_rel = float(p_h[0] - holes_h[i, 0])
            if x_rel > 0.5 * R:
                n1[k] += 1
            else:
                n2[k] += 1
    beta, alpha, gamma = out_of_plane_angles_rad(gt.T_h_p[:3, :3])
    lateral_mm = abs(float(gt.T_h_p[1, 3])) * 1e3
    why = []
    if min(n1) == 0 or min(n2) == 0:
        why.append("contact")
    if max(abs(alpha), abs(gamma)) >= math.radians(criteria.max_angle_deg):
        why.append("angle")
    if lateral_mm >= criteria.max_lateral_mm:
        why.append("lateral")
    return TruthCheck(
        ok=not why,
        n1=(n1[0], n1[1]),
        n2=(n2[0], n2[1]),
        angle_x_deg=math.degrees(alpha),
        angle_z_deg=math.degrees(gamma),
        tilt_deg=math.degrees(beta),
        lateral_mm=lateral_mm,
        why="+".join(why) if why else "",
    )


# -- one trial ---------------------------------------------------------------------------------

_SIM_CACHE: dict[tuple[str, str, bool, float], Sim] = {}


def _sim(set_name: str, drive: str, noise: bool, time_limit_s: float) -> Sim:
    key = (set_name, drive, noise, time_limit_s)
    if key not in _SIM_CACHE:
        _SIM_CACHE.clear()
        _SIM_CACHE[key] = Sim(
            load_set(set_name),
            SceneConfig(drive=drive),
            SimConfig(time_limit_s=time_limit_s),
            SensorConfig() if noise else SensorConfig.ideal(),
        )
    return _SIM_CACHE[key]


def _hull_contacts(gt: GroundTruth, pair: tuple[int, int]) -> int:
    """How many hull pegs touch anything (truth)."""
    n = 0
    for i in pair:
        name = f"peg{i}"
        if any(name in (c.geom1, c.geom2) for c in gt.contacts):
            n += 1
    return n


def stage1_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One stage-1 trial (module level: it runs in worker processes)."""
    sim = _sim(spec["set"], spec["drive"], bool(spec["noise"]), float(spec["time_limit_s"]))
    peg_set = sim.peg_set
    cfg = ContactAdjustmentConfig(**spec.get("controller", {}))
    criteria = Stage1Criteria(**spec.get("criteria", {}))
    belief = CellBelief(**spec["belief"])
    th, ex, ez, yaw = (
        math.radians(spec[k]) for k in ("tilt_deg", "rot_x_deg", "rot_z_deg", "yaw_deg")
    )
    # the truth (for the simulator) and the start, which comes from the belief alone
    dev = InitialDeviation(
        grasp_tilt_rad=th,
        grasp_rot_x_rad=ex,
        grasp_rot_z_rad=ez,
        hole_offset_h_m=(spec["offset_x_mm"] * 1e-3, spec["offset_y_mm"] * 1e-3, 0.0),
        hole_rot_h_rad=(0.0, 0.0, yaw),
        start_h_m=start_position_h_m(peg_set, belief),
    )
    pair = sim.info.pair
    ctl = ContactAdjustmentController(
        cfg,
        sim.info.T_world_h,
        prior=belief.stage1_prior(peg_set),
        search=SearchConfig(**spec.get("search", {})),
    )
    obs = sim.reset(int(spec["seed"]), dev)
    ctl.reset(obs)
    trace_every = int(spec.get("trace_every", 0))
    trace: dict[str, list[float]] = {
        k: [] for k in ("t", "f_y", "m_x", "m_z", "ang_x", "ang_z", "lat", "phase")
    }
    peak_f = 0.0
    peak_f_true = 0.0
    first_contact = -1
    gt_first_ok_s: float | None = None
    post_hold_s = float(spec.get("post_hold_s", 0.5))
    budget_s = float(spec["budget_s"])
    verdict: TruthCheck | None = None
    verdict_after: TruthCheck | None = None
    k = 0
    t_wall = time.perf_counter()
    while not sim.done:
        obs = sim.step(ctl.step(obs))
        k += 1
        w = obs.wrench_pbar
        peak_f = max(peak_f, math.sqrt(float(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)))
        if k % 5 == 0:
            wt = sim.ground_truth().wrench_true_pbar
            peak_f_true = max(peak_f_true, float(np.linalg.norm(wt[:3])))
        if first_contact < 0 and ctl.phase is not Phase.APPROACH:
            first_contact = _hull_contacts(sim.ground_truth(with_contacts=True), pair)
        if k % 25 == 0 and gt_first_ok_s is None and ctl.phase is not Phase.APPROACH:
            chk = check_truth(sim.ground_truth(with_contacts=True), peg_set, pair, criteria)
            if chk.ok:
                gt_first_ok_s = obs.t_s
        if trace_every and k % trace_every == 0:
            gt = sim.ground_truth()
            _, a, c = out_of_plane_angles_rad(gt.T_h_p[:3, :3])
            res = ctl.residuals
            trace["t"].append(obs.t_s)
            trace["f_y"].append(float(res[0]))
            trace["m_x"].append(float(res[1]))
            trace["m_z"].append(float(res[2]))
            trace["ang_x"].append(math.degrees(a))
            trace["ang_z"].append(math.degrees(c))
            trace["lat"].append(float(gt.T_h_p[1, 3]) * 1e3)
            trace["phase"].append(float(list(Phase).index(ctl.phase)))
        if ctl.failed:
            break
        if ctl.reached and verdict is None:
            verdict = check_truth(sim.ground_truth(with_contacts=True), peg_set, pair, criteria)
        if ctl.reached and ctl.t_reached_s is not None and obs.t_s >= ctl.t_reached_s + post_hold_s:
            verdict_after = check_truth(
                sim.ground_truth(with_contacts=True), peg_set, pair, criteria
            )
            break
        if obs.t_s >= budget_s and not ctl.reached:
            break
    final = check_truth(sim.ground_truth(with_contacts=True), peg_set, pair, criteria)
    outcome = sim.outcome
    if outcome.done and not (ctl.reached and outcome.kind.value == "timeout"):
        reason = f"sim_{outcome.kind.value}"
        if reason not in REASONS:
            reason = "sim_other"
    elif ctl.failure is not None:
        reason = ctl.failure
    elif not ctl.reached:
        reason = "not_declared"
    elif verdict is not None and not verdict.ok:
        reason = "false_reached"
    else:
        reason = "ok"
    out: dict[str, Any] = {
        "set": spec["set"],
        "drive": spec["drive"],
        "seed": spec["seed"],
        "tilt_deg": spec["tilt_deg"],
        "rot_x_deg": spec["rot_x_deg"],
        "rot_z_deg": spec["rot_z_deg"],
        "offset_x_mm": spec["offset_x_mm"],
        "offset_y_mm": spec["offset_y_mm"],
        "yaw_deg": spec["yaw_deg"],
        "reason": reason,
        "success": reason == "ok",
        "declared": bool(ctl.reached),
        "false_reached": reason == "false_reached",
        "outcome": outcome.kind.value,
        "outcome_message": outcome.message,
        "t_contact_s": ctl.t_contact_s,
        "t_reached_s": ctl.t_reached_s,
        "time_to_state_s": (ctl.t_reached_s - 0.0 if ctl.t_reached_s is not None else None),
        "gt_first_ok_s": gt_first_ok_s,
        "first_contact_hull_pegs": first_contact,
        "phase_log": [[round(a, 3), b] for a, b in ctl.phase_log],
        "probe_cycles": ctl.n_probe_cycles,
        "search_time_s": ctl.search_time_s,
        "searches": ctl.searches,
        "reaimed": bool(np.linalg.norm(ctl.reaim_shift_pbar_m) > 0.0),
        "probe_excursions": [float(v) for v in ctl.probe_excursions],
        "probe_drift": [float(v) for v in ctl.probe_drift],
        "peak_force_n": peak_f,
        "peak_force_true_n": peak_f_true,
        "sim_s": obs.t_s,
        "steps": k,
        "step_wall_s": time.perf_counter() - t_wall,
        "final": asdict(final),
        "at_declaration": asdict(verdict) if verdict is not None else None,
        "after_hold": asdict(verdict_after) if verdict_after is not None else None,
    }
    if trace_every:
        out["trace"] = trace
    return out


# -- the protocol ------------------------------------------------------------------------------


def check_tilt_range(
    peg_set: PegHoleSet, tilt_deg: tuple[float, float], margin_m: float = 1e-3
) -> None:
    """Refuse a tilt range in which the peg plate would meet the hole plate before the pegs
    reach the constrained state (:func:`multipih.geometry.derived.peg_plate_height_m`)."""
    lo, hi = tilt_deg
    for th in np.linspace(lo, hi, 41):
        if th <= 0.0:
            continue
        h = peg_plate_height_m(peg_set, math.radians(float(th)))
        if h < margin_m:
            raise ConfigError(
                f"tilt_deg: expected a range in which set {peg_set.name!r} clears the hole plate "
                f"by >= {margin_m * 1e3:g} mm in the constrained state; at {th:.1f} deg its peg "
                f"plate is {h * 1e3:.2f} mm above the top face (smaller tilts, or a smaller "
                f"peg_plate_radius_mm), got {tilt_deg}"
            )


def draw_specs(
    set_name: str,
    n_trials: int,
    seed: int,
    drive: str,
    spread: TruthSpread,
    *,
    belief: CellBelief | None = None,
    noise: bool = True,
    controller: dict[str, Any] | None = None,
    search: dict[str, Any] | None = None,
    budget_s: float = 45.0,
    n_traced: int = 4,
) -> list[dict[str, Any]]:
    """Trial specs: the cell's belief (default :meth:`CellBelief.for_set` with ``spread``) and
    the truth drawn around it with ``spread`` (:func:`multipih.scenario.draw_truth`)."""
    if n_trials < 1:
        raise ConfigError(f"n_trials: expected >= 1, got {n_trials}")
    peg_set = load_set(set_name)
    belief = belief or CellBelief.for_set(peg_set, spread)
    th0 = belief.grasp_tilt_deg
    check_tilt_range(peg_set, (th0 - spread.tilt_deg, th0 + spread.tilt_deg))
    rng = np.random.default_rng(seed)
    specs = []
    for i in range(n_trials):
        trial_seed = int(rng.integers(0, 2**31 - 1))
        truth = draw_truth(belief, spread, rng)
        specs.append(
            {
                "id": f"{set_name}-{drive}-{i:04d}",
                "set": set_name,
                "drive": drive,
                "noise": noise,
                "seed": trial_seed,
                "tilt_deg": math.degrees(truth.grasp_tilt_rad),
                "rot_x_deg": math.degrees(truth.grasp_rot_x_rad),
                "rot_z_deg": math.degrees(truth.grasp_rot_z_rad),
                "offset_x_mm": truth.hole_offset_h_m[0] * 1e3,
                "offset_y_mm": truth.hole_offset_h_m[1] * 1e3,
                "yaw_deg": math.degrees(truth.hole_rot_h_rad[2]),
                "belief": asdict(belief),
                "controller": dict(controller or {}),
                "search": dict(search or {}),
                "budget_s": budget_s,
                "time_limit_s": budget_s + 5.0,
                "trace_every": 10 if i < n_traced else 0,
            }
        )
    return specs


def summarise(results: list[dict[str, Any]]) -> dict[str, Any]:
    """The summary numbers of a run."""
    n = len(results)
    ok = [r for r in results if r.get("reason") == "ok"]
    declared = [r for r in results if r.get("declared")]
    false_r = [r for r in results if r.get("reason") == "false_reached"]
    times = np.array([r["t_reached_s"] for r in ok], dtype=float)
    peaks = np.array([r.get("peak_force_n", 0.0) for r in results], dtype=float)
    peaks_true = np.array([r.get("peak_force_true_n", 0.0) for r in results], dtype=float)
    reasons: dict[str, int] = {}
    for r in results:
        key = str(r.get("reason", "error")) if "error" not in r else "error"
        reasons[key] = reasons.get(key, 0) + 1
    # agreement of the declaration with the truth: declared & true, or not declared & not true
    agree = 0
    for r in results:
        truth_final = bool(r.get("final", {}).get("ok")) if r.get("final") else False
        if r.get("declared"):
            agree += int(r.get("reason") == "ok")
        else:
            agree += int(not truth_final)
    single = [r for r in results if r.get("first_contact_hull_pegs") == 1]
    search_t = np.array([r.get("search_time_s", 0.0) for r in ok], dtype=float)
    dropped = [r for r in results if any(e.get("dropped") for e in r.get("searches", []))]
    return {
        "search_time_mean_s": float(search_t.mean()) if len(search_t) else None,
        "search_share": float(search_t.sum() / times.sum()) if len(times) and times.sum() else None,
        "n_landed_on_face": len(dropped),
        "n_landed_on_face_success": sum(1 for r in dropped if r.get("reason") == "ok"),
        "n_trials": n,
        "success_rate": len(ok) / n if n else float("nan"),
        "n_success": len(ok),
        "declared_rate": len(declared) / n if n else float("nan"),
        "false_reached_rate": len(false_r) / n if n else float("nan"),
        "n_false_reached": len(false_r),
        "declaration_agreement_rate": agree / n if n else float("nan"),
        "time_mean_s": float(times.mean()) if len(times) else None,
        "time_std_s": float(times.std(ddof=1)) if len(times) > 1 else None,
        "time_min_s": float(times.min()) if len(times) else None,
        "time_max_s": float(times.max()) if len(times) else None,
        "peak_force_n": float(peaks.max()) if n else None,
        "peak_force_true_n": float(peaks_true.max()) if n else None,
        "peak_force_mean_n": float(peaks.mean()) if n else None,
        "single_peg_first_contact": len(single),
        "single_peg_first_contact_success": sum(1 for r in single if r.get("reason") == "ok"),
        "reasons": reasons,
    }


_CSV_FIELDS = (
    "id",
    "reason",
    "success",
    "declared",
    "false_reached",
    "tilt_deg",
    "rot_x_deg",
    "rot_z_deg",
    "offset_x_mm",
    "offset_y_mm",
    "yaw_deg",
    "first_contact_hull_pegs",
    "t_contact_s",
    "search_time_s",
    "search_status",
    "search_dropped",
    "t_reached_s",
    "gt_first_ok_s",
    "peak_force_n",
    "peak_force_true_n",
    "decl_angle_x_deg",
    "decl_angle_z_deg",
    "decl_lateral_mm",
    "decl_n1",
    "decl_n2",
    "decl_why",
    "final_ok",
    "final_why",
    "after_hold_ok",
    "outcome",
    "outcome_message",
    "error",
)


def _csv_row(r: dict[str, Any]) -> dict[str, Any]:
    row = {k: r.get(k, "") for k in _CSV_FIELDS}
    d = r.get("at_declaration") or {}
    row["decl_angle_x_deg"] = d.get("angle_x_deg", "")
    row["decl_angle_z_deg"] = d.get("angle_z_deg", "")
    row["decl_lateral_mm"] = d.get("lateral_mm", "")
    row["decl_n1"] = "/".join(str(v) for v in d.get("n1", ()))
    row["decl_n2"] = "/".join(str(v) for v in d.get("n2", ()))
    row["decl_why"] = d.get("why", "")
    srch = r.get("searches") or []
    row["search_status"] = "/".join(str(e.get("status")) for e in srch)
    row["search_dropped"] = any(bool(e.get("dropped")) for e in srch)
    f = r.get("final") or {}
    row["final_ok"] = f.get("ok", "")
    row["final_why"] = f.get("why", "")
    a = r.get("after_hold") or {}
    row["after_hold_ok"] = a.get("ok", "")
    if "error" in r:
        row["reason"] = "error"
    return row


def write_outputs(out: Path, results: list[dict[str, Any]], meta: dict[str, Any]) -> dict:
    """trials.csv, summary.json, summary.md and residuals.png in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    with (out / "trials.csv").open("w", newline="", encoding="utf-8") as fh:
        wr = csv.DictWriter(fh, fieldnames=list(_CSV_FIELDS))
        wr.writeheader()
        for r in results:
            wr.writerow(_csv_row(r))
    summary = summarise(results)
    summary.update(meta)
    (out / "summary.json").write_text(json_text(summary, indent=2, sort_keys=True) + "\n")
    lines = [
        f"# Stage 1 — {meta.get('set')} ({meta.get('drive')})",
        "",
        "| metric | value |",
        "|---|---|",
    ]
    for key in (
        "n_trials",
        "success_rate",
        "false_reached_rate",
        "declaration_agreement_rate",
        "time_mean_s",
        "time_std_s",
        "time_min_s",
        "time_max_s",
        "search_time_mean_s",
        "search_share",
        "n_landed_on_face",
        "n_landed_on_face_success",
        "peak_force_n",
        "peak_force_true_n",
        "single_peg_first_contact",
        "single_peg_first_contact_success",
    ):
        v = summary.get(key)
        lines.append(f"| {key} | {v:.4g} |" if isinstance(v, float) else f"| {key} | {v} |")
    lines += ["", "Failures by reason: " + json.dumps(summary["reasons"], sort_keys=True), ""]
    fails = [r for r in results if r.get("reason") != "ok"]
    if fails:
        lines += [
            "| id | reason | θ [°] | e_x [°] | e_z [°] | detail |",
            "|---|---|---|---|---|---|",
        ]
        for r in fails:
            d = (r.get("at_declaration") or r.get("final") or {}).get("why", "")
            lines.append(
                f"| {r['id']} | {r.get('reason', 'error')} | {r.get('tilt_deg', 0):.1f} | "
                f"{r.get('rot_x_deg', 0):.2f} | {r.get('rot_z_deg', 0):.2f} | "
                f"{d or r.get('outcome_message', '') or r.get('error', '')} |"
            )
    (out / "summary.md").write_text("\n".join(lines) + "\n")
    plot_traces(out / "residuals.png", [r for r in results if r.get("trace")])
    return summary


def plot_traces(path: Path, results: list[dict[str, Any]]) -> None:
    """Out-of-plane residuals (measured) and angles/offset (truth) over time."""
    if not results:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for r in results[:6]:
        tr = r["trace"]
        t = np.asarray(tr["t"])
        lab = f"θ={r['tilt_deg']:.0f}° e=({r['rot_x_deg']:.1f}°, {r['rot_z_deg']:.1f}°)"
        axes[0, 0].plot(t, tr["f_y"], label=lab)
        axes[1, 0].plot(t, tr["m_x"])
        axes[2, 0].plot(t, tr["m_z"])
        axes[0, 1].plot(t, tr["ang_x"])
        axes[1, 1].plot(t, tr["ang_z"])
        axes[2, 1].plot(t, tr["lat"])
        for ax in axes.flat:
            if r.get("t_reached_s") is not None:
                ax.axvline(r["t_reached_s"], ls=":", lw=0.8, color="k")
    axes[0, 0].set_ylabel("f_y filtered [N]")
    axes[1, 0].set_ylabel("m_x about pivot [N·m]")
    axes[2, 0].set_ylabel("m_z about pivot [N·m]")
    axes[0, 1].set_ylabel("true α (about X_p) [°]")
    axes[1, 1].set_ylabel("true γ (about Z_p) [°]")
    axes[2, 1].set_ylabel("true y of O_p in {h} [mm]")
    for ax in axes[2]:
        ax.set_xlabel("t [s]")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    axes[1, 1].axhspan(-0.3, 0.3, color="g", alpha=0.1)
    axes[0, 1].axhspan(-0.3, 0.3, color="g", alpha=0.1)
    axes[2, 1].axhspan(-0.1, 0.1, color="g", alpha=0.1)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "Stage 1: measured residuals (left) and true out-of-plane error (right); dotted = declared"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -- CLI ---------------------------------------------------------------------------------------


def add_spread_arguments(parser: argparse.ArgumentParser) -> None:
    """The honest protocol's flags (shared by ``experiment stage1`` and ``pipeline``)."""
    d = TruthSpread()
    parser.add_argument(
        "--tilt-spread",
        type=float,
        default=d.tilt_deg,
        help=f"δ: true θ = θ₀ + U(−δ, δ), θ₀ the middle of the set's range [deg] "
        f"(default {d.tilt_deg:g})",
    )
    parser.add_argument(
        "--scenario",
        default=None,
        choices=list(SEED004_SCENARIOS),
        help="one of seed 004's hole-pose scenarios instead of the honest ±2 mm, ±3° "
        "(default none)",
    )
    parser.add_argument(
        "--search",
        default="directed",
        choices=list(PATTERNS),
        help="stage 1's top-face search pattern (default directed; spiral = seed 004's baseline)",
    )


def spread_from_args(args: argparse.Namespace) -> TruthSpread:
    if args.scenario is not None:
        return seed004_spread(args.scenario, tilt_deg=args.tilt_spread)
    return TruthSpread(tilt_deg=args.tilt_spread)


#: what one set's run writes in its folder
OUTPUTS = (
    "results.jsonl",
    "settings.json",
    "trials.csv",
    "summary.json",
    "summary.md",
    "residuals.png",
)
#: the headline numbers of the final JSON line
HEADLINE = (
    "n_trials",
    "success_rate",
    "false_reached_rate",
    "declaration_agreement_rate",
    "time_mean_s",
    "search_time_mean_s",
    "peak_force_n",
    "reasons",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_sets_argument(
        parser,
        default=["Q1"],
        alias=True,
        what="several write one folder each, <out>/<set>/",
    )
    parser.add_argument("--trials", type=int, default=100, help="trials per set (default 100)")
    parser.add_argument(
        "--out",
        required=True,
        help="output folder (resumable): the set's, or holding <set>/ for several sets",
    )
    parser.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    parser.add_argument("--processes", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the draws (default 0)")
    parser.add_argument(
        "--ideal-sensor", action="store_true", help="turn sensor noise off (default: noise on)"
    )
    parser.add_argument(
        "--budget", type=float, default=45.0, help="time budget per trial [s] (default 45)"
    )
    parser.add_argument(
        "--controller",
        default="{}",
        help="JSON object overriding ContactAdjustmentConfig fields, e.g. "
        "'{\"press_down_n\": 3}' (default {}: none)",
    )
    add_spread_arguments(parser)
    add_force_new_argument(parser)
    add_scheduler_argument(parser)


def run(args: argparse.Namespace) -> int:
    """Every set of ``--sets`` in turn, each into its folder (:func:`set_folders`)."""
    from multipih._validate import check_int_min, check_positive, check_seed, config_overrides

    # refuse bad arguments, for every set, before anything runs (a bad budget would fail every
    # trial; a bad third set would stop the run after the first two)
    check_int_min("--trials", args.trials, 1)
    check_seed("--seed", args.seed)
    check_positive("--budget", args.budget)
    check_int_min("--processes", args.processes, 1)
    spread = spread_from_args(args)
    controller = config_overrides("--controller", args.controller, ContactAdjustmentConfig)
    SearchConfig(pattern=args.search)
    folders = set_folders("--sets", sets_of(args), args.out)
    for set_name, _ in folders:  # the set's tilt range against its plates (check_tilt_range)
        draw_specs(set_name, 1, args.seed, args.drive, spread, controller=controller)
    line = run_sets(args, folders, _run_set, OUTPUTS, "summary.md")
    print(json_text(line, sort_keys=True))
    return 0


def _run_set(args: argparse.Namespace) -> dict[str, Any]:
    """One set's run (``args.set``, ``args.out``); returns its headline numbers."""
    from multipih._validate import check_int_min, check_positive, check_seed, config_overrides

    # refuse bad arguments before anything runs (a bad budget would fail every trial)
    check_int_min("--trials", args.trials, 1)
    check_seed("--seed", args.seed)
    check_positive("--budget", args.budget)
    spread = spread_from_args(args)
    controller = config_overrides("--controller", args.controller, ContactAdjustmentConfig)
    search = {"pattern": args.search}
    SearchConfig(**search)
    specs = draw_specs(
        args.set,
        args.trials,
        args.seed,
        args.drive,
        spread,
        noise=not args.ideal_sensor,
        controller=controller,
        search=search,
        budget_s=args.budget,
    )
    out = Path(args.out)
    t0 = time.perf_counter()
    settings = {
        "experiment": "stage1",
        "set": args.set,
        "drive": args.drive,
        "seed": args.seed,
        "noise": not args.ideal_sensor,
        "spread": asdict(spread),
        "belief": specs[0]["belief"],
        "controller": asdict(ContactAdjustmentConfig(**controller)),
        "search": asdict(SearchConfig(**search)),
        "budget_s": args.budget,
    }
    results = run_trials(
        stage1_trial,
        specs,
        out,
        processes=args.processes,
        scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
        label=f"stage1 {args.set}",
        settings=settings,
        force_new=args.force_new,
    )
    meta = {
        "set": args.set,
        "drive": args.drive,
        "seed": args.seed,
        "sensor": "ideal" if args.ideal_sensor else "SensorConfig()",
        "spread": asdict(spread),
        "scenario": args.scenario or "honest",
        "belief": specs[0]["belief"],
        "search": asdict(SearchConfig(**search)),
        "criteria": asdict(Stage1Criteria()),
        "controller": asdict(ContactAdjustmentConfig(**controller)),
        "budget_s": args.budget,
        # a resumed run's call is short: the trials' own wall times say what the run cost
        "wall_s_this_call": time.perf_counter() - t0,
        "trial_wall_s_sum": float(sum(float(r.get("wall_s", 0.0)) for r in results)),
    }
    summary = write_outputs(out, results, meta)
    return {k: summary[k] for k in HEADLINE}
