"""Per-set learned skills shipped with the package: μ* and the stage-3 GMM.

``multipih/data/skills/<set>.npz`` is a :class:`~multipih.learning.GaussianMixtureModel` file
(fitted on the set's demonstrations, ``demos/``), and ``<set>.json`` holds the calibrated μ*, the
compliant set S, the insertion controller's parameters and where they came from. Written by
``experiments/make_skills.py``; read by the strategy so that ``multipih demo`` works on a fresh
install without re-running the calibration and the demonstrations.

A **skill bundle** is the same pair of files in a folder of its own, written by ``multipih
commission`` for a new part (:func:`load_bundle`): its JSON also holds the part's spec (a bundle
is refused for a part that differs from it), the supported tilt range and the θ₀ to use, and the
provenance (versions, revision, seeds, the validation run's success rate).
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
    #: the part the skill was learned on (``PegHoleSet.to_dict``); None for the packaged skills
    #: (their part is the packaged spec of the same name)
    spec: dict[str, Any] | None = None
    #: the grasp tilt range stage 2 supports on that part, and θ₀ [deg]; None: the defaults
    theta_range_deg: tuple[float, float] | None = None
    theta0_deg: float | None = None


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
    try:
        mu = float(meta["mu"])
    except (KeyError, TypeError, ValueError):
        raise DataFormatError(
            f"{js}: expected a number under 'mu' (μ*), got {meta.get('mu')!r}"
        ) from None
    if not 0.0 < mu < 2.0:
        raise DataFormatError(f"{js}: expected μ* in (0, 2), got {mu!r}")
    rng = meta.get("theta_range_deg")
    th0 = meta.get("theta0_deg")
    return Skill(
        set_name=set_name,
        mu=mu,
        regressor=GMR(model, in_idx=(0, 1, 2), out_idx=(3,)),
        S=np.asarray(meta["S"], dtype=np.intp),
        insertion_config=_insertion_from_dict(meta.get("insertion", {})),
        provenance=dict(meta.get("provenance", {})),
        spec=meta.get("spec"),
        theta_range_deg=(float(rng[0]), float(rng[1])) if rng is not None else None,
        theta0_deg=float(th0) if th0 is not None else None,
    )


def load_bundle(folder: str | Path) -> Skill:
    """The skill of a bundle folder written by ``multipih commission`` (``--skill DIR``).

    Raises:
        DataFormatError: the folder holds no skill, or more than one.
    """
    root = Path(folder)
    if not root.is_dir():
        raise DataFormatError(
            f"--skill: expected a skill bundle folder (from `multipih commission`), got "
            f"{str(root)!r}"
        )
    names = []
    for js in sorted(root.glob("*.json")):
        try:
            meta = json.loads(js.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError):
            continue
        if (
            isinstance(meta, dict)
            and meta.get("format") == FORMAT
            and js.with_suffix(".npz").is_file()
        ):
            names.append(js.stem)
    if len(names) != 1:
        raise DataFormatError(
            f"--skill: expected one skill (<set>.json with format {FORMAT!r} and <set>.npz) in "
            f"{str(root)!r}, got {len(names)}{': ' + ', '.join(names) if names else ''}"
        )
    return load_skill(names[0], root)


def save_skill(
    set_name: str,
    model: GaussianMixtureModel,
    *,
    mu: float,
    S: np.ndarray,
    insertion: InsertionConfig,
    provenance: dict[str, Any],
    root: Path = SKILLS,
    spec: dict[str, Any] | None = None,
    theta_range_deg: tuple[float, float] | None = None,
    theta0_deg: float | None = None,
) -> tuple[Path, Path]:
    from multipih.experiment.episode import to_jsonable
    from multipih.experiment.options import json_text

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
    # (absent for the packaged skills: their files stay as they were written)
    if spec is not None:
        meta["spec"] = to_jsonable(spec)
    if theta_range_deg is not None:
        meta["theta_range_deg"] = [float(v) for v in theta_range_deg]
    if theta0_deg is not None:
        meta["theta0_deg"] = float(theta0_deg)
    js.write_text(json_text(meta, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return npz, js


def skill_digest(folder: str | Path) -> dict[str, str]:
    """SHA-256 digests (16 hex digits) of what a bundle's skill is — its GMM file and its JSON
    without the provenance (which the validation stamps afterwards): a run's settings hold them,
    so a resume with a re-commissioned bundle in the same folder is refused."""
    import hashlib

    out = {}
    for f in sorted(Path(folder).glob("*")):
        if not f.is_file():
            continue
        if f.suffix == ".npz":
            out[f.name] = hashlib.sha256(f.read_bytes()).hexdigest()[:16]
        elif f.suffix == ".json":
            try:
                meta = json.loads(f.read_text(encoding="utf-8"))
            except (json.JSONDecodeError, UnicodeDecodeError):
                continue
            if not isinstance(meta, dict) or meta.get("format") != FORMAT:
                continue
            meta.pop("provenance", None)
            text = json.dumps(meta, sort_keys=True)
            out[f.name] = hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]
    return out
