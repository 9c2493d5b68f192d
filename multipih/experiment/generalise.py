"""The strategy on random parts it was never tuned on, each commissioned from scratch.

``multipih experiment generalise --sets N --episodes M --seed S --out DIR``:

N random valid parts (:func:`multipih.geometry.generate.random_set` with seeds S, S + 1, …),
each commissioned from scratch (:mod:`multipih.experiment.commission` into ``DIR/<set>/``: the
physics check, μ*, demonstrations, the GMM) and then run for M honest episodes with its bundle
(the commissioning's validation run). One table row per part: success rate, cycle time, θ MAE and
the failure kinds (a part whose commissioning stopped says at which step). Resumable: every
part's commissioning and episodes are; the settings are stored and a resume with others refused.
Writes ``DIR/sets/<set>.toml``, ``DIR/generalise.md``, ``DIR/summary.json``; prints the table
and, last, ``summary.json`` as one JSON line.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import Any

from multipih.exceptions import MultipihError
from multipih.experiment.options import json_text, print_report


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sets", type=int, default=20, help="random parts (default 20)")
    p.add_argument("--episodes", type=int, default=10, help="episodes per part (default 10)")
    p.add_argument("--seed", type=int, default=0, help="seed of the first part (default 0)")
    p.add_argument("--out", required=True, help="output folder (resumable)")
    p.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    p.add_argument(
        "--processes", type=int, default=None, help="worker processes (default: all cores)"
    )
    p.add_argument(
        "--calibration", type=int, default=20, help="calibration presses per part (default 20)"
    )
    p.add_argument(
        "--estimation-trials", type=int, default=8, help="estimation trials per part (default 8)"
    )
    p.add_argument(
        "--demos-per-pattern", type=int, default=4, help="demonstrations per pattern (default 4)"
    )
    p.add_argument("--corrections", type=int, default=1, help="correction rounds (default 1)")
    p.add_argument(
        "--friction-spread",
        type=float,
        default=0.0,
        metavar="F",
        help="each cell's true μ = nominal × U(1 − F, 1 + F) (default 0)",
    )
    p.add_argument("--force-new", action="store_true", help="start over (old files kept aside)")


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_int_min, check_range, check_seed
    from multipih.experiment import commission
    from multipih.experiment.runner import check_settings
    from multipih.geometry.generate import random_set

    check_int_min("--sets", args.sets, 1)
    check_int_min("--episodes", args.episodes, 1)
    check_seed("--seed", args.seed)
    check_range("--friction-spread", args.friction_spread, 0.0, 0.5)
    out = Path(args.out)
    settings = {
        k: getattr(args, k)
        for k in (
            "seed",
            "drive",
            "calibration",
            "estimation_trials",
            "demos_per_pattern",
            "corrections",
            "friction_spread",
        )
    }
    check_settings(out, {"experiment": "generalise", **settings}, force_new=args.force_new)
    (out / "sets").mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    summary: dict[str, Any] = {}
    for i in range(args.sets):
        ps = random_set(args.seed + i)
        path = out / "sets" / f"{ps.name}.toml"
        ps.save(path)
        ns = argparse.Namespace(
            set=str(path),
            out=str(out / ps.name),
            drive=args.drive,
            seed=args.seed + i,
            calibration=args.calibration,
            estimation_trials=args.estimation_trials,
            demos_per_pattern=args.demos_per_pattern,
            corrections=args.corrections,
            demo_seed=None,
            demo_chamfer_mm=0.5,
            fit_seed=2026,
            validation=args.episodes,
            processes=args.processes,
            friction_spread=args.friction_spread,
            force_new=False,
        )
        summary[ps.name] = _one(ps, ns, commission)
    summary["_run"] = {"wall_s_this_call": time.perf_counter() - t0, **settings}
    write_outputs(out, summary)
    print_report([out / "generalise.md"], [out / "generalise.md", out / "summary.json"])
    print(json_text(summary, sort_keys=True))
    return 0


def _one(ps: Any, ns: argparse.Namespace, commission: Any) -> dict[str, Any]:
    """Commission one part and run its episodes; a refusal is the part's row, not a crash."""
    from multipih.experiment.runner import check_settings

    row: dict[str, Any] = {
        "n_pegs": ps.n_pegs,
        "peg_diameter_mm": ps.peg_diameter_mm,
        "peg_length_mm": ps.peg_length_mm,
        "clearance_mm": round(ps.radial_clearance_mm, 4),
        "mu": ps.friction,
    }
    try:
        folder = Path(ns.out)
        check_settings(folder, commission.settings_of(ps, ns))
        rep = commission.commission(ps, folder, ns, commission._true_mu(ps, ns))
        commission.write_report(folder, rep)
    except MultipihError as exc:
        row.update({"commissioned": False, "error": str(exc)})
        return row
    row["commissioned"] = bool(rep["passed"])
    if not rep["passed"]:
        row["failed_step"] = rep.get("failed_step")
        return row
    v = rep["validation"]
    row.update(
        {
            "mu_star": rep["calibration"]["mu_star"],
            "theta0_deg": rep["tilt"]["theta0_deg"],
            "trials": v["trials"],
            "successes": v["successes"],
            "success_rate": v["success_rate"],
            "cycle_time_mean_s": v["cycle_time_mean_s"],
            "theta_mae_deg": v["theta_mae_deg"],
            "failures": v["failures"],
        }
    )
    return row


def _f(v: Any, fmt: str) -> str:
    return format(v, fmt) if isinstance(v, (int, float)) and math.isfinite(v) else "—"


def write_outputs(out: Path, summary: dict[str, Any]) -> None:
    (out / "summary.json").write_text(json_text(summary, indent=1, sort_keys=True) + "\n")
    lines = [
        "| set | pegs | d [mm] | l [mm] | clearance [mm] | μ (nominal) | μ* | SR "
        "| cycle time [s] | θ MAE [°] | failures |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    n = ok = 0
    for name, r in summary.items():
        if name.startswith("_"):
            continue
        if r.get("commissioned"):
            sr = f"{r['successes']}/{r['trials']}"
            n += int(r["trials"])
            ok += int(r["successes"])
            fails = "; ".join(f"{k} ×{v}" for k, v in r["failures"].items()) or "—"
        else:
            sr = "—"
            fails = f"not commissioned: {r.get('failed_step') or r.get('error', '?')}"
        lines.append(
            f"| {name} | {r['n_pegs']} | {r['peg_diameter_mm']:g} | {r['peg_length_mm']:g} | "
            f"{r['clearance_mm']:g} | {r['mu']:g} | {_f(r.get('mu_star'), '.3f')} | {sr} | "
            f"{_f(r.get('cycle_time_mean_s'), '.1f')} | {_f(r.get('theta_mae_deg'), '.2f')} | "
            f"{fails} |"
        )
    lines += ["", f"Overall: {ok}/{n} episodes inserted."]
    (out / "generalise.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
