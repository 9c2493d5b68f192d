"""Gaussian mixture models as plain arrays, fitted by EM with the number of components by BIC.

The fitted state is three arrays — ``weights (K,)``, ``means (K, D)``, ``covariances (K, D, D)`` —
held by :class:`GaussianMixtureModel`, which can be written to and read from an ``.npz`` file.
EM itself is scikit-learn's :class:`~sklearn.mixture.GaussianMixture`; :func:`fit_gmm` runs it
for every K in a range and keeps the K with the lowest Bayesian information criterion (the paper
found K = 7 for its set Q1, Table II).
"""

from __future__ import annotations

import math
import os
import warnings
import zipfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError, MultipihError, NotFittedError

__all__ = [
    "FORMAT_TAG",
    "FORMAT_VERSION",
    "GMMFit",
    "GaussianMixtureModel",
    "fit_gmm",
]

FORMAT_TAG = "multipih.gmm"
"""Value of the ``format`` entry of a saved model file."""
FORMAT_VERSION = 1
"""Value of the ``version`` entry of a saved model file."""

_WEIGHT_SUM_TOL = 1e-8
_SYMMETRY_TOL = 1e-10
_LOG_2PI = math.log(2.0 * math.pi)

CovarianceType = Literal["full", "tied", "diag", "spherical"]
_COVARIANCE_TYPES = ("full", "tied", "diag", "spherical")


def _as_rng(rng: np.random.Generator | int) -> np.random.Generator:
    if isinstance(rng, np.random.Generator):
        return rng
    if isinstance(rng, (int, np.integer)) and not isinstance(rng, bool):
        return np.random.default_rng(int(rng))
    raise ConfigError(f"rng: expected a numpy Generator or an int seed, got {rng!r}")


def _check_model_arrays(
    weights: Any, means: Any, covariances: Any, err: type[MultipihError]
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Validated float copies of the three arrays, plus the lower Cholesky factors."""
    try:
        w = np.array(weights, dtype=np.float64)
        mu = np.array(means, dtype=np.float64)
        cov = np.array(covariances, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise err(f"model arrays: expected numeric arrays ({exc})") from None
    if w.ndim != 1 or w.shape[0] < 1:
        raise err(f"weights: expected shape (K,) with K >= 1, got shape {w.shape}")
    k = w.shape[0]
    if mu.ndim != 2 or mu.shape[0] != k or mu.shape[1] < 1:
        raise err(f"means: expected shape ({k}, D) with D >= 1, got shape {mu.shape}")
    d = mu.shape[1]
    if cov.shape != (k, d, d):
        raise err(f"covariances: expected shape ({k}, {d}, {d}), got shape {cov.shape}")
    for name, arr in (("weights", w), ("means", mu), ("covariances", cov)):
        if not np.all(np.isfinite(arr)):
            raise err(f"{name}: expected finite values, got non-finite entries")
    if np.any(w < 0.0):
        raise err(f"weights: expected values >= 0, got {w.tolist()}")
    total = float(w.sum())
    if abs(total - 1.0) > _WEIGHT_SUM_TOL:
        raise err(f"weights: expected a sum of 1 (tolerance {_WEIGHT_SUM_TOL:g}), got {total!r}")
    scale = max(1.0, float(np.max(np.abs(cov))))
    asym = float(np.max(np.abs(cov - np.swapaxes(cov, 1, 2))))
    if asym > _SYMMETRY_TOL * scale:
        raise err(f"covariances: expected symmetric matrices, got asymmetry {asym:.3g}")
    try:
        chol: np.ndarray = np.linalg.cholesky(cov)
    except np.linalg.LinAlgError:
        bad = [i for i in range(k) if np.min(np.linalg.eigvalsh(cov[i])) <= 0.0]
        raise err(
            f"covariances: expected symmetric positive definite matrices, components {bad} are not"
        ) from None
    for arr in (w, mu, cov, chol):
        arr.flags.writeable = False
    return w, mu, cov, chol


@dataclass(frozen=True, eq=False)
class GaussianMixtureModel:
    """A Gaussian mixture as plain arrays (Eq. 11 of the paper).

    Args:
        weights: Priors π_k, shape (K,), non-negative, summing to 1.
        means: Centres μ_k, shape (K, D).
        covariances: Σ_k, shape (K, D, D), symmetric positive definite.

    Raises:
        ConfigError: If a shape, a value or a covariance is invalid (the message names it).

    The arrays are stored as read-only float64 copies.
    """

    weights: np.ndarray
    means: np.ndarray
    covariances: np.ndarray
    _chol: np.ndarray = field(init=False, repr=False)
    _log_norm: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        w, mu, cov, chol = _check_model_arrays(
            self.weights, self.means, self.covariances, ConfigError
        )
        object.__setattr__(self, "weights", w)
        object.__setattr__(self, "means", mu)
        object.__setattr__(self, "covariances", cov)
        object.__setattr__(self, "_chol", chol)
        d = mu.shape[1]
        log_det_half = np.log(np.diagonal(chol, axis1=1, axis2=2)).sum(axis=1)
        with np.errstate(divide="ignore"):
            log_norm = np.log(w) - 0.5 * d * _LOG_2PI - log_det_half
        log_norm.flags.writeable = False
        object.__setattr__(self, "_log_norm", log_norm)

    @classmethod
    def from_sklearn(cls, estimator: Any) -> GaussianMixtureModel:
        """The arrays of a fitted scikit-learn ``GaussianMixture`` (any covariance type).

        Raises:
            NotFittedError: If the estimator has not been fitted.
        """
        if estimator is None or not hasattr(estimator, "means_"):
            raise NotFittedError(
                f"{type(estimator).__name__}: not fitted (no means_); call fit() first"
            )
        d = int(np.shape(estimator.means_)[1])
        cov = _full_covariances(estimator, str(estimator.covariance_type), d)
        w = np.asarray(estimator.weights_, dtype=np.float64)
        return cls(w / w.sum(), estimator.means_, 0.5 * (cov + np.swapaxes(cov, 1, 2)))

    @property
    def n_components(self) -> int:
        """Number of components K."""
        return int(self.weights.shape[0])

    @property
    def n_features(self) -> int:
        """Dimension D of the data."""
        return int(self.means.shape[1])

    def _check_x(self, X: Any) -> np.ndarray:
        try:
            x = np.asarray(X, dtype=np.float64)
        except (TypeError, ValueError):
            raise DataFormatError(f"X: expected a numeric array, got {type(X).__name__}") from None
        if x.ndim == 1:
            x = x[None, :]
        if x.ndim != 2 or x.shape[1] != self.n_features:
            raise DataFormatError(
                f"X: expected shape (n, {self.n_features}) or ({self.n_features},), "
                f"got shape {np.shape(X)}"
            )
        if not np.all(np.isfinite(x)):
            raise DataFormatError("X: expected finite values, got NaN or inf")
        return x

    def _log_joint(self, x: np.ndarray) -> np.ndarray:
        """log π_k N(x | μ_k, Σ_k), shape (n, K)."""
        diff = x[:, None, :] - self.means[None, :, :]  # (n, K, D)
        # z = L_k^-1 (x - μ_k) for every k, by a batched triangular solve.
        z = np.linalg.solve(self._chol[None], diff[..., None])[..., 0]
        out: np.ndarray = self._log_norm[None, :] - 0.5 * np.einsum("nkd,nkd->nk", z, z)
        return out

    def log_pdf(self, X: Any) -> np.ndarray:
        """Log density log P(ξ) of the mixture, shape (n,)."""
        a = self._log_joint(self._check_x(X))
        m = a.max(axis=1, keepdims=True)
        out: np.ndarray = (m + np.log(np.exp(a - m).sum(axis=1, keepdims=True)))[:, 0]
        return out

    def pdf(self, X: Any) -> np.ndarray:
        """Density P(ξ) of the mixture (Eq. 11), shape (n,)."""
        out: np.ndarray = np.exp(self.log_pdf(X))
        return out

    def log_responsibilities(self, X: Any) -> np.ndarray:
        """log p(k | ξ) for full-dimensional samples, shape (n, K)."""
        a = self._log_joint(self._check_x(X))
        m = a.max(axis=1, keepdims=True)
        out: np.ndarray = a - (m + np.log(np.exp(a - m).sum(axis=1, keepdims=True)))
        return out

    def sample(self, n: int, rng: np.random.Generator | int) -> np.ndarray:
        """Draw ``n`` samples, shape (n, D)."""
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 0:
            raise ConfigError(f"n: expected an int >= 0, got {n!r}")
        gen = _as_rng(rng)
        ks = gen.choice(self.n_components, size=int(n), p=self.weights)
        eps = gen.standard_normal((int(n), self.n_features))
        out: np.ndarray = self.means[ks] + np.einsum("nij,nj->ni", self._chol[ks], eps)
        return out

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the model as plain arrays to ``path`` (an ``.npz`` file, exactly that name)."""
        p = Path(path)
        with open(p, "wb") as f:
            np.savez(
                f,
                format=np.array(FORMAT_TAG),
                version=np.array(FORMAT_VERSION),
                weights=self.weights,
                means=self.means,
                covariances=self.covariances,
            )
        return p

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> GaussianMixtureModel:
        """Read a model written by :meth:`save`.

        Raises:
            DataFormatError: If the file is missing, truncated, foreign, of another version, or
                holds arrays of the wrong shape (the message names the file and the problem).
        """
        p = Path(path)
        try:
            # Open the file here so that it is closed even when np.load fails half-way.
            with open(p, "rb") as fh:
                data = np.load(fh, allow_pickle=False)
                if not isinstance(data, np.lib.npyio.NpzFile):
                    raise DataFormatError(f"{p}: a single .npy array, not an .npz model file")
                with data:
                    files = set(data.files)
                    if "format" not in files:
                        raise DataFormatError(
                            f"{p}: not a multipih GMM file (missing key 'format'; "
                            f"keys: {sorted(files)})"
                        )
                    tag = str(data["format"][()])
                    if tag != FORMAT_TAG:
                        raise DataFormatError(
                            f"{p}: not a multipih GMM file "
                            f"(format {tag!r}, expected {FORMAT_TAG!r})"
                        )
                    missing = [
                        k for k in ("version", "weights", "means", "covariances") if k not in files
                    ]
                    if missing:
                        raise DataFormatError(f"{p}: missing key(s) {missing}")
                    version = int(data["version"][()])
                    if version != FORMAT_VERSION:
                        raise DataFormatError(
                            f"{p}: unsupported GMM file version {version} "
                            f"(expected {FORMAT_VERSION})"
                        )
                    arrays = (data["weights"], data["means"], data["covariances"])
        except DataFormatError:
            raise
        except FileNotFoundError:
            raise DataFormatError(f"{p}: no such file") from None
        except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError, TypeError) as exc:
            raise DataFormatError(f"{p}: truncated or not an .npz file ({exc})") from None
        try:
            _check_model_arrays(*arrays, DataFormatError)
        except DataFormatError as exc:
            raise DataFormatError(f"{p}: {exc}") from None
        return cls(*arrays)


@dataclass(frozen=True, eq=False)
class GMMFit:
    """Result of :func:`fit_gmm`.

    Attributes:
        model: The mixture with the lowest BIC.
        k_values: The numbers of components tried, shape (m,).
        bic: The BIC of each, shape (m,) (lower is better).
        converged: Whether EM converged for each, shape (m,).
        n_samples: Number of samples fitted.
    """

    model: GaussianMixtureModel
    k_values: np.ndarray
    bic: np.ndarray
    converged: np.ndarray
    n_samples: int

    @property
    def k(self) -> int:
        """The chosen number of components."""
        return self.model.n_components


def _check_k_range(k_range: Iterable[int]) -> np.ndarray:
    try:
        ks = [k for k in k_range]
    except TypeError:
        raise ConfigError(f"k_range: expected an iterable of ints, got {k_range!r}") from None
    if not ks:
        raise ConfigError("k_range: expected at least one number of components, got none")
    for k in ks:
        if not isinstance(k, (int, np.integer)) or isinstance(k, bool) or k < 1:
            raise ConfigError(f"k_range: expected ints >= 1, got {k!r}")
    if len(set(ks)) != len(ks):
        raise ConfigError(f"k_range: expected distinct values, got {ks}")
    return np.array(sorted(int(k) for k in ks), dtype=np.int64)


def _full_covariances(gm: Any, covariance_type: str, d: int) -> np.ndarray:
    k = int(gm.n_components)
    c = np.asarray(gm.covariances_, dtype=np.float64)
    if covariance_type == "full":
        return c.copy()
    if covariance_type == "tied":
        return np.repeat(c[None], k, axis=0)
    if covariance_type == "diag":
        return np.stack([np.diag(row) for row in c])
    return c[:, None, None] * np.eye(d)[None]


def fit_gmm(
    X: Any,
    *,
    k_range: Iterable[int] = range(1, 11),
    rng: np.random.Generator | int,
    covariance_type: CovarianceType = "full",
    reg_covar: float = 1e-6,
    n_init: int = 3,
    max_iter: int = 200,
    tol: float = 1e-4,
) -> GMMFit:
    """Fit a Gaussian mixture for every K in ``k_range`` by EM and keep the one with lowest BIC.

    Args:
        X: Samples, shape (n, D), finite.
        k_range: Numbers of components to try.
        rng: Generator (or int seed) from which one EM seed per K is drawn.
        covariance_type: scikit-learn's covariance structure; the result is always full.
        reg_covar: Non-negative regularisation added to the covariance diagonals.
        n_init: EM restarts per K (the best likelihood is kept).
        max_iter: EM iterations per restart.
        tol: EM convergence threshold on the lower bound.

    Returns:
        The chosen model with the BIC curve.

    Raises:
        DataFormatError: If ``X`` is not a finite 2-D array or has fewer samples than the
            largest K.
        ConfigError: If an option is invalid.
    """
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.mixture import GaussianMixture

    try:
        x = np.asarray(X, dtype=np.float64)
    except (TypeError, ValueError):
        raise DataFormatError(f"X: expected a numeric array, got {type(X).__name__}") from None
    if x.ndim != 2 or x.shape[0] < 1 or x.shape[1] < 1:
        raise DataFormatError(f"X: expected a 2-D array of shape (n, D), got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        bad = int(np.count_nonzero(~np.all(np.isfinite(x), axis=1)))
        raise DataFormatError(f"X: expected finite values, got NaN or inf in {bad} row(s)")
    ks = _check_k_range(k_range)
    n = x.shape[0]
    if ks[-1] > n:
        raise DataFormatError(
            f"More components ({ks[-1]}) than samples ({n}); use fewer components or more samples"
        )
    if covariance_type not in _COVARIANCE_TYPES:
        raise ConfigError(
            f"covariance_type: expected one of {list(_COVARIANCE_TYPES)}, got {covariance_type!r}"
        )
    if not isinstance(reg_covar, (int, float)) or not math.isfinite(reg_covar) or reg_covar < 0:
        raise ConfigError(f"reg_covar: expected a finite value >= 0, got {reg_covar!r}")
    for name, v in (("n_init", n_init), ("max_iter", max_iter)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < 1:
            raise ConfigError(f"{name}: expected an int >= 1, got {v!r}")
    if not isinstance(tol, (int, float)) or not math.isfinite(tol) or tol <= 0:
        raise ConfigError(f"tol: expected a finite value > 0, got {tol!r}")
    gen = _as_rng(rng)
    seeds = np.asarray(gen.integers(0, 2**31 - 1, size=ks.shape[0]), dtype=np.int64)

    bics = np.empty(ks.shape[0])
    converged = np.empty(ks.shape[0], dtype=bool)
    best: tuple[float, Any] | None = None
    for i, (k, seed) in enumerate(zip(ks, seeds, strict=True)):
        gm = GaussianMixture(
            n_components=int(k),
            covariance_type=covariance_type,
            reg_covar=float(reg_covar),
            n_init=int(n_init),
            max_iter=int(max_iter),
            tol=float(tol),
            random_state=int(seed),
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            gm.fit(x)
        bics[i] = float(gm.bic(x))
        converged[i] = bool(gm.converged_)
        if best is None or bics[i] < best[0]:
            best = (bics[i], gm)
    if best is None:  # pragma: no cover - ks is non-empty
        raise ConfigError("k_range: nothing was fitted")
    model = GaussianMixtureModel.from_sklearn(best[1])
    for arr in (ks, bics, converged):
        arr.flags.writeable = False
    return GMMFit(model=model, k_values=ks, bic=bics, converged=converged, n_samples=int(n))
