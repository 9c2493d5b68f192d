"""Run `multipih validate-sim` on Q1–Q3 with both drives; write results/validate-sim/.

python experiments/validate_all.py [--out results/validate-sim]
"""

from __future__ import annotations

import argparse
import datetime
import json
import platform
import subprocess
from pathlib import Path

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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="results/validate-sim")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in ("Q1", "Q2", "Q3"):
        for drive in ("ur5e", "wrist"):
            rep = validate(load_set(name), drive=drive)
            (out / f"{name}_{drive}.txt").write_text(
                rep.table() + "\n" + json.dumps(rep.figures, sort_keys=True) + "\n",
                encoding="utf-8",
            )
            rows.append(rep.figures)
            print(row(rep.figures), flush=True)
    rev = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True
    ).stdout
    md = [
        "# validate-sim on Q1–Q3, both drives",
        "",
        f"Command: `python experiments/validate_all.py`; revision {rev.strip()}; "
        f"{datetime.date.today()}; {platform.node()} "
        f"({platform.processor() or platform.machine()}), "
        "2 cores shared with other work (steps/s are indicative).",
        "",
        HEADER,
        *[row(j) for j in rows],
        "",
    ]
    (out / "summary.md").write_text("\n".join(md), encoding="utf-8")
    (out / "summary.json").write_text(json.dumps(rows, indent=1, sort_keys=True), encoding="utf-8")


if __name__ == "__main__":
    main()
