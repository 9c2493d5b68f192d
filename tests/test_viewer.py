"""The viewer without a browser: the scene from the MJCF, timeline helpers, the server side, CLI."""

from __future__ import annotations

import itertools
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
from multipih.viewer import monitor_track as mt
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


#: the test episode's monitor track: (where each run starts, as a fraction of the frames; the
#: state; its posterior); no reading before the first
MONITOR_RUNS = (
    (0.1, "touch", 0.81),
    (0.3, "tilted", 0.93),
    (0.55, "aligned", 0.88),
    (0.8, "seated", 0.97),
)


def monitor_run_frames(n: int) -> list[int]:
    """The first frame of each of :data:`MONITOR_RUNS` in an episode of ``n`` frames."""
    return [int(f * n) for f, _, _ in MONITOR_RUNS]


def with_test_monitor(ep: Episode) -> Episode:
    """``ep`` with a monitor track (:data:`MONITOR_RUNS`): no reading for the first tenth, then
    touch, tilted, aligned and seated, each with its own posterior."""
    from multipih.monitoring.labels import STATE_NAMES

    names = list(STATE_NAMES)
    n = ep.n_steps
    starts = monitor_run_frames(n)
    states = np.full(n, -1)
    proba = np.zeros((n, len(names)))
    for i, (_, name, p) in enumerate(MONITOR_RUNS):
        k0, k1 = starts[i], starts[i + 1] if i + 1 < len(starts) else n
        s = names.index(name)
        states[k0:k1] = s
        proba[k0:k1] = (1.0 - p) / (len(names) - 1)
        proba[k0:k1, s] = p
    return ep.with_monitor(
        states,
        proba,
        names,
        source="packaged",
        monitor_agreement=0.875,
        monitor_scored_steps=40,
        monitor_stage_conflict=0.05,
        monitor_conflicts="stage2:free=2",
        monitor_us_median=210.0,
    )


@pytest.fixture(scope="session")
def monitor_episodes(viewer_episodes: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with the staged episode carrying a monitor track (:func:`with_test_monitor`)."""
    folder = tmp_path_factory.mktemp("monitor_episodes")
    ep = with_test_monitor(Episode.load(viewer_episodes / "a_staged.npz"))
    ep.save(folder / "c_monitor.npz")
    return folder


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


def test_monitor_segments_are_the_runs_of_one_state_with_the_no_reading_stretch() -> None:
    t = np.arange(8) * 0.5
    segs = mt.monitor_segments(np.array([-1, -1, 0, 0, 3, 3, 3, 1]), t)
    assert [(sg.state, sg.k0, sg.k1) for sg in segs] == [
        (-1, 0, 2),
        (0, 2, 4),
        (3, 4, 7),
        (1, 7, 8),
    ]
    assert [(sg.t0_s, sg.t1_s) for sg in segs] == [(0, 1), (1, 2), (2, 3.5), (3.5, 3.5)]
    assert mt.monitor_segments(np.zeros(0), np.zeros(0)) == []
    with pytest.raises(DataFormatError, match="one state per frame"):
        mt.monitor_segments(np.zeros(3), t)


def test_no_monitor_track_without_a_monitor(staged: Episode) -> None:
    from multipih.viewer.story import EpisodeStory

    story = EpisodeStory(staged)
    assert mt.MonitorTrack.of(staged) is None and story.monitor is None
    assert story.payload["monitor"] is None
    assert "monitor" not in story.readout_html(50)
    assert "Contact-state monitor" not in tl.summary_markdown(staged.meta, staged.n_steps)


def test_the_monitor_track_segments_colours_and_posterior(monitor_episodes: Path) -> None:
    ep = Episode.load(monitor_episodes / "c_monitor.npz")
    track = mt.MonitorTrack.of(ep)
    assert track is not None and track.source == "packaged" and track.has_no_reading
    n = ep.n_steps
    names = ["no reading", "touch", "tilted", "aligned", "seated"]
    assert [track.names[sg.state] if sg.state >= 0 else "no reading" for sg in track.segments] == (
        names
    )
    starts = monitor_run_frames(n)
    assert [sg.k0 for sg in track.segments] == [0, *starts]
    assert track.segments[-1].k1 == n and track.segments[0].t0_s == ep["t_s"][0]
    assert len(set(track.colors)) == len(track.names)  # one colour per state
    assert track.colors[track.names.index("tilted")] == mt.MONITOR_STATE_COLORS["tilted"]
    assert np.isnan(track.chosen_proba[: starts[0]]).all()
    k_tilted = (starts[1] + starts[2]) // 2
    assert track.chosen_proba[k_tilted] == pytest.approx(0.93)
    full = tl.story_payload(ep, "c")
    payload = full["monitor"]
    assert payload["has_no_reading"] and payload["no_reading"]["name"] == mt.NO_READING
    assert [st["name"] for st in payload["states"]] == track.names
    seg = payload["segments"]
    assert [sg["s"] for sg in seg] == [sg.state for sg in track.segments]
    assert seg[0]["s"] == -1 and seg[0]["k1"] == starts[0]
    assert all(a["t1"] == b["t0"] for a, b in itertools.pairwise(seg))
    assert len(payload["p"]) == len(payload["s"]) == len(full["t"])
    i = full["k"].index(k_tilted)  # every frame (fewer than the plots' 2000 points)
    assert payload["p"][0] is None and payload["p"][i] == pytest.approx(0.93)
    assert "packaged" in payload["title"]


def test_the_readout_and_summary_name_the_monitor(monitor_episodes: Path) -> None:
    from multipih.viewer.story import EpisodeStory

    story = EpisodeStory(Episode.load(monitor_episodes / "c_monitor.npz"))

    def text(k: int) -> str:
        return re.sub(r"<[^>]+>", "", story.readout_html(k))

    starts = monitor_run_frames(story.ep.n_steps)
    k_tilted = (starts[1] + starts[2]) // 2
    assert "monitor: no reading yet" in text(0)
    assert "monitor: touch (0.81)" in text(starts[0])
    assert "monitor: tilted (0.93)" in text(k_tilted)
    assert "stage conflict" not in text(k_tilted)  # the test's stages are not the strategy's
    md = tl.summary_markdown(story.ep.meta, story.ep.n_steps)
    assert "**Contact-state monitor**" in md and "source: `packaged`" in md
    assert "87.5 % of 40 scored steps" in md
    assert "outside the strategy's stage: 5.0 % (stage2: free 2)" in md
    assert "median 210 µs" in md


def test_a_state_outside_the_stage_is_a_stage_conflict() -> None:
    names = ["free", "touch", "constrained", "tilted", "aligned", "seated"]
    proba = np.eye(6)[[5, 3, 3]]
    track = mt.MonitorTrack(names, np.array([5, 3, 3]), proba, np.arange(3.0), {"source": "f"})
    assert track.outside_stage(0, "stage2") and not track.outside_stage(1, "stage2")
    assert not track.outside_stage(0, "done")  # any state in the other phases
    line = re.sub(r"<[^>]+>", "", track.readout_html(0, "stage2", "S2 estimation"))
    assert line.endswith(
        "monitor: seated (1.00) · stage conflict (S2 estimation expects free, touch, "
        "constrained, tilted)"
    )
    with pytest.raises(DataFormatError, match="state indices in"):
        mt.MonitorTrack(names, np.array([0, 6, 3]), proba, np.arange(3.0))
    with pytest.raises(DataFormatError, match="expected state"):
        mt.MonitorTrack(names, np.array([0, 3]), proba, np.arange(3.0))
    assert mt.state_colors(["free", "x", "y"]) == ["#56b4e9", *mt.OTHER_STATE_COLORS[:2]]
    assert mt.conflict_counts("stage2:free=3;stage3:touch=1;junk") == {
        "stage2": [("free", 3)],
        "stage3": [("touch", 1)],
    }


def test_a_flickering_track_is_drawn_from_the_plots_frames() -> None:
    n = 3 * mt.MAX_SEGMENTS
    state = np.arange(n) % 2  # a new run every frame
    track = mt.MonitorTrack(["a", "b"], state, np.eye(2)[state], np.arange(n) * 0.01)
    assert len(track.segments) == n
    idx = tl.plot_indices(n, 1000)
    seg = track.payload(idx)["segments"]
    assert len(seg) <= idx.size
    assert seg[0]["k0"] == 0 and seg[-1]["k1"] == n
    assert all(a["k1"] == b["k0"] and a["t1"] == b["t0"] for a, b in itertools.pairwise(seg))


def test_events_get_human_names_including_a_jam_back_off():
    assert tl.event_name({"kind": "inserted"}) == "insertion declared complete"
    assert tl.event_name({"kind": "tare"}) == "tare (sensor zeroed)"
    assert (
        tl.event_name({"kind": "jam_backoff", "lift_m": 0.001, "n": 2})
        == "jam: back off 1.0 mm (#2)"
    )
    assert tl.event_name({"kind": "jam_backoff"}) == "jam"
    assert tl.event_name({"kind": "something_new"}) == "something new"
