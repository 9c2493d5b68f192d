"""Exploration (not part of the package): the joint EM-GMM monitor on subsets of seed 000's
twelve signals — without the pose components that the episode's drawn hole pose shifts (x, y,
r_z in the nominal hole frame) and a few smaller subsets. Same split and samples as `multipih
experiment monitoring` (30 % of the episodes held out, 2000 training / 250 test samples per
state, seed 3000), on the committed episodes of results/monitoring.

    python experiments/explore/monitor_signal_subsets.py Q1 Q2 Q3

The package's variant (`HOLE_INVARIANT_SIGNALS`, the experiment's `gmm_joint_hole`) is the
second subset, chosen for the reason in its docstring, not for its score: the five subsets were
run together, and it is not the best of them on every set. Results: docs/monitoring.md.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from multipih.monitoring import HOLE_INVARIANT_SIGNALS, SIGNALS
from multipih.monitoring.dataset import LabelledEpisode, per_state_sample, split_by_episode
from multipih.monitoring.gmm import GMMMonitor

ROOT = Path(__file__).resolve().parents[2]
SEED = 3000
WRENCH = SIGNALS[:6]
SUBSETS: dict[str, tuple[str, ...]] = {
    "all twelve": SIGNALS,
    "without x, y, r_z": HOLE_INVARIANT_SIGNALS,
    "wrench + z": (*WRENCH, "z_mm"),
    "wrench + z + r_y": (*WRENCH, "z_mm", "r_y_deg"),
    "f_z, m_y + z + r_y": ("f_z_n", "m_y_nm", "z_mm", "r_y_deg"),
}


def main(sets: list[str]) -> None:
    for s in sets:
        paths = sorted((ROOT / "results" / "monitoring" / "episodes").glob(f"{s}_*.npz"))
        eps = [LabelledEpisode.load(p) for p in paths]
        tr_idx, te_idx = split_by_episode(len(eps), 0.3, SEED)
        X_tr = np.concatenate([eps[i].X for i in tr_idx])
        y_tr = np.concatenate([eps[i].y for i in tr_idx])
        X_te = np.concatenate([eps[i].X for i in te_idx])
        y_te = np.concatenate([eps[i].y for i in te_idx])
        tr = per_state_sample(y_tr, 2000, SEED)
        te = per_state_sample(y_te, 250, SEED + 1)
        for name, names in SUBSETS.items():
            score(f"{s} | {name:20s}", names, (X_tr[tr], y_tr[tr]), (X_te, y_te), te)


def score(
    label: str,
    names: tuple[str, ...],
    train: tuple[np.ndarray, np.ndarray],
    held_out: tuple[np.ndarray, np.ndarray],
    te: np.ndarray,
) -> None:
    """Fit the joint EM-GMM on ``names`` and print its CSR on the held-out samples ``te`` and
    on every held-out sample."""
    X_te, y_te = held_out
    t0 = time.perf_counter()
    mon = GMMMonitor("joint", k_range=range(1, 7), seed=SEED, signals=names)
    mon.fit(*train)
    csr = float(np.mean(mon.predict(X_te[te]) == y_te[te]))
    steps = float(np.mean(mon.predict(X_te) == y_te))
    print(
        f"{label} | CSR {100 * csr:5.1f} % | every held-out step "
        f"{100 * steps:5.1f} % | fit {time.perf_counter() - t0:5.1f} s",
        flush=True,
    )


if __name__ == "__main__":
    main(sys.argv[1:] or ["Q1", "Q2", "Q3"])
