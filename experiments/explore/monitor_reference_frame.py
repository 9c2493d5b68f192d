"""Exploration (not part of the package): does the joint EM-GMM monitor of seed 000 classify
held-out episodes better when the pose signals are taken relative to a pose the cell measured
itself — the flange at the end of stage 1, the declared constrained state — instead of in the
nominal hole frame? Same split and samples as `multipih experiment monitoring` (30 % of the
episodes held out, 2000 training / 250 test samples per state, seed 3000), on the committed
episodes of results/monitoring.

    python experiments/explore/monitor_reference_frame.py Q1     # Q2, Q3

Results and what they mean: docs/monitoring.md, "What was tried".
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from multipih.monitoring.dataset import LabelledEpisode, per_state_sample, split_by_episode
from multipih.monitoring.gmm import GMMMonitor
from multipih.monitoring.labels import STATE_NAMES

ROOT = Path(__file__).resolve().parents[2]
SEED = 3000
Features = Callable[[LabelledEpisode], np.ndarray]


def nominal(e: LabelledEpisode) -> np.ndarray:
    return e.X


def _relative(e: LabelledEpisode, from_stage: int) -> np.ndarray:
    """The pose signals minus the pose at the end of stage 1, from stage ``from_stage`` on."""
    X = e.X.copy()
    last_stage1 = np.flatnonzero(e.stage == 0)
    ref = X[last_stage1[-1], 6:12].copy()
    X[e.stage >= from_stage, 6:12] -= ref
    return X


def relative_after_stage1(e: LabelledEpisode) -> np.ndarray:
    return _relative(e, 1)


def relative_in_stage3(e: LabelledEpisode) -> np.ndarray:
    return _relative(e, 2)


def score(eps: list[LabelledEpisode], feat: Features, by_stage: bool) -> tuple[float, dict]:
    tr, te = split_by_episode(len(eps), 0.3, SEED)
    X_tr = np.concatenate([feat(eps[i]) for i in tr])
    y_tr = np.concatenate([eps[i].y for i in tr])
    g_tr = np.concatenate([eps[i].stage for i in tr])
    X_te = np.concatenate([feat(eps[i]) for i in te])
    y_te = np.concatenate([eps[i].y for i in te])
    g_te = np.concatenate([eps[i].stage for i in te])
    a = per_state_sample(y_tr, 2000, SEED)
    b = per_state_sample(y_te, 250, SEED + 1)
    if not by_stage:
        pred = (
            GMMMonitor("joint", k_range=range(1, 7), seed=SEED)
            .fit(X_tr[a], y_tr[a])
            .predict(X_te[b])
        )
    else:  # one monitor per strategy stage, with the stage's state frequencies as the prior
        pred = np.full(b.size, -1)
        for g in np.unique(g_te[b]):
            ia, ib = a[g_tr[a] == g], np.flatnonzero(g_te[b] == g)
            states = np.unique(y_tr[ia])
            if states.size == 1:
                pred[ib] = states[0]
            elif states.size > 1:
                m = GMMMonitor("joint", k_range=range(1, 7), seed=SEED).fit(X_tr[ia], y_tr[ia])
                prior = np.log([np.mean(y_tr[g_tr == g] == s) + 1e-9 for s in m.states_])
                pred[ib] = m.states_[np.argmax(m.log_likelihood(X_te[b][ib]) + prior, axis=1)]
    y = y_te[b]
    per = {STATE_NAMES[s]: round(100 * float(np.mean(pred[y == s] == s)), 1) for s in np.unique(y)}
    return 100 * float(np.mean(pred == y)), per


def main() -> None:
    set_name = sys.argv[1] if len(sys.argv) > 1 else "Q1"
    files = sorted((ROOT / "results/monitoring/episodes").glob(f"{set_name}_*.npz"))
    eps = [LabelledEpisode.load(p) for p in files]
    variants: list[tuple[str, Features, bool]] = [
        ("nominal frame", nominal, False),
        ("relative after stage 1", relative_after_stage1, False),
        ("relative in stage 3", relative_in_stage3, False),
        ("relative in stage 3, per stage", relative_in_stage3, True),
    ]
    for name, feat, by_stage in variants:
        t0 = time.perf_counter()
        csr, per = score(eps, feat, by_stage)
        dt = time.perf_counter() - t0
        print(f"{set_name} | {name} | {csr:.1f} % | {per} | {dt:.0f} s", flush=True)


if __name__ == "__main__":
    main()
