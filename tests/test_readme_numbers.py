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
