"""The README's result tables are the committed summary files' tables, row for row."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")

#: generated table -> which of its lines are data rows
TABLES = {
    "results/pipeline/pipeline.md": lambda ln: ln.startswith("| Q"),
    "results/stage1/table.md": lambda ln: ln.startswith("| Q"),
    "results/seed004/table.md": lambda ln: ln.startswith("| multipih"),
    "results/validate-sim/summary.md": lambda ln: ln.startswith("| Q"),
    # the README's short form of the estimation table (its last table)
    "results/estimation/table.md": lambda ln: ln.startswith("| Q") and ln.count("|") == 8,
}


@pytest.mark.parametrize("table", sorted(TABLES))
def test_every_row_of_the_summary_table_is_in_the_readme(table: str) -> None:
    path = ROOT / table
    if not path.is_file():
        pytest.skip(f"{table} not committed")
    rows = [ln for ln in path.read_text(encoding="utf-8").splitlines() if TABLES[table](ln)]
    assert rows, f"{table} has no data rows"
    missing = [r for r in rows if r not in README]
    assert not missing, f"README is out of date with {table}: {missing}"


def _table3_readme_rows(csv_path: Path) -> list[str]:
    """The README's compact Table III (ours / paper per cell) rebuilt from ``table3.csv``."""
    import csv

    with csv_path.open(encoding="utf-8") as f:
        cells = {(r["set"], r["method"]): r for r in csv.DictReader(f)}
    sets = sorted({s for s, _ in cells})
    methods = sorted({m for _, m in cells})
    best = methods[-1]  # the proposed switch (E) is printed bold

    def bold(text: str, method: str) -> str:
        return f"**{text}**" if method == best else text

    rows = []
    for s in sets:
        parts = []
        for m in methods:
            c = cells[s, m]
            ours = bold(f"{c['successes']}/{c['trials']}", m)
            parts.append(f"{ours} / {c['paper_successes']}")
        rows.append(f"| SR {s} | " + " | ".join(parts) + " |")
    for key, label in (("atc_s", "ATC"), ("sdtc_s", "SDTC")):
        ours = [
            bold(" / ".join(f"{float(cells[s, m][key]):.1f}" for s in sets), m) for m in methods
        ]
        paper = [
            " / ".join(f"{float(cells[s, m]['paper_' + key]):.2f}" for s in sets) for m in methods
        ]
        rows.append(f"| {label} {' / '.join(sets)} [s] | " + " | ".join(ours) + " |")
        rows.append(f"| paper {label} [s] | " + " | ".join(paper) + " |")
    return rows


def test_the_readme_table3_is_the_committed_csv() -> None:
    path = ROOT / "results/table3/table3.csv"
    if not path.is_file():
        pytest.skip("results/table3/table3.csv not committed")
    missing = [r for r in _table3_readme_rows(path) if r not in README]
    assert not missing, f"README is out of date with results/table3/table3.csv: {missing}"
