"""Contact-state monitoring from F/T: seed 000's EM-GMM monitor and its baselines on labelled
whole-strategy episodes, scored on held-out episodes.

``multipih experiment monitoring --sets Q1 Q2 Q3 --episodes 20 --out DIR`` records N honest
pipeline episodes per set (resumable trials, one ``episodes/<id>.npz`` each: per 10 ms the
twelve signals of seed 000 from measurements and the true contact state from the simulator,
:mod:`multipih.monitoring`), then per set splits them **by episode** (``--test-fraction`` of
the episodes are never seen in training), draws seed 000's test protocol (up to 250 samples per
state from the test episodes) and fits, times and scores every monitor: EM-GMM per signal (seed
000), EM-GMM joint (ours, K by BIC), the conventional fuzzy classifier and stochastic gradient
boosting. The same monitors scored on a split by *sample* (every episode in both halves) show
how much the autocorrelation of neighbouring samples flatters a classifier. Training uses up to
``--train-per-state`` samples per state (spread over the training episodes). Writes
``monitoring.md`` / ``monitoring.csv`` (the classification success rate, CSR, and the training
time beside seed 000's Tables 1–4), ``confusion_<set>.png`` (the joint EM-GMM's confusion matrix
on the held-out episodes), ``summary.json``. On the same split, seed 003's recogniser
(:mod:`multipih.monitoring.hmm`: windowed DFT of the wrench, LBG codebooks of 64–512 words,
one 5-state discrete HMM per state, evenly distributed or left-to-right) classifies sequences of
``--hmm-seq`` windows; its table is ``monitoring_hmm.md``.
"""

from __future__ import annotations

import argparse
import csv
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import git_revision
from multipih.experiment.options import (
    add_sets_argument,
    check_sets,
    existing,
    json_text,
    print_report,
)
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
)
from multipih.monitoring import (
    HOLE_INVARIANT_SIGNALS,
    N_SIGNALS,
    STATE_NAMES,
    BoostingClassifier,
    FuzzyClassifier,
    GMMMonitor,
    LabelRules,
    label_state,
    signals,
)
from multipih.monitoring.dataset import (
    LabelledEpisode,
    per_state_sample,
    split_by_episode,
    split_by_sample,
)
from multipih.sim import Observation

#: seed 000's classification success rates [%] (Tables 1-4: two test sets) and training times [s]
PAPER = {
    "EM-GMM": ("95.1 / 97.4", "15.8"),
    "GS-FCA": ("71.4 / 73.6", "197.9"),
    "SGB": ("67.5 / 68.7", "77.2"),
    "CFC": ("30.8 / 32.5", "0.001"),
}
METHODS = ("gmm_joint_hole", "gmm_joint_believed", "gmm_joint", "gmm_per_signal", "fuzzy", "sgb")
LABELS = {
    "gmm_joint_hole": "EM-GMM, joint, without the hole-pose signals x, y, r_z (ours)",
    "gmm_joint_believed": "EM-GMM, joint, the same signals, tilts in the believed peg frame (ours)",
    "gmm_joint": "EM-GMM, joint full covariance, all twelve signals (ours)",
    "gmm_per_signal": "EM-GMM, per signal, 3 components (seed 000)",
    "fuzzy": "conventional fuzzy classifier (CFC)",
    "sgb": "stochastic gradient boosting (SGB)",
}
PAPER_ROW = {
    "gmm_joint_hole": "EM-GMM",
    "gmm_joint_believed": "EM-GMM",
    "gmm_joint": "EM-GMM",
    "gmm_per_signal": "EM-GMM",
    "fuzzy": "CFC",
    "sgb": "SGB",
}
#: the monitor run in the loop and saved (``monitor_<set>.npz``), the first of these scored:
#: chosen for its signals, not by its score — they do not carry the episode's hole-pose error
#: (``HOLE_INVARIANT_SIGNALS``), and in the believed peg frame its tilts carry the grasp tilt to
#: stage 2's accuracy instead of the belief's ±10° (episodes recorded before θ_b was kept give
#: the {p̄}-frame one); every joint variant is also scored in the loop
IN_LOOP_ORDER = ("gmm_joint_believed", "gmm_joint_hole")
ONLINE_SCORED = ("gmm_joint_hole", "gmm_joint_believed", "gmm_joint")
#: the frame of each method's tilts (``"pbar"`` unless named: as recorded)
FRAMES = {"gmm_joint_believed": "believed"}
_STAGES = {"stage1": 0, "stage2": 1, "stage3": 2}
OUTPUTS = (
    "results.jsonl",
    "settings.json",
    "summary.json",
    "monitoring.md",
    "monitoring_hmm.md",
    "monitoring.csv",
)


def record_episode(
    set_name: str,
    seed: int,
    *,
    every: int = 5,
    rules: LabelRules | None = None,
) -> LabelledEpisode:
    """One honest pipeline episode (the default truth spread) and its labelled samples, every
    ``every``-th control step."""
    from multipih.experiment.pipeline import _sim, make_strategy, run_episode
    from multipih.scenario import draw_scenario

    sim = _sim(set_name, "ur5e")
    ps = sim.peg_set
    scn = draw_scenario(ps, np.random.default_rng(seed))
    strategy = make_strategy(sim, seed=seed, belief=scn.belief)
    T_h = sim.info.T_world_h  # the nominal hole frame: what the cell knows
    theta0 = math.radians(scn.belief.grasp_tilt_deg)
    X, y, t, st, th = [], [], [], [], []
    k = 0

    def sample(obs: Observation, st_: Any) -> None:
        nonlocal k
        k += 1
        if k % every:
            return
        X.append(signals(obs, T_h))
        y.append(int(label_state(sim.ground_truth(with_contacts=True), ps, rules)))
        t.append(obs.t_s)
        st.append(_STAGES.get(st_.stage.value, 3))
        # the grasp tilt the cell believes now: θ₀, then stage 2's θ̂
        th.append(theta0 if st_.theta_hat_rad is None else st_.theta_hat_rad)

    # the pipeline's own episode loop (it ends on the strategy's claim or abort)
    run_episode(sim, strategy, seed=seed, deviation=scn.truth, record=False, on_step=sample)
    return LabelledEpisode(
        X=np.asarray(X, dtype=float).reshape(-1, N_SIGNALS),
        y=np.asarray(y, dtype=np.int64),
        t_s=np.asarray(t, dtype=float),
        stage=np.asarray(st, dtype=np.int64),
        set_name=set_name,
        seed=int(seed),
        success=bool(sim.outcome.success),
        theta_belief_rad=np.asarray(th, dtype=float),
    )


def recorded_episodes(
    out: Path, specs: list[dict[str, Any]], settings: dict[str, Any]
) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """``--evaluate-only``: the rows of episodes recorded earlier in ``out`` with the same
    settings (the code may differ: the evaluation is re-run with this code, the recording is
    not), and where they came from. A missing episode or other settings are a ConfigError."""
    import json

    from multipih.exceptions import ConfigError
    from multipih.experiment.runner import SETTINGS, load_results

    f = out / SETTINGS
    if not f.is_file():
        raise ConfigError(
            f"--evaluate-only: expected episodes recorded in {str(out)!r} (its {SETTINGS}), got "
            "none; run without --evaluate-only to record them"
        )
    stored = json.loads(f.read_text(encoding="utf-8"))
    old = stored.get("settings", {})
    diff = [
        f"{k}: stored {old.get(k)!r}, now {v!r}" for k, v in settings.items() if old.get(k) != v
    ]
    if diff:
        raise ConfigError(
            f"--evaluate-only: {out} was recorded with other settings ({'; '.join(diff)})"
        )
    done = load_results(out)
    missing = [sp["id"] for sp in specs if sp["id"] not in done]
    if missing:
        raise ConfigError(
            f"--evaluate-only: expected {len(specs)} recorded episodes in {out}, {len(missing)} "
            f"missing ({', '.join(missing[:5])}{' ...' if len(missing) > 5 else ''}); run without "
            "--evaluate-only to record them"
        )
    prov = {"episodes_revision": stored.get("revision"), "episodes_code": old.get("code")}
    return [done[sp["id"]] for sp in specs], prov


def episode_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One recorded episode (module level, for ``run_trials``)."""
    ep = record_episode(spec["set"], int(spec["seed"]), every=int(spec["every"]))
    path = ep.save(Path(spec["out"]) / "episodes" / f"{spec['id']}.npz")
    counts = {STATE_NAMES[s]: int(np.count_nonzero(ep.y == s)) for s in range(len(STATE_NAMES))}
    return {
        "set": spec["set"],
        "seed": int(spec["seed"]),
        "success": ep.success,
        "samples": int(ep.y.shape[0]),
        "counts": counts,
        "path": str(path),
    }


#: the contact states each stage of the strategy moves through (what a monitor that disagrees
#: with the stage is measured against): stage 1 searches the top face and adjusts into the
#: constrained state; stage 2 estimates in it, lifts the plate off (free), turns and shifts it
#: in free space and may touch on the way back; stage 3 approaches from above (free), touches,
#: and inserts from the residual tilt to the seat (never from the constrained state's tilt).
#: The retract and done phases accept any state. (Until the ninth session stages 2 and 3
#: lacked free and touch, and their own lift and approach counted as conflicts: 438 + 236 of
#: one Q1 episode's conflicting steps.) The true states of the 20 labelled Q1 episodes of
#: results/monitoring, in recorded steps: stage 2 free 8589, touch 389, constrained 2269;
#: stage 3 free 5665, touch 570, tilted 6279, aligned 11818, seated 565.
STAGE_STATES = {
    "stage1": frozenset({"free", "touch", "constrained"}),
    "stage2": frozenset({"free", "touch", "constrained", "tilted"}),
    "stage3": frozenset({"free", "touch", "tilted", "aligned", "seated"}),
}


class InLoopScore:
    """Runs an :class:`~multipih.monitoring.online.OnlineMonitor` inside an episode (as a
    ``run_episode`` step hook) and scores it: every step the monitor reads the observation and
    its wall time is taken; every ``every``-th step its state is compared with the true label
    (the simulator's, for scoring only) and with the strategy's stage (:data:`STAGE_STATES`)."""

    def __init__(
        self, sim: Any, monitor: Any, every: int = 5, theta0_rad: float | None = None
    ) -> None:
        self.sim, self.monitor, self.every = sim, monitor, int(every)
        # a believed-frame monitor's grasp tilt before stage 2's estimate: the belief θ₀
        self.theta0_rad = theta0_rad
        self.k = 0
        self.us: list[float] = []
        self.scored = self.agree = self.conflict = 0
        self.conflicts: dict[str, int] = {}
        #: the track, one reading per step (for the episode file: :meth:`attach`)
        self.states: list[int] = []
        self.probas: list[np.ndarray] = []

    def __call__(self, obs: Observation, strategy: Any) -> None:
        if getattr(self.monitor, "needs_grasp_tilt", False):
            theta = strategy.theta_hat_rad
            theta = self.theta0_rad if theta is None else theta
            if theta is not None:
                self.monitor.set_grasp_tilt(theta)
        t0 = time.perf_counter()
        reading = self.monitor.update(obs)
        self.us.append((time.perf_counter() - t0) * 1e6)
        self.states.append(int(reading.state))
        self.probas.append(np.asarray(reading.proba, dtype=np.float32))
        self.k += 1
        if self.k % self.every:
            return
        truth = label_state(self.sim.ground_truth(with_contacts=True), self.sim.peg_set)
        name = STATE_NAMES[int(reading.state)]
        self.scored += 1
        self.agree += int(int(truth) == int(reading.state))
        allowed = STAGE_STATES.get(strategy.stage.value)
        if allowed is not None and name not in allowed:
            self.conflict += 1
            key = f"{strategy.stage.value}:{name}"
            self.conflicts[key] = self.conflicts.get(key, 0) + 1

    def attach(self, episode: Any, source: str) -> Any:
        """The episode with this monitor's track (format version 2; one reading per recorded
        step: the hook runs once per step, as the recorder) and its scores in the meta."""
        n = episode.n_steps
        if len(self.states) != n:
            raise DataFormatError(
                f"monitor track: expected one reading per recorded step ({n}), "
                f"got {len(self.states)}"
            )
        proba = np.stack(self.probas) if self.probas else np.zeros((0, len(STATE_NAMES)))
        return episode.with_monitor(
            np.asarray(self.states), proba, list(STATE_NAMES), source=source, **self.row()
        )

    def row(self) -> dict[str, Any]:
        us = np.asarray(self.us) if self.us else np.full(1, np.nan)
        n = max(self.scored, 1)
        return {
            "monitor_agreement": self.agree / n if self.scored else float("nan"),
            "monitor_scored_steps": self.scored,
            "monitor_stage_conflict": self.conflict / n if self.scored else float("nan"),
            "monitor_conflicts": ";".join(f"{k}={v}" for k, v in sorted(self.conflicts.items())),
            "monitor_us_median": float(np.median(us)),
            "monitor_us_p999": float(np.percentile(us, 99.9)),
            "monitor_us_max": float(us.max()),
        }


def _make(method: str, seed: int) -> Any:
    if method in ("gmm_joint_hole", "gmm_joint_believed"):
        return GMMMonitor(
            "joint",
            k_range=range(1, 7),
            seed=seed,
            signals=HOLE_INVARIANT_SIGNALS,
            frame=FRAMES.get(method, "pbar"),
        )
    if method == "gmm_joint":
        return GMMMonitor("joint", k_range=range(1, 7), seed=seed)
    if method == "gmm_per_signal":
        return GMMMonitor("per_signal", per_signal_k=3, seed=seed)
    if method == "fuzzy":
        return FuzzyClassifier()
    return BoostingClassifier(n_estimators=100, subsample=0.5, seed=seed)


def _per_step_us(model: Any, X: np.ndarray, n: int = 300) -> float:
    """Median wall time of one single-sample prediction [µs] (the in-loop cost)."""
    t = []
    for i in range(min(n, X.shape[0])):
        x = X[i : i + 1]
        t0 = time.perf_counter()
        model.predict(x)
        t.append(time.perf_counter() - t0)
    return float(np.median(t) * 1e6) if t else float("nan")


def _counts(y: np.ndarray) -> dict[str, int]:
    return {STATE_NAMES[int(s)]: int(np.count_nonzero(y == s)) for s in np.unique(y)}


def evaluate_online(
    model: GMMMonitor, episodes: list[LabelledEpisode], dt_s: float
) -> dict[str, Any]:
    """The monitor as it runs in the loop (:class:`~multipih.monitoring.online.OnlineMonitor`),
    over every recorded step of whole episodes, per-sample (``raw``) and with the forward filter
    (``filtered``, the default ``dwell_s``): the fraction of steps whose state is the true one,
    overall, per true state and per strategy stage. The signals are in the model's frame (as
    recorded, or the believed frame from each step's θ_b)."""
    from multipih.monitoring.online import OnlineMonitor, OnlineMonitorConfig

    out: dict[str, Any] = {"dt_s": dt_s, "steps": int(sum(e.y.shape[0] for e in episodes))}
    for name, cfg in (
        ("raw", OnlineMonitorConfig(dt_s=dt_s, dwell_s=None)),
        ("filtered", OnlineMonitorConfig(dt_s=dt_s)),
    ):
        pred, true, stage = [], [], []
        for e in episodes:
            mon = OnlineMonitor(model, np.eye(4), cfg)  # recorded signals: no frame needed
            X = e.in_frame(model.frame)
            pred.append(
                [int(mon.update_signals(x, t).state) for x, t in zip(X, e.t_s, strict=True)]
            )
            true.append(e.y)
            stage.append(e.stage)
        P, Y, S = np.concatenate(pred), np.concatenate(true), np.concatenate(stage)
        out[name] = {
            "agreement": float(np.mean(P == Y)) if Y.size else float("nan"),
            "per_state": {STATE_NAMES[s]: float(np.mean(P[Y == s] == s)) for s in np.unique(Y)},
            "per_stage": {
                n: float(np.mean(P[S == k] == Y[S == k]))
                for n, k in _STAGES.items()
                if (S == k).any()
            },
            "dwell_s": cfg.dwell_s,
        }
    return out


def evaluate_set(
    episodes: list[LabelledEpisode],
    *,
    test_fraction: float,
    train_per_state: int,
    test_per_state: int,
    seed: int,
    every: int = 5,
    save_monitor: Path | None = None,
) -> dict[str, Any]:
    """Fit and score every monitor on one set's episodes (see the module docstring). The joint
    EM-GMM is also run as the in-loop monitor over the whole held-out episodes
    (:func:`evaluate_online`) and, with ``save_monitor``, saved there (plain arrays)."""
    tr_idx, te_idx = split_by_episode(len(episodes), test_fraction, seed)
    y_tr_all = np.concatenate([episodes[i].y for i in tr_idx])
    y_te_all = np.concatenate([episodes[i].y for i in te_idx])
    tr = per_state_sample(y_tr_all, train_per_state, seed)
    te = per_state_sample(y_te_all, test_per_state, seed + 1)
    y_tr, y_te = y_tr_all[tr], y_te_all[te]
    # the leaky comparison: every episode's samples in both halves
    y_all = np.concatenate([e.y for e in episodes])
    s_tr, s_te = split_by_sample(y_all.shape[0], test_fraction, seed)
    s_tr = s_tr[per_state_sample(y_all[s_tr], train_per_state, seed)]
    s_te = s_te[per_state_sample(y_all[s_te], test_per_state, seed + 1)]
    recorded_theta = all(e.theta_belief_rad is not None for e in episodes)
    in_loop = next(m for m in IN_LOOP_ORDER if recorded_theta or FRAMES.get(m) != "believed")
    frames: dict[str, dict[str, np.ndarray]] = {}

    def arrays(frame: str) -> dict[str, np.ndarray]:
        """The training, test and leaky arrays of the signals in ``frame`` (once per frame)."""
        if frame not in frames:
            Xs = [e.in_frame(frame) for e in episodes]
            X_all = np.concatenate(Xs)
            frames[frame] = {
                "tr": np.concatenate([Xs[i] for i in tr_idx])[tr],
                "te": np.concatenate([Xs[i] for i in te_idx])[te],
                "all": X_all,
            }
        return frames[frame]

    out: dict[str, Any] = {
        "train_episodes": [int(episodes[i].seed) for i in tr_idx],
        "test_episodes": [int(episodes[i].seed) for i in te_idx],
        "train_samples": {
            STATE_NAMES[s]: int(np.count_nonzero(y_tr == s)) for s in np.unique(y_tr)
        },
        "test_samples": {STATE_NAMES[s]: int(np.count_nonzero(y_te == s)) for s in np.unique(y_te)},
        "methods": {},
    }
    n_states = len(STATE_NAMES)
    for m in METHODS:
        frame = FRAMES.get(m, "pbar")
        if frame == "believed" and not recorded_theta:
            out.setdefault("skipped", {})[m] = (
                "the episodes were recorded without the believed grasp tilt (format version 1)"
            )
            continue
        A = arrays(frame)
        X_tr, X_te, X_all = A["tr"], A["te"], A["all"]
        t0 = time.perf_counter()
        model = _make(m, seed).fit(X_tr, y_tr)
        fit_s = time.perf_counter() - t0
        pred = model.predict(X_te)
        conf = np.zeros((n_states, n_states), dtype=np.int64)
        for a, b in zip(y_te, pred, strict=True):
            conf[int(a), int(b)] += 1
        per_state = {STATE_NAMES[s]: float(np.mean(pred[y_te == s] == s)) for s in np.unique(y_te)}
        leaky = _make(m, seed).fit(X_all[s_tr], y_all[s_tr])
        csr_sample = float(np.mean(leaky.predict(X_all[s_te]) == y_all[s_te]))
        out["methods"][m] = {
            "csr_episode": float(np.mean(pred == y_te)),
            "csr_sample": csr_sample,
            "csr_per_state": per_state,
            "fit_s": fit_s,
            "predict_us": _per_step_us(model, X_te),
            "confusion": conf.tolist(),
        }
        if m in ONLINE_SCORED:
            online = evaluate_online(model, [episodes[i] for i in te_idx], 0.002 * every)
            out.setdefault("online_by_method", {})[m] = online
            if m == in_loop:
                out["online"] = {**online, "monitor": m}
                if save_monitor is not None:
                    model.save(save_monitor)
    return out


def evaluate_hmm(
    episodes: list[LabelledEpisode],
    *,
    test_fraction: float,
    seed: int,
    sizes: tuple[int, ...] = (64, 128, 256, 512),
    window: int = 32,
    hop: int = 8,
    n_freq: int = 8,
    seq_len: int = 10,
) -> dict[str, Any]:
    """Seed 003's recogniser on the same episode split as :func:`evaluate_set`: CSR over the
    test episodes' sequences, per codebook size and initialisation."""
    from multipih.monitoring.hmm import (
        HMMRecogniser,
        LBGCodebook,
        dft_features,
        state_sequences,
        window_labels,
    )

    tr_idx, te_idx = split_by_episode(len(episodes), test_fraction, seed)
    feats = []
    for e in episodes:
        F, ends = dft_features(e.X[:, :6], window=window, hop=hop, n_freq=n_freq)
        feats.append((F, window_labels(e.y, ends, window) if len(ends) else ends))
    F_tr = np.concatenate([feats[i][0][feats[i][1] >= 0] for i in tr_idx])
    out: dict[str, Any] = {"window": window, "hop": hop, "n_freq": n_freq, "seq_len": seq_len}
    for size in sizes:
        if F_tr.shape[0] < size:
            out[str(size)] = {"error": f"{F_tr.shape[0]} training windows < {size} codewords"}
            continue
        t0 = time.perf_counter()
        cb = LBGCodebook(size, seed=seed).fit(F_tr)
        t_cb = time.perf_counter() - t0
        train: dict[int, list[np.ndarray]] = {}
        for i in tr_idx:
            seqs, labels = state_sequences(feats[i][1], cb.encode(feats[i][0]), seq_len)
            for q, lab in zip(seqs, labels, strict=True):
                train.setdefault(int(lab), []).append(q)
        test_q: list[np.ndarray] = []
        test_y: list[int] = []
        for i in te_idx:
            seqs, labels = state_sequences(feats[i][1], cb.encode(feats[i][0]), seq_len)
            test_q += seqs
            test_y += [int(v) for v in labels]
        res: dict[str, Any] = {"codebook_s": t_cb}
        for init in ("ed", "lr"):
            t0 = time.perf_counter()
            rec = HMMRecogniser(size, init=init, seed=seed).fit(train)
            fit_s = time.perf_counter() - t0
            pred = rec.predict(test_q) if test_q else np.zeros(0)
            yt = np.asarray(test_y)
            res[init] = {
                "csr": float(np.mean(pred == yt)) if test_q else float("nan"),
                "fit_s": fit_s,
                "test_sequences": len(test_q),
                "csr_per_state": {
                    STATE_NAMES[s]: float(np.mean(pred[yt == s] == s)) for s in np.unique(yt)
                },
            }
        out[str(size)] = res
    return out


def _confusion_png(path: Path, conf: np.ndarray, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = conf.sum(axis=1, keepdims=True)
    frac = np.divide(conf, rows, out=np.zeros(conf.shape), where=rows > 0)
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    im = ax.imshow(frac, vmin=0.0, vmax=1.0, cmap="Blues")
    n = conf.shape[0]
    ax.set_xticks(range(n), STATE_NAMES, rotation=30, ha="right")
    ax.set_yticks(range(n), STATE_NAMES)
    ax.set_xlabel("predicted state")
    ax.set_ylabel("true state")
    for i in range(n):
        for j in range(n):
            if conf[i, j]:
                ax.text(
                    j,
                    i,
                    f"{conf[i, j]}",
                    ha="center",
                    va="center",
                    color="white" if frac[i, j] > 0.5 else "black",
                    fontsize=9,
                )
    ax.set_title(title, fontsize=10)
    fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="fraction of the true state")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_tables(out: Path, summary: dict[str, Any]) -> None:
    lines = [
        "| set | monitor | CSR, held-out episodes | CSR, split by sample (leaks) "
        "| training time [s] | per-step prediction [µs] | seed 000: CSR [%] / training [s] |",
        "|---|---|---|---|---|---|---|",
    ]
    rows = []
    for s, e in summary.items():
        if s.startswith("_"):
            continue
        for m, r in e["methods"].items():
            paper = PAPER_ROW[m]
            pc, pt = PAPER[paper]
            lines.append(
                f"| {s} | {LABELS[m]} | {100 * r['csr_episode']:.1f} % | "
                f"{100 * r['csr_sample']:.1f} % | {r['fit_s']:.2f} | {r['predict_us']:.0f} | "
                f"{paper}: {pc} / {pt} |"
            )
            rows.append({"set": s, "method": m, **{k: v for k, v in r.items() if k != "confusion"}})
    on = [
        (s, m, o)
        for s, e in summary.items()
        if not s.startswith("_")
        for m, o in (e.get("online_by_method") or {"gmm_joint": e.get("online")}).items()
        if o
    ]
    if on:
        saved = sorted({str(e["online"]["monitor"]) for k, e in summary.items() if k[0] != "_"})
        lines += [
            "",
            "The joint EM-GMMs as the in-loop monitor (`multipih.monitoring.online`), over every "
            "recorded step of the whole held-out episodes (no per-state sampling: the states in "
            f"the proportions an episode has them); `{'`, `'.join(saved)}` is the one saved and "
            "run in the loop:",
            "",
            "| set | monitor | steps | per-sample | forward filter | worst state, filtered |",
            "|---|---|---|---|---|---|",
        ]
        for s, m, o in on:
            f = o["filtered"]
            worst = min(f["per_state"].items(), key=lambda kv: kv[1]) if f["per_state"] else None
            lines.append(
                f"| {s} | {m} | {o['steps']} at {1e3 * o['dt_s']:.0f} ms | "
                f"{100 * o['raw']['agreement']:.1f} % | {100 * f['agreement']:.1f} % "
                f"(dwell {f['dwell_s']} s) | "
                + (f"{worst[0]} {100 * worst[1]:.1f} % |" if worst else "— |")
            )
    skipped = [
        (s, m, why)
        for s, e in summary.items()
        if not s.startswith("_")
        for m, why in (e.get("skipped") or {}).items()
    ]
    if skipped:
        lines += ["", "Not scored:", ""]
        lines += [f"- {s}, {LABELS[m]}: {why}" for s, m, why in skipped]
    text = "\n".join(lines) + "\n"
    (out / "monitoring.md").write_text(text, encoding="utf-8")
    hl = [
        "| set | codebook | ED-HMM CSR | LR-HMM CSR | test sequences | training (codebook + "
        "ED / LR) [s] |",
        "|---|---|---|---|---|---|",
    ]
    for s, e in summary.items():
        for size, r in sorted(
            ((k, v) for k, v in e.get("hmm", {}).items() if k.isdigit()), key=lambda kv: int(kv[0])
        ):
            if "error" in r:
                hl.append(f"| {s} | {size} | — | — | — | {r['error']} |")
                continue
            hl.append(
                f"| {s} | {size} | {100 * r['ed']['csr']:.1f} % | {100 * r['lr']['csr']:.1f} % | "
                f"{r['ed']['test_sequences']} | {r['codebook_s']:.1f} + {r['ed']['fit_s']:.1f} / "
                f"{r['lr']['fit_s']:.1f} |"
            )
    hl.append(
        "\nSeed 003 (Table 2, edge contacts, five-state HMMs): 73.3–83.3 % over codebooks 64–512 "
        "and training batches 10–30."
    )
    (out / "monitoring_hmm.md").write_text("\n".join(hl) + "\n", encoding="utf-8")
    keys = ["set", "method", "csr_episode", "csr_sample", "fit_s", "predict_us"]
    with (out / "monitoring.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_sets_argument(p, default=["Q1", "Q2", "Q3"], what="all in the one --out")
    p.add_argument("--episodes", type=int, default=20, help="episodes per set (default 20)")
    p.add_argument("--out", required=True, help="output folder (resumable)")
    p.add_argument("--seed", type=int, default=3000, help="first episode seed (default 3000)")
    p.add_argument(
        "--every", type=int, default=5, help="record every n-th 2 ms step (default 5: 100 Hz)"
    )
    p.add_argument(
        "--test-fraction",
        type=float,
        default=0.3,
        help="fraction of the episodes held out for testing (default 0.3)",
    )
    p.add_argument(
        "--train-per-state",
        type=int,
        default=2000,
        help="training samples per state, at most (default 2000)",
    )
    p.add_argument(
        "--test-per-state",
        type=int,
        default=250,
        help="test samples per state, at most (default 250: seed 000's protocol)",
    )
    p.add_argument(
        "--hmm-seq",
        type=int,
        default=10,
        help="windows per sequence the HMM recogniser classifies (default 10: 0.8 s)",
    )
    p.add_argument(
        "--processes", type=int, default=None, help="worker processes (default: all cores)"
    )
    p.add_argument(
        "--evaluate-only",
        action="store_true",
        help="do not record: fit and score on the episodes already recorded in --out with the "
        "same settings (the recording's revision is kept in summary.json)",
    )
    add_force_new_argument(p)
    add_scheduler_argument(p)


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_int_min, check_seed
    from multipih.geometry import load_set

    check_int_min("--episodes", args.episodes, 2)
    check_seed("--seed", args.seed)
    check_int_min("--every", args.every, 1)
    check_int_min("--train-per-state", args.train_per_state, 10)
    check_int_min("--test-per-state", args.test_per_state, 1)
    check_int_min("--hmm-seq", args.hmm_seq, 1)
    if not (isinstance(args.test_fraction, float) and 0.0 < args.test_fraction < 1.0):
        from multipih.exceptions import ConfigError

        raise ConfigError(
            f"--test-fraction: expected a value in (0, 1), got {args.test_fraction!r}"
        )
    if args.processes is not None:
        check_int_min("--processes", args.processes, 1)
    args.sets = check_sets("--sets", args.sets)
    for s in args.sets:
        load_set(s)
    out = Path(args.out)
    specs = [
        {
            "id": f"{s}_{i:03d}",
            "set": s,
            "seed": args.seed + i,
            "every": args.every,
            "out": str(out),
        }
        for i in range(args.episodes)
        for s in args.sets
    ]
    settings = {"experiment": "monitoring", "seed": args.seed, "every": args.every}
    t0 = time.perf_counter()
    provenance: dict[str, Any] = {}
    if getattr(args, "evaluate_only", False):
        rows, provenance = recorded_episodes(out, specs, settings)
    else:
        rows = run_trials(
            episode_trial,
            specs,
            out,
            processes=args.processes,
            scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
            label=f"monitoring episodes ({len(args.sets)} sets × {args.episodes})",
            settings=settings,
            force_new=getattr(args, "force_new", False),
        )
    t_rec = time.perf_counter() - t0
    summary: dict[str, Any] = {}
    for s in args.sets:
        eps = [
            # the folder's own copy (the stored path names the folder it was recorded in)
            LabelledEpisode.load(out / "episodes" / f"{r['id']}.npz")
            for r in rows
            if r.get("set") == s and "error" not in r and r.get("samples", 0) > 0
        ]
        if len(eps) < 2:
            summary[s] = {"error": f"{len(eps)} usable episodes"}
            continue
        summary[s] = evaluate_set(
            eps,
            test_fraction=args.test_fraction,
            train_per_state=args.train_per_state,
            test_per_state=args.test_per_state,
            seed=args.seed,
            every=args.every,
            save_monitor=out / f"monitor_{s}.npz",
        )
        summary[s]["hmm"] = evaluate_hmm(
            eps, test_fraction=args.test_fraction, seed=args.seed, seq_len=args.hmm_seq
        )
        in_loop = summary[s]["online"]["monitor"]
        conf = np.asarray(summary[s]["methods"][in_loop]["confusion"])
        frame = "tilts in the believed peg frame" if FRAMES.get(in_loop) == "believed" else "{p̄}"
        _confusion_png(
            out / f"confusion_{s}.png",
            conf,
            f"{s}: joint EM-GMM without x, y, r_z ({frame}) on "
            f"{len(summary[s]['test_episodes'])} held-out episodes",
        )
    summary["_run"] = {
        "revision": git_revision(),
        **provenance,
        "episodes": args.episodes,
        "seed": args.seed,
        "every": args.every,
        "test_fraction": args.test_fraction,
        "train_per_state": args.train_per_state,
        "test_per_state": args.test_per_state,
        "record_wall_s_this_call": t_rec,
        "wall_s_this_call": time.perf_counter() - t0,
        "trial_wall_s_sum": float(sum(float(r.get("wall_s", 0.0)) for r in rows)),
    }
    (out / "summary.json").write_text(
        json_text(summary, indent=1, sort_keys=True),
        encoding="utf-8",
    )
    write_tables(out, {k: v for k, v in summary.items() if "methods" in v})
    files: list[Path | str] = list(existing(out, OUTPUTS))
    files += [
        out / f"confusion_{s}.png" for s in args.sets if (out / f"confusion_{s}.png").exists()
    ]
    print_report([out / "monitoring.md", out / "monitoring_hmm.md"], files)
    return 0
