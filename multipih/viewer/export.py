"""A self-contained HTML replay of an episode (viser's scene serializer plus our story panel).

The file holds viser's client (one HTML page, no network access) and the recorded scene: the
meshes once, then the moving bodies' poses, the arrows, the peg colours and the plate at θ̂ at
``fps`` frames per second of episode time, with viser's own play bar. The story panel's code
and data (the readout of every recorded frame, the stage bands, the plots, the named events)
are one more recorded message: a floating panel follows the play bar, and a click on a plot
seeks it.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.episode import Episode
from multipih.viewer.app import scene_model_of
from multipih.viewer.draw import SceneNodes, camera_for, episode_frame
from multipih.viewer.scene import SceneModel
from multipih.viewer.server import DEFAULT_HOST, ViewerError, run_javascript, start_server
from multipih.viewer.story import EpisodeStory
from multipih.viewer.story_js import SOURCE as STORY_JS
from multipih.viewer.timeline import StageSpan, bands_css


def _with_camera(html: str, position: np.ndarray, look_at: np.ndarray) -> str:
    """Start the offline page at our camera.

    The embedded player ignores the recorded initial-camera messages (viser 1.1.1), but reads
    ``?initialCameraPosition=…&initialCameraLookAt=…`` from the URL: a small script sets them
    before the client starts, unless the URL already has them.
    """
    pos = ",".join(f"{v:.4f}" for v in position)
    look = ",".join(f"{v:.4f}" for v in look_at)
    script = (
        "<script>(function(){var p=new URLSearchParams(location.search);"
        f'if(!p.has("initialCameraPosition")){{p.set("initialCameraPosition","{pos}");'
        f'p.set("initialCameraLookAt","{look}");'
        'try{history.replaceState(null,"",location.pathname+"?"+p.toString()+location.hash);}catch(e){}}'
        "})();</script>"
    )
    i = html.index("</head>")
    return html[:i] + script + html[i:]


def _readouts(story: EpisodeStory, model: SceneModel, ks: np.ndarray) -> list[str]:
    """The readout of each recorded frame (its peg states from the model's kinematics)."""
    ep = story.ep
    out = []
    for k in ks:
        state = episode_frame(ep, int(k))
        model.kinematics(np.asarray(state.q, dtype=float))
        if state.peg_depth_m is None:
            raise DataFormatError(f"episode frame {int(k)}: expected peg depths, got none")
        pegs = model.peg_states(state.peg_depth_m, state.contact_pos, story.seated_m)
        out.append(story.readout_html(int(k), pegs))
    return out


def _story_config(story: EpisodeStory, ks: np.ndarray, readouts: list[str], frame_dt: float) -> str:
    """The story panel's ``install`` argument (JSON): the payload, the readout and time of every
    recorded frame, the play bar's stage bands (the bar runs over recording time: frame i is
    shown from ``i · frame_dt`` on)."""
    t = story.t_s
    frame_t = [float(t[k]) for k in ks]
    spans = []
    for sp in story.spans:
        inside = np.flatnonzero((ks >= sp.k0) & (ks < sp.k1))
        if inside.size:
            t0, t1 = inside[0] * frame_dt, (inside[-1] + 1) * frame_dt
            spans.append(StageSpan(sp.name, sp.label, sp.short, 0, 0, t0, t1, sp.color))
    out = story.ep.outcome
    e = html.escape
    cfg = {
        "mode": "export",
        "title": f"<b>{e(str((story.ep.meta.get('set') or {}).get('name', '')))}</b> · "
        f"outcome <b>{e(str(out.get('kind', '?')))}</b> at "
        f"{float(out.get('t_s', float('nan'))):.2f} s: {e(str(out.get('message', '')))}",
        "payload": story.payload,
        "frame_dt": frame_dt,
        "frame_k": [int(k) for k in ks],
        "frame_t": frame_t,
        "readouts": readouts,
        "bar_bands": bands_css(spans, 0.0, max(len(ks), 1) * frame_dt, key="t"),
    }
    return json.dumps(cfg, separators=(",", ":"))


def export_html(
    episode: Episode,
    out: str | Path,
    *,
    fps: float = 25.0,
    speed: float = 1.0,
    dark_mode: bool = False,
) -> Path:
    """Write the replay of ``episode`` to ``out`` (an ``.html`` file).

    Args:
        episode: the episode.
        out: the output path (its folder is created).
        fps: frames per second of replay time.
        speed: replay speed (2.0 plays twice as fast as the episode ran).
        dark_mode: viser's dark theme.

    Returns:
        The path written.

    Raises:
        ConfigError: fps or speed not positive.
        ViewerError: the file cannot be written.
    """
    if not fps > 0:
        raise ConfigError(f"fps: expected > 0, got {fps}")
    if not speed > 0:
        raise ConfigError(f"speed: expected > 0, got {speed}")
    out = Path(out)
    model = scene_model_of(episode)
    story = EpisodeStory(episode, str(out.name))
    server = start_server(DEFAULT_HOST, 0, label="multipih export")  # loopback, any port; no client
    try:
        nodes = SceneNodes(server, model, seated_m=story.seated_m)
        pos, look = camera_for(model, episode["q"][0] if episode.n_steps else None)
        server.initial_camera.position = pos
        server.initial_camera.look_at = look
        t = np.asarray(episode["t_s"], dtype=float)
        n = episode.n_steps
        frame_dt = 1.0 / fps
        if n > 1:
            times = np.arange(t[0], t[-1], frame_dt * speed)
            ks = np.unique(np.clip(np.searchsorted(t, times), 0, n - 1))
            ks = np.append(ks, n - 1) if ks[-1] != n - 1 else ks
        else:
            ks = np.zeros(min(n, 1), dtype=int)
        shown: float | None = None
        if n:
            source = STORY_JS + "\nwindow.multipihStory.install("
            source += _story_config(story, ks, _readouts(story, model, ks), frame_dt) + ");"
            run_javascript(server, source)
        for k in ks:
            est = story.estimate_index(int(k))
            th = story.theta_hat_rad(int(k))
            if th is not None and th != shown:
                shown = th
                nodes.set_ghost(model.T_tool_plate(th), model.site_parent("peg_nominal") or "tool")
            state = episode_frame(episode, int(k))
            state.ghost = est > 0
            nodes.update(state)
            if k == ks[0]:
                serializer = server.get_scene_serializer()
            serializer.insert_sleep(frame_dt)
        if not n:
            serializer = server.get_scene_serializer()
        page = _with_camera(serializer.as_html(dark_mode=dark_mode), pos, look)
    finally:
        server.stop()
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(out.name + ".part")
        tmp.write_text(page, encoding="utf-8")
        tmp.replace(out)
    except OSError as exc:
        raise ViewerError(
            f"--export-html: cannot write {str(out)!r} ({exc.strerror or exc})"
        ) from None
    return out


__all__ = ["export_html"]
