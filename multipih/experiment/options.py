"""Pieces the experiments' command lines share: ``--sets`` (with ``--set`` as a deprecated alias),
one output folder per set, and the closing report (the tables and the files written).

Experiments that write one folder per set (``stage1``, ``estimation``) write into ``--out`` itself
for one set and into ``<out>/<set>/`` for several (:func:`set_folders`).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from multipih.exceptions import ConfigError

SETS_HELP = "Q1, Q2, Q3 or paths to spec .toml files"


class _OneSet(argparse.Action):
    """``--set X``: the deprecated spelling of ``--sets X`` (stores a one-set list)."""

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: Any,
        option_string: str | None = None,
    ) -> None:
        setattr(namespace, self.dest, [values])


def add_sets_argument(
    parser: argparse.ArgumentParser,
    *,
    default: Sequence[str] | None,
    alias: bool = False,
    what: str = "",
) -> None:
    """``--sets SET [SET ...]`` (``dest="sets"``); required when ``default`` is None.

    Args:
        default: the sets when the flag is absent, or None to require it.
        alias: also accept ``--set SET`` (the older one-set flag, kept as a deprecated alias;
            the two are mutually exclusive).
        what: appended to the help (e.g. where the outputs of several sets go).
    """
    tail = f"; {what}" if what else ""
    dflt = f" (default {' '.join(default)})" if default is not None else " (required)"
    help_sets = f"one or several sets: {SETS_HELP}{tail}{dflt}"
    if not alias:
        parser.add_argument(
            "--sets",
            nargs="+",
            metavar="SET",
            default=list(default) if default is not None else None,
            required=default is None,
            help=help_sets,
        )
        return
    group = parser.add_mutually_exclusive_group(required=default is None)
    group.add_argument(
        "--sets",
        nargs="+",
        metavar="SET",
        default=list(default) if default is not None else None,
        help=help_sets,
    )
    group.add_argument(
        "--set",
        dest="sets",
        action=_OneSet,
        metavar="SET",
        default=argparse.SUPPRESS,
        help="alias of --sets (deprecated): one set",
    )


def sets_of(args: argparse.Namespace) -> list[str]:
    """The sets of a run: ``args.sets``, or ``[args.set]`` from a namespace built the older way."""
    sets = getattr(args, "sets", None)
    if sets is None and getattr(args, "set", None) is not None:
        sets = [args.set]
    if isinstance(sets, str):
        sets = [sets]
    return check_sets("--sets", sets)


def check_sets(name: str, sets: Any, what: str = f"sets ({SETS_HELP})") -> list[str]:
    """A non-empty list of distinct set names or paths (or, with ``what``, of other names).

    Raises:
        ConfigError: empty, not a list, or a value given twice (naming ``name``).
    """
    if not isinstance(sets, (list, tuple)) or not sets:
        raise ConfigError(f"{name}: expected one or more {what}, got {sets!r}")
    out = [str(s) for s in sets]
    twice = sorted({s for s in out if out.count(s) > 1})
    if twice:
        raise ConfigError(f"{name}: expected distinct values, got {twice} more than once in {out}")
    return out


def set_folders(name: str, sets: Sequence[str], out: str | Path) -> list[tuple[str, Path]]:
    """(set, output folder) for each set: ``out`` itself for one set, ``out/<set name>/`` for
    several (the set's ``name``, so ``Q1`` or the ``name`` in a spec file). Loads every set first,
    so a bad spec file is refused before anything runs; creates nothing.

    Raises:
        SpecError: a set that does not load.
        ConfigError: two sets with the same name (their folders would collide).
    """
    from multipih.geometry import load_set

    sets = check_sets(name, list(sets))
    names = [load_set(s).name for s in sets]
    if len(sets) == 1:
        return [(sets[0], Path(out))]
    seen: dict[str, str] = {}
    for s, n in zip(sets, names, strict=True):
        if n in seen:
            raise ConfigError(
                f"{name}: expected sets with distinct names (one folder <out>/<name> each), got "
                f"{seen[n]!r} and {s!r} both named {n!r}"
            )
        if n in ("", ".", "..") or Path(n).name != n:
            raise ConfigError(f"{name}: set {s!r} has the name {n!r}, not usable as a folder name")
        seen[n] = s
    return [(s, Path(out) / n) for s, n in zip(sets, names, strict=True)]


def per_set_args(args: argparse.Namespace, set_name: str, out: Path) -> argparse.Namespace:
    """A copy of ``args`` for one set, as the one-set commands had it: ``set`` (no ``sets``) and
    that set's ``out`` (so a run's recorded settings are the same as before ``--sets``)."""
    d = dict(vars(args))
    d.pop("sets", None)
    d["set"] = set_name
    d["out"] = str(out)
    return argparse.Namespace(**d)


def existing(folder: str | Path, names: Iterable[str]) -> list[Path]:
    """``folder/name`` for the names that exist (the files a run wrote there)."""
    root = Path(folder)
    return [root / n for n in names if (root / n).exists()]


def print_report(tables: Iterable[Path], files: Iterable[Path | str]) -> None:
    """Print each table file (markdown) and then the list of files written (paths, or a line
    such as ``<out>/episodes/ (40 episode files)``)."""
    for t in tables:
        if t.is_file():
            print(t.read_text(encoding="utf-8").rstrip("\n"))
            print()
    files = list(files)
    print(f"files written ({len(files)}):")
    for f in files:
        print(f"  {f}")


def run_sets(
    args: argparse.Namespace,
    folders: Sequence[tuple[str, Path]],
    run_set: Callable[[argparse.Namespace], dict[str, Any]],
    outputs: Iterable[str],
    table_name: str,
) -> dict[str, Any]:
    """Run ``run_set`` once per (set, folder), print every folder's ``table_name`` and the files
    written; returns the one set's headline, or the headlines keyed by set."""
    names = list(outputs)
    headline: dict[str, dict[str, Any]] = {}
    files: list[Path] = []
    for set_name, folder in folders:
        headline[set_name] = run_set(per_set_args(args, set_name, folder))
        files += existing(folder, names)
    print_report([folder / table_name for _, folder in folders], files)
    return next(iter(headline.values())) if len(headline) == 1 else headline


def json_safe(o: Any, found: list[dict[str, Any]] | None = None, at: tuple[Any, ...] = ()) -> Any:
    """``o`` as plain JSON values: NaN and infinities as null (valid JSON, RFC 8259), numpy
    scalars and arrays as Python numbers and lists, tuples as lists. With ``found``, each
    non-finite number replaced is listed there as ``{"at": [key or index, ...], "value":
    "nan" | "inf" | "-inf"}`` (``at`` is the path down to ``o``)."""
    import math

    import numpy as np

    if isinstance(o, dict):
        return {str(k): json_safe(v, found, (*at, str(k))) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [json_safe(v, found, (*at, i)) for i, v in enumerate(o)]
    if isinstance(o, np.ndarray):
        return json_safe(o.tolist(), found, at)
    if isinstance(o, np.generic):
        o = o.item()
    if isinstance(o, float) and not math.isfinite(o):
        if found is not None:
            found.append({"at": list(at), "value": repr(o)})
        return None
    if isinstance(o, Path):
        return str(o)
    return o


def json_nan(o: Any) -> Any:
    """The inverse for reading a summary back: the nulls :func:`json_safe` wrote for NaN are NaN
    again (so that tables format them as before)."""
    if isinstance(o, dict):
        return {k: json_nan(v) for k, v in o.items()}
    if isinstance(o, list):
        return [json_nan(v) for v in o]
    return float("nan") if o is None else o


def json_text(o: Any, **kw: Any) -> str:
    """``json.dumps`` of :func:`json_safe` (``allow_nan=False``: a NaN left over is a bug)."""
    import json

    return json.dumps(json_safe(o), allow_nan=False, **kw)
