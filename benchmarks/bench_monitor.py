"""Time the in-loop contact-state monitor on real observations: one ``OnlineMonitor.update`` per
control step (the twelve signals from the observation, the joint EM-GMM's log-likelihoods, the
posterior), per-sample and with the forward filter, interleaved in one run.

The observations are the first ``--steps`` control steps of one honest pipeline episode (seed
``--seed``); the monitor is the set's packaged one (``multipih/data/monitors/<set>.npz``) or
``--monitor FILE``. Prints medians, p99 and max per step [µs]; nothing is asserted.

Run: ``python benchmarks/bench_monitor.py [--set Q1] [--steps 3000] [--repeats 5]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from multipih.experiment.pipeline import _sim, make_strategy, run_episode
from multipih.monitoring.online import OnlineMonitor, OnlineMonitorConfig, packaged_monitor
from multipih.scenario import draw_scenario
from multipih.sim import Observation


def observations(set_name: str, seed: int, steps: int) -> list[Observation]:
    sim = _sim(set_name, "ur5e")
    scn = draw_scenario(sim.peg_set, np.random.default_rng(seed))
    strategy = make_strategy(sim, seed=seed, belief=scn.belief)
    out: list[Observation] = []

    class _Enough(Exception):
        pass

    def keep(obs: Observation, _st: object) -> None:
        out.append(obs)
        if len(out) >= steps:
            raise _Enough

    try:
        run_episode(sim, strategy, seed=seed, deviation=scn.truth, record=False, on_step=keep)
    except _Enough:
        pass
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", default="Q1", help="set (default Q1)")
    ap.add_argument("--monitor", type=Path, default=None, help="monitor file (default packaged)")
    ap.add_argument("--steps", type=int, default=3000, help="observations (default 3000)")
    ap.add_argument("--seed", type=int, default=1000, help="episode seed (default 1000)")
    ap.add_argument("--repeats", type=int, default=5, help="interleaved rounds (default 5)")
    args = ap.parse_args()
    path = args.monitor or packaged_monitor(args.set)
    obs = observations(args.set, args.seed, args.steps)
    sim = _sim(args.set, "ur5e")
    configs = {
        "per-sample": OnlineMonitorConfig(dwell_s=None),
        "filtered": OnlineMonitorConfig(),
    }
    monitors = {k: OnlineMonitor.load(path, sim.info.T_world_h, c) for k, c in configs.items()}
    times: dict[str, list[float]] = {k: [] for k in configs}
    for _ in range(args.repeats):
        for name, mon in monitors.items():  # A and B interleaved, round by round
            mon.reset()
            for o in obs:
                t0 = time.perf_counter()
                mon.update(o)
                times[name].append(time.perf_counter() - t0)
    print(f"{args.set}: {len(obs)} observations × {args.repeats} rounds, monitor {path}")
    print("| monitor | median [µs] | p99 [µs] | max [µs] |")
    print("|---|---|---|---|")
    for name, t in times.items():
        a = np.asarray(t) * 1e6
        print(f"| {name} | {np.median(a):.1f} | {np.percentile(a, 99):.1f} | {a.max():.0f} |")


if __name__ == "__main__":
    main()
