"""Write the packaged skills (multipih/data/skills/<set>.npz/.json) the strategy and the demo use.

For each set: the stage-3 GMM fitted on the set's demonstrations (``demos/<set>.npz``, K by BIC,
the compliant set S by K-means grouping — exactly what ``multipih experiment table3`` fits), the
insertion controller's configuration used by the demonstrations and Table III, and μ* from the
stage-2 calibration run (``results/estimation/<set>/summary.json``, noise on, UR5e).

    python experiments/make_skills.py [--sets Q1 Q2 Q3]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from multipih.experiment.demonstrations import insertion_config, load_demos
from multipih.experiment.episode import git_revision
from multipih.experiment.skills import save_skill
from multipih.experiment.table3 import fit_set
from multipih.learning import GaussianMixtureModel

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"])
    ap.add_argument(
        "--seed", type=int, default=2026, help="the fit's seed (table3's default: the same GMM)"
    )
    args = ap.parse_args()
    for name in args.sets:
        demos_path = ROOT / "demos" / f"{name}.npz"
        demos = load_demos(demos_path)
        with tempfile.TemporaryDirectory() as tmp:
            fit = fit_set(
                demos_path,
                name,
                Path(tmp),
                seed=args.seed,
                chamfer_mm=demos.chamfer_mm,
                n_segments=demos.n_segments,
            )
            model = GaussianMixtureModel.load(fit["model"])
        cal = json.loads((ROOT / "results" / "estimation" / name / "summary.json").read_text())
        from multipih.geometry import load_set

        npz, js = save_skill(
            name,
            model,
            mu=float(cal["mu_estimate"]),
            S=np.asarray(fit["S"]),
            insertion=insertion_config(load_set(name), "E", 0),
            provenance={
                "command": "python experiments/make_skills.py",
                "git_revision": git_revision(),
                "demos": str(demos_path.relative_to(ROOT)),
                "demos_chamfer_mm": demos.chamfer_mm,
                "demos_n_segments": demos.n_segments,
                "K": fit["K"],
                "bic": fit["bic"],
                "mu_from": f"results/estimation/{name}/summary.json (mu_estimate, noise on, ur5e)",
            },
        )
        print(name, npz, js, "K", fit["K"], "S", fit["S"], "mu*", cal["mu_estimate"])


if __name__ == "__main__":
    main()
