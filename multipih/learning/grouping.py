"""Split the Gaussian centres into groups and pick the compliant set S (Algorithm 1, lines 1–2).

Rule, precisely:

1. K-means (scikit-learn, seeded, ``n_init`` restarts) splits the K centres μ_k into
   ``n_groups`` (= 3) groups, on the raw centres as in the paper (``standardize=False``; on the
   paper's Table II this gives {G1, G5}, {G2, G6}, {G3, G4, G7}) or on centres standardised per
   dimension across the K components (``standardize=True``). With K <= ``n_groups`` every
   component is its own group (so with K = 1, S = {0} and s_p ≡ 1: always IMC).
2. Each group j has a centroid μ^j = the unweighted mean of its member centres (the K-means
   centre, in data units).
3. S is the group whose centroid minimises the Euclidean norm of (μ^j_fx / σ_fx, μ^j_ωy / σ_ωy),
   where σ_d is the standard deviation of the K component centres in dimension d (1 if that is
   0), so that newtons and rad/s weigh alike. A group with both the smallest |μ^j_fx| and the
   smallest |μ^j_ωy| always minimises this norm (``unanimous`` is then True); the norm only
   arbitrates when the two criteria disagree.
With ``weight_by_prior=True`` every centre counts with its prior π_k: K-means minimises the
prior-weighted inertia, σ_d is the prior-weighted spread, and a group's centroid is the
prior-weighted mean of its centres — so that components EM fitted to a handful of transient
samples (π_k ~ 1e-4) neither pull a K-means centre nor stretch the scale.

4. Ties go to the lowest group label; labels are renumbered so that groups appear in order of
   their first component.

Each control step, s_p = Σ_{k∈S} h_k (:func:`s_p`).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError
from multipih.learning.gmm import GaussianMixtureModel, GMMFit

__all__ = ["ComponentGroups", "GroupingConfig", "s_p", "select_compliant_set"]


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


@dataclass(frozen=True)
class GroupingConfig:
    """How the centres are grouped and S chosen.

    Attributes:
        n_groups: Number of K-means groups (the paper: 3).
        criterion_dims: Dimensions of ξ whose centroid magnitude picks S (f_x = 0, ω_y = 3).
        standardize: Run K-means on per-dimension standardised centres instead of raw ones.
        seed: K-means random seed.
        n_init: K-means restarts.
        weight_by_prior: Weigh each centre by its prior π_k (see the module docstring).
    """

    n_groups: int = 3
    criterion_dims: tuple[int, ...] = (0, 3)
    standardize: bool = False
    seed: int = 0
    n_init: int = 10
    weight_by_prior: bool = False

    def __post_init__(self) -> None:
        if not _is_int(self.n_groups) or self.n_groups < 1:
            raise ConfigError(f"n_groups: expected an int >= 1, got {self.n_groups!r}")
        dims = self.criterion_dims
        if (
            not isinstance(dims, tuple)
            or not dims
            or not all(_is_int(d) and d >= 0 for d in dims)
            or len(set(dims)) != len(dims)
        ):
            raise ConfigError(
                f"criterion_dims: expected a non-empty tuple of distinct ints >= 0, got {dims!r}"
            )
        if not isinstance(self.weight_by_prior, bool):
            raise ConfigError(f"weight_by_prior: expected a bool, got {self.weight_by_prior!r}")
        if not isinstance(self.standardize, bool):
            raise ConfigError(f"standardize: expected a bool, got {self.standardize!r}")
        if not _is_int(self.seed) or self.seed < 0:
            raise ConfigError(f"seed: expected an int >= 0, got {self.seed!r}")
        if not _is_int(self.n_init) or self.n_init < 1:
            raise ConfigError(f"n_init: expected an int >= 1, got {self.n_init!r}")


@dataclass(frozen=True, eq=False)
class ComponentGroups:
    """Grouping of the K components and the compliant set S.

    Attributes:
        labels: Group of each component, shape (K,), values in [0, n_groups).
        centroids: Centroid μ^j of each group in data units, shape (n_groups, D).
        scores: The criterion norm of each group (smaller is more compliant), shape (n_groups,).
        compliant_group: Label of the group chosen as S.
        S: Indices of the components in S, sorted, shape (|S|,).
        mask: 1.0 for components in S, else 0.0, shape (K,) (so s_p = h @ mask).
        unanimous: Whether S has both the smallest |μ_fx| and the smallest |μ_ωy|.
    """

    labels: np.ndarray
    centroids: np.ndarray
    scores: np.ndarray
    compliant_group: int
    S: np.ndarray
    mask: np.ndarray
    unanimous: bool

    def s_p(self, h: Any) -> float:
        """s_p = Σ_{k∈S} h_k for one responsibility vector h of shape (K,)."""
        return float(np.dot(h, self.mask))


def select_compliant_set(
    model: GaussianMixtureModel | GMMFit, config: GroupingConfig | None = None
) -> ComponentGroups:
    """Group the centres by K-means and choose S (see the module docstring for the rule).

    Args:
        model: The fitted mixture.
        config: Grouping options; defaults to ``GroupingConfig()``.

    Returns:
        The groups and S.

    Raises:
        ConfigError: If a criterion dimension is out of range for the model.
    """
    from sklearn.cluster import KMeans

    cfg = GroupingConfig() if config is None else config
    if isinstance(model, GMMFit):
        model = model.model
    if not isinstance(model, GaussianMixtureModel):
        raise ConfigError(
            f"model: expected a GaussianMixtureModel or GMMFit, got {type(model).__name__}"
        )
    mu = model.means
    k, d = mu.shape
    dims = list(cfg.criterion_dims)
    if max(dims) >= d:
        raise ConfigError(
            f"criterion_dims: expected indices in [0, {d - 1}] for a {d}-D model, got {dims}"
        )
    if cfg.weight_by_prior and float(model.weights.sum()) > 0.0:
        wts = model.weights / model.weights.sum()
    else:
        wts = np.full(k, 1.0 / k)
    centre = wts @ mu
    spread = np.sqrt(wts @ (mu - centre) ** 2)
    spread = np.where(spread > 0.0, spread, 1.0)
    if k <= cfg.n_groups:
        raw = np.arange(k)
    else:
        z = (mu - centre) / spread if cfg.standardize else mu
        km = KMeans(n_clusters=cfg.n_groups, n_init=cfg.n_init, random_state=cfg.seed)
        with warnings.catch_warnings():
            # Fewer distinct centres than groups: K-means says so; the labels are still valid.
            warnings.simplefilter("ignore")
            raw = km.fit_predict(z, sample_weight=wts if cfg.weight_by_prior else None)
    # Renumber groups in order of first appearance, dropping empty ones.
    _, first = np.unique(raw, return_index=True)
    order = raw[np.sort(first)]
    remap = {int(g): i for i, g in enumerate(order)}
    labels = np.array([remap[int(g)] for g in raw], dtype=np.int64)
    n_groups = len(order)
    centroids = np.stack([_group_mean(mu, wts, labels == j) for j in range(n_groups)])
    crit = centroids[:, dims] / spread[dims]
    scores = np.sqrt(np.sum(crit * crit, axis=1))
    chosen = int(scores.argmin())
    absc = np.abs(centroids[:, dims])
    unanimous = bool(np.all(absc[chosen] <= absc.min(axis=0)))
    s_idx = np.flatnonzero(labels == chosen).astype(np.int64)
    mask = (labels == chosen).astype(np.float64)
    for arr in (labels, centroids, scores, s_idx, mask):
        arr.flags.writeable = False
    return ComponentGroups(
        labels=labels,
        centroids=centroids,
        scores=scores,
        compliant_group=chosen,
        S=s_idx,
        mask=mask,
        unanimous=unanimous,
    )


def _group_mean(mu: np.ndarray, wts: np.ndarray, sel: np.ndarray) -> np.ndarray:
    w = wts[sel]
    if float(w.sum()) <= 0.0:
        out: np.ndarray = mu[sel].mean(axis=0)
        return out
    res: np.ndarray = (w @ mu[sel]) / w.sum()
    return res


def s_p(h: Any, S: Any) -> Any:
    """Probability mass of the compliant set: s_p = Σ_{k∈S} h_k (Algorithm 1, line 8).

    Args:
        h: Responsibilities, shape (K,) or (n, K).
        S: Component indices of S, or a :class:`ComponentGroups`.

    Returns:
        A float for one h, an array of shape (n,) for a batch.

    Raises:
        DataFormatError: If ``h`` is not 1-D/2-D or an index in S is out of range.
    """
    hh = np.asarray(h, dtype=np.float64)
    if isinstance(S, ComponentGroups):
        if hh.ndim not in (1, 2) or hh.shape[-1] != S.mask.shape[0]:
            raise DataFormatError(
                f"h: expected shape ({S.mask.shape[0]},) or (n, {S.mask.shape[0]}), "
                f"got shape {hh.shape}"
            )
        out = hh @ S.mask
        return float(out) if hh.ndim == 1 else out
    idx = np.asarray(S)
    if hh.ndim not in (1, 2):
        raise DataFormatError(f"h: expected shape (K,) or (n, K), got shape {hh.shape}")
    if idx.ndim != 1 or (idx.size and idx.dtype.kind not in "iu"):
        raise DataFormatError(f"S: expected a 1-D array of component indices, got {S!r}")
    kk = hh.shape[-1]
    if idx.size and (idx.min() < 0 or idx.max() >= kk):
        raise DataFormatError(f"S: expected indices in [0, {kk - 1}], got {idx.tolist()}")
    res = hh[..., idx.astype(np.intp)].sum(axis=-1)
    return float(res) if hh.ndim == 1 else res
