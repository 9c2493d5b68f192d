"""The README's stage-1 table from the per-set runs: ``results/stage1/<set>/summary.json`` ->
``results/stage1/table.md`` (one row per set).

    python experiments/stage1_table.py [--root results/stage1] [--sets Q1 Q2 Q3]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from multipih.experiment.options import json_nan

ROOT = Path(__file__).resolve().parent.parent

HEADER = (
    '| set | reached (truth-checked) | false "reached" | declaration = truth '
    "| time to the state mean / min [s] | of which search [s] (share) "
    "| a drop in the search (of them reached) | peak \\|f\\| [N] | failures |\n"
    "|---|---|---|---|---|---|---|---|---|"
)


def row(name: str, s: dict) -> str:
    fails = {k: v for k, v in s["reasons"].items() if k != "ok"}
    return (
        f"| {name} | {s['n_success']}/{s['n_trials']} | {s['n_false_reached']} | "
        f"{100 * s['declaration_agreement_rate']:.0f} % | "
        f"{s['time_mean_s']:.1f} / {s['time_min_s']:.1f} | "
        f"{s['search_time_mean_s']:.1f} ({100 * s['search_share']:.0f} %) | "
        f"{s['n_landed_on_face']} ({s['n_landed_on_face_success']}) | "
        f"{s['peak_force_n']:.1f} | "
        f"{'; '.join(f'{k} ×{v}' for k, v in sorted(fails.items())) or '—'} |"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--root", default=str(ROOT / "results" / "stage1"), help="the runs' folder")
    ap.add_argument("--sets", nargs="+", default=["Q1", "Q2", "Q3"], help="default Q1 Q2 Q3")
    args = ap.parse_args()
    root = Path(args.root)
    lines = [HEADER]
    for name in args.sets:
        f = root / name / "summary.json"
        if f.is_file():
            lines.append(row(name, json_nan(json.loads(f.read_text(encoding="utf-8")))))
    text = "\n".join(lines) + "\n"
    (root / "table.md").write_text(text, encoding="utf-8")
    print(text)


if __name__ == "__main__":
    main()
