"""Per-set learned skills shipped with the package: μ* and the stage-3 GMM.

``multipih/data/skills/<set>.npz`` is a :class:`~multipih.learning.GaussianMixtureModel` file
(fitted on the set's demonstrations, ``demos/``), and ``<set>.json`` holds the calibrated μ*, the
compliant set S, the insertion controller's parameters and where they came from. Written by
``experiments/make_skills.py``; read by the strategy so that ``multipih demo`` works on a fresh
install without re-running the calibration and the demonstrations.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from multipih.control.admittance import AdmittanceConfig
from multipih.control.insertion import InsertionConfig
from multipih.exceptions import DataFormatError
from multipih.learning import GMR, GaussianMixtureModel

SKILLS = Path(__file__).resolve().parent.parent / "data" / "skills"
FORMAT = "multipih.skill"


@dataclass(frozen=True)
class Skill:
    set_name: str
    mu: float
    regressor: GMR
    S: np.ndarray
    insertion_config: InsertionConfig
    provenance: dict[str, Any]


def skill_paths(set_name: str, root: Path = SKILLS) -> tuple[Path, Path]:
    return root / f"{set_name}.npz", root / f"{set_name}.json"


def skill_available(set_name: str, root: Path = SKILLS) -> bool:
    a, b = skill_paths(set_name, root)
    return a.is_file() and b.is_file()


def _insertion_from_dict(d: dict[str, Any]) -> InsertionConfig:
    d = dict(d)
    imp = d.pop("impedance", None)
    names = {f.name for f in fields(InsertionConfig)}
    unknown = set(d) - names
    if unknown:
        raise DataFormatError(f"skill insertion config: unknown keys {sorted(unknown)}")
    if "pivot_pbar_m" in d:
        d["pivot_pbar_m"] = tuple(d["pivot_pbar_m"])
    if imp is not None:
        d["impedance"] = AdmittanceConfig(**{k: v for k, v in imp.items() if k != "damping_ratio"})
    return InsertionConfig(**d)


def load_skill(set_name: str, root: Path = SKILLS) -> Skill:
    npz, js = skill_paths(set_name, root)
    if not (npz.is_file() and js.is_file()):
        raise DataFormatError(f"skill for {set_name!r}: expected {npz} and {js}")
    meta = json.loads(js.read_text(encoding="utf-8"))
    if meta.get("format") != FORMAT:
        raise DataFormatError(f"{js}: expected format {FORMAT!r}, got {meta.get('format')!r}")
    model = GaussianMixtureModel.load(npz)
    return Skill(
        set_name=set_name,
        mu=float(meta["mu"]),
        regressor=GMR(model, in_idx=(0, 1, 2), out_idx=(3,)),
        S=np.asarray(meta["S"], dtype=np.intp),
        insertion_config=_insertion_from_dict(meta.get("insertion", {})),
        provenance=dict(meta.get("provenance", {})),
    )


def save_skill(
    set_name: str,
    model: GaussianMixtureModel,
    *,
    mu: float,
    S: np.ndarray,
    insertion: InsertionConfig,
    provenance: dict[str, Any],
    root: Path = SKILLS,
) -> tuple[Path, Path]:
    from multipih.experiment.episode import to_jsonable

    root.mkdir(parents=True, exist_ok=True)
    npz, js = skill_paths(set_name, root)
    model.save(npz)
    meta = {
        "format": FORMAT,
        "version": 1,
        "set": set_name,
        "mu": float(mu),
        "S": [int(i) for i in np.asarray(S)],
        "insertion": to_jsonable(asdict(insertion)),
        "provenance": to_jsonable(provenance),
    }
    js.write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return npz, js
