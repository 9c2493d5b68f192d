"""Draw the Q1–Q3 layouts with the hull pair and the equivalent plane: docs/figures/layouts.png."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from multipih.geometry import convex_hull_indices, equivalent_plane, load_set

fig, axes = plt.subplots(1, 3, figsize=(12, 4.3))
for ax, name in zip(axes, ("Q1", "Q2", "Q3"), strict=True):
    s = load_set(name)
    ep = equivalent_plane(s)
    xy = np.asarray(s.layout_mm)
    ax.add_patch(plt.Circle((0, 0), s.peg_plate_radius_mm, fc="#dde6f3", ec="#4a6fa5"))
    hull = convex_hull_indices(xy)
    ax.plot(*xy[[*hull, hull[0]]].T, ":", color="#888", lw=1)
    for k, (x, y) in enumerate(xy):
        hullpair = k in ep.pair
        ax.add_patch(
            plt.Circle(
                (x, y),
                s.peg_diameter_mm / 2,
                fc="#f08c1a" if hullpair else "#f2cc33",
                ec="k",
                lw=0.6,
            )
        )
        ax.text(x, y, str(k), ha="center", va="center", fontsize=8)
    o = ep.origin_b_m[:2] * 1000
    xp = ep.R_b_p[:2, 0]
    yp = ep.R_b_p[:2, 1]
    ax.annotate("", o + 12 * xp, o, arrowprops={"arrowstyle": "->", "color": "r"})
    ax.annotate("", o + 12 * yp, o, arrowprops={"arrowstyle": "->", "color": "g"})
    ax.text(*(o + 14 * xp), "$X_p$", color="r")
    ax.text(*(o + 14 * yp), "$Y_p$", color="g")
    line = np.array([o - 40 * xp, o + 25 * xp])
    ax.plot(*line.T, "--", color="r", lw=0.8, label="equivalent plane $X_pO_pZ_p$")
    ax.set_title(
        f"{name}: {s.n_pegs} pegs, d/D = {s.peg_diameter_mm}/{s.hole_diameter_mm} mm, "
        f"l = {s.peg_length_mm:g} mm",
        fontsize=9,
    )
    ax.set_aspect("equal")
    lim = s.peg_plate_radius_mm + 3
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_xlabel("x [mm]")
axes[0].legend(loc="lower left", fontsize=7)
fig.suptitle(
    "multipih peg layouts (ours; the paper does not publish them) — "
    "orange: the constrained-state hull pair"
)
fig.tight_layout()
out = Path(__file__).with_name("layouts.png")
fig.savefig(out, dpi=110)
print(out)
