"""``experiments/paired.py``: two result folders of the same trials, matched by id."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path
from types import ModuleType

import pytest

from multipih.experiment.runner import RESULTS, encode_record

ROOT = Path(__file__).resolve().parent.parent


def _paired() -> ModuleType:
    name = "_experiments_paired"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, ROOT / "experiments" / "paired.py")
        assert spec is not None and spec.loader is not None
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


def _write(folder: Path, rows: list[dict]) -> Path:
    folder.mkdir()
    (folder / RESULTS).write_text("".join(encode_record(r) + "\n" for r in rows))
    return folder


def _row(i: int, method: str, outcome: str, t: float, **kw) -> dict:
    return {
        "id": f"Q2-{method}-{i:03d}",
        "set": "Q2",
        "method": method,
        "outcome": outcome,
        "success": outcome == "success",
        "t_s": t,
        **kw,
    }


def test_changes_are_counted_per_group_and_listed(tmp_path, capsys):
    paired = _paired()
    a = _write(
        tmp_path / "a",
        [
            _row(0, "C", "success", 20.0),
            _row(1, "C", "timeout", 30.0),
            _row(2, "C", "success", 18.0),
            _row(3, "C", "force_limit", math.nan),
            _row(0, "B", "success", 19.0),
        ],
    )
    b = _write(
        tmp_path / "b",
        [
            _row(0, "C", "success", 20.0, jam_backoffs=0),
            _row(1, "C", "success", 26.5, jam_backoffs=1),
            _row(2, "C", "success", 18.5, jam_backoffs=1),
            _row(3, "C", "force_limit", math.nan, jam_backoffs=0),
            _row(1, "B", "success", 19.0),
        ],
    )
    key = paired.time_key([_row(0, "C", "x", 1.0)], None)
    table, changed = paired.compare(paired.load_results(a), paired.load_results(b), key)
    by = {r["group"]: r for r in table}
    c = by["Q2-C"]
    assert (c["both"], c["success_a"], c["success_b"], c["identical"]) == (4, 2, 3, 2)
    assert c["flips"] == {"timeout → success": 1}
    assert c["delta_median_s"] == pytest.approx(0.25) and c["delta_max_s"] == pytest.approx(0.5)
    assert by["Q2-B"]["both"] == 0 and (by["Q2-B"]["only_a"], by["Q2-B"]["only_b"]) == (1, 1)
    assert sorted(r["id"] for r in changed) == ["Q2-C-001", "Q2-C-002"]
    out = tmp_path / "out"
    assert paired.main(["--a", str(a), "--b", str(b), "--label-b", "jam", "--out", str(out)]) == 0
    md = (out / "paired.md").read_text()
    assert "| Q2-C | 4 | 2/4 | 3/4 | 2 | timeout → success: 1 |" in md
    assert "No trial in both folders: Q2-B." in md
    assert "Q2-C-001" in (out / "paired_changed.csv").read_text()
    assert "| Q2-C |" in capsys.readouterr().out


def test_an_empty_folder_and_an_unknown_time_key_are_clear_errors(tmp_path, capsys):
    paired = _paired()
    a = _write(tmp_path / "a", [_row(0, "C", "success", 20.0)])
    (tmp_path / "empty").mkdir()
    assert paired.main(["--a", str(a), "--b", str(tmp_path / "empty")]) == 2
    assert "--b: no finished trials" in capsys.readouterr().err
    assert paired.main(["--a", str(a), "--b", str(a), "--time-key", "cycle_s"]) == 2
    assert "--time-key: not every trial has 'cycle_s'" in capsys.readouterr().err
