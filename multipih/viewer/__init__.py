"""The web view of episodes (viser): replay, live mode, HTML export.

- :class:`EpisodeViewer` — ``multipih view PATH``: the scene, a timeline, an episode picker,
  the wrist wrench and contact forces, uPlot plots, the config and outcome.
- :class:`LiveViewer` — ``push(...)`` every control step while an episode runs (~30 Hz redraws).
- :func:`export_html` — a self-contained HTML replay of the 3-D scene that opens offline.
- :class:`SceneModel` — the scene rebuilt from an episode's MJCF (no viser needed).
- :class:`TeachSession` / :class:`TeachApp` — ``multipih teach``: a person demonstrates stage 3
  in the browser, saved in the demonstrations format.

viser is imported only when a server starts. The viewer is the last layer: it may import all of
multipih; only the CLI imports it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover
    from multipih.viewer.app import EpisodeViewer, find_episodes
    from multipih.viewer.draw import FrameState, SceneNodes, episode_frame
    from multipih.viewer.export import export_html
    from multipih.viewer.live import LiveViewer
    from multipih.viewer.scene import SceneModel
    from multipih.viewer.server import ViewerError
    from multipih.viewer.teach import TeachApp, TeachSession

_WHERE = {
    "EpisodeViewer": "app",
    "find_episodes": "app",
    "FrameState": "draw",
    "SceneNodes": "draw",
    "episode_frame": "draw",
    "export_html": "export",
    "LiveViewer": "live",
    "SceneModel": "scene",
    "ViewerError": "server",
    "TeachApp": "teach",
    "TeachSession": "teach",
}


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        import importlib

        return getattr(importlib.import_module(f"multipih.viewer.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'multipih.viewer' has no attribute {name!r}")


__all__ = [
    "EpisodeViewer",
    "FrameState",
    "LiveViewer",
    "SceneModel",
    "SceneNodes",
    "TeachApp",
    "TeachSession",
    "ViewerError",
    "episode_frame",
    "export_html",
    "find_episodes",
]
