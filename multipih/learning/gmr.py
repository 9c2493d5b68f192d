"""Gaussian mixture regression (Eqs. 12–13 of the paper), precomputed for a fast control loop.

With ξ = (f_x, f_z, m_y, ω_y) the inputs are ξ^I = ξ[(0, 1, 2)] and the output ξ^O = ξ[(3,)].
For each component k, with Σ_k split into blocks II, IO, OI, OO::

    h_k(x)   = π_k N(x; μ_k^I, Σ_k^II) / Σ_j π_j N(x; μ_j^I, Σ_j^II)          (Eq. 13)
    ŷ_k(x)   = μ_k^O + Σ_k^OI (Σ_k^II)^-1 (x − μ_k^I)
    Σ̂_k      = Σ_k^OO − Σ_k^OI (Σ_k^II)^-1 Σ_k^IO
    E[y | x] = Σ_k h_k(x) ŷ_k(x)                                              (Eq. 12)

Everything that does not depend on x is computed once in :class:`GMR`: the inverse Cholesky
factors of Σ_k^II, the regression matrices, the conditional covariances and the log-normalisers.
One :meth:`GMR.predict` is then a handful of small numpy calls (no scipy, no Python loop over k).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError, NotFittedError
from multipih.learning.gmm import GaussianMixtureModel, GMMFit, _as_rng

__all__ = ["GMR"]

_LOG_2PI = math.log(2.0 * math.pi)
_isfinite = math.isfinite


def _check_indices(name: str, idx: Any, d: int) -> tuple[int, ...]:
    try:
        arr = np.atleast_1d(np.asarray(idx))
    except (TypeError, ValueError):
        raise ConfigError(f"{name}: expected a sequence of ints, got {idx!r}") from None
    if arr.ndim != 1 or arr.size == 0 or arr.dtype.kind not in "iu":
        raise ConfigError(f"{name}: expected a non-empty sequence of ints, got {idx!r}")
    vals = tuple(int(i) for i in arr)
    if any(not 0 <= i < d for i in vals):
        raise ConfigError(f"{name}: expected indices in [0, {d - 1}], got {list(vals)}")
    if len(set(vals)) != len(vals):
        raise ConfigError(f"{name}: expected distinct indices, got {list(vals)}")
    return vals


class GMR:
    """Gaussian mixture regression from input dimensions ``in_idx`` to ``out_idx``.

    Args:
        model: A fitted mixture (a :class:`GaussianMixtureModel` or a :class:`GMMFit`).
        in_idx: Indices of the input dimensions ξ^I (default f_x, f_z, m_y).
        out_idx: Indices of the output dimensions ξ^O (default ω_y).

    Raises:
        NotFittedError: If ``model`` is None.
        ConfigError: If ``model`` is of another type or the indices are invalid or overlap.

    The object is immutable after construction and safe to share between threads.
    """

    def __init__(
        self,
        model: GaussianMixtureModel | GMMFit,
        in_idx: Any = (0, 1, 2),
        out_idx: Any = (3,),
    ) -> None:
        if model is None:
            raise NotFittedError("GMR: expected a fitted GaussianMixtureModel, got None")
        if isinstance(model, GMMFit):
            model = model.model
        if not isinstance(model, GaussianMixtureModel):
            raise ConfigError(
                f"model: expected a GaussianMixtureModel or GMMFit, got {type(model).__name__}"
            )
        d = model.n_features
        i_in = _check_indices("in_idx", in_idx, d)
        i_out = _check_indices("out_idx", out_idx, d)
        common = sorted(set(i_in) & set(i_out))
        if common:
            raise ConfigError(f"in_idx and out_idx: expected disjoint sets, both contain {common}")
        self.model = model
        self.in_idx = i_in
        self.out_idx = i_out
        k, di, do = model.n_components, len(i_in), len(i_out)
        self.n_components = k
        self.n_in = di
        self.n_out = do

        ii, oo = np.array(i_in), np.array(i_out)
        cov = model.covariances
        mu_i = model.means[:, ii]  # (K, Di)
        mu_o = model.means[:, oo]  # (K, Do)
        s_ii = cov[:, ii[:, None], ii[None, :]]  # (K, Di, Di)
        s_oi = cov[:, oo[:, None], ii[None, :]]  # (K, Do, Di)
        s_oo = cov[:, oo[:, None], oo[None, :]]  # (K, Do, Do)
        try:
            chol_ii = np.linalg.cholesky(s_ii)
        except np.linalg.LinAlgError:  # pragma: no cover - a marginal of an SPD matrix is SPD
            raise ConfigError("model: an input block Σ_II is not positive definite") from None
        eye = np.broadcast_to(np.eye(di), s_ii.shape)
        linv = np.linalg.solve(chol_ii, eye)  # L^-1, lower triangular
        prec_ii = np.swapaxes(linv, 1, 2) @ linv  # Σ_II^-1
        reg = s_oi @ prec_ii  # Σ_OI Σ_II^-1, (K, Do, Di)
        cond_cov = s_oo - reg @ np.swapaxes(s_oi, 1, 2)
        cond_cov = 0.5 * (cond_cov + np.swapaxes(cond_cov, 1, 2))
        try:
            cond_chol = np.linalg.cholesky(cond_cov)
        except np.linalg.LinAlgError:
            raise ConfigError(
                "model: a conditional covariance Σ_OO − Σ_OI Σ_II⁻¹ Σ_IO is not positive "
                "definite (covariances too ill-conditioned)"
            ) from None
        with np.errstate(divide="ignore"):
            log_norm = (
                np.log(model.weights)
                - 0.5 * di * _LOG_2PI
                - np.log(np.diagonal(chol_ii, axis1=1, axis2=2)).sum(axis=1)
            )
        nz = k * di
        # One matrix maps x to [z_1..z_K, (ŷ_1, 1)..(ŷ_K, 1)]: z_k = L_k^-1 (x − μ_k^I) and
        # ŷ_k = μ_k^O + A_k (x − μ_k^I); the constant 1 per component makes e @ P give Σ e_k.
        mat = np.zeros((nz + k * (do + 1), di))
        off = np.zeros(nz + k * (do + 1))
        mat[:nz] = linv.reshape(nz, di)
        off[:nz] = -np.einsum("kij,kj->ki", linv, mu_i).reshape(nz)
        pred_mat = np.zeros((k, do + 1, di))
        pred_mat[:, :do] = reg
        pred_off = np.ones((k, do + 1))
        pred_off[:, :do] = mu_o - np.einsum("koi,ki->ko", reg, mu_i)
        mat[nz:] = pred_mat.reshape(k * (do + 1), di)
        off[nz:] = pred_off.reshape(k * (do + 1))
        # G sums −½ z² over each component's block.
        gsum = np.zeros((k, nz))
        for c in range(k):
            gsum[c, c * di : (c + 1) * di] = -0.5

        self._nz = nz
        self._mat = mat
        self._mat_t = np.ascontiguousarray(mat.T)
        self._off = off
        self._gsum = gsum
        self._gsum_t = np.ascontiguousarray(gsum.T)
        self._log_norm = log_norm
        self._pred_shape = (k, do + 1)
        self.regression = reg
        self.conditional_covariances = cond_cov
        self._cond_chol = cond_chol
        for arr in (mat, self._mat_t, off, gsum, self._gsum_t, log_norm, reg, cond_cov, cond_chol):
            arr.flags.writeable = False

    def __repr__(self) -> str:
        return (
            f"GMR(n_components={self.n_components}, in_idx={self.in_idx}, out_idx={self.out_idx})"
        )

    def _bad_x(self, x_in: Any, x: np.ndarray) -> DataFormatError:
        if x.shape != (self.n_in,):
            return DataFormatError(
                f"x_in: expected shape ({self.n_in},), got shape {np.shape(x_in)}"
            )
        if not np.all(np.isfinite(x)):
            return DataFormatError(f"x_in: expected finite values, got {x.tolist()}")
        return DataFormatError(
            f"x_in: {x.tolist()} is too far from every component (log-densities overflow)"
        )

    def predict(self, x_in: Any) -> tuple[np.ndarray, np.ndarray]:
        """Conditional expectation and responsibilities for ONE input sample.

        Args:
            x_in: Input ξ^I, shape (D_in,).

        Returns:
            ``(E[y | x], h)``: the expectation, shape (D_out,) (Eq. 12), and the
            responsibilities h_k, shape (K,) (Eq. 13). Both are new arrays.

        Raises:
            DataFormatError: If ``x_in`` has the wrong shape or a non-finite value.
        """
        x = np.asarray(x_in, dtype=np.float64)
        if x.shape != (self.n_in,) or not all(map(_isfinite, x.tolist())):
            raise self._bad_x(x_in, x)
        v = self._mat @ x
        v += self._off
        z = v[: self._nz]
        a = self._gsum @ (z * z)
        a += self._log_norm
        m = a[a.argmax()]
        if not -math.inf < m:  # only when x is ~1e150 away and z² overflows
            raise self._bad_x(x_in, x)
        a -= m
        e = np.exp(a)
        r = e @ v[self._nz :].reshape(self._pred_shape)
        s = r[-1]  # Σ_k e_k >= 1
        return r[:-1] / s, e / s

    def responsibilities(self, x_in: Any) -> np.ndarray:
        """Responsibilities h_k (Eq. 13), shape (K,) for one sample or (n, K) for a batch."""
        x = np.asarray(x_in, dtype=np.float64)
        if x.ndim == 2:
            return self.predict_batch(x)[1]
        return self.predict(x)[1]

    def predict_batch(self, X_in: Any) -> tuple[np.ndarray, np.ndarray]:
        """Vectorised :meth:`predict`: ``(E[y | x], h)`` of shapes (n, D_out) and (n, K)."""
        try:
            x = np.asarray(X_in, dtype=np.float64)
        except (TypeError, ValueError):
            raise DataFormatError(
                f"X_in: expected a numeric array, got {type(X_in).__name__}"
            ) from None
        if x.ndim != 2 or x.shape[1] != self.n_in:
            raise DataFormatError(
                f"X_in: expected shape (n, {self.n_in}), got shape {np.shape(X_in)}"
            )
        if not np.all(np.isfinite(x)):
            bad = np.flatnonzero(~np.all(np.isfinite(x), axis=1))
            raise DataFormatError(
                f"X_in: expected finite values, got NaN or inf in rows {bad[:10].tolist()}"
            )
        v = x @ self._mat_t + self._off
        z = v[:, : self._nz]
        a = (z * z) @ self._gsum_t + self._log_norm
        a -= a.max(axis=1, keepdims=True)
        e = np.exp(a)
        p = v[:, self._nz :].reshape(x.shape[0], *self._pred_shape)
        r = np.einsum("nk,nko->no", e, p)
        s = r[:, -1:]
        return r[:, :-1] / s, e / s

    def condition(self, x_in: Any) -> GaussianMixtureModel:
        """The conditional mixture P(ξ^O | ξ^I = x) as a :class:`GaussianMixtureModel`."""
        x = np.asarray(x_in, dtype=np.float64)
        y, h = self.predict(x)
        v = self._mat @ x + self._off
        means = v[self._nz :].reshape(self._pred_shape)[:, :-1]
        del y
        return GaussianMixtureModel(h, means, self.conditional_covariances)

    def sample_conditional(
        self, x_in: Any, rng: np.random.Generator | int, size: int | None = None
    ) -> np.ndarray:
        """Draw ω_y from the conditional mixture P(ξ^O | ξ^I = x) (the paper's baseline C).

        Args:
            x_in: Input ξ^I, shape (D_in,).
            rng: Generator (or int seed).
            size: Number of draws; None for one draw.

        Returns:
            Shape (D_out,) for ``size=None``, else (size, D_out).
        """
        gen = _as_rng(rng)
        x = np.asarray(x_in, dtype=np.float64)
        _, h = self.predict(x)
        v = self._mat @ x + self._off
        means = v[self._nz :].reshape(self._pred_shape)[:, :-1]
        n = 1 if size is None else size
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 0:
            raise ConfigError(f"size: expected None or an int >= 0, got {size!r}")
        cdf = np.cumsum(h)
        ks = np.minimum(
            np.searchsorted(cdf, gen.random(int(n)) * cdf[-1], side="right"), self.n_components - 1
        )
        eps = gen.standard_normal((int(n), self.n_out))
        out: np.ndarray = means[ks] + np.einsum("nij,nj->ni", self._cond_chol[ks], eps)
        return out[0] if size is None else out
