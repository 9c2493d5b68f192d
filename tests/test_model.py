"""Scene building: hole rings, drives, generated MJCF files."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from multipih.geometry import load_set
from multipih.model import SceneConfig, build_model, scene_info
from multipih.model.generate import model_files
from multipih.model.scene import _box_rect_distance, ring_boxes
from tests.conftest import small_set

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_ring_faces_are_tangent_and_no_box_intrudes_into_any_hole(name: str) -> None:
    spec = load_set(name)
    R = spec.hole_radius_m
    rings = ring_boxes(spec, 24, 0.01)
    for k, boxes in enumerate(rings):
        for centre, a, hr, ht in boxes:
            d_own = _box_rect_distance(spec.layout_m[k], centre, a, hr, ht)
            assert d_own == pytest.approx(R, abs=1e-12)  # inner face tangent to the hole circle
            for m in range(spec.n_pegs):
                if m != k:
                    assert _box_rect_distance(spec.layout_m[m], centre, a, hr, ht) >= R


@pytest.mark.parametrize("segments", [16, 32])
def test_segment_count_is_a_parameter(segments: int) -> None:
    spec = small_set()
    model, _ = build_model(spec, SceneConfig(drive="wrist", n_segments=segments))
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(model.ngeom)]
    assert sum(1 for n in names if n and n.startswith("hole0_seg")) == segments


def test_chamfer_adds_tilted_boxes_outside_the_hole() -> None:
    spec = small_set(chamfer_mm=0.5)
    model, _ = build_model(spec, SceneConfig(drive="wrist", n_segments=16))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "hole0_chamfer0")
    assert gid >= 0
    # the chamfer face passes through (R, -c) and (R + c, 0): check the box's inner face
    R = spec.hole_radius_m
    c = 0.5e-3
    xmat = data.geom_xmat[gid].reshape(3, 3)
    n_in = -xmat[:, 0]  # inner face normal
    face_pt = data.geom_xpos[gid] + n_in * model.geom_size[gid][0]
    hb = data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "hole_plate")]
    rel = face_pt - hb - np.array([*spec.layout_m[0], 0.0])
    assert math.hypot(rel[0], rel[1]) == pytest.approx(R + c / 2, abs=1e-9)
    assert rel[2] == pytest.approx(-c / 2 - 2e-5, abs=1e-9)  # 20 µm under the top: no ridge contact
    np.testing.assert_allclose(n_in, [-1 / math.sqrt(2), 0.0, 1 / math.sqrt(2)], atol=1e-9)
    # the plate top beside the chamfer is flat at z = 0 from R + c outward
    tid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "hole0_top0")
    top_rel = data.geom_xpos[tid] - hb - np.array([*spec.layout_m[0], 0.0])
    assert top_rel[2] + model.geom_size[tid][2] == pytest.approx(0.0, abs=1e-12)
    assert top_rel[0] - model.geom_size[tid][0] == pytest.approx(R + c, abs=1e-12)


@pytest.mark.parametrize("drive", ["ur5e", "wrist"])
def test_both_drives_carry_the_same_peg_plate_and_sensor(drive: str) -> None:
    spec = load_set("Q1")
    model, _ = build_model(spec, SceneConfig(drive=drive))
    info = scene_info(spec, SceneConfig(drive=drive))
    assert model.nu == 6
    for name in ("peg_plate", "tool", "hole_plate", info.flange_body):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name) >= 0
    for name in ("ft_force", "ft_torque"):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name) >= 0
    assert model.opt.timestep == pytest.approx(0.002)
    assert model.opt.ccd_tolerance <= 1e-8
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert np.all(model.geom_margin == 0.0)


def test_committed_models_regenerate_identically() -> None:
    for rel, text in model_files().items():
        committed = ROOT / "models" / rel
        assert committed.is_file(), f"{committed} missing: run `multipih generate-models`"
        assert committed.read_text(encoding="utf-8") == text, f"{rel} differs: regenerate"


def test_bad_scene_config_is_refused() -> None:
    from multipih.exceptions import ConfigError

    with pytest.raises(
        ConfigError, match=r"drive: expected one of \['ur5e', 'wrist'\], got 'kuka'"
    ):
        SceneConfig(drive="kuka")
    with pytest.raises(ConfigError, match="n_segments: expected an integer in"):
        SceneConfig(n_segments=4)


def test_a_board_is_solid_between_its_through_holes_and_open_in_them() -> None:
    """THT4: the quadtree tiles and the rings cover the board's top face everywhere outside the
    holes (a lead landing millimetres beside its hole finds the board), no tile reaches into a
    hole, and there is no hole bottom."""
    from multipih.model.scene import board_tiles

    spec = load_set("THT4")
    R = spec.hole_radius_m
    rings = ring_boxes(spec, 24, 0.01)
    tiles = board_tiles(spec, rings)
    centres = np.array([c for c, _ in tiles])
    halves = np.array([h for _, h in tiles])
    # no tile reaches into a hole
    for xy in spec.layout_m:
        gap = np.maximum(np.abs(centres - xy) - halves[:, None], 0.0)
        assert np.hypot(gap[:, 0], gap[:, 1]).min() >= R
    # every point of the board outside the (polygonal) holes is under a tile or a ring box
    rho = spec.hole_plate_radius_mm / 1000.0
    g = np.linspace(-rho, rho, 201)
    P = np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2)
    P = P[np.linalg.norm(P, axis=1) < rho - 1e-3]
    poly = R / math.cos(math.pi / 24)  # the rings' inner polygon reaches this far at its corners
    P = P[np.linalg.norm(P[:, None] - spec.layout_m[None], axis=-1).min(axis=1) > poly]
    covered = np.zeros(len(P), dtype=bool)
    for c, h in tiles:
        covered |= np.all(np.abs(P - c) <= h + 1e-12, axis=1)
    for boxes in rings:
        for centre, a, hr, ht in boxes:
            d = P - centre
            u = math.cos(a) * d[:, 0] + math.sin(a) * d[:, 1]
            v = -math.sin(a) * d[:, 0] + math.cos(a) * d[:, 1]
            covered |= (np.abs(u) <= hr + 1e-12) & (np.abs(v) <= ht + 1e-12)
    assert covered.all(), P[~covered][:5]
    model, _ = build_model(spec, SceneConfig(drive="wrist"))
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "hole_bottom") < 0
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "hole_board0") >= 0
