"""``experiments/reproduce.py``: every step's command is listed and parses with the real parsers;
a step folder must be fresh; REPRODUCED.md says what made it. Nothing here runs a step."""

from __future__ import annotations

import importlib.util
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from multipih.cli import build_parser

ROOT = Path(__file__).resolve().parent.parent


def _load(script: str) -> ModuleType:
    path = ROOT / "experiments" / script
    name = f"_experiments_{path.stem}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


reproduce = _load("reproduce.py")


@pytest.fixture
def no_runs(monkeypatch: pytest.MonkeyPatch) -> list[Any]:
    """Record, never run, the commands."""
    calls: list[Any] = []

    def fake(cmd: Any) -> int:
        calls.append(cmd)
        cmd.folder.mkdir(parents=True, exist_ok=True)
        (cmd.folder / "made.txt").write_text("x")
        return 0

    monkeypatch.setattr(reproduce, "run_command", fake)
    return calls


def _listed(text: str) -> dict[str, list[list[str]]]:
    """The dry run's steps and their commands (``$ ...`` lines under ``<step>  ->  <folder>``)."""
    steps: dict[str, list[list[str]]] = {}
    current = None
    for line in text.splitlines():
        if "  ->  " in line and not line.startswith(" "):
            current = line.split("  ->  ")[0]
            steps[current] = []
        elif line.startswith("  $ ") and current is not None:
            steps[current].append(shlex.split(line[4:]))
    return steps


def _parse(argv: list[str]) -> Any:
    """Parse one listed command with the parser that will read it."""
    if argv[0] == "multipih":
        return build_parser().parse_args(argv[1:])
    assert argv[0] == "python" and argv[1].startswith("experiments/"), argv
    assert (ROOT / argv[1]).is_file(), argv[1]
    return _load(Path(argv[1]).name).build_parser().parse_args(argv[2:])


@pytest.mark.parametrize("quick", [False, True])
def test_dry_run_lists_every_step_and_each_command_parses(
    quick: bool, tmp_path: Path, capsys: pytest.CaptureFixture[str], no_runs: list[Any]
) -> None:
    out = tmp_path / "res"
    argv = ["--dry-run", "--out", str(out)] + (["--quick"] if quick else [])
    assert reproduce.main(argv) == 0
    steps = _listed(capsys.readouterr().out)
    assert list(steps) == list(reproduce.STEPS)
    assert all(steps.values()) and not no_runs and not out.exists()  # nothing ran or was made
    parsed = {name: [_parse(c) for c in cmds] for name, cmds in steps.items()}
    for name, cmds in parsed.items():
        for a in cmds:  # every output goes under --out, into the step's folder
            assert (ROOT / a.out).resolve().is_relative_to((out / name).resolve()), (name, a.out)
    est = parsed["estimation"]
    assert len(est) == (4 if quick else 8)  # quick: the four Q1 runs
    assert all(a.trials == (1 if quick else 180) and a.drive == "ur5e" for a in est)
    folders = {Path(a.out).name for a in est}
    if not quick:
        assert folders == {n for n, _, _ in reproduce.ESTIMATION_RUNS}
        static = next(a for a in est if Path(a.out).name == "Q1_static_hold")
        assert static.rock_rate == 0.0 and static.sets == ["Q1"]
        assert next(a for a in est if Path(a.out).name == "Q1_mu025").friction == 0.25
        assert next(a for a in est if Path(a.out).name == "Q2_noise_off").noise == "off"
    (s1,) = parsed["stage1"]
    (pipe,) = parsed["pipeline"]
    (t3,) = parsed["table3"]
    (s004,) = parsed["seed004"]
    (skills,) = parsed["skills"]
    sets = ["Q1"] if quick else ["Q1", "Q2", "Q3"]
    assert s1.sets == pipe.sets == t3.sets == s004.sets == skills.sets == sets
    assert s1.trials == (1 if quick else 50) and s1.scenario is None and s1.search == "directed"
    assert pipe.trials == (1 if quick else 40) and pipe.no_episodes
    assert t3.trials == (1 if quick else 40)
    assert t3.methods == (["E"] if quick else ["A", "B", "C", "D", "E"])
    assert s004.trials == (1 if quick else 40) and s004.trials_Q1 == (None if quick else 100)
    assert (ROOT / skills.estimation).resolve() == (out / "estimation").resolve()
    (vs,) = parsed["validate-sim"]
    assert vs.drives == (["wrist"] if quick else ["ur5e", "wrist"])
    (mon,) = parsed["monitoring"]
    (seg,) = parsed["segmentation"]
    assert mon.sets == seg.sets == sets
    assert mon.episodes == (3 if quick else 20) and not mon.evaluate_only
    assert seg.demos is None  # the committed demonstrations


def test_the_default_commands_are_the_documented_ones(
    capsys: pytest.CaptureFixture[str], no_runs: list[Any]
) -> None:
    assert reproduce.main(["--dry-run"]) == 0
    text = capsys.readouterr().out
    for cmd in (
        "multipih experiment stage1 --sets Q1 Q2 Q3 --trials 50 --out results/stage1 --processes 2",
        "multipih experiment pipeline --sets Q1 Q2 Q3 --trials 40 --out results/pipeline "
        "--processes 2 --no-episodes",
        "python experiments/seed004.py --sets Q1 Q2 Q3 --trials 40 --trials-Q1 100 "
        "--out results/seed004",
        "multipih experiment table3 --sets Q1 Q2 Q3 --methods A B C D E --trials 40 "
        "--out results/table3 --drive ur5e --processes 2",
        "multipih experiment estimation --sets Q1 --trials 180 --out results/estimation/Q1 "
        "--drive ur5e --processes 1",
        "python experiments/validate_all.py --out results/validate-sim",
        "multipih experiment monitoring --sets Q1 Q2 Q3 --episodes 20 --out results/monitoring "
        "--processes 2",
        "multipih experiment segmentation --sets Q1 Q2 Q3 --out results/segmentation",
    ):
        assert f"  $ {cmd}\n" in text, cmd
    assert not no_runs


def test_only_keeps_the_usual_order_and_skills_read_the_committed_calibration_alone(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_runs: list[Any]
) -> None:
    assert reproduce.main(["--dry-run", "--out", str(tmp_path), "--only", "stage1", "skills"]) == 0
    steps = _listed(capsys.readouterr().out)
    assert list(steps) == ["skills", "stage1"]
    (skills,) = [_parse(c) for c in steps["skills"]]
    assert (ROOT / skills.estimation).resolve() == ROOT / "results" / "estimation"


def test_a_step_folder_that_is_not_fresh_is_refused_before_anything_runs(
    tmp_path: Path, no_runs: list[Any]
) -> None:
    (tmp_path / "stage1").mkdir()
    (tmp_path / "stage1" / "README.md").write_text("notes")  # kept: not a result
    (tmp_path / "pipeline").mkdir()
    (tmp_path / "pipeline" / "results.jsonl").write_text("{}\n")
    with pytest.raises(SystemExit, match=r"--out: expected fresh step folders.*pipeline"):
        reproduce.main(["--out", str(tmp_path), "--only", "stage1", "pipeline"])
    assert not no_runs
    assert (
        reproduce.main(["--out", str(tmp_path), "--only", "stage1", "pipeline", "--replace"]) == 0
    )
    assert len(no_runs) == 2
    assert (tmp_path / "stage1" / "README.md").read_text() == "notes"
    (aside,) = tmp_path.glob(".replaced-*")
    assert (aside / "pipeline" / "results.jsonl").is_file()


def test_reproduced_md_names_command_revision_versions_machine_and_wall_time(
    tmp_path: Path, no_runs: list[Any]
) -> None:
    assert reproduce.main(["--out", str(tmp_path), "--only", "estimation", "pipeline"]) == 0
    text = (tmp_path / "pipeline" / "REPRODUCED.md").read_text()
    head, _ = reproduce.revision()
    assert f"`{head}`" in text and len(head) == 40
    assert "multipih experiment pipeline --sets Q1 Q2 Q3 --trials 40" in text
    for pkg in ("mujoco", "numpy", "scipy", "pin", "ruckig", "scikit-learn"):
        assert f"{pkg} " in text
    assert "CPUs" in text and "wall time" in text
    assert "python experiments/reproduce.py --out" in text
    est = (tmp_path / "estimation" / "REPRODUCED.md").read_text()
    assert est.count("multipih experiment estimation") == 8
    one = (tmp_path / "estimation" / "Q2_noise_off" / "REPRODUCED.md").read_text()
    assert one.count("multipih experiment estimation") == 1 and "--noise off" in one


@pytest.fixture
def clean_rev(monkeypatch: pytest.MonkeyPatch) -> list[tuple[str, int]]:
    """The revision reproduce sees (a clean tree at a fixed head, unless a test changes it)."""
    rev = [("a" * 40, 0)]
    monkeypatch.setattr(reproduce, "revision", lambda: rev[0])
    return rev


def test_resume_runs_only_what_did_not_finish_and_sums_the_wall_time(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, clean_rev: list[tuple[str, int]]
) -> None:
    calls: list[str] = []
    fail = {"Q2_noise_off"}

    def fake(cmd: Any) -> int:
        calls.append(cmd.folder.name)
        cmd.folder.mkdir(parents=True, exist_ok=True)
        (cmd.folder / "results.jsonl").write_text("{}\n")
        return 1 if cmd.folder.name in fail else 0

    monkeypatch.setattr(reproduce, "run_command", fake)
    argv = ["--out", str(tmp_path), "--only", "estimation", "stage1"]
    assert reproduce.main(argv) == 1  # one estimation run "stopped" (exit 1)
    assert len(calls) == 9
    state = json.loads((tmp_path / "estimation" / reproduce.STATE).read_text())
    (q2_off,) = [k for k in state["commands"] if "--noise off" in k and "Q2" in k]
    assert state["commands"][q2_off]["code"] == 1
    # without --resume the folders are not fresh: refused before anything runs
    calls.clear()
    with pytest.raises(SystemExit, match="expected fresh step folders"):
        reproduce.main(argv)
    assert not calls
    fail.clear()
    assert reproduce.main([*argv, "--resume"]) == 0
    assert calls == ["Q2_noise_off"]  # the eight others and stage 1 finished before
    text = (tmp_path / "estimation" / "REPRODUCED.md").read_text()
    assert "(in 2 calls: resumed)" in text and text.count("| 0 |") == 8
    assert "python experiments/reproduce.py --out" in text and "--resume" not in text


def test_resume_refuses_another_revision_other_arguments_a_dirty_tree_and_foreign_folders(
    tmp_path: Path, no_runs: list[Any], clean_rev: list[tuple[str, int]]
) -> None:
    argv = ["--out", str(tmp_path), "--only", "stage1"]
    assert reproduce.main(argv) == 0
    clean_rev[0] = ("b" * 40, 0)
    with pytest.raises(SystemExit, match=r"made at revision aaaaaaaaaaaa.*this is bbbbbbbbbbbb"):
        reproduce.main([*argv, "--resume"])
    clean_rev[0] = ("a" * 40, 0)
    with pytest.raises(SystemExit, match="resume with the same revision and arguments"):
        reproduce.main([*argv, "--quick", "--resume"])
    clean_rev[0] = ("a" * 40, 3)
    with pytest.raises(SystemExit, match=r"expected a clean working tree.*3 changed"):
        reproduce.main([*argv, "--resume"])
    clean_rev[0] = ("a" * 40, 0)
    (tmp_path / "pipeline").mkdir()
    (tmp_path / "pipeline" / "results.jsonl").write_text("{}\n")
    with pytest.raises(SystemExit, match=r"pipeline has contents but no reproduce-state.json"):
        reproduce.main(["--out", str(tmp_path), "--only", "pipeline", "--resume"])
    (tmp_path / "stage1" / reproduce.STATE).write_text("{not json")
    with pytest.raises(SystemExit, match="expected the state a reproduction wrote"):
        reproduce.main([*argv, "--resume"])
    with pytest.raises(SystemExit, match="expected one of them, got both"):
        reproduce.main([*argv, "--resume", "--replace"])


def test_commands_import_this_checkout() -> None:
    # a worktree's reproduction must run the worktree's code, not the editable install's
    env = reproduce.command_env({"PYTHONPATH": "/elsewhere", "OMP_NUM_THREADS": "2"})
    assert env["PYTHONPATH"].split(os.pathsep) == [str(reproduce.ROOT), "/elsewhere"]
    assert env["OMP_NUM_THREADS"] == "2" and env["MKL_NUM_THREADS"] == "1"
    assert reproduce.command_env({})["PYTHONPATH"] == str(reproduce.ROOT)
    code = (
        "import multipih, pathlib; print(pathlib.Path(multipih.__file__).resolve().parent.parent)"
    )
    res = subprocess.run(
        [sys.executable, "-c", code],
        cwd="/",
        env=reproduce.command_env(),
        capture_output=True,
        text=True,
        check=True,
    )
    assert Path(res.stdout.strip()) == reproduce.ROOT.resolve()
