"""Plain-array files of the monitoring package: one writer and one checked reader (no pickle)."""

from __future__ import annotations

import os
import zipfile
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import DataFormatError


def save_arrays(
    path: str | os.PathLike[str], fmt: str, version: int, arrays: dict[str, Any]
) -> Path:
    """Write ``arrays`` with a ``format`` tag and a ``version`` to a compressed ``.npz``."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    payload = {"format": np.array(fmt), "version": np.array(version), **arrays}
    with open(p, "wb") as fh:
        np.savez_compressed(fh, **payload)  # type: ignore[arg-type]
    return p


def load_arrays(
    path: str | os.PathLike[str], fmt: str, version: int | tuple[int, ...], noun: str
) -> dict[str, np.ndarray]:
    """Every array of a file written by :func:`save_arrays` with ``fmt``; ``noun`` names the
    kind of file in the errors ("a monitor file", "an HMM recogniser", ...); ``version``: the
    version (or versions) read."""
    versions = (version,) if isinstance(version, int) else tuple(version)
    p = Path(path)
    try:
        with open(p, "rb") as fh, np.load(fh, allow_pickle=False) as data:
            d = {k: data[k] for k in data.files}
    except FileNotFoundError:
        raise DataFormatError(f"{p}: no such file") from None
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError, AttributeError) as exc:
        raise DataFormatError(f"{p}: damaged or not {noun} ({exc})") from None
    if str(d.get("format", np.array(""))[()]) != fmt:
        raise DataFormatError(f"{p}: not a multipih {noun.split(' ', 1)[1]}")
    if "version" not in d or int(d["version"][()]) not in versions:
        got = int(d["version"][()]) if "version" in d else None
        want = " or ".join(str(v) for v in versions)
        raise DataFormatError(f"{p}: unsupported version {got} (expected {want})")
    return d
