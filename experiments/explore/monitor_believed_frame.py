"""Exploration (not part of the package): the joint EM-GMM monitor with the plate's tilts in the
*believed* peg frame instead of the flange's.

The twelve signals' pose is that of {p̄} (the flange through the nominal grasp) in the nominal
hole frame; the peg frame is {p̄} turned about Y by the grasp tilt θ (T_p = T_p̄ R_y(θ), up to
the out-of-plane grasp errors), and a cell knows θ only as its belief θ₀ (± 10°) until stage 2
estimates θ̂ (MAE 0.2-0.5°). Here r_x, r_y, r_z are replaced by those of T_p̄ R_y(θ_b), θ_b = θ₀
before the estimate and θ̂ after it (what the strategy knows at that step), and — as an upper
bound the cell cannot have — by the true peg frame's. Same split and samples as `multipih
experiment monitoring` (30 % of the episodes held out, 2000 training / 250 test samples per
state, seed 3000), the hole-invariant subset (the wrench, z, r_x, r_y).

Episodes: recorded by /work/s12/monb_record.py-style loops (the monitoring protocol's seeds
3000 + i, every 5th step) that also keep θ̂, θ₀ and the truth's T_h_p; the folder is the first
argument.

    python experiments/explore/monitor_believed_frame.py EPISODES_DIR Q1 Q2 Q3
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from multipih.geometry.transforms import roty, so3_log
from multipih.monitoring import HOLE_INVARIANT_SIGNALS
from multipih.monitoring.dataset import per_state_sample, split_by_episode

sys.path.insert(0, str(Path(__file__).resolve().parent))
from monitor_signal_subsets import SEED, score


def tilts_deg(T_h_frames: np.ndarray, theta_rad: np.ndarray | None) -> np.ndarray:
    """r_x, r_y, r_z [deg] of each frame, turned about its Y by ``theta_rad`` (per sample)."""
    out = np.empty((T_h_frames.shape[0], 3))
    for k, T in enumerate(T_h_frames):
        R = T[:3, :3] if theta_rad is None else T[:3, :3] @ roty(float(theta_rad[k]))
        out[k] = np.degrees(so3_log(R))
    return out


def variants(d: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    X = np.asarray(d["X"], dtype=float)
    th_b = np.where(np.isnan(d["theta_hat"]), float(d["theta0"]), d["theta_hat"])
    believed = X.copy()
    believed[:, 9:12] = tilts_deg(d["T_h_pbar"], th_b)
    truth = X.copy()
    truth[:, 9:12] = tilts_deg(d["T_h_p"], None)
    return {"flange {p̄} (today)": X, "believed θ̂ frame": believed, "true peg frame (oracle)": truth}


def main(folder: Path, sets: list[str]) -> None:
    for s in sets:
        eps = [dict(np.load(p)) for p in sorted(folder.glob(f"{s}_*.npz"))]
        tr_idx, te_idx = split_by_episode(len(eps), 0.3, SEED)
        y_tr = np.concatenate([eps[i]["y"] for i in tr_idx]).astype(np.int64)
        y_te = np.concatenate([eps[i]["y"] for i in te_idx]).astype(np.int64)
        tr = per_state_sample(y_tr, 2000, SEED)
        te = per_state_sample(y_te, 250, SEED + 1)
        vs = [variants(e) for e in eps]
        for name in vs[0]:
            X_tr = np.concatenate([vs[i][name] for i in tr_idx])
            X_te = np.concatenate([vs[i][name] for i in te_idx])
            score(
                f"{s} ({len(eps)} episodes) | {name:24s}",
                HOLE_INVARIANT_SIGNALS,
                (X_tr[tr], y_tr[tr]),
                (X_te, y_te),
                te,
            )


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2:] or ["Q1", "Q2", "Q3"])
