"""Two runs of the same trials side by side: which trials changed, and how.

    python experiments/paired.py --a results/pipeline --b /tmp/jam-pipeline \
        [--label-a without] [--label-b "with --jam"] [--out DIR]

For two result folders of one experiment made with the same seeds (``pipeline`` with and
without an option, ``table3`` at two revisions, ...): the trials are matched by id; per group
(the set, and the method where the rows have one) it counts the trials in both, those that
succeed in each, the outcome changes (A → B, by kind), the trials whose time is the same to the
last bit, and the time differences of the trials that succeed in both. The times compared are
the episode's own (``total_time_s`` for the pipeline, ``t_s`` for Table III, else
``--time-key``). Prints a Markdown table and, with ``--out``, writes it (``paired.md``) with a
CSV of every trial that differs (``paired_changed.csv``). A trial in one folder only is counted,
not compared. Reads the folders only (a run may still be writing one).
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import sys
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from multipih.exceptions import DataFormatError, MultipihError
from multipih.experiment.runner import load_results

TIME_KEYS = ("total_time_s", "t_s")


def time_key(rows: list[dict[str, Any]], given: str | None) -> str:
    """The per-trial time to compare: ``given``, or the first of :data:`TIME_KEYS` the rows
    carry."""
    if given is not None:
        if not all(given in r for r in rows):
            raise DataFormatError(f"--time-key: not every trial has {given!r}")
        return given
    for key in TIME_KEYS:
        if rows and all(key in r for r in rows):
            return key
    raise DataFormatError(
        f"--time-key: the trials carry none of {list(TIME_KEYS)}; name the time field"
    )


def group_of(row: dict[str, Any]) -> str:
    """The table row a trial belongs to: its set, and its method when it has one."""
    parts = [str(row.get("set", "?"))]
    if "method" in row:
        parts.append(str(row["method"]))
    return "-".join(parts)


def compare(
    a: dict[str, dict[str, Any]], b: dict[str, dict[str, Any]], key: str
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Per group: counts and time differences; and every trial that differs."""
    groups: dict[str, list[str]] = defaultdict(list)
    for i in sorted(set(a) | set(b)):
        groups[group_of(a.get(i) or b[i])].append(i)
    table, changed = [], []
    for g, ids in sorted(groups.items()):
        both = [i for i in ids if i in a and i in b]
        flips: Counter[str] = Counter()
        same_time = 0
        deltas = []
        for i in both:
            ra, rb = a[i], b[i]
            ta, tb = float(ra.get(key, math.nan)), float(rb.get(key, math.nan))
            oa, ob = str(ra.get("outcome", "?")), str(rb.get("outcome", "?"))
            identical = oa == ob and (ta == tb or (math.isnan(ta) and math.isnan(tb)))
            same_time += identical
            if oa != ob:
                flips[f"{oa} → {ob}"] += 1
            if ra.get("success") and rb.get("success"):
                deltas.append(tb - ta)
            if not identical:
                changed.append(
                    {
                        "id": i,
                        "group": g,
                        "outcome_a": oa,
                        "outcome_b": ob,
                        f"{key}_a": ta,
                        f"{key}_b": tb,
                        "jam_backoffs_b": rb.get("jam_backoffs", ""),
                        "message_b": rb.get("message", ""),
                    }
                )
        table.append(
            {
                "group": g,
                "both": len(both),
                "only_a": sum(1 for i in ids if i not in b),
                "only_b": sum(1 for i in ids if i not in a),
                "success_a": sum(1 for i in both if a[i].get("success")),
                "success_b": sum(1 for i in both if b[i].get("success")),
                "identical": same_time,
                "flips": dict(flips),
                "delta_median_s": statistics.median(deltas) if deltas else math.nan,
                "delta_min_s": min(deltas) if deltas else math.nan,
                "delta_max_s": max(deltas) if deltas else math.nan,
            }
        )
    return table, changed


def markdown(table: list[dict[str, Any]], key: str, label_a: str, label_b: str) -> str:
    def s(v: float) -> str:
        return "–" if math.isnan(v) else f"{v:+.2f}"

    lines = [
        f"| group | trials in both | SR {label_a} | SR {label_b} | identical ({key}) | "
        f"outcome changes | Δ{key} both inserted: median (min, max) [s] | in one only |",
        "|---|---|---|---|---|---|---|---|",
    ]
    apart = [r["group"] for r in table if r["both"] == 0]
    for r in table:
        if r["both"] == 0:
            continue
        flips = ", ".join(f"{k}: {v}" for k, v in sorted(r["flips"].items())) or "—"
        n = r["both"]
        lines.append(
            f"| {r['group']} | {n} | {r['success_a']}/{n} | {r['success_b']}/{n} | "
            f"{r['identical']} | {flips} | {s(r['delta_median_s'])} ({s(r['delta_min_s'])}, "
            f"{s(r['delta_max_s'])}) | {r['only_a']} / {r['only_b']} |"
        )
    if apart:
        lines += ["", f"No trial in both folders: {', '.join(apart)}."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--a", type=Path, required=True, help="the first result folder")
    ap.add_argument("--b", type=Path, required=True, help="the second result folder")
    ap.add_argument("--label-a", default="A", help="the first folder's name in the table")
    ap.add_argument("--label-b", default="B", help="the second folder's name in the table")
    ap.add_argument("--time-key", default=None, help="the per-trial time field (default: auto)")
    ap.add_argument("--out", type=Path, default=None, help="write paired.md and the changes here")
    args = ap.parse_args(argv)
    try:
        a, b = load_results(args.a), load_results(args.b)
        for flag, runs in (("--a", a), ("--b", b)):
            if not runs:
                raise DataFormatError(f"{flag}: no finished trials in {getattr(args, flag[2:])}")
        key = time_key([*a.values(), *b.values()], args.time_key)
        table, changed = compare(a, b, key)
        md = markdown(table, key, args.label_a, args.label_b)
        print(md, end="")
        if args.out is not None:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "paired.md").write_text(md, encoding="utf-8")
            with (args.out / "paired_changed.csv").open("w", newline="", encoding="utf-8") as f:
                cols = ["id", "group", "outcome_a", "outcome_b", f"{key}_a", f"{key}_b"]
                cols += ["jam_backoffs_b", "message_b"]
                w = csv.DictWriter(f, fieldnames=cols)
                w.writeheader()
                w.writerows(changed)
            print(f"wrote {args.out / 'paired.md'} and {args.out / 'paired_changed.csv'}")
    except (MultipihError, OSError) as exc:
        print(f"paired: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
