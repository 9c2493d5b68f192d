"""Stage 3's measured completion rule and the simulator's scoring of the claim."""

from __future__ import annotations

import math

import numpy as np
import pytest

from multipih.control.completion import CompletionConfig, CompletionDetector
from multipih.exceptions import ConfigError
from multipih.geometry.transforms import make_T, rotz
from multipih.sim.types import Observation

DT = 0.002
T_WORLD_H = make_T(rotz(0.3), np.array([0.4, -0.1, 0.2]))


def _obs(t: float, height_m: float, x_m: float = 0.0) -> Observation:
    T = T_WORLD_H @ make_T(np.eye(3), np.array([x_m, 0.0, height_m]))
    return Observation(
        t_s=t,
        wrench_pbar=np.zeros(6),
        T_world_flange=np.eye(4),
        T_world_pbar=T,
        q=np.zeros(6),
        qd=np.zeros(6),
    )


def _first_complete(heights: np.ndarray, forces: np.ndarray) -> float | None:
    det = CompletionDetector(CompletionConfig(), T_WORLD_H, DT)
    for k, (h, f) in enumerate(zip(heights, forces, strict=True)):
        if det.update(_obs(k * DT, float(h)), float(f)):
            return k * DT
    return None


def test_a_plate_pressed_still_at_the_bottom_is_complete_after_the_window() -> None:
    n = 500
    # slides down at 2 mm/s, reaches the top face at step 100, stays there pressed with 5 N
    h = np.maximum(1e-3 - 2e-3 * DT * np.arange(n) * 2.5, 0.0)
    f = np.where(h <= 0.0, 5.0, 0.3)
    t = _first_complete(h, f)
    assert t is not None
    t_bottom = np.argmax(h <= 0.0) * DT
    # the window is 0.2 s (the rule may start counting a little above the face, inside the
    # tolerance, where the plate is still moving)
    assert t_bottom + 0.15 <= t <= t_bottom + 0.25


def test_the_force_is_averaged_over_the_window() -> None:
    """A force loop chattering on the stiff plate: 0 N and 10 N in turns, mean 5 N."""
    n = 400
    h = np.zeros(n)
    f = np.where((np.arange(n) // 25) % 2 == 0, 0.0, 10.0)
    assert _first_complete(h, f) is not None


@pytest.mark.parametrize(
    ("what", "height", "force"),
    [
        ("jammed 1 mm short, pressing", 1e-3, 5.0),
        ("at depth but not pressing (hanging)", 0.0, 0.5),
        ("just outside the tolerance", 2.5e-4, 5.0),
    ],
)
def test_no_claim_when_a_condition_fails(what: str, height: float, force: float) -> None:
    n = 1000
    assert _first_complete(np.full(n, height), np.full(n, force)) is None, what


def test_a_plate_still_sliding_inside_the_tolerance_is_not_complete() -> None:
    """0.2 mm above the face at 1 mm/s: 0.2 mm moved in the window — not still."""
    n = 100  # 0.2 s at 1 mm/s covers 0.2 mm: the plate is in the tolerance zone all along
    h = 2e-4 - 1e-3 * DT * np.arange(n)
    assert _first_complete(h, np.full(n, 5.0)) is None


def test_config_errors_name_the_field() -> None:
    with pytest.raises(ConfigError, match="window_s"):
        CompletionConfig(window_s=0.0)
    with pytest.raises(ConfigError, match="depth_tol_m"):
        CompletionConfig(depth_tol_m=float("nan"))


def test_the_simulator_scores_a_claim_made_short_of_full_depth_as_false() -> None:
    from multipih.geometry import load_set
    from multipih.model import SceneConfig
    from multipih.sim import SensorConfig, Sim, SimConfig

    sim = Sim(
        load_set("Q1"),
        SceneConfig(drive="wrist"),
        SimConfig(time_limit_s=1.0, stop_on_success=False),
        SensorConfig(),
    )
    sim.reset(0)  # the tips 20 mm above the plate
    assert sim.full_depth_t_s is None
    sim.declare_inserted("test claim")
    out = sim.outcome
    assert out.kind.value == "false_completion" and not out.success
    assert "test claim" in out.message and "peg" in out.message


def test_a_plate_still_rotating_flat_on_an_edge_is_not_complete() -> None:
    """Within the depth tolerance, pressed, not descending, but turning at 1°/s (a residual
    tilt levelling out on one edge): not done until it has stopped turning."""
    import math

    from multipih.geometry.transforms import roty

    det = CompletionDetector(CompletionConfig(), T_WORLD_H, DT)
    n = 400
    done_at = None
    for k in range(n):
        tilt = max(0.0, math.radians(0.4) - math.radians(1.0) * DT * k)  # flat after 0.4 s
        obs = _obs(k * DT, 5e-5)
        T = obs.T_world_pbar.copy()
        T[:3, :3] = T[:3, :3] @ roty(tilt)
        if det.update(
            Observation(
                t_s=obs.t_s,
                wrench_pbar=obs.wrench_pbar,
                T_world_flange=obs.T_world_flange,
                T_world_pbar=T,
                q=obs.q,
                qd=obs.qd,
            ),
            5.0,
        ):
            done_at = k * DT
            break
    assert done_at is not None and done_at >= 0.4 + 0.2 - 0.1, done_at


def test_the_still_test_on_the_ring_is_the_per_rotation_sum_bit_for_bit():
    # the window's orientations live in a ring and are compared with the oldest in one product;
    # the reference is the former per-rotation np.sum(R0 * R) over a deque
    from collections import deque

    from multipih.geometry.transforms import so3_exp

    rng = np.random.default_rng(3)
    det = CompletionDetector(CompletionConfig(window_s=0.02), np.eye(4), 0.002)  # 10 periods
    ref: deque = deque(maxlen=11)
    for i in range(400):
        R = so3_exp(rng.normal(size=3) * (1e-4 if i % 50 < 40 else 5e-3))
        T = np.eye(4)
        T[:3, :3] = R
        T[2, 3] = 1e-4 if i % 97 else 1e-2  # now and then above the depth: the window restarts
        if T[2, 3] > det.config.depth_tol_m:
            ref.clear()
        else:
            ref.append(R.copy())
        det.complete = False  # look at every step's verdict, not only the first
        obs = Observation(
            t_s=0.002 * i,
            wrench_pbar=np.array([0.0, 0.0, 5.0, 0.0, 0.0, 0.0]),
            T_world_flange=T,
            T_world_pbar=T,
            q=np.zeros(6),
            qd=np.zeros(6),
        )
        got = det.update(obs, 5.0)
        if len(ref) == 11:
            R0 = ref[0]
            cos_min = min(0.5 * (float(np.sum(R0 * Q)) - 1.0) for Q in ref)
            want = cos_min > math.cos(det.config.still_rad)
        else:
            want = False
        assert got == want, i
