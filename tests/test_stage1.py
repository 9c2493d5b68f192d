"""Stage 1: the contact adjustment controller on a small generated set, and its scoring."""

from __future__ import annotations

import math

import numpy as np
import pytest

from multipih.control.contact_adjustment import (
    ContactAdjustmentConfig,
    ContactAdjustmentController,
    Phase,
    pivot_increment,
)
from multipih.exceptions import ConfigError, SpecError
from multipih.experiment.stage1 import (
    Stage1Criteria,
    _hull_contacts,
    check_truth,
    out_of_plane_angles_rad,
    summarise,
)
from multipih.geometry import PegHoleSet
from multipih.geometry.transforms import make_T, rotx, roty, rotz, so3_exp
from multipih.model import SceneConfig
from multipih.scenario import CellBelief
from multipih.scenario import start_position_h_m as start_from_belief
from multipih.sim import InitialDeviation, Observation, SensorConfig, Sim, SimConfig


def start_position_h_m(
    peg_set: PegHoleSet,
    tilt_rad: float,
    rot_x_rad: float,
    rot_z_rad: float,
    gap_m: float,
    inward_m: float = 0.0,
) -> tuple[float, float, float]:
    """The controller tests place the plate from a belief that *is* the truth (zero tolerance
    on the tilt): they test the adjustment from a known landing, not the honest protocol."""
    oop = math.degrees(max(abs(rot_x_rad), abs(rot_z_rad)))
    belief = CellBelief(
        grasp_tilt_deg=math.degrees(tilt_rad),
        tilt_tol_deg=0.0,
        out_of_plane_tol_deg=oop,
        position_tol_mm=inward_m * 1e3,
        yaw_tol_deg=0.0,
        start_gap_mm=gap_m * 1e3,
    )
    return start_from_belief(peg_set, belief)


@pytest.fixture(scope="session")
def tiny_set() -> PegHoleSet:
    """Three pegs, 0.1 mm radial clearance, 20 mm long: small and fast to simulate."""
    return PegHoleSet(
        name="tiny3",
        peg_diameter_mm=9.9,
        hole_diameter_mm=10.1,
        peg_length_mm=20.0,
        hole_depth_mm=24.0,
        layout_mm=((-10.0, 0.0), (10.0, 0.0), (0.0, 15.0)),
        peg_plate_radius_mm=25.0,
        peg_plate_thickness_mm=6.0,
        hole_plate_radius_mm=32.0,
        friction=0.39,
        density_kg_m3=2700.0,
    )


@pytest.fixture(scope="session")
def tiny_sim(tiny_set: PegHoleSet) -> Sim:
    return Sim(tiny_set, SceneConfig(drive="wrist"), SimConfig(time_limit_s=35.0), SensorConfig())


def test_controller_converges_from_a_one_peg_contact(tiny_sim: Sim, tiny_set: PegHoleSet) -> None:
    """θ = 40°, 3° out-of-plane grasp error about X_p: one hull peg lands first; the
    controller declares the constrained state and the truth agrees."""
    th, ex = math.radians(40.0), math.radians(3.0)
    dev = InitialDeviation(
        grasp_tilt_rad=th,
        grasp_rot_x_rad=ex,
        start_h_m=start_position_h_m(tiny_set, th, ex, 0.0, 1e-3),
    )
    ctl = ContactAdjustmentController(ContactAdjustmentConfig(), tiny_sim.info.T_world_h)
    obs = tiny_sim.reset(0, dev)
    ctl.reset(obs)
    pair = tiny_sim.info.pair
    first_contact = None
    while not tiny_sim.done and obs.t_s < 30.0 and not ctl.reached:
        obs = tiny_sim.step(ctl.step(obs))
        if first_contact is None and ctl.phase is not Phase.APPROACH:
            first_contact = _hull_contacts(tiny_sim.ground_truth(with_contacts=True), pair)
    assert first_contact == 1, "the start should put only one hull peg in contact"
    assert ctl.reached, f"not declared; phases {ctl.phase_log}, outcome {tiny_sim.outcome}"
    chk = check_truth(tiny_sim.ground_truth(with_contacts=True), tiny_set, pair, Stage1Criteria())
    assert chk.ok, chk
    assert abs(chk.angle_x_deg) < 0.3 and abs(chk.angle_z_deg) < 0.3
    assert chk.lateral_mm < 0.1
    phases = [p for _, p in ctl.phase_log]
    assert phases[0] == "seat" and "align" in phases, phases


def test_pivot_increment_keeps_the_pivot_where_it_is_told() -> None:
    c = np.array([0.02, -0.01, -0.035])
    v = np.array([1e-3, 0.0, -2e-3, 0.05, 0.0, -0.08])
    dt = 0.002
    d = pivot_increment(c, v, dt)
    T = make_T(so3_exp(d[3:]), d[:3])
    c_new = T[:3, :3] @ c + T[:3, 3]
    np.testing.assert_allclose(c_new, c + v[:3] * dt, atol=1e-15)
    np.testing.assert_allclose(d[3:], v[3:] * dt)


def test_out_of_plane_angles_invert_the_grasp_error_order() -> None:
    b, a, c = 0.7, -0.04, 0.03
    got = out_of_plane_angles_rad(roty(b) @ rotx(a) @ rotz(c))
    np.testing.assert_allclose(got, (b, a, c), atol=1e-12)


def test_start_puts_the_lowest_hull_rim_point_at_the_gap(tiny_set: PegHoleSet) -> None:
    th = math.radians(30.0)
    x0, y0, z0 = start_position_h_m(tiny_set, th, 0.0, 0.0, 1e-3)
    l, r, R = tiny_set.peg_length_m, tiny_set.peg_radius_m, tiny_set.hole_radius_m
    assert x0 == pytest.approx(l * math.sin(th) - (R - r * math.cos(th)))
    assert y0 == 0.0
    # aligned pegs: the lowest rim point is r·sin θ below the tip centre
    assert z0 == pytest.approx(l * math.cos(th) + r * math.sin(th) + 1e-3, abs=1e-7)
    # the inward aim moves only X, by exactly the bias
    xi, yi, zi = start_position_h_m(tiny_set, th, 0.0, 0.0, 1e-3, inward_m=1e-3)
    assert (xi, yi, zi) == pytest.approx((x0 - 1e-3, y0, z0))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"pivot": "tip"}, "pivot: expected one of"),
        ({"press_down_n": 0.5}, "contact_force_n: expected a value < press_down_n"),
        ({"press_out_n": -1.0}, r"press_out_n: expected a value in \[0.0, 30.0\]"),
        ({"hold_s": 0.0}, "hold_s: expected a value > 0"),
        ({"damping_lin_ns_m": 1e5}, r"\(D/M\)·dt"),
    ],
)
def test_bad_controller_config_names_the_field(kwargs: dict, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        ContactAdjustmentConfig(**kwargs)


def test_controller_refuses_a_bad_hole_frame() -> None:
    with pytest.raises(ConfigError, match="T_world_h"):
        ContactAdjustmentController(ContactAdjustmentConfig(), np.eye(3))


def test_summary_counts_false_reached_separately() -> None:
    results = [
        {
            "reason": "ok",
            "declared": True,
            "t_reached_s": 3.0,
            "peak_force_n": 9.0,
            "final": {"ok": True},
        },
        {
            "reason": "ok",
            "declared": True,
            "t_reached_s": 5.0,
            "peak_force_n": 7.0,
            "final": {"ok": True},
        },
        {
            "reason": "false_reached",
            "declared": True,
            "t_reached_s": 4.0,
            "peak_force_n": 8.0,
            "final": {"ok": False},
        },
        {
            "reason": "not_declared",
            "declared": False,
            "t_reached_s": None,
            "peak_force_n": 6.0,
            "final": {"ok": False},
        },
    ]
    s = summarise(results)
    assert s["n_trials"] == 4
    assert s["success_rate"] == 0.5
    assert s["false_reached_rate"] == 0.25
    assert s["declaration_agreement_rate"] == 0.75
    assert s["time_mean_s"] == 4.0 and s["time_min_s"] == 3.0
    assert s["peak_force_n"] == 9.0


def _run_synthetic(ctl: ContactAdjustmentController, reading, t_end: float) -> None:
    """Step the controller against a scripted reading (no simulator)."""
    _run_integrated(ctl, lambda c, _x: reading(c), t_end)


def _pressed(ctl: ContactAdjustmentController) -> np.ndarray:
    """The wanted press without the probe offset."""
    return np.array([-ctl.press_out_n, 0.0, ctl.config.press_down_n, 0.0, 0.0, 0.0])


def test_probe_declares_against_a_contact_that_holds() -> None:
    """A contact that supplies whatever is pushed (reading = wanted, probe offsets included)
    passes the seat, align and probe phases and is declared after one full probe cycle."""
    cfg = ContactAdjustmentConfig()
    ctl = ContactAdjustmentController(cfg, np.eye(4))
    _run_synthetic(
        ctl, lambda c: c.wrench_wanted if c.phase is not Phase.APPROACH else _pressed(c), 12.0
    )
    assert ctl.reached, ctl.phase_log
    phases = [p for _, p in ctl.phase_log]
    assert phases == ["seat", "align", "probe", "reached"]
    t_probe = ctl.phase_log[2][0]
    period = 2 * cfg.probe_s + cfg.probe_settle_s
    assert ctl.t_reached_s == pytest.approx(t_probe + 3 * period, abs=3 * cfg.dt_s)
    # one period of lag at each offset step is all that moves
    free_rot = cfg.probe_s * cfg.probe_moment_nm / cfg.damping_rot_probe_nms_rad
    free_y = cfg.probe_s * cfg.probe_force_n / cfg.damping_lin_ns_m
    limits = 0.1 * cfg.probe_max_fraction * np.array([free_rot, free_rot, free_y])
    assert np.all(ctl.probe_excursions < limits)
    assert np.all(np.abs(ctl.probe_drift) < limits)


def test_probe_gives_up_at_the_first_axis_that_yields() -> None:
    """In the probe phase the reading ignores the offset (free motion): the first probed
    axis fails and the controller returns to the align phase without finishing the cycle."""
    cfg = ContactAdjustmentConfig()
    ctl = ContactAdjustmentController(cfg, np.eye(4))

    def reading(c: ContactAdjustmentController) -> np.ndarray:
        return _pressed(c) if c.phase in (Phase.APPROACH, Phase.PROBE) else c.wrench_wanted

    _run_synthetic(ctl, reading, 8.0)
    assert not ctl.reached
    log = ctl.phase_log
    i = [p for _, p in log].index("probe")
    assert log[i + 1][1] == "align"
    period = 2 * cfg.probe_s + cfg.probe_settle_s
    assert log[i + 1][0] - log[i][0] == pytest.approx(period, abs=3 * cfg.dt_s)
    free = cfg.probe_s * cfg.probe_moment_nm / cfg.damping_rot_probe_nms_rad
    assert ctl.probe_excursions[0] == pytest.approx(free, rel=0.05)


def test_probe_admittance_keeps_the_discrete_update_stable() -> None:
    cfg = ContactAdjustmentConfig(damping_rot_probe_nms_rad=20.0)
    adm = cfg.admittance(probe=True)
    assert adm.damping[3] == 20.0 and adm.damping[5] == 20.0
    assert adm.mass[3] >= 20.0 * cfg.dt_s
    assert cfg.admittance().damping[3] == cfg.damping_rot_nms_rad
    with pytest.raises(ConfigError, match="decl_filter_tau_s"):
        ContactAdjustmentConfig(decl_filter_tau_s=-0.1)
    with pytest.raises(ConfigError, match="probe_max_drift_rad"):
        ContactAdjustmentConfig(probe_max_drift_rad=-1.0)


def _run_integrated(ctl: ContactAdjustmentController, reading, t_end: float) -> np.ndarray:
    """Step the controller against a scripted reading (no simulator) that also sees the
    commanded motion so far (the sum of the increments, small-angle); returns that sum."""
    dt = ctl.config.dt_s
    T = np.eye(4)
    x = np.zeros(6)
    for k in range(round(t_end / dt)):
        obs = Observation(
            t_s=k * dt,
            wrench_pbar=np.asarray(reading(ctl, x), dtype=float),
            T_world_flange=T,
            T_world_pbar=T,
            q=np.zeros(6),
            qd=np.zeros(6),
        )
        x = x + ctl.step(obs).delta_pbar
        if ctl.reached:
            break
    return x


def test_push_grows_while_a_small_residual_persists_and_decays_against_a_stiff_contact() -> None:
    """A roll residual of 3 mN·m that does not go away (a plate creeping against friction)
    builds the push to its bound; once a stiff contact holds the roll, the push falls back,
    the probe starts and the state is declared."""
    cfg = ContactAdjustmentConfig(push_tau_s=0.25)
    ctl = ContactAdjustmentController(cfg, np.eye(4))
    t_stiff = 6.0
    k_rot = 50.0  # N·m/rad
    x_at: dict[str, np.ndarray] = {}
    pushes: list[float] = []

    def reading(c: ContactAdjustmentController, x: np.ndarray) -> np.ndarray:
        w = c.wrench_wanted if c.phase is not Phase.APPROACH else _pressed(c)
        t = len(pushes) * cfg.dt_s
        pushes.append(float(c.push[3]))
        if c.phase is Phase.ALIGN and t < t_stiff:
            w = w.copy()
            w[3] += 0.003
            x_at["creep"] = x.copy()
        elif t >= t_stiff:
            # the contact supplies the press and the probe offsets and resists further roll
            w = c.wrench_wanted.copy()
            w[3] -= k_rot * (x[3] - x_at["creep"][3])
        return w

    _run_integrated(ctl, reading, 20.0)
    before = pushes[: round(t_stiff / cfg.dt_s)]
    assert max(before) == pytest.approx(cfg.push_max_nm), "the push should reach its bound"
    assert ctl.reached, ctl.phase_log
    t_probe = next(t for t, p in ctl.phase_log if p == "probe")
    assert t_probe > t_stiff
    assert abs(pushes[round(t_probe / cfg.dt_s)]) <= cfg.push_quiet * cfg.push_max_nm + 1e-12


def test_push_is_bounded_per_axis_and_off_at_zero_tau() -> None:
    cfg = ContactAdjustmentConfig(push_tau_s=0.0)
    ctl = ContactAdjustmentController(cfg, np.eye(4))

    def reading(c: ContactAdjustmentController, x: np.ndarray) -> np.ndarray:
        w = c.wrench_wanted.copy() if c.phase is not Phase.APPROACH else _pressed(c)
        if c.phase is Phase.ALIGN:
            w[1] += 0.5
        return w

    _run_integrated(ctl, reading, 4.0)
    assert np.all(ctl.push == 0.0)
    ctl = ContactAdjustmentController(ContactAdjustmentConfig(push_tau_s=0.1), np.eye(4))
    _run_integrated(ctl, reading, 4.0)
    assert ctl.push[1] == pytest.approx(ctl.config.push_max_n)
    assert ctl.push[[2, 4]].tolist() == [0.0, 0.0]  # no push on the press and the tilt
    assert abs(ctl.push[0]) < 0.05  # the scripted reading lags the outward ramp by a period
    with pytest.raises(ConfigError, match="push_tau_s"):
        ContactAdjustmentConfig(push_tau_s=-1.0)


def test_yaw_probe_has_its_own_amplitude() -> None:
    cfg = ContactAdjustmentConfig(probe_moment_yaw_nm=0.008)
    ctl = ContactAdjustmentController(cfg, np.eye(4))
    seen = {3: 0.0, 5: 0.0}

    def reading(c: ContactAdjustmentController, x: np.ndarray) -> np.ndarray:
        if c.phase is Phase.PROBE:
            off = c.wrench_wanted - _pressed(c)
            for i in seen:
                seen[i] = max(seen[i], abs(float(off[i])))
        return c.wrench_wanted if c.phase is not Phase.APPROACH else _pressed(c)

    _run_integrated(ctl, reading, 12.0)
    assert ctl.reached
    assert seen[3] == pytest.approx(cfg.probe_moment_nm)
    assert seen[5] == pytest.approx(0.008)
    same = ContactAdjustmentConfig(probe_moment_yaw_nm=None)
    assert same.probe_moment_yaw_nm == same.probe_moment_nm


def test_reaim_lifts_and_moves_across_by_the_offset_the_seat_roll_predicts() -> None:
    """The seat rolls the plate by ω about the pivot c (the nominal hole frame, 40 mm below
    {p̄}); the tips are then ω × c aside of the nominal holes. The controller lifts, moves
    across by exactly that (across the hole axis), approaches again and seats once more."""
    cfg = ContactAdjustmentConfig(reaim_min_m=2e-4)
    T_world_h = make_T(np.eye(3), np.array([0.0, 0.0, -0.04]))
    ctl = ContactAdjustmentController(cfg, T_world_h)
    omega: dict[str, np.ndarray] = {}
    moved = np.zeros(6)
    state = {"t": 0.0}

    def reading(c: ContactAdjustmentController, x: np.ndarray) -> np.ndarray:
        nonlocal moved
        state["t"] += cfg.dt_s
        if c.phase is Phase.LIFT:
            moved = x - omega["x_end"]
            return np.zeros(6)
        w = c.wrench_wanted.copy() if c.phase is not Phase.APPROACH else _pressed(c)
        if c.phase is Phase.SEAT and not c.reaimed:
            if state["t"] < 1.0:
                w[3] += 0.03  # one peg loaded: the seat rolls
            omega["x_end"] = x.copy()
        return w

    _run_integrated(ctl, reading, 8.0)
    phases = [p for _, p in ctl.phase_log]
    assert phases[:5] == ["seat", "lift", "approach", "seat", "align"], phases
    assert phases.count("lift") == 1
    w_roll = omega["x_end"][3]
    assert w_roll > 5e-3
    expected = np.cross([w_roll, 0.0, 0.0], [0.0, 0.0, -0.04])
    assert ctl.reaim_shift_pbar_m == pytest.approx(expected, abs=2e-6)
    lift = cfg.lift_clear_m  # the scripted pose never descends
    assert moved[:3] == pytest.approx(expected + np.array([0.0, 0.0, lift]), abs=2e-5)
    assert np.allclose(moved[3:], 0.0)


def test_peg_plate_height_in_the_constrained_state() -> None:
    """The shipped sets clear the hole plate over the tilt range stage 2 supports; Q2 with its
    first peg plate (42 mm) met it from ~55°: the constrained state did not exist there."""
    import dataclasses

    from multipih.experiment.stage1 import check_tilt_range
    from multipih.geometry import load_set
    from multipih.geometry.derived import peg_plate_height_m, peg_plate_overhang_m

    for name in ("Q1", "Q2", "Q3"):
        s = load_set(name)
        h = [peg_plate_height_m(s, math.radians(t)) for t in np.linspace(20.0, 60.0, 41)]
        assert min(h) > 2e-3, (name, min(h))
    q2 = load_set("Q2")
    old = dataclasses.replace(q2, peg_plate_radius_mm=42.0)
    assert peg_plate_height_m(old, math.radians(58.0)) < 0.0
    with pytest.raises(ConfigError, match="tilt_deg"):
        check_tilt_range(old, (20.0, 60.0))
    # by hand at 60°: l cos θ − (d − r) sin θ − 2 (R − r cos θ) cos θ / sin θ
    th = math.radians(60.0)
    d, r, R, l = peg_plate_overhang_m(q2), q2.peg_radius_m, q2.hole_radius_m, q2.peg_length_m
    by_hand = l * 0.5 - (d - r) * math.sin(th) - 2 * (R - r * 0.5) * 0.5 / math.sin(th)
    assert peg_plate_height_m(q2, th) == pytest.approx(by_hand)
    with pytest.raises(SpecError, match="tilt_rad"):
        peg_plate_height_m(q2, 0.0)
