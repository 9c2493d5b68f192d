"""A recorded reference trajectory of the simulator, to prove that a faster ``Sim.step`` and
``EpisodeRecorder.record`` change nothing (``tests/test_sim_equivalence.py``).

``run_reference`` runs the demo's episode (``multipih demo``: Q1, seed 0, honest scenario, noisy
wrist sensor) through the pipeline's own loop (:func:`multipih.experiment.pipeline.run_episode`)
and returns every recorded array of the episode file, plus per step the observation's other
fields (flange pose, joint velocities), the full MuJoCo state (qpos, qvel, act, ctrl), the
ground truth (poses, depths, lateral offsets, penetration, true wrench) and, every 25th step,
the contact list of ``ground_truth(with_contacts=True)``. ``t_end_s`` cuts the episode (the
hook aborts it) — 4.5 s covers the approach and 1.6 s of stage-1 contact (first contact at 2.9 s).

Regenerate (only on purpose, at a commit whose behaviour is the reference)::

    PYTHONPATH=. python3 tests/sim_reference.py            # writes tests/data/sim_reference.npz
    PYTHONPATH=. python3 tests/sim_reference.py --full     # digests of the whole episodes

The committed files were made at commit d58228b (before the lean ``Sim.step``); the whole
episodes' digests (``--full``) of the ur5e drive were made again at 09fa8d9, after 17325a4 changed
stage 3's guarded approach on purpose (``InsertionConfig.load_hold_s``: the demo episode ends at
43.93 s instead of 42.50 s); the wrist drive's episode did not change. Both were made again at
b6d3670, after stage 3 began to hold x, y and the rotations until the first contact
(``InsertionConfig.hold_until_contact``): ur5e 44.08 s, wrist 43.33 s.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parent / "data"
REFERENCE_NPZ = DATA / "sim_reference.npz"
REFERENCE_FULL_JSON = DATA / "sim_reference_full.json"

#: (drive, simulated seconds) of the short references
SHORT = (("ur5e", 4.5), ("wrist", 3.0))
CONTACTS_EVERY = 25


def run_reference(drive: str, t_end_s: float | None, seed: int = 0) -> dict[str, np.ndarray]:
    """The arrays of one demo episode (cut at ``t_end_s`` simulated seconds, or whole)."""
    from multipih.experiment.pipeline import PIPELINE_SIM, make_strategy, run_episode
    from multipih.geometry import load_set
    from multipih.model import SceneConfig
    from multipih.scenario import draw_scenario
    from multipih.sim import SensorConfig, Sim

    ps = load_set("Q1")
    sim = Sim(ps, SceneConfig(drive=drive), PIPELINE_SIM, SensorConfig())
    scn = draw_scenario(ps, np.random.default_rng(seed))
    strategy = make_strategy(sim, seed=seed, belief=scn.belief)
    extra: dict[str, list[np.ndarray]] = {
        k: []
        for k in (
            "obs_T_world_flange",
            "obs_T_world_pbar",
            "obs_qd",
            "mj_qpos",
            "mj_qvel",
            "mj_ctrl",
            "gt_T_world_p",
            "gt_T_h_p",
            "gt_lateral_m",
            "gt_max_penetration_m",
            "gt_wrench_true_pbar",
        )
    }
    contacts: list[np.ndarray] = []
    contact_rows: list[int] = []

    def hook(obs, st) -> None:  # type: ignore[no-untyped-def]
        d = sim.data
        extra["obs_T_world_flange"].append(obs.T_world_flange.copy())
        extra["obs_T_world_pbar"].append(obs.T_world_pbar.copy())
        extra["obs_qd"].append(obs.qd.copy())
        extra["mj_qpos"].append(d.qpos.copy())
        extra["mj_qvel"].append(d.qvel.copy())
        extra["mj_ctrl"].append(d.ctrl.copy())
        step = len(extra["mj_qpos"]) - 1
        gt = sim.ground_truth(with_contacts=step % CONTACTS_EVERY == 0)
        extra["gt_T_world_p"].append(gt.T_world_p.copy())
        extra["gt_T_h_p"].append(gt.T_h_p.copy())
        extra["gt_lateral_m"].append(gt.peg_lateral_m.copy())
        extra["gt_max_penetration_m"].append(np.array(gt.max_penetration_m))
        extra["gt_wrench_true_pbar"].append(gt.wrench_true_pbar.copy())
        for c in gt.contacts:
            contact_rows.append(step)
            contacts.append(
                np.concatenate([c.pos_world_m, c.normal_world, c.force_world_n, [c.dist_m]])
            )
        if t_end_s is not None and obs.t_s >= t_end_s - 1e-9:
            sim.abort("reference cut")

    row, ep = run_episode(sim, strategy, seed=seed, deviation=scn.truth, on_step=hook)
    assert ep is not None
    out = {f"ep_{k}": v for k, v in ep.arrays.items()}
    out.update({k: np.asarray(v) for k, v in extra.items()})
    out["gt_contacts"] = np.asarray(contacts).reshape(-1, 10)
    out["gt_contact_step"] = np.asarray(contact_rows, dtype=np.int64)
    out["outcome"] = np.array(f"{row['outcome']} {row['total_time_s']!r} {row['message']}")
    for k, v in out.items():  # poses: the last row is (0, 0, 0, 1); keep the 3x4 part
        if v.ndim == 3 and v.shape[1:] == (4, 4):
            assert np.all(v[:, 3] == (0.0, 0.0, 0.0, 1.0)), k
            out[k] = v[:, :3].copy()
    return out


def aliases(arrays: dict[str, np.ndarray]) -> dict[str, str]:
    """Arrays identical to an earlier one (by name order): name -> the earlier name. The file
    keeps one copy; the test checks that the copies are still equal."""
    seen: dict[str, str] = {}
    out = {}
    for k in sorted(arrays):
        key = digest(arrays[k])
        if key in seen:
            out[k] = seen[key]
        else:
            seen[key] = k
    return out


def digest(a: np.ndarray) -> str:
    """SHA-256 of an array's dtype, shape and bytes."""
    h = hashlib.sha256()
    h.update(f"{a.dtype.str}{a.shape}".encode())
    h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--full", action="store_true", help="digests of the whole episodes")
    args = ap.parse_args()
    DATA.mkdir(exist_ok=True)
    if args.full:
        out = {}
        for drive in ("ur5e", "wrist"):
            arrays = run_reference(drive, None)
            out[drive] = {k: digest(v) for k, v in sorted(arrays.items())}
            out[drive]["_outcome"] = str(arrays["outcome"])
            out[drive]["_n_steps"] = int(arrays["ep_t_s"].shape[0])
            print(drive, out[drive]["_outcome"], out[drive]["_n_steps"])
        REFERENCE_FULL_JSON.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
        return
    payload = {}
    for drive, t_end in SHORT:
        arrays = run_reference(drive, t_end)
        alias = aliases(arrays)
        for k, v in arrays.items():
            if k not in alias:
                payload[f"{drive}/{k}"] = v
        payload[f"{drive}/_aliases"] = np.array(json.dumps(alias, sort_keys=True))
    np.savez_compressed(REFERENCE_NPZ, **payload)
    print(REFERENCE_NPZ, REFERENCE_NPZ.stat().st_size, "bytes")


if __name__ == "__main__":
    main()
