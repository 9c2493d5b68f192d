"""Tests for the stage-3 insertion controller (Algorithm 1) and its baselines A–E."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import replace

import numpy as np
import pytest

from multipih.control.insertion import (
    BRANCH_GMR,
    BRANCH_HOLD,
    BRANCH_IMC,
    BRANCH_SAMPLE,
    BRANCH_TEACHER,
    METHODS,
    InsertionConfig,
    InsertionController,
)
from multipih.exceptions import ConfigError
from multipih.experiment.demonstrations import insertion_config, stage3_start
from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.sim import SensorConfig, Sim, SimConfig
from multipih.sim.types import Observation


class StubRegressor:
    """ω_y = a·f_x, responsibilities from a logistic in m_y (K = 2, S = {0})."""

    def __init__(self, a: float = -0.01) -> None:
        self.a = a
        self.calls = 0

    def predict(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        self.calls += 1
        h0 = 1.0 / (1.0 + math.exp(-50.0 * float(x[2])))
        return np.array([self.a * float(x[0])]), np.array([h0, 1.0 - h0])

    def sample_conditional(self, x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        return self.predict(x)[0] + 0.001 * rng.standard_normal(1)


def _observations(n: int, seed: int = 0) -> list[Observation]:
    rng = np.random.default_rng(seed)
    T = np.eye(4)
    return [
        Observation(
            t_s=0.002 * i,
            wrench_pbar=np.array(
                [rng.normal(), 0.1 * rng.normal(), 5 + rng.normal(), 0.0, 0.05 * rng.normal(), 0.0]
            ),
            T_world_flange=T,
            T_world_pbar=T,
            q=np.zeros(6),
            qd=np.zeros(6),
        )
        for i in range(n)
    ]


def _run(method: str, seed: int = 3, n: int = 200, pivot=(0.0, 0.0, 0.0)):
    obs = _observations(n)
    ctrl = InsertionController(
        InsertionConfig(method=method, seed=seed, pivot_pbar_m=pivot), StubRegressor(), [0]
    )
    ctrl.reset(obs[0])
    deltas = np.array([ctrl.step(o).delta_pbar for o in obs])
    return deltas, ctrl.log


def test_methods_differ_only_in_the_beta_branch():
    runs = {m: _run(m) for m in METHODS}
    ref, _ = runs["A"]
    for m, (d, _) in runs.items():
        others = [0, 1, 2, 3, 5]
        np.testing.assert_array_equal(d[:, others], ref[:, others], err_msg=f"method {m}")
    assert not np.allclose(runs["B"][0][:, 4], ref[:, 4])


def test_branch_rules_of_each_method():
    _, log_a = _run("A")
    _, log_b = _run("B")
    _, log_c = _run("C")
    _, log_d = _run("D")
    _, log_e = _run("E")
    assert np.all(log_a.branch == BRANCH_IMC)
    assert np.all(log_b.branch == BRANCH_GMR)
    assert np.all(log_c.branch == BRANCH_SAMPLE)
    assert np.all(log_d.branch[::2] == BRANCH_GMR) and np.all(log_d.branch[1::2] == BRANCH_IMC)
    expect = np.where(log_e.s_p < log_e.q, BRANCH_GMR, BRANCH_IMC)
    np.testing.assert_array_equal(log_e.branch, expect)
    assert 0 < log_e.branch_fraction(BRANCH_GMR) < 1
    # Q(t) is the same stream for every method; s_p is logged for every method
    np.testing.assert_array_equal(log_a.q, log_e.q)
    assert np.all(np.isfinite(log_a.s_p))


def test_gmr_branch_uses_the_regressor_output_and_imc_the_moment():
    d, log = _run("B")
    np.testing.assert_allclose(d[:, 4], log.omega_y * 0.002)
    np.testing.assert_allclose(log.omega_y, np.clip(-0.01 * log.wrench[:, 0], -0.05, 0.05))


def test_seeded_determinism():
    d1, l1 = _run("E", seed=5)
    d2, l2 = _run("E", seed=5)
    _, l3 = _run("E", seed=6)
    np.testing.assert_array_equal(d1, d2)
    np.testing.assert_array_equal(l1.q, l2.q)
    assert not np.array_equal(l1.q, l3.q)


def test_reset_restarts_the_generator_and_the_log():
    obs = _observations(50)
    ctrl = InsertionController(InsertionConfig(method="E", seed=1), StubRegressor(), [0])
    ctrl.reset(obs[0])
    a = [ctrl.step(o).delta_pbar for o in obs]
    q1 = ctrl.log.q
    ctrl.reset(obs[0])
    b = [ctrl.step(o).delta_pbar for o in obs]
    np.testing.assert_array_equal(np.array(a), np.array(b))
    np.testing.assert_array_equal(q1, ctrl.log.q)
    assert ctrl.log.n_steps == 50


def test_rotation_turns_about_the_pivot():
    obs = _observations(1)[0]
    ctrl = InsertionController(
        InsertionConfig(method="A", pivot_pbar_m=(-0.02, 0.0, -0.04)), None, None
    )
    ctrl.reset(obs)
    d = ctrl.step_with_omega(obs, 0.01).delta_pbar
    # translation = c × δr for δr = (dα, dβ, dγ): the pivot stays put to first order
    c = np.array([-0.02, 0.0, -0.04])
    imc = ctrl.step_with_omega(obs, 0.0).delta_pbar  # the other axes' share, nearly unchanged
    assert ctrl.log.branch[0] == BRANCH_TEACHER
    assert d[4] == pytest.approx(0.01 * 0.002)
    dr = d[3:]
    assert d[0] - imc[0] == pytest.approx(np.cross(c, dr)[0] - np.cross(c, imc[3:])[0], rel=0.2)


def test_config_errors_name_the_field():
    with pytest.raises(ConfigError, match="method"):
        InsertionConfig(method="F")
    with pytest.raises(ConfigError, match="kp_z"):
        InsertionConfig(kp_z=0.0)
    with pytest.raises(ConfigError, match="pivot_pbar_m"):
        InsertionConfig(pivot_pbar_m=(0.0, 0.0))
    with pytest.raises(ConfigError, match="regressor"):
        InsertionController(InsertionConfig(method="B"))
    with pytest.raises(ConfigError, match="S"):
        InsertionController(InsertionConfig(method="E"), StubRegressor(), None)

    class PredictOnly:
        def predict(self, x):
            return np.zeros(1), np.ones(1)

    with pytest.raises(ConfigError, match="sample_conditional"):
        InsertionController(InsertionConfig(method="C"), PredictOnly(), [0])
    with pytest.raises(ConfigError, match="S: expected indices"):
        ctrl = InsertionController(InsertionConfig(method="E"), PredictOnly(), [3])
        ctrl.step(_observations(1)[0])


def test_config_is_frozen_and_methods_share_everything_else():
    a = InsertionConfig(method="A")
    e = dataclasses.replace(a, method="E")
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.method = "B"  # type: ignore[misc]
    fa = {f.name: getattr(a, f.name) for f in dataclasses.fields(a) if f.name != "method"}
    fe = {f.name: getattr(e, f.name) for f in dataclasses.fields(e) if f.name != "method"}
    assert fa == fe


@pytest.fixture(scope="module")
def sim_q2() -> Sim:
    ps = dataclasses.replace(load_set("Q2"), chamfer_mm=0.5)
    return Sim(ps, SceneConfig(drive="wrist"), SimConfig(time_limit_s=12.0), SensorConfig())


@pytest.mark.parametrize("method,tilt_deg", [("A", 1.5), ("E", -1.5)])
def test_insertion_from_a_small_residual_tilt_succeeds_on_the_wrist_drive(sim_q2, method, tilt_deg):
    ps = sim_q2.peg_set
    obs = sim_q2.reset(seed=0, deviation=stage3_start(ps, math.radians(tilt_deg), 1e-4))
    ctrl = InsertionController(insertion_config(ps, method, seed=1), StubRegressor(0.0), [0])
    ctrl.reset(obs)
    while not sim_q2.done:
        obs = sim_q2.step(ctrl.step(obs))
    assert sim_q2.outcome.success, sim_q2.outcome
    assert sim_q2.ground_truth().peg_depth_m.min() >= ps.peg_length_m - 2.1e-4
    assert ctrl.log.n_steps == round(sim_q2.outcome.t_s / 0.002)


def _obs_fx(fx: float, fz: float, t: float = 0.0) -> Observation:
    T = np.eye(4)
    return Observation(
        t_s=t,
        wrench_pbar=np.array([fx, 0.0, fz, 0.0, 0.0, 0.0]),
        T_world_flange=T,
        T_world_pbar=T,
        q=np.zeros(6),
        qd=np.zeros(6),
    )


def test_entry_press_pushes_outward_after_contact_and_uses_imc():
    cfg = InsertionConfig(method="B", press_out_n=2.0, press_out_until_m=0.002)
    reg = StubRegressor(a=1.0)  # the GMR would turn by f_x: with f_x = 0 it says 0
    ctrl = InsertionController(cfg, reg, [0])
    ctrl.reset(_obs_fx(0.0, 0.0))
    # free space: no outward push before the first contact
    d = ctrl.step(_obs_fx(0.0, 0.0, 0.002)).delta_pbar
    assert d[0] == pytest.approx(0.0, abs=1e-12)
    # in contact with f_x = 0: the x impedance tracks f_x = -2 N, i.e. moves +x
    xs = [ctrl.step(_obs_fx(0.0, 5.0, 0.002 * (i + 2))).delta_pbar[0] for i in range(50)]
    assert xs[-1] > 0.0
    assert ctrl.log.branch[-1] == BRANCH_IMC  # β by impedance while pressing
    # without the press the same contact gives no x motion and the GMR branch
    ctrl0 = InsertionController(InsertionConfig(method="B"), reg, [0])
    ctrl0.reset(_obs_fx(0.0, 0.0))
    x0 = [ctrl0.step(_obs_fx(0.0, 5.0, 0.002 * (i + 1))).delta_pbar[0] for i in range(50)]
    assert abs(x0[-1]) < 1e-12
    assert ctrl0.log.branch[-1] == BRANCH_GMR


def test_entry_press_ends_below_its_depth():
    cfg = InsertionConfig(method="A", press_out_n=2.0, press_out_until_m=1e-4)
    ctrl = InsertionController(cfg, None, None)
    ctrl.reset(_obs_fx(0.0, 0.0))
    ctrl.step(_obs_fx(0.0, 5.0, 0.002))  # first contact
    # too little push: the PD moves down; after 0.1 mm of command the press is off and the
    # impedance relaxes towards zero x velocity
    for i in range(400):
        d = ctrl.step(_obs_fx(0.0, 0.0, 0.002 * (i + 2))).delta_pbar
    assert abs(d[0]) < 1e-7


def test_free_space_holds_everything_but_the_approach():
    # noise in free space (|f| < 1 N) is not integrated into a sideways drift or a turn
    rng = np.random.default_rng(0)
    noise = [(0.05 * rng.normal() + 0.03, 0.05 * rng.normal()) for _ in range(300)]
    for method in ("A", "B", "E"):
        ctrl = InsertionController(InsertionConfig(method=method), StubRegressor(a=1.0), [0])
        ctrl.reset(_obs_fx(0.0, 0.0))
        d = np.array(
            [ctrl.step(_obs_fx(fx, fz, 0.002 * i)).delta_pbar for i, (fx, fz) in enumerate(noise)]
        )
        assert np.all(d[:, [0, 1, 3, 4, 5]] == 0.0) and np.all(d[:, 2] < 0.0), method
        assert np.all(ctrl.log.branch == BRANCH_HOLD) and ctrl.last_omega_y == 0.0
        # a side contact (|f| >= 1 N, f_z still small) releases it: the impedance acts
        d1 = ctrl.step(_obs_fx(-1.5, 0.2, 1.0)).delta_pbar
        assert d1[0] != 0.0 and ctrl.log.branch[-1] != BRANCH_HOLD
    # before the ninth session the impedance acted from the start: the bias drifts x
    old = InsertionController(InsertionConfig(method="A", hold_until_contact=False), None, None)
    old.reset(_obs_fx(0.0, 0.0))
    drift = sum(
        old.step(_obs_fx(fx, fz, 0.002 * i)).delta_pbar[0] for i, (fx, fz) in enumerate(noise)
    )
    assert abs(drift) > 1e-6
    # pegs that fell into their holes untouched (below contact_within_m) are released too
    cfg = InsertionConfig(method="A", contact_within_m=1e-4, approach_vz=0.001)
    ctrl = InsertionController(cfg, None, None)
    ctrl.reset(_obs_fx(0.0, 0.0))
    for i in range(100):  # 0.2 mm at 1 mm/s
        ctrl.step(_obs_fx(0.5, 0.0, 0.002 * i))
    assert ctrl.log.branch[0] == BRANCH_HOLD and ctrl.log.branch[-1] == BRANCH_IMC
    with pytest.raises(ConfigError, match="hold_until_contact"):
        InsertionConfig(hold_until_contact=1)  # type: ignore[arg-type]


def test_entry_press_config_errors():
    with pytest.raises(ConfigError, match="press_out_n"):
        InsertionConfig(press_out_n=-1.0)
    with pytest.raises(ConfigError, match="press_out_until_m"):
        InsertionConfig(press_out_until_m=0.0)
    with pytest.raises(ConfigError, match="press_out_imc"):
        InsertionConfig(press_out_imc=1)  # type: ignore[arg-type]


def _descend(
    cfg: InsertionConfig, fz_at, steps: int, z_end: float = -math.inf
) -> list[tuple[float, float]]:
    """Step (at most ``steps`` times, until the commanded z reaches ``z_end``) with the reading
    f_z = fz_at(step, z); return (commanded z [m], its speed [m/s]) per step."""
    ctrl = InsertionController(cfg, None, None)
    ctrl.reset(_obs_fx(0.0, 0.0))
    z, out = 0.0, []
    for i in range(steps):
        if z <= z_end:
            break
        d = ctrl.step(_obs_fx(0.0, fz_at(i, z), 0.002 * (i + 1))).delta_pbar
        z += d[2]
        out.append((z, d[2] / 0.002))
    return out


def test_guarded_until_the_press_is_held():
    # (the first approach's guard alone: without the guard of a contact lost at the entry)
    cfg = InsertionConfig(method="A", approach_vz=0.001, max_vz=0.005, guard_lost_contact=False)
    # a light touch (1.5 N, above the contact threshold, below the 5 N press) stays guarded
    vz = [v for _, v in _descend(cfg, lambda i, z: 1.5, 200)]
    assert min(vz) == pytest.approx(-0.001)
    # an impact spike (10 ms over 5 N) is not the press: the descent after it stays guarded
    vz = [v for _, v in _descend(cfg, lambda i, z: 6.0 if i < 5 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.001)
    # once the contact has lasted load_hold_s (50 ms = 25 steps) with 5 N met in it, a loss of
    # contact may be followed at max_vz
    vz = [v for _, v in _descend(cfg, lambda i, z: 6.0 if i < 25 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.005)
    vz = [v for _, v in _descend(cfg, lambda i, z: 6.0 if i < 24 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.001)
    # a press that hovers about 5 N (the force loop at work) is reached: the contact is unbroken
    vz = [v for _, v in _descend(cfg, lambda i, z: (5.5, 4.5)[i % 2] if i < 30 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.005)
    # a broken contact starts the count again: two 40 ms contacts with a gap are not one
    vz = [v for _, v in _descend(cfg, lambda i, z: 6.0 if i < 20 or 21 <= i < 41 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.001)
    # a contact that lasts but never meets 5 N is not the press
    vz = [v for _, v in _descend(cfg, lambda i, z: 4.0 if i < 60 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.001)
    # load_hold_s = 0: the first reading at 5 N ends the guard (the former rule)
    cfg0 = replace(cfg, load_hold_s=0.0)
    vz = [v for _, v in _descend(cfg0, lambda i, z: 6.0 if i < 1 else 0.0, 200)]
    assert min(vz) == pytest.approx(-0.005)
    with pytest.raises(ConfigError, match="load_hold_s"):
        InsertionConfig(load_hold_s=-0.01)


def test_a_contact_lost_at_the_entry_after_the_press_is_guarded_again():
    cfg = InsertionConfig(method="A", approach_vz=0.001, max_vz=0.005, slide_after_m=0.003)
    assert cfg.guard_lost_contact
    # pressed for 60 ms (the press is reached), then the tips slip off an edge: 0 N. At the
    # entry (within slide_after_m of the first contact) the descent is guarded again ...
    vz = [v for _, v in _descend(cfg, lambda i, z: 6.0 if i < 30 else 0.0, 400)]
    assert min(vz) == pytest.approx(-0.001)
    # ... and back in contact the force loop has its own speed limit again
    speeds = _descend(cfg, lambda i, z: 6.0 if i < 30 or i >= 100 else 0.0, 400)
    assert max(abs(v) for _, v in speeds[30:100]) == pytest.approx(0.001)
    assert max(v for _, v in speeds[100:]) > 0.0  # 6 N > 5 N: it backs off, unguarded
    # deeper than the entry (in the holes: the slide zone) a lost contact is not guarded
    deep = _descend(
        cfg, lambda i, z: 6.0 if i < 30 else (4.0 if z > -0.0031 else 0.0), 20_000, z_end=-0.004
    )
    assert min(v for zz, v in deep if zz < -0.0032) < -0.005
    with pytest.raises(ConfigError, match="guard_lost_contact"):
        InsertionConfig(guard_lost_contact=1)  # type: ignore[arg-type]


def test_first_contact_in_the_holes_keeps_the_zones_counted_from_the_start():
    # loose pegs fall 10 mm untouched, then rub (f_z > 1 N): the end of the stroke must still be
    # slowed at its depth from the start, not 21 mm further down
    cfg = InsertionConfig(
        method="A",
        slide_after_m=0.003,
        slide_until_m=0.016,
        finish_after_m=0.018,
        contact_within_m=0.003,
    )
    # contact only deep in the holes: the PD asks 7 mm/s
    speeds = _descend(cfg, lambda i, z: 1.5 if z < -0.010 else 0.0, 20_000, z_end=-0.019)
    assert speeds[-1][0] <= -0.019  # the loop ran to the end of the stroke
    # still the slide zone just after the rubbing starts (the bug: back to 5 mm/s there) ...
    assert min(v for zz, v in speeds if -0.015 < zz < -0.011) == pytest.approx(-0.007)
    # ... then max_vz below slide_until_m and finish_vz below finish_after_m, from the start
    assert min(v for zz, v in speeds if -0.0175 < zz < -0.0165) == pytest.approx(-0.005)
    assert min(v for zz, v in speeds if zz < -0.0182) == pytest.approx(-0.002)


def test_finish_zone_config_errors():
    with pytest.raises(ConfigError, match="finish_after_m"):
        InsertionConfig(finish_after_m=0.0)
    with pytest.raises(ConfigError, match="finish_vz"):
        InsertionConfig(finish_vz=-1.0)


def test_without_contact_within_the_zones_count_from_the_first_contact():
    # the strategy's stage 3 starts a few mm up: no slide in free space, and a first contact
    # 4 mm down is the start of the stroke (the finish zone 18 mm below it, not below the start)
    cfg = InsertionConfig(
        method="A", slide_after_m=0.003, slide_until_m=0.016, finish_after_m=0.018
    )
    hit: list[int] = []

    def fz_at(i: int, z: float) -> float:
        if not hit and z <= -0.004:
            hit.append(i)  # the tips land 4 mm below the start: 6 N for three periods, then rub
        return 0.0 if not hit else (6.0 if i < hit[0] + 3 else 1.5)

    speeds = _descend(cfg, fz_at, 40_000, z_end=-0.023)
    assert speeds[-1][0] <= -0.023
    assert min(v for zz, v in speeds if zz > -0.0039) == pytest.approx(-0.001)  # guarded
    assert min(v for zz, v in speeds if -0.019 < zz < -0.0075) == pytest.approx(-0.007)
    assert min(v for zz, v in speeds if zz < -0.0222) == pytest.approx(-0.002)
    with pytest.raises(ConfigError, match="contact_within_m"):
        InsertionConfig(contact_within_m=0.0)
