"""Commission a new peg-hole set in one command: everything a part needs, into one skill bundle.

``multipih commission --set part.toml --out DIR`` runs, in order, each step resumable (a step
whose output is in ``DIR`` is not run again; the settings are stored with their hash, and a
resume with other settings or other code is refused, as in the runner):

1. **validate** — the physics self-check (``multipih validate-sim``) with the part's own physics
   (:meth:`~multipih.model.PhysicsOptions.for_set`); a failed check stops the commissioning.
2. **tilt** — the supported grasp-tilt range (the packaged range for Q1–Q3, else
   :func:`multipih.geometry.generate.supported_tilt_range_deg`), checked with
   :func:`~multipih.experiment.stage1.check_tilt_range` over θ₀ ± δ; θ₀ is its middle.
3. **calibration** — stage 2's friction calibration: the paper's 20 presses at known angles over
   the range → μ* (``multipih experiment estimation``, noise on, ±0.01 mm diameters), plus a few
   estimation trials whose θ MAE is reported (``DIR/estimation/``).
4. **demonstrations** — the scripted teacher's stage-3 demonstrations, then the correction rounds
   (DAgger), as ``demos/make_demos.py`` made ``demos/<set>.npz`` (``DIR/demos.npz``).
5. **fit** — the GMM (K by BIC) and the compliant set S (``table3.fit_demos``), written with μ*,
   θ₀ and the spec as the bundle (``DIR/<set>.npz``, ``DIR/<set>.json``,
   :func:`~multipih.experiment.skills.save_skill`).
6. **validation** — N whole honest episodes with the bundle (the pipeline's trial,
   ``DIR/validation/``).

It prints one progress line per step, writes ``DIR/commission.md`` and ``DIR/commission.json``
(every step's figures and wall time; provenance: package version, git revision, seeds) and ends
with ``commission.json`` as one JSON line. ``multipih demo --set part.toml --skill DIR`` and
``multipih experiment pipeline --sets part.toml --skill DIR`` use the bundle.

The packaged Q1–Q3 skills came from the same steps (``experiments/make_skills.py``: the
estimation run's μ*, ``demos/make_demos.py``'s demonstrations, the table3 fit): with
``--estimation-trials 180 --demo-seed 7`` (Q1; 8 for Q2, 9 for Q3) this command runs those
steps with the same settings.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from multipih import __version__
from multipih.exceptions import ConfigError
from multipih.experiment.options import json_text
from multipih.geometry import PegHoleSet, load_set

#: what a commissioning writes in its folder (besides the bundle and the step folders)
REPORT_MD, REPORT_JSON, STATE = "commission.md", "commission.json", "steps.json"
STEPS = ("validate", "tilt", "calibration", "demonstrations", "fit", "validation")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", required=True, help="the part: a spec .toml (or Q1, Q2, Q3)")
    p.add_argument("--out", required=True, help="the bundle's folder (resumable)")
    p.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of every step (default 0)")
    p.add_argument(
        "--calibration",
        type=int,
        default=20,
        help="known-angle calibration presses (default 20, the paper's)",
    )
    p.add_argument(
        "--estimation-trials",
        type=int,
        default=8,
        help="estimation trials reported beside μ* (default 8; the packaged runs: 180)",
    )
    p.add_argument(
        "--demos-per-pattern",
        type=int,
        default=4,
        help="teacher demonstrations per pattern, 3 patterns (default 4)",
    )
    p.add_argument(
        "--corrections", type=int, default=1, help="correction rounds (DAgger) (default 1)"
    )
    p.add_argument(
        "--demo-seed",
        type=int,
        default=None,
        help="seed of the demonstrations (default --seed + 7; make_demos.py used 7, 8, 9)",
    )
    p.add_argument(
        "--demo-chamfer-mm",
        type=float,
        default=0.5,
        help="entry chamfer of the demonstrations' holes (default 0.5, as demos/make_demos.py)",
    )
    p.add_argument("--fit-seed", type=int, default=2026, help="the GMM fit's seed (default 2026)")
    p.add_argument(
        "--validation", type=int, default=10, help="whole validation episodes (default 10)"
    )
    p.add_argument(
        "--processes", type=int, default=None, help="worker processes (default: all cores)"
    )
    p.add_argument(
        "--friction-spread",
        type=float,
        default=0.0,
        metavar="F",
        help="the simulated cell's true μ is the spec's × U(1 − F, 1 + F), drawn from --seed "
        "(default 0: the spec's)",
    )
    p.add_argument(
        "--force-new",
        action="store_true",
        help="start over in a folder made with other settings (old files kept aside)",
    )


def _check_args(args: argparse.Namespace) -> None:
    from multipih._validate import check_int_min, check_nonneg, check_range, check_seed

    check_seed("--seed", args.seed)
    check_int_min("--calibration", args.calibration, 3)
    check_int_min("--estimation-trials", args.estimation_trials, 1)
    check_int_min("--demos-per-pattern", args.demos_per_pattern, 1)
    check_int_min("--corrections", args.corrections, 0)
    if args.demo_seed is not None:
        check_seed("--demo-seed", args.demo_seed)
    check_nonneg("--demo-chamfer-mm", args.demo_chamfer_mm)
    check_seed("--fit-seed", args.fit_seed)
    check_int_min("--validation", args.validation, 0)
    if args.processes is not None:
        check_int_min("--processes", args.processes, 1)
    check_range("--friction-spread", args.friction_spread, 0.0, 0.5)


class _Log:
    """One line per step on stderr (with the elapsed time), the figures kept for the report."""

    def __init__(self, n: int) -> None:
        self.t0 = time.perf_counter()
        self.n = n
        self.i = 0

    def start(self, what: str) -> float:
        self.i += 1
        print(
            f"commission [{self.i}/{self.n}] {what} ({time.perf_counter() - self.t0:.0f} s)",
            file=sys.stderr,
            flush=True,
        )
        return time.perf_counter()

    def done(self, text: str) -> None:
        print(f"    {text}", file=sys.stderr, flush=True)


def _state(out: Path) -> dict[str, Any]:
    f = out / STATE
    return json.loads(f.read_text(encoding="utf-8")) if f.is_file() else {}


def _save_state(out: Path, state: dict[str, Any]) -> None:
    (out / STATE).write_text(json_text(state, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def tilt_range_deg(peg_set: PegHoleSet, tol_deg: float) -> tuple[tuple[float, float], float]:
    """The supported tilt range and θ₀ of a part; refused when θ₀ ± ``tol_deg`` does not fit.

    Q1–Q3 keep their packaged (measured) ranges; any other part gets the geometry's."""
    from multipih.experiment.stage1 import check_tilt_range
    from multipih.geometry.generate import supported_tilt_range_deg
    from multipih.scenario import SUPPORTED_RANGE_DEG

    packaged = _packaged(peg_set)
    rng = SUPPORTED_RANGE_DEG[peg_set.name] if packaged else supported_tilt_range_deg(peg_set)
    if rng is None or rng[1] - rng[0] < 2.0 * tol_deg:
        raise ConfigError(
            f"set {peg_set.name!r}: expected a supported grasp-tilt range at least "
            f"2 × {tol_deg:g}° wide (past the jamming angle arccos(d/D) + 8°, the peg plate "
            f"≥ 1 mm over the hole plate, within 20°–60°), got {rng}: longer pegs or a smaller "
            "peg plate"
        )
    th0 = 0.5 * (rng[0] + rng[1])
    check_tilt_range(peg_set, (th0 - tol_deg, th0 + tol_deg))
    return (float(rng[0]), float(rng[1])), float(th0)


def _packaged(peg_set: PegHoleSet) -> bool:
    from multipih.geometry import builtin_set_names

    if peg_set.name not in builtin_set_names():
        return False
    return load_set(peg_set.name).to_dict() == peg_set.to_dict()


def run(args: argparse.Namespace) -> int:
    from multipih.experiment.runner import check_settings

    _check_args(args)
    peg_set = load_set(args.set)
    out = Path(args.out)
    true_mu = _true_mu(peg_set, args)
    check_settings(out, settings_of(peg_set, args), force_new=args.force_new)
    if args.force_new:  # every step's result goes too (kept aside, like the runner's files)
        stamp = time.strftime("%Y%m%dT%H%M%S")
        for name in (STATE, "estimation", "validation", "demos.npz"):
            if (out / name).exists():
                (out / name).rename(out / f"{name}.{stamp}")
    t_start = time.perf_counter()
    report = commission(peg_set, out, args, true_mu)
    report["wall_s_this_call"] = time.perf_counter() - t_start
    write_report(out, report)
    print((out / REPORT_MD).read_text(encoding="utf-8"))
    print(json_text(report, sort_keys=True))
    return 0 if report["passed"] else 1


def settings_of(peg_set: PegHoleSet, args: argparse.Namespace) -> dict[str, Any]:
    """What a commissioning's results depend on (stored in ``DIR/settings.json``; the number of
    validation episodes is not one: a resume may ask for more)."""
    return {
        "experiment": "commission",
        "spec": peg_set.to_dict(),
        "drive": args.drive,
        "seed": args.seed,
        "calibration": args.calibration,
        "estimation_trials": args.estimation_trials,
        "demos_per_pattern": args.demos_per_pattern,
        "corrections": args.corrections,
        "demo_seed": _demo_seed(args),
        "demo_chamfer_mm": args.demo_chamfer_mm,
        "fit_seed": args.fit_seed,
        "friction_spread": args.friction_spread,
    }


def _set_arg(name: str) -> str:
    """A set for the workers: a packaged name as it is, a spec file by its absolute path."""
    from multipih.geometry import builtin_set_names

    return name if name in builtin_set_names() else str(Path(name).resolve())


def _demo_seed(args: argparse.Namespace) -> int:
    return int(args.demo_seed) if args.demo_seed is not None else int(args.seed) + 7


def _true_mu(peg_set: PegHoleSet, args: argparse.Namespace) -> float | None:
    from multipih.scenario import cell_friction

    return cell_friction(peg_set, int(args.seed), float(args.friction_spread))


def commission(
    peg_set: PegHoleSet, out: Path, args: argparse.Namespace, true_mu: float | None
) -> dict[str, Any]:
    """Every step in turn, each skipped when its result is already in ``out``."""
    from multipih.experiment.episode import git_revision
    from multipih.scenario import TruthSpread

    log = _Log(len(STEPS))
    state = _state(out)
    cell = peg_set if true_mu is None else peg_set.replace(friction=true_mu)
    report: dict[str, Any] = {
        "set": peg_set.name,
        "spec": peg_set.to_dict(),
        "drive": args.drive,
        "true_mu": true_mu if true_mu is not None else peg_set.friction,
        "nominal_mu": peg_set.friction,
        "provenance": {
            "package_version": __version__,
            "git_revision": git_revision(),
            "seed": args.seed,
            "demo_seed": _demo_seed(args),
            "fit_seed": args.fit_seed,
            "command": " ".join(["multipih", "commission", *sys.argv[2:]])
            if sys.argv[1:2] == ["commission"]
            else "multipih commission",
        },
    }

    def step(name: str, what: str, fn: Any) -> dict[str, Any]:
        t = log.start(what)
        if name in state:
            log.done(f"done before (resumed): {state[name].get('summary', '')}")
            return dict(state[name])
        res = dict(fn())
        res["wall_s"] = time.perf_counter() - t
        state[name] = res
        _save_state(out, state)
        log.done(f"{res.get('summary', '')} ({res['wall_s']:.0f} s)")
        return res

    # 1. the physics
    val = step("validate", "physics self-check (validate-sim)", lambda: _validate(cell, args))
    report["validate"] = val
    if not val["passed"]:
        report["passed"] = False
        report["failed_step"] = "validate"
        return report
    # 2. the tilt range
    tol = TruthSpread().tilt_deg
    tilt = step("tilt", "supported tilt range and θ₀", lambda: _tilt(peg_set, tol))
    report["tilt"] = tilt
    # 3. μ*
    cal = step(
        "calibration",
        f"stage-2 friction calibration ({args.calibration} known-angle presses)",
        lambda: _calibrate(peg_set, out, args, tilt, true_mu),
    )
    report["calibration"] = cal
    tilt = _narrowed(peg_set, tilt, cal, tol)
    report["tilt"] = tilt
    # 4. demonstrations
    dem = step(
        "demonstrations",
        f"scripted demonstrations ({3 * args.demos_per_pattern}) and "
        f"{args.corrections} correction round(s)",
        lambda: _demonstrate(cell, out, args),
    )
    report["demonstrations"] = dem
    # 5. the fit and the bundle
    fit = step(
        "fit",
        "GMM (K by BIC), compliant set S, the bundle",
        lambda: _fit(peg_set, out, args, cal, tilt, report["provenance"]),
    )
    report["fit"] = fit
    # 6. validation (resumable per episode; re-run when asked for more)
    t = log.start(f"validation ({args.validation} whole episodes)")
    vres = _validate_episodes(peg_set, out, args, true_mu) if args.validation else {}
    if vres:
        log.done(vres["summary"] + f" ({time.perf_counter() - t:.0f} s)")
    report["validation"] = vres
    report["passed"] = True
    report["bundle"] = str(out.resolve())
    sr = vres.get("success_rate")
    _stamp_bundle(out, peg_set.name, {"validation_success_rate": sr, "validation": vres})
    report["wall_s_steps"] = {k: state.get(k, {}).get("wall_s") for k in STEPS[:-1]} | {
        "validation": vres.get("wall_s_sum")
    }
    return report


def _validate(cell: PegHoleSet, args: argparse.Namespace) -> dict[str, Any]:
    from multipih.experiment.validate import validate

    rep = validate(cell, drive=args.drive)
    f: dict[str, Any] = dict(rep.figures)
    failed = [r.name for r in rep.rows if not r.passed]
    return {
        "passed": rep.passed,
        "failed_checks": failed,
        "figures": f,
        "summary": f"{'passed' if rep.passed else 'FAILED ' + ', '.join(failed)}; max "
        f"penetration {f['max_penetration_um']:.2f} µm of {f['clearance_um'] / 3:.2f} µm; "
        f"physics step {f['physics_timestep_s'] * 1e3:g} ms",
    }


def _tilt(peg_set: PegHoleSet, tol: float) -> dict[str, Any]:
    rng, th0 = tilt_range_deg(peg_set, tol)
    return {
        "theta_range_deg": list(rng),
        "theta0_deg": th0,
        "jamming_angle_deg": math.degrees(peg_set.jamming_angle_rad),
        "summary": f"{rng[0]:g}°–{rng[1]:g}°, θ₀ = {th0:g}° (± {tol:g}° honest spread)",
    }


def _narrowed(
    peg_set: PegHoleSet, tilt: dict[str, Any], cal: dict[str, Any], tol: float
) -> dict[str, Any]:
    """The tilt step's range narrowed to what the calibration's presses held over, θ₀ its
    middle; refused when θ₀ ± ``tol`` no longer fits."""
    from multipih.experiment.stage1 import check_tilt_range

    lo, hi = cal.get("theta_range_deg", tilt["theta_range_deg"])
    geo = tilt["theta_range_deg"]
    if math.isclose(lo, geo[0], abs_tol=1e-6) and math.isclose(hi, geo[1], abs_tol=1e-6):
        return tilt
    if hi - lo < 2.0 * tol:
        raise ConfigError(
            f"set {peg_set.name!r}: the calibration's presses held over {lo:g}°–{hi:g}° only "
            f"(failed at {cal.get('failed_presses_deg')}), expected a range at least "
            f"2 × {tol:g}° wide for the honest protocol's θ₀ ± {tol:g}°"
        )
    th0 = 0.5 * (lo + hi)
    check_tilt_range(peg_set, (th0 - tol, th0 + tol))
    return {
        **tilt,
        "theta_range_deg": [lo, hi],
        "theta0_deg": th0,
        "geometric_range_deg": tilt["theta_range_deg"],
        "summary": f"{lo:g}°–{hi:g}° (narrowed by the calibration from "
        f"{tilt['theta_range_deg'][0]:g}°–{tilt['theta_range_deg'][1]:g}°), θ₀ = {th0:g}°",
    }


def _calibrate(
    peg_set: PegHoleSet,
    out: Path,
    args: argparse.Namespace,
    tilt: dict[str, Any],
    true_mu: float | None,
) -> dict[str, Any]:
    from multipih.experiment import estimation

    ns = argparse.Namespace(
        set=_set_arg(args.set),
        out=str(out / "estimation"),
        trials=args.estimation_trials,
        drive=args.drive,
        processes=args.processes or 2,
        noise="on",
        friction=true_mu,
        calibration=args.calibration,
        seed=args.seed,
        segments=estimation.N_SEGMENTS,
        theta_range=list(tilt["theta_range_deg"]),
        press=estimation.PressProtocol.press_N,
        rock_rate=estimation.PressProtocol.rock_rate_rad_s,
        force_new=False,
        scheduler=None,
    )
    from multipih.experiment.runner import load_results

    head = estimation._run_set(ns)
    mu = float(head["mu_estimate"])
    if not math.isfinite(mu):
        raise ConfigError(f"calibration: the μ* fit failed ({head})")
    cal = sorted(
        (math.degrees(r["theta_true_rad"]), "error" not in r)
        for r in load_results(out / "estimation").values()
        if r.get("kind") == "cal"
    )
    rng = measured_range_deg(cal, tuple(tilt["theta_range_deg"]))
    failed = [round(t, 1) for t, ok in cal if not ok]
    return {
        **head,
        "mu_star": mu,
        "failed_presses_deg": failed,
        "theta_range_deg": list(rng),
        "summary": f"μ* = {mu:.4f} (cell's true μ {true_mu or peg_set.friction:.4f}); θ MAE "
        f"{head.get('theta_mae_deg', float('nan')):.2f}° over {args.estimation_trials} trials; "
        f"presses failed at {failed or 'none'} → range {rng[0]:g}°–{rng[1]:g}°",
    }


def measured_range_deg(
    presses: list[tuple[float, bool]], geometric: tuple[float, float]
) -> tuple[float, float]:
    """The tilt range the calibration's presses support: from the middle of the geometric range
    outwards, up to the last press that held before one failed (the presses are evenly spread
    over the geometric range; a failed press at an end narrows it, one inside it is an outlier
    the μ fit already left out)."""
    if not presses:
        return geometric
    mid = 0.5 * (geometric[0] + geometric[1])
    lo, hi = geometric
    below = sorted((p for p in presses if p[0] <= mid), reverse=True)
    above = sorted(p for p in presses if p[0] > mid)
    for th, ok in below:
        if not ok:
            lo = max(lo, th)
            break
    for th, ok in above:
        if not ok:
            hi = min(hi, th)
            break
    # the range ends at the last press that held on each side
    held = [th for th, ok in presses if ok and lo <= th <= hi]
    if held:
        lo, hi = min(held), max(held)
    # (the presses' angles went through radians: 19.999999999999996 is 20)
    return (round(float(lo), 6), round(float(hi), 6))


def _processes(args: argparse.Namespace) -> int:
    """``--processes``, or every core."""
    return int(args.processes) if args.processes is not None else (os.cpu_count() or 1)


def _demonstrate(cell: PegHoleSet, out: Path, args: argparse.Namespace) -> dict[str, Any]:
    from multipih.experiment.demonstrations import (
        TeacherConfig,
        concat_demos,
        record_demos,
        save_demos,
    )
    from multipih.experiment.table3 import fit_demos
    from multipih.learning import GMR

    ps = cell.replace(chamfer_mm=float(args.demo_chamfer_mm))
    teacher = TeacherConfig(n_per_pattern=int(args.demos_per_pattern))
    seed = _demo_seed(args)
    n_proc = _processes(args)
    demos = record_demos(ps, teacher, drive=args.drive, seed=seed, n_segments=16, processes=n_proc)
    rounds = []
    for r in range(int(args.corrections)):
        fit, groups, _, _ = fit_demos(demos, seed)
        more = record_demos(
            ps,
            teacher,
            drive=args.drive,
            seed=seed + 1000 * (r + 1),
            n_segments=16,
            learner=(GMR(fit.model), groups.S),
            processes=n_proc,
        )
        kinds, counts = np.unique(more.outcome, return_counts=True)
        rounds.append(dict(zip(kinds.tolist(), counts.tolist(), strict=True)))
        demos = concat_demos(demos, more)
    path = save_demos(demos, out / "demos.npz")
    n_ok = int(demos.success.sum())
    return {
        "path": path.name,
        "n_demos": int(demos.n_demos),
        "n_steps": int(demos.xi.shape[0]),
        "succeeded": n_ok,
        "correction_outcomes": rounds,
        "summary": f"{demos.n_demos} demonstrations, {n_ok} inserted; corrections {rounds}",
    }


def _fit(
    peg_set: PegHoleSet,
    out: Path,
    args: argparse.Namespace,
    cal: dict[str, Any],
    tilt: dict[str, Any],
    provenance: dict[str, Any],
) -> dict[str, Any]:
    from multipih.experiment.demonstrations import insertion_config, load_demos
    from multipih.experiment.skills import save_skill
    from multipih.experiment.table3 import fit_demos

    demos = load_demos(out / "demos.npz")
    fit, groups, _, xi = fit_demos(demos, int(args.fit_seed))
    npz, js = save_skill(
        peg_set.name,
        fit.model,
        mu=float(cal["mu_star"]),
        S=np.asarray(groups.S),
        insertion=insertion_config(peg_set, "E", 0),
        root=out,
        spec=peg_set.to_dict(),
        theta_range_deg=tuple(tilt["theta_range_deg"]),
        theta0_deg=float(tilt["theta0_deg"]),
        provenance={
            **provenance,
            "K": int(fit.k),
            "demos": "demos.npz",
            "demos_chamfer_mm": demos.chamfer_mm,
            "demos_n_segments": demos.n_segments,
            "n_fit_samples": int(xi.shape[0]),
            "mu_from": "estimation/summary.json (mu_estimate, noise on)",
        },
    )
    S = [int(i) for i in np.asarray(groups.S)]
    return {
        "K": int(fit.k),
        "S": S,
        "files": [npz.name, js.name],
        "summary": f"K = {fit.k}, S = {S}; bundle {npz.name}, {js.name}",
    }


def _validate_episodes(
    peg_set: PegHoleSet, out: Path, args: argparse.Namespace, true_mu: float | None
) -> dict[str, Any]:
    from multipih.experiment.pipeline import pipeline_trial, summarise
    from multipih.experiment.runner import run_trials
    from multipih.scenario import TruthSpread

    folder = out / "validation"
    specs = [
        {
            "id": f"{peg_set.name}_{args.drive}_{i:03d}",
            "set": _set_arg(args.set),
            "drive": args.drive,
            "seed": 1000 + args.seed + i,
            "episodes": False,
            "chamfer_mm": None,
            "spread": asdict(TruthSpread()),
            "scenario": "honest",
            "search": "directed",
            "monitor": None,
            "out": str(folder),
            "skill": str(out.resolve()),
            **({"true_mu": true_mu} if true_mu is not None else {}),
        }
        for i in range(int(args.validation))
    ]
    from multipih.experiment.skills import skill_digest

    rows = run_trials(
        pipeline_trial,
        specs,
        folder,
        processes=args.processes,
        label=f"validation of {peg_set.name} ({args.validation} episodes)",
        settings={"experiment": "commission-validation", "skill": skill_digest(out)},
    )
    s = summarise(rows, [peg_set.name])[peg_set.name]
    s["wall_s_sum"] = float(sum(float(r.get("wall_s", 0.0)) for r in rows))
    s["summary"] = (
        f"{s['successes']}/{s['trials']} inserted; cycle time {s['cycle_time_mean_s']:.1f} s; "
        f"θ MAE {s['theta_mae_deg']:.2f}°; failures {s['failures'] or 'none'}"
    )
    return s


def _stamp_bundle(out: Path, set_name: str, extra: dict[str, Any]) -> None:
    """Add the validation's figures to the bundle's provenance (not part of its digest)."""
    js = out / f"{set_name}.json"
    if not js.is_file():
        return
    meta = json.loads(js.read_text(encoding="utf-8"))
    meta.setdefault("provenance", {}).update(extra)
    js.write_text(json_text(meta, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def write_report(out: Path, report: dict[str, Any]) -> None:
    (out / REPORT_JSON).write_text(
        json_text(report, indent=1, sort_keys=True) + "\n", encoding="utf-8"
    )
    lines = [f"# Commissioning of {report['set']} ({report['drive']})", ""]
    lines += ["| step | result | wall [s] |", "|---|---|---|"]
    for k in STEPS:
        r = report.get(k)
        if not r:
            continue
        wall = r.get("wall_s", r.get("wall_s_sum"))
        w = f"{wall:.0f}" if isinstance(wall, (int, float)) and math.isfinite(wall) else "—"
        lines.append(f"| {k} | {r.get('summary', '')} | {w} |")
    lines += [
        "",
        f"Bundle: `{report.get('bundle', '—')}` — use it with `multipih demo --set <part>.toml "
        "--skill DIR` or `multipih experiment pipeline --sets <part>.toml --skill DIR`.",
        "Result: "
        + ("passed." if report["passed"] else f"FAILED at {report.get('failed_step', '?')}."),
    ]
    (out / REPORT_MD).write_text("\n".join(lines) + "\n", encoding="utf-8")
