"""Seed 000's EM-GMM contact-state monitor, our joint variant, and the paper's baselines.

**EM-GMM, per signal (seed 000).** For every contact state and every one of the twelve signals a
one-dimensional Gaussian mixture of ``per_signal_k`` (3) components is fitted by EM
(scikit-learn's ``GaussianMixture`` through :func:`multipih.learning.fit_gmm`); a sample's
log-likelihood under a state is the sum over signals (the signals taken as independent given
the state), and the monitor names the state of the largest likelihood.

**EM-GMM, joint (ours).** One full-covariance mixture per state over all twelve signals, K by
BIC: the signals are far from independent given the state (the moments are forces times lever
arms; the pose and the wrench move together).

Both standardise each signal by the training data's mean and standard deviation first (one scale
per signal; the covariances' regularisation then means the same in every unit).

**A subset of the signals** (``signals=``, names of
:data:`~multipih.monitoring.features.SIGNALS`): the monitor still takes the twelve signals and
reads only those; e.g. :data:`~multipih.monitoring.features.HOLE_INVARIANT_SIGNALS`, without the
pose components that the cell's hole-pose uncertainty shifts from one episode to the next.

**Baselines** (seed 000's Tables 1–4): the conventional fuzzy classifier (one Gaussian
membership per state and signal from the signal's mean and standard deviation in that state,
combined by the minimum — fuzzy AND — and the state of the largest combined membership) and
stochastic gradient boosting (scikit-learn's ``GradientBoostingClassifier`` with
``subsample`` < 1).

Every monitor has ``fit(X, y)``, ``predict(X)``, ``predict_proba(X)``; the GMM monitors and the
fuzzy classifier save and load as plain arrays (``.npz``, no pickle).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np
from scipy.special import logsumexp

from multipih.exceptions import ConfigError, DataFormatError
from multipih.learning.gmm import GaussianMixtureModel, fit_gmm
from multipih.monitoring._npz import load_arrays, save_arrays
from multipih.monitoring.features import N_SIGNALS, POSE_FRAMES, SIGNALS, check_signals

VARIANTS = ("per_signal", "joint")
_FORMAT = "multipih-monitor"
_VERSION = 1


def _check_labels(y: Any, n: int) -> np.ndarray:
    lab = np.asarray(y)
    if lab.shape != (n,):
        raise ConfigError(f"y: expected {n} labels (one per sample), got shape {lab.shape}")
    if lab.dtype.kind not in "iu":
        raise ConfigError(f"y: expected integer state labels, got dtype {lab.dtype}")
    return lab.astype(np.int64)


class _Fitted:
    """Shared: the state list, the standardisation and the unfitted-use error."""

    states_: np.ndarray | None = None
    mean_: np.ndarray
    scale_: np.ndarray

    def _need_fit(self) -> np.ndarray:
        if self.states_ is None:
            raise ConfigError(f"{type(self).__name__}: not fitted (call fit(X, y) or load())")
        return self.states_

    def _standardise_fit(self, X: np.ndarray) -> np.ndarray:
        self.mean_ = X.mean(axis=0)
        sd = X.std(axis=0)
        self.scale_ = np.where(sd > 1e-12, sd, 1.0)
        return (X - self.mean_) / self.scale_

    def _standardise(self, X: Any) -> np.ndarray:
        self._need_fit()
        A = check_signals("X", X, int(self.mean_.shape[0]))
        return (A - self.mean_) / self.scale_

    def log_likelihood(self, X: Any) -> np.ndarray:  # pragma: no cover - overridden
        raise NotImplementedError

    def predict_proba(self, X: Any) -> np.ndarray:
        """Posterior over the fitted states (uniform prior), shape (N, n_states)."""
        ll = self.log_likelihood(X)
        return np.exp(ll - logsumexp(ll, axis=1, keepdims=True))

    def predict(self, X: Any) -> np.ndarray:
        """The state of the largest likelihood per sample."""
        states = self._need_fit()
        return states[np.argmax(self.log_likelihood(X), axis=1)]


class _Stacked:
    """Many Gaussian mixtures evaluated at once: every component of every mixture stacked, one
    batched triangular product per call (the in-loop cost of a monitor is a few numpy calls,
    not one per mixture)."""

    def __init__(self, models: list[GaussianMixtureModel], dims: list[np.ndarray]) -> None:
        # dims[i]: which signals (columns) mixture i reads
        mus, precs, lognorm, owner, cols = [], [], [], [], []
        d = max(len(c) for c in dims)
        for i, (m, c) in enumerate(zip(models, dims, strict=True)):
            k_dim = len(c)
            for k in range(m.n_components):
                L = np.linalg.cholesky(m.covariances[k])
                P = np.zeros((d, d))
                P[:k_dim, :k_dim] = np.linalg.inv(L).T  # (x − μ) @ P: the whitened residual
                mu = np.zeros(d)
                mu[:k_dim] = m.means[k]
                idx = np.zeros(d, dtype=np.int64)
                idx[:k_dim] = c
                mus.append(mu)
                precs.append(P)
                lognorm.append(
                    float(np.log(m.weights[k]))
                    - 0.5 * k_dim * np.log(2.0 * np.pi)
                    - float(np.log(np.diag(L)).sum())
                )
                owner.append(i)
                cols.append(idx)
        self.mu = np.asarray(mus)
        self.P = np.asarray(precs)
        self.lognorm = np.asarray(lognorm)
        self.owner = np.asarray(owner)
        self.cols = np.asarray(cols)
        self.n = len(models)
        # components are grouped by mixture, in order: the start of each group
        self.starts = np.flatnonzero(np.r_[True, np.diff(self.owner) != 0])
        self.sizes = np.diff(np.r_[self.starts, len(self.owner)])  # components per mixture

    def log_pdf(self, Z: np.ndarray) -> np.ndarray:
        """log p(z) under every mixture, shape (N, n_mixtures)."""
        R = Z[:, self.cols] - self.mu[None]  # (N, M, d)
        W = np.einsum("nmd,mde->nme", R, self.P)
        lp = self.lognorm[None] - 0.5 * np.einsum("nme,nme->nm", W, W)  # (N, M)
        top = np.maximum.reduceat(lp, self.starts, axis=1)
        ex = np.exp(lp - np.repeat(top, self.sizes, axis=1))
        return top + np.log(np.add.reduceat(ex, self.starts, axis=1))


def _check_signal_names(signals: Iterable[str]) -> tuple[str, ...]:
    names = tuple(signals) if not isinstance(signals, str) else (signals,)
    bad = [s for s in names if s not in SIGNALS]
    if not names or bad or len(set(names)) != len(names):
        raise ConfigError(
            f"signals: expected distinct names of {list(SIGNALS)}, got {list(names)!r}"
        )
    return names


class GMMMonitor(_Fitted):
    """EM-GMM contact-state monitor (see the module docstring).

    Args:
        variant: ``"per_signal"`` (seed 000) or ``"joint"`` (ours).
        per_signal_k: components per signal and state (per_signal).
        k_range: the K tried by BIC per state (joint).
        reg_covar: regularisation of the covariances (standardised units).
        seed: EM's seed.
        n_init: EM restarts per fit.
        signals: the names of the signals it reads (of ``SIGNALS``; the data then has all
            twelve columns); None: every column of the data it is fitted on.
        frame: the frame of the tilts in the signals it is fitted on and fed
            (:data:`~multipih.monitoring.features.POSE_FRAMES`): ``"pbar"`` (as recorded) or
            ``"believed"`` (the believed peg frame; the caller converts, e.g.
            :meth:`LabelledEpisode.in_frame`, and the in-loop monitor asks for θ_b). Kept in
            the file, so that a monitor is fed what it learned on.
    """

    def __init__(
        self,
        variant: str = "joint",
        *,
        per_signal_k: int = 3,
        k_range: Iterable[int] = range(1, 7),
        reg_covar: float = 1e-3,
        seed: int = 0,
        n_init: int = 2,
        signals: Iterable[str] | None = None,
        frame: str = "pbar",
    ) -> None:
        if variant not in VARIANTS:
            raise ConfigError(f"variant: expected one of {list(VARIANTS)}, got {variant!r}")
        if not isinstance(per_signal_k, int) or per_signal_k < 1:
            raise ConfigError(f"per_signal_k: expected an int >= 1, got {per_signal_k!r}")
        self.variant = variant
        self.per_signal_k = per_signal_k
        self.k_range = tuple(k_range)
        self.reg_covar = float(reg_covar)
        self.seed = int(seed)
        self.n_init = int(n_init)
        if frame not in POSE_FRAMES:
            raise ConfigError(f"frame: expected one of {list(POSE_FRAMES)}, got {frame!r}")
        self.frame = frame
        self.signals = None if signals is None else _check_signal_names(signals)
        self._cols = (
            None if self.signals is None else np.array([SIGNALS.index(s) for s in self.signals])
        )
        self.states_ = None
        self.models_: list[list[GaussianMixtureModel]] = []

    @property
    def n_inputs(self) -> int:
        """The columns a sample must have: twelve with ``signals``, else the fitted data's."""
        if self.signals is not None:
            return N_SIGNALS
        self._need_fit()
        return int(self.mean_.shape[0])

    def _read(self, X: Any, n: int) -> np.ndarray:
        """The checked samples, the selected signals only."""
        A = check_signals("X", X, n)
        return A if self._cols is None else A[:, self._cols]

    def _standardise(self, X: Any) -> np.ndarray:
        self._need_fit()
        A = self._read(X, self.n_inputs)
        return (A - self.mean_) / self.scale_

    def fit(self, X: Any, y: Any) -> GMMMonitor:
        n = N_SIGNALS if self.signals is not None or np.ndim(X) != 2 else np.asarray(X).shape[-1]
        A = self._read(X, n)
        lab = _check_labels(y, A.shape[0])
        Z = self._standardise_fit(A)
        states = np.unique(lab)
        rng = np.random.default_rng(self.seed)
        models: list[list[GaussianMixtureModel]] = []
        for s in states:
            Zs = Z[lab == s]
            if self.variant == "joint":
                ks = [k for k in self.k_range if k <= Zs.shape[0]] or [1]
                fit = fit_gmm(Zs, k_range=ks, rng=rng, reg_covar=self.reg_covar, n_init=self.n_init)
                models.append([fit.model])
            else:
                row = []
                for j in range(Zs.shape[1]):
                    k = min(self.per_signal_k, Zs.shape[0])
                    fit = fit_gmm(
                        Zs[:, j : j + 1],
                        k_range=[k],
                        rng=rng,
                        reg_covar=self.reg_covar,
                        n_init=self.n_init,
                    )
                    row.append(fit.model)
                models.append(row)
        self.states_ = states
        self.models_ = models
        self._stack()
        return self

    def _stack(self) -> None:
        flat = [m for row in self.models_ for m in row]
        n_sig = int(self.mean_.shape[0])
        if self.variant == "joint":
            dims = [np.arange(n_sig)] * len(flat)
        else:
            dims = [np.array([j]) for _ in self.models_ for j in range(n_sig)]
        self._stacked = _Stacked(flat, dims)

    def log_likelihood(self, X: Any) -> np.ndarray:
        """log p(x | state) per sample and fitted state, shape (N, n_states)."""
        Z = self._standardise(X)
        lp = self._stacked.log_pdf(Z)  # (N, mixtures)
        if self.variant == "joint":
            return lp
        n_sig = int(self.mean_.shape[0])
        return lp.reshape(Z.shape[0], len(self.models_), n_sig).sum(axis=2)

    def log_likelihood_reference(self, X: Any) -> np.ndarray:
        """The same as :meth:`log_likelihood`, one mixture at a time (for tests)."""
        Z = self._standardise(X)
        out = np.empty((Z.shape[0], len(self.models_)))
        for i, row in enumerate(self.models_):
            if self.variant == "joint":
                out[:, i] = row[0].log_pdf(Z)
            else:
                out[:, i] = sum(m.log_pdf(Z[:, j : j + 1]) for j, m in enumerate(row))
        return out

    # -- plain-array persistence -------------------------------------------------------------

    def save(self, path: str | os.PathLike[str]) -> Path:
        states = self._need_fit()
        arrays: dict[str, np.ndarray] = {
            "kind": np.array("gmm"),
            "variant": np.array(self.variant),
            "states": states,
            "mean": self.mean_,
            "scale": self.scale_,
        }
        if self.signals is not None:
            arrays["signals"] = np.array(self.signals)
        arrays["frame"] = np.array(self.frame)
        for i, row in enumerate(self.models_):
            for j, m in enumerate(row):
                arrays[f"m{i}_{j}_weights"] = m.weights
                arrays[f"m{i}_{j}_means"] = m.means
                arrays[f"m{i}_{j}_covariances"] = m.covariances
        return save_arrays(path, _FORMAT, _VERSION, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> GMMMonitor:
        d = _load_arrays(path, "gmm")
        names = [str(s) for s in d["signals"]] if "signals" in d else None
        try:
            frame = str(d["frame"][()]) if "frame" in d else "pbar"
            mon = cls(str(d["variant"][()]), signals=names, frame=frame)
        except ConfigError as exc:
            raise DataFormatError(f"{path}: {exc}") from None
        mon.states_ = d["states"].astype(np.int64)
        mon.mean_, mon.scale_ = d["mean"].astype(float), d["scale"].astype(float)
        n_sig = 1 if mon.variant == "joint" else int(mon.mean_.shape[0])
        try:
            mon.models_ = [
                [
                    GaussianMixtureModel(
                        d[f"m{i}_{j}_weights"], d[f"m{i}_{j}_means"], d[f"m{i}_{j}_covariances"]
                    )
                    for j in range(n_sig)
                ]
                for i in range(len(mon.states_))
            ]
        except KeyError as exc:
            raise DataFormatError(f"{path}: missing array {exc}") from None
        if mon.signals is not None and mon.mean_.shape != (len(mon.signals),):
            raise DataFormatError(
                f"{path}: {len(mon.signals)} signals named, a scale for {mon.mean_.shape[0]}"
            )
        mon._stack()
        return mon


class FuzzyClassifier(_Fitted):
    """Seed 000's conventional fuzzy classifier (see the module docstring)."""

    def __init__(self) -> None:
        self.states_ = None

    def fit(self, X: Any, y: Any) -> FuzzyClassifier:
        A = check_signals("X", X, np.asarray(X).shape[-1] if np.ndim(X) == 2 else N_SIGNALS)
        lab = _check_labels(y, A.shape[0])
        Z = self._standardise_fit(A)
        states = np.unique(lab)
        self.mu_ = np.stack([Z[lab == s].mean(axis=0) for s in states])
        sd = np.stack([Z[lab == s].std(axis=0) for s in states])
        self.sigma_ = np.maximum(sd, 1e-6)
        self.states_ = states
        return self

    def log_likelihood(self, X: Any) -> np.ndarray:
        """log of each state's combined membership: the minimum over the signals of
        log exp(−(x − μ)² / 2σ²), shape (N, n_states)."""
        Z = self._standardise(X)
        d = (Z[:, None, :] - self.mu_[None]) / self.sigma_[None]
        return np.min(-0.5 * d * d, axis=2)

    def save(self, path: str | os.PathLike[str]) -> Path:
        states = self._need_fit()
        arrays = {
            "kind": np.array("fuzzy"),
            "states": states,
            "mean": self.mean_,
            "scale": self.scale_,
            "mu": self.mu_,
            "sigma": self.sigma_,
        }
        return save_arrays(path, _FORMAT, _VERSION, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> FuzzyClassifier:
        d = _load_arrays(path, "fuzzy")
        f = cls()
        try:
            f.states_ = d["states"].astype(np.int64)
            f.mean_, f.scale_ = d["mean"].astype(float), d["scale"].astype(float)
            f.mu_, f.sigma_ = d["mu"].astype(float), d["sigma"].astype(float)
        except KeyError as exc:
            raise DataFormatError(f"{path}: missing array {exc}") from None
        return f


class BoostingClassifier:
    """Stochastic gradient boosting (scikit-learn's ``GradientBoostingClassifier``, subsample
    < 1), the paper's SGB baseline. Not saved (a scikit-learn model would need pickle)."""

    def __init__(
        self, *, n_estimators: int = 100, subsample: float = 0.5, max_depth: int = 3, seed: int = 0
    ) -> None:
        if not 0.0 < subsample < 1.0:
            raise ConfigError(f"subsample: expected a value in (0, 1), got {subsample!r}")
        from sklearn.ensemble import GradientBoostingClassifier

        self._clf = GradientBoostingClassifier(
            n_estimators=n_estimators, subsample=subsample, max_depth=max_depth, random_state=seed
        )
        self._fitted = False

    def fit(self, X: Any, y: Any) -> BoostingClassifier:
        A = check_signals("X", X, np.asarray(X).shape[-1] if np.ndim(X) == 2 else N_SIGNALS)
        self._n = A.shape[1]
        self._clf.fit(A, _check_labels(y, A.shape[0]))
        self._fitted = True
        return self

    def _check(self, X: Any) -> np.ndarray:
        if not self._fitted:
            raise ConfigError("BoostingClassifier: not fitted (call fit(X, y))")
        return check_signals("X", X, self._n)

    def predict(self, X: Any) -> np.ndarray:
        return np.asarray(self._clf.predict(self._check(X)), dtype=np.int64)

    def predict_proba(self, X: Any) -> np.ndarray:
        return np.asarray(self._clf.predict_proba(self._check(X)))


def _load_arrays(path: str | os.PathLike[str], kind: str) -> dict[str, np.ndarray]:
    d = load_arrays(path, _FORMAT, _VERSION, "a monitor file")
    if str(d["kind"][()]) != kind:
        raise DataFormatError(f"{path}: a {d['kind'][()]!s} monitor, not a {kind} one")
    return d
