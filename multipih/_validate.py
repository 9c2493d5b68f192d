"""Small validation helpers shared by the frozen config dataclasses."""

from __future__ import annotations

import json
import math
import tempfile
from dataclasses import fields, is_dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, MultipihError


def check_finite(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise err(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(v):
        raise err(f"{name}: expected a finite number, got {value!r}")
    return v


def check_positive(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    v = check_finite(name, value, err)
    if v <= 0.0:
        raise err(f"{name}: expected a value > 0, got {value!r}")
    return v


def check_nonneg(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    v = check_finite(name, value, err)
    if v < 0.0:
        raise err(f"{name}: expected a value >= 0, got {value!r}")
    return v


def check_range(
    name: str,
    value: float,
    lo: float,
    hi: float,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    err: type[MultipihError] = ConfigError,
) -> float:
    v = check_finite(name, value, err)
    bad_lo = v <= lo if lo_open else v < lo
    bad_hi = v >= hi if hi_open else v > hi
    if bad_lo or bad_hi:
        lb = "(" if lo_open else "["
        rb = ")" if hi_open else "]"
        raise err(f"{name}: expected a value in {lb}{lo}, {hi}{rb}, got {value!r}")
    return v


def as_vector(
    name: str, value: Any, size: int, err: type[MultipihError] = ConfigError
) -> np.ndarray:
    """A finite float vector of the given size; a scalar is broadcast."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise err(
            f"{name}: expected a number or a sequence of {size} numbers, got {value!r}"
        ) from None
    if arr.ndim == 0:
        arr = np.full(size, float(arr))
    if arr.shape != (size,):
        raise err(f"{name}: expected shape ({size},) or a scalar, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise err(f"{name}: expected finite values, got {arr.tolist()}")
    return arr


def check_int_min(name: str, value: Any, lo: int, err: type[MultipihError] = ConfigError) -> int:
    """An int (not a bool, not a float) >= ``lo``: seeds, counts."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise err(f"{name}: expected an int >= {lo}, got {value!r}")
    if value < lo:
        raise err(f"{name}: expected an int >= {lo}, got {value!r}")
    return int(value)


def check_seed(name: str, value: Any) -> int:
    """A seed numpy's generators accept: an int >= 0."""
    return check_int_min(name, value, 0)


def writable_dir(name: str, path: str | Path) -> Path:
    """Create the output folder ``path`` (with its parents) and check that a file can be written
    in it, before any work is done; returns it.

    Raises:
        ConfigError: ``path`` is a file, a parent is a file, it cannot be created, or it is not
            writable (naming ``name``, e.g. ``--out``).
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ConfigError(f"{name}: expected a folder, got the file {str(p)!r}")
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(
            f"{name}: expected a folder that can be created, got {str(p)!r} ({exc.strerror or exc})"
        ) from None
    try:
        with tempfile.NamedTemporaryFile(dir=p, prefix=".multipih-write-check-"):
            pass
    except OSError as exc:
        raise ConfigError(
            f"{name}: expected a writable folder, got {str(p)!r} ({exc.strerror or exc})"
        ) from None
    return p


def config_overrides(name: str, text: str, cls: type) -> dict[str, Any]:
    """Parse ``text``, a JSON object of ``cls``'s (a config dataclass's) fields, and check it
    builds a ``cls``; returns the dict.

    Raises:
        ConfigError: not JSON, not an object, unknown fields (named, with the valid ones), or a
            value ``cls`` refuses.
    """
    if not (isinstance(cls, type) and is_dataclass(cls)):
        raise TypeError(f"cls: expected a dataclass type, got {cls!r}")
    what = f"a JSON object of {cls.__name__} fields"
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ConfigError(
            f"{name}: expected {what}, got {text!r} (not JSON: {exc.msg} at char {exc.pos})"
        ) from None
    if not isinstance(data, dict):
        raise ConfigError(f"{name}: expected {what}, got a JSON {type(data).__name__}: {text!r}")
    valid = [f.name for f in fields(cls) if f.init]
    unknown = sorted(set(data) - set(valid))
    if unknown:
        raise ConfigError(
            f"{name}: unknown {cls.__name__} field(s) {unknown}; valid fields: {valid}"
        )
    try:
        cls(**data)
    except MultipihError as exc:
        raise ConfigError(f"{name}: {exc}") from None
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{name}: {cls.__name__} refused {text!r}: {exc}") from None
    return data
