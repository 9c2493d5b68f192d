"""The stage-2 estimation tables of results/estimation/README.md, from the eight runs' files.

    python experiments/estimation_table.py [--root results/estimation]

Reads ``<root>/<run>/summary.json`` of the eight runs of ``experiments/reproduce.py``'s
estimation step (Q1–Q3 with noise on and off, Q1 with μ = 0.25, Q1 static hold) and writes
``<root>/table.md``: the paper-beside-ours table and the calibration table. The README embeds
its rows (``tests/test_readme_numbers.py`` checks them against this file).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent

#: the paper's μ* and θ MAE per set (seed 002, Table I and Figs. 8–10)
PAPER = {"Q1": (0.3889, 2.25), "Q2": (0.4122, 2.34), "Q3": (0.3947, 2.46)}
RUNS = (
    "Q1",
    "Q2",
    "Q3",
    "Q1_mu025",
    "Q1_static_hold",
    "Q1_noise_off",
    "Q2_noise_off",
    "Q3_noise_off",
)


def _load(root: Path, run: str) -> dict[str, Any]:
    path = root / run / "summary.json"
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise SystemExit(
            f"estimation_table: missing {path} (run the estimation step first)"
        ) from None
    return data


def _mu(s: dict[str, Any]) -> str:
    if not s.get("mu_fit_success", True):
        return f"{s['mu_estimate']:.4f} (fit failed: on the bound)"
    return f"{s['mu_estimate']:.4f}"


def _range(s: dict[str, Any]) -> str:
    lo, hi = s["theta_range_deg"]
    return f"{lo:g}°–{hi:g}°"


def beside_the_paper(runs: dict[str, dict[str, Any]]) -> list[str]:
    head = (
        "| set | θ range | μ (sim) | μ* paper | μ* noise off | μ* noise on | θ MAE paper | "
        "θ MAE noise off | **θ MAE noise on** (its noise-free reading) | θ max off / on | "
        "Δd MAE off / on [mm] | below arccos(d/D), on | R² wedge (planar), on |"
    )
    rows = [head, "|" + "---|" * 13]
    for name in ("Q1", "Q2", "Q3"):
        on, off = runs[name], runs[f"{name}_noise_off"]
        mu_p, mae_p = PAPER[name]
        rows.append(
            f"| {name} | {_range(on)} | {on['mu_true']:.2f} | {mu_p:.4f} | {_mu(off)} | "
            f"{_mu(on)} | {mae_p:.2f}° | {off['theta_mae_deg']:.3f}° | "
            f"**{on['theta_mae_deg']:.3f}°** ({on['theta_mae_deg_noise_free']:.3f}°) | "
            f"{off['theta_max_deg']:.2f}° / {on['theta_max_deg']:.2f}° | "
            f"{off['delta_d_mae_mm']:.4f} / {on['delta_d_mae_mm']:.4f} | "
            f"{100 * on['frac_below_arccos']:.0f} % (< {on['arccos_d_over_D_deg']:.2f}°) | "
            f"{on['r2_moment_model']:.4f} ({on['r2_moment_model_planar']:.3f}) |"
        )
    for name, label in (("Q1_mu025", "Q1 with μ = 0.25"), ("Q1_static_hold", "Q1, static hold")):
        s = runs[name]
        r2 = f"{s['r2_moment_model']:.4f} ({s['r2_moment_model_planar']:.3f})"
        if name == "Q1_static_hold":
            r2 += f"; frictionless {s['r2_moment_model_frictionless']:.4f}"
        rows.append(
            f"| {label} | {_range(s)} | {s['mu_true']:.2f} | — | — | {_mu(s)} | — | — | "
            f"**{s['theta_mae_deg']:.3f}°** ({s['theta_mae_deg_noise_free']:.3f}°) | "
            f"— / {s['theta_max_deg']:.2f}° | — / {s['delta_d_mae_mm']:.4f} | "
            f"{100 * s['frac_below_arccos']:.0f} % | {r2} |"
        )
    return rows


def compact(runs: dict[str, dict[str, Any]]) -> list[str]:
    """The README's short form of :func:`beside_the_paper` (Q1–Q3)."""
    true_mu = " / ".join(f"{runs[n]['mu_true']:.2f}" for n in ("Q1", "Q2", "Q3"))
    rows = [
        f"| set | μ* paper | μ* ours (true {true_mu}) | θ MAE paper | θ MAE ours, noise off / "
        "**on** | worst, ours on (paper: 8.73°) | below arccos(d/D) |",
        "|---|---|---|---|---|---|---|",
    ]
    for name in ("Q1", "Q2", "Q3"):
        on, off = runs[name], runs[f"{name}_noise_off"]
        mu_p, mae_p = PAPER[name]
        rows.append(
            f"| {name} | {mu_p:.4f} | {on['mu_estimate']:.3f} | {mae_p:.2f}° | "
            f"{off['theta_mae_deg']:.2f}° / **{on['theta_mae_deg']:.2f}°** | "
            f"{on['theta_max_deg']:.2f}° | {100 * on['frac_below_arccos']:.0f} % |"
        )
    return rows


def calibration(runs: dict[str, dict[str, Any]]) -> list[str]:
    rows = [
        "| run | reported σ_θ (median) | errors within 3σ | failed trials | failed estimates |",
        "|---|---|---|---|---|",
    ]
    for name in RUNS:
        s = runs[name]
        rows.append(
            f"| {name} | {s['theta_std_reported_median_deg']:.3f}° | "
            f"{100 * s['frac_within_3_sigma']:.1f} % | {s['n_failed_trials']} | "
            f"{s['n_failed_estimates']} |"
        )
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--root",
        type=Path,
        default=ROOT / "results" / "estimation",
        help="the folder of the eight runs (default results/estimation)",
    )
    args = ap.parse_args(argv)
    runs = {name: _load(args.root, name) for name in RUNS}
    text = "\n".join(
        [
            "# Stage-2 estimation beside the paper (180 trials per run, UR5e)",
            "",
            "Made by `python experiments/estimation_table.py` from the runs' `summary.json`.",
            "",
            *beside_the_paper(runs),
            "",
            *calibration(runs),
            "",
            "The README's short form:",
            "",
            *compact(runs),
            "",
        ]
    )
    out = args.root / "table.md"
    out.write_text(text, encoding="utf-8")
    print(text)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
