"""Seed 004's seven robustness scenarios for every method, in the form of its Tables 2, 4–6.

``multipih experiment robustness --sets THT4 Q1 --methods all --scenarios all --trials 100 --out
DIR`` runs every method (:data:`METHODS`: seed 004's three conventional baselines and multipih's
strategy; later methods register themselves with :func:`register_method`) in every scenario
(:data:`multipih.scenario.SEED004_SCENARIOS`: none; ±2 mm; ±5 mm; ±3°; ±7°; ±2 mm ±3°;
±5 mm ±7° — uniform, the hole plate's position in x and y and its rotation about the hole axis)
on every set, in one resumable results folder. Trial ``i`` of a set and scenario is
``{set}-{method}-{scenario}-{i:04d}`` with seed ``--seed + i`` for every method, and every
method meets the same hole plate in it (:func:`paired_hole_pose`: the one ``experiment pipeline
--scenario`` draws for that seed, so the strategy's trials are seed004.py's). It writes
``robustness.md`` (per set: success rate and assembly time mean ± std per method and scenario,
seed 004's numbers beside them), ``robustness.csv``, ``seed004_tables.csv`` (seed 004's Tables 2,
4–6 transcribed), ``summary.json`` and ``success_rate_<set>.png``; at the end it prints
``robustness.md`` and the files written.
"""

from __future__ import annotations

import argparse
import csv
import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.control.upright import UprightConfig, UprightStrategy
from multipih.exceptions import ConfigError, MultipihError
from multipih.experiment.options import add_sets_argument, check_sets, existing, json_text
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
)
from multipih.experiment.seed004_tables import (
    COMPONENT_TABLES,
    PAPER_METHODS,
    paper_cell,
    paper_cells,
)
from multipih.geometry import PegHoleSet, load_set
from multipih.scenario import (
    SEED004_LABELS,
    SEED004_SCENARIOS,
    CellBelief,
    draw_truth,
    nominal_tilt_deg,
    seed004_spread,
)
from multipih.sim import InitialDeviation, Sim

# -- the methods -----------------------------------------------------------------------------


@dataclass(frozen=True)
class RobustnessMethod:
    """One method of the robustness table (the extension point: :func:`register_method`).

    Attributes:
        name: the ``--methods`` name and the trial ids' method part.
        label: the name in the tables and the plot.
        run: ``run(spec) -> row``, a module-level function (it runs in worker processes). The
            spec has ``set``, ``scenario`` (a name of ``SEED004_SCENARIOS``), ``seed``,
            ``drive``, ``tilt_spread_deg``, ``search``, ``id`` and ``out``; the row must have
            ``success`` (the simulator's truth) and ``assembly_time_s`` (NaN unless success)
            and should have ``failure_reason`` ("" on success). The trial meets the hole plate
            of :func:`paired_hole_pose` ``(set, scenario, seed, tilt_spread_deg)``.
        paper: the matching row of seed 004's tables (:data:`~multipih.experiment.
            seed004_tables.PAPER_METHODS`), or "" for none.
        applies: ``applies(peg_set) -> ""`` when the method suits the set, else why not (its
            cells are then reported as not applicable, and no trial runs).
    """

    name: str
    label: str
    run: Callable[[dict[str, Any]], dict[str, Any]]
    paper: str = ""
    applies: Callable[[PegHoleSet], str] | None = None

    def __post_init__(self) -> None:
        if not self.name or not self.name.replace("_", "").isalnum():
            raise ConfigError(f"name: expected a word (letters, digits, _), got {self.name!r}")
        if not callable(self.run):
            raise ConfigError(f"run: expected a function spec -> row, got {self.run!r}")
        if self.paper and self.paper not in PAPER_METHODS:
            raise ConfigError(
                f"paper: expected one of {list(PAPER_METHODS)} or '', got {self.paper!r}"
            )

    def why_not(self, peg_set: PegHoleSet) -> str:
        """ "" when the method suits ``peg_set``, else the reason."""
        return self.applies(peg_set) if self.applies is not None else ""


#: the registered methods, in table order
METHODS: dict[str, RobustnessMethod] = {}


def register_method(method: RobustnessMethod) -> RobustnessMethod:
    """Add a method to :data:`METHODS` (a name registered twice is refused)."""
    if not isinstance(method, RobustnessMethod):
        raise ConfigError(f"method: expected RobustnessMethod, got {type(method).__name__}")
    if method.name in METHODS:
        raise ConfigError(f"method: {method.name!r} is registered already")
    METHODS[method.name] = method
    return method


def paired_hole_pose(
    peg_set: PegHoleSet, scenario: str, seed: int, tilt_spread_deg: float = 10.0
) -> InitialDeviation:
    """The hole plate of trial ``seed`` in ``scenario``: the one ``experiment pipeline
    --scenario`` draws for that seed (:func:`multipih.scenario.draw_scenario` — the grasp's
    draws first, then the hole's), with no grasp error. Every method of a trial meets it."""
    spread = seed004_spread(scenario, tilt_deg=tilt_spread_deg)
    truth = draw_truth(CellBelief.for_set(peg_set, spread), spread, np.random.default_rng(seed))
    return InitialDeviation(
        hole_offset_h_m=truth.hole_offset_h_m, hole_rot_h_rad=truth.hole_rot_h_rad
    )


def _hole_row(truth: InitialDeviation) -> dict[str, float]:
    return {
        "offset_x_mm": truth.hole_offset_h_m[0] * 1e3,
        "offset_y_mm": truth.hole_offset_h_m[1] * 1e3,
        "yaw_deg": math.degrees(truth.hole_rot_h_rad[2]),
    }


def _baseline_trial(spec: dict[str, Any]) -> dict[str, Any]:
    from multipih.experiment.baselines import baseline_sim, run_baseline_episode

    sim = baseline_sim(spec["set"], spec["drive"])
    hole = paired_hole_pose(sim.peg_set, spec["scenario"], spec["seed"], spec["tilt_spread_deg"])
    row = run_baseline_episode(
        sim.peg_set, spec["method"], spec["scenario"], spec["seed"], sim=sim, hole_pose=hole
    )
    row.pop("config")
    return row


def upright_why_not(peg_set: PegHoleSet, tilt_spread_deg: float = 10.0) -> str:
    """Why a set cannot run the tilted three-stage strategy ("" when it can): its body would
    meet the hole plate before the pegs reach the constrained state somewhere in the grasp
    range θ₀ ± δ (:func:`multipih.experiment.stage1.check_tilt_range`)."""
    from multipih.experiment.stage1 import check_tilt_range

    th0 = nominal_tilt_deg(peg_set)
    try:
        check_tilt_range(peg_set, (th0 - tilt_spread_deg, th0 + tilt_spread_deg))
    except ConfigError as exc:
        return str(exc)
    return ""


def variant_of(peg_set: PegHoleSet, tilt_spread_deg: float = 10.0) -> str:
    """The multipih method's variant for a set: ``"three_stage"`` (a tilted grasp, the whole
    strategy) or ``"upright"`` (stage 1's spiral search and stage 3: :mod:`multipih.control.
    upright`)."""
    return "upright" if upright_why_not(peg_set, tilt_spread_deg) else "three_stage"


def _multipih_trial(spec: dict[str, Any]) -> dict[str, Any]:
    peg_set = load_set(spec["set"])
    if variant_of(peg_set, spec["tilt_spread_deg"]) == "upright":
        from multipih.experiment.baselines import baseline_sim, run_baseline, start_above

        sim = baseline_sim(peg_set, spec["drive"])
        hole = paired_hole_pose(peg_set, spec["scenario"], spec["seed"], spec["tilt_spread_deg"])
        pos_mm, yaw_deg = SEED004_SCENARIOS[spec["scenario"]]
        ctrl = make_upright(sim, position_tol_mm=pos_mm, yaw_tol_deg=yaw_deg)
        row = run_baseline(sim, ctrl, start_above(peg_set, hole), spec["seed"])
        row.pop("config")
        row["insertion_start_s"] = math.nan if ctrl.t_insert_s is None else ctrl.t_insert_s
        row["yaw_candidates"] = len(ctrl.config.yaw_offsets_rad)
        row["yaw_candidate_used"] = ctrl.candidate
        row["variant"] = "upright"
        return row
    from multipih.experiment.pipeline import pipeline_trial

    row = pipeline_trial(
        {
            "id": spec["id"],
            "set": spec["set"],
            "drive": spec["drive"],
            "seed": spec["seed"],
            "episodes": False,
            "chamfer_mm": None,
            "spread": asdict(seed004_spread(spec["scenario"], tilt_deg=spec["tilt_spread_deg"])),
            "scenario": spec["scenario"],
            "search": spec["search"],
            "out": spec["out"],
        }
    )
    ok = bool(row["success"])
    row.update(
        {
            "method": "multipih",
            "variant": "three_stage",
            # the strategy's declared cycle time (seed004.py's "whole cycle")
            "assembly_time_s": float(row["total_time_s"]) if ok else math.nan,
            "failure_reason": "" if ok else f"{row['failed_stage']}: {row['outcome']}",
        }
    )
    return row


def make_upright(sim: Sim, *, position_tol_mm: float, yaw_tol_deg: float = 0.0) -> UprightStrategy:
    """multipih's upright strategy for a simulator's set (:class:`multipih.control.upright.
    UprightStrategy`), from the belief: the spiral search of seed 004's spiral baseline over
    the cell's position tolerance (:func:`multipih.experiment.baselines.make_baseline`), at
    the yaw candidates that cover the cell's hole-yaw tolerance
    (:func:`multipih.control.upright.yaw_offsets_rad`; one, 0, for a tolerance the spiral
    covers alone), stage 3 on trial at a catch (``catch_trial_s``: 3 × the search's drop at
    stage 3's approach speed, 0.9 s), then stage 3's Algorithm 1 (method A) with the
    experiments' CAD-derived zones (:func:`multipih.experiment.demonstrations.insertion_config`)
    and the rotation pivot at the hull pair's tips."""
    from dataclasses import replace

    from multipih.control.upright import yaw_offsets_rad
    from multipih.experiment.baselines import make_baseline
    from multipih.experiment.demonstrations import insertion_config

    base = make_baseline(sim, "spiral", position_tol_mm=position_tol_mm)
    ins = replace(
        insertion_config(sim.peg_set, method="A", pivot="hull_tips"), contact_within_m=None
    )
    offsets = yaw_offsets_rad(sim.peg_set, base.config, math.radians(yaw_tol_deg))
    # stage 3's trial at a catch: the search's drop at stage 3's guarded approach speed, thrice
    trial_s = CATCH_TRIAL_MARGIN * base.config.drop_m / ins.approach_vz
    cfg = UprightConfig(
        search=base.config,
        insertion=ins,
        yaw_offsets_rad=offsets,
        catch_trial_s=trial_s,
        start_in_m=START_IN_FRACTION * base.config.drop_m,
    )
    return UprightStrategy(cfg, base.prior)


#: stage 3's trial at a catch lasts this many times the drop's time at the approach speed
CATCH_TRIAL_MARGIN = 3.0
#: the pegs starting in (a catch by height): this fraction of the search's drop below its
#: first contact (0.03 mm of 0.3 mm: ~15 × the in-contact height's ±2 µm)
START_IN_FRACTION = 0.1


for _name, _label, _paper in (
    ("straight_down", "straight down", "straight_down"),
    ("random", "random search", "random"),
    ("spiral", "spiral search", "spiral"),
):
    register_method(RobustnessMethod(_name, _label, _baseline_trial, _paper))
register_method(RobustnessMethod("multipih", "multipih", _multipih_trial))


def _rl_trial(spec: dict[str, Any]) -> dict[str, Any]:
    from multipih.rl.evaluate import rl_trial  # the [rl] extra, imported in the worker

    return rl_trial(spec)


#: seed 004's SAC agents, trained by ``multipih rl train`` (``--policies``; multipih.rl)
RL_METHODS = ("sac_force", "sac_sv")
for _name, _label, _paper in (
    ("sac_force", "SAC-Force", "SAC-Force"),
    ("sac_sv", "SAC-SV", "SAC-SV"),
):
    register_method(RobustnessMethod(_name, _label, _rl_trial, _paper))


def _rl_why_not(policies: str | None, method: str, peg_set: PegHoleSet) -> str:
    try:
        from multipih.rl.evaluate import why_not
    except (ImportError, MultipihError) as e:
        return f"the [rl] extra is not installed ({e})"
    return why_not(policies, method, peg_set)


def method_label(name: str, peg_set: PegHoleSet, tilt_spread_deg: float = 10.0) -> str:
    """A method's label in one set's table (multipih's says which variant)."""
    if name == "multipih":
        v = variant_of(peg_set, tilt_spread_deg)
        return "multipih (spiral + stage 3)" if v == "upright" else "multipih (three stages)"
    return METHODS[name].label


def robustness_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One trial (module level: it runs in the worker processes)."""
    row = METHODS[spec["method"]].run(spec)
    row.update(
        {
            "set": spec["set"],
            "method": spec["method"],
            "scenario": spec["scenario"],
            "trial": spec["trial"],
            "seed": spec["seed"],
        }
    )
    return row


# -- the command line ------------------------------------------------------------------------

#: what a run writes in its folder (besides the PNGs, one per set)
OUTPUTS = (
    "results.jsonl",
    "settings.json",
    "summary.json",
    "robustness.csv",
    "seed004_tables.csv",
    "seed004_tables.md",
    "robustness.md",
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_sets_argument(p, default=["THT4", "Q1"], what="all in the one --out")
    p.add_argument(
        "--methods",
        nargs="+",
        default=["all"],
        metavar="METHOD",
        help=f"methods: {', '.join(METHODS)} or all (default all)",
    )
    p.add_argument(
        "--scenarios",
        nargs="+",
        default=["all"],
        metavar="SCENARIO",
        help=f"seed 004's scenarios: {', '.join(SEED004_SCENARIOS)} or all (default all)",
    )
    p.add_argument(
        "--trials", type=int, default=100, help="trials per set, method and scenario (default 100)"
    )
    p.add_argument("--out", required=True, help="output folder (resumable)")
    p.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    p.add_argument(
        "--processes", type=int, default=None, help="worker processes (default: all cores)"
    )
    p.add_argument(
        "--seed",
        type=int,
        default=4000,
        help="first seed: trial i uses seed + i for every method (default 4000, seed004.py's)",
    )
    p.add_argument(
        "--tilt-spread",
        type=float,
        default=10.0,
        help="δ of the three-stage strategy's grasp tilt θ₀ ± δ [deg] (default 10; the "
        "upright methods hold the part aligned)",
    )
    p.add_argument(
        "--search",
        default="directed",
        choices=["directed", "spiral"],
        help="the three-stage strategy's stage-1 search (default directed)",
    )
    p.add_argument(
        "--policies",
        default=None,
        help="folder of trained SAC policies (ROOT/sac_force, ROOT/sac_sv from multipih rl "
        "train) for the methods sac_force and sac_sv (default none: those cells are n/a)",
    )
    add_force_new_argument(p)
    add_scheduler_argument(p)


def _names(flag: str, values: Any, known: list[str]) -> list[str]:
    vals = check_sets(flag, values, what=f"of {known} or all")
    if vals == ["all"]:
        return list(known)
    if "all" in vals:
        raise ConfigError(f"{flag}: expected 'all' alone or names of {known}, got {vals}")
    bad = [v for v in vals if v not in known]
    if bad:
        raise ConfigError(f"{flag}: expected names of {known} or all, got {bad}")
    return [k for k in known if k in vals]  # table order


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_int_min, check_range, check_seed
    from multipih.experiment.episode import git_revision

    check_int_min("--trials", args.trials, 1)
    check_seed("--seed", args.seed)
    if args.processes is not None:
        check_int_min("--processes", args.processes, 1)
    check_range("--tilt-spread", args.tilt_spread, 0.0, 30.0)
    sets = check_sets("--sets", args.sets)
    methods = _names("--methods", args.methods, list(METHODS))
    scenarios = _names("--scenarios", args.scenarios, list(SEED004_SCENARIOS))
    specs_by_set = {}
    for s in sets:  # a bad spec is refused before anything runs
        try:
            specs_by_set[s] = load_set(s)
        except MultipihError as exc:
            raise type(exc)(f"--sets: {exc}") from None
    names = [p.name for p in specs_by_set.values()]
    if len(set(names)) != len(names):
        raise ConfigError(f"--sets: expected sets with distinct names, got {names}")
    skipped: dict[tuple[str, str], str] = {}
    policies = getattr(args, "policies", None)
    for s, spec in specs_by_set.items():
        for m in methods:
            why = METHODS[m].why_not(spec)
            if not why and m in RL_METHODS:
                why = _rl_why_not(policies, m, spec)
            if why:
                skipped[(s, m)] = why
    # the seeds must fit the int range every method's generators take
    check_seed("--seed + --trials", args.seed + args.trials - 1)
    out = Path(args.out)
    specs = [
        {
            "id": f"{specs_by_set[s].name}-{m}-{scn}-{i:04d}",
            "set": s,
            "method": m,
            "scenario": scn,
            "trial": i,
            "seed": args.seed + i,
            "drive": args.drive,
            "tilt_spread_deg": float(args.tilt_spread),
            "search": args.search,
            "out": str(out),
            **({"policies": str(policies)} if m in RL_METHODS else {}),
        }
        for i in range(args.trials)  # trial-major: an interrupted run covers every cell
        for s in sets
        for m in methods
        if (s, m) not in skipped
        for scn in scenarios
    ]
    # what the trials' results depend on besides their ids (which sets, methods, scenarios
    # and how many trials only select trials: a later call may add some to the same folder)
    settings = {
        "experiment": "robustness",
        "drive": args.drive,
        "seed": args.seed,
        "tilt_spread_deg": float(args.tilt_spread),
        "search": args.search,
    }
    rl_used = sorted({str(x["method"]) for x in specs if x["method"] in RL_METHODS})
    if rl_used:  # the policies' weights (absent without RL trials: older folders resume)
        from multipih.rl.evaluate import fingerprint

        settings["policies"] = {m: fingerprint(str(policies), m) for m in rl_used}
    t0 = time.perf_counter()
    rows = run_trials(
        robustness_trial,
        specs,
        out,
        processes=args.processes,
        scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
        label=f"robustness ({len(sets)} set(s) × {len(methods)} method(s) × "
        f"{len(scenarios)} scenario(s) × {args.trials} trials)",
        settings=settings,
        force_new=getattr(args, "force_new", False),
    )
    cells = summarise(rows, sets, methods, scenarios)
    summary: dict[str, Any] = {
        "cells": cells,
        "not_applicable": {f"{s}/{m}": why for (s, m), why in skipped.items()},
        "_run": {
            "wall_s_this_call": time.perf_counter() - t0,
            "trial_wall_s_sum": float(sum(float(r.get("wall_s", 0.0)) for r in rows)),
            "revision": git_revision(),
            "trials": args.trials,
            **settings,
        },
    }
    pngs = write_outputs(out, rows, summary, sets, methods, scenarios, args.tilt_spread)
    files: list[Path | str] = [*existing(out, OUTPUTS), *pngs]
    from multipih.experiment.options import print_report

    print_report([out / "robustness.md"], files)
    return 0


# -- tables and plots ------------------------------------------------------------------------


def summarise(
    rows: list[dict[str, Any]], sets: list[str], methods: list[str], scenarios: list[str]
) -> list[dict[str, Any]]:
    """One entry per (set, method, scenario) with trials: the success rate, the assembly time
    of the successes (mean ± std), the failure reasons and the trials' wall time."""
    by: dict[tuple[str, str, str], list[dict[str, Any]]] = {}
    for r in rows:
        by.setdefault((str(r.get("set")), str(r.get("method")), str(r.get("scenario"))), []).append(
            r
        )
    out = []
    for s in sets:
        name = load_set(s).name
        for m in methods:
            for scn in scenarios:
                rs = by.get((s, m, scn)) or by.get((name, m, scn)) or []
                if not rs:
                    continue
                ok = [r for r in rs if r.get("success")]
                t = np.array([float(r["assembly_time_s"]) for r in ok])
                why: dict[str, int] = {}
                for r in rs:
                    if not r.get("success"):
                        k = str(r.get("failure_reason") or r.get("error") or "?").split(":")[0]
                        why[k] = why.get(k, 0) + 1
                out.append(
                    {
                        "set": name,
                        "method": m,
                        "scenario": scn,
                        "trials": len(rs),
                        "successes": len(ok),
                        "success_rate": len(ok) / len(rs),
                        "time_mean_s": float(t.mean()) if t.size else math.nan,
                        "time_std_s": float(t.std()) if t.size else math.nan,
                        "failures": dict(sorted(why.items())),
                        "errors": sum(1 for r in rs if "error" in r),
                        "trial_wall_s_sum": float(sum(float(r.get("wall_s", 0.0)) for r in rs)),
                        "variant": str(rs[0].get("variant", "")),
                    }
                )
    return out


def _pct(v: float) -> str:
    return f"{100.0 * v:.0f} %"


def _time(mean: float | None, std: float | None) -> str:
    if mean is None or std is None or not math.isfinite(mean):
        return "—"
    return f"{mean:.2f} ± {std:.2f}"


def write_outputs(
    out: Path,
    rows: list[dict[str, Any]],
    summary: dict[str, Any],
    sets: list[str],
    methods: list[str],
    scenarios: list[str],
    tilt_spread_deg: float = 10.0,
) -> list[Path]:
    """``summary.json``, ``robustness.csv``, ``seed004_tables.csv``, ``robustness.md`` and one
    ``success_rate_<set>.png`` per set; returns the PNGs."""
    out.mkdir(parents=True, exist_ok=True)
    cells = summary["cells"]
    (out / "summary.json").write_text(json_text(summary, indent=1, sort_keys=True), "utf-8")
    keys = [
        "set",
        "method",
        "variant",
        "scenario",
        "trials",
        "successes",
        "success_rate",
        "time_mean_s",
        "time_std_s",
        "failures",
        "errors",
        "trial_wall_s_sum",
    ]
    with (out / "robustness.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        for c in cells:
            w.writerow({k: json_text(c[k]) if k == "failures" else c[k] for k in keys})
    with (out / "seed004_tables.csv").open("w", newline="", encoding="utf-8") as fh:
        pw = csv.writer(fh)
        pw.writerow(["table", "component", "method", "scenario", "success_rate_pct",
                    "time_mean_s", "time_std_s"])  # fmt: skip
        for p in paper_cells():
            pw.writerow([p.table, p.component, p.method, p.scenario, p.success_rate_pct,
                        "" if p.time_mean_s is None else p.time_mean_s,
                        "" if p.time_std_s is None else p.time_std_s])  # fmt: skip
    by = {(c["set"], c["method"], c["scenario"]): c for c in cells}
    lines = [
        "# Seed 004's robustness scenarios (its Tables 2, 4–6)",
        "",
        "Success rate and assembly time of the successes (mean ± std, simulated seconds from "
        "the start 2 mm above the board to every peg at full depth for the baselines and the "
        "upright strategy, to the declared completion for the three-stage strategy). Trial i "
        "of a set and scenario meets the same hole plate for every method. Seed 004's rows: "
        "its real cell, 100 trials per cell, the component types 1a / 1b / 2 / 3 of its "
        "Tables 2 / 4 / 5 / 6 (success rates; times: type 1a, Table 2).",
        "",
    ]
    na = summary.get("not_applicable", {})
    pngs = []
    paper_rows = ["straight_down", "random", "spiral", "SAC-SV", "SAC-Force"]
    for s in sets:
        peg_set = load_set(s)
        name = peg_set.name
        n = sorted({c["trials"] for c in cells if c["set"] == name})
        head = "| method | " + " | ".join(SEED004_LABELS[k] for k in scenarios) + " |"
        sep = "|---" * (len(scenarios) + 1) + "|"
        lines += [f"## {name}", "", f"Trials per cell: {', '.join(map(str, n)) or '—'}.", ""]
        lines += ["**Success rate**", "", head, sep]
        for m in methods:
            label = method_label(m, peg_set, tilt_spread_deg)
            if f"{s}/{m}" in na:
                lines.append(f"| {label} | " + " | ".join("n/a" for _ in scenarios) + " |")
                continue
            cs = [by.get((name, m, k)) for k in scenarios]
            lines.append(
                f"| {label} | "
                + " | ".join(
                    f"{_pct(c['success_rate'])} ({c['successes']}/{c['trials']})" if c else "—"
                    for c in cs
                )
                + " |"
            )
        for pm in paper_rows:
            sr = [
                " / ".join(str(paper_cell(ct, pm, k).success_rate_pct) for ct in COMPONENT_TABLES)
                + " %"
                for k in scenarios
            ]
            lines.append(
                f"| *seed 004: {_paper_label(pm)}, 1a / 1b / 2 / 3* | " + " | ".join(sr) + " |"
            )
        lines += ["", "**Assembly time of the successes, mean ± std [s]**", "", head, sep]
        for m in methods:
            if f"{s}/{m}" in na:
                continue
            cs = [by.get((name, m, k)) for k in scenarios]
            lines.append(
                f"| {method_label(m, peg_set, tilt_spread_deg)} | "
                + " | ".join(_time(c["time_mean_s"], c["time_std_s"]) if c else "—" for c in cs)
                + " |"
            )
        for pm in paper_rows:
            ts = [paper_cell("1a", pm, k) for k in scenarios]
            lines.append(
                f"| *seed 004: {_paper_label(pm)}, 1a (Table 2)* | "
                + " | ".join(_time(p.time_mean_s, p.time_std_s) for p in ts)
                + " |"
            )
        fails = [
            f"- {method_label(c['method'], peg_set, tilt_spread_deg)}, "
            f"{SEED004_LABELS[c['scenario']]}: "
            + ", ".join(f"{k} ×{v}" for k, v in c["failures"].items())
            for c in cells
            if c["set"] == name and c["failures"]
        ]
        lines += ["", "Failures (the episode's end):", "", *(fails or ["- none"])]
        for m in methods:
            if f"{s}/{m}" in na:
                lines.append(f"- {METHODS[m].label}: not applicable — {na[f'{s}/{m}']}")
        lines.append("")
        png = out / f"success_rate_{name}.png"
        _plot(png, name, peg_set, methods, scenarios, by, tilt_spread_deg)
        pngs.append(png)
    lines.append(
        "Seed 004's four tables in full (every method, success rates and times): "
        "seed004_tables.md and seed004_tables.csv."
    )
    (out / "robustness.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (out / "seed004_tables.md").write_text("\n".join(_paper_section()), encoding="utf-8")
    return pngs


def _paper_label(method: str) -> str:
    return {
        "straight_down": "straight down",
        "random": "random search",
        "spiral": "spiral search",
    }.get(method, method)


def _paper_section() -> list[str]:
    """Seed 004's four tables, transcribed (every method)."""
    lines = [
        "# Seed 004's Tables 2, 4, 5 and 6, transcribed",
        "",
        "Its real UR5e cell, 100 trials per cell; assembly time of the successes, mean ± std. "
        "As printed, including Table 4's times of SAC-CV to SAC-Force, equal to Table 2's, and "
        "its SAC-Force times beside success rates of 0 % (multipih.experiment.seed004_tables).",
        "",
    ]
    head = "| method | " + " | ".join(SEED004_LABELS.values()) + " |"
    sep = "|---" * (len(SEED004_SCENARIOS) + 1) + "|"
    for ct, table in COMPONENT_TABLES.items():
        lines += [
            f"**{table}: component type {ct}** — success rate; assembly time [s]",
            "",
            head,
            sep,
        ]
        for m in PAPER_METHODS:
            ps = [paper_cell(ct, m, k) for k in SEED004_SCENARIOS]
            lines.append(
                f"| {_paper_label(m)} | " + " | ".join(f"{p.success_rate_pct} %" for p in ps) + " |"
            )
        for m in PAPER_METHODS:
            ps = [paper_cell(ct, m, k) for k in SEED004_SCENARIOS]
            lines.append(
                f"| {_paper_label(m)} [s] | "
                + " | ".join(_time(p.time_mean_s, p.time_std_s) for p in ps)
                + " |"
            )
        lines.append("")
    return lines


def _plot(
    path: Path,
    name: str,
    peg_set: PegHoleSet,
    methods: list[str],
    scenarios: list[str],
    by: dict[tuple[str, str, str], dict[str, Any]],
    tilt_spread_deg: float,
) -> None:
    """Grouped bars: our success rate per scenario and method; seed 004's number for the same
    method (component type 1a) as a black tick, its range over the four types as a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shown = [m for m in methods if any((name, m, k) in by for k in scenarios)]
    groups = max(len(shown), 1)
    width = 0.8 / groups
    fig, ax = plt.subplots(figsize=(max(6.0, 1.3 * len(scenarios) + 2.0), 4.6))
    for g, m in enumerate(shown):
        x = np.arange(len(scenarios)) + (g - (groups - 1) / 2) * width
        vals = [
            100.0 * by[(name, m, k)]["success_rate"] if (name, m, k) in by else np.nan
            for k in scenarios
        ]
        ax.bar(x, vals, width=width * 0.95, label=method_label(m, peg_set, tilt_spread_deg))
        pm = METHODS[m].paper
        if pm:
            p1a = [paper_cell("1a", pm, k).success_rate_pct for k in scenarios]
            lo = [
                min(paper_cell(c, pm, k).success_rate_pct for c in COMPONENT_TABLES)
                for k in scenarios
            ]
            hi = [
                max(paper_cell(c, pm, k).success_rate_pct for c in COMPONENT_TABLES)
                for k in scenarios
            ]
            ax.vlines(x, lo, hi, color="k", lw=0.8)
            ax.plot(x, p1a, ls="none", marker="_", ms=9, mew=1.6, color="k")
    if any(METHODS[m].paper for m in shown):
        paper_label = "seed 004, the same method: type 1a (line: range over types 1a–3)"
        ax.errorbar([], [], yerr=[], ls="none", marker="_", ms=9, mew=1.6, color="k", lw=0.8,
                    label=paper_label)  # fmt: skip
    ax.set_xticks(range(len(scenarios)), [SEED004_LABELS[k] for k in scenarios], fontsize=8)
    ax.set_xlim(-0.6, len(scenarios) - 0.4)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success rate [%]")
    n = sorted({c["trials"] for (s, _, _), c in by.items() if s == name})
    ax.set_title(
        f"{name}: seed 004's scenarios, {'/'.join(map(str, n))} trials per cell", fontsize=10
    )
    ax.legend(fontsize=7.5, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.08), frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
