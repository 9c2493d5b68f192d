"""Benchmark ArmKinematics: median µs per call of fk, jacobian, ik (full) and ik_step.

Run: ``python benchmarks/bench_kinematics.py`` (one core; prints medians of repeated batches).
The scene is the UR5e alone with a 0.3 kg payload under the flange, built with ``MjSpec``.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import mujoco
import numpy as np

from multipih.model.ur5e import UR5E_HOME_Q, add_ur5e
from multipih.sim.kinematics import ArmKinematics


def build_spec() -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    flange = add_ur5e(spec, spec.worldbody)
    payload = flange.add_body(name="payload", pos=[0.0, 0.0, 0.02])
    payload.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.04, 0.02, 0.0], mass=0.3)
    payload.add_site(name="tip", pos=[0.0, 0.0, 0.02])
    return spec


def median_us(fn: Callable[[], object], n_calls: int, n_batches: int = 15) -> float:
    """Median over batches of the mean time per call [µs]."""
    fn()
    per_call = []
    for _ in range(n_batches):
        t0 = time.perf_counter()
        for _ in range(n_calls):
            fn()
        per_call.append((time.perf_counter() - t0) / n_calls * 1e6)
    return float(np.median(per_call))


def main() -> None:
    kin = ArmKinematics.from_spec(build_spec())
    rng = np.random.default_rng(0)
    q_home = np.array(UR5E_HOME_Q)
    T_home = kin.fk(q_home)

    q_rand = q_home + rng.normal(0.0, 0.3, 6)
    T_rand = kin.fk(q_rand)
    T_near = T_home.copy()
    T_near[:3, 3] += (2e-5, -1e-5, 1e-5)  # one 2 ms control step at ~10 mm/s
    q_seed = q_rand + rng.normal(0.0, 0.1, 6)

    res = kin.ik(T_rand, q_seed)
    rows = [
        ("fk (flange)", median_us(lambda: kin.fk(q_home), 20000)),
        ("fk (payload site 'tip')", median_us(lambda: kin.fk(q_home, "tip"), 20000)),
        ("jacobian (flange, LWA)", median_us(lambda: kin.jacobian(q_home), 20000)),
        (
            f"ik full (seed 0.1 rad off, {res.iterations} it)",
            median_us(lambda: kin.ik(T_rand, q_seed), 500),
        ),
        ("ik_step (1 DLS iteration)", median_us(lambda: kin.ik_step(T_near, q_home), 20000)),
    ]
    print(f"ArmKinematics, median of batches [µs per call]  (ik success={res.success})")
    for name, us in rows:
        print(f"  {name:<42s} {us:8.2f}")


if __name__ == "__main__":
    main()
