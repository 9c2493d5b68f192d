"""The slowest control step of the strategy, with stage 2's estimate-and-plan in one step (the
default) and spread over seven (``StrategyConfig.spread_estimate``: the estimator in five
chunks), in one run.

    python benchmarks/bench_stage2_step.py [--rounds 3] [--drive ur5e]

The demo episode (Q1, seed 0), A and B alternating per round; every ``strategy.step`` timed with
the process's CPU clock (``time.process_time``: the machine may be loaded). Prints, per mode and
stage, the max, p99.9 and median of one step over the rounds' pooled steps, and the steps over
1 ms; per episode its three slowest steps (the first episode of a process is the coldest).
Printed, never asserted (issue #16's goal: no control step over 1 ms).
"""

from __future__ import annotations

import argparse
import time
from collections import defaultdict
from dataclasses import replace

import numpy as np


def one_episode(spread: bool, drive: str) -> dict[str, list[float]]:
    from multipih.experiment.pipeline import PIPELINE_SIM, make_strategy
    from multipih.geometry import load_set
    from multipih.model import SceneConfig
    from multipih.scenario import draw_scenario
    from multipih.sim import SensorConfig, Sim

    ps = load_set("Q1")
    sim = Sim(ps, SceneConfig(drive=drive), PIPELINE_SIM, SensorConfig())
    scn = draw_scenario(ps, np.random.default_rng(0))
    st = make_strategy(sim, seed=0, belief=scn.belief)
    st.config = replace(st.config, spread_estimate=spread)
    obs = sim.reset(seed=0, deviation=scn.truth)
    st.reset(obs)
    per_stage: dict[str, list[float]] = defaultdict(list)
    slowest: list[tuple[float, float, str]] = []
    clock = time.process_time
    while not sim.done and st.stage.value != "done":
        stage, sub = st.stage.value, st.substate
        t0 = clock()
        cmd = st.step(obs)
        dt = clock() - t0
        per_stage[stage].append(dt)
        slowest.append((dt, obs.t_s, f"{stage} {sub} -> {st.substate}"))
        obs = sim.step(cmd)
    per_stage["_outcome"] = [float(bool(sim.outcome.success or st.inserted))]
    slowest.sort(reverse=True)
    for dt, t_s, what in slowest[:3]:
        print(f"    slow step: {dt * 1e3:.3f} ms at t = {t_s:.3f} s, {what}")
    return per_stage


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--drive", default="ur5e", choices=["ur5e", "wrist"])
    args = ap.parse_args()
    pooled: dict[bool, dict[str, list[float]]] = {False: defaultdict(list), True: defaultdict(list)}
    for r in range(args.rounds):
        for spread in (False, True) if r % 2 == 0 else (True, False):
            res = one_episode(spread, args.drive)
            for k, v in res.items():
                pooled[spread][k].extend(v)
            print(
                f"round {r + 1}/{args.rounds} {'spread' if spread else 'one step'} done", flush=True
            )
    for spread in (False, True):
        name = "spread over seven steps" if spread else "one step (default)"
        inserted = int(sum(pooled[spread].pop("_outcome")))
        print(f"\n## {name} ({inserted}/{args.rounds} episodes inserted)")
        print(
            f"  {'stage':8} {'steps':>7} {'max [ms]':>9} {'p99.9':>7} {'median':>7} {'> 1 ms':>7}"
        )
        for stage, ts in sorted(pooled[spread].items()):
            a = np.asarray(ts) * 1e3
            print(
                f"  {stage:8} {a.size:7d} {a.max():9.3f} {np.percentile(a, 99.9):7.3f} "
                f"{np.median(a):7.3f} {int((a > 1.0).sum()):7d}"
            )


if __name__ == "__main__":
    main()
