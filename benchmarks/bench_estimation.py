"""Median wall time of estimate_tilt (100-sample window) and estimate_friction (20 samples).

Run: python benchmarks/bench_estimation.py
"""

from __future__ import annotations

import math
import time

import numpy as np

from multipih.estimation import (
    CalibrationSamples,
    PegHoleGeometry,
    estimate_friction,
    estimate_tilt,
    predict_moment_y_pbar,
    wrench_pbar_from_p,
)


def _median_us(fn, repeats: int) -> float:  # type: ignore[no-untyped-def]
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e6)


def main() -> None:
    rng = np.random.default_rng(0)
    geom = PegHoleGeometry.from_diameters(13.95e-3, 14.01e-3, 0.040)
    th = math.radians(35.0)
    f = wrench_pbar_from_p(-5.0, 5.0, th)
    w = np.zeros((100, 6))
    w[:, 0], w[:, 2] = f[0], f[1]
    w[:, 4] = predict_moment_y_pbar(f[0], f[1], th, 0.4, geom)
    w[:, :3] += rng.normal(0, 0.05, (100, 3))
    w[:, 3:] += rng.normal(0, 0.0025, (100, 3))
    ths = np.radians(np.linspace(20.0, 60.0, 20))
    fc = wrench_pbar_from_p(-10.0, 10.0, ths)
    m = predict_moment_y_pbar(fc[:, 0], fc[:, 1], ths, 0.4, geom) + rng.normal(0, 0.0025, 20)
    samples = CalibrationSamples(fc[:, 0], fc[:, 1], m, ths)
    for loss in ("l1", "l2"):
        us = _median_us(lambda loss=loss: estimate_tilt(w, 0.4, geom, loss=loss), 500)
        print(f"estimate_tilt(100 samples, {loss}): median {us:.0f} us")
    us = _median_us(lambda: estimate_tilt(w, 0.4, geom, wedge=False), 500)
    print(f"estimate_tilt(100 samples, l1, planar): median {us:.0f} us")
    # the experiment's window: 150 samples of a 10 N straight-down press in {p̄}
    w150 = np.zeros((150, 6))
    w150[:, 2] = 10.0
    w150[:, 4] = predict_moment_y_pbar(0.0, 10.0, th, 0.4, geom)
    w150[:, :3] += rng.normal(0, 0.05, (150, 3))
    w150[:, 3:] += rng.normal(0, 0.0025, (150, 3))
    bounds = (math.radians(15.0), math.radians(75.0))
    us = _median_us(lambda: estimate_tilt(w150, 0.4, geom, theta_bounds_rad=bounds), 500)
    print(f"estimate_tilt(150 samples, 10 N down, l1, as in the experiment): median {us:.0f} us")
    us = _median_us(
        lambda: estimate_tilt(
            w150,
            0.4,
            geom,
            theta_bounds_rad=bounds,
            moment_bias_std_nm=5e-4,
            diameter_tolerance_m=1e-5,
        ),
        500,
    )
    print(f"estimate_tilt(150 samples, with declared bias and tolerance): median {us:.0f} us")
    for loss in ("l1", "l2", "soft_l1"):
        us = _median_us(lambda loss=loss: estimate_friction(samples, geom, loss=loss), 200)
        print(f"estimate_friction(20 samples, {loss}): median {us:.0f} us")


if __name__ == "__main__":
    main()
