"""Seed 003's contact-state recogniser: DFT of the wrench → LBG vector quantisation → one
discrete HMM per contact state, classification by the forward log-likelihood.

1. **DFT** (:func:`dft_features`): sliding windows of ``window`` samples of the six wrench
   signals, ``hop`` apart; per signal the magnitudes of the first ``n_freq`` DFT bins
   (``numpy.fft.rfft``), log-compressed (``log1p``) — a 6·n_freq feature vector per window.
2. **LBG vector quantisation** (:class:`LBGCodebook`): the codebook starts as the centroid of all
   training vectors and doubles by splitting every codeword c into c(1 ± ε) and refining with
   Lloyd iterations (scikit-learn's ``KMeans`` started from the split codewords) until it has
   ``size`` codewords (seed 003: 64, 128, 256, 512). A window becomes the index of its nearest
   codeword.
3. **Discrete HMMs** (:class:`HMMRecogniser`): per contact state one 5-state
   ``hmmlearn.hmm.CategoricalHMM`` trained by Baum–Welch on that state's symbol sequences,
   initialised either **evenly distributed** (ED: uniform start and transition probabilities) or
   **left-to-right** (LR: start in the first state, stay or move one on), the emissions from the
   state's symbol histogram (hmmlearn's default random start lands in poor optima on such data).
   A sequence is given the state whose HMM scores it highest (the forward algorithm).

The features are standardised by the training windows' mean and standard deviation before the
quantisation. Emission probabilities get a floor (``1e-6``, renormalised) so that a symbol never
seen in one state's training does not make a sequence impossible.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError
from multipih.monitoring._npz import load_arrays, save_arrays

INITS = ("ed", "lr")
_FORMAT = "multipih-hmm-recogniser"
_VERSION = 1


def dft_features(
    W: np.ndarray, *, window: int = 32, hop: int = 8, n_freq: int = 8
) -> tuple[np.ndarray, np.ndarray]:
    """Windowed DFT magnitudes of a (N, C) signal block: features (n_windows, C·n_freq) and the
    index of each window's last sample (so a window can take that sample's label)."""
    A = np.asarray(W, dtype=float)
    if A.ndim != 2:
        raise ConfigError(f"W: expected a 2-D array (samples, signals), got shape {A.shape}")
    if not (isinstance(window, int) and window >= 2 and isinstance(hop, int) and hop >= 1):
        raise ConfigError(f"window, hop: expected ints >= 2 and >= 1, got {window!r}, {hop!r}")
    if not isinstance(n_freq, int) or not 1 <= n_freq <= window // 2 + 1:
        raise ConfigError(f"n_freq: expected an int in [1, {window // 2 + 1}], got {n_freq!r}")
    if A.shape[0] < window:
        return np.zeros((0, A.shape[1] * n_freq)), np.zeros(0, dtype=np.int64)
    ends = np.arange(window - 1, A.shape[0], hop)
    idx = ends[:, None] - np.arange(window - 1, -1, -1)[None, :]  # (n_windows, window)
    blocks = A[idx]  # (n_windows, window, C)
    mag = np.abs(np.fft.rfft(blocks, axis=1))[:, :n_freq, :]  # (n_windows, n_freq, C)
    F = np.log1p(mag).transpose(0, 2, 1).reshape(len(ends), -1)
    return F, ends


class LBGCodebook:
    """Linde–Buzo–Gray vector quantiser (see the module docstring).

    Args:
        size: the number of codewords (a power of two).
        eps: the split's relative perturbation.
        seed: the refinement's seed.
    """

    def __init__(self, size: int = 64, *, eps: float = 0.01, seed: int = 0) -> None:
        if not isinstance(size, int) or size < 1 or size & (size - 1):
            raise ConfigError(f"size: expected a power of two >= 1, got {size!r}")
        self.size = size
        self.eps = float(eps)
        self.seed = int(seed)
        self.codewords_: np.ndarray | None = None

    def fit(self, F: Any) -> LBGCodebook:
        from sklearn.cluster import KMeans

        X = np.asarray(F, dtype=float)
        if X.ndim != 2 or X.shape[0] < self.size:
            raise ConfigError(
                f"F: expected at least size = {self.size} vectors of shape (N, d), got {X.shape}"
            )
        self.mean_ = X.mean(axis=0)
        sd = X.std(axis=0)
        self.scale_ = np.where(sd > 1e-12, sd, 1.0)
        Z = (X - self.mean_) / self.scale_
        code = Z.mean(axis=0, keepdims=True)
        while code.shape[0] < self.size:
            code = np.concatenate([code * (1.0 + self.eps), code * (1.0 - self.eps)])
            # an all-zero codeword splits into itself: nudge the second copy
            code[code.shape[0] // 2 :] += self.eps * (code[: code.shape[0] // 2] == 0)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # duplicate points: fewer distinct clusters
                km = KMeans(
                    n_clusters=code.shape[0],
                    init=code,
                    n_init=1,
                    max_iter=50,
                    random_state=self.seed,
                ).fit(Z)
            code = km.cluster_centers_
        self.codewords_ = code
        return self

    def encode(self, F: Any) -> np.ndarray:
        """The index of the nearest codeword per vector."""
        if self.codewords_ is None:
            raise ConfigError("LBGCodebook: not fitted (call fit(F) or load())")
        X = np.asarray(F, dtype=float)
        if X.ndim != 2 or X.shape[1] != self.codewords_.shape[1]:
            raise ConfigError(
                f"F: expected shape (N, {self.codewords_.shape[1]}), got {np.shape(X)}"
            )
        Z = (X - self.mean_) / self.scale_
        d2 = (
            (Z * Z).sum(axis=1)[:, None]
            - 2.0 * Z @ self.codewords_.T
            + (self.codewords_**2).sum(axis=1)[None, :]
        )
        return np.argmin(d2, axis=1).astype(np.int64)


def _start_and_transitions(n: int, init: str) -> tuple[np.ndarray, np.ndarray]:
    if init == "ed":
        return np.full(n, 1.0 / n), np.full((n, n), 1.0 / n)
    start = np.zeros(n)
    start[0] = 1.0
    trans = np.zeros((n, n))
    for i in range(n):
        if i + 1 < n:
            trans[i, i] = trans[i, i + 1] = 0.5
        else:
            trans[i, i] = 1.0
    return start, trans


class HMMRecogniser:
    """One discrete HMM per contact state (see the module docstring).

    Args:
        n_symbols: the codebook's size.
        n_hidden: hidden states per HMM (seed 003: 5).
        init: ``"ed"`` (evenly distributed) or ``"lr"`` (left-to-right).
        n_iter: Baum–Welch iterations.
        seed: the emissions' perturbation seed.
    """

    def __init__(
        self,
        n_symbols: int,
        *,
        n_hidden: int = 5,
        init: str = "ed",
        n_iter: int = 30,
        seed: int = 0,
    ) -> None:
        if init not in INITS:
            raise ConfigError(f"init: expected one of {list(INITS)}, got {init!r}")
        if not isinstance(n_symbols, int) or n_symbols < 2:
            raise ConfigError(f"n_symbols: expected an int >= 2, got {n_symbols!r}")
        self.n_symbols = n_symbols
        self.n_hidden = int(n_hidden)
        self.init = init
        self.n_iter = int(n_iter)
        self.seed = int(seed)
        self.states_: np.ndarray | None = None
        self.models_: list[Any] = []

    def fit(self, sequences: dict[int, list[np.ndarray]]) -> HMMRecogniser:
        """Train one HMM per state from that state's symbol sequences."""
        import logging

        from hmmlearn.hmm import CategoricalHMM

        logging.getLogger("hmmlearn").setLevel(logging.ERROR)  # its "not converging" chatter
        if not sequences:
            raise ConfigError("sequences: expected at least one state's sequences, got none")
        rng = np.random.default_rng(self.seed)
        states, models = [], []
        for s in sorted(sequences):
            seqs = [np.asarray(q, dtype=np.int64) for q in sequences[s] if len(q) > 0]
            if not seqs:
                continue
            X = np.concatenate(seqs)
            if X.min() < 0 or X.max() >= self.n_symbols:
                raise ConfigError(f"sequences[{s}]: symbols outside [0, {self.n_symbols})")
            hist = np.bincount(X, minlength=self.n_symbols).astype(float) + 1e-3
            start, trans = _start_and_transitions(self.n_hidden, self.init)
            # Dirichlet priors a pseudo-count above 1 on the allowed entries only: a hidden state
            # the training never reaches keeps a valid row (a left-to-right chain longer than a
            # short sequence), and the zero entries of the left-to-right structure stay zero
            m = CategoricalHMM(
                n_components=self.n_hidden,
                n_features=self.n_symbols,
                n_iter=self.n_iter,
                init_params="",
                params="ste",
                startprob_prior=np.where(start > 0, 1.0 + 1e-2, 1.0),
                transmat_prior=np.where(trans > 0, 1.0 + 1e-2, 1.0),
                emissionprob_prior=1.0 + 1e-3,
                random_state=int(rng.integers(2**31 - 1)),
            )
            m.startprob_ = start
            m.transmat_ = trans
            emis = hist[None, :] * rng.uniform(0.8, 1.2, size=(self.n_hidden, self.n_symbols))
            m.emissionprob_ = emis / emis.sum(axis=1, keepdims=True)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                m.fit(X[:, None], lengths=[len(q) for q in seqs])
            e = m.emissionprob_ + 1e-6
            m.emissionprob_ = e / e.sum(axis=1, keepdims=True)
            states.append(s)
            models.append(m)
        self.states_ = np.asarray(states, dtype=np.int64)
        self.models_ = models
        return self

    def scores(self, seq: Any) -> np.ndarray:
        """The forward log-likelihood of one symbol sequence under every state's HMM."""
        if self.states_ is None:
            raise ConfigError("HMMRecogniser: not fitted (call fit(sequences) or load())")
        q = np.asarray(seq, dtype=np.int64)
        if q.ndim != 1 or q.size == 0:
            raise ConfigError(f"seq: expected a non-empty 1-D symbol sequence, got shape {q.shape}")
        if q.min() < 0 or q.max() >= self.n_symbols:
            raise ConfigError(f"seq: symbols outside [0, {self.n_symbols})")
        return np.array([m.score(q[:, None]) for m in self.models_])

    def predict(self, seqs: list[Any]) -> np.ndarray:
        """The state of the highest-scoring HMM per sequence."""
        if self.states_ is None:
            raise ConfigError("HMMRecogniser: not fitted (call fit(sequences) or load())")
        return np.array([self.states_[int(np.argmax(self.scores(q)))] for q in seqs])

    # -- plain-array persistence -------------------------------------------------------------

    def save(self, path: str | os.PathLike[str]) -> Path:
        if self.states_ is None:
            raise ConfigError("HMMRecogniser: not fitted (call fit(sequences) first)")
        arrays: dict[str, np.ndarray] = {
            "init": np.array(self.init),
            "n_symbols": np.array(self.n_symbols),
            "n_hidden": np.array(self.n_hidden),
            "states": self.states_,
        }
        for i, m in enumerate(self.models_):
            arrays[f"h{i}_start"] = m.startprob_
            arrays[f"h{i}_trans"] = m.transmat_
            arrays[f"h{i}_emis"] = m.emissionprob_
        return save_arrays(path, _FORMAT, _VERSION, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> HMMRecogniser:
        from hmmlearn.hmm import CategoricalHMM

        p = Path(path)
        d = load_arrays(p, _FORMAT, _VERSION, "an HMM recogniser")
        rec = cls(int(d["n_symbols"][()]), n_hidden=int(d["n_hidden"][()]), init=str(d["init"][()]))
        rec.states_ = d["states"].astype(np.int64)
        models = []
        for i in range(len(rec.states_)):
            m = CategoricalHMM(n_components=rec.n_hidden, n_features=rec.n_symbols)
            try:
                m.startprob_ = d[f"h{i}_start"]
                m.transmat_ = d[f"h{i}_trans"]
                m.emissionprob_ = d[f"h{i}_emis"]
            except KeyError as exc:
                raise DataFormatError(f"{p}: missing array {exc}") from None
            models.append(m)
        rec.models_ = models
        return rec


def window_labels(y: np.ndarray, ends: np.ndarray, window: int) -> np.ndarray:
    """Each window's label if all its samples share it, else −1 (a window across a change of
    state belongs to neither)."""
    lab = np.asarray(y, dtype=np.int64)
    idx = ends[:, None] - np.arange(window - 1, -1, -1)[None, :]
    blk = lab[idx]
    same = np.all(blk == blk[:, -1:], axis=1)
    return np.where(same, blk[:, -1], -1)


def state_sequences(
    y_windows: np.ndarray, symbols: np.ndarray, seq_len: int
) -> tuple[list[np.ndarray], np.ndarray]:
    """Cut one episode's window symbols into classification units: runs of windows that share a
    label (≥ 0; −1 marks windows across a change), chopped into sequences of ``seq_len`` (the
    tail of a run shorter than that dropped). Returns the sequences and their labels."""
    if y_windows.shape != symbols.shape:
        raise ConfigError(f"y_windows {y_windows.shape} and symbols {symbols.shape} differ")
    seqs, labels = [], []
    start = 0
    n = len(y_windows)
    while start < n:
        stop = start
        while stop < n and y_windows[stop] == y_windows[start]:
            stop += 1
        if y_windows[start] >= 0:
            for a in range(start, stop - seq_len + 1, seq_len):
                seqs.append(symbols[a : a + seq_len])
                labels.append(int(y_windows[start]))
        start = stop
    return seqs, np.asarray(labels, dtype=np.int64)
