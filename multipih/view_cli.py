"""view: replay episode files in the browser (viser), or export one as a self-contained HTML file.

``multipih view PATH [--port P] [--host H] [--export-html OUT.html]``: PATH is an episode file or
a folder of them (an experiment's output). The server listens on 127.0.0.1 only unless ``--host``
is given explicitly.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from multipih.viewer.server import DEFAULT_HOST, DEFAULT_PORT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        "Replay episodes in the browser: the scene moving through the episode, a timeline, an "
        "episode picker, the wrist wrench and contact forces, plots, the config and outcome. "
        "The server listens on 127.0.0.1 (this machine only) unless --host is given explicitly."
    )
    parser.add_argument("path", metavar="PATH", help="an episode file (.npz) or a folder of them")
    parser.add_argument(
        "--port",
        type=int,
        default=DEFAULT_PORT,
        help=f"TCP port (default {DEFAULT_PORT}; 0 = any free port)",
    )
    parser.add_argument(
        "--host",
        default=DEFAULT_HOST,
        help=(
            f"interface to listen on (default {DEFAULT_HOST}: this machine only). "
            "Pass e.g. 0.0.0.0 explicitly to let other machines connect: "
            "anyone who reaches the port sees the episodes"
        ),
    )
    parser.add_argument(
        "--export-html",
        metavar="OUT.html",
        default=None,
        help="write a self-contained HTML replay of the 3-D scene (opens offline) and exit; "
        "for a folder, the episode chosen by --episode",
    )
    parser.add_argument(
        "--episode",
        type=int,
        default=0,
        help="with --export-html and a folder: which episode (index in picker order, default 0)",
    )
    parser.add_argument(
        "--fps", type=float, default=25.0, help="with --export-html: frames per second (default 25)"
    )
    parser.add_argument(
        "--speed", type=float, default=1.0, help="with --export-html: replay speed (default 1)"
    )


def run(args: argparse.Namespace) -> int:
    from multipih.exceptions import MultipihError

    try:
        return _run(args)
    except MultipihError as exc:
        print(f"multipih view: error: {exc}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    from multipih.experiment.episode import Episode
    from multipih.viewer.app import EpisodeViewer, find_episodes
    from multipih.viewer.server import ViewerError

    if args.export_html is not None:
        from multipih.viewer.export import export_html

        entries, bad = find_episodes(args.path)
        for msg in bad:
            print(f"multipih view: skipped: {msg}", file=sys.stderr)
        if not 0 <= args.episode < len(entries):
            raise ViewerError(f"--episode: expected 0..{len(entries) - 1}, got {args.episode}")
        entry = entries[args.episode]
        out = export_html(
            Episode.load(entry.path), Path(args.export_html), fps=args.fps, speed=args.speed
        )
        print(f"wrote {out} ({out.stat().st_size / 1e6:.1f} MB): {entry.label}")
        return 0

    viewer = EpisodeViewer(args.path, host=args.host, port=args.port)
    for msg in viewer.unreadable:
        print(f"multipih view: skipped: {msg}", file=sys.stderr)
    n = len(viewer.entries)
    print(
        f"multipih view: {n} episode{'s' if n != 1 else ''} at {viewer.url}  (Ctrl-C to stop)",
        flush=True,
    )
    if args.host != DEFAULT_HOST:
        print(f"multipih view: listening on {args.host}: other machines can connect", flush=True)
    try:
        viewer.serve_forever()
    finally:
        viewer.close()
    return 0


__all__ = ["add_arguments", "run"]
