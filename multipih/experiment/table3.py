"""Table III: methods A–E of the stage-3 insertion on sets Q1–Q3 (the paper's protocol).

``multipih experiment table3 --sets Q1 Q2 Q3 --methods A B C D E --trials 40 --out DIR``

Per set: load the demonstrations (``demos/<set>.npz``; recorded if absent), fit the GMM on
ξ = (f_x, f_z, m_y, ω_y) with K by BIC, GMR, K-means grouping into 3 and S; write
``gmm_<set>.md`` (the paper's Table II form), ``gmm_<set>.npz`` and the plots. Then run every
(method, trial) with ``run_trials`` (parallel, resumable): trial i of a set starts from the same
state for every method (paired seeds) — residual tilt |θ| ~ U[0°, 10°] with a random sign (θ > 0
lifts the inner pegs; both signs, as the paper's ±θ demonstrations), offset along X_p
~ U[−0.5, 0.5] mm — with the sensor noise on (``SensorConfig()``). The start height clears the
worst residual tilt of the protocol (the cell knows its tolerance after stage 2, not the true
tilt). A trial ends when the controller's measured completion rule
(:mod:`multipih.control.completion`) declares the insertion complete; it succeeds when the
simulator then has every peg at full depth (a claim short of it is a ``false_completion``).
Times are simulated seconds from the start state to the claim; ``full_depth_t_s`` is the
truth's.
Outputs: ``table3.md``, ``table3.csv``, ``summary.json``, ``results.jsonl`` (per trial), PNGs.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from multipih.control.completion import CompletionConfig, CompletionDetector
from multipih.control.insertion import (
    BRANCH_GMR,
    BRANCH_IMC,
    BRANCH_SAMPLE,
    METHODS,
    InsertionController,
)
from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.demonstrations import (
    DemoSet,
    TeacherConfig,
    contact_window_m,
    fit_mask,
    insertion_config,
    load_demos,
    pivot_pbar_m,
    record_demos,
    save_demos,
    stage3_start,
    used_demos,
)
from multipih.experiment.options import (
    add_sets_argument,
    check_sets,
    existing,
    json_text,
    print_report,
)
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
    settings_from_args,
)
from multipih.geometry import PegHoleSet, load_set
from multipih.learning import (
    GMR,
    GaussianMixtureModel,
    GroupingConfig,
    fit_gmm,
    select_compliant_set,
)
from multipih.learning.cache import FitCache, default_cache_dir
from multipih.model import SceneConfig
from multipih.monitoring.jam import JamConfig, JamDetector
from multipih.sim import SensorConfig, Sim, SimConfig
from multipih.strategy import JamGuard

__all__ = [
    "PAPER",
    "add_arguments",
    "fit_demos",
    "fit_set",
    "run",
    "summarise",
    "trial",
    "trial_specs",
]

# The paper's Table III: (successes, ATC, SDTC, MTC) per set and method.
PAPER: dict[str, dict[str, tuple[int, float, float, float]]] = {
    "Q1": {
        "A": (18, 45.65, 8.73, 28.39),
        "B": (29, 30.49, 10.45, 17.51),
        "C": (34, 35.38, 14.56, 19.55),
        "D": (39, 25.41, 11.23, 15.55),
        "E": (40, 19.52, 4.46, 13.54),
    },
    "Q2": {
        "A": (22, 20.24, 4.30, 14.89),
        "B": (28, 18.44, 4.33, 12.14),
        "C": (35, 17.45, 6.60, 10.42),
        "D": (40, 17.83, 3.50, 11.40),
        "E": (40, 12.56, 3.36, 8.53),
    },
    "Q3": {
        "A": (17, 30.47, 7.33, 23.94),
        "B": (30, 28.78, 4.36, 19.91),
        "C": (32, 26.57, 5.44, 20.67),
        "D": (37, 24.90, 5.13, 18.59),
        "E": (40, 22.15, 3.88, 18.9),
    },
}

DEMOS_DIR = Path(__file__).resolve().parents[2] / "demos"
MAX_DEPTH_FOR_FIT_M = math.inf  # fit on the whole insertion (the slide-in teaches ω_y ≈ 0)
FIT_EVERY = 4  # of the recorded samples (every 5th step, 100 Hz), fit every 4th (25 Hz)
K_RANGE = range(1, 11)
# K-means on standardised centres: ω_y [rad/s] and m_y [N·m] are 2-3 orders of magnitude smaller
# than the forces [N] here, so raw centres would be grouped by f_z alone; weighted by the priors,
# so that components fitted to a few transient samples (π ~ 1e-4) do not set the scale.
GROUPING = GroupingConfig(standardize=True, weight_by_prior=True)


#: what a run writes in its folder, and per set
OUTPUTS = ("results.jsonl", "settings.json", "summary.json", "table3.csv", "table3.md")
SET_OUTPUTS = ("gmm_{}.md", "gmm_{}.npz", "fig_{}.png", "bic_{}.png")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_force_new_argument(parser)
    add_scheduler_argument(parser)
    add_sets_argument(parser, default=["Q1", "Q2", "Q3"], what="all in the one --out")
    parser.add_argument(
        "--methods",
        nargs="+",
        default=list(METHODS),
        choices=list(METHODS),
        help=f"stage-3 methods (default {' '.join(METHODS)})",
    )
    parser.add_argument(
        "--trials", type=int, default=40, help="trials per set and method (default 40)"
    )
    parser.add_argument("--out", type=Path, required=True, help="output folder (resumable)")
    parser.add_argument(
        "--drive", choices=["ur5e", "wrist"], default="ur5e", help="robot drive (default ur5e)"
    )
    parser.add_argument("--processes", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument(
        "--demos",
        type=Path,
        default=DEMOS_DIR,
        help="folder of <set>.npz demonstrations, recorded there if absent (default %(default)s)",
    )
    parser.add_argument(
        "--time-limit", type=float, default=30.0, help="time limit per trial [s] (default 30)"
    )
    parser.add_argument(
        "--tilt-max-deg",
        type=float,
        default=10.0,
        help="residual tilt |θ| ~ U[0, this] with a random sign [deg] (default 10)",
    )
    parser.add_argument(
        "--offset-max-mm",
        type=float,
        default=0.5,
        help="X offset ~ U[-this, this] [mm] (default 0.5)",
    )
    parser.add_argument(
        "--seed", type=int, default=2026, help="seed of the starts and the fit (default 2026)"
    )
    parser.add_argument("--segments", type=int, default=16, help="boxes per hole ring (default 16)")
    parser.add_argument(
        "--chamfer-mm",
        type=float,
        default=0.5,
        help="hole-entry chamfer replacing the spec's 0 [mm]; the demos must match (default 0.5)",
    )
    parser.add_argument(
        "--jam",
        action="store_true",
        help="jam detection: back off when the plate presses without going down, short of the "
        "bottom (the strategy's JamConfig() rule without a monitor; multipih.monitoring.jam) "
        "(default: off)",
    )
    parser.add_argument(
        "--fit-cache",
        type=Path,
        default=None,
        help="folder of cached GMM fits (the same demonstrations and seed fit once; default "
        "$MULTIPIH_CACHE_DIR or ~/.cache/multipih)",
    )
    parser.add_argument(
        "--no-fit-cache",
        action="store_true",
        help="fit the GMMs afresh and do not store them",
    )


# -- learning -----------------------------------------------------------------------------


def fit_demos(
    demos: DemoSet, seed: int, cache: FitCache | None = None
) -> tuple[Any, Any, np.ndarray, np.ndarray]:
    """The GMM (K by BIC) and the compliant set S of a set of demonstrations.

    ``cache``: take the fit from it when it holds the same samples and settings (the same
    numbers: the fit is deterministic for its seed), and keep it there otherwise.

    Returns:
        (the :class:`~multipih.learning.GMMFit`, the grouping, the mask of the recorded steps
        used (:func:`~multipih.experiment.demonstrations.fit_mask`), the samples fitted).
    """
    keep = (demos.depth_min_m < MAX_DEPTH_FOR_FIT_M) & fit_mask(demos)
    xi = demos.xi[keep][::FIT_EVERY]
    if cache is None:
        fit = fit_gmm(xi, k_range=K_RANGE, rng=seed, n_init=2)
    else:
        fit, _ = cache.fit(xi, rng=seed, k_range=K_RANGE, n_init=2)
    groups = select_compliant_set(fit, GROUPING)
    return fit, groups, keep, xi


def fit_set(
    demos_path: Path,
    set_name: str,
    out: Path,
    seed: int,
    chamfer_mm: float | None = None,
    teacher: TeacherConfig | None = None,
    n_segments: int = 16,
    drive: str = "ur5e",
    cache: FitCache | None = None,
) -> dict[str, Any]:
    """Fit the GMM (K by BIC), group, write gmm_<set>.npz/.md and plots; return a summary.

    The demonstrations are read from ``demos_path``, or recorded there (on ``drive``) if absent.

    Raises:
        DataFormatError: If the demonstrations were made on another chamfer or pivot.
    """
    ps = peg_set_for(set_name, chamfer_mm)
    if demos_path.is_file():
        demos = load_demos(demos_path)
    else:
        demos = record_demos(
            ps, teacher or TeacherConfig(), drive=drive, seed=seed, n_segments=n_segments
        )
        demos_path.parent.mkdir(parents=True, exist_ok=True)
        save_demos(demos, demos_path)
    pivot = pivot_pbar_m(ps)
    if (
        abs(demos.chamfer_mm - ps.chamfer_mm) > 1e-9
        or not np.allclose(demos.pivot_pbar_m, pivot)
        or demos.n_segments != n_segments
    ):
        raise DataFormatError(
            f"{demos_path}: demonstrations made with chamfer {demos.chamfer_mm} mm, pivot "
            f"{demos.pivot_pbar_m}, {demos.n_segments} ring segments; this run uses "
            f"{ps.chamfer_mm} mm, {pivot}, {n_segments}"
        )
    t0 = time.perf_counter()
    fit, groups, keep, xi = fit_demos(demos, seed, cache)
    t_fit = time.perf_counter() - t0
    model_path = out / f"gmm_{set_name}.npz"
    fit.model.save(model_path)
    _write_table2(out / f"gmm_{set_name}.md", set_name, fit, groups, xi.shape[0], demos)
    _plot_set(out / f"fig_{set_name}.png", set_name, demos, keep, fit, groups)
    return {
        "model": str(model_path),
        "S": groups.S.tolist(),
        "K": fit.k,
        "k_values": fit.k_values.tolist(),
        "bic": fit.bic.tolist(),
        "n_samples": int(xi.shape[0]),
        "n_demos": demos.n_demos,
        "demos_success": int(demos.success.sum()),
        "labels": groups.labels.tolist(),
        "unanimous": groups.unanimous,
        "fit_wall_s": t_fit,
    }


def _write_table2(path: Path, set_name: str, fit: Any, groups: Any, n: int, demos: Any) -> None:
    m = fit.model
    teacher = demos.driver == "teacher"
    used = used_demos(demos)
    n_teacher = int(teacher.sum())
    n_teacher_ok = int((teacher & used).sum())
    n_corr_used = int((~teacher & used).sum())
    lines = [
        f"# GMM of set {set_name} (the form of the paper's Table II)",
        "",
        f"{demos.n_demos} demonstrations ({', '.join(sorted(set(demos.pattern.tolist())))}): "
        f"{n_teacher} by the teacher ({n_teacher_ok} succeeded and are used) and "
        f"{demos.n_demos - n_teacher} corrections (the skill drives, the teacher labels ω_y; "
        f"{n_corr_used} used: all but those stopped for force), "
        f"{n} samples of ξ = (f_x [N], f_z [N], m_y [N·m], ω_y [rad/s]) in the constrained "
        f"space and the slide-in (every 4th recorded step of those used). K = {fit.k} by BIC.",
        "",
        "| G | prior π | μ f_x [N] | μ f_z [N] | μ m_y [N·m] | μ ω_y [rad/s] | group | in S |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for k in range(m.n_components):
        mu = m.means[k]
        lines.append(
            f"| G{k + 1} | {m.weights[k]:.3f} | {mu[0]:.3f} | {mu[1]:.3f} | {mu[2]:.4f} | "
            f"{mu[3]:.2e} | {int(groups.labels[k]) + 1} | {'yes' if k in groups.S else ''} |"
        )
    lines += [
        "",
        f"S = {{{', '.join(f'G{k + 1}' for k in groups.S)}}} (group {groups.compliant_group + 1}; "
        f"smallest |μ_fx| and |μ_ωy| at once: {groups.unanimous}).",
        "",
        "BIC curve:",
        "",
        "| K | " + " | ".join(str(int(k)) for k in fit.k_values) + " |",
        "|---|" + "---|" * len(fit.k_values),
        "| BIC | " + " | ".join(f"{b:.0f}" for b in fit.bic) + " |",
        "",
    ]
    path.write_text("\n".join(lines), encoding="utf-8")


def _ellipse(ax: Any, mean: np.ndarray, cov: np.ndarray, **kw: Any) -> None:
    from matplotlib.patches import Ellipse

    vals, vecs = np.linalg.eigh(cov)
    ang = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
    w, h = 2 * 2.0 * np.sqrt(np.maximum(vals[::-1], 0))
    ax.add_patch(Ellipse(tuple(mean), w, h, angle=ang, fill=False, **kw))


def _plot_set(
    path: Path, set_name: str, demos: Any, keep: np.ndarray, fit: Any, groups: Any
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    colors = {"large_pos": "tab:red", "large_neg": "tab:blue", "small": "tab:green"}
    xi = demos.xi
    # top row: demonstration data (Figs. 12-13 style)
    ax = axes[0, 0]
    for j in range(demos.n_demos):
        sel = (demos.demo == j) & keep
        ax.plot(
            demos.t_s[sel],
            np.degrees(demos.theta_true_rad[sel]),
            color=colors[demos.pattern[j]],
            lw=1,
        )
    ax.set_xlabel("t [s]")
    ax.set_ylabel("true tilt θ [°]")
    ax.set_title(f"{set_name}: demonstrations (teacher's θ)")
    for col, (ax, (i, name)) in enumerate(
        zip(axes[0, 1:], [(0, "f_x [N]"), (2, "m_y [N·m]")], strict=True)
    ):
        del col
        for pat, c in colors.items():
            sel = keep & np.isin(demos.demo, np.flatnonzero(demos.pattern == pat))
            ax.scatter(xi[sel, i], xi[sel, 3], s=2, color=c, alpha=0.3, label=pat)
        ax.set_xlabel(name)
        ax.set_ylabel("ω_y [rad/s]")
        ax.legend(markerscale=5, fontsize=8)
        ax.set_title("demonstration data ξ")
    # bottom row: 2-D Gaussians with S marked (Figs. 14-15 style)
    m = fit.model
    pairs = [
        (0, 3, "f_x [N]", "ω_y [rad/s]"),
        (2, 3, "m_y [N·m]", "ω_y [rad/s]"),
        (0, 2, "f_x [N]", "m_y [N·m]"),
    ]
    for col, (ax, (i, j, xl, yl)) in enumerate(zip(axes[1], pairs, strict=True)):
        ax.scatter(xi[keep, i], xi[keep, j], s=1, color="0.8")
        for k in range(m.n_components):
            inS = k in groups.S
            sub = np.ix_([i, j], [i, j])
            _ellipse(
                ax,
                m.means[k, [i, j]],
                m.covariances[k][sub],
                color="tab:orange" if inS else "tab:purple",
                lw=2.5 if inS else 1.2,
            )
            ax.annotate(
                f"G{k + 1}",
                m.means[k, [i, j]],
                fontsize=8,
                color="tab:orange" if inS else "tab:purple",
            )
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        if col == 0:  # one title for the row: three copies overlap
            ax.set_title(
                f"K = {fit.k} Gaussians (2σ); S (orange) = {[f'G{k + 1}' for k in groups.S]}",
                loc="left",
            )
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(fit.k_values, fit.bic, "o-")
    ax.axvline(fit.k, color="0.6", ls="--")
    ax.set_xlabel("K")
    ax.set_ylabel("BIC")
    ax.set_title(f"{set_name}: BIC, K = {fit.k}")
    fig.tight_layout()
    fig.savefig(path.with_name(f"bic_{set_name}.png"), dpi=90)
    plt.close(fig)


# -- trials ---------------------------------------------------------------------------------

_CACHE: dict[Any, Any] = {}


def peg_set_for(set_name: str, chamfer_mm: float | None) -> PegHoleSet:
    """The set's spec, with the hole-entry chamfer replaced when ``chamfer_mm`` is given."""
    ps = load_set(set_name)
    return ps if chamfer_mm is None else dataclasses.replace(ps, chamfer_mm=float(chamfer_mm))


def _sim(
    set_name: str, drive: str, time_limit_s: float, chamfer_mm: float | None, n_segments: int
) -> Sim:
    key = ("sim", set_name, drive, time_limit_s, chamfer_mm, n_segments)
    if key not in _CACHE:
        _CACHE[key] = Sim(
            peg_set_for(set_name, chamfer_mm),
            SceneConfig(drive=drive, n_segments=n_segments),
            SimConfig(time_limit_s=time_limit_s, stop_on_success=False),
            SensorConfig(),
        )
    sim: Sim = _CACHE[key]
    return sim


def _gmr(model_path: str) -> GMR:
    key = ("gmr", model_path)
    if key not in _CACHE:
        _CACHE[key] = GMR(GaussianMixtureModel.load(model_path))
    gmr: GMR = _CACHE[key]
    return gmr


def trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One insertion from the stage-3 start (a module-level function for ``run_trials``)."""
    sim = _sim(
        spec["set"], spec["drive"], spec["time_limit_s"], spec["chamfer_mm"], spec["n_segments"]
    )
    ps = sim.peg_set
    # pivot: the tips' centroid; the height clears the worst residual tilt of the protocol (a
    # cell after stage 2 knows its tolerance, not the true tilt)
    dev = stage3_start(
        ps, spec["tilt_rad"], spec["offset_x_m"], clear_tilt_rad=spec["clear_tilt_rad"]
    )
    obs = sim.reset(seed=spec["sim_seed"], deviation=dev)
    cfg = insertion_config(
        ps,
        spec["method"],
        spec["ctrl_seed"],
        contact_within_m=contact_window_m(ps, spec["clear_tilt_rad"]),
    )
    ctrl = InsertionController(cfg, _gmr(spec["model"]), spec["S"])
    ctrl.reset(obs)
    # the controller's own completion rule ends the trial; the truth scores the claim
    done = CompletionDetector(CompletionConfig(), sim.info.T_world_h, sim.dt_s)
    guard = (
        JamGuard(JamDetector(JamConfig(), sim.info.T_world_h, sim.dt_s, ps.peg_length_m))
        if spec.get("jam")
        else None
    )
    while not sim.done:
        if done.update(obs, float(obs.wrench_pbar[2])):
            sim.declare_inserted("declared inserted (completion rule)")
            break
        if guard is not None:
            guard.watch(obs, float(obs.wrench_pbar[2]), ctrl)
        obs = sim.step(ctrl.step(obs))
    out = sim.outcome
    log = ctrl.log
    gt = sim.ground_truth()
    row = {
        "set": spec["set"],
        "method": spec["method"],
        "trial": spec["trial"],
        "tilt_deg": math.degrees(spec["tilt_rad"]),
        "offset_mm": spec["offset_x_m"] * 1e3,
        "outcome": out.kind.value,
        "message": out.message,
        "success": out.success,
        "t_s": out.t_s,
        "full_depth_t_s": math.nan if sim.full_depth_t_s is None else sim.full_depth_t_s,
        "depth_min_mm": float(gt.peg_depth_m.min()) * 1e3,
        "frac_gmr": log.branch_fraction(BRANCH_GMR) + log.branch_fraction(BRANCH_SAMPLE),
        "frac_imc": log.branch_fraction(BRANCH_IMC),
        # s_p is NaN where the regressor did not run (method A, the free-space approach)
        "sp_mean": _finite_mean(log.s_p),
        "steps": log.n_steps,
    }
    if guard is not None:
        row["jam_backoffs"] = guard.backoffs
    return row


def _finite_mean(a: np.ndarray) -> float:
    """The mean of the finite entries; NaN if there are none (no warning)."""
    ok = np.isfinite(a)
    return float(a[ok].mean()) if ok.any() else float("nan")


def trial_specs(
    set_name: str, methods: list[str], n_trials: int, model: str, S: list[int], args: Any
) -> list[dict[str, Any]]:
    """Paired specs: trial i has the same start (and seeds) for every method."""
    root = np.random.SeedSequence([int(args.seed), sum(ord(c) for c in set_name)])
    specs = []
    for i, ss in enumerate(root.spawn(n_trials)):
        rng = np.random.default_rng(ss)
        mag = math.radians(rng.uniform(0.0, args.tilt_max_deg))
        sign = 1.0 if rng.random() < 0.5 else -1.0
        offset = rng.uniform(-args.offset_max_mm, args.offset_max_mm) * 1e-3
        sim_seed, ctrl_seed = (int(v) for v in rng.integers(0, 2**31 - 1, size=2))
        for method in methods:
            specs.append(
                {
                    "id": f"{set_name}-{method}-{i:03d}",
                    "set": set_name,
                    "method": method,
                    "trial": i,
                    "tilt_rad": sign * mag,
                    "clear_tilt_rad": math.radians(args.tilt_max_deg),
                    "offset_x_m": offset,
                    "sim_seed": sim_seed,
                    "ctrl_seed": ctrl_seed,
                    "model": model,
                    "S": S,
                    "drive": args.drive,
                    "time_limit_s": float(args.time_limit),
                    "chamfer_mm": args.chamfer_mm,
                    "n_segments": args.segments,
                    **({"jam": True} if getattr(args, "jam", False) else {}),
                }
            )
    return specs


# -- tables ---------------------------------------------------------------------------------


def summarise(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (set, method): successes, trials, ATC, SDTC, MTC and the paper's values."""
    rows: list[dict[str, Any]] = []
    keys = sorted({(r["set"], r["method"]) for r in results if "set" in r})
    for set_name, method in keys:
        rs = [r for r in results if r.get("set") == set_name and r.get("method") == method]
        ok = [r["t_s"] for r in rs if r.get("success")]
        n_err = sum(1 for r in rs if "error" in r)
        kinds: dict[str, int] = {}
        for r in rs:
            kinds[r.get("outcome", "error")] = kinds.get(r.get("outcome", "error"), 0) + 1
        paper = PAPER.get(set_name, {}).get(method)
        rows.append(
            {
                "set": set_name,
                "method": method,
                "successes": len(ok),
                "trials": len(rs),
                "atc_s": float(np.mean(ok)) if ok else float("nan"),
                "sdtc_s": float(np.std(ok, ddof=1)) if len(ok) > 1 else float("nan"),
                "mtc_s": float(np.min(ok)) if ok else float("nan"),
                "paper_successes": paper[0] if paper else None,
                "paper_trials": 40 if paper else None,
                "paper_atc_s": paper[1] if paper else None,
                "paper_sdtc_s": paper[2] if paper else None,
                "paper_mtc_s": paper[3] if paper else None,
                "errors": n_err,
                "outcomes": kinds,
                "frac_gmr_mean": float(np.mean([r.get("frac_gmr", np.nan) for r in rs])),
            }
        )
        if any("jam_backoffs" in r for r in rs):  # --jam: back-offs, the trials with one
            backed = [r for r in rs if int(r.get("jam_backoffs", 0)) > 0]
            rows[-1]["jam_backoffs"] = sum(int(r.get("jam_backoffs", 0)) for r in rs)
            rows[-1]["jam_trials"] = len(backed)
            rows[-1]["jam_trials_inserted"] = sum(1 for r in backed if r.get("success"))
    return rows


def _f(v: Any, fmt: str = "{:.2f}") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return fmt.format(v)


def _write_tables(out: Path, rows: list[dict[str, Any]], meta: dict[str, Any]) -> None:
    cols = [
        "set",
        "method",
        "successes",
        "trials",
        "atc_s",
        "sdtc_s",
        "mtc_s",
        "paper_successes",
        "paper_trials",
        "paper_atc_s",
        "paper_sdtc_s",
        "paper_mtc_s",
        "errors",
    ]
    with (out / "table3.csv").open("w", newline="", encoding="utf-8") as fh:
        wr = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        wr.writeheader()
        for r in rows:
            wr.writerow({k: ("" if r[k] is None else r[k]) for k in cols})
    lines = [
        "# Table III in simulation (ours / the paper's)",
        "",
        f"Drive `{meta['drive']}`, sensor noise on, residual tilt ±U[0°, {meta['tilt_max_deg']}°], "
        f"offset U[−{meta['offset_max_mm']}, {meta['offset_max_mm']}] mm along X_p, time limit "
        f"{meta['time_limit_s']} s, hole chamfer {meta['chamfer_mm']} mm, rotation pivot at the "
        "peg tips' centroid, paired starts. Times are **simulated** seconds (successes only); "
        "each cell reads `ours / paper`.",
        "",
    ]
    sets = sorted({r["set"] for r in rows})
    methods = sorted({r["method"] for r in rows})
    for label, key, pkey, fmt in (
        ("SR", "successes", "paper_successes", None),
        ("ATC (s)", "atc_s", "paper_atc_s", "{:.2f}"),
        ("SDTC (s)", "sdtc_s", "paper_sdtc_s", "{:.2f}"),
        ("MTC (s)", "mtc_s", "paper_mtc_s", "{:.2f}"),
    ):
        lines.append(f"| {label} | " + " | ".join(methods) + " |")
        lines.append("|---|" + "---|" * len(methods))
        for s in sets:
            cells = []
            for mth in methods:
                found = [x for x in rows if x["set"] == s and x["method"] == mth]
                if not found:
                    cells.append("")
                    continue
                r = found[0]
                if fmt is None:
                    p = f"{r[pkey]}/40" if r[pkey] is not None else "–"
                    cells.append(f"{r['successes']}/{r['trials']} / {p}")
                else:
                    cells.append(f"{_f(r[key], fmt)} / {_f(r[pkey], fmt)}")
            lines.append(f"| {s} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(
        "Outcomes per cell: "
        + "; ".join(f"{r['set']}-{r['method']}: {r['outcomes']}" for r in rows)
    )
    lines.append("")
    jam = [r for r in rows if "jam_backoffs" in r]
    if jam:
        lines.append(
            "Jam detection (`--jam`): back-offs, the trials with one, and of those the trials "
            "inserted: "
            + "; ".join(
                f"{r['set']}-{r['method']}: {r['jam_backoffs']}, {r['jam_trials']}, "
                f"{r['jam_trials_inserted']}"
                for r in jam
            )
        )
        lines.append("")
    (out / "table3.md").write_text("\n".join(lines), encoding="utf-8")


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_int_min, check_nonneg, check_positive, check_seed

    # refuse bad arguments before anything runs (the fits take minutes)
    check_int_min("--trials", args.trials, 1)
    check_seed("--seed", args.seed)
    check_int_min("--processes", args.processes, 1)
    check_positive("--time-limit", args.time_limit)
    check_nonneg("--tilt-max-deg", args.tilt_max_deg)
    check_nonneg("--offset-max-mm", args.offset_max_mm)
    check_int_min("--segments", args.segments, 8)
    if args.segments > 256:
        raise ConfigError(f"--segments: expected an int in [8, 256], got {args.segments!r}")
    if args.chamfer_mm is not None:
        check_nonneg("--chamfer-mm", args.chamfer_mm)
    args.sets = check_sets("--sets", args.sets)
    args.methods = check_sets("--methods", args.methods, what=f"methods ({', '.join(METHODS)})")
    for set_name in args.sets:
        load_set(set_name)
    recorded = [  # demonstrations this run will record (absent now)
        Path(args.demos) / f"{s}.npz"
        for s in args.sets
        if not (Path(args.demos) / f"{s}.npz").is_file()
    ]
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    cache = (
        None
        if getattr(args, "no_fit_cache", False)
        else FitCache(
            Path(args.fit_cache) if getattr(args, "fit_cache", None) else default_cache_dir()
        )
    )
    t0 = time.perf_counter()
    learned: dict[str, Any] = {}
    specs: list[dict[str, Any]] = []
    for set_name in args.sets:
        info = fit_set(
            Path(args.demos) / f"{set_name}.npz",
            set_name,
            out,
            args.seed,
            args.chamfer_mm,
            n_segments=args.segments,
            drive=args.drive,
            cache=cache,
        )
        print(f"table3: GMM of {set_name}: K = {info['K']}, {info['fit_wall_s']:.1f} s", flush=True)
        learned[set_name] = info
        specs += trial_specs(
            set_name, list(args.methods), args.trials, info["model"], info["S"], args
        )
    t_fit = time.perf_counter() - t0
    results = run_trials(
        trial,
        specs,
        out,
        processes=args.processes,
        scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
        label=f"table3 ({len(args.sets)} sets × {len(args.methods)} methods × "
        f"{args.trials} trials)",
        # where the fits are cached does not change them
        settings={
            "experiment": "table3",
            # without --jam the settings are those of a run before the option existed
            **settings_from_args(args, exclude=("fit_cache", "no_fit_cache", "jam")),
            **({"jam": dataclasses.asdict(JamConfig())} if getattr(args, "jam", False) else {}),
        },
        force_new=getattr(args, "force_new", False),
    )
    rows = summarise(results)
    meta = {
        "drive": args.drive,
        "tilt_max_deg": args.tilt_max_deg,
        "offset_max_mm": args.offset_max_mm,
        "time_limit_s": args.time_limit,
        "trials": args.trials,
        "sets": list(args.sets),
        "methods": list(args.methods),
        "processes": args.processes,
        "seed": args.seed,
        "chamfer_mm": args.chamfer_mm,
        "n_segments": args.segments,
        "pivot": "tips_centroid",
    }
    _write_tables(out, rows, meta)
    wall = time.perf_counter() - t0
    summary = {"meta": meta, "learning": learned, "rows": rows, "wall_s": wall, "fit_wall_s": t_fit}
    (out / "summary.json").write_text(json_text(summary, indent=2, default=str), encoding="utf-8")
    files = existing(out, [*OUTPUTS, *(f.format(s) for s in args.sets for f in SET_OUTPUTS)])
    print_report([out / "table3.md"], files + [p for p in recorded if p.is_file()])
    print(f"wall time {wall:.0f} s (fit {t_fit:.0f} s)")
    return 0
