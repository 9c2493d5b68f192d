"""Draw docs/figures/statics.png (the equivalent plane and m_y(θ) for Q1) and
docs/figures/statics_mujoco.png (the model against MuJoCo's measured moment).

Run: python docs/figures/make_statics_figure.py   (about a minute: short wrist-drive presses)
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from multipih.estimation import (
    PegHoleGeometry,
    contact_geometry,
    predict_moment_y_pbar,
    solve_contact_forces_pbar,
    wrench_pbar_from_p,
)

HERE = Path(__file__).resolve().parent


def _equivalent_plane(ax: plt.Axes) -> None:
    # exaggerated clearance so the geometry is visible (mm)
    g = PegHoleGeometry(6.0e-3, 7.0e-3, 20.0e-3)
    th = math.radians(40.0)
    cg = contact_geometry(th, g)
    s, c = math.sin(th), math.cos(th)
    xp, zp = np.array([c, -s]), np.array([s, c])
    tip = cg.tip_centre_h * 1e3
    r, R, ell = 6.0, 7.0, 20.0
    corners = [tip - r * xp, tip + r * xp, tip + r * xp + ell * zp, tip - r * xp + ell * zp]
    ax.add_patch(plt.Polygon(corners, closed=True, fc="#cfe3f5", ec="#1f5f99", lw=1.2))
    for sgn in (-1, 1):
        x0 = sgn * R
        ax.add_patch(
            plt.Rectangle((x0 if sgn > 0 else x0 - 8, -12), 8, 12, fc="#dddddd", ec="#555555")
        )
    ax.plot([0, 0], [-12, 14], "k-.", lw=0.7)
    ax.plot(*np.array([tip - 3 * zp, tip + (ell + 3) * zp]).T, color="#1f5f99", ls="-.", lw=0.7)
    f = wrench_pbar_from_p(-5.0, 5.0, th)
    cf = solve_contact_forces_pbar(f[0], f[1], th, 0.4, g, wedge=False)
    pts = {
        "O_h": np.zeros(2),
        "O_p": cg.origin_p_h * 1e3,
        "O_p'": tip,
        "C_o": cg.axes_cross_h * 1e3,
        "N1": cg.n1_h * 1e3,
        "N2": cg.n2_h * 1e3,
        "IC": cg.instant_centre_h * 1e3,
    }
    for name, p in pts.items():
        ax.plot(*p, "ko", ms=3)
        ax.annotate(name, p, textcoords="offset points", xytext=(4, 4), fontsize=8)
    scale = 0.8
    for key, normal, force in (
        ("N1", cg.normal1_h, cf.force_n1_pbar_N),
        ("N2", cg.normal2_h, cf.force_n2_pbar_N),
    ):
        p = pts[key]
        n_part = float(force @ normal) * normal
        t_part = force - n_part
        ax.annotate("", p + scale * n_part, p, arrowprops={"arrowstyle": "->", "color": "C3"})
        ax.annotate("", p + scale * t_part, p, arrowprops={"arrowstyle": "->", "color": "C2"})
    ax.plot(*np.array([pts["N2"], pts["C_o"]]).T, "C3:", lw=0.8)
    press = np.array([5.0 * xp - 5.0 * zp]) * 0.8
    o = pts["O_p"]
    ax.annotate("", o + press[0], o, arrowprops={"arrowstyle": "-|>", "color": "k"})
    ax.text(*(o + press[0] + np.array([0.3, -0.8])), "robot press\n(+X_p, −Z_p)", fontsize=7)
    ax.text(-13, 12, "red: normal, green: friction\n(μ=0.4, sense +1, planar)", fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlim(-15, 22)
    ax.set_ylim(-12, 24)
    ax.set_xlabel("x_h [mm] (outward →)")
    ax.set_ylabel("z_h [mm]")
    ax.set_title("equivalent plane, θ = 40°, r=6, R=7, l=20 mm (exaggerated)", fontsize=9)


def _moment_curves(ax: plt.Axes) -> None:
    g = PegHoleGeometry.from_diameters(13.95e-3, 14.01e-3, 0.040)
    deg = np.linspace(6.0, 75.0, 300)
    th = np.radians(deg)
    for label, press_p, frame in (
        ("{p}: 5 out, 5 down", (-5.0, 5.0), "p"),
        ("{p}: 10 out, 10 down", (-10.0, 10.0), "p"),
        ("{p̄}: 5 N down", (0.0, 5.0), "pbar"),
    ):
        if frame == "p":
            f = wrench_pbar_from_p(*press_p, th)
            fx, fz = f[:, 0], f[:, 1]
        else:
            fx, fz = np.full_like(th, press_p[0]), np.full_like(th, press_p[1])
        for wedge, ls in ((True, "-"), (False, "--")):
            m = predict_moment_y_pbar(fx, fz, th, 0.4, g, wedge=wedge)
            cf = solve_contact_forces_pbar(fx, fz, th, 0.4, g, wedge=wedge)
            m = np.where(cf.in_regime, m, np.nan)
            ax.plot(deg, m, ls, label=f"{label}{'' if wedge else ' (planar)'}")
    ax.set_ylim(-0.3, 0.8)
    ax.set_xlabel("θ [deg]")
    ax.set_ylabel("contact m_y at O_p [N·m]")
    ax.set_title("Q1, μ = 0.4, sense +1 (gaps: press outside the contact cone)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def _mujoco_figure() -> None:
    """Measured (noise-free) m_y of static and rocking presses vs the three models, Q1 and Q2."""
    from dataclasses import asdict

    from multipih.experiment.estimation import PressProtocol, geometry_of, press_trial
    from multipih.geometry import load_set

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    cases = [
        ("Q1", 24, PressProtocol(rock_rate_rad_s=0.0), "Q1, static hold, 10 N down"),
        ("Q1", 96, PressProtocol(), "Q1, rocking +0.1 rad/s, 10 N down"),
        ("Q2", 96, PressProtocol(), "Q2, rocking +0.1 rad/s, 10 N down"),
    ]
    for ax, (name, nseg, proto, title) in zip(axes, cases, strict=True):
        ps = load_set(name)
        geom = geometry_of(ps)
        lo, hi = (20.0, 60.0) if name == "Q1" else (24.0, 50.0)
        meas, models = [], {"wedge": [], "planar": [], "frictionless": []}
        ths = []
        for deg in np.linspace(lo, hi, 9):
            rec = press_trial(
                {
                    "id": "fig",
                    "kind": "cal",
                    "set": name,
                    "friction": None,
                    "noise": False,
                    "drive": "wrist",
                    "n_segments": nseg,
                    "protocol": asdict(proto),
                    "theta_rad": math.radians(deg),
                    "seed": 0,
                    "peg_diameter_mm": ps.peg_diameter_mm,
                    "hole_diameter_mm": ps.hole_diameter_mm,
                }
            )
            if "error" in rec:
                continue
            fx, fz = np.mean(rec["fx_h_true"]), np.mean(rec["fz_h_true"])
            th = rec["plate_tilt_mean_rad"]
            ths.append(math.degrees(th))
            meas.append(np.mean(rec["my_true"]))
            for key, mu, wedge in (
                ("wedge", ps.friction, True),
                ("planar", ps.friction, False),
                ("frictionless", 0.0, True),
            ):
                models[key].append(float(predict_moment_y_pbar(fx, fz, th, mu, geom, wedge=wedge)))
        y = np.array(meas)
        ax.plot(ths, y, "ko", label="MuJoCo (noise-free)")
        for key, style in (("wedge", "C0-"), ("planar", "C1--"), ("frictionless", "C2:")):
            pred = np.array(models[key])
            r2 = 1.0 - np.sum((y - pred) ** 2) / np.sum((y - y.mean()) ** 2)
            ax.plot(ths, pred, style, label=f"{key} model, R² = {r2:.3f}")
        ax.set_xlabel("plate tilt θ in the window [deg]")
        ax.set_ylabel("m_y at O_p [N·m]")
        ax.set_title(f"{title} ({nseg} ring boxes)", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "statics_mujoco.png", dpi=120)
    plt.close(fig)


def main() -> None:
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2))
    _equivalent_plane(axes[0])
    _moment_curves(axes[1])
    fig.tight_layout()
    fig.savefig(HERE / "statics.png", dpi=120)
    plt.close(fig)
    _mujoco_figure()


if __name__ == "__main__":
    main()
