"""Seed 001's GMM-HMM segmentation of F/T demonstrations into hidden sub-states.

The pipeline of seed 001 (its Fig. 1), as one sklearn-style estimator
(:class:`GMMHMMSegmenter`):

1. **pre-processing**: a zero-phase low-pass filter per signal (Butterworth, ``cutoff_hz``,
   ``scipy.signal.sosfiltfilt``), normalisation (each signal by its training mean and standard
   deviation), PCA keeping at least ``variance`` (98 %) of the variance (scikit-learn);
2. **model selection**: a GMM per candidate K, initialised by K-means (scikit-learn's
   ``GaussianMixture(init_params="kmeans")``), the K of the lowest BIC (the paper's Fig. 3; it
   chose 8);
3. **HMM**: a Gaussian HMM with that K (``hmmlearn.hmm.GaussianHMM``), its means and full
   covariances initialised from the chosen GMM — hmmlearn's own initialisation of means and
   covariances lands in poor optima on phase-structured data, so ``init_params`` leaves them
   out — the start and transition probabilities uniform, all refined by Baum–Welch over every
   demonstration;
4. **decoding**: the Viterbi path of each demonstration (:meth:`GMMHMMSegmenter.predict`).

``fit`` takes a list of demonstrations (arrays of shape (T_i, D), sampled at ``rate_hz``).
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError


class GMMHMMSegmenter:
    """Seed 001's segmentation (see the module docstring).

    Args:
        k_range: the numbers of hidden states tried by BIC.
        rate_hz: the demonstrations' sampling rate [Hz].
        cutoff_hz: the low-pass filter's cut-off [Hz] (``None``: no filter). A filter rounds a
            step change over ~1/(2·cutoff): BIC may then spend a state or two on the ramps (on
            synthetic four-step data: 4 states unfiltered, 6 at 10 Hz, 5 at 5 Hz, the boundaries
            within 30 ms at 10 Hz and 50 ms at 5 Hz).
        variance: the fraction of the variance the PCA keeps.
        n_iter: Baum–Welch iterations.
        seed: the seed of K-means, the GMMs and the HMM.
        reg_covar: covariance regularisation (normalised units).
    """

    def __init__(
        self,
        k_range: Iterable[int] = range(2, 13),
        *,
        rate_hz: float = 100.0,
        cutoff_hz: float | None = 10.0,
        variance: float = 0.98,
        n_iter: int = 50,
        seed: int = 0,
        reg_covar: float = 1e-4,
    ) -> None:
        ks = sorted({int(k) for k in k_range})
        if not ks or ks[0] < 1:
            raise ConfigError(f"k_range: expected numbers of states >= 1, got {list(k_range)!r}")
        if not 0.0 < variance <= 1.0:
            raise ConfigError(f"variance: expected a fraction in (0, 1], got {variance!r}")
        if cutoff_hz is not None and not 0.0 < cutoff_hz < rate_hz / 2:
            raise ConfigError(
                f"cutoff_hz: expected a value in (0, rate_hz / 2 = {rate_hz / 2}), "
                f"got {cutoff_hz!r}"
            )
        self.k_range = ks
        self.rate_hz = float(rate_hz)
        self.cutoff_hz = cutoff_hz
        self.variance = float(variance)
        self.n_iter = int(n_iter)
        self.seed = int(seed)
        self.reg_covar = float(reg_covar)
        self.hmm_: Any = None

    # -- pre-processing ----------------------------------------------------------------------

    def _filter(self, X: np.ndarray) -> np.ndarray:
        if self.cutoff_hz is None or X.shape[0] < 16:
            return X
        from scipy.signal import butter, sosfiltfilt

        sos = butter(2, self.cutoff_hz, fs=self.rate_hz, output="sos")
        return np.asarray(sosfiltfilt(sos, X, axis=0, padlen=min(12, X.shape[0] - 1)))

    def _check(self, demos: Sequence[Any], name: str = "demos") -> list[np.ndarray]:
        if isinstance(demos, np.ndarray) or not len(demos):
            raise ConfigError(f"{name}: expected a non-empty list of (T, D) arrays")
        out: list[np.ndarray] = []
        for i, d in enumerate(demos):
            A = np.asarray(d, dtype=float)
            if A.ndim != 2 or A.shape[0] < 2:
                raise ConfigError(f"{name}[{i}]: expected shape (T >= 2, D), got {A.shape}")
            if not np.all(np.isfinite(A)):
                raise ConfigError(f"{name}[{i}]: expected finite values, got NaN or inf")
            if out and A.shape[1] != out[0].shape[1]:
                raise ConfigError(
                    f"{name}[{i}]: expected {out[0].shape[1]} signals like the first, got "
                    f"{A.shape[1]}"
                )
            out.append(A)
        return out

    def transform(self, demos: Sequence[Any]) -> list[np.ndarray]:
        """Filtered, normalised, PCA-projected demonstrations."""
        if self.hmm_ is None:
            raise ConfigError("GMMHMMSegmenter: not fitted (call fit(demos))")
        ds = self._check(demos)
        if ds[0].shape[1] != self.mean_.shape[0]:
            raise ConfigError(
                f"demos: expected {self.mean_.shape[0]} signals, got {ds[0].shape[1]}"
            )
        return [self.pca_.transform((self._filter(d) - self.mean_) / self.scale_) for d in ds]

    # -- fit / predict -----------------------------------------------------------------------

    def fit(self, demos: Sequence[Any]) -> GMMHMMSegmenter:
        from hmmlearn.hmm import GaussianHMM
        from sklearn.decomposition import PCA
        from sklearn.mixture import GaussianMixture

        ds = [self._filter(d) for d in self._check(demos)]
        X = np.concatenate(ds)
        self.mean_ = X.mean(axis=0)
        sd = X.std(axis=0)
        self.scale_ = np.where(sd > 1e-12, sd, 1.0)
        Z = (X - self.mean_) / self.scale_
        self.pca_ = PCA(n_components=self.variance if self.variance < 1.0 else None)
        self.pca_.fit(Z)
        Y = self.pca_.transform(Z)
        bics, gmms = [], []
        for k in self.k_range:
            if k > Y.shape[0]:
                break
            gm = GaussianMixture(
                n_components=k,
                covariance_type="full",
                init_params="kmeans",
                reg_covar=self.reg_covar,
                random_state=self.seed,
                n_init=1,
                max_iter=200,
            )
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                gm.fit(Y)
            bics.append(float(gm.bic(Y)))
            gmms.append(gm)
        if not gmms:
            raise ConfigError(f"k_range: every K exceeds the {Y.shape[0]} samples")
        best = int(np.argmin(bics))
        self.k_values_ = np.asarray(self.k_range[: len(bics)])
        self.bic_ = np.asarray(bics)
        gm = gmms[best]
        k = int(gm.n_components)
        hmm = GaussianHMM(
            n_components=k,
            covariance_type="full",
            n_iter=self.n_iter,
            init_params="",  # means and covariances from the GMM (hmmlearn's own start: poor)
            params="stmc",
            min_covar=self.reg_covar,
            random_state=self.seed,
        )
        hmm.startprob_ = np.full(k, 1.0 / k)
        hmm.transmat_ = np.full((k, k), 1.0 / k)
        hmm.means_ = gm.means_
        hmm.covars_ = gm.covariances_ + self.reg_covar * np.eye(Y.shape[1])[None]
        import logging

        # hmmlearn logs a drop of the likelihood between iterations ("not converging") at
        # WARNING; with the GMM's start on a few thousand samples it is a rounding-level drop
        logging.getLogger("hmmlearn").setLevel(logging.ERROR)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            hmm.fit(Y, lengths=[d.shape[0] for d in ds])
        self.converged_ = bool(hmm.monitor_.converged)
        self.gmm_ = gm
        self.hmm_ = hmm
        return self

    @property
    def n_states(self) -> int:
        """The chosen number of hidden states."""
        if self.hmm_ is None:
            raise ConfigError("GMMHMMSegmenter: not fitted (call fit(demos))")
        return int(self.hmm_.n_components)

    def predict(self, demos: Sequence[Any]) -> list[np.ndarray]:
        """The Viterbi state path of each demonstration."""
        return [np.asarray(self.hmm_.predict(Y), dtype=np.int64) for Y in self.transform(demos)]


def boundaries(path: np.ndarray) -> np.ndarray:
    """Indices where a state path changes (the first sample of each new segment)."""
    p = np.asarray(path)
    return np.flatnonzero(p[1:] != p[:-1]) + 1


def boundary_errors_s(decoded: np.ndarray, truth: np.ndarray, rate_hz: float) -> np.ndarray:
    """For every true mode change, the distance to the nearest decoded change [s] (inf when the
    decoded path has none)."""
    tb, db = boundaries(truth), boundaries(decoded)
    if tb.size == 0:
        return np.zeros(0)
    if db.size == 0:
        return np.full(tb.size, np.inf)
    return np.min(np.abs(tb[:, None] - db[None, :]), axis=1) / float(rate_hz)
