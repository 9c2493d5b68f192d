"""Seed 001's GMM-HMM segmentation of the stage-3 demonstrations, scored against the truth.

``multipih experiment segmentation --sets Q1 Q2 Q3 --out DIR`` takes each set's demonstrations
(``demos/<set>.npz``: the scripted teacher's and the correction round's, 100 Hz) and, per
"operator" (the teacher; the learner whose runs were corrected — seed 001 compared a practised
and a less practised operator), fits :class:`multipih.learning.segmentation.GMMHMMSegmenter` on
that operator's F/T signals (the six wrench components) and decodes every demonstration. The
simulator recorded the truth of every step, which the paper could not do; the true **modes** of
a stage-3 demonstration are

- ``above``: a tip still above the hole plate's top face (the approach, the first entry of the
  lowest tip);
- ``tilted``: every tip in, the plate tilted by more than 1°;
- ``aligned``: every tip in, within 1° of upright, not yet at full depth;
- ``seated``: every tip at full depth (within 0.2 mm).

Scores per demonstration: the adjusted Rand index between decoded states and true modes, the
distance from every true mode change to the nearest decoded change (a demonstration passes when
all are within 50 ms), and the number of decoded changes per true change (a segmentation that
changes state every few samples would pass the boundary test trivially; this number says so).
Writes ``segmentation.md`` (per set and operator: chosen K, ARI, the boundary pass rate, the
change ratio; and the paper's Table I in our form — which decoded states make up each mode of
each demonstration), ``bic_<set>.png``, ``segments_<set>.png`` (one demonstration's F/T with the
decoded states above the true modes) and ``summary.json``.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from multipih.experiment.episode import git_revision
from multipih.experiment.options import (
    add_sets_argument,
    check_sets,
    existing,
    json_text,
    print_report,
)

MODES = ("above", "tilted", "aligned", "seated")
OPERATORS = ("teacher", "learner")
OUTPUTS = ("segmentation.md", "summary.json")


def true_modes(
    depth_min_m: np.ndarray, tilt_rad: np.ndarray, length_m: float, tol_m: float = 2e-4
) -> np.ndarray:
    """The true mode of every step (see the module docstring)."""
    d = np.asarray(depth_min_m, dtype=float)
    a = np.abs(np.asarray(tilt_rad, dtype=float))
    m = np.zeros(d.shape, dtype=np.int64)
    m[(d > 0.0) & (a > math.radians(1.0))] = 1
    m[(d > 0.0) & (a <= math.radians(1.0))] = 2
    m[d >= length_m - tol_m] = 3
    return m


def _modes_of(d: Any, i: int, length_m: float) -> np.ndarray:
    sel = d.demo == i
    return true_modes(d.depth_min_m[sel], d.theta_true_rad[sel], length_m)


def _composition(decoded: np.ndarray, modes: np.ndarray) -> dict[str, list[int]]:
    """For each true mode present: the decoded states covering ≥ 10 % of it, in order of first
    appearance (the paper's Table I)."""
    out: dict[str, list[int]] = {}
    for k, name in enumerate(MODES):
        sel = decoded[modes == k]
        if sel.size == 0:
            continue
        order: list[int] = []
        for s in sel:
            if int(s) not in order:
                order.append(int(s))
        out[name] = [s for s in order if np.mean(sel == s) >= 0.1]
    return out


def evaluate_operator(
    demos: list[np.ndarray], modes: list[np.ndarray], seed: int
) -> dict[str, Any]:
    from sklearn.metrics import adjusted_rand_score

    from multipih.learning.segmentation import GMMHMMSegmenter, boundaries, boundary_errors_s

    t0 = time.perf_counter()
    seg = GMMHMMSegmenter(range(2, 13), rate_hz=100.0, seed=seed).fit(demos)
    fit_s = time.perf_counter() - t0
    paths = seg.predict(demos)
    rows = []
    for path, m in zip(paths, modes, strict=True):
        err = boundary_errors_s(path, m, 100.0)
        n_true = int(boundaries(m).size)
        rows.append(
            {
                "ari": float(adjusted_rand_score(m, path)),
                "boundary_errors_s": [float(e) for e in err],
                "within_50ms": bool(np.all(err <= 0.05)) if err.size else True,
                "changes_per_true_change": (
                    float(boundaries(path).size / n_true) if n_true else float("nan")
                ),
                "composition": _composition(path, m),
            }
        )
    return {
        "k": seg.n_states,
        "k_values": seg.k_values_.tolist(),
        "bic": seg.bic_.tolist(),
        "pca_components": int(seg.pca_.n_components_),
        "fit_s": fit_s,
        "demos": rows,
        "paths": [p.tolist() for p in paths],
    }


def _bic_png(path: Path, res: dict[str, Any], set_name: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 3.8))
    for op, r in res.items():
        ax.plot(r["k_values"], r["bic"], marker="o", label=f"{op} (K = {r['k']})")
    ax.set_xlabel("number of states K")
    ax.set_ylabel("BIC (lower is better)")
    ax.set_title(f"{set_name}: model selection per operator", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _segments_png(
    path: Path, W: np.ndarray, decoded: np.ndarray, modes: np.ndarray, title: str
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.arange(W.shape[0]) / 100.0
    fig, axes = plt.subplots(
        3, 1, figsize=(8.0, 5.2), sharex=True, gridspec_kw={"height_ratios": [0.6, 0.6, 3.0]}
    )
    # decoded: up to 20 states in 20 colours; true modes: tab10's blue, orange, green, red
    for ax, lab, name, cmap, top in (
        (axes[0], decoded, "decoded", plt.get_cmap("tab20"), 19),
        (axes[1], modes, "true mode", plt.get_cmap("tab10"), 9),
    ):
        ax.imshow(
            lab[None, :],
            aspect="auto",
            cmap=cmap,
            vmin=0,
            vmax=top,
            extent=(t[0], t[-1], 0, 1),
            interpolation="nearest",
        )
        ax.set_yticks([])
        ax.set_ylabel(name, rotation=0, ha="right", va="center", fontsize=8)
    names = ("f_x", "f_y", "f_z", "m_x ×10", "m_y ×10", "m_z ×10")
    for j in range(6):
        axes[2].plot(t, W[:, j] * (10.0 if j >= 3 else 1.0), lw=0.8, label=names[j])
    axes[2].set_xlabel("time [s]")
    axes[2].set_ylabel("F/T reading [N, N·m ×10]")
    axes[2].legend(fontsize=7, ncol=6, loc="upper left")
    axes[2].grid(alpha=0.3)
    axes[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_sets_argument(p, default=["Q1", "Q2", "Q3"], what="all in the one --out")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument(
        "--demos",
        default=None,
        help="folder of <set>.npz demonstrations (default: the checkout's demos/)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the fits (default 0)")


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_seed, writable_dir
    from multipih.experiment.demonstrations import load_demos
    from multipih.geometry import load_set

    check_seed("--seed", args.seed)
    args.sets = check_sets("--sets", args.sets)
    out = Path(writable_dir("--out", args.out))
    demos_dir = Path(args.demos) if args.demos else Path(__file__).resolve().parents[2] / "demos"
    t0 = time.perf_counter()
    summary: dict[str, Any] = {}
    lines = [
        "| set | operator | demos | K (BIC) | PCA dims | ARI median (min) | all true changes "
        "within 50 ms | decoded changes per true change (median) | fit [s] |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    comp_lines: list[str] = []
    for s in args.sets:
        ps = load_set(s)
        d = load_demos(demos_dir / f"{s}.npz")
        res: dict[str, Any] = {}
        for op in OPERATORS:
            idx = [i for i in range(d.n_demos) if str(d.driver[i]) == op]
            if len(idx) < 2:
                continue
            W = [d.wrench_pbar[d.demo == i] for i in idx]
            M = [
                true_modes(
                    d.depth_min_m[d.demo == i], d.theta_true_rad[d.demo == i], ps.peg_length_m
                )
                for i in idx
            ]
            r = evaluate_operator(W, M, args.seed)
            r["demo_index"] = idx
            res[op] = r
            ari = np.array([x["ari"] for x in r["demos"]])
            ok = np.mean([x["within_50ms"] for x in r["demos"]])
            ratio = np.nanmedian([x["changes_per_true_change"] for x in r["demos"]])
            lines.append(
                f"| {s} | {op} | {len(idx)} | {r['k']} | {r['pca_components']} | "
                f"{np.median(ari):.2f} ({ari.min():.2f}) | {100 * ok:.0f} % | {ratio:.1f} | "
                f"{r['fit_s']:.1f} |"
            )
            for j, x in zip(idx, r["demos"], strict=True):
                comp = "; ".join(
                    f"{k}: {' '.join(map(str, v))}" for k, v in x["composition"].items()
                )
                comp_lines.append(f"| {s} | {op} | {j} | {comp} |")
        summary[s] = {op: {k: v for k, v in r.items() if k != "paths"} for op, r in res.items()}
        if res:
            _bic_png(out / f"bic_{s}.png", res, s)
            op = "teacher" if "teacher" in res else next(iter(res))
            i0 = res[op]["demo_index"][0]
            W0 = d.wrench_pbar[d.demo == i0]
            M0 = true_modes(
                d.depth_min_m[d.demo == i0], d.theta_true_rad[d.demo == i0], ps.peg_length_m
            )
            _segments_png(
                out / f"segments_{s}.png",
                W0,
                np.asarray(res[op]["paths"][0]),
                M0,
                f"{s}, {op} demonstration {i0}: decoded states (K = {res[op]['k']})\n"
                "above the true modes (blue above, orange tilted, green aligned, red seated)",
            )
    text = (
        "\n".join(lines) + "\n\n**Table I in our form** (which decoded states make up each true "
        "mode, ≥ 10 % of its samples, in order of appearance)\n\n| set | operator | demo | "
        "composition |\n|---|---|---|---|\n" + "\n".join(comp_lines) + "\n"
    )
    (out / "segmentation.md").write_text(text, encoding="utf-8")
    summary["_run"] = {
        "revision": git_revision(),
        "seed": args.seed,
        "demos": str(demos_dir),
        "wall_s": time.perf_counter() - t0,
    }
    (out / "summary.json").write_text(
        json_text(summary, indent=1, sort_keys=True), encoding="utf-8"
    )
    files: list[Path | str] = list(existing(out, OUTPUTS))
    for s in args.sets:
        files += [p for p in (out / f"bic_{s}.png", out / f"segments_{s}.png") if p.exists()]
    print_report([out / "segmentation.md"], files)
    return 0
