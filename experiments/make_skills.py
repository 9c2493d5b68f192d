"""Write the packaged skills (multipih/data/skills/<set>.npz/.json) the strategy and the demo use.

For each set: the stage-3 GMM fitted on the set's demonstrations (``demos/<set>.npz``, K by BIC,
the compliant set S by K-means grouping — exactly what ``multipih experiment table3`` fits), the
insertion controller's configuration used by the demonstrations and Table III, and μ* from the
stage-2 calibration run (``results/estimation/<set>/summary.json``, noise on, UR5e).

    python experiments/make_skills.py [--sets Q1 Q2 Q3] [--out multipih/data/skills]
        [--estimation results/estimation]

``--out`` elsewhere writes the skills there instead of the package (e.g. to compare a
reproduction with the packaged ones); ``--estimation`` is where the calibration runs are.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from multipih.experiment.demonstrations import insertion_config, load_demos
from multipih.experiment.episode import git_revision
from multipih.experiment.skills import SKILLS, save_skill
from multipih.experiment.table3 import fit_set
from multipih.learning import GaussianMixtureModel

ROOT = Path(__file__).resolve().parent.parent


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"], help="default Q1 Q2 Q3")
    ap.add_argument(
        "--seed",
        type=int,
        default=2026,
        help="the fit's seed (default 2026, table3's default: the same GMM)",
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=SKILLS,
        help="folder of the skills (default the package's, multipih/data/skills)",
    )
    ap.add_argument(
        "--estimation",
        type=Path,
        default=ROOT / "results" / "estimation",
        help="folder of the calibration runs, <set>/summary.json (default results/estimation)",
    )
    return ap


def _shown(p: Path) -> str:
    """A path as the provenance names it: relative to the repository when inside it."""
    try:
        return str(p.resolve().relative_to(ROOT))
    except ValueError:
        return str(p)


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else list(argv)
    ap = build_parser()
    args = ap.parse_args(argv)
    command = " ".join(["python experiments/make_skills.py", *argv])
    missing = [
        str(args.estimation / n / "summary.json")
        for n in args.sets
        if not (args.estimation / n / "summary.json").is_file()
    ]
    if missing:  # before the fits (minutes)
        ap.error(f"--estimation: expected each set's calibration run, missing {missing}")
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
        cal_path = args.estimation / name / "summary.json"
        cal = json.loads(cal_path.read_text())
        from multipih.geometry import load_set

        npz, js = save_skill(
            name,
            model,
            mu=float(cal["mu_estimate"]),
            S=np.asarray(fit["S"]),
            insertion=insertion_config(load_set(name), "E", 0),
            root=args.out,
            provenance={
                "command": command,
                "git_revision": git_revision(),
                "demos": str(demos_path.relative_to(ROOT)),
                "demos_chamfer_mm": demos.chamfer_mm,
                "demos_n_segments": demos.n_segments,
                "K": fit["K"],
                "bic": fit["bic"],
                "mu_from": f"{_shown(cal_path)} (mu_estimate, noise on, ur5e)",
            },
        )
        print(name, npz, js, "K", fit["K"], "S", fit["S"], "mu*", cal["mu_estimate"])


if __name__ == "__main__":
    main()
