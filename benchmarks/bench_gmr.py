"""Time one-sample GMR (K = 7, D_in = 3): multipih's GMR.predict vs the gmr package's GMM.predict.

Also times one step of Algorithm 1's switching part: GMR + s_p + a Q ~ U(0, 1) draw.
Run: ``python benchmarks/bench_gmr.py [--repeats N]``. Needs the ``gmr`` package (test extra).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import gmr
import numpy as np

from multipih.learning import GMR, GaussianMixtureModel, s_p, select_compliant_set

# The paper's Table II centres for Q1 (f_x [N], f_z [N], m_y [N·m], ω_y [rad/s]).
MEANS = np.array(
    [
        [3.42, 4.36, -0.12, 9.4e-3],
        [-3.52, 5.15, -0.016, -8.4e-3],
        [-0.702, 4.66, 0.11, 0.058],
        [0.72, 4.24, -0.071, -1.1e-3],
        [2.45, 4.98, 0.033, 0.274],
        [-2.50, 5.50, -3.7e-3, -0.343],
        [0.032, 5.33, -0.021, 5.1e-5],
    ]
)
PRIORS = np.array([0.135, 0.134, 0.072, 0.06, 0.174, 0.192, 0.234])


def table_ii_model(rng: np.random.Generator) -> GaussianMixtureModel:
    """Table II centres and priors with random correlated covariances (the paper gives none)."""
    scale = np.array([0.5, 0.4, 0.04, 0.04])
    covs = []
    for _ in range(len(PRIORS)):
        a = rng.normal(size=(4, 4))
        corr = a @ a.T + 2.0 * np.eye(4)
        d = 1.0 / np.sqrt(np.diag(corr))
        covs.append((corr * np.outer(d, d)) * np.outer(scale, scale))
    return GaussianMixtureModel(PRIORS / PRIORS.sum(), MEANS, np.stack(covs))


def median_times(
    cases: list[tuple[str, Callable[[], object], int, int]], repeats: int
) -> list[tuple[str, float, float]]:
    """Median and minimum per-item time [s] of each case, timed round-robin.

    Each case is ``(name, fn, inner, items)``: one timed batch is ``inner`` calls of ``fn``, each
    handling ``items`` samples. Interleaving the cases spreads machine noise over all of them.
    """
    for _, fn, inner, _ in cases:  # warm-up
        for _ in range(inner):
            fn()
    times = np.empty((len(cases), repeats))
    for r in range(repeats):
        for c, (_, fn, inner, items) in enumerate(cases):
            t0 = time.perf_counter()
            for _ in range(inner):
                fn()
            times[c, r] = (time.perf_counter() - t0) / (inner * items)
    return [
        (name, float(np.median(times[c])), float(times[c].min()))
        for c, (name, *_) in enumerate(cases)
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=200, help="timed batches per case")
    args = parser.parse_args()

    rng = np.random.default_rng(0)
    model = table_ii_model(rng)
    reg = GMR(model, (0, 1, 2), (3,))
    groups = select_compliant_set(model)
    ref = gmr.GMM(
        n_components=model.n_components,
        priors=model.weights,
        means=model.means,
        covariances=model.covariances,
    )
    idx = np.array([0, 1, 2])
    xs = model.sample(256, rng)[:, :3]
    x = xs[0]
    x2d = x[None, :]

    # Same answer first (the comparison only means something if both compute the same thing).
    err = max(float(np.max(np.abs(reg.predict(v)[0] - ref.predict(idx, v[None])[0]))) for v in xs)
    herr = max(
        float(np.max(np.abs(reg.predict(v)[1] - ref.condition(idx, v).priors))) for v in xs[:32]
    )

    q_rng = np.random.default_rng(1)

    def step() -> float:
        """GMR + s_p + Q draw, as one step of Algorithm 1 does."""
        y, h = reg.predict(x)
        sp = groups.s_p(h)
        if sp < q_rng.random():
            return float(y[0])
        return float("nan")  # IMC would be used

    def step_generic() -> bool:
        _, h = reg.predict(x)
        return s_p(h, groups.S) < q_rng.random()

    cases: list[tuple[str, Callable[[], object], int, int]] = [
        ("multipih GMR.predict (E[y|x] + h), 1 sample", lambda: reg.predict(x), 100, 1),
        ("gmr GMM.predict, 1 sample", lambda: ref.predict(idx, x2d), 2, 1),
        ("gmr GMM.condition(idx, x).priors, 1 sample", lambda: ref.condition(idx, x).priors, 2, 1),
        (
            "multipih GMR.predict_batch, 256 samples, per sample",
            lambda: reg.predict_batch(xs),
            2,
            256,
        ),
        ("Alg. 1 step: predict + groups.s_p(h) + Q draw", step, 100, 1),
        ("Alg. 1 step: predict + s_p(h, S) + Q draw", step_generic, 100, 1),
    ]
    rows = median_times(cases, args.repeats)
    print(f"K = {model.n_components}, D_in = 3, D_out = 1, {args.repeats} round-robin repeats")
    print(f"agreement with gmr: max |ΔE[y|x]| = {err:.1e}, max |Δh| = {herr:.1e}")
    print(f"{'case':<56} {'median':>10} {'min':>10}")
    for name, med, low in rows:
        print(f"{name:<56} {med * 1e6:>7.2f} µs {low * 1e6:>7.2f} µs")
    ratio = rows[1][1] / rows[0][1]
    print(f"{'speed-up, median gmr GMM.predict / median ours':<56} {ratio:>7.1f} ×")


if __name__ == "__main__":
    main()
