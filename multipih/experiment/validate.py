"""``multipih validate-sim``: the physics self-check to run after changing geometry or settings.

Checks (each measured from the simulator state, with an ideal sensor so the physics is judged,
not the noise model):

1. aligned insertion at 5 mm/s (lateral admittance, rotations held) reaches full depth;
2. a 3° and a 10° grasp tilt, pressed down with 5 N, stay out: the hull pegs enter < 5 mm
   (blind holes). Through holes in a thin board (``through_holes``, e.g. THT4) let a tilted
   lead through up to a much larger angle, so there the check is the geometry's both ways
   (:func:`tilt_checks`): at 3° the hull leads pass through the board (depth > h) when
   d cos θ + h sin θ plus the layout's stretch stays within D, and at the first whole degree
   at which a lead wedges in the board's upper half ((D − d cos θ) / sin θ ≤ h/2) they stay in
   the board (depth < h);
3. the deepest penetration over all runs stays <= 1/3 of the radial clearance;
4. the apparent friction |f_z| / |f_x| while the pegs slide down pressed on the walls with 5 N
   is within ±5 % of the spec's μ (through holes: from just below the board, slower, so the
   leads stay in the board and the body off it);
5. a static two-peg press at 20° and 30° (5 N down, 15 N outward): the F/T reading equals the
   sum of the contact forces on the peg plate within 1 %, and its moment about O_p̄ (the point
   the reading is expressed about, in {p̄}) equals the contact forces' moment about O_p̄ within
   1 % — stage 2 estimates the tilt from m_y, so the moment must be right, not only the force;
6. the drive's kinematics (Pinocchio for the UR5e) agree with MuJoCo's;
7. steps per second over the runs.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from multipih.control.admittance import AdmittanceController, force_tracking_config
from multipih.geometry import PegHoleSet, equivalent_plane
from multipih.geometry.transforms import inv_T
from multipih.model import PhysicsOptions, SceneConfig
from multipih.model import scene as sc
from multipih.sim import InitialDeviation, Observation, PoseIncrement, SensorConfig, Sim, SimConfig


@dataclass
class CheckRow:
    name: str
    value: str
    limit: str
    passed: bool


@dataclass
class ValidationReport:
    set_name: str
    drive: str
    rows: list[CheckRow] = field(default_factory=list)
    figures: dict[str, object] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(r.passed for r in self.rows)

    def table(self) -> str:
        w = max(len(r.name) for r in self.rows) if self.rows else 10
        lines = [f"validate-sim  set={self.set_name}  drive={self.drive}", ""]
        lines.append(f"{'check':<{w}}  {'measured':>22}  {'limit':>22}  result")
        for r in self.rows:
            lines.append(
                f"{r.name:<{w}}  {r.value:>22}  {r.limit:>22}  {'pass' if r.passed else 'FAIL'}"
            )
        lines.append("")
        lines.append("PASSED" if self.passed else "FAILED")
        return "\n".join(lines)


class _Runner:
    """Runs the short scripted episodes and keeps the statistics."""

    def __init__(self, sim: Sim) -> None:
        self.sim = sim
        self.max_pen = 0.0
        self.pen_by_run: list[float] = []
        self.steps = 0
        self.wall = 0.0

    def run(
        self,
        deviation: InitialDeviation,
        controller: AdmittanceController,
        duration_s: float,
        extra: Callable[[Observation], np.ndarray] | None = None,
        every: Callable[[Observation], None] | None = None,
        rot_free: bool = False,
    ) -> Observation:
        sim = self.sim
        obs = sim.reset(0, deviation)
        controller.reset(obs)
        n = round(duration_s / sim.dt_s)
        pen = 0.0
        t0 = time.perf_counter()
        for _ in range(n):
            v = controller.velocity(obs.wrench_pbar)
            if not rot_free:
                v[3:] = 0.0
            delta = v * sim.dt_s
            if extra is not None:
                delta = delta + extra(obs)
            obs = sim.step(PoseIncrement(delta))
            self.steps += 1
            pen = max(pen, sim._max_penetration())
            if every is not None:
                every(obs)
            if sim.done:
                break
        self.wall += time.perf_counter() - t0
        self.pen_by_run.append(pen)
        self.max_pen = max(self.max_pen, pen)
        return obs


@dataclass(frozen=True)
class TiltCheck:
    """One grasp tilt of check 2 and what the geometry says it does.

    Attributes:
        deg: the tilt [deg].
        passes: ``True``: the hull pegs must get deeper than ``limit_m`` (through the board);
            ``False``: they must stay above it.
        limit_m: that depth [m].
    """

    deg: float
    passes: bool
    limit_m: float


def tilt_checks(peg_set: PegHoleSet) -> list[TiltCheck]:
    """Check 2's tilts: blind holes 3° and 10°, staying above 5 mm; through holes (a board of
    thickness h) 3° passing through where the geometry lets it and the first whole degree at
    which a lead wedges in the board's upper half, staying in the board."""
    if not peg_set.through_holes:
        return [TiltCheck(3.0, False, 0.005), TiltCheck(10.0, False, 0.005)]
    d, D, h = (2.0 * peg_set.peg_radius_m, 2.0 * peg_set.hole_radius_m, peg_set.hole_depth_m)
    ep_x = np.abs(equivalent_plane(peg_set).layout_p_m(peg_set)[:, 0]).max()
    out = []
    th = math.radians(3.0)
    # the lead's width across the board, and how far the tilt stretches the pattern (x / cos θ)
    if d * math.cos(th) + h * math.sin(th) + ep_x * (1.0 / math.cos(th) - 1.0) <= D:
        out.append(TiltCheck(3.0, True, h))
    for deg in range(1, 80):
        th = math.radians(deg)
        if (D - d * math.cos(th)) / math.sin(th) <= h / 2:
            out.append(TiltCheck(float(deg), False, h))
            break
    return out


def _adm(
    dt: float, wrench_des: tuple[float, ...], d_lin: float = 500.0, v_lin: float = 0.001
) -> AdmittanceController:
    """Force tracking on translations (K = 0), approaching contact at most at ``v_lin``.

    The approach speed bounds the impact: a soft contact penetrates about v x 4 ms on impact
    (2 mm/s gave ~10 µm on Q3's rim edges, 1 mm/s ~5 µm; a static 15 N press ~4 µm).
    """
    return AdmittanceController(
        force_tracking_config(wrench_des, damping_lin=d_lin, max_vel_lin=v_lin, dt_s=dt)
    )


def _contact_wrench_pbar(sim: Sim) -> np.ndarray:
    """Sum of contact forces on the peg plate, in {p̄} about O_p̄ (ground truth)."""
    m, d = sim.model, sim.data
    plate_geoms = {int(g) for g in np.flatnonzero(m.geom_bodyid == sim._bid_plate)}
    f6 = np.zeros(6)
    total_f = np.zeros(3)
    total_m = np.zeros(3)
    T_world_pbar = np.eye(4)
    sid = int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, sc.PBAR_SITE))
    T_world_pbar[:3, :3] = d.site_xmat[sid].reshape(3, 3)
    T_world_pbar[:3, 3] = d.site_xpos[sid]
    o = T_world_pbar[:3, 3]
    for i in range(d.ncon):
        c = d.contact[i]
        if c.geom1 in plate_geoms:
            sign = -1.0
        elif c.geom2 in plate_geoms:
            sign = 1.0
        else:
            continue
        mujoco.mj_contactForce(m, d, i, f6)
        frame = np.asarray(c.frame).reshape(3, 3)
        f_world = sign * (frame.T @ f6[:3])
        total_f += f_world
        total_m += np.cross(np.asarray(c.pos) - o, f_world)
    R = T_world_pbar[:3, :3]
    return np.concatenate([R.T @ total_f, R.T @ total_m])


def validate(
    peg_set: PegHoleSet,
    drive: str = "ur5e",
    n_segments: int = 24,
    physics: PhysicsOptions | None = None,
) -> ValidationReport:
    """Run every check; returns the report (``report.passed``). ``physics``: the options to
    judge (default: the part's own, :meth:`PhysicsOptions.for_set`)."""
    sim = Sim(
        peg_set,
        SceneConfig(drive=drive, n_segments=n_segments, physics=physics),
        SimConfig(time_limit_s=1e6, force_limit_n=200.0),
        SensorConfig.ideal(),
    )
    dt = sim.dt_s
    run = _Runner(sim)
    rep = ValidationReport(peg_set.name, drive)
    l = peg_set.peg_length_m
    clearance_m = peg_set.radial_clearance_mm / 1000.0
    pair = list(sim.info.pair)

    # 1. aligned insertion at 5 mm/s
    adm = _adm(dt, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    down = np.array([0.0, 0.0, -0.005 * dt, 0.0, 0.0, 0.0])
    run.run(
        InitialDeviation(start_h_m=(0.0, 0.0, l + 0.002)),
        adm,
        (l + 0.004) / 0.005,
        extra=lambda o: down,
    )
    depth_aligned = float(sim.ground_truth().peg_depth_m.min())
    ok = sim.outcome.success
    rep.rows.append(
        CheckRow(
            "aligned insertion depth [mm]",
            f"{depth_aligned * 1e3:.2f}",
            f">= {l * 1e3 - 0.2:.1f}",
            ok,
        )
    )

    # 2. tilted grasps pressed down with 5 N
    tilt_depth = {}
    for chk in tilt_checks(peg_set):
        deg = chk.deg
        th = math.radians(deg)
        adm = _adm(dt, (0.0, 0.0, 5.0, 0.0, 0.0, 0.0))
        # tips centred over their holes, 1 mm above the plate
        start = (
            l * math.sin(th),
            0.0,
            l * math.cos(th) + peg_set.peg_radius_m * math.sin(th) + 0.001,
        )
        run.run(InitialDeviation(grasp_tilt_rad=th, start_h_m=start), adm, 5.0)
        hull = sim.ground_truth().peg_depth_m[pair]
        if chk.passes:
            tilt_depth[deg] = float(hull.min())
            limit, ok = f"> {chk.limit_m * 1e3:.1f}", tilt_depth[deg] > chk.limit_m
        else:
            tilt_depth[deg] = float(hull.max())
            limit, ok = f"< {chk.limit_m * 1e3:.1f}", tilt_depth[deg] < chk.limit_m
        rep.rows.append(
            CheckRow(
                f"{deg:.0f}° tilt hull-peg depth [mm]",
                f"{tilt_depth[deg] * 1e3:.2f}",
                limit,
                ok,
            )
        )

    # 4. apparent friction while sliding down pressed on the walls
    mu = peg_set.friction
    adm = _adm(dt, (-5.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    adm_zero_z = np.array([1.0, 1.0, 0.0, 0.0, 0.0, 0.0])
    # blind: from half depth at 2 mm/s; through: from just below the board, slow enough that
    # the body stays 0.3 mm off the board over the 1.2 s
    start_depth = peg_set.hole_depth_m + 1e-4 if peg_set.through_holes else l / 2
    v_slide = min(0.002, (l - start_depth - 3e-4) / 1.2)
    slide = np.array([0.0, 0.0, -v_slide * dt, 0.0, 0.0, 0.0])
    samples: list[np.ndarray] = []
    t_press = 0.6

    def sliding(o: Observation) -> np.ndarray:
        return slide if o.t_s > t_press else np.zeros(6)

    def record(o: Observation) -> None:
        if o.t_s > t_press + 0.2:
            samples.append(sim.ground_truth().wrench_true_pbar.copy())

    class _XOnly(AdmittanceController):
        def velocity(self, wrench: np.ndarray) -> np.ndarray:
            return super().velocity(wrench) * adm_zero_z

    adm_x = _XOnly(adm.config)
    run.run(
        InitialDeviation(start_h_m=(0.0, 0.0, l - start_depth)),
        adm_x,
        t_press + 1.2,
        extra=sliding,
        every=record,
    )
    W = np.array(samples) if samples else np.zeros((1, 6))
    apparent_mu = float(np.mean(np.abs(W[:, 2]))) / max(float(np.mean(np.abs(W[:, 0]))), 1e-9)
    ok = abs(apparent_mu - mu) <= 0.05 * mu and not sim.done
    rep.rows.append(CheckRow("apparent μ sliding", f"{apparent_mu:.4f}", f"{mu:.3f} ± 5 %", ok))

    # 5. static two-peg press at 20° and 30°
    errs = []
    m_errs: list[float] = []  # relative moment error
    m_abs: list[float] = []  # absolute moment error [N·m]
    for deg in (20.0, 30.0):
        th = math.radians(deg)
        adm = _adm(dt, (-15.0, 0.0, 5.0, 0.0, 0.0, 0.0), d_lin=1500.0)
        # tip centres 1.5 mm inward of their holes' centres, 1 mm above the plate
        start_x = l * math.sin(th) - 0.0015
        start_z = l * math.cos(th) + peg_set.peg_radius_m * math.sin(th) + 0.001
        acc: list[tuple[np.ndarray, np.ndarray]] = []

        def rec(o: Observation, acc: list[tuple[np.ndarray, np.ndarray]] = acc) -> None:
            if o.t_s > 2.5:
                acc.append((sim.ground_truth().wrench_true_pbar.copy(), _contact_wrench_pbar(sim)))

        run.run(
            InitialDeviation(grasp_tilt_rad=th, start_h_m=(start_x, 0.0, start_z)),
            adm,
            3.0,
            every=rec,
        )
        if not acc:
            errs.append(float("inf"))
            m_errs.append(float("inf"))
            m_abs.append(float("inf"))
            continue
        reading = np.mean([a for a, _ in acc], axis=0)
        contact = np.mean([b for _, b in acc], axis=0)
        norm_c = max(float(np.linalg.norm(contact[:3])), 1e-9)
        err = float(np.linalg.norm(reading[:3] - contact[:3])) / norm_c
        errs.append(err)
        # both moments are about O_p̄ in {p̄}: the reading's (Sim._to_pbar) and the contacts'
        # (_contact_wrench_pbar)
        m_err = float(np.linalg.norm(reading[3:] - contact[3:]))
        m_abs.append(m_err)
        m_errs.append(m_err / max(float(np.linalg.norm(contact[3:])), 1e-9))
        rep.figures[f"press{deg:.0f}_reading"] = reading.tolist()
        rep.figures[f"press{deg:.0f}_contact"] = contact.tolist()
    press_err = max(errs) * 100.0
    press_m_err = max(m_errs) * 100.0
    press_m_abs = max(m_abs)
    rep.rows.append(
        CheckRow("static press F/T vs contacts [%]", f"{press_err:.3f}", "<= 1.0", press_err <= 1.0)
    )
    rep.rows.append(
        CheckRow(
            "static press moment vs contacts [%]",
            f"{press_m_err:.3f} ({press_m_abs:.1e} N·m)",
            "<= 1.0",
            press_m_err <= 1.0,
        )
    )

    # 3. penetration over everything above
    pen_ok = run.max_pen <= clearance_m / 3.0
    rep.rows.append(
        CheckRow(
            "max penetration [µm]",
            f"{run.max_pen * 1e6:.2f}",
            f"<= {clearance_m * 1e6 / 3:.1f}",
            pen_ok,
        )
    )

    # 6. kinematics
    kin_err, jac_err = kinematics_error(sim)
    rep.rows.append(
        CheckRow("kinematics pose error [m]", f"{kin_err:.2e}", "<= 1e-9", kin_err <= 1e-9)
    )
    if not math.isnan(jac_err):
        rep.rows.append(
            CheckRow("kinematics Jacobian error", f"{jac_err:.2e}", "<= 1e-9", jac_err <= 1e-9)
        )

    # 7. speed
    sps = run.steps / run.wall if run.wall > 0 else 0.0
    rep.rows.append(CheckRow("steps per second", f"{sps:.0f}", "(report)", True))
    rep.figures.update(
        {
            "passed": rep.passed,
            "set": peg_set.name,
            "drive": drive,
            "aligned_depth_mm": depth_aligned * 1e3,
            **{f"tilt{deg:.0f}_depth_mm": v * 1e3 for deg, v in tilt_depth.items()},
            "max_penetration_um": run.max_pen * 1e6,
            "clearance_um": clearance_m * 1e6,
            "apparent_mu": apparent_mu,
            "spec_mu": mu,
            "press_force_error_pct": press_err,
            "press_moment_error_pct": press_m_err,
            "press_moment_error_nm": press_m_abs,
            "kinematics_error_m": kin_err,
            "jacobian_error": jac_err,
            "steps_per_s": sps,
            "real_time_factor": sps * dt,
            # the part's physics (PhysicsOptions.for_set): what a finer step costs shows here
            "physics_timestep_s": sim.model.opt.timestep,
            "solref_timeconst_s": float(sim.setup.scene.physics_options.solref_timeconst_s),
            "solimp_width_m": float(sim.setup.scene.physics_options.solimp_width_m),
        }
    )
    return rep


def kinematics_error(sim: Sim, n: int = 20) -> tuple[float, float]:
    """Max pose error [m, and rad folded in] and Jacobian error of the drive's model vs MuJoCo."""
    m = sim.model
    d = mujoco.MjData(m)
    rng = np.random.default_rng(0)
    q0 = sim.drive.home_q()
    worst, worst_j = 0.0, float("nan")
    jp = np.zeros((3, m.nv))
    jr = np.zeros((3, m.nv))
    for _ in range(n):
        if sim.setup.scene.drive == "wrist":
            q = q0 + np.concatenate([rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.3, 0.3, 3)])
        else:
            q = q0 + rng.uniform(-0.5, 0.5, 6)
        d.qpos[sim._qadr] = q
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        T = np.eye(4)
        T[:3, :3] = d.xmat[sim._bid_flange].reshape(3, 3)
        T[:3, 3] = d.xpos[sim._bid_flange]
        T_model = sim.drive.fk(q)
        E = inv_T(T) @ T_model
        err = max(float(np.linalg.norm(E[:3, 3])), float(np.max(np.abs(E[:3, :3] - np.eye(3)))))
        worst = max(worst, err)
        jac = getattr(sim.drive, "jacobian", None)
        if jac is not None:
            mujoco.mj_jacBody(m, d, jp, jr, sim._bid_flange)
            J_mj = np.vstack([jp[:, sim._dadr], jr[:, sim._dadr]])
            J = np.asarray(jac(q))
            je = float(np.max(np.abs(J - J_mj)))
            worst_j = je if math.isnan(worst_j) else max(worst_j, je)
    return worst, worst_j
