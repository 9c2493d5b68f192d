"""The ``multipih`` command line: thin over the library.

Subcommands: ``validate-sim``, ``generate-models``, ``experiment <name>`` (each experiment module
``multipih.experiment.<name>`` provides ``add_arguments(parser)`` and ``run(args) -> int``),
and the commands later issues add (``demo``, ``view``, ``teach``).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from multipih import __version__
from multipih.exceptions import MultipihError
from multipih.experiment.options import json_text

EXPERIMENTS = (
    "estimation",
    "stage1",
    "table3",
    "pipeline",
    "monitoring",
    "segmentation",
    "robustness",
    "generalise",
)
# modules multipih.<name>_cli with add_arguments / run, if present
COMMANDS = ("demo", "view", "teach", "commission", "rl")


def _validate_sim(args: argparse.Namespace) -> int:
    from multipih.experiment.validate import validate
    from multipih.geometry import load_set

    peg_set = load_set(args.set)
    report = validate(peg_set, drive=args.drive, n_segments=args.segments)
    print(report.table())
    print(json_text(report.figures, sort_keys=True))
    return 0 if report.passed else 1


def _generate_models(args: argparse.Namespace) -> int:
    from multipih._validate import writable_dir
    from multipih.model.generate import generate_models

    written = generate_models(writable_dir("--out", args.out))
    for p in written:
        print(p)
    return 0


def _first_line(doc: str | None, name: str) -> str:
    """A module docstring's first line as a one-line help: without reST ``literal`` marks and
    without a leading ``multipih ... :`` or ``<name>:``."""
    lines = (doc or "").strip().splitlines()
    line = lines[0].replace("``", "").strip() if lines else ""
    head, sep, rest = line.partition(": ")
    if sep and (head == name or head.startswith("multipih ")):
        line = rest
    return line or name


def _description(doc: str | None, name: str) -> str:
    """A module docstring's first paragraph as a subcommand's description."""
    para = (doc or "").strip().split("\n\n", 1)[0]
    text = " ".join(para.replace("``", "").split())
    head, sep, rest = text.partition(": ")
    if sep and (head == name or head.startswith("multipih ")):
        text = rest
    return (text[:1].upper() + text[1:]) if text else name


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="multipih",
        description="Robotic multiple peg-in-hole insertion guided by force/torque (MuJoCo).",
    )
    ap.add_argument("--version", action="version", version=f"multipih {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)

    v = sub.add_parser(
        "validate-sim",
        help="physics self-check of a peg-hole set (exits non-zero when a check fails)",
        description="Runs the physics checks and prints a table and a final JSON line.",
    )
    v.add_argument("--set", default="Q1", help="Q1, Q2, Q3 or a path to a spec .toml (default Q1)")
    v.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    v.add_argument("--segments", type=int, default=24, help="boxes per hole ring (default 24)")
    v.set_defaults(func=_validate_sim)

    g = sub.add_parser(
        "generate-models",
        help="write the MJCF and set files under models/",
        description="Writes the MJCF scenes and the peg-hole set files of Q1-Q3 into --out and "
        "prints their paths.",
    )
    g.add_argument("--out", default="models", help="output folder (default models/)")
    g.set_defaults(func=_generate_models)

    exp = sub.add_parser(
        "experiment",
        help="run an experiment protocol",
        description="Runs one experiment protocol, its trials in parallel and resumable in its "
        "--out; at the end it prints its tables and the files it wrote.",
    )
    exp_sub = exp.add_subparsers(dest="experiment", required=True)
    for name in EXPERIMENTS:
        try:
            mod = importlib.import_module(f"multipih.experiment.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"multipih.experiment.{name}":
                continue
            raise
        first = _first_line(mod.__doc__, name)
        p = exp_sub.add_parser(name, help=first, description=_description(mod.__doc__, name))
        mod.add_arguments(p)
        p.set_defaults(func=mod.run)

    for name in COMMANDS:
        try:
            mod = importlib.import_module(f"multipih.{name}_cli")
        except ModuleNotFoundError as exc:
            if exc.name == f"multipih.{name}_cli":
                continue
            raise
        first = _first_line(mod.__doc__, name)
        p = sub.add_parser(name, help=first, description=_description(mod.__doc__, name))
        mod.add_arguments(p)
        p.set_defaults(func=mod.run)
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    from multipih.experiment.runner import one_thread_per_worker

    parser = build_parser()
    args = parser.parse_args(argv)
    # one BLAS/OpenMP thread: the CLI's processes share the cores (a GMM fit under load with a
    # thread per core was 10× slower); the pool and cluster workers do the same
    one_thread_per_worker()
    try:
        return int(args.func(args))
    except MultipihError as exc:
        print(f"multipih: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("multipih: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
