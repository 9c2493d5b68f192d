"""The simulator's overhead over bare mj_step, the demo's real-time factor, and where a step goes.

    python benchmarks/bench_sim.py [--parts ratio demo breakdown] [--set Q1] [--drives ur5e wrist]
    python benchmarks/bench_sim.py --compare ../base-worktree [--rounds 3]

Printed, never asserted. Three parts:

- ``ratio``: in three contact states of the set — free space; pegs in the holes pressed on the
  walls (20 mm deep, 5 N sideways, 5 N down); seated (plates in contact, 5 N down) — our
  ``Sim.step`` (command -> observation: IK for the UR5e, culling, sensor model, checks) against a
  bare ``mujoco.mj_step`` loop on the SAME model and data, from the same snapshot, with the same
  collision mask (the ring boxes the simulator's culling left collidable) and the same ctrl.
  Blocks of the two alternate (A, B, A, B, ...); the ratio is of the medians (and the median of
  the per-pair ratios). One control period is one physics step here (2 ms), so the ratio is the
  harness's cost over the physics.
- ``demo``: the real-time factor of ``multipih demo`` (Q1, seed 0, UR5e, recorded): simulated
  seconds per wall second of ``run_episode``.
- ``breakdown``: the same episode with timers on each part (µs per control step, inclusive;
  each timer adds ~0.3 µs): IK (``drive.servo_targets``), the checks, the sensor model, the true
  wrench (every call), culling (per step; it runs every 4th), the observation, ``mj_step``, the
  recorder, the strategy; and per stage the max and p99.9 time of one ``strategy.step`` (a
  control step must fit the 2 ms period).

``--compare DIR`` runs each part in fresh processes alternately with the package from ``DIR`` (a
worktree at another commit, e.g. the base of a change) and from this tree, ``--rounds`` times,
and prints the medians side by side: before/after from one run, under the same machine load.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve()
#: CPU time of this process: on a loaded machine, wall time also counts the time the process
#: waited for a core; CPU time is what the code costs (both sides alike either way)
clock = time.process_time
STATES = ("free", "walls", "seated")


def reach_state(sim: Any, state: str) -> None:
    from multipih.sim import InitialDeviation

    ps = sim.peg_set
    l = ps.peg_length_m
    if state == "free":
        sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, l + 0.02)))
        return
    if state == "walls":
        obs = sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, l - 0.02)))
        target = np.array([-5.0, 0.0, 5.0])  # reading: walls push back along -x, plate pushes up
    else:
        obs = sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, 0.0005)))
        target = np.array([0.0, 0.0, 5.0])
    gain = 3e-7  # m per N per step
    for _ in range(1500):
        # the reading is the environment's push on the pegs: move against the reading's error
        err = target - obs.wrench_pbar[:3]
        step = np.clip(-gain * err, -4e-6, 4e-6)
        cmd = np.array([step[0], step[1], step[2], 0.0, 0.0, 0.0])
        obs = sim.step(cmd)
        if sim.done:
            raise RuntimeError(f"benchmark state {state!r} ended: {sim.outcome}")


def part_ratio(set_name: str, drives: list[str], blocks: int, block_steps: int) -> dict:
    import mujoco

    from multipih.geometry import load_set
    from multipih.model import SceneConfig
    from multipih.sim import SensorConfig, Sim, SimConfig

    out: dict[str, Any] = {}
    for drive in drives:
        sim = Sim(
            load_set(set_name),
            SceneConfig(drive=drive),
            SimConfig(time_limit_s=1e6, stop_on_success=False),
            SensorConfig(),
        )
        m, d = sim.model, sim.data
        for state in STATES:
            reach_state(sim, state)
            zero = np.zeros(6)
            sim.step(zero)  # culling state and ctrl as a held command leaves them
            snapshot = mujoco.MjData(m)
            mujoco.mj_copyData(snapshot, m, d)
            ours, bare = [], []
            for _ in range(blocks):
                mask = m.geom_conaffinity.copy()
                mujoco.mj_copyData(d, m, snapshot)
                t0 = clock()
                for _ in range(block_steps):
                    sim.step(zero)
                ours.append((clock() - t0) / block_steps)
                # bare: the same model, data snapshot, ctrl and collision mask (the mask the
                # simulator's culling had at the start of its block)
                after = m.geom_conaffinity.copy()
                m.geom_conaffinity[:] = mask
                mujoco.mj_copyData(d, m, snapshot)
                t0 = clock()
                for _ in range(block_steps):
                    mujoco.mj_step(m, d)
                bare.append((clock() - t0) / block_steps)
                m.geom_conaffinity[:] = after
            out[f"{drive}/{state}"] = {
                "ncon": int(snapshot.ncon),
                "sim_step_us": 1e6 * statistics.median(ours),
                "mj_step_us": 1e6 * statistics.median(bare),
                "ratio": statistics.median(ours) / statistics.median(bare),
                "ratio_pairs": statistics.median(a / b for a, b in zip(ours, bare, strict=True)),
            }
    return out


def _demo(timers: bool) -> dict:
    from multipih.experiment.pipeline import PIPELINE_SIM, make_strategy, run_episode
    from multipih.geometry import load_set
    from multipih.model import SceneConfig
    from multipih.scenario import draw_scenario
    from multipih.sim import SensorConfig, Sim

    ps = load_set("Q1")
    sim = Sim(ps, SceneConfig(drive="ur5e"), PIPELINE_SIM, SensorConfig())
    scn = draw_scenario(ps, np.random.default_rng(0))
    strategy = make_strategy(sim, seed=0, belief=scn.belief)
    if not timers:
        t0, c0 = time.perf_counter(), clock()
        row, _ = run_episode(sim, strategy, seed=0, deviation=scn.truth)
        wall, cpu = time.perf_counter() - t0, clock() - c0
        return {
            "sim_s": row["total_time_s"],
            "wall_s": wall,
            "cpu_s": cpu,
            "rtf_wall": row["total_time_s"] / wall,
            "rtf_cpu": row["total_time_s"] / cpu,
            "outcome": row["outcome"],
        }
    return _breakdown(sim, strategy, scn, run_episode)


def _breakdown(sim: Any, strategy: Any, scn: Any, run_episode: Callable) -> dict:
    import mujoco

    from multipih.experiment import episode as episode_mod

    totals: dict[str, float] = defaultdict(float)
    calls: dict[str, int] = defaultdict(int)

    def timed(name: str, fn: Callable) -> Callable:
        def wrapper(*a: Any, **k: Any) -> Any:
            t0 = clock()
            try:
                return fn(*a, **k)
            finally:
                totals[name] += clock() - t0
                calls[name] += 1

        return wrapper

    sim.step = timed("Sim.step", sim.step)
    sim.drive.servo_targets = timed("IK (servo_targets)", sim.drive.servo_targets)
    sim._check = timed("checks (_check)", sim._check)
    sim.sensor.update = timed("sensor model (update)", sim.sensor.update)
    sim._true_wrench_ft = timed("true wrench (all calls)", sim._true_wrench_ft)
    sim._cull = timed("culling (_cull)", sim._cull)
    sim._observe = timed("observation (_observe)", sim._observe)
    orig_mj_step = mujoco.mj_step
    mujoco.mj_step = timed("mj_step", orig_mj_step)
    orig_record = episode_mod.EpisodeRecorder.record
    episode_mod.EpisodeRecorder.record = timed("recorder (record)", orig_record)
    stage_times: dict[str, list[float]] = defaultdict(list)
    estimating: list[float] = []
    orig_strategy_step = strategy.step

    def strategy_step(obs: Any) -> Any:
        stage = strategy.stage.value
        t0 = clock()
        cmd = orig_strategy_step(obs)
        dt = clock() - t0
        if strategy.estimate is not None and "estimating step" not in totals:
            totals["estimating step"] = 0.0  # marker: the first step with an estimate
            estimating.append(dt)
        stage_times[stage].append(dt)
        totals["strategy (step)"] += dt
        calls["strategy (step)"] += 1
        return cmd

    strategy.step = strategy_step
    try:
        t0 = clock()
        _, _ = run_episode(sim, strategy, seed=0, deviation=scn.truth)
        wall = clock() - t0
    finally:
        mujoco.mj_step = orig_mj_step
        episode_mod.EpisodeRecorder.record = orig_record
    n = calls["Sim.step"]
    totals.pop("estimating step", None)
    parts = {k: 1e6 * v / n for k, v in totals.items()}
    parts["episode loop (CPU / step)"] = 1e6 * wall / n
    control = {
        st: {
            "steps": len(ts),
            "max_ms": 1e3 * max(ts),
            "p999_ms": 1e3 * float(np.quantile(ts, 0.999)),
            "median_ms": 1e3 * statistics.median(ts),
        }
        for st, ts in stage_times.items()
    }
    return {
        "steps": n,
        "us_per_step": parts,
        "cull_us_per_call": 1e6 * totals["culling (_cull)"] / max(1, calls["culling (_cull)"]),
        "control_step": control,
        "estimating_step_ms": 1e3 * estimating[0] if estimating else float("nan"),
    }


def run_part(part: str, args: argparse.Namespace) -> dict:
    if part == "ratio":
        return part_ratio(args.set, args.drives, args.blocks, args.block_steps)
    if part == "demo":
        return _demo(timers=False)
    if part == "breakdown":
        return _demo(timers=True)
    raise SystemExit(f"--parts: expected ratio, demo or breakdown, got {part!r}")


def print_part(part: str, res: dict, base: dict | None = None) -> None:
    def cell(v: float, b: float | None) -> str:
        return f"{v:10.2f}" if b is None else f"{b:10.2f} {v:10.2f} {b / v if v else 0:7.2f}x"

    head = "" if base is None else f"{'before':>10} {'after':>10} {'speed-up':>8}"
    if part == "ratio":
        print(f"\n## Sim.step / bare mj_step (same model, data, mask; CPU time, medians)\n{head}")
        for key, r in res.items():
            b = base[key] if base else None
            print(f"{key:14} ncon {int(r['ncon']):3d}")
            for k in ("sim_step_us", "mj_step_us", "ratio", "ratio_pairs"):
                print(f"    {k:12} {cell(r[k], None if b is None else b[k])}")
    elif part == "demo":
        print(f"\n## multipih demo (Q1 seed 0, UR5e): real-time factor\n{head}")
        for k in ("rtf_wall", "rtf_cpu", "wall_s", "cpu_s", "sim_s"):
            b = None if base is None else base[k]
            if k.startswith("rtf") and b is not None:  # higher is better: after / before
                print(f"    {k:8} {b:10.2f} {res[k]:10.2f} {res[k] / b:7.2f}x")
            else:
                print(f"    {k:8} {cell(res[k], b)}")
    else:
        print(f"\n## where a control step goes (CPU µs per step, inclusive, demo)\n{head}")
        for k, v in sorted(res["us_per_step"].items(), key=lambda kv: -kv[1]):
            b = base["us_per_step"].get(k) if base else None
            print(f"    {k:28} {cell(v, b) if base is None or b is not None else cell(v, None)}")
        b = base["cull_us_per_call"] if base else None
        print(f"    {'culling per call':28} {cell(res['cull_us_per_call'], b)}")
        b = base["estimating_step_ms"] if base else None
        print(f"    {'the estimating step [ms]':28} {cell(res['estimating_step_ms'], b)}")
        print(
            "  strategy.step per stage [ms]: max, p99.9, median"
            + (" (before | after)" if base else "")
        )
        for st, c in res["control_step"].items():
            line = (
                f"    {st:10} n={int(c['steps']):6d}  {c['max_ms']:6.2f} {c['p999_ms']:6.2f} "
                f"{c['median_ms']:6.3f}"
            )
            if base and st in base["control_step"]:
                bc = base["control_step"][st]
                line = (
                    f"    {st:10} n={int(c['steps']):6d}  {bc['max_ms']:6.2f} {bc['p999_ms']:6.2f} "
                    f"{bc['median_ms']:6.3f} | {c['max_ms']:6.2f} {c['p999_ms']:6.2f} "
                    f"{c['median_ms']:6.3f}"
                )
            print(line)


def _median_tree(results: list[dict]) -> dict:
    """Elementwise median of nested dicts of numbers (other leaves from the first)."""
    first = results[0]
    out: dict = {}
    for k, v in first.items():
        if isinstance(v, dict):
            out[k] = _median_tree([r[k] for r in results if k in r])
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[k] = statistics.median(r[k] for r in results if k in r)
        else:
            out[k] = v
    return out


def compare(args: argparse.Namespace) -> None:
    after = Path(args.after).resolve() if args.after else HERE.parents[1]
    trees = {"before": Path(args.compare).resolve(), "after": after}
    got: dict[str, dict[str, list[dict]]] = {p: {"before": [], "after": []} for p in args.parts}
    for r in range(args.rounds):
        for part in args.parts:
            for label in ("before", "after") if r % 2 == 0 else ("after", "before"):
                env = dict(os.environ, PYTHONPATH=str(trees[label]))
                cmd = [
                    sys.executable,
                    str(HERE),
                    "--parts",
                    part,
                    "--json",
                    "--set",
                    args.set,
                    "--blocks",
                    str(args.blocks),
                    "--block-steps",
                    str(args.block_steps),
                    "--drives",
                    *args.drives,
                ]
                res = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
                got[part][label].append(json.loads(res.stdout.strip().splitlines()[-1])[part])
                print(f"round {r + 1}/{args.rounds} {part} {label} done", file=sys.stderr)
    if args.save:
        Path(args.save).write_text(
            json.dumps({"trees": {k: str(v) for k, v in trees.items()}, "results": got})
        )
    print(f"before: {trees['before']}\nafter:  {trees['after']}\nmedians of {args.rounds} rounds")
    for part in args.parts:
        print_part(part, _median_tree(got[part]["after"]), _median_tree(got[part]["before"]))


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--parts", nargs="+", default=["ratio", "demo", "breakdown"])
    ap.add_argument("--set", default="Q1")
    ap.add_argument("--drives", nargs="+", default=["ur5e", "wrist"])
    ap.add_argument("--blocks", type=int, default=15, help="A/B block pairs per state")
    ap.add_argument("--block-steps", type=int, default=100, help="steps per block")
    ap.add_argument("--compare", default=None, help="a worktree to compare with (before)")
    ap.add_argument("--rounds", type=int, default=3, help="with --compare: rounds")
    ap.add_argument("--after", default=None, help="with --compare: the tree to compare (this)")
    ap.add_argument("--save", default=None, help="with --compare: write the raw results here")
    ap.add_argument("--json", action="store_true", help="print the results as one JSON line")
    args = ap.parse_args()
    if args.compare:
        compare(args)
        return
    import multipih

    print(f"multipih from {Path(multipih.__file__).parent}", file=sys.stderr)
    results = {part: run_part(part, args) for part in args.parts}
    if args.json:
        print(json.dumps(results))
        return
    for part, res in results.items():
        print_part(part, res)


if __name__ == "__main__":
    main()
