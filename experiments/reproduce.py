"""Regenerate every committed result at one revision, each step into a fresh folder.

    python experiments/reproduce.py [--out results] [--only STEP ...] [--quick] [--dry-run]
        [--replace]

Steps, in this order (``<out>/<step>/`` each):

  validate-sim  python experiments/validate_all.py: the physics checks, Q1-Q3, both drives
  estimation    the eight ``multipih experiment estimation`` runs of results/estimation/README.md
                (Q1-Q3 noise on and off, Q1 with mu = 0.25, Q1 static hold), one folder each
  skills        python experiments/make_skills.py: the packaged skills, with mu* from this
                run's estimation, into <out>/skills (compare with multipih/data/skills)
  table3        multipih experiment table3 (the command of results/table3/README.md)
  stage1        multipih experiment stage1 --sets Q1 Q2 Q3 --trials 50 (the default, honest
                protocol)
  pipeline      multipih experiment pipeline --sets Q1 Q2 Q3 --trials 40 --no-episodes
  seed004       python experiments/seed004.py --sets Q1 Q2 Q3 --trials 40 --trials-Q1 100
  monitoring    multipih experiment monitoring --sets Q1 Q2 Q3 --episodes 20: record honest
                episodes, fit and score the contact-state monitors
  segmentation  multipih experiment segmentation --sets Q1 Q2 Q3: seed 001's GMM-HMM on the
                committed demonstrations (demos/)

Not here: results/robustness (issue #17's table, run by hand) and results/archive.

A step's folder must be fresh (absent, empty, or only a README.md): ``--replace`` moves what is
there into ``<out>/.replaced-<time>/<step>/`` first. ``--resume`` continues a reproduction that
was stopped (a session's end, Ctrl-C): each step folder keeps ``reproduce-state.json`` (the
revision, the invocation, each command's exit status and wall time); a command that finished
with exit 0 is not run again, the others are re-run into their folders and resume trial by trial
(the runners refuse a folder made with other settings or other code). A resume at another
revision, with other arguments, or with uncommitted changes is refused.

Afterwards each step's folder (and each estimation run's) gets ``REPRODUCED.md``: the commands
with their exit status and wall time, ``git rev-parse HEAD`` (and whether the tree had
uncommitted changes), the package versions, the machine. The pipeline, seed 004 and the demo
use the packaged skills (multipih/data/skills), not the ones this script writes into
<out>/skills.

``--quick``: every step with the smallest counts (Q1 only, one drive, one trial, three
calibration trials, one method and one scenario), into a scratch folder (default
``$TMPDIR/multipih-reproduce-quick``, emptied step by step) — a smoke test of the commands, not
a result. ``--dry-run`` prints the commands and runs nothing. The full run takes hours on two
cores (Table III alone ~15-40 min, stage 1 and seed 004 longer).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STEPS = (
    "validate-sim",
    "estimation",
    "skills",
    "table3",
    "stage1",
    "pipeline",
    "seed004",
    "monitoring",
    "segmentation",
)
PACKAGES = ("multipih", "mujoco", "numpy", "scipy", "pin", "ruckig", "scikit-learn")
REPRODUCED = "REPRODUCED.md"
#: a step folder's record of this reproduction (revision, invocation, finished commands)
STATE = "reproduce-state.json"
#: files a fresh folder may already hold (hand-written notes, kept)
KEEP = ("README.md",)
QUICK_OUT = Path(tempfile.gettempdir()) / "multipih-reproduce-quick"


@dataclass(frozen=True)
class Command:
    """One command: ``multipih <args>`` or ``python <script> <args>`` (run from the repository
    root, with this interpreter); ``folder`` is where its outputs go."""

    kind: str  # "multipih" or "script"
    args: tuple[str, ...]
    folder: Path

    @property
    def shown(self) -> str:
        head = "multipih" if self.kind == "multipih" else "python"
        return shlex.join([head, *self.args])

    @property
    def argv(self) -> list[str]:
        if self.kind == "multipih":
            return [sys.executable, "-m", "multipih.cli", *self.args]
        return [sys.executable, str(ROOT / self.args[0]), *self.args[1:]]


@dataclass
class Step:
    name: str
    folder: Path
    commands: list[Command] = field(default_factory=list)


def _rel(p: Path) -> str:
    """A path as the commands spell it: relative to the repository root when inside it."""
    p = p.resolve()
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def _multipih(folder: Path, *args: str) -> Command:
    return Command("multipih", tuple(args), folder)


def _script(folder: Path, script: str, *args: str) -> Command:
    return Command("script", (f"experiments/{script}", *args), folder)


#: the runs behind results/estimation (README.md there; their summary.json agree): folder,
#: set, extra flags
ESTIMATION_RUNS = (
    ("Q1", "Q1", ()),
    ("Q1_noise_off", "Q1", ("--noise", "off")),
    ("Q2", "Q2", ()),
    ("Q2_noise_off", "Q2", ("--noise", "off")),
    ("Q3", "Q3", ()),
    ("Q3_noise_off", "Q3", ("--noise", "off")),
    ("Q1_mu025", "Q1", ("--friction", "0.25")),
    ("Q1_static_hold", "Q1", ("--rock-rate", "0")),
)


def build_steps(out: Path, *, quick: bool = False, only: tuple[str, ...] = STEPS) -> list[Step]:
    """The steps (in :data:`STEPS` order) and their commands, writing under ``out``."""
    out = Path(out)
    sets = ["Q1"] if quick else ["Q1", "Q2", "Q3"]
    procs = "1" if quick else "2"
    steps: list[Step] = []

    def step(name: str) -> Step | None:
        if name not in only:
            return None
        s = Step(name, out / name)
        steps.append(s)
        return s

    if s := step("validate-sim"):
        small = ["--sets", *sets, "--drives", "wrist"] if quick else []
        s.commands.append(_script(s.folder, "validate_all.py", "--out", _rel(s.folder), *small))
    est_root = out / "estimation"
    if s := step("estimation"):
        counts = ("--trials", "1", "--calibration", "3") if quick else ("--trials", "180")
        for folder, set_name, extra in ESTIMATION_RUNS:
            if set_name not in sets:
                continue
            f = est_root / folder
            s.commands.append(
                _multipih(
                    f,
                    "experiment",
                    "estimation",
                    "--sets",
                    set_name,
                    *counts,
                    "--out",
                    _rel(f),
                    "--drive",
                    "ur5e",
                    "--processes",
                    "1",
                    *extra,
                )
            )
    if s := step("skills"):
        # mu* from this reproduction's calibration runs when there are (or will be) any
        mine = "estimation" in only or all((est_root / n / "summary.json").is_file() for n in sets)
        cal = est_root if mine else ROOT / "results" / "estimation"
        s.commands.append(
            _script(
                s.folder,
                "make_skills.py",
                "--sets",
                *sets,
                "--out",
                _rel(s.folder),
                "--estimation",
                _rel(cal),
            )
        )
    if s := step("table3"):
        methods = ["E"] if quick else ["A", "B", "C", "D", "E"]
        s.commands.append(
            _multipih(
                s.folder,
                "experiment",
                "table3",
                "--sets",
                *sets,
                "--methods",
                *methods,
                "--trials",
                "1" if quick else "40",
                "--out",
                _rel(s.folder),
                "--drive",
                "ur5e",
                "--processes",
                procs,
            )
        )
    if s := step("stage1"):
        s.commands.append(
            _multipih(
                s.folder,
                "experiment",
                "stage1",
                "--sets",
                *sets,
                "--trials",
                "1" if quick else "50",
                "--out",
                _rel(s.folder),
                "--processes",
                procs,
            )
        )
    if s := step("pipeline"):
        s.commands.append(
            _multipih(
                s.folder,
                "experiment",
                "pipeline",
                "--sets",
                *sets,
                "--trials",
                "1" if quick else "40",
                "--out",
                _rel(s.folder),
                "--processes",
                procs,
                "--no-episodes",
            )
        )
    if s := step("seed004"):
        sizes: tuple[str, ...] = (
            ("--trials", "1", "--scenarios", "none", "--processes", "1")
            if quick
            else ("--trials", "40", "--trials-Q1", "100")  # its default: 2 processes
        )
        s.commands.append(
            _script(s.folder, "seed004.py", "--sets", *sets, *sizes, "--out", _rel(s.folder))
        )
    if s := step("monitoring"):
        s.commands.append(
            _multipih(
                s.folder,
                "experiment",
                "monitoring",
                "--sets",
                *sets,
                "--episodes",
                "3" if quick else "20",  # the held-out split needs >= 2 episodes
                "--out",
                _rel(s.folder),
                "--processes",
                procs,
            )
        )
    if s := step("segmentation"):
        s.commands.append(
            _multipih(
                s.folder, "experiment", "segmentation", "--sets", *sets, "--out", _rel(s.folder)
            )
        )
    return steps


# -- provenance ---------------------------------------------------------------------------------


def _git(*args: str) -> str:
    try:
        res = subprocess.run(
            ["git", *args], cwd=ROOT, capture_output=True, text=True, check=False, timeout=30
        )
    except (OSError, subprocess.SubprocessError):
        return ""
    return res.stdout.strip() if res.returncode == 0 else ""


def revision() -> tuple[str, int]:
    """``git rev-parse HEAD`` and how many files differ from it (tracked, modified)."""
    head = _git("rev-parse", "HEAD") or "unknown (not a git checkout)"
    changed = [
        ln for ln in _git("status", "--porcelain", "--untracked-files=no").splitlines() if ln
    ]
    return head, len(changed)


def versions() -> dict[str, str]:
    out = {}
    for p in PACKAGES:
        try:
            out[p] = version(p)
        except PackageNotFoundError:
            out[p] = "not installed"
    return out


def machine() -> str:
    return (
        f"{platform.platform()} ({platform.machine()}, {platform.processor() or 'cpu ?'}), "
        f"{os.cpu_count()} CPUs, Python {platform.python_version()}"
    )


def _utc(t: float) -> str:
    return datetime.datetime.fromtimestamp(t, datetime.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


@dataclass
class Done:
    command: Command
    code: int
    start: float
    wall_s: float
    #: how many calls it took (> 1: resumed after a stop; ``wall_s`` sums the finished calls)
    attempts: int = 1


# -- resuming -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class StepState:
    """What ``<step>/reproduce-state.json`` records: the reproduction it belongs to and, per
    command of the step (by its shown form), its exit status (-1: started, not finished: stopped
    by a session's end), first start, the summed wall time of its finished calls and the number
    of calls."""

    revision: str
    invocation: str
    commands: dict[str, dict[str, float]]

    def to_json(self) -> str:
        return json.dumps(
            {"revision": self.revision, "invocation": self.invocation, "commands": self.commands},
            indent=1,
            sort_keys=True,
        )


def read_state(folder: Path) -> StepState | None:
    """The step's state file, or None when there is none; a damaged one is an error."""
    path = folder / STATE
    if not path.is_file():
        return None
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
        return StepState(str(raw["revision"]), str(raw["invocation"]), dict(raw["commands"]))
    except (ValueError, KeyError, TypeError, UnicodeDecodeError) as exc:
        raise SystemExit(
            f"reproduce: error: {_rel(path)}: expected the state a reproduction wrote "
            f"(revision, invocation, commands), got an unreadable file ({exc})"
        ) from None


def write_state(folder: Path, state: StepState) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    tmp = folder / (STATE + ".tmp")
    tmp.write_text(state.to_json() + "\n", encoding="utf-8")
    tmp.replace(folder / STATE)


def check_resumable(steps: list[Step], rev: tuple[str, int], invocation: str) -> None:
    """``--resume``: every step folder with contents must hold this reproduction's state (same
    revision, same invocation), and the tree must be clean (SystemExit 2 otherwise)."""
    head, n_changed = rev
    if n_changed:
        raise SystemExit(
            f"reproduce: error: --resume: expected a clean working tree at {head}, got "
            f"{n_changed} changed tracked file(s); a reproduction runs one revision"
        )
    for s in steps:
        if not _not_fresh(s.folder):
            continue
        st = read_state(s.folder)
        if st is None:
            raise SystemExit(
                f"reproduce: error: --resume: {_rel(s.folder)} has contents but no {STATE}: "
                "it was not made by a reproduction; use --replace or another --out"
            )
        if st.revision != head or st.invocation != invocation:
            raise SystemExit(
                f"reproduce: error: --resume: {_rel(s.folder)} was made at revision "
                f"{st.revision[:12]} by `{st.invocation}`, this is {head[:12]} by "
                f"`{invocation}`; resume with the same revision and arguments"
            )


def write_reproduced(
    folder: Path,
    step: str,
    done: list[Done],
    invocation: str,
    rev: tuple[str, int],
) -> Path:
    """``folder/REPRODUCED.md``: the commands, exit codes and wall times, the revision, the
    package versions and the machine."""
    head, n_changed = rev
    tree = (
        "clean (no tracked file changed)"
        if n_changed == 0
        else f"with uncommitted changes to {n_changed} tracked file(s)"
    )
    wall = sum(d.wall_s for d in done)
    lines = [
        f"# Reproduced: {step}",
        "",
        f"By `{invocation}`, step `{step}`.",
        "",
        "| | |",
        "|---|---|",
        f"| revision | `{head}`, working tree {tree} |",
        f"| started | {_utc(done[0].start) if done else '-'} |",
        f"| wall time | {wall:.0f} s ({wall / 60:.1f} min) |",
        f"| machine | {machine()} |",
        "| packages | " + ", ".join(f"{k} {v}" for k, v in versions().items()) + " |",
        "",
        "| command | exit | wall [s] |",
        "|---|---|---|",
    ]
    for d in done:
        again = f" (in {d.attempts} calls: resumed)" if d.attempts > 1 else ""
        lines.append(f"| `{d.command.shown}` | {d.code} | {d.wall_s:.0f}{again} |")
    lines.append("")
    if any(d.attempts > 1 for d in done):
        lines += [
            "A resumed command's wall time sums its calls that finished (a call stopped by a "
            "session's end is not counted; its trials were kept and not run again).",
            "",
        ]
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / REPRODUCED
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


# -- running ------------------------------------------------------------------------------------


def command_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """The commands' environment: this checkout first on ``PYTHONPATH`` — a script's own folder
    comes first on its path, and ``import multipih`` would otherwise find whatever checkout the
    editable install points at (a reproduction in a worktree of another revision would silently
    run the main checkout's code) — and one BLAS thread per process."""
    env = dict(os.environ if base is None else base)
    rest = env.get("PYTHONPATH", "")
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + rest if rest else "")
    env["PYTHONUNBUFFERED"] = "1"
    for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(k, "1")
    return env


def run_command(cmd: Command) -> int:
    """Run one command from the repository root; its stdout is shown and kept in
    ``<folder>/reproduce.log``, its stderr (progress) goes straight to the terminal."""
    cmd.folder.mkdir(parents=True, exist_ok=True)
    env = command_env()
    with (cmd.folder / "reproduce.log").open("a", encoding="utf-8") as log:
        log.write(f"$ {cmd.shown}\n")
        proc = subprocess.Popen(cmd.argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, text=True)
        assert proc.stdout is not None
        for line in proc.stdout:
            sys.stdout.write(line)
            log.write(line)
        return proc.wait()


def _not_fresh(folder: Path) -> list[Path]:
    if not folder.is_dir():
        return [folder] if folder.exists() else []
    return sorted(p for p in folder.iterdir() if p.name not in KEEP)


def make_fresh(steps: list[Step], out: Path, *, replace: bool, scratch: bool) -> None:
    """Refuse (SystemExit 2) a step folder with contents, unless ``replace`` (moved aside) or
    ``scratch`` (the quick run's own folder: deleted)."""
    stale = {s.name: _not_fresh(s.folder) for s in steps}
    stale = {k: v for k, v in stale.items() if v}
    if not stale:
        return
    if not (replace or scratch):
        names = ", ".join(f"{_rel(out / k)} ({len(v)} entries)" for k, v in stale.items())
        raise SystemExit(
            f"reproduce: error: --out: expected fresh step folders, got {names}; pass --replace "
            "to move their contents aside (git keeps the committed ones) or choose another --out"
        )
    aside = out / f".replaced-{time.strftime('%Y%m%dT%H%M%S')}"
    for name, entries in stale.items():
        for p in entries:
            if scratch and not replace:
                if p.is_dir() and not p.is_symlink():
                    shutil.rmtree(p)
                else:
                    p.unlink()
                continue
            dest = aside / name / p.name
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(str(p), str(dest))
        print(f"reproduce: {_rel(out / name)} made fresh", flush=True)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=None,
        help="root of the step folders (default results/; with --quick, a scratch folder)",
    )
    ap.add_argument(
        "--only",
        nargs="+",
        choices=STEPS,
        default=list(STEPS),
        metavar="STEP",
        help=f"run only these steps, in the usual order (default all: {' '.join(STEPS)})",
    )
    ap.add_argument(
        "--quick", action="store_true", help="smallest counts into a scratch folder (smoke test)"
    )
    ap.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    ap.add_argument(
        "--replace",
        action="store_true",
        help="move the contents of step folders that are not fresh into <out>/.replaced-<time>/",
    )
    ap.add_argument(
        "--resume",
        action="store_true",
        help="continue a stopped reproduction (same revision and arguments): finished commands "
        "are kept, the others continue trial by trial",
    )
    return ap


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser().parse_args(argv)
    if args.resume and args.replace:
        raise SystemExit("reproduce: error: --resume and --replace: expected one of them, got both")
    scratch = args.quick and args.out is None
    out = (QUICK_OUT if scratch else ROOT / "results") if args.out is None else args.out
    out = Path(out).resolve()
    steps = build_steps(out, quick=args.quick, only=tuple(args.only))
    # the invocation without --resume: a resumed run is the same reproduction
    invocation = shlex.join(
        ["python", "experiments/reproduce.py", *(a for a in argv if a != "--resume")]
    )
    rev = revision()
    print(f"reproduce: {len(steps)} step(s) into {_rel(out)} at revision {rev[0]}")
    if rev[1]:
        print(f"reproduce: note: {rev[1]} tracked file(s) differ from that revision")
    for s in steps:
        stale = _not_fresh(s.folder)
        note = (
            f"  (not fresh: {len(stale)} entries; needs --replace or --resume)"
            if stale and not scratch
            else ""
        )
        print(f"{s.name}  ->  {_rel(s.folder)}{note}")
        for c in s.commands:
            print(f"  $ {c.shown}")
    if args.dry_run:
        return 0
    if args.resume:
        check_resumable(steps, rev, invocation)
    else:
        make_fresh(steps, out, replace=args.replace, scratch=scratch)
    failed: list[str] = []
    for s in steps:
        done: list[Done] = []
        old = read_state(s.folder) if args.resume else None
        state = StepState(rev[0], invocation, dict(old.commands) if old else {})
        write_state(s.folder, state)
        for c in s.commands:
            prev = state.commands.get(c.shown)
            if prev is not None and int(prev["code"]) == 0:
                print(f"\nreproduce [{s.name}]: done before: $ {c.shown}", flush=True)
                done.append(Done(c, 0, prev["start"], prev["wall_s"], int(prev.get("attempts", 1))))
                continue
            print(f"\nreproduce [{s.name}]: $ {c.shown}", flush=True)
            t0 = time.time()
            before = prev["wall_s"] if prev else 0.0
            tries = int(prev.get("attempts", 1)) + 1 if prev else 1
            start = prev["start"] if prev else t0
            entry = {"code": -1, "start": start, "wall_s": before, "attempts": tries}
            state.commands[c.shown] = entry
            write_state(s.folder, state)
            code = run_command(c)
            wall = before + time.time() - t0
            done.append(Done(c, code, start, wall, tries))
            state.commands[c.shown] = {**entry, "code": code, "wall_s": wall}
            write_state(s.folder, state)
            if code != 0:
                failed.append(f"{s.name}: `{c.shown}` exited {code}")
                print(f"reproduce [{s.name}]: exited {code}", flush=True)
        write_reproduced(s.folder, s.name, done, invocation, rev)
        for d in done:  # a run with its own folder inside the step's (estimation) gets its own
            if d.command.folder != s.folder:
                write_reproduced(d.command.folder, s.name, [d], invocation, rev)
    print()
    for s in steps:
        print(f"reproduce: wrote {_rel(s.folder / REPRODUCED)}")
    if failed:
        print("reproduce: failed:\n  " + "\n  ".join(failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
