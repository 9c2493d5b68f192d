"""Record the stage-3 demonstrations of sets Q1-Q3 into demos/<set>.npz (format: demos/README.md).

Run from anywhere: ``python demos/make_demos.py [--sets Q1 Q2 Q3] [--seed 7] [--chamfer-mm 0.5]``.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np

from multipih.experiment.demonstrations import TeacherConfig, record_demos, save_demos
from multipih.geometry import load_set

HERE = Path(__file__).resolve().parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"])
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--drive", default="ur5e", choices=["wrist", "ur5e"])
    p.add_argument("--segments", type=int, default=16, help="boxes per hole ring")
    p.add_argument(
        "--chamfer-mm",
        type=float,
        default=0.5,
        help="hole-entry chamfer replacing the spec's (Table III runs with the same)",
    )
    args = p.parse_args()
    for i, name in enumerate(args.sets):
        ps = dataclasses.replace(load_set(name), chamfer_mm=args.chamfer_mm)
        demos = record_demos(
            ps, TeacherConfig(), drive=args.drive, seed=args.seed + i, n_segments=args.segments
        )
        path = save_demos(demos, HERE / f"{name}.npz")
        th0 = np.degrees(demos.theta0_rad).round(2).tolist()
        print(
            f"{path.name}: {demos.n_demos} demos, {demos.xi.shape[0]} steps, "
            f"{int(demos.success.sum())} succeeded, θ0 = {th0}"
        )


if __name__ == "__main__":
    main()
