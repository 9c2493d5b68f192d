"""Tests for stage 3's jam detection (multipih.monitoring.jam), the controller's back-off and
the strategy's use of them (off by default)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from multipih.control.insertion import BRANCH_HOLD, InsertionConfig, InsertionController
from multipih.exceptions import ConfigError
from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.model.scene import scene_info
from multipih.monitoring.jam import JamConfig, JamDetector
from multipih.sim.types import Observation
from multipih.strategy import JamGuard, StrategyConfig, ThreeStageStrategy


def _obs(height_m: float, fz: float = 5.0, t: float = 0.0) -> Observation:
    T = np.eye(4)
    T[2, 3] = height_m
    return Observation(
        t_s=t,
        wrench_pbar=np.array([0.0, 0.0, fz, 0.0, 0.0, 0.0]),
        T_world_flange=T,
        T_world_pbar=T,
        q=np.zeros(6),
        qd=np.zeros(6),
    )


def _feed(det: JamDetector, heights, fz=5.0, state=None) -> list[bool]:
    return [det.update(_obs(h, fz, 0.002 * i), fz, state) for i, h in enumerate(heights)]


def test_a_stalled_press_short_of_the_bottom_is_a_jam_after_the_window():
    cfg = JamConfig(window_s=0.1)  # 50 periods
    det = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    out = _feed(det, [0.005] * 60)
    assert not any(out[:49]) and all(out[49:])
    assert det.height_m == pytest.approx(0.005)


def test_no_jam_at_the_bottom_while_moving_or_without_a_press():
    cfg = JamConfig(window_s=0.1)
    at_bottom = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert not any(_feed(at_bottom, [0.0002] * 100))  # the completion rule's business
    moving = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert not any(_feed(moving, 0.005 - 1e-5 * np.arange(100)))  # 0.5 mm/s going down
    light = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert not any(_feed(light, [0.005] * 100, fz=1.0))  # not pressing


def test_no_jam_at_the_entry_or_while_the_plate_turns():
    # the tilted entry presses in place while the impedance turns the plate upright (measured:
    # the first rule fired there on Q3 seed 1013, backed off twice and the episode timed out)
    from multipih.geometry.transforms import roty

    cfg = JamConfig(window_s=0.1)
    entry = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert not any(_feed(entry, [0.0395] * 100))  # tips 0.5 mm in: not min_depth_m yet
    turning = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    out = []
    for i in range(100):
        o = _obs(0.005, 5.0, 0.002 * i)
        T = o.T_world_pbar.copy()
        T[:3, :3] = roty(0.02 * 0.002 * i)  # 0.02 rad/s: 2 mrad over the window
        out.append(turning.update(replace(o, T_world_pbar=T), 5.0, None))
    assert not any(out)
    with pytest.raises(ConfigError, match="stroke_m"):
        JamDetector(cfg, np.eye(4), 0.002, 0.0)


def test_the_monitors_state_gates_the_jam():
    cfg = JamConfig(window_s=0.1)
    aligned = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert not any(_feed(aligned, [0.005] * 100, state="aligned"))
    tilted = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    assert any(_feed(tilted, [0.005] * 100, state="tilted"))
    # a state outside the jam's breaks the window: it starts again
    det = JamDetector(cfg, np.eye(4), 0.002, 0.04)
    out = _feed(det, [0.005] * 40, state="touch") + _feed(det, [0.005], state="aligned")
    out += _feed(det, [0.005] * 40, state="touch")
    assert not any(out)


def test_jam_config_errors_name_the_field():
    with pytest.raises(ConfigError, match="window_s"):
        JamConfig(window_s=0.0)
    with pytest.raises(ConfigError, match="states"):
        JamConfig(states=("stuck",))
    with pytest.raises(ConfigError, match="max_retries"):
        JamConfig(max_retries=-1)
    with pytest.raises(ConfigError, match="jam: expected JamConfig"):
        StrategyConfig(jam="on")  # type: ignore[arg-type]


def test_back_off_lifts_then_comes_down_guarded():
    cfg = InsertionConfig(method="A", approach_vz=0.001, max_vz=0.005, guard_lost_contact=False)
    ctrl = InsertionController(cfg, None, None)
    ctrl.reset(_obs(0.0, 0.0))
    for i in range(40):  # pressed: the press is reached
        ctrl.step(_obs(0.0, 6.0, 0.002 * i))
    ctrl.back_off(0.0005)
    assert ctrl.backing_off
    up = [ctrl.step(_obs(0.0, 6.0)).delta_pbar.copy() for _ in range(250)]
    assert not ctrl.backing_off
    assert sum(d[2] for d in up) == pytest.approx(0.0005)
    assert all(np.all(d[[0, 1, 3, 4, 5]] == 0.0) for d in up)
    assert max(d[2] for d in up) == pytest.approx(0.001 * 0.002)
    assert ctrl.log.branch[-1] == BRANCH_HOLD
    # down again at the guarded speed (the press no longer counts as reached)
    down = [ctrl.step(_obs(0.0, 0.0)).delta_pbar[2] / 0.002 for _ in range(50)]
    assert min(down) == pytest.approx(-0.001)
    with pytest.raises(ConfigError, match="lift_m"):
        ctrl.back_off(0.0)


def test_the_guard_backs_off_on_a_jam_at_most_max_retries_times():
    ps = load_set("Q1")
    jam = JamConfig(window_s=0.1, max_retries=2, backoff_m=2e-4)
    cfg = StrategyConfig(jam=jam)
    cfg = replace(cfg, stage3=replace(cfg.stage3, method="A"))  # no regressor needed
    strat = ThreeStageStrategy(cfg, ps, scene_info(ps, SceneConfig(drive="wrist")))
    strat.reset()
    guard = strat._jam
    assert isinstance(guard, JamGuard) and guard.monitor is None and guard.detector.config == jam
    T_h = strat.info.T_world_h
    T = T_h.copy()
    T[:3, 3] = T_h[:3, 3] + T_h[:3, 2] * 0.004  # O_p̄ 4 mm above the face: short of the bottom
    obs = Observation(
        t_s=0.0,
        wrench_pbar=np.array([0.0, 0.0, 5.0, 0.0, 0.0, 0.0]),
        T_world_flange=T,
        T_world_pbar=T,
        q=np.zeros(6),
        qd=np.zeros(6),
    )
    insertion = strat._stage3
    events, during = [], []
    for _ in range(500):
        backing = insertion.backing_off
        event = guard.watch(obs, 5.0, insertion)
        if backing:
            during.append(event)
            insertion.step(obs)
        elif event is not None:
            events.append(event)
    assert strat.jam_backoffs == guard.backoffs == 2 and len(events) == 2
    assert during and all(e is None for e in during)  # nothing watched while backing off
    assert events[0]["lift_m"] == pytest.approx(2e-4) and events[0]["state"] is None
    assert [e["n"] for e in events] == [1, 2]
    assert math.isclose(events[0]["height_m"], 0.004, abs_tol=1e-12)
    guard.reset()
    assert guard.backoffs == 0


def test_jam_detection_is_off_by_default():
    assert StrategyConfig().jam is None
