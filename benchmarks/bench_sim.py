"""Steps per second and real-time factor of the simulator, and its overhead over bare mj_step.

    python benchmarks/bench_sim.py [--set Q1] [--drives wrist ur5e] [--steps 1500] [--segments 24]

Three states on the set: free space; pegs in the holes pressed on the walls (20 mm deep, 5 N
sideways, 5 N down); seated (plates in contact, 5 N down). For each: our ``Sim.step`` (command ->
observation, with IK for the UR5e, sensor model and checks) and a bare ``mujoco.mj_step`` loop
on the same model from the same state (all ring boxes collidable, no culling). Medians of
repeated blocks. Real-time factor = simulated seconds per wall second.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import mujoco
import numpy as np

from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.sim import InitialDeviation, SensorConfig, Sim, SimConfig


def reach_state(sim: Sim, state: str) -> None:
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


def time_block(fn, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def bench(set_name: str, drive: str, steps: int, segments: int) -> list[dict]:
    ps = load_set(set_name)
    sim = Sim(
        ps,
        SceneConfig(drive=drive, n_segments=segments),
        SimConfig(time_limit_s=1e6, stop_on_success=False),
        SensorConfig(),
    )
    rows = []
    for state in ("free", "walls", "seated"):
        reach_state(sim, state)
        m, d = sim.model, sim.data
        snapshot = mujoco.MjData(m)
        mujoco.mj_copyData(snapshot, m, d)
        ours, bare = [], []
        zero = np.zeros(6)
        for _ in range(5):
            mujoco.mj_copyData(d, m, snapshot)
            ours.append(time_block(lambda z=zero: sim.step(z), steps // 5))
            aff = m.geom_conaffinity.copy()
            m.geom_conaffinity[sim._box_ids] = sim._box_aff  # everything collidable
            mujoco.mj_copyData(d, m, snapshot)
            bare.append(time_block(lambda m=m, d=d: mujoco.mj_step(m, d), steps // 5))
            m.geom_conaffinity[:] = aff
        t_ours = statistics.median(ours)
        t_bare = statistics.median(bare)
        rows.append(
            {
                "set": set_name,
                "drive": drive,
                "state": state,
                "segments": segments,
                "ncon": int(d.ncon),
                "our_steps_per_s": 1.0 / t_ours,
                "bare_steps_per_s": 1.0 / t_bare,
                "rtf": sim.dt_s / t_ours,
                "ratio_ours_to_bare": t_ours / t_bare,
            }
        )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--set", default="Q1")
    ap.add_argument("--drives", nargs="+", default=["wrist", "ur5e"])
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--segments", type=int, default=24)
    args = ap.parse_args()
    rows = []
    for drive in args.drives:
        rows += bench(args.set, drive, args.steps, args.segments)
    print(
        f"{'drive':6} {'state':7} {'ncon':>4} {'ours/s':>9} {'bare/s':>9} {'RTF':>6} "
        f"{'ours/bare':>9}"
    )
    for r in rows:
        print(
            f"{r['drive']:6} {r['state']:7} {r['ncon']:4d} {r['our_steps_per_s']:9.0f} "
            f"{r['bare_steps_per_s']:9.0f} {r['rtf']:6.2f} {r['ratio_ours_to_bare']:9.2f}"
        )
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
