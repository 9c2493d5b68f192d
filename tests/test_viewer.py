"""The viewer without a browser: the scene from the MJCF, timeline helpers, the server side, CLI."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import Episode, EpisodeRecorder
from multipih.sim import InitialDeviation, Outcome, OutcomeKind, PoseIncrement, Sim
from multipih.viewer import timeline as tl
from multipih.viewer.scene import SceneModel, _box, _cylinder

PEG_RGBA = ((0.95, 0.55, 0.1), (0.95, 0.8, 0.2))  # the MJCF's peg colours (pair, others)


def record_episode(
    sim: Sim, *, seed: int, tilt_rad: float = 0.0, max_steps: int = 2500, staged: bool = True
) -> Episode:
    """A short scripted press-down episode; ``staged`` labels three stages, s_p, branch, θ̂."""
    length = sim.peg_set.peg_length_m
    obs = sim.reset(
        seed, InitialDeviation(grasp_tilt_rad=tilt_rad, start_h_m=(0.0, 0.0, length + 5e-4))
    )
    rec = EpisodeRecorder(sim, seed=seed, controller={"kind": "scripted press", "dz_m": -1e-5})
    cmd = np.array([0.0, 0.0, -1e-5, 0.0, 0.0, 0.0])
    k = 0
    while not sim.done and k < max_steps:
        obs = sim.step(PoseIncrement(cmd))
        if staged:
            stage = "contact_adjustment" if k < 60 else "estimation" if k < 120 else "insertion"
            s_p = 0.5 + 0.5 * np.sin(k / 20.0) if stage == "insertion" else float("nan")
            branch = (1 if s_p > 0.5 else 0) if stage == "insertion" else -1
            rec.record(obs, cmd, stage=stage, substate="press", s_p=s_p, branch=branch)
            if k == 100:
                rec.event(obs.t_s, "tilt_estimate", theta_rad=tilt_rad + 0.001)
        else:
            rec.record(obs, cmd, stage="press")
        k += 1
    outcome = sim.outcome if sim.done else Outcome(OutcomeKind.ABORTED, obs.t_s, "test stop")
    return rec.finish(outcome)


@pytest.fixture(scope="session")
def viewer_episodes(tiny_wrist_sim: Sim, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with two episodes: a staged success and a plain aborted one."""
    folder = tmp_path_factory.mktemp("episodes")
    record_episode(tiny_wrist_sim, seed=1).save(folder / "a_staged.npz")
    record_episode(tiny_wrist_sim, seed=2, tilt_rad=0.002, max_steps=300, staged=False).save(
        folder / "b_plain.npz"
    )
    return folder


@pytest.fixture(scope="module")
def staged(viewer_episodes: Path) -> Episode:
    return Episode.load(viewer_episodes / "a_staged.npz")


def _scene(ep: Episode) -> SceneModel:
    m = ep.meta
    return SceneModel(m["mjcf"], m["joint_names"], m["peg_plate_pose"], m["hole_plate_pose"])


def test_primitives_are_closed_with_outward_faces() -> None:
    for verts, faces in (_box(np.array([0.1, 0.2, 0.3])), _cylinder(0.05, 0.1, 24)):
        tri = verts[faces]
        normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        centroid = tri.mean(axis=1)
        assert np.all(np.einsum("ij,ij->i", normal, centroid) > 0)  # convex, centred: outward
        # closed: the enclosed volume (divergence theorem) is the solid's
        vol = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
        assert vol > 0
    v, f = _box(np.array([0.1, 0.2, 0.3]))
    tri = v[f]
    vol = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
    assert vol == pytest.approx(0.2 * 0.4 * 0.6)


def test_scene_has_the_pegs_in_their_colours_and_skips_invisible_geoms(staged: Episode) -> None:
    scene = _scene(staged)
    m = scene.model
    visible = [g for g in range(m.ngeom) if m.geom_rgba[g, 3] > 0 and m.geom_group[g] < 3]
    drawable = [g for g in visible if m.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]
    assert sum(bm.n_geoms for bm in scene.meshes) == len(drawable) < m.ngeom
    peg = [bm for bm in scene.meshes if bm.body == "peg_plate" and bm.rgba[:3] in PEG_RGBA]
    assert sum(bm.n_geoms for bm in peg) == staged.meta["n_pegs"] == 3
    names = [scene.body_names[b] for b in scene.moving_bodies]
    assert "peg_plate" in names and "hole_plate" not in names
    assert "hole_plate" in [scene.body_names[b] for b in scene.static_bodies]


def test_scene_frames_follow_the_recorded_peg_frame(staged: Episode) -> None:
    """Forward kinematics of q[k] puts the nominal peg frame where the episode measured it."""
    scene = _scene(staged)
    sid = mujoco.mj_name2id(scene.model, mujoco.mjtObj.mjOBJ_SITE, "peg_nominal")
    assert sid >= 0
    for k in (0, staged.n_steps // 2, staged.n_steps - 1):
        scene.kinematics(staged["q"][k])
        np.testing.assert_allclose(
            scene.data.site_xpos[sid], staged["pos_world_pbar"][k], atol=1e-5
        )  # within 10 µm: the robot's measured pose, drawn from the recorded joints
    z0 = scene.kinematics(staged["q"][0])[0][scene.body_names.index("peg_plate"), 2].copy()
    z1 = scene.kinematics(staged["q"][-1])[0][scene.body_names.index("peg_plate"), 2]
    assert z1 < z0 - 5e-3  # pressed down by millimetres


def test_a_bad_mjcf_or_joint_is_a_data_format_error(staged: Episode) -> None:
    with pytest.raises(DataFormatError, match="does not compile"):
        SceneModel("<mujoco><nonsense/></mujoco>", [])
    with pytest.raises(DataFormatError, match="joint 'nope' not in the mjcf"):
        SceneModel(staged.meta["mjcf"], ["nope"])


def test_timeline_helpers(staged: Episode) -> None:
    changes = tl.stage_changes(staged["stage"])
    assert list(changes) == [60, 120]
    ev = tl.event_indices(staged.meta, staged["t_s"])
    assert list(ev) == [100]
    assert tl.next_change(changes, 0, staged.n_steps, ev) == 60
    assert tl.next_change(changes, 60, staged.n_steps, ev) == 100
    assert tl.next_change(changes, 130, staged.n_steps, ev) == staged.n_steps - 1
    assert tl.prev_change(changes, 110, ev) == 100 and tl.prev_change(changes, 10, ev) == 0
    idx = tl.plot_indices(12_000, 2000)
    assert idx[0] == 0 and idx[-1] == 11_999 and len(idx) <= 2000
    assert tl.tilt_estimates(staged.meta) == [(pytest.approx(staged["t_s"][100]), 0.001)]
    plots = tl.plots(staged)
    assert len(plots) == 6
    for p in plots:
        assert all(len(v) == len(p.t_s) for v in p.series.values())
    theta = plots[-1].series["θ estimate"]
    assert np.isnan(theta[0]) and theta[-1] == pytest.approx(np.degrees(0.001))
    md = tl.summary_markdown(staged.meta, staged.n_steps)
    assert f"**Outcome: {staged.outcome['kind']}**" in md and "θ estimate: θ̂" in md
    assert "theta_deg=" in md and "theta_rad" not in md  # degrees, as the readout


def test_empty_series_are_accepted(viewer_episodes: Path) -> None:
    plain = Episode.load(viewer_episodes / "b_plain.npz")
    plots = tl.plots(plain)
    assert "no stage 3" in plots[4].title and "no estimate" in plots[5].title
    assert tl.stage_changes(plain["stage"]).size == 0
    assert tl.true_tilt_rad(plain.meta) == pytest.approx(0.002)


def test_find_episodes_labels_and_bad_input(viewer_episodes: Path, tmp_path: Path) -> None:
    from multipih.viewer.app import find_episodes

    entries, bad = find_episodes(viewer_episodes)
    assert [e.path.name for e in entries] == ["a_staged.npz", "b_plain.npz"] and not bad
    assert "success" in entries[0].label and "aborted" in entries[1].label
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    (tmp_path / "ok.npz").write_bytes((viewer_episodes / "b_plain.npz").read_bytes())
    entries, bad = find_episodes(tmp_path)
    assert [e.path.name for e in entries] == ["ok.npz"] and "junk.npz" in bad[0]
    (tmp_path / "ok.npz").unlink()
    with pytest.raises(DataFormatError, match="truncated or not an episode file"):
        find_episodes(tmp_path)
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(DataFormatError, match="no episode files"):
        find_episodes(empty)
    with pytest.raises(DataFormatError, match="expected an episode file or a folder"):
        find_episodes(tmp_path / "missing")


def _cli(*args: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "multipih.cli", "view", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def test_cli_bad_input_is_one_line_and_nonzero(viewer_episodes: Path, tmp_path: Path) -> None:
    (tmp_path / "bad.npz").write_bytes(b"\x00" * 100)
    (tmp_path / "empty").mkdir()
    for path in (tmp_path / "missing.npz", tmp_path / "empty", tmp_path / "bad.npz"):
        r = _cli(str(path))
        assert r.returncode == 2, r
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert r.stderr.startswith("multipih view: error:")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        r = _cli(str(viewer_episodes), "--port", str(port))
    assert r.returncode == 2 and "already in use" in r.stderr and "Traceback" not in r.stderr


def test_cli_help_says_loopback_unless_host() -> None:
    r = _cli("--help")
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    assert "127.0.0.1" in text and "unless --host is given explicitly" in text


def test_viewer_server_moves_the_scene_and_switches_episodes(viewer_episodes: Path) -> None:
    from multipih.viewer.app import EpisodeViewer

    v = EpisodeViewer(viewer_episodes, port=0)
    try:
        assert v.server.get_host() == "127.0.0.1"
        peg = v.nodes.bodies[v.nodes.model.body_names.index("peg_plate")]
        z0 = float(peg.position[2])
        v.slider.value = v.episode.n_steps - 1  # as the browser would: the callback draws
        assert v.frame == v.episode.n_steps - 1 and float(peg.position[2]) < z0 - 5e-3
        assert v.show_frame(10) > 0 and v.frame == 10
        v.slider.value = tl.next_change(v._changes, v.frame, v.episode.n_steps, v._events)
        assert v.frame == 60
        n0 = v.episode.n_steps
        v.picker.value = v.entries[1].label
        assert v.index == 1 and v.episode.n_steps != n0 and v.frame == 0
        assert "aborted" in v.summary.content
    finally:
        v.close()


def test_live_viewer_redraws_at_most_at_its_rate(staged: Episode) -> None:
    from multipih.viewer.live import LiveViewer

    m = staged.meta
    with LiveViewer(
        m["mjcf"],
        joint_names=m["joint_names"],
        peg_plate_pose=m["peg_plate_pose"],
        hole_plate_pose=m["hole_plate_pose"],
        port=0,
        rate_hz=30.0,
    ) as live:
        for k in range(staged.n_steps):
            live.push(
                float(staged["t_s"][k]),
                staged["q"][k],
                wrench_pbar=staged["wrench_pbar"][k],
                pos_world_pbar=staged["pos_world_pbar"][k],
                quat_world_pbar=staged["quat_world_pbar"][k],
            )
        live.flush()
        assert live.n_pushed == staged.n_steps
        assert 1 <= live.n_drawn < staged.n_steps / 4
        peg = live.nodes.bodies[live.model.body_names.index("peg_plate")]
        pos, _ = live.model.kinematics(staged["q"][-1])
        np.testing.assert_allclose(peg.position, pos[live.model.body_names.index("peg_plate")])


def test_live_viewer_follows_the_sim_across_resets(tiny_wrist_sim: Sim) -> None:
    """Made before the reset (as ``demo --view`` does), it picks up the new grasp error."""
    from multipih.viewer.live import LiveViewer

    sim = tiny_wrist_sim
    sim.reset(3, InitialDeviation(start_h_m=(0.0, 0.0, sim.peg_set.peg_length_m + 5e-4)))
    with LiveViewer.for_sim(sim, port=0, rate_hz=1e6) as live:
        obs = sim.reset(
            4,
            InitialDeviation(
                grasp_tilt_rad=0.02, start_h_m=(0.0, 0.0, sim.peg_set.peg_length_m + 2e-3)
            ),
        )
        for _ in range(20):
            obs = sim.step(PoseIncrement(np.array([0.0, 0.0, -1e-5, 0.0, 0.0, 0.0])))
            live.on_step(obs, None)
        live.flush()
        assert live.n_pushed == 20 and live.n_drawn >= 2
        bid = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_BODY, "peg_plate")
        np.testing.assert_allclose(live.model.model.body_quat[bid], sim.model.body_quat[bid])
        assert live.readout.content.startswith("**t = ")


def test_export_html_is_self_contained(staged: Episode, tmp_path: Path) -> None:
    from multipih.viewer.export import export_html

    out = export_html(staged, tmp_path / "sub" / "replay.html", fps=10)
    html = out.read_text()
    assert "__VISER_EMBED_DATA__" in html and "initialCameraPosition" in html
    urls = set(re.findall(r"https?://[a-z0-9.-]+", html))
    assert urls <= {"http://www.w3.org"}, urls  # SVG namespaces only: nothing to fetch
    refs = re.findall(r"<(?:script|link)[^>]*?(?:src|href)=\"([^\"]{0,40})", html)
    assert all(r.startswith("data:") for r in refs), refs  # inline data only
