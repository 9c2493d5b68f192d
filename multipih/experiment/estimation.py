"""``multipih experiment estimation``: stage-2 friction calibration and tilt estimation in MuJoCo.

Protocol (see ``docs/estimation.md``):

1. **Reach the constrained state by placement.** The plate, with grasp tilt θ, is placed with its
   hull pegs 0.5 mm above their constrained pose (the statics' own prediction of it from the
   nominal geometry) and pressed down with an admittance loop: 10 N straight down in {p̄}, zero
   lateral force, rotations held, approach ≤ 2 mm/s. (The stage-1 controller is a colleague's;
   placement stands in.)
2. **Rock.** A static hold leaves the friction statically indeterminate and MuJoCo then shows
   almost none of it (measured: m_y equals the frictionless model to ~1 %); the paper's model
   puts friction at the Coulomb limit. So the robot turns the plate slowly about Y_p̄ at a known
   rate (+0.1 rad/s, tips further inward: the model's ``sense=+1``) while the press continues,
   which makes the friction slide at its limit (slower rocks leave MuJoCo's regularised
   friction below the limit). The window is taken in that motion.
3. **Window.** Wrench samples (``Observation.wrench_pbar``, rotated into hole-aligned axes with
   the robot's own measured flange angle β) over the last ``window_s``; the estimate θ̂ is the
   plate tilt at the window's mean β, and the grasp tilt is θ̂ − β̄.

Calibration: 20 trials at known θ evenly over the set's supported range (Q1, Q3: 20°–60°;
Q2: 24°–50°), one sample each (the window mean), μ* fitted from μ0 = 0.4. Estimation:
θ ~ U(range), N trials. Both kinds run in one resumable
``run_trials`` call; every trial stores its window, and the estimates are computed afterwards.

Noise on (default): the simulator's ``SensorConfig()`` and each trial's d and D perturbed
uniformly within ±0.01 mm in the simulated spec (the estimator keeps the nominal geometry).
The scene's hole rings have 96 boxes (``--segments``): with 24 the edge contacts at N2 sit on
straight facet edges and bias μ* and θ̂ (docs/estimation.md).

``multipih experiment estimation --sets Q1 [Q2 Q3] --out DIR`` (``--set Q1`` is the deprecated
one-set spelling): one set writes into ``DIR``, several into ``DIR/<set>/`` — ``results.jsonl``,
``settings.json``, ``summary.json``, ``trials.csv``, ``table.md`` (ours beside the paper's),
``theta_estimates.png``. At the end it prints each ``table.md``, the files written and the
headline numbers as JSON (keyed by set for several sets).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih._validate import check_positive
from multipih.control.admittance import AdmittanceController, force_tracking_config
from multipih.estimation import (
    CalibrationSamples,
    PegHoleGeometry,
    TiltEstimate,
    estimate_friction,
    estimate_tilt,
    predict_moment_y_pbar,
    wrench_pbar_from_p,
)
from multipih.estimation.friction import MIN_FRICTION_SAMPLES
from multipih.exceptions import ConfigError, EstimationError
from multipih.experiment.options import (
    add_sets_argument,
    json_text,
    run_sets,
    set_folders,
    sets_of,
)
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
    settings_from_args,
)
from multipih.geometry import PegHoleSet, load_set
from multipih.geometry.transforms import inv_T, rot_y_angle_rad
from multipih.model import SceneConfig
from multipih.model.physics import PhysicsOptions
from multipih.sim import InitialDeviation, Outcome, PoseIncrement, SensorConfig, Sim, SimConfig

PAPER_MAE_DEG = {"Q1": 2.25, "Q2": 2.34, "Q3": 2.46}
PAPER_WORST_DEG = 8.73
PAPER_MU = {"Q1": 0.3889, "Q2": 0.4122, "Q3": 0.3947}
THETA_RANGE_DEG = (20.0, 60.0)
# measured (docs/estimation.md): Q2's short pegs (l = 25 mm) put the peg disc on the hole plate
# at a plate tilt ≈ 52.5° (θ ≈ 50° plus the rock), and below ≈ 23° the rock jams (measured)
SUPPORTED_RANGE_DEG = {"Q1": (20.0, 60.0), "Q2": (24.0, 50.0), "Q3": (20.0, 60.0)}
N_CALIBRATION = 20
TOLERANCE_MM = 0.01
# hole ring boxes: with the scene's default 24 the two N2 edge contacts land on facets whose
# straight edges tilt their normals away from the round hole's (measured: μ* 0.356 for μ 0.41 on
# Q2, θ bias up to 1.4°); 96 makes the rim round enough for the statics (docs/estimation.md)
N_SEGMENTS = 96


@dataclass(frozen=True)
class PressProtocol:
    """How a trial presses, rocks and samples.

    Attributes:
        press_N: straight-down press in {p̄} (the wanted reading f_z) [N].
        rock_rate_rad_s: rotation rate about Y_p̄ during the rock (> 0: θ grows) [rad/s].
        gap_m: start height of the hull pegs above their constrained pose [m].
        settle_s: press time before the rock starts [s].
        rock_s: rock duration [s]; the window is its last ``window_s``.
        window_s: sampling window [s].
        damping_lin: admittance damping on translations [N·s/m].
        max_vel_lin: admittance velocity limit on translations during the rock [m/s].
        approach_vel_m_s: the same limit while approaching and settling [m/s].
    """

    press_N: float = 10.0
    rock_rate_rad_s: float = 0.1
    gap_m: float = 0.0005
    settle_s: float = 0.6
    rock_s: float = 0.5
    window_s: float = 0.3
    damping_lin: float = 1500.0
    max_vel_lin: float = 0.006
    approach_vel_m_s: float = 0.002

    def __post_init__(self) -> None:
        for name in ("press_N", "gap_m", "settle_s", "rock_s", "window_s", "damping_lin"):
            check_positive(name, getattr(self, name))
        check_positive("max_vel_lin", self.max_vel_lin)
        check_positive("approach_vel_m_s", self.approach_vel_m_s)
        if not math.isfinite(self.rock_rate_rad_s) or abs(self.rock_rate_rad_s) > 0.5:
            raise ConfigError(
                f"rock_rate_rad_s: expected |value| <= 0.5 rad/s, got {self.rock_rate_rad_s!r}"
            )
        if self.window_s > self.rock_s:
            raise ConfigError(
                f"window_s: expected a value <= rock_s ({self.rock_s}), got {self.window_s!r}"
            )

    @property
    def sense(self) -> int:
        """The statics' impending-rotation sense the rock produces."""
        return 1 if self.rock_rate_rad_s >= 0.0 else -1


def geometry_of(peg_set: PegHoleSet) -> PegHoleGeometry:
    """The estimator's view of a set: the contacting pair's r, R, l."""
    return PegHoleGeometry.from_diameters(
        peg_set.peg_diameter_mm / 1e3, peg_set.hole_diameter_mm / 1e3, peg_set.peg_length_m
    )


_SIM_CACHE: dict[str, Sim] = {}


def _sim_for(spec: dict[str, Any]) -> Sim:
    nominal = peg_set = load_set(spec["set"])
    if spec.get("friction") is not None:
        peg_set = peg_set.replace(friction=float(spec["friction"]))
    peg_set = peg_set.replace(
        peg_diameter_mm=float(spec["peg_diameter_mm"]),
        hole_diameter_mm=float(spec["hole_diameter_mm"]),
    )
    sensor = SensorConfig() if spec["noise"] else SensorConfig.ideal()
    key = json.dumps(
        [
            spec["set"],
            spec.get("friction"),
            spec["peg_diameter_mm"],
            spec["hole_diameter_mm"],
            spec["noise"],
            spec["drive"],
        ]
    )
    sim = _SIM_CACHE.get(key)
    if sim is None:
        _SIM_CACHE.clear()  # one at a time: every trial has its own perturbed geometry
        # the contact model of the nominal part: an instance drawn within the tolerance is
        # the same cell's part, so the numerics must not change with it (PhysicsOptions.for_set
        # on the drawn diameters would pick stiffer options for every instance under 0.03 mm
        # of clearance — half of Q1's and Q3's ±0.01 mm draws — and move their estimates)
        nominal_physics = PhysicsOptions.for_set(nominal)
        sim = Sim(
            peg_set,
            SceneConfig(
                drive=spec["drive"],
                n_segments=int(spec.get("n_segments", N_SEGMENTS)),
                physics=nominal_physics,
            ),
            SimConfig(time_limit_s=1e6, force_limit_n=50.0),
            sensor,
        )
        _SIM_CACHE[key] = sim
    return sim


def _beta_rad(T_h_pbar: np.ndarray) -> float:
    """Rotation of {p̄} about Y relative to the hole axes (R_y(β) convention)."""
    return rot_y_angle_rad(T_h_pbar[:3, :3])


#: a press trial's outcome when it ran its whole protocol (approach, settle, rock, window). The
#: simulator's episode never ends by itself in a press — the trial stops it after the window — so
#: the simulator's own outcome is still ``running`` then (what every row said before).
WINDOW_COMPLETE = "window_complete"


def press_outcome(sim_outcome: Outcome, n_rows: int, n_win: int) -> tuple[str, str]:
    """A press trial's outcome and message: the simulator's typed outcome if its episode ended
    (force limit, instability, ...), ``window_complete`` if the whole window was sampled."""
    if sim_outcome.done:
        return sim_outcome.kind.value, sim_outcome.message
    if n_rows >= n_win:
        return WINDOW_COMPLETE, f"window of {n_win} steps sampled"
    return "window_short", f"{n_rows} of {n_win} window steps sampled"


def trial_row(rec: dict[str, Any]) -> dict[str, Any]:
    """The first columns of an estimation trial's ``trials.csv`` row, from its record.

    Records written before :func:`press_outcome` carry the simulator's ``running``; a record
    without an error ran its whole window, so that reads as ``window_complete``.
    """
    outcome = rec.get("outcome", "")
    if outcome == "running" and "error" not in rec:
        outcome = WINDOW_COMPLETE
    return {
        "id": rec["id"],
        "theta_true_deg": math.degrees(rec["theta_true_rad"]),
        "peg_diameter_mm": rec["peg_diameter_mm"],
        "hole_diameter_mm": rec["hole_diameter_mm"],
        "beta_mean_deg": math.degrees(rec["beta_mean_rad"]),
        "outcome": outcome,
    }


def press_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One placement + press + rock; returns the window (noisy and noise-free) and the truth.

    ``spec`` keys: id, set, friction (or None), peg_diameter_mm, hole_diameter_mm, noise, drive,
    theta_rad, seed, protocol (a :class:`PressProtocol` as a dict).
    """
    proto = PressProtocol(**spec["protocol"])
    sim = _sim_for(spec)
    nominal = load_set(spec["set"])
    geom_nom = geometry_of(nominal)  # the cell only knows the CAD geometry
    th = float(spec["theta_rad"])
    # placement from the statics' predicted constrained pose (nominal geometry), 0.5 mm above
    r, R, ell = geom_nom.peg_radius_m, geom_nom.hole_radius_m, geom_nom.peg_length_m
    s, c = math.sin(th), math.cos(th)
    x0 = ell * s - (R - r * c)
    z0 = ell * c + (r * (1.0 + c * c) - 2.0 * R * c) / s + proto.gap_m
    obs = sim.reset(int(spec["seed"]), InitialDeviation(grasp_tilt_rad=th, start_h_m=(x0, 0.0, z0)))
    dt = sim.dt_s

    def controller(v_lin: float) -> AdmittanceController:
        return AdmittanceController(
            force_tracking_config(
                (0.0, 0.0, proto.press_N, 0.0, 0.0, 0.0),
                damping_lin=proto.damping_lin,
                max_vel_lin=v_lin,
                dt_s=dt,
            )
        )

    # a slow approach (the arm's servo lag turns a fast one into an impact), then a faster
    # translation limit so the press can follow the rock
    adm = controller(proto.approach_vel_m_s)
    adm.reset(obs)
    T_h_world = inv_T(sim.info.T_world_h)
    n_settle = round(proto.settle_s / dt)
    n_rock = round(proto.rock_s / dt)
    n_win = round(proto.window_s / dt)
    rows: list[list[float]] = []
    for k in range(n_settle + n_rock):
        f_obs = obs.wrench_pbar.copy()
        # force control on translations in the current {p̄}; rotation held, then rocked
        v = adm.velocity(f_obs)
        v[3:] = 0.0
        if k == n_settle - 1:
            rock = controller(proto.max_vel_lin)
            rock.reset(obs)
            rock.v = adm.v.copy()
            adm = rock
        if k >= n_settle:
            v[4] = proto.rock_rate_rad_s
        obs = sim.step(PoseIncrement(v * dt))
        if sim.done:
            break
        if k >= n_settle + n_rock - n_win:
            gt = sim.ground_truth()
            beta = _beta_rad(T_h_world @ obs.T_world_pbar)
            beta_true = _beta_rad(gt.T_h_p) - th  # plate tilt minus grasp tilt (check)
            w, wt = obs.wrench_pbar, gt.wrench_true_pbar
            rows.append(
                [
                    w[0],
                    w[1],
                    w[2],
                    w[3],
                    w[4],
                    w[5],
                    wt[0],
                    wt[2],
                    wt[4],
                    beta,
                    _beta_rad(gt.T_h_p),
                    beta_true,
                ]
            )
    outcome, message = press_outcome(sim.outcome, len(rows), n_win)
    out: dict[str, Any] = {
        "kind": spec["kind"],
        "theta_true_rad": th,
        "outcome": outcome,
        "outcome_message": message,
        "peg_diameter_mm": spec["peg_diameter_mm"],
        "hole_diameter_mm": spec["hole_diameter_mm"],
    }
    if len(rows) < n_win:
        out["error"] = f"episode ended before the window: {outcome} ({message})"
        return out
    a = np.asarray(rows)
    # noisy reading rotated from the current {p̄} into hole-aligned axes with the measured β
    f_h = wrench_pbar_from_p(a[:, 0], a[:, 2], a[:, 9])
    ft_h = wrench_pbar_from_p(a[:, 6], a[:, 7], a[:, 9])
    out.update(
        {
            "fx_h": _r(f_h[:, 0]),
            "fz_h": _r(f_h[:, 1]),
            "my": _r(a[:, 4]),
            "fx_h_true": _r(ft_h[:, 0]),
            "fz_h_true": _r(ft_h[:, 1]),
            "my_true": _r(a[:, 8]),
            "beta_mean_rad": float(a[:, 9].mean()),
            "plate_tilt_mean_rad": float(a[:, 10].mean()),
            "fy_mean": float(a[:, 1].mean()),
            "mx_mean": float(a[:, 3].mean()),
            "mz_mean": float(a[:, 5].mean()),
        }
    )
    return out


def _r(x: np.ndarray) -> list[float]:
    return [float(f"{v:.7g}") for v in np.asarray(x, dtype=float)]


def _window(rec: dict[str, Any], true: bool) -> np.ndarray:
    sfx = "_true" if true else ""
    fx = np.asarray(rec["fx_h" + sfx])
    w = np.zeros((fx.size, 6))
    w[:, 0], w[:, 2], w[:, 4] = fx, rec["fz_h" + sfx], rec["my" + sfx]
    return w


def make_specs(
    set_name: str,
    n_trials: int,
    *,
    drive: str,
    noise: bool,
    friction: float | None,
    protocol: PressProtocol,
    seed: int = 0,
    n_calibration: int = N_CALIBRATION,
    theta_range_deg: tuple[float, float] = THETA_RANGE_DEG,
    n_segments: int = N_SEGMENTS,
) -> list[dict[str, Any]]:
    """Calibration specs (known θ, evenly over the range) then estimation specs (θ ~ U(range))."""
    nominal = load_set(set_name)
    rng = np.random.default_rng(seed)
    lo, hi = (math.radians(v) for v in theta_range_deg)
    base = {
        "set": set_name,
        "friction": friction,
        "noise": noise,
        "drive": drive,
        "n_segments": n_segments,
        "protocol": asdict(protocol),
    }
    thetas = [("cal", i, t) for i, t in enumerate(np.linspace(lo, hi, n_calibration))]
    thetas += [("est", i, t) for i, t in enumerate(rng.uniform(lo, hi, n_trials))]
    specs = []
    for kind, i, t in thetas:
        if noise:
            dd, dD = rng.uniform(-TOLERANCE_MM, TOLERANCE_MM, 2)
        else:
            dd = dD = 0.0
        specs.append(
            {
                **base,
                "id": f"{kind}{i:04d}",
                "kind": kind,
                "theta_rad": float(t),
                "seed": int(rng.integers(0, 2**31 - 1)),
                "peg_diameter_mm": round(nominal.peg_diameter_mm + float(dd), 6),
                "hole_diameter_mm": round(nominal.hole_diameter_mm + float(dD), 6),
            }
        )
    return specs


def analyse(
    results: list[dict[str, Any]],
    nominal: PegHoleSet,
    mu_true: float,
    protocol: PressProtocol,
    noise: bool = True,
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """μ*, θ̂ per trial (noisy and noise-free windows), the summary; pure post-processing."""
    geom = geometry_of(nominal)
    sense = protocol.sense
    # what the cell knows of its sensor (datasheet level): the moment bias drift since the tare,
    # declared to the estimator so that σ_θ covers it (the residual sees white noise only)
    t_since_tare_s = protocol.settle_s + protocol.rock_s - 0.5 * protocol.window_s
    bias_std_nm = (
        SensorConfig().bias_walk_std_per_sqrt_s[4] * math.sqrt(t_since_tare_s) if noise else 0.0
    )
    bounds = (math.radians(15.0), math.radians(75.0))
    good = [r for r in results if "error" not in r]
    failed = [r for r in results if "error" in r]
    cal = [r for r in good if r["kind"] == "cal"]
    est = [r for r in good if r["kind"] == "est"]
    summary: dict[str, Any] = {"n_failed_trials": len(failed)}
    mu_est: dict[str, float] = {}
    for tag, true in (("", False), ("_noise_free", True)):
        if len(cal) < 3:
            raise EstimationError(f"calibration: expected >= 3 finished trials, got {len(cal)}")
        W = np.array([_window(r, true).mean(axis=0) for r in cal])
        th = np.array([r["plate_tilt_mean_rad"] for r in cal])
        # the known θ of a calibration sample: the grasp tilt set by the fixture plus the robot's
        # own measured rotation (the plate tilt is ground truth; they agree to the drive's error)
        th_known = np.array([r["theta_true_rad"] + r["beta_mean_rad"] for r in cal])
        fe = estimate_friction(
            CalibrationSamples.from_wrenches(W, th_known), geom, mu0=0.4, sense=sense
        )
        mu_est[tag] = fe.value
        summary["mu_estimate" + tag] = fe.value
        summary["mu_fit_success" + tag] = fe.success
        summary["mu_fit_r2" + tag] = fe.r2
        summary["mu_fit_residual_rms_nm" + tag] = fe.residual_rms_nm
        if true:
            summary["calibration_tilt_drive_error_max_deg"] = float(
                np.degrees(np.max(np.abs(th - th_known)))
            )
    # model vs measured (noise-free window means), true θ and μ, nominal and true geometry
    W_all = np.array([_window(r, True).mean(axis=0) for r in good])
    th_all = np.array([r["plate_tilt_mean_rad"] for r in good])
    r2 = {}
    for wedge in (True, False):
        pred = predict_moment_y_pbar(
            W_all[:, 0], W_all[:, 2], th_all, mu_true, geom, sense=sense, wedge=wedge
        )
        r2["wedge" if wedge else "planar"] = _r2(W_all[:, 4], pred)
    pred0 = predict_moment_y_pbar(W_all[:, 0], W_all[:, 2], th_all, 0.0, geom)
    r2["frictionless"] = _r2(W_all[:, 4], pred0)
    summary["r2_moment_model"] = r2["wedge"]
    summary["r2_moment_model_planar"] = r2["planar"]
    summary["r2_moment_model_frictionless"] = r2["frictionless"]
    rows: list[dict[str, Any]] = []
    for rec in est:
        row = trial_row(rec)
        for tag, true in (("", False), ("_noise_free", True)):
            t0 = time.perf_counter()
            try:
                te = estimate_tilt(
                    _window(rec, true),
                    mu_est[tag],
                    geom,
                    theta_bounds_rad=bounds,
                    sense=sense,
                    moment_bias_std_nm=0.0 if true else bias_std_nm,
                    diameter_tolerance_m=TOLERANCE_MM / 1e3 if noise else 0.0,
                )
            except EstimationError as exc:
                te = _failed_tilt(str(exc))
            dt_ms = (time.perf_counter() - t0) * 1e3
            theta_g = te.theta_rad - rec["beta_mean_rad"]
            th_g_true = rec["theta_true_rad"]
            plate_true = rec["plate_tilt_mean_rad"]
            row.update(
                {
                    "theta_hat_deg" + tag: math.degrees(theta_g),
                    "theta_err_deg" + tag: math.degrees(theta_g - th_g_true),
                    "theta_std_deg" + tag: math.degrees(te.theta_std_rad),
                    "plate_tilt_err_deg" + tag: math.degrees(te.theta_rad - plate_true),
                    "delta_d_hat_mm" + tag: te.delta_d_m * 1e3,
                    "delta_d_err_mm" + tag: (
                        te.delta_d_m
                        - (
                            rec["hole_diameter_mm"] / 2e3
                            - rec["peg_diameter_mm"] / 2e3 * math.cos(plate_true)
                        )
                    )
                    * 1e3,
                    "success" + tag: te.success,
                    "message" + tag: te.message,
                    "estimate_ms" + tag: dt_ms,
                }
            )
        rows.append(row)
    arccos_deg = math.degrees(nominal.jamming_angle_rad)
    summary["arccos_d_over_D_deg"] = arccos_deg
    summary["n_trials"] = len(rows)
    summary["n_calibration"] = len(cal)
    summary["mu_true"] = mu_true
    summary["moment_bias_std_declared_nm"] = bias_std_nm
    for tag in ("", "_noise_free"):
        err = np.abs([r["theta_err_deg" + tag] for r in rows]) if rows else np.array([np.nan])
        dd = np.abs([r["delta_d_err_mm" + tag] for r in rows]) if rows else np.array([np.nan])
        summary["theta_mae_deg" + tag] = float(np.mean(err))
        summary["theta_max_deg" + tag] = float(np.max(err))
        summary["theta_rmse_deg" + tag] = float(np.sqrt(np.mean(err**2)))
        summary["delta_d_mae_mm" + tag] = float(np.mean(dd))
        summary["frac_below_arccos" + tag] = float(np.mean(err < arccos_deg))
        summary["n_failed_estimates" + tag] = int(sum(not r["success" + tag] for r in rows))
        sd = np.array([r["theta_std_deg" + tag] for r in rows]) if rows else np.array([np.nan])
        summary["theta_std_reported_median_deg" + tag] = float(np.nanmedian(sd))
        summary["frac_within_3_sigma" + tag] = float(np.mean(err <= 3.0 * sd))
    return summary, rows


def _failed_tilt(message: str) -> TiltEstimate:
    nan = float("nan")
    return TiltEstimate(nan, nan, nan, nan, 0.0, nan, (), False, message, 0)


def _r2(y: np.ndarray, pred: np.ndarray) -> float:
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    return 1.0 - float(np.sum((y - pred) ** 2)) / ss_tot if ss_tot > 0 else float("nan")


def plot(rows: list[dict[str, Any]], summary: dict[str, Any], title: str, path: Path) -> None:
    """Estimated vs true θ and the error with its ±3σ band (paper Figs. 8–10 style)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(12, 4.6))
    arccos = summary["arccos_d_over_D_deg"]
    lo, hi = summary.get("theta_range_deg", THETA_RANGE_DEG)
    xs = np.array([lo, hi])
    t = np.array([r["theta_true_deg"] for r in rows])
    ax0.plot(xs, xs, "k-", lw=0.8, label="θ̂ = θ")
    ax0.plot(xs, xs + arccos, "r:", lw=1, label=f"± arccos(d/D) = {arccos:.2f}°")
    ax0.plot(xs, xs - arccos, "r:", lw=1)
    ax1.axhline(0.0, color="k", lw=0.8)
    ax1.axhline(arccos, color="r", ls=":", lw=1, label=f"± arccos(d/D) = {arccos:.2f}°")
    ax1.axhline(-arccos, color="r", ls=":", lw=1)
    for tag, name, colour, marker in (
        ("", "sensor noise + ±0.01 mm", "C0", "o"),
        ("_noise_free", "noise-free reading", "C1", "x"),
    ):
        e = np.array([r["theta_hat_deg" + tag] for r in rows])
        err = e - t
        sd = float(np.nanstd(err)) if err.size > 1 else 0.0
        mean = float(np.nanmean(err)) if err.size else 0.0
        lab = f"{name}: MAE {summary['theta_mae_deg' + tag]:.2f}°"
        ax0.plot(t, e, marker, ms=3, color=colour, label=lab, mfc="none" if tag else colour)
        ax1.plot(
            t,
            err,
            marker,
            ms=3,
            color=colour,
            mfc="none" if tag else colour,
            label=f"{name}: σ = {sd:.2f}°, max {summary['theta_max_deg' + tag]:.2f}°",
        )
        ax1.fill_between(
            xs, mean - 3 * sd, mean + 3 * sd, color=colour, alpha=0.15, label=f"{name}: mean ± 3σ"
        )
    ax0.set_xlabel("true grasp tilt θ [deg]")
    ax0.set_ylabel("estimated θ̂ [deg]")
    ax0.set_title(f"{title}: estimated vs true tilt, n = {len(rows)}", fontsize=10)
    ax1.set_xlabel("true grasp tilt θ [deg]")
    ax1.set_ylabel("θ̂ − θ [deg]")
    ax1.set_title(
        f"{title}: error (paper's mean |error| {summary.get('paper_theta_mae_deg')}°)", fontsize=10
    )
    lim = max(arccos * 1.15, float(np.nanmax(np.abs([r["theta_err_deg"] for r in rows]))) * 1.2)
    ax1.set_ylim(-lim, lim)
    for ax in (ax0, ax1):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_outputs(
    out: Path, set_label: str, summary: dict[str, Any], rows: list[dict[str, Any]]
) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").write_text(json_text(summary, indent=2, sort_keys=True) + "\n")
    if rows:
        with (out / "trials.csv").open("w", newline="") as fh:
            wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
            wr.writeheader()
            for r in rows:
                wr.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
        plot(rows, summary, set_label, out / "theta_estimates.png")
    paper = PAPER_MAE_DEG.get(set_label)
    lines = [
        f"# Stage-2 tilt estimation, {set_label}",
        "",
        f"{summary['n_trials']} trials, θ ~ U({summary['theta_range_deg'][0]:.0f}°, "
        f"{summary['theta_range_deg'][1]:.0f}°), drive `{summary.get('drive')}`, "
        f"μ_true = {summary['mu_true']:.4g}.",
        "",
        "| | paper | noise-free reading | sensor noise + ±0.01 mm |",
        "|---|---|---|---|",
        f"| μ* | {PAPER_MU.get(set_label, float('nan')):.4f} (true μ unknown) | "
        f"{summary['mu_estimate_noise_free']:.4f} | {summary['mu_estimate']:.4f} |",
        f"| θ MAE [deg] | {paper if paper is not None else '—'} | "
        f"{summary['theta_mae_deg_noise_free']:.3f} | {summary['theta_mae_deg']:.3f} |",
        f"| θ max error [deg] | {PAPER_WORST_DEG} (worst over Q1–Q3) | "
        f"{summary['theta_max_deg_noise_free']:.3f} | {summary['theta_max_deg']:.3f} |",
        f"| Δd MAE [mm] | — | {summary['delta_d_mae_mm_noise_free']:.4f} | "
        f"{summary['delta_d_mae_mm']:.4f} |",
        f"| below arccos(d/D) = {summary['arccos_d_over_D_deg']:.2f}° | — | "
        f"{100 * summary['frac_below_arccos_noise_free']:.1f} % | "
        f"{100 * summary['frac_below_arccos']:.1f} % |",
        f"| failed estimates | — | {summary['n_failed_estimates_noise_free']} | "
        f"{summary['n_failed_estimates']} |",
        "",
        f"Moment model vs the simulator (noise-free window means, true θ and μ): R² wedge "
        f"{summary['r2_moment_model']:.4f}, planar {summary['r2_moment_model_planar']:.4f}, "
        f"frictionless {summary['r2_moment_model_frictionless']:.4f}.",
        "",
    ]
    (out / "table.md").write_text("\n".join(lines))


#: what one set's run writes in its folder
OUTPUTS = (
    "results.jsonl",
    "settings.json",
    "summary.json",
    "trials.csv",
    "table.md",
    "theta_estimates.png",
)
#: the headline numbers printed at the end
HEADLINE = (
    "n_trials",
    "mu_true",
    "mu_estimate",
    "mu_estimate_noise_free",
    "theta_mae_deg",
    "theta_mae_deg_noise_free",
    "theta_max_deg",
    "delta_d_mae_mm",
    "frac_below_arccos",
    "r2_moment_model",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_force_new_argument(parser)
    add_scheduler_argument(parser)
    add_sets_argument(
        parser, default=None, alias=True, what="several write one folder each, <out>/<set>/"
    )
    parser.add_argument(
        "--trials", type=int, default=180, help="estimation trials per set (default 180)"
    )
    parser.add_argument(
        "--out",
        required=True,
        help="output folder (resumable): the set's, or holding <set>/ for several sets",
    )
    parser.add_argument(
        "--drive", choices=("ur5e", "wrist"), default="ur5e", help="robot drive (default ur5e)"
    )
    parser.add_argument("--processes", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument(
        "--noise",
        choices=("on", "off"),
        default="on",
        help="sensor noise and ±0.01 mm diameters (on) or an ideal sensor and the nominal "
        "geometry (off) (default on)",
    )
    parser.add_argument(
        "--friction",
        type=float,
        default=None,
        help="override the spec's μ, e.g. 0.25 (default: the spec's)",
    )
    parser.add_argument(
        "--calibration",
        type=int,
        default=N_CALIBRATION,
        help=f"calibration trials per set, at least {MIN_FRICTION_SAMPLES} "
        f"(default {N_CALIBRATION}, as in the paper)",
    )
    parser.add_argument(
        "--seed", type=int, default=0, help="seed of the tilts, tolerances, noise (default 0)"
    )
    parser.add_argument(
        "--segments",
        type=int,
        default=N_SEGMENTS,
        help=f"boxes per hole ring in the simulated scene, 8 to 256 (default {N_SEGMENTS})",
    )
    parser.add_argument(
        "--theta-range",
        type=float,
        nargs=2,
        default=None,
        metavar=("LO", "HI"),
        help="tilt range [deg] (default: the set's supported range)",
    )
    parser.add_argument(
        "--press",
        type=float,
        default=PressProtocol.press_N,
        help=f"straight-down press in {{p̄}} [N] (default {PressProtocol.press_N:g})",
    )
    parser.add_argument(
        "--rock-rate",
        type=float,
        default=PressProtocol.rock_rate_rad_s,
        help="rotation rate about Y_p̄ during the window [rad/s]; 0 = a static hold "
        f"(default {PressProtocol.rock_rate_rad_s:g})",
    )


def _theta_range(args: argparse.Namespace, nominal: PegHoleSet) -> tuple[float, float]:
    """The tilt range of a set's run: ``--theta-range`` or the set's supported range."""
    rng_deg = (
        tuple(args.theta_range)
        if args.theta_range
        else SUPPORTED_RANGE_DEG.get(nominal.name, THETA_RANGE_DEG)
    )
    if not (0.0 < rng_deg[0] < rng_deg[1] < 80.0):
        raise ConfigError(f"--theta-range: expected 0 < LO < HI < 80 deg, got {rng_deg}")
    return (float(rng_deg[0]), float(rng_deg[1]))


def run(args: argparse.Namespace) -> int:
    """Every set of ``--sets`` in turn, each into its folder (:func:`set_folders`)."""
    from multipih._validate import check_int_min, check_nonneg, check_seed

    # refuse bad arguments, for every set, before anything runs
    check_int_min("--trials", args.trials, 1)
    check_int_min("--calibration", args.calibration, MIN_FRICTION_SAMPLES)  # the μ fit's minimum
    check_int_min("--processes", args.processes, 1)
    check_seed("--seed", args.seed)
    if args.friction is not None:
        check_nonneg("--friction", args.friction)
    check_int_min("--segments", args.segments, 8)
    if args.segments > 256:
        raise ConfigError(f"--segments: expected an int in [8, 256], got {args.segments!r}")
    check_positive("--press", args.press)
    if not (math.isfinite(args.rock_rate) and abs(args.rock_rate) <= 0.5):
        raise ConfigError(f"--rock-rate: expected |value| <= 0.5 rad/s, got {args.rock_rate!r}")
    folders = set_folders("--sets", sets_of(args), args.out)
    for set_name, _ in folders:
        _theta_range(args, load_set(set_name))
    out = run_sets(args, folders, _run_set, OUTPUTS, "table.md")
    print(json_text(out, indent=2))
    return 0


def _run_set(args: argparse.Namespace) -> dict[str, Any]:
    """One set's run (``args.set``, ``args.out``); returns its headline numbers."""
    protocol = PressProtocol(press_N=args.press, rock_rate_rad_s=args.rock_rate)
    nominal = load_set(args.set)
    mu_true = float(args.friction) if args.friction is not None else nominal.friction
    noise = args.noise == "on"
    rng_deg = _theta_range(args, nominal)
    specs = make_specs(
        args.set,
        args.trials,
        drive=args.drive,
        noise=noise,
        friction=args.friction,
        protocol=protocol,
        seed=args.seed,
        n_calibration=args.calibration,
        theta_range_deg=rng_deg,
        n_segments=args.segments,
    )
    out = Path(args.out)
    t0 = time.perf_counter()
    results = run_trials(
        press_trial,
        specs,
        out,
        processes=args.processes,
        scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
        # the progress counts both kinds of trial: say so
        label=f"estimation {nominal.name} ({args.calibration} calibration + {args.trials} trials)",
        settings={"experiment": "estimation", **settings_from_args(args)},
        force_new=getattr(args, "force_new", False),
    )
    summary, rows = analyse(results, nominal, mu_true, protocol, noise=noise)
    summary.update(
        {
            "set": nominal.name,
            "drive": args.drive,
            "noise": noise,
            "protocol": asdict(protocol),
            "theta_range_deg": list(rng_deg),
            "n_segments": args.segments,
            "wall_s_this_run": time.perf_counter() - t0,
            "paper_theta_mae_deg": PAPER_MAE_DEG.get(nominal.name),
            "paper_theta_worst_deg": PAPER_WORST_DEG,
        }
    )
    write_outputs(out, nominal.name, summary, rows)
    return {k: summary[k] for k in HEADLINE}
