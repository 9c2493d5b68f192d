"""Time one step of Algorithm 1 (InsertionController.step, K = 7) for every method.

Run: ``python benchmarks/bench_insertion.py [--repeats N]``. Prints the median and 90th
percentile per step in µs; the goal is a median <= 50 µs for method E.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from multipih.control.insertion import METHODS, InsertionConfig, InsertionController
from multipih.learning import GMR, GaussianMixtureModel, select_compliant_set
from multipih.sim.types import Observation


def model_k7(rng: np.random.Generator) -> GaussianMixtureModel:
    means = rng.normal(size=(7, 4)) * np.array([2.0, 1.0, 0.05, 0.02]) + np.array([0, 4.5, 0, 0])
    covs = []
    for _ in range(7):
        a = rng.normal(size=(4, 4))
        c = a @ a.T + 2 * np.eye(4)
        s = np.array([0.5, 0.4, 0.02, 0.005])
        covs.append(c * np.outer(s, s))
    w = rng.random(7) + 0.2
    return GaussianMixtureModel(w / w.sum(), means, np.array(covs))


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeats", type=int, default=20000)
    args = p.parse_args()
    rng = np.random.default_rng(0)
    model = model_k7(rng)
    gmr = GMR(model)
    S = select_compliant_set(model).S
    T = np.eye(4)
    obs = [
        Observation(
            t_s=0.002 * i,
            wrench_pbar=np.array(
                [rng.normal(), 0.1, 4.5 + rng.normal(), 0.0, 0.05 * rng.normal(), 0.0]
            ),
            T_world_flange=T,
            T_world_pbar=T,
            q=np.zeros(6),
            qd=np.zeros(6),
        )
        for i in range(256)
    ]
    for method in METHODS:
        ctrl = InsertionController(
            InsertionConfig(method=method, pivot_pbar_m=(0.0, 0.0, -0.04)), gmr, S
        )
        ctrl.reset(obs[0])
        times = np.empty(args.repeats)
        for i in range(args.repeats):
            o = obs[i & 255]
            t0 = time.perf_counter()
            ctrl.step(o)
            times[i] = time.perf_counter() - t0
            if i % 50000 == 49999:
                ctrl.reset(o)
        us = times * 1e6
        print(
            f"method {method}: one step median {np.median(us):6.1f} µs, p90 "
            f"{np.percentile(us, 90):6.1f} µs (K = 7, {args.repeats} steps)"
        )


if __name__ == "__main__":
    main()
