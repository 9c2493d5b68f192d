"""teach: demonstrate stage 3 in the browser: ``multipih teach --set Q1 [--out DIR]``.

The simulated cell runs live from the state after stage 2; you turn the peg plate about Y_p̄
(drag the gizmo's ring, the Turn buttons or the ←/→ keys) while the stage-3 controller presses
and complies, watch the wrench, and Save: ``DIR/<set>_teach.npz`` in the demonstrations format
(``demos/README.md``), appended to if it is there. The server listens on 127.0.0.1 only unless
``--host`` is given explicitly.
"""

from __future__ import annotations

import argparse
import sys

from multipih.viewer.server import DEFAULT_HOST, DEFAULT_PORT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from multipih.experiment.demonstrations import PATTERNS
    from multipih.viewer.teach import DRIVES

    parser.add_argument("--set", default="Q1", help="Q1, Q2, Q3 or a spec .toml (default Q1)")
    parser.add_argument(
        "--out",
        default="demos_teach",
        help="folder for <set>_teach.npz (default ./demos_teach)",
    )
    parser.add_argument(
        "--pattern",
        default="large_pos",
        choices=list(PATTERNS),
        help="the start tilt's pattern (default large_pos: +6° to +10°)",
    )
    parser.add_argument(
        "--theta0-deg", type=float, default=None, help="a given start tilt instead [°]"
    )
    parser.add_argument("--seed", type=int, default=0, help="the first start's seed (default 0)")
    parser.add_argument(
        "--drive",
        default="ur5e",
        choices=list(DRIVES),
        help="robot drive (default ur5e, as demos/; wrist runs faster)",
    )
    parser.add_argument(
        "--chamfer-mm",
        type=float,
        default=0.5,
        help="hole-entry chamfer replacing the set's (default 0.5, as demos/)",
    )
    parser.add_argument(
        "--max-rate-deg-s", type=float, default=3.0, help="fastest turn [°/s] (default 3)"
    )
    parser.add_argument(
        "--realtime",
        type=float,
        default=1.0,
        help="simulated seconds per wall second at most (default 1: real time)",
    )
    parser.add_argument(
        "--time-limit-s", type=float, default=60.0, help="per demonstration (default 60 s)"
    )
    parser.add_argument(
        "--port",
        type=int,
        default=DEFAULT_PORT,
        help=f"TCP port (default {DEFAULT_PORT}; 0 = any free port)",
    )
    parser.add_argument(
        "--host",
        default=DEFAULT_HOST,
        help=f"interface to listen on (default {DEFAULT_HOST}: this machine only)",
    )


def run(args: argparse.Namespace) -> int:
    from multipih.exceptions import MultipihError

    try:
        return _run(args)
    except MultipihError as exc:
        print(f"multipih teach: error: {exc}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    from multipih._validate import writable_dir
    from multipih.geometry import load_set
    from multipih.viewer.teach import TeachApp, TeachConfig, TeachSession

    cfg = TeachConfig(
        pattern=args.pattern,
        theta0_deg=args.theta0_deg,
        drive=args.drive,
        chamfer_mm=args.chamfer_mm,
        max_rate_deg_s=args.max_rate_deg_s,
        realtime=args.realtime,
        time_limit_s=args.time_limit_s,
    )
    peg_set = load_set(args.set)
    out = writable_dir("--out", args.out) / f"{peg_set.name}_teach.npz"
    session = TeachSession(peg_set, cfg, seed=args.seed)
    app = TeachApp(session, out, host=args.host, port=args.port)
    print(
        f"multipih teach: {peg_set.name} at {app.url}  — Start, turn the plate, Save "
        f"(writes {out}); Ctrl-C to stop",
        flush=True,
    )
    try:
        app.serve_forever()
    finally:
        app.close()
    if app.saved is None and session.kept:
        print(
            f"multipih teach: {len(session.kept)} demonstration(s) not saved (press Save)",
            file=sys.stderr,
        )
    return 0


__all__ = ["add_arguments", "run"]
