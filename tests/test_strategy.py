"""The strategy object's own pieces: its config checks and the stage-3 frame."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from multipih.control.insertion import InsertionConfig
from multipih.exceptions import ConfigError
from multipih.geometry import load_set
from multipih.geometry.transforms import make_T, roty, rotz, so3_exp
from multipih.model import SceneConfig, scene_info
from multipih.sim.types import Observation, PoseIncrement
from multipih.strategy import StrategyConfig, ThreeStageStrategy


def _strategy() -> ThreeStageStrategy:
    peg_set = load_set("Q1")
    info = scene_info(peg_set, SceneConfig(drive="wrist"))
    return ThreeStageStrategy(StrategyConfig(stage3=InsertionConfig(method="A")), peg_set, info)


def test_config_errors_name_the_field() -> None:
    with pytest.raises(ConfigError, match="entry_tilt_deg"):
        StrategyConfig(entry_tilt_deg=-1.0)
    with pytest.raises(ConfigError, match="entry_offset_m"):
        StrategyConfig(entry_offset_m=0.01)
    with pytest.raises(ConfigError, match="tare_before_stage3"):
        StrategyConfig(tare_before_stage3="yes")  # type: ignore[arg-type]


def test_stage3_frame_round_trip() -> None:
    """A {p̂} increment converted to {p̄} moves the robot as the increment in {p̂} would."""
    st = _strategy()
    R = roty(math.radians(-37.0)) @ so3_exp(np.array([0.01, 0.0, -0.02]))
    st._R_pbar_phat = R
    T_pbar = make_T(so3_exp(np.array([0.1, -0.2, 0.3])), np.array([0.4, 0.1, 0.3]))
    d_phat = np.array([1e-4, -2e-4, 3e-4, 1e-3, -2e-3, 5e-4])
    d_pbar = st._from_phat(PoseIncrement(d_phat)).delta_pbar
    T_phat = T_pbar @ make_T(R, np.zeros(3))
    want = T_phat @ make_T(so3_exp(d_phat[3:]), d_phat[:3]) @ make_T(R.T, np.zeros(3))
    got = T_pbar @ make_T(so3_exp(d_pbar[3:]), d_pbar[:3])
    np.testing.assert_allclose(got, want, atol=1e-12)
    # the reading turns with the axes: a force along Z of {p̂} reads along R·Z in {p̄}
    f_phat = np.array([0.0, 0.0, 5.0])
    w_pbar = np.concatenate([R @ f_phat, R @ np.array([0.0, 0.2, 0.0])])
    obs = Observation(
        t_s=0.0,
        wrench_pbar=w_pbar,
        T_world_flange=np.eye(4),
        T_world_pbar=T_pbar,
        q=np.zeros(6),
        qd=np.zeros(6),
    )
    o = st._in_phat(obs)
    np.testing.assert_allclose(o.wrench_pbar, [0.0, 0.0, 5.0, 0.0, 0.2, 0.0], atol=1e-12)
    np.testing.assert_allclose(o.T_world_pbar, T_phat, atol=1e-12)


def test_a_refused_estimate_retries_stage1_once_then_aborts(monkeypatch) -> None:
    import multipih.strategy as strategy_mod
    from multipih.exceptions import EstimationError
    from multipih.experiment.pipeline import draw_deviation, make_strategy, run_episode
    from multipih.sim import SensorConfig, Sim, SimConfig

    calls = []

    def refuse(*args, **kwargs):  # the estimator's chunks, refusing in the first
        calls.append(1)
        raise EstimationError("test: refused")
        yield

    monkeypatch.setattr(strategy_mod, "estimate_tilt_steps", refuse)
    peg_set = load_set("Q1")
    sim = Sim(peg_set, SceneConfig(drive="wrist"), SimConfig(time_limit_s=80.0), SensorConfig())
    dev = draw_deviation(peg_set, np.random.default_rng(5))
    st = make_strategy(sim, seed=5)
    row, _ = run_episode(sim, st, seed=5, deviation=dev, record=False)
    kinds = [e["kind"] for e in st.events]
    assert len(calls) == 2 and kinds.count("retry") == 1
    assert kinds.count("constrained_state") == 2
    assert row["outcome"] == "aborted" and row["failed_stage"] == "stage2"
    assert "refused" in st.failure
    with pytest.raises(ConfigError, match="stage2_retries"):
        StrategyConfig(stage2_retries=-1)


def test_stage3_knows_its_start_is_a_few_mm_up():
    # the compensation returns the tips return_gap_m (+ a tilt allowance) over the holes: a first
    # contact deeper than that came in the holes, so the stroke's zones must count from the start
    s = _strategy()
    c = s.config
    within = s._stage3.config.contact_within_m
    assert within is not None
    assert c.return_gap_m + 1e-3 < within < 0.02
    # an explicit setting is kept
    peg_set = load_set("Q1")
    info = scene_info(peg_set, SceneConfig(drive="wrist"))
    cfg = StrategyConfig(stage3=InsertionConfig(method="A", contact_within_m=0.004))
    assert ThreeStageStrategy(cfg, peg_set, info)._stage3.config.contact_within_m == 0.004


@pytest.mark.parametrize("psi_deg", [-7.0, 0.0, 4.5])
def test_hole_yaw_is_read_off_the_flange_in_the_constrained_state(psi_deg: float) -> None:
    """The flange of a plate seated in holes yawed by ψ (tilted by θ about its own Y) gives
    ψ̂ = ψ; stage 2's β and stage 3's {p̂} are then taken from the yawed axes."""
    st = _strategy()
    T_h = st.info.T_world_h
    psi, theta = math.radians(psi_deg), math.radians(38.0)
    # in the constrained state the flange stands upright (β ≈ 0); the plate hangs at θ in it
    T_pbar = T_h @ make_T(rotz(psi) @ roty(-0.01), np.array([0.001, -0.002, 0.03]))
    obs = Observation(
        t_s=1.0,
        wrench_pbar=np.zeros(6),
        T_world_flange=np.eye(4),
        T_world_pbar=T_pbar,
        q=np.zeros(6),
        qd=np.zeros(6),
    )
    st._measure_hole_yaw(obs)
    assert st.hole_yaw_hat_rad == pytest.approx(psi, abs=1e-12)
    assert st._beta(obs) == pytest.approx(-0.01, abs=1e-12)
    assert st.events[-1]["kind"] == "hole_yaw"
    # the frame stages 2 and 3 work in: the CAD origin and Z, the measured heading
    np.testing.assert_allclose(st._T_world_hhat[:3, :3], T_h[:3, :3] @ rotz(psi), atol=1e-12)
    np.testing.assert_allclose(st._T_world_hhat[:3, 3], T_h[:3, 3], atol=1e-12)
    # the compensation turns about the measured Y: the plate (tilted θ about Y_p̄) ends at the
    # entry tilt about the yawed holes' Y, its Y still along them
    st._T_cmd = T_pbar.copy()
    # the plate stands at θ − 0.01 and turns to the entry tilt
    st._start_compensation(*st._plan_compensation(obs, theta))
    assert st._moves is not None
    last = list(st._moves)[-1].T_world_pbar
    R_hhat_pbar = (T_h[:3, :3] @ rotz(psi)).T @ last[:3, :3]
    entry = math.radians(st.config.entry_tilt_deg)
    np.testing.assert_allclose(R_hhat_pbar, roty(entry - theta), atol=1e-9)


def test_hole_axes_choice_is_checked() -> None:
    with pytest.raises(ConfigError, match="hole_axes"):
        StrategyConfig(hole_axes="cad")


def test_stage1_limit_makes_room_for_the_search_the_belief_plans() -> None:
    """A wider belief plans a longer search; stage 1's limit grows by the search's budget, so a
    fixed limit does not cut a planned search short (seed 004's ±5 mm ±7°: ~70-90 s)."""
    from multipih.scenario import CellBelief, seed004_spread

    peg_set = load_set("Q3")
    info = scene_info(peg_set, SceneConfig(drive="wrist"))
    cfg = StrategyConfig(stage3=InsertionConfig(method="A"))
    limits = {}
    for scn in ("none", "pos5rot7"):
        prior = CellBelief.for_set(peg_set, seed004_spread(scn)).stage1_prior(peg_set)
        st = ThreeStageStrategy(cfg, peg_set, info, prior=prior)
        budget = st._stage1.search_budget_s
        assert budget > 0.0
        assert st.stage1_timeout_s == pytest.approx(cfg.timeout_stage1_s + budget)
        limits[scn] = st.stage1_timeout_s
    assert limits["pos5rot7"] > limits["none"] + 30.0
    fixed = ThreeStageStrategy(
        replace(cfg, stage1_search_extends_timeout=False), peg_set, info, prior=prior
    )
    assert fixed.stage1_timeout_s == cfg.timeout_stage1_s
    # without a search, the limit is the configured one
    assert ThreeStageStrategy(cfg, peg_set, info).stage1_timeout_s == cfg.timeout_stage1_s


def test_a_spread_estimate_gives_the_same_estimate_a_few_held_steps_later() -> None:
    """``spread_estimate``: the estimate-and-plan over seven control steps (the estimator's
    five chunks, the plan, the first move), the robot holding still for six, gives the
    one-step estimate exactly (the same window), and the compensation starts six steps later
    from the same pose."""
    from dataclasses import replace

    from multipih.experiment.pipeline import PIPELINE_SIM, make_strategy
    from multipih.scenario import draw_scenario
    from multipih.sim import SensorConfig, Sim

    ps = load_set("Q1")
    runs = {}
    for spread in (False, True):
        sim = Sim(ps, SceneConfig(drive="wrist"), PIPELINE_SIM, SensorConfig())
        scn = draw_scenario(ps, np.random.default_rng(0))
        st = make_strategy(sim, seed=0, belief=scn.belief)
        st.config = replace(st.config, spread_estimate=spread)
        obs = sim.reset(seed=0, deviation=scn.truth)
        st.reset(obs)
        cmds = []
        held = 0  # steps from the rock's end to the first compensation target
        while not sim.done and (st.estimate is None or len(cmds) < 6):
            rocking = st.substate == "rock"
            cmd = st.step(obs)
            if (st.substate == "estimate" or (rocking and st.substate == "compensate")) and (
                not cmds
            ):
                held += isinstance(cmd, PoseIncrement)
            if st.estimate is not None:
                cmds.append(cmd)
            obs = sim.step(cmd)
        assert st.estimate is not None, sim.outcome
        runs[spread] = (st.estimate, cmds, held)
    (est1, cmds1, held1), (est4, cmds4, held4) = runs[False], runs[True]
    assert (held1, held4) == (0, 6)
    assert est4.theta_rad == est1.theta_rad and est4.theta_std_rad == est1.theta_std_rad
    # one step: the first compensation target at once; spread: the estimate in the rock's
    # last step (held), its plan in the next (held: the first recorded here), then the target
    assert not isinstance(cmds1[0], PoseIncrement)
    assert isinstance(cmds4[0], PoseIncrement) and not cmds4[0].delta_pbar.any()
    assert not isinstance(cmds4[1], PoseIncrement)
    np.testing.assert_allclose(cmds4[1].T_world_pbar, cmds1[0].T_world_pbar, atol=1e-9)


def _stage2_of_the_q2_wedge(**config: object) -> tuple[object, float, float]:
    """Stages 1 and 2 of the seed 004 reproduction's Q2 seed 4013 at ±2 mm (fb3e646: a stage-2
    force-limit stop): the constrained state holds a hull tip across its hole's mouth.
    Returns (the simulator's outcome or None when stage 3 was reached, the press's fastest
    translation along any axis within the slow zone [m/s], the slow zone's speed limit [m/s])."""
    from multipih.experiment.pipeline import _sim, make_strategy
    from multipih.scenario import TruthSpread, draw_scenario
    from multipih.strategy import Stage

    sim = _sim("Q2", "ur5e")
    spread = TruthSpread(offset_mm=2.0, rot_x_deg=2.0, rot_z_deg=2.0, tilt_deg=10.0)
    scn = draw_scenario(sim.peg_set, np.random.default_rng(4013), spread)
    st = make_strategy(sim, seed=4013, belief=scn.belief)
    st.config = replace(st.config, **config)  # type: ignore[arg-type]
    obs = sim.reset(seed=4013, deviation=scn.truth)
    st.reset(obs)
    z_h = sim.info.T_world_h[:3, 2]
    fastest = 0.0
    while not sim.done and st.stage is not Stage.STAGE3:
        cmd = st.step(obs)
        if st.substate == "settle" and isinstance(cmd, PoseIncrement):
            above = float(z_h @ obs.T_world_pbar[:3, 3]) - st._h_declared_m
            if above <= st.config.probe_slow_zone_m:
                v = float(np.abs(cmd.delta_pbar[:3]).max()) / st.config.dt_s  # per axis
                fastest = max(fastest, v)
        obs = sim.step(cmd)
    return (sim.outcome if sim.done else None), fastest, st.config.probe_contact_vel_m_s


def test_the_press_comes_back_slowly_onto_a_tip_across_its_holes_mouth() -> None:
    """The stage-2 press's last stretch to the constrained state is at
    ``probe_contact_vel_m_s``: the trial reaches stage 3. At the approach's 2 mm/s all the way
    (the code before the fix) the same trial wedges past the force limit in stage 2."""
    outcome, fastest, limit = _stage2_of_the_q2_wedge()
    assert outcome is None, outcome
    assert 0.0 < fastest <= limit + 1e-12
    outcome, _, _ = _stage2_of_the_q2_wedge(probe_contact_vel_m_s=0.002)
    assert outcome is not None and outcome.kind.value == "force_limit", outcome


def test_the_press_speeds_are_checked() -> None:
    with pytest.raises(ConfigError, match="probe_contact_vel_m_s"):
        StrategyConfig(probe_contact_vel_m_s=0.0)
    with pytest.raises(ConfigError, match="probe_slow_zone_m"):
        StrategyConfig(probe_slow_zone_m=-1e-4)
