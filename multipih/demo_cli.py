"""Run one full three-stage episode (the main job): `multipih demo [--set Q1] [--seed N]`.

The honest protocol (multipih.scenario): the cell believes the nominal grasp θ₀ (the middle of
the set's supported range) and the nominal hole pose; the truth is drawn around it from the seed
(θ = θ₀ ± 10°, out-of-plane ±2°, hole ±2 mm, ±3° yaw), the robot starts where the belief puts
the tips. The UR5e cell with a noisy wrist sensor; prints progress, a summary (stage times, θ̂ vs
the true θ, outcome), writes the episode file and says how to view it. With ``--json`` the last
line is the result as JSON (valid JSON: a value that does not exist is null); the exit status is
0 on success.

A part of your own (``--set part.toml``) needs its skill: ``multipih commission --set part.toml
--out DIR`` writes it, ``--skill DIR`` uses it (its μ*, GMM and θ₀). Without one the demo
refuses: the spec's friction is a nominal value, not a calibrated μ* (``--mu`` gives one by hand
and runs method A).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from multipih.experiment.options import json_text
from multipih.experiment.pipeline import (
    PIPELINE_SIM,
    cell_belief,
    make_strategy,
    resolve_skill,
    run_episode,
)
from multipih.experiment.skills import load_bundle
from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.scenario import draw_scenario
from multipih.sim import Observation, SensorConfig, Sim
from multipih.strategy import ThreeStageStrategy


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", default="Q1", help="Q1, Q2, Q3 or a spec .toml (default Q1)")
    p.add_argument(
        "--seed", type=int, default=0, help="seed of the scene and the noise (default 0)"
    )
    p.add_argument("--out", default="out", help="folder for the episode file (default ./out)")
    p.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    p.add_argument(
        "--skill",
        default=None,
        metavar="DIR",
        help="a skill bundle from `multipih commission` (default: the set's packaged skill)",
    )
    p.add_argument(
        "--mu",
        type=float,
        default=None,
        help="a calibrated μ* by hand (default: the skill's); without a skill: method A",
    )
    p.add_argument("--view", action="store_true", help="show the episode live in the web viewer")
    p.add_argument("--port", type=int, default=8080, help="viewer port with --view (default 8080)")
    p.add_argument(
        "--json",
        action="store_true",
        help="end with the result as one JSON line (success, θ, times, episode path)",
    )


class _Progress:
    """One status line, refreshed on a terminal; stage changes only, otherwise."""

    def __init__(self) -> None:
        self.tty = sys.stderr.isatty()
        self.last = 0.0
        self.stage = ""
        self.t0 = time.perf_counter()

    def __call__(self, obs: Observation, strategy: ThreeStageStrategy) -> None:
        stage = strategy.stage.value
        if stage != self.stage:
            self.stage = stage
            if not self.tty:
                print(f"  t = {obs.t_s:6.2f} s  {stage}", file=sys.stderr, flush=True)
        if self.tty and time.perf_counter() - self.last > 0.2:
            self.last = time.perf_counter()
            f = obs.wrench_pbar
            sys.stderr.write(
                f"\r  t = {obs.t_s:6.2f} s  {stage:8s} {strategy.substate:11s} "
                f"f = ({f[0]:+6.2f}, {f[1]:+6.2f}, {f[2]:+6.2f}) N   "
            )
            sys.stderr.flush()

    def close(self) -> None:
        if self.tty:
            sys.stderr.write("\n")


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_range, check_seed, writable_dir

    # the arguments first: nothing runs (minutes of episode) before a bad one is refused
    check_seed("--seed", args.seed)
    writable_dir("--out", args.out)
    if args.mu is not None:
        check_range("--mu", args.mu, 0.0, 2.0, lo_open=True, hi_open=True)
    peg_set = load_set(args.set)
    bundle = load_bundle(args.skill) if args.skill else None
    # no skill, no μ*: refused here, before the simulator is built
    skill = resolve_skill(peg_set, bundle, args.mu)
    sim = Sim(peg_set, SceneConfig(drive=args.drive), PIPELINE_SIM, SensorConfig())
    scn = draw_scenario(
        peg_set, np.random.default_rng(args.seed), belief=cell_belief(peg_set, skill)
    )
    dev = scn.truth
    strategy = make_strategy(sim, seed=args.seed, belief=scn.belief, skill=skill, mu=args.mu)
    print(
        f"multipih demo: {peg_set.name} ({peg_set.n_pegs} pegs, clearance "
        f"{peg_set.radial_clearance_mm:.3f} mm), {args.drive}, seed {args.seed}: "
        f"the cell believes θ₀ = {scn.belief.grasp_tilt_deg:.1f}° ± "
        f"{scn.belief.tilt_tol_deg:g}°; true grasp tilt θ = {scn.theta_true_deg:.2f}°, hole "
        f"off by ({dev.hole_offset_h_m[0] * 1e3:+.2f}, {dev.hole_offset_h_m[1] * 1e3:+.2f}) mm "
        f"and {math.degrees(dev.hole_rot_h_rad[2]):+.2f}° (unknown to the robot)",
        flush=True,
    )
    progress = _Progress()
    hooks: list[Callable[[Observation, ThreeStageStrategy], object]] = [progress]
    live = None
    if args.view:
        from multipih.viewer import LiveViewer  # type: ignore[attr-defined]

        live = LiveViewer.for_sim(sim, port=args.port)
        print(f"  live view at {live.url}", flush=True)
        hooks.append(live.on_step)

    def on_step(obs: Observation, st: ThreeStageStrategy) -> None:
        for h in hooks:
            h(obs, st)

    t0 = time.perf_counter()
    row, episode = run_episode(sim, strategy, seed=args.seed, deviation=dev, on_step=on_step)
    progress.close()
    wall = time.perf_counter() - t0
    out = Path(args.out)
    path = episode.save(out / f"episode_{peg_set.name}_seed{args.seed}.npz") if episode else None
    print(
        f"  stage 1 (constrained state):   {row['stage1_time_s']:6.2f} s   "
        f"(of which top-face search {row['search_time_s']:.2f} s)"
    )
    print(
        f"  stage 2 (estimate, compensate): {row['stage2_time_s']:6.2f} s   "
        f"θ̂ = {row['theta_est_deg']:.2f}°  (true {row['theta_true_deg']:.2f}°, "
        f"error {row['theta_err_deg']:+.2f}°)"
    )
    print(f"  stage 3 (insertion):            {row['stage3_time_s']:6.2f} s")
    if row["declared_inserted"]:
        print(
            f"  declared complete at t = {row['total_time_s']:.2f} s from its own measurements; "
            f"the truth had every peg at full depth from t = {row['full_depth_t_s']:.2f} s"
        )
    print(
        f"  outcome: {row['outcome']} at t = {row['total_time_s']:.2f} s ({row['message']}); "
        f"wall {wall:.1f} s"
    )
    if path is not None:
        print(f"  episode: {path}   view it with: multipih view {path}")
    if getattr(args, "json", False):
        _print_json(row, path, wall)
    if live is not None:
        live.finish()
    return 0 if row["success"] else 1


def _finite(v: Any) -> Any:
    """A stage that never ran has a NaN time: JSON null, not the invalid ``NaN``."""
    return None if isinstance(v, float) and not math.isfinite(v) else v


def _print_json(row: dict[str, Any], path: Path | None, wall: float) -> None:
    """The result as one JSON line (``--json``)."""
    stages = {k: _finite(row[f"{k}_time_s"]) for k in ("stage1", "stage2", "stage3")}
    print(
        json_text(
            {
                "success": bool(row["success"]),
                "outcome": row["outcome"],
                "message": row["message"],
                "declared_inserted": bool(row["declared_inserted"]),
                "full_depth_t_s": _finite(row["full_depth_t_s"]),
                "theta_true_deg": _finite(row["theta_true_deg"]),
                "theta_est_deg": _finite(row["theta_est_deg"]),
                "theta_err_deg": _finite(row.get("theta_err_deg", math.nan)),
                "total_time_s": _finite(row["total_time_s"]),
                "stage_times_s": stages,
                "episode_path": str(path) if path else None,
                "wall_s": wall,
            }
        )
    )
