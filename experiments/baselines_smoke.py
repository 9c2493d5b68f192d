"""Seed 004's conventional baselines on THT4 and Q1 in four of its scenarios: SR and mean time.

A smoke measurement, not an experiment: ``--episodes`` per method, set and scenario (default 10),
seeds ``--seed`` + i, one process. Each cell prints as it finishes, then the table.

    python experiments/baselines_smoke.py [--sets THT4 Q1] [--episodes 10] [--drive ur5e]
        [--drive-Q1 wrist] [--methods spiral] [--scenarios none pos2]
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

from multipih.control.baseline import METHODS
from multipih.experiment.baselines import run_baseline_episode

SCENARIOS = ("none", "pos2", "pos5", "rot7")
LABELS = {"none": "no noise", "pos2": "±2 mm", "pos5": "±5 mm", "rot7": "±7°"}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--sets", nargs="+", default=["THT4", "Q1"])
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--drive", default="ur5e", choices=["ur5e", "wrist"])
    ap.add_argument("--drive-Q1", default=None, choices=["ur5e", "wrist"], help="Q1's drive")
    ap.add_argument("--out", default=None, help="write every row here (JSON lines)")
    args = ap.parse_args(argv)
    rows = []
    fh = Path(args.out).open("w", encoding="utf-8") if args.out else None
    t0 = time.perf_counter()
    for s in args.sets:
        drive = args.drive_Q1 if (s == "Q1" and args.drive_Q1) else args.drive
        for m in args.methods:
            for scn in args.scenarios:
                cell = []
                for i in range(args.episodes):
                    r = run_baseline_episode(s, m, scn, args.seed + i, drive=drive)
                    r.pop("config")
                    cell.append(r)
                    if fh:
                        fh.write(json.dumps(r, default=str) + "\n")
                        fh.flush()
                rows += cell
                ok = [r for r in cell if r["success"]]
                t = sum(r["assembly_time_s"] for r in ok) / len(ok) if ok else math.nan
                why: dict[str, int] = {}
                for r in cell:
                    if not r["success"]:
                        k = r["failure_reason"].split(":")[0]
                        why[k] = why.get(k, 0) + 1
                print(
                    f"{s:5s} {drive:5s} {m:13s} {LABELS[scn]:9s} SR {len(ok):2d}/{len(cell)}  "
                    f"time {t:5.2f} s  failures {why}  [{time.perf_counter() - t0:.0f} s]",
                    flush=True,
                )
    print()
    print("| set | method | " + " | ".join(LABELS[k] for k in args.scenarios) + " |")
    print("|---|---|" + "---|" * len(args.scenarios))
    for s in args.sets:
        for m in args.methods:
            cells = []
            for scn in args.scenarios:
                c = [r for r in rows if r["set"] == s and r["method"] == m and r["scenario"] == scn]
                ok = [r["assembly_time_s"] for r in c if r["success"]]
                t = f"{sum(ok) / len(ok):.2f} s" if ok else "—"
                cells.append(f"{100 * len(ok) / len(c):.0f} % ({t})")
            print(f"| {s} | {m} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
