"""Record the stage-3 demonstrations of sets Q1-Q3 into demos/<set>.npz (format: demos/README.md).

Run from anywhere: ``python demos/make_demos.py [--sets Q1 Q2 Q3] [--seed 7] [--corrections 1]``.

Per set: the teacher's demonstrations (4 per pattern), then ``--corrections`` rounds of
corrections (DAgger): fit the skill on everything so far (``multipih.experiment.table3.fit_demos``,
the fit Table III uses), let it drive the same patterns from new starts while the teacher labels
the ω_y it would have commanded, and add those. The file holds both (``driver`` per demonstration).
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np

from multipih.experiment.demonstrations import (
    TeacherConfig,
    concat_demos,
    record_demos,
    save_demos,
)
from multipih.experiment.table3 import fit_demos
from multipih.geometry import load_set
from multipih.learning import GMR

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
    p.add_argument("--corrections", type=int, default=1, help="rounds of corrections (DAgger)")
    p.add_argument("--out", type=Path, default=HERE, help="folder for <set>.npz")
    args = p.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for i, name in enumerate(args.sets):
        ps = dataclasses.replace(load_set(name), chamfer_mm=args.chamfer_mm)
        seed = args.seed + i
        demos = record_demos(
            ps, TeacherConfig(), drive=args.drive, seed=seed, n_segments=args.segments
        )
        for r in range(args.corrections):
            fit, groups, _, _ = fit_demos(demos, seed)
            more = record_demos(
                ps,
                TeacherConfig(),
                drive=args.drive,
                seed=seed + 1000 * (r + 1),
                n_segments=args.segments,
                learner=(GMR(fit.model), groups.S),
            )
            kinds, counts = np.unique(more.outcome, return_counts=True)
            out = dict(zip(kinds.tolist(), counts.tolist(), strict=True))
            print(f"{name} corrections round {r + 1} (skill K = {fit.k}): {out}")
            demos = concat_demos(demos, more)
        path = save_demos(demos, args.out / f"{name}.npz")
        th0 = np.degrees(demos.theta0_rad).round(2).tolist()
        print(
            f"{path.name}: {demos.n_demos} demos, {demos.xi.shape[0]} steps, "
            f"{int(demos.success.sum())} succeeded, θ0 = {th0}"
        )


if __name__ == "__main__":
    main()
