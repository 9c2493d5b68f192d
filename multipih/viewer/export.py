"""A self-contained HTML replay of an episode's 3-D scene (viser's scene serializer).

The file holds viser's client (one HTML page, no network access) and the recorded scene: the
meshes once, then the moving bodies' poses and the arrows at ``fps`` frames per second of
episode time. It opens offline in a browser, with viser's own play bar.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from multipih.exceptions import ConfigError
from multipih.experiment.episode import Episode
from multipih.viewer.app import scene_model_of
from multipih.viewer.draw import SceneNodes, camera_for, episode_frame
from multipih.viewer.server import DEFAULT_HOST, ViewerError, start_server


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
    server = start_server(DEFAULT_HOST, 0, label="multipih export")  # loopback, any port; no client
    try:
        nodes = SceneNodes(server, model)
        pos, look = camera_for(model, episode["q"][0] if episode.n_steps else None)
        server.initial_camera.position = pos
        server.initial_camera.look_at = look
        t = np.asarray(episode["t_s"], dtype=float)
        n = episode.n_steps
        if n:
            nodes.update(episode_frame(episode, 0))
        serializer = server.get_scene_serializer()
        if n > 1:
            frame_dt = 1.0 / fps
            times = np.arange(t[0], t[-1], frame_dt * speed)
            ks = np.unique(np.clip(np.searchsorted(t, times), 0, n - 1))
            ks = np.append(ks, n - 1) if ks[-1] != n - 1 else ks
            for k in ks:
                nodes.update(episode_frame(episode, int(k)))
                serializer.insert_sleep(frame_dt)
        html = _with_camera(serializer.as_html(dark_mode=dark_mode), pos, look)
    finally:
        server.stop()
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(out.name + ".part")
        tmp.write_text(html, encoding="utf-8")
        tmp.replace(out)
    except OSError as exc:
        raise ViewerError(
            f"--export-html: cannot write {str(out)!r} ({exc.strerror or exc})"
        ) from None
    return out


__all__ = ["export_html"]
