"""Seed 004's seven robustness scenarios for the whole strategy, in the form of its Table 2.

Each scenario perturbs the hole plate's pose (seed 004, Section 3.2: no noise; ±2 mm and ±5 mm in
x and y; ±3° and ±7° about the hole axis; ±2 mm ±3° and ±5 mm ±7°), on top of the honest
protocol's grasp errors (θ = θ₀ ± δ, out-of-plane ±2°; multipih.scenario). The cell's belief is
specified to the scenario's tolerances. One ``multipih experiment pipeline`` run per set and
scenario, in ``<out>/<set>/<scenario>/`` (resumable: rerun the same command to continue; a
larger ``--trials`` extends a finished run), then ``<out>/table.md`` and ``table.csv`` beside
SAC-SV's numbers (the paper's best method), and ``success_rate.png``.

    python experiments/seed004.py --sets Q1 Q2 Q3 --trials 40 [--trials-Q1 100] [--table-only]
"""

from __future__ import annotations

import argparse
import csv
import json
import platform
import time
from collections.abc import Callable, Iterable
from importlib.metadata import version
from pathlib import Path

from multipih.experiment import pipeline
from multipih.experiment.episode import git_revision
from multipih.experiment.options import json_nan
from multipih.experiment.seed004_tables import paper_cell
from multipih.scenario import SEED004_LABELS, SEED004_SAC_SV_SR, SEED004_SCENARIOS

ROOT = Path(__file__).resolve().parent.parent
#: SAC-SV's assembly times in seed 004's Table 2 [s] (mean, std), a 4-lead THT part
SAC_SV_TIME = {
    k: (c.time_mean_s, c.time_std_s)
    for k in SEED004_SCENARIOS
    for c in [paper_cell("1a", "SAC-SV", k)]
}
LABELS = SEED004_LABELS


def run_one(out: Path, set_name: str, scenario: str, trials: int, args: argparse.Namespace) -> None:
    ns = argparse.Namespace(
        sets=[set_name],
        trials=trials,
        out=str(out),
        drive="ur5e",
        processes=args.processes,
        seed=args.seed,
        no_episodes=True,
        chamfer_mm=None,
        tilt_spread=args.tilt_spread,
        scenario=scenario,
        search=args.search,
    )
    pipeline.run(ns)


def write_table(root: Path, sets: list[str]) -> str:
    rows = []
    for s in sets:
        for scn in SEED004_SCENARIOS:
            f = root / s / scn / "summary.json"
            if not f.is_file():
                continue
            e = json_nan(json.loads(f.read_text()))[s]
            jl = (root / s / scn / "results.jsonl").read_text().splitlines()
            wall = sum(float(json.loads(x).get("wall_s", 0.0)) for x in jl if x.strip())
            rows.append({"set": s, "scenario": scn, **e, "trial_wall_s_sum": wall})
    with (root / "table.csv").open("w", newline="", encoding="utf-8") as fh:
        keys = [
            "set",
            "scenario",
            "trials",
            "successes",
            "success_rate",
            "cycle_time_mean_s",
            "cycle_time_std_s",
            "stage1_time_mean_s",
            "search_time_mean_s",
            "false_reached",
            "false_completion",
            "stage1_force_limit",
            "declare_lag_mean_s",
            "theta_mae_deg",
            "trial_wall_s_sum",
        ]
        w = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    head = "| | " + " | ".join(LABELS[k] for k in SEED004_SCENARIOS) + " |"
    sep = "|---" * (len(SEED004_SCENARIOS) + 1) + "|"
    by = {(r["set"], r["scenario"]): r for r in rows}

    def row(label: str, s: str, cell: Callable[[dict], str]) -> str:
        cells = [cell(by[(s, k)]) if (s, k) in by else "—" for k in SEED004_SCENARIOS]
        return f"| {label} | " + " | ".join(cells) + " |"

    def paper(cells: Iterable[str]) -> str:
        return "| SAC-SV (seed 004) | " + " | ".join(cells) + " |"

    lines = ["**Success rate**", "", head, sep]
    for s in sets:
        lines.append(
            row(
                f"multipih, {s}",
                s,
                lambda r: f"{100 * r['success_rate']:.0f} % ({r['successes']}/{r['trials']})",
            )
        )
    lines.append(paper(f"{SEED004_SAC_SV_SR[k]} %" for k in SEED004_SCENARIOS))
    lines += ["", "**Time, mean ± std of the successes [s]**", "", head, sep]
    for s in sets:
        lines.append(
            row(
                f"multipih, {s}: whole cycle",
                s,
                lambda r: f"{r['cycle_time_mean_s']:.1f} ± {r['cycle_time_std_s']:.1f}",
            )
        )
        lines.append(
            row(
                f"multipih, {s}: stage 1 (search)",
                s,
                lambda r: f"{r['stage1_time_mean_s']:.1f} ({r['search_time_mean_s']:.1f})",
            )
        )
    lines.append(
        paper(f"{m:.2f} ± {sd:.2f}" for m, sd in (SAC_SV_TIME[k] for k in SEED004_SCENARIOS))
    )
    lines += [
        "",
        '**Safety**: false "reached" / false "inserted" / stage-1 force-limit stops',
        "",
        head,
        sep,
    ]
    for s in sets:
        lines.append(
            row(
                f"multipih, {s}",
                s,
                lambda r: (
                    f"{r['false_reached']} / {r.get('false_completion', '—')} / "
                    f"{r['stage1_force_limit']}"
                ),
            )
        )
    fails = []
    for r in rows:
        for k, v in r.get("failures", {}).items():
            fails.append(f"- {r['set']} {LABELS[r['scenario']]}: {k} ×{v}")
    lines += ["", "Failures:", "", *(fails or ["- none"]), ""]
    text = "\n".join(lines)
    (root / "table.md").write_text(text, encoding="utf-8")
    _plot(root / "success_rate.png", sets, by)
    return text


def _plot(path: Path, sets: list[str], by: dict[tuple[str, str], dict]) -> None:
    """Grouped bars: success rate per scenario, each set beside SAC-SV (seed 004)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scns = list(SEED004_SCENARIOS)
    groups = [*sets, "SAC-SV (seed 004)"]
    width = 0.8 / len(groups)
    fig, ax = plt.subplots(figsize=(9.0, 4.3))
    for g, name in enumerate(groups):
        vals = []
        for k in scns:
            if name in sets:
                r = by.get((name, k))
                vals.append(100.0 * r["success_rate"] if r else float("nan"))
            else:
                vals.append(float(SEED004_SAC_SV_SR[k]))
        x = [i + (g - (len(groups) - 1) / 2) * width for i in range(len(scns))]
        label = f"multipih, {name}" if name in sets else name
        ax.bar(x, vals, width=width, label=label, color=None if name in sets else "0.6")
    ax.set_xticks(range(len(scns)), [LABELS[k] for k in scns])
    ax.set_ylabel("success rate [%]")
    ax.set_ylim(0, 109)
    ax.axhline(95, color="k", lw=0.6, ls="--")
    ax.text(len(scns) - 0.5, 96, "95 %", ha="right", va="bottom", fontsize=8)
    ax.legend(fontsize=8, ncol=len(groups), loc="upper center", bbox_to_anchor=(0.5, -0.09))
    ax.set_title("Seed 004's scenarios: the whole strategy beside SAC-SV", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"], help="default Q1 Q2 Q3")
    ap.add_argument("--trials", type=int, default=40, help="episodes per set and scenario")
    ap.add_argument("--trials-Q1", type=int, default=None, help="Q1's count (default --trials)")
    ap.add_argument("--scenarios", nargs="+", default=list(SEED004_SCENARIOS), help="default all")
    ap.add_argument("--out", default=str(ROOT / "results" / "seed004"), help="output folder")
    ap.add_argument("--processes", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--seed", type=int, default=4000, help="first seed (default 4000)")
    ap.add_argument("--tilt-spread", type=float, default=10.0, help="δ [deg] (default 10)")
    ap.add_argument("--search", default="directed", help="stage 1's search (default directed)")
    ap.add_argument("--table-only", action="store_true", help="only rewrite the table")
    return ap


def main(argv: list[str] | None = None) -> None:
    args = build_parser().parse_args(argv)
    root = Path(args.out)
    t0 = time.perf_counter()
    if not args.table_only:
        for s in args.sets:
            n = args.trials_Q1 if (s == "Q1" and args.trials_Q1) else args.trials
            for scn in args.scenarios:
                run_one(root / s / scn, s, scn, n, args)
    text = write_table(root, args.sets)
    print(text)
    if args.table_only:
        return  # the runs' own record (run.json) stays as the runs wrote it
    meta = {
        "command": "python experiments/seed004.py "
        + " ".join(f"--{k.replace('_', '-')} {v}" for k, v in vars(args).items() if v),
        "revision": git_revision(),
        "wall_s_this_call": time.perf_counter() - t0,
        "machine": f"{platform.machine()}, {platform.python_version()}",
        "versions": {p: version(p) for p in ("mujoco", "numpy", "scipy", "pin")},
    }
    (root / "run.json").write_text(json.dumps(meta, indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
