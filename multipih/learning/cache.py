"""A cache of :func:`~multipih.learning.fit_gmm` results: the same samples and settings fit once.

Table III fits a GMM per set at the start of every run (K = 1..10 by BIC, two EM restarts each:
~8 s per set on an idle core, minutes on a loaded one), from the same demonstration file and
seed each time. The fit is deterministic for an int seed, so its result can be kept: the key is a
SHA-256 of the samples' dtype, shape and bytes, the fit's settings, the numpy and scikit-learn
versions and the source of :mod:`multipih.learning.gmm` (a change to the fitting code or the
library misses the cache rather than returning an old fit). An entry is one ``.npz`` of plain
arrays (the model and the BIC curve), written atomically; a damaged entry is refitted and
replaced, with a warning.

Where: ``$MULTIPIH_CACHE_DIR``, else ``$XDG_CACHE_HOME/multipih``, else ``~/.cache/multipih``
(:func:`default_cache_dir`), under ``gmm/``.
"""

from __future__ import annotations

import hashlib
import json
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError, MultipihError
from multipih.learning.gmm import GaussianMixtureModel, GMMFit, fit_gmm

#: bump when the entry layout changes
_ENTRY_VERSION = 1


def default_cache_dir() -> Path:
    """``$MULTIPIH_CACHE_DIR``, else ``$XDG_CACHE_HOME/multipih``, else ``~/.cache/multipih``."""
    env = os.environ.get("MULTIPIH_CACHE_DIR")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "multipih"


def _code_digest() -> str:
    from multipih.learning import gmm

    return hashlib.sha256(Path(gmm.__file__).read_bytes()).hexdigest()[:16]


@dataclass(frozen=True)
class FitCache:
    """Fit results kept in a folder (``root/gmm/<key>.npz``).

    Attributes:
        root: the cache folder (:func:`default_cache_dir` by default).
    """

    root: Path

    def key(self, X: np.ndarray, settings: dict[str, Any]) -> str:
        """The entry's name for these samples and settings."""
        import sklearn

        h = hashlib.sha256()
        x = np.ascontiguousarray(X)
        h.update(f"{x.dtype.str}{x.shape}".encode())
        h.update(x.tobytes())
        meta = {
            "settings": settings,
            "numpy": np.__version__,
            "sklearn": sklearn.__version__,
            "code": _code_digest(),
            "entry": _ENTRY_VERSION,
        }
        h.update(json.dumps(meta, sort_keys=True).encode())
        return h.hexdigest()[:32]

    def fit(self, X: Any, *, rng: int, **kwargs: Any) -> tuple[GMMFit, bool]:
        """:func:`fit_gmm` (``rng`` must be an int seed: a generator's state is not a key),
        from the cache when it holds this fit; returns (the fit, whether it came from the
        cache)."""
        if not isinstance(rng, (int, np.integer)) or isinstance(rng, bool):
            raise ConfigError(f"rng: expected an int seed for a cached fit, got {rng!r}")
        x = np.asarray(X, dtype=np.float64)
        settings = {k: (list(v) if isinstance(v, range) else v) for k, v in kwargs.items()}
        settings["rng"] = int(rng)
        path = self.root / "gmm" / f"{self.key(x, settings)}.npz"
        if path.is_file():
            try:
                return _read(path), True
            except DataFormatError as exc:
                warnings.warn(f"fit cache: {exc}; fitting again", stacklevel=2)
        fit = fit_gmm(x, rng=int(rng), **kwargs)
        _write(path, fit)
        return fit, False


def _write(path: Path, fit: GMMFit) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    m = fit.model
    with open(tmp, "wb") as fh:
        np.savez(
            fh,
            entry=np.array(_ENTRY_VERSION),
            weights=m.weights,
            means=m.means,
            covariances=m.covariances,
            k_values=fit.k_values,
            bic=fit.bic,
            converged=fit.converged,
            n_samples=np.array(fit.n_samples),
        )
    os.replace(tmp, path)


def _read(path: Path) -> GMMFit:
    keys = ("entry", "weights", "means", "covariances", "k_values", "bic", "converged")
    try:
        with open(path, "rb") as fh, np.load(fh, allow_pickle=False) as data:
            missing = [k for k in (*keys, "n_samples") if k not in data.files]
            if missing:
                raise DataFormatError(f"{path}: missing key(s) {missing}")
            if int(data["entry"][()]) != _ENTRY_VERSION:
                raise DataFormatError(f"{path}: entry version {int(data['entry'][()])}")
            arrays = {k: np.array(data[k]) for k in keys}
            n = int(data["n_samples"][()])
    except DataFormatError:
        raise
    except (OSError, ValueError, EOFError, KeyError) as exc:
        raise DataFormatError(f"{path}: unreadable ({exc})") from None
    try:
        model = GaussianMixtureModel(arrays["weights"], arrays["means"], arrays["covariances"])
    except MultipihError as exc:  # the model's own validation names the problem
        raise DataFormatError(f"{path}: {exc}") from None
    for k in ("k_values", "bic", "converged"):
        arrays[k].flags.writeable = False
    return GMMFit(
        model=model,
        k_values=arrays["k_values"],
        bic=arrays["bic"],
        converged=arrays["converged"],
        n_samples=n,
    )
