"""Viewer speed: server-side scene update per slider move on a 20 s+ episode (goal <= 50 ms).

    python benchmarks/bench_viewer.py                      # records a Q1 / UR5e press episode
    python benchmarks/bench_viewer.py --episode e.npz      # or uses yours
    python benchmarks/bench_viewer.py --browser --screenshot docs/figures/viewer.png
    python benchmarks/bench_viewer.py --compare ../main [--episode e.npz] [--rounds 20]

Prints the median and p95 of ``EpisodeViewer.show_frame`` over random slider moves (forward
kinematics, body poses, arrows, the readout; the messages are queued for the browser's socket),
sequential playback moves, and the cost of a skipped ``LiveViewer.push``. With ``--browser`` a
headless chromium (Debian's ``/usr/bin/chromium``) is connected while measuring. Numbers are
printed, never asserted.

``--compare DIR`` measures the slider move of the package in ``DIR`` (another worktree, e.g.
main) against this tree's, interleaved: one worker process per tree, each with its viewer on the
same episode, and blocks of ``--block-moves`` random moves alternating between them (A B B A
...) for ``--rounds`` rounds, so both see the same machine load. It prints each tree's median
and p95 over all moves, the ratio of the medians and the median of the per-round ratios.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]


def record_press_episode(path: Path) -> Path:
    """The README's press: Q1, UR5e, 5 N down with lateral compliance, until all pegs are in."""
    from multipih.control import AdmittanceConfig, AdmittanceController
    from multipih.experiment.episode import EpisodeRecorder
    from multipih.geometry import load_set
    from multipih.sim import InitialDeviation, Sim

    sim = Sim(load_set("Q1"))
    obs = sim.reset(seed=0, deviation=InitialDeviation(start_h_m=(0, 0, 0.041)))
    cfg = AdmittanceConfig(
        stiffness=0.0,
        damping=(500, 500, 500, 5, 5, 5),
        wrench_des=(0, 0, 5, 0, 0, 0),
        max_vel=0.002,
    )
    press = AdmittanceController(cfg)
    rec = EpisodeRecorder(sim, seed=0, controller=cfg)
    k = 0
    while not sim.done:
        obs = sim.step(press.step(obs))
        rec.record(obs, None, stage="approach" if k < 2000 else "press", substate="admittance")
        k += 1
    return rec.finish(sim.outcome).save(path)


def stats_ms(xs: list[float]) -> str:
    a = np.asarray(xs) * 1e3
    return f"median {np.median(a):.2f} ms, p95 {np.percentile(a, 95):.2f} ms, max {a.max():.2f} ms"


def worker(path: Path) -> None:
    """A viewer on ``path`` that answers ``moves SEED N`` lines with the times of N random
    slider moves (JSON), until its stdin closes (``--compare``'s worker)."""
    import json
    import sys

    from multipih.viewer.app import EpisodeViewer

    viewer = EpisodeViewer(path, port=0)
    n = viewer.episode.n_steps
    print("ready", flush=True)
    for line in sys.stdin:
        _, seed, count = line.split()
        ks = np.random.default_rng(int(seed)).integers(0, n, int(count))
        print(json.dumps([viewer.show_frame(int(k)) for k in ks]), flush=True)
    viewer.close()


def compare(args: argparse.Namespace, path: Path) -> None:
    import json
    import os
    import subprocess
    import sys

    trees = {"other": Path(args.compare).resolve(), "this": Path(__file__).resolve().parents[1]}
    procs = {}
    for label, tree in trees.items():
        env = dict(os.environ, PYTHONPATH=str(tree))
        procs[label] = subprocess.Popen(
            [sys.executable, __file__, "--worker", str(path)],
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
        )
    for p in procs.values():
        assert p.stdout is not None
        while p.stdout.readline().strip() != "ready":
            pass
    times: dict[str, list[float]] = {"other": [], "this": []}
    per_round: dict[str, list[float]] = {"other": [], "this": []}
    try:
        for r in range(args.rounds):
            order = ("other", "this") if r % 2 == 0 else ("this", "other")
            for label in order:
                p = procs[label]
                assert p.stdin is not None and p.stdout is not None
                p.stdin.write(f"moves {r} {args.block_moves}\n")  # the same moves for both
                p.stdin.flush()
                got = json.loads(p.stdout.readline())
                times[label] += got
                per_round[label].append(float(np.median(got)))
    finally:
        for p in procs.values():
            assert p.stdin is not None
            p.stdin.close()
            p.wait(timeout=30)
    print(f"other: {trees['other']}\nthis:  {trees['this']}")
    print(f"{args.rounds} rounds of {args.block_moves} random slider moves each, interleaved")
    for label in ("other", "this"):
        print(f"  {label}: {stats_ms(times[label])}")
    ratio = float(np.median(times["this"]) / np.median(times["other"]))
    rounds = np.array(per_round["this"]) / np.array(per_round["other"])
    print(
        f"  this / other: {ratio:.2f} (medians); per-round ratios: median {np.median(rounds):.2f},"
        f" range {rounds.min():.2f} to {rounds.max():.2f}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--compare", default=None, help="another tree to compare with (e.g. ../main)")
    ap.add_argument("--rounds", type=int, default=20, help="with --compare: rounds (default 20)")
    ap.add_argument(
        "--block-moves", type=int, default=100, help="with --compare: moves per block (100)"
    )
    ap.add_argument("--worker", type=Path, default=None, help=argparse.SUPPRESS)
    ap.add_argument(
        "--episode", type=Path, default=None, help="an episode file (default: record one)"
    )
    ap.add_argument("--moves", type=int, default=500, help="random slider moves (default 500)")
    ap.add_argument("--browser", action="store_true", help="connect headless chromium meanwhile")
    ap.add_argument("--screenshot", type=Path, default=None, help="save the browser's screenshot")
    ap.add_argument("--frame", type=int, default=1500, help="frame shown in the screenshot")
    args = ap.parse_args()
    if args.worker is not None:
        worker(args.worker)
        return

    from multipih.experiment.episode import Episode
    from multipih.viewer.app import EpisodeViewer
    from multipih.viewer.live import LiveViewer

    tmp = Path(tempfile.mkdtemp(prefix="bench_viewer_"))
    if args.episode is None:
        t0 = time.perf_counter()
        path = record_press_episode(tmp / "q1_ur5e_press.npz")
        print(f"recorded {path.name} in {time.perf_counter() - t0:.1f} s")
    else:
        path = args.episode
    ep = Episode.load(path)
    dur = float(ep["t_s"][-1] - ep["t_s"][0])
    print(f"episode: {ep.n_steps} frames, {dur:.1f} s, outcome {ep.outcome.get('kind')}")
    if args.compare:
        compare(args, path)
        return

    t0 = time.perf_counter()
    viewer = EpisodeViewer(path, port=0)
    print(f"viewer start (load, scene, plots): {time.perf_counter() - t0:.2f} s at {viewer.url}")
    model = viewer.nodes.model
    print(
        f"scene: {len(model.meshes)} meshes from {sum(m.n_geoms for m in model.meshes)} geoms, "
        f"{len(model.moving_bodies)} moving bodies"
    )

    pw = ctx = page = None
    if args.browser or args.screenshot:
        from playwright.sync_api import sync_playwright

        pw = sync_playwright().start()
        ctx = pw.chromium.launch_persistent_context(
            tempfile.mkdtemp(prefix="bench_chromium_"),
            executable_path="/usr/bin/chromium",
            headless=True,
            args=FLAGS,
            viewport={"width": 1400, "height": 860},
        )
        page = ctx.new_page()
        page.goto(viewer.url)
        while not viewer.server.get_clients():
            time.sleep(0.05)
        time.sleep(2.0)
        print("browser connected")

    rng = np.random.default_rng(0)
    moves = rng.integers(0, ep.n_steps, args.moves)
    times = [viewer.show_frame(int(k)) for k in moves]
    print(f"random slider moves ({args.moves}): {stats_ms(times)}")
    seq = [viewer.show_frame(k) for k in range(0, ep.n_steps, 17)]  # 30 Hz playback at 1x
    print(f"sequential playback moves ({len(seq)}): {stats_ms(seq)}")

    if args.screenshot and page is not None:
        viewer.slider.value = min(args.frame, ep.n_steps - 1)
        time.sleep(3.0)
        close = page.locator(".mantine-Notification-closeButton")
        if close.count():
            close.first.click()  # the "software WebGL" notice
            time.sleep(1.0)
        args.screenshot.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(args.screenshot))
        print(f"screenshot: {args.screenshot}")
    if ctx is not None:
        ctx.close()
    if pw is not None:
        pw.stop()
    viewer.close()

    m = ep.meta
    live = LiveViewer(
        m["mjcf"],
        joint_names=m["joint_names"],
        peg_plate_pose=m["peg_plate_pose"],
        hole_plate_pose=m["hole_plate_pose"],
        port=0,
    )
    n = min(ep.n_steps, 5000)
    w, p, q = ep["wrench_pbar"], ep["pos_world_pbar"], ep["quat_world_pbar"]
    t0 = time.perf_counter()
    for k in range(n):
        live.push(
            float(ep["t_s"][k]),
            ep["q"][k],
            wrench_pbar=w[k],
            pos_world_pbar=p[k],
            quat_world_pbar=q[k],
        )
    per = (time.perf_counter() - t0) / n
    print(
        f"LiveViewer.push: {per * 1e6:.1f} µs per call on average "
        f"({live.n_drawn} redraws of {n} pushes)"
    )
    live.close()
    live = LiveViewer(
        m["mjcf"],
        joint_names=m["joint_names"],
        peg_plate_pose=m["peg_plate_pose"],
        hole_plate_pose=m["hole_plate_pose"],
        port=0,
        rate_hz=1e9,  # every push redraws
    )
    draws = []
    for k in range(0, min(ep.n_steps, 3000), 10):
        t1 = time.perf_counter()
        live.push(
            float(ep["t_s"][k]),
            ep["q"][k],
            wrench_pbar=w[k],
            pos_world_pbar=p[k],
            quat_world_pbar=q[k],
        )
        draws.append(time.perf_counter() - t1)
    print(f"LiveViewer.push that redraws ({len(draws)}): {stats_ms(draws)}")
    live.close()


if __name__ == "__main__":
    main()
