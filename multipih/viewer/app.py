"""The episode viewer: a viser app over one episode file or a folder of them.

The server holds the state (one shared timeline for every connected browser); each slider move
runs forward kinematics once and sends one batch of pose and arrow updates.
"""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import Episode, episode_files
from multipih.viewer import timeline as tl
from multipih.viewer.draw import CAMERA_PRESETS, SceneNodes, camera_preset, episode_frame
from multipih.viewer.scene import PEG_PLATE, SceneModel
from multipih.viewer.server import (
    DEFAULT_HOST,
    DEFAULT_PORT,
    notify_all,
    run_javascript,
    serve_until_interrupt,
    start_server,
    url_of,
)
from multipih.viewer.story import EpisodeStory, peg_state_legend_html
from multipih.viewer.story_js import SOURCE as STORY_JS

SPEEDS = ("0.1x", "0.25x", "0.5x", "1x", "2x", "5x", "10x")
PLAY_RATE_HZ = 30.0


@dataclass(frozen=True)
class EpisodeEntry:
    """An episode file the picker lists: its path and label (with the outcome)."""

    path: Path
    label: str


def find_episodes(path: str | Path) -> tuple[list[EpisodeEntry], list[str]]:
    """The readable episodes at ``path`` (a file or a folder) and a message per unreadable one.

    Raises:
        DataFormatError: the path does not exist, the folder has no ``.npz`` files, or none is
            a readable episode.
    """
    p = Path(path)
    files = episode_files(p)
    if not files:
        raise DataFormatError(f"episodes: no episode files (*.npz) in folder {str(p)!r}")
    root = p if p.is_dir() else None
    entries, bad = [], []
    labels: set[str] = set()
    for f in files:
        try:
            meta = tl.read_meta(f)
        except DataFormatError as exc:
            bad.append(str(exc))
            continue
        label = tl.episode_label(f, meta, root)
        while label in labels:  # dropdown values must be unique
            label += " "
        labels.add(label)
        entries.append(EpisodeEntry(f, label))
    if not entries:
        raise DataFormatError(
            bad[0]
            if len(bad) == 1
            else f"episodes: none of the {len(files)} .npz files in {str(p)!r} is readable "
            f"({bad[0]})"
        )
    return entries, bad


def load_first(entries: list[EpisodeEntry]) -> tuple[list[EpisodeEntry], Episode, list[str]]:
    """Load the first readable episode of ``entries``: the entries without the unreadable ones
    before it (a file whose arrays are damaged has a readable ``meta``, so
    :func:`find_episodes` lists it), that episode, and a message per file skipped.

    Raises:
        DataFormatError: no entry loads.
    """
    bad: list[str] = []
    for i, entry in enumerate(entries):
        try:
            ep = Episode.load(entry.path)
        except DataFormatError as exc:
            bad.append(str(exc))
            continue
        return entries[i:], ep, bad
    if len(bad) == 1:
        raise DataFormatError(bad[0])
    first = f" ({bad[0]})" if bad else ""
    raise DataFormatError(f"episodes: none of the {len(entries)} episode files loads{first}")


def scene_model_of(ep: Episode) -> SceneModel:
    """The :class:`SceneModel` of an episode."""
    meta = ep.meta
    q = ep["q"]
    joints = list(meta.get("joint_names") or [])
    if q.ndim != 2 or q.shape[1] != len(joints):
        raise DataFormatError(
            f"episode: q has shape {q.shape}, expected (N, {len(joints)}) for joint_names"
        )
    return SceneModel(meta["mjcf"], joints, meta.get("peg_plate_pose"), meta.get("hole_plate_pose"))


class EpisodeViewer:
    """A viser server that replays episodes.

    Args:
        path: an episode file or a folder of them.
        host: interface to bind (loopback by default; pass another explicitly to share).
        port: TCP port (0 = any free port).

    Raises:
        DataFormatError: no readable episode at ``path``, or the first one is malformed.
        ViewerError: the port is taken or the host cannot be bound.
    """

    def __init__(
        self, path: str | Path, *, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT
    ) -> None:
        entries, self.unreadable = find_episodes(path)
        # fail before the server starts if none loads; skip (and report) damaged ones
        self.entries, self.episode, skipped = load_first(entries)
        self.unreadable += skipped
        self.server = start_server(host, port, label="multipih view")
        run_javascript(self.server, STORY_JS + '\nwindow.multipihStory.install({mode: "live"});')
        self._lock = threading.RLock()
        self.frame = -1
        self.index = -1
        self.playing = False
        self.client_events = 0  # GUI events that came from a browser (for tests)
        self.last_update_s = 0.0
        self.nodes: SceneNodes | None = None
        self.story: EpisodeStory | None = None
        self.camera_name = "front"
        self._camera: tuple[np.ndarray, np.ndarray] | None = None
        self._follow_offset = np.zeros(3)
        self._model_key = ""
        self._ghost_theta: float | None = None
        self._build_gui()
        self._set_episode(0, self.episode)
        self._stop = threading.Event()
        self._player = threading.Thread(
            target=self._play_loop, name="multipih-view-play", daemon=True
        )
        self._player.start()

        @self.server.on_client_connect
        def _(client: Any) -> None:
            cam = self._camera
            if cam is not None:
                client.camera.position = cam[0]
                client.camera.look_at = cam[1]

    @property
    def url(self) -> str:
        return url_of(self.server)

    # --- GUI ---------------------------------------------------------------------------

    def _build_gui(self) -> None:
        gui = self.server.gui
        # the readout and the timeline stay on top: the panels below open in tabs
        self.picker: Any = gui.add_dropdown(
            "Episode", [e.label for e in self.entries], initial_value=self.entries[0].label
        )
        self.readout: Any = gui.add_html("")
        self.slider: Any = gui.add_slider("Frame", min=0, max=1, step=1, initial_value=0)
        self.play_button: Any = gui.add_button("Play", hint="play / pause the episode")
        self.speed: Any = gui.add_dropdown("Speed", SPEEDS, initial_value="1x")
        self.prev_button: Any = gui.add_button(
            "◀ Previous event", hint="the previous stage change or event"
        )
        self.next_button: Any = gui.add_button(
            "Next event ▶", hint="the next stage change or event (its name is in the readout)"
        )
        self.camera: Any = gui.add_button_group("Camera", CAMERA_PRESETS)
        tabs = gui.add_tab_group()
        self.plot_tab: Any = tabs.add_tab("Plots")
        with self.plot_tab:
            self.story_html: Any = gui.add_html("")
        with tabs.add_tab("Display"):
            self.show_arm: Any = gui.add_checkbox("Arm", initial_value=True)
            self.hole_xray: Any = gui.add_checkbox(
                "See-through hole plate", initial_value=False, hint="shows the pegs in the holes"
            )
            self.xray: Any = gui.add_checkbox("See-through tool", initial_value=True)
            self.show_pegs: Any = gui.add_checkbox("Peg states (colours)", initial_value=True)
            self.show_ghost: Any = gui.add_checkbox(
                "Plate at θ̂ (green, after the estimate)", initial_value=True
            )
            self.show_wrench: Any = gui.add_checkbox(
                "Wrist wrench (red force, violet moment)", initial_value=True
            )
            self.show_contacts: Any = gui.add_checkbox("Contact forces (blue)", initial_value=True)
            self.force_scale: Any = gui.add_slider(
                "Wrench arrows [mm/√N]", min=1.0, max=30.0, step=0.5, initial_value=10.0
            )
            self.contact_scale: Any = gui.add_slider(
                "Contact arrows [mm/√N]", min=0.5, max=10.0, step=0.5, initial_value=3.0
            )
            gui.add_html(peg_state_legend_html())
        with tabs.add_tab("Config and outcome"):
            self.summary: Any = gui.add_markdown("")

        def from_client(event: Any) -> None:
            if event.client is not None:
                self.client_events += 1

        @self.slider.on_update
        def _(event: Any) -> None:
            from_client(event)
            self.show_frame(int(self.slider.value))

        @self.play_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.set_playing(not self.playing)

        @self.next_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.jump(+1)

        @self.prev_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.jump(-1)

        @self.camera.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.set_camera(str(self.camera.value))

        @self.picker.on_update
        def _(event: Any) -> None:
            from_client(event)
            labels = [e.label for e in self.entries]
            i = labels.index(self.picker.value)
            if i != self.index:
                self.select(i)

        @self.show_arm.on_update
        def _(_: Any) -> None:
            if self.nodes is not None:
                self.nodes.set_arm_visible(bool(self.show_arm.value))

        @self.hole_xray.on_update
        def _(event: Any) -> None:
            from_client(event)
            if self.nodes is not None:
                self.nodes.set_hole_xray(bool(self.hole_xray.value))

        @self.xray.on_update
        def _(_: Any) -> None:
            if self.nodes is not None:
                self.nodes.set_xray(bool(self.xray.value))

        @self.show_pegs.on_update
        def _(_: Any) -> None:
            self._redraw_with(show_peg_states=bool(self.show_pegs.value))

        @self.show_ghost.on_update
        def _(_: Any) -> None:
            self._redraw_with(show_ghost=bool(self.show_ghost.value))

        @self.show_wrench.on_update
        def _(_: Any) -> None:
            self._redraw_with(show_wrench=bool(self.show_wrench.value))

        @self.show_contacts.on_update
        def _(_: Any) -> None:
            self._redraw_with(show_contacts=bool(self.show_contacts.value))

        @self.force_scale.on_update
        def _(_: Any) -> None:
            self._redraw_with(force_scale=float(self.force_scale.value) * 1e-3)

        @self.contact_scale.on_update
        def _(_: Any) -> None:
            self._redraw_with(contact_scale=float(self.contact_scale.value) * 1e-3)

    def _redraw_with(self, **attrs: Any) -> None:
        with self._lock:
            if self.nodes is None:
                return
            for name, value in attrs.items():
                setattr(self.nodes, name, value)
            k = max(self.frame, 0)
            self.frame = -1
            self.show_frame(k)

    def jump(self, direction: int) -> str:
        """Go to the next (``+1``) or previous (``-1``) stage change or event; returns its name."""
        with self._lock:
            story = self.story
            if story is None:
                return ""
            k, name = (story.next_event if direction > 0 else story.prev_event)(self.frame)
            self.slider.value = k
            return name

    # --- camera ------------------------------------------------------------------------

    def set_camera(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Point every browser's camera at preset ``name`` (one of ``CAMERA_PRESETS``);
        ``follow`` keeps it near the peg plate as the frames change."""
        with self._lock:
            if self.nodes is None:
                raise DataFormatError("no episode shown")
            q = self.episode["q"][max(self.frame, 0)] if self.episode.n_steps else None
            pos, look = camera_preset(self.nodes.model, name, q)
            self.camera_name = name
            self._follow_offset = pos - look
            self._aim(pos, look)
            return pos, look

    def _aim(self, pos: np.ndarray, look: np.ndarray) -> None:
        self._camera = (pos, look)
        self.server.initial_camera.position = pos
        self.server.initial_camera.look_at = look
        for client in self.server.get_clients().values():
            with client.atomic():
                client.camera.position = pos
                client.camera.look_at = look

    # --- episodes ----------------------------------------------------------------------

    def select(self, index: int) -> None:
        """Show episode ``index`` of :attr:`entries` (a bad file: a notification, no change)."""
        with self._lock:
            entry = self.entries[index]
            try:
                ep = Episode.load(entry.path)
                self._set_episode(index, ep)
            except DataFormatError as exc:
                notify_all(self.server, "Cannot show this episode", str(exc), color="red")

    def _set_episode(self, index: int, ep: Episode) -> None:
        key = (
            ep.meta["mjcf"]
            + repr(ep.meta.get("peg_plate_pose"))
            + repr(ep.meta.get("hole_plate_pose"))
            + repr(ep.meta.get("joint_names"))
        )
        with self._lock:
            self.set_playing(False)
            story = EpisodeStory(ep, f"{self.entries[index].path}")
            if self.nodes is None or key != self._model_key:
                model = scene_model_of(ep)
                if self.nodes is not None:
                    old = self.nodes
                    self.nodes = None
                    old.remove()
                self.nodes = SceneNodes(
                    self.server,
                    model,
                    force_scale=float(self.force_scale.value) * 1e-3,
                    contact_scale=float(self.contact_scale.value) * 1e-3,
                    xray=bool(self.xray.value),
                    hole_xray=bool(self.hole_xray.value),
                )
                self.nodes.show_wrench = bool(self.show_wrench.value)
                self.nodes.show_contacts = bool(self.show_contacts.value)
                self.nodes.show_peg_states = bool(self.show_pegs.value)
                self.nodes.show_ghost = bool(self.show_ghost.value)
                self.nodes.set_arm_visible(bool(self.show_arm.value))
                self._model_key = key
                if ep.n_steps:
                    pos, look = camera_preset(model, self.camera_name, ep["q"][0])
                    self._follow_offset = pos - look
                    self._aim(pos, look)
            self.nodes.seated_m = story.seated_m
            self.nodes.set_ghost(None)
            self._ghost_theta = None
            self.episode = ep
            self.story = story
            self.index = index
            if self.picker.value != self.entries[index].label:
                self.picker.value = self.entries[index].label
            # kept for callers of the old timeline helpers
            self._changes = tl.stage_changes(ep["stage"])
            self._events = tl.event_indices(ep.meta, ep["t_s"])
            n = ep.n_steps
            self.slider.max = max(n - 1, 1)
            self.slider.disabled = n < 2
            self.summary.content = tl.summary_markdown(ep.meta, n)
            self._set_story_panel(story)
            self.frame = -1
            if self.slider.value != 0:
                self.slider.value = 0  # calls show_frame(0)
            else:
                self.show_frame(0)

    def _set_story_panel(self, story: EpisodeStory) -> None:
        payload = dict(story.payload, slider=self.slider._impl.uuid)
        data = json.dumps(payload, separators=(",", ":")).replace("</", "<\\/")
        self.story_html.content = (
            '<div class="multipih-story-root" style="width:100%"></div>'
            f'<script type="application/json" class="multipih-story-data" '
            f'data-id="{payload["id"]}">{data}</script>'
        )

    # --- timeline ----------------------------------------------------------------------

    def show_frame(self, k: int) -> float:
        """Draw frame ``k`` of the current episode; returns the server-side time it took [s]."""
        t0 = time.perf_counter()
        with self._lock:
            ep = self.episode
            story = self.story
            k = int(np.clip(k, 0, ep.n_steps - 1)) if ep.n_steps else 0
            if k == self.frame or self.nodes is None or story is None or ep.n_steps == 0:
                return 0.0
            self.frame = k
            est = story.estimate_index(k)
            th = story.theta_hat_rad(k)
            if th is not None and th != self._ghost_theta:  # built once per estimate, then shown
                self._ghost_theta = th
                T = self.nodes.model.T_tool_plate(th)
                self.nodes.set_ghost(T, self.nodes.model.site_parent("peg_nominal") or "tool")
            state = episode_frame(ep, k)
            state.ghost = est > 0
            self.nodes.update(state)
            self.readout.content = story.readout_html(k, self.nodes.peg_state)
            if self.camera_name == "follow":
                look, _ = self.nodes.model.extent_m([PEG_PLATE])
                self._aim(look + self._follow_offset, look)
        self.last_update_s = time.perf_counter() - t0
        return self.last_update_s

    def set_playing(self, playing: bool) -> None:
        """Start or pause the playback."""
        self.playing = bool(playing)
        self.play_button.label = "Pause" if self.playing else "Play"
        if self.playing and self.frame >= self.episode.n_steps - 1:
            self.slider.value = 0
        self._play_t0 = time.perf_counter()
        self._play_k0 = max(self.frame, 0)

    def _play_loop(self) -> None:
        period = 1.0 / PLAY_RATE_HZ
        while not self._stop.wait(period):
            if not self.playing:
                continue
            with self._lock:
                ep = self.episode
                if ep.n_steps < 2:
                    self.set_playing(False)
                    continue
                speed = float(str(self.speed.value).rstrip("x"))
                t_s = ep["t_s"]
                t_now = float(t_s[self._play_k0]) + speed * (time.perf_counter() - self._play_t0)
                k = int(np.searchsorted(t_s, t_now))
                if k >= ep.n_steps - 1:
                    k = ep.n_steps - 1
                    self.slider.value = k
                    self.set_playing(False)
                    continue
                self.slider.value = k

    def serve_forever(self) -> None:
        """Block until Ctrl-C."""
        serve_until_interrupt()

    def close(self) -> None:
        """Stop the playback thread and the server."""
        self._stop.set()
        self._player.join(timeout=2.0)
        self.server.stop()


__all__ = ["EpisodeEntry", "EpisodeViewer", "find_episodes", "scene_model_of"]
