"""Stage 1's top-face search against scripted contacts (no simulator): what ends it, and how."""

from __future__ import annotations

import numpy as np
import pytest

from multipih.control.contact_adjustment import (
    ContactAdjustmentConfig,
    ContactAdjustmentController,
    Phase,
)
from multipih.control.search import SearchConfig, SearchStatus, Stage1Prior, TopFaceSearch
from multipih.exceptions import ConfigError
from multipih.sim import Observation

PRIOR = Stage1Prior(
    peg_radius_m=0.004975, hole_radius_m=0.005005, span_x_m=0.016, span_y_m=0.004, friction=0.39
)
UP = np.array([0.0, 0.0, 1.0])
DT = 0.002


def _face(press: float, mu: float = 0.39) -> np.ndarray:
    """The reading of a tip sliding outward (+X) on the flat top face: the face carries the
    press and friction opposes the motion."""
    return np.array([-mu * press, 0.0, press, 0.0, 0.0, 0.0])


def _drive(search: TopFaceSearch, reading, t_end: float) -> np.ndarray:
    """Step the search; ``reading(position)`` gives the wrench. Returns the position of O_p̄."""
    p = np.zeros(3)
    search.start(0.0, UP)
    for k in range(round(t_end / DT)):
        inc, status = search.step(k * DT, reading(p), float(p[2]), UP)
        p = p + inc[:3]
        assert np.all(inc[3:] == 0.0), "the search never turns the plate"
        if status is not SearchStatus.RUNNING:
            break
    return p


def test_a_free_slide_goes_outward_the_whole_span_then_says_exhausted() -> None:
    s = TopFaceSearch(SearchConfig(), PRIOR, DT)
    assert s.weave_m == 0.0  # ±2 mm across is within the sure catch (R/2 = 2.5 mm)
    p = _drive(s, lambda p: _face(5.0), 60.0)
    assert s.status is SearchStatus.EXHAUSTED
    assert s.travel_m == pytest.approx(s.max_travel_m, abs=1e-5)
    assert s.max_travel_m == pytest.approx(PRIOR.span_x_m + 2 * PRIOR.hole_radius_m)
    assert p[0] == pytest.approx(s.max_travel_m, abs=1e-5) and abs(p[1]) < 1e-12
    assert not s.dropped
    # ... and the budget covers that travel at the search speed
    assert s.budget_s > s.max_travel_m / SearchConfig().speed_m_s


def test_a_rim_that_stops_the_motion_is_a_block_and_hands_over() -> None:
    cfg = SearchConfig()
    s = TopFaceSearch(cfg, PRIOR, DT)
    x_rim = 0.006
    k_rim = 2e4  # N/m

    def reading(p: np.ndarray) -> np.ndarray:
        w = _face(5.0)
        if p[0] > x_rim:
            w[0] -= k_rim * (p[0] - x_rim)
        return w

    p = _drive(s, reading, 30.0)
    assert s.status is SearchStatus.BLOCKED
    # it stopped within the force margin's worth of rim compression
    assert x_rim < p[0] < x_rim + (cfg.block_margin_n + 0.5) / k_rim
    assert s.lateral_n > PRIOR.friction * cfg.press_n + cfg.block_margin_n


def test_a_drop_is_seen_from_the_height_and_slows_the_slide() -> None:
    cfg = SearchConfig()
    s = TopFaceSearch(cfg, PRIOR, DT)
    x_hole = 0.004

    def reading(p: np.ndarray) -> np.ndarray:
        # past x_hole the face is gone under the tip: nothing pushes until it is 2 mm lower
        if p[0] > x_hole and p[2] > -0.002:
            return np.zeros(6)
        return _face(5.0)

    _drive(s, reading, 6.0)
    assert s.dropped and s.status is SearchStatus.RUNNING
    t_drop = s.t_drop_s
    assert t_drop is not None
    travel_at_drop = s.travel_m
    _drive_more = 1.0
    p = np.array([s.travel_m, 0.0, -0.002])
    for k in range(round(_drive_more / DT)):
        inc, _ = s.step(6.0 + k * DT, _face(5.0), float(p[2]), UP)
        p = p + inc[:3]
    assert s.travel_m - travel_at_drop == pytest.approx(cfg.speed_after_drop_m_s * 1.0, rel=0.02)


def test_the_spiral_ends_at_the_first_drop_and_stays_around_its_start() -> None:
    s = TopFaceSearch(SearchConfig(pattern="spiral"), PRIOR, DT)
    r_hole = 0.006
    radii = []

    def reading(p: np.ndarray) -> np.ndarray:
        radii.append(float(np.hypot(p[0], p[1])))
        if p[0] < -r_hole and p[2] > -0.002:  # a hole to the inward side
            return np.zeros(6)
        return _face(5.0)

    _drive(s, reading, 120.0)
    assert s.status is SearchStatus.DROPPED
    assert max(radii) < r_hole + 2 * s.pitch_m  # it reached the hole on its way out, no farther


def test_the_search_gives_up_on_its_budget() -> None:
    s = TopFaceSearch(SearchConfig(budget_s=1.0), PRIOR, DT)
    _drive(s, lambda p: _face(5.0), 5.0)
    assert s.status is SearchStatus.TIMEOUT
    assert s.elapsed_s == pytest.approx(1.0, abs=0.01)


def test_the_directed_search_is_compliant_across_and_combs_the_span_when_it_is_wide() -> None:
    s = TopFaceSearch(SearchConfig(), PRIOR, DT)
    # a hole's side edge pushing the tip towards the hole's axis (+Y): it follows
    p = _drive(s, lambda p: _face(5.0) + np.array([0, 1.5, 0, 0, 0, 0]), 2.0)
    assert p[1] > 0.0005
    wide = Stage1Prior(
        peg_radius_m=0.004975, hole_radius_m=0.005005, span_x_m=0.016, span_y_m=0.014
    )
    w = TopFaceSearch(SearchConfig(), wide, DT)
    assert w.weave_m == pytest.approx(0.5 * 0.014 - 0.5 * 0.005005)
    pts = []
    w.start(0.0, UP)
    q = np.zeros(3)
    for k in range(round(60.0 / DT)):
        # friction opposes the sweep across; the compliance must not follow it (or the sweep
        # shrinks)
        v = pts[-1] - pts[-2] if len(pts) > 1 else np.zeros(3)
        fy = -0.39 * 5.0 * np.sign(v[1]) if abs(v[1]) > 1e-9 else 0.0
        inc, st = w.step(k * DT, _face(5.0) + np.array([0, fy, 0, 0, 0, 0]), 0.0, UP)
        q = q + inc[:3]
        pts.append(q.copy())
        if st is not SearchStatus.RUNNING:
            break
    P = np.array(pts)
    assert P[:, 1].max() == pytest.approx(w.weave_m, abs=2e-4)  # reversal: one step of lag
    assert P[:, 1].min() == pytest.approx(-w.weave_m, abs=2e-4)
    # the landing station is swept both ways before the first step outward
    first_out = int(np.argmax(P[:, 0] > 1e-6))
    assert P[:first_out, 1].max() > 0.99 * w.weave_m
    assert P[:first_out, 1].min() < -0.99 * w.weave_m
    # and the steps outward are one pitch each
    xs = np.unique(w._comb[:, 0])
    assert np.allclose(np.diff(xs)[:-1], w.pitch_m) and xs[-1] == pytest.approx(w.max_travel_m)
    assert P[-1, 0] == pytest.approx(w.max_travel_m, abs=1e-5)  # it went all the way out


def test_bad_search_settings_name_the_field() -> None:
    with pytest.raises(ConfigError, match="pattern"):
        SearchConfig(pattern="zigzag")
    with pytest.raises(ConfigError, match="speed_m_s"):
        SearchConfig(speed_m_s=0.0)
    with pytest.raises(ConfigError, match="hole_radius_m"):
        Stage1Prior(peg_radius_m=0.005, hole_radius_m=0.004, span_x_m=0.01, span_y_m=0.01)
    with pytest.raises(ConfigError, match="step"):
        TopFaceSearch(SearchConfig(), PRIOR, DT).step(0.0, np.zeros(6), 0.0, UP)


def _run(ctl: ContactAdjustmentController, reading, t_end: float) -> list[str]:
    T = np.eye(4)
    phases = []
    for k in range(round(t_end / DT)):
        obs = Observation(
            t_s=k * DT,
            wrench_pbar=np.asarray(reading(ctl, T), dtype=float),
            T_world_flange=T.copy(),
            T_world_pbar=T.copy(),
            q=np.zeros(6),
            qd=np.zeros(6),
        )
        inc = ctl.step(obs).delta_pbar
        T = T.copy()
        T[:3, 3] += inc[:3]
        phases.append(ctl.phase.value)
        if ctl.failed:
            break
    return phases


def test_the_controller_searches_from_the_first_contact_and_seats_at_the_block() -> None:
    ctl = ContactAdjustmentController(ContactAdjustmentConfig(), np.eye(4), prior=PRIOR)
    z_face = -0.003

    def reading(c: ContactAdjustmentController, T: np.ndarray) -> np.ndarray:
        p = T[:3, 3]
        if p[2] > z_face:
            return np.zeros(6)
        w = _face(5.0)
        if p[0] > 0.005:  # a rim 5 mm outward of the landing
            w[0] -= 2e4 * (p[0] - 0.005)
        return w

    phases = _run(ctl, reading, 8.0)
    i_search = phases.index("search")
    assert "seat" in phases[i_search:]
    assert phases[:i_search] == ["approach"] * i_search
    assert ctl.searches[0]["status"] == "blocked"
    assert ctl.search_time_s == pytest.approx(
        ctl.searches[0]["t_end_s"] - ctl.searches[0]["t_start_s"]
    )


def test_the_controller_fails_typed_when_the_search_runs_out_and_the_strategy_aborts() -> None:
    from multipih.geometry import load_set
    from multipih.model import SceneConfig, scene_info
    from multipih.strategy import Stage, StrategyConfig, ThreeStageStrategy

    ctl = ContactAdjustmentController(
        ContactAdjustmentConfig(), np.eye(4), prior=PRIOR, search=SearchConfig(budget_s=0.5)
    )

    def reading(c: ContactAdjustmentController, T: np.ndarray) -> np.ndarray:
        return _face(5.0) if T[2, 3] < -0.001 else np.zeros(6)

    _run(ctl, reading, 5.0)
    assert ctl.phase is Phase.FAILED and ctl.failure == "search_timeout"
    # the strategy turns it into an abort with that reason
    peg_set = load_set("Q3")
    info = scene_info(peg_set, SceneConfig(drive="wrist"))
    from multipih.control import InsertionConfig

    cfg = StrategyConfig(search=SearchConfig(budget_s=0.5), stage3=InsertionConfig(method="A"))
    st = ThreeStageStrategy(cfg, peg_set, info, prior=PRIOR)
    T = info.T_world_h.copy()
    for k in range(round(5.0 / DT)):
        d = T[:3, 3] - info.T_world_h[:3, 3]
        w = _face(5.0) if d @ info.T_world_h[:3, 2] < -0.001 else np.zeros(6)
        obs = Observation(k * DT, w, T.copy(), T.copy(), np.zeros(6), np.zeros(6))
        cmd = st.step(obs)
        if st.stage is not Stage.STAGE1:
            break
        T = T.copy()
        T[:3, 3] += T[:3, :3] @ np.asarray(cmd.delta_pbar)[:3]
    assert st.failure == "stage 1: search_timeout"
    assert any(e["kind"] == "abort" for e in st.events)
