"""Run `multipih validate-sim` on Q1–Q3 with both drives; write results/validate-sim/.

python experiments/validate_all.py [--out results/validate-sim] [--sets Q1 Q2 Q3]
[--drives ur5e wrist]
"""

from __future__ import annotations

import argparse
import datetime
import platform
import subprocess
import sys
from pathlib import Path

from multipih.experiment.options import json_text
from multipih.experiment.validate import validate
from multipih.geometry import load_set

HEADER = (
    "| set | drive | aligned depth [mm] | 3° / 10° tilt depth [mm] | max penetration [µm] "
    "(clearance) | apparent μ (spec) | F/T vs contacts [%] | kinematics [m] | steps/s | RTF |\n"
    "|---|---|---|---|---|---|---|---|---|---|"
)


def row(j: dict) -> str:
    return (
        f"| {j['set']} | {j['drive']} | {j['aligned_depth_mm']:.2f} | {j['tilt3_depth_mm']:.2f} / "
        f"{j['tilt10_depth_mm']:.2f} | {j['max_penetration_um']:.1f} ({j['clearance_um']:.0f}) | "
        f"{j['apparent_mu']:.3f} ({j['spec_mu']:.2f}) | {j['press_force_error_pct']:.3f} | "
        f"{j['kinematics_error_m']:.0e} | {j['steps_per_s']:.0f} | {j['real_time_factor']:.1f} |"
    )


def _args_text(argv: list[str] | None) -> str:
    args = sys.argv[1:] if argv is None else argv
    return "".join(f" {a}" for a in args)


def _scope(sets: list[str], drives: list[str]) -> str:
    if sets == ["Q1", "Q2", "Q3"] and sorted(drives) == ["ur5e", "wrist"]:
        return "Q1–Q3, both drives"
    return f"{', '.join(sets)}; drive{'s' if len(drives) > 1 else ''} {', '.join(drives)}"


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument(
        "--out", default="results/validate-sim", help="output folder (default results/validate-sim)"
    )
    ap.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"], help="sets (default Q1 Q2 Q3)")
    ap.add_argument(
        "--drives",
        nargs="+",
        default=["ur5e", "wrist"],
        choices=["ur5e", "wrist"],
        help="drives (default ur5e wrist)",
    )
    return ap


def main(argv: list[str] | None = None) -> None:
    args = build_parser().parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in args.sets:
        for drive in args.drives:
            rep = validate(load_set(name), drive=drive)
            (out / f"{name}_{drive}.txt").write_text(
                rep.table() + "\n" + json_text(rep.figures, sort_keys=True) + "\n",
                encoding="utf-8",
            )
            rows.append(rep.figures)
            print(row(rep.figures), flush=True)
    rev = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True
    ).stdout
    md = [
        f"# validate-sim on {_scope(args.sets, args.drives)}",
        "",
        f"Command: `python experiments/validate_all.py{_args_text(argv)}`; revision {rev.strip()}; "
        f"{datetime.date.today()}; {platform.node()} "
        f"({platform.processor() or platform.machine()}), "
        "2 cores shared with other work (steps/s are indicative).",
        "",
        HEADER,
        *[row(j) for j in rows],
        "",
    ]
    (out / "summary.md").write_text("\n".join(md), encoding="utf-8")
    (out / "summary.json").write_text(json_text(rows, indent=1, sort_keys=True), encoding="utf-8")


if __name__ == "__main__":
    main()
