"""Live mode: show an episode while it runs (``multipih demo --view``).

``push`` is called every control step; it only stores references and checks the wall clock,
and redraws at most ``rate_hz`` times a second, so a 2 kHz simulation loses little speed.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from multipih.geometry.transforms import quat_from_matrix
from multipih.viewer.draw import FrameState, SceneNodes, camera_for
from multipih.viewer.scene import SceneModel
from multipih.viewer.server import DEFAULT_HOST, DEFAULT_PORT, start_server, url_of

if TYPE_CHECKING:  # pragma: no cover
    from multipih.sim import Observation, Sim

PLOT_WINDOW_S = 10.0
PLOT_RATE_HZ = 4.0


def _plate_poses(sim: Sim) -> tuple[list[float], list[float]]:
    m = sim.model
    pp = [*m.body_pos[sim._bid_plate].tolist(), *m.body_quat[sim._bid_plate].tolist()]
    hp = [*m.body_pos[sim._bid_holes].tolist(), *m.body_quat[sim._bid_holes].tolist()]
    return pp, hp


class LiveViewer:
    """A viser server that follows a running episode.

    Args:
        mjcf: the scene's MJCF (``sim.mjcf``).
        joint_names: the drive joints that ``q`` sets (``sim.info.arm_joints``).
        peg_plate_pose, hole_plate_pose: the two plates' body poses after reset (pos + quat).
        host, port: where to listen (loopback by default; port 0 = any free port).
        rate_hz: the most scene updates per second of wall time.

    Raises:
        ViewerError: the port is taken or the host cannot be bound.
        DataFormatError: the MJCF does not compile or names a joint it lacks.
    """

    def __init__(
        self,
        mjcf: str,
        *,
        joint_names: Sequence[str],
        peg_plate_pose: Sequence[float] | None = None,
        hole_plate_pose: Sequence[float] | None = None,
        host: str = DEFAULT_HOST,
        port: int = DEFAULT_PORT,
        rate_hz: float = 30.0,
    ) -> None:
        if not rate_hz > 0:
            raise ValueError(f"rate_hz: expected > 0, got {rate_hz}")
        self.model = SceneModel(mjcf, joint_names, peg_plate_pose, hole_plate_pose)
        self.server = start_server(host, port, label="multipih live")
        self.nodes = SceneNodes(self.server, self.model)
        self._camera_set = False
        self.period_s = 1.0 / rate_hz
        self.n_pushed = 0
        self.n_drawn = 0
        self._last_draw = -np.inf
        self._last_plot = -np.inf
        self._pending: tuple[float, FrameState] | None = None
        self._t: list[float] = []
        self._f: list[np.ndarray] = []
        gui = self.server.gui
        self.readout = gui.add_markdown("waiting for the first step…")
        self._plot: Any = None
        self._sim: Sim | None = None
        self._poses: tuple[list[float], list[float]] | None = None

    @classmethod
    def from_sim(cls, sim: Sim, **kw: Any) -> LiveViewer:
        """A live viewer of a :class:`~multipih.sim.Sim`.

        It follows the simulator's plate poses: after a later ``sim.reset`` (new grasp and hole
        errors) the next redraw of :meth:`push_observation` / :meth:`on_step` rebuilds the scene.
        """
        pp, hp = _plate_poses(sim)
        live = cls(
            sim.mjcf,
            joint_names=list(sim.info.arm_joints),
            peg_plate_pose=pp,
            hole_plate_pose=hp,
            **kw,
        )
        live._sim = sim
        live._poses = (pp, hp)
        return live

    for_sim = from_sim

    def on_step(self, obs: Observation, strategy: Any = None) -> bool:
        """A per-step hook ``(obs, strategy)``: :meth:`push_observation` with the strategy's stage.

        Reads ``strategy.stage`` / ``.substate`` / ``.last_s_p`` if it has them.
        """
        note = ""
        if strategy is not None:
            stage = getattr(strategy, "stage", None)
            stage = getattr(stage, "value", stage)
            sub = getattr(strategy, "substate", "")
            note = f"stage **{stage}** / {sub}" if stage is not None else ""
            sp = getattr(strategy, "last_s_p", None)
            if isinstance(sp, tuple) and len(sp) == 2 and np.isfinite(sp[0]):
                note += f" · s_p {sp[0]:.3f} · branch {sp[1]}"
        return self.push_observation(obs, self._sim, note=note)

    @property
    def url(self) -> str:
        return url_of(self.server)

    def set_plate_poses(
        self, peg_plate_pose: Sequence[float], hole_plate_pose: Sequence[float]
    ) -> None:
        """New plate poses (after another ``sim.reset``): rebuilds the scene."""
        m = self.model
        self.nodes.remove()
        self.model = SceneModel(m.mjcf, m.joint_names, peg_plate_pose, hole_plate_pose)
        self.nodes = SceneNodes(self.server, self.model)
        self._camera_set = False

    def push(
        self,
        t_s: float,
        q: np.ndarray,
        *,
        wrench_pbar: np.ndarray | None = None,
        pos_world_pbar: np.ndarray | None = None,
        quat_world_pbar: np.ndarray | None = None,
        contact_pos: np.ndarray | None = None,
        contact_force: np.ndarray | None = None,
        note: str = "",
    ) -> bool:
        """One control step; redraws if ``1/rate_hz`` of wall time passed (returns whether)."""
        self.n_pushed += 1
        state = FrameState(
            q, wrench_pbar, pos_world_pbar, quat_world_pbar, contact_pos, contact_force
        )
        if wrench_pbar is not None:
            self._t.append(float(t_s))
            self._f.append(np.asarray(wrench_pbar[:3], dtype=float))
        now = time.perf_counter()
        if now - self._last_draw < self.period_s:
            self._pending = (t_s, state)
            self._note = note
            return False
        self._draw(t_s, state, note, now)
        return True

    def push_observation(self, obs: Observation, sim: Sim | None = None, note: str = "") -> bool:
        """:meth:`push` of an :class:`~multipih.sim.Observation` (contacts from ``sim`` if given).

        Contacts are read only when a redraw is due, so passing ``sim`` costs nothing between
        redraws.
        """
        self.n_pushed += 1
        self._t.append(float(obs.t_s))
        self._f.append(np.asarray(obs.wrench_pbar[:3], dtype=float))
        now = time.perf_counter()
        due = now - self._last_draw >= self.period_s
        T = obs.T_world_pbar
        state = FrameState(obs.q, obs.wrench_pbar, T[:3, 3], None, None, None)
        if not due:
            self._pending = (obs.t_s, state)
            self._pending_R = T[:3, :3]
            self._note = note
            return False
        state.quat_world_pbar = quat_from_matrix(T[:3, :3])
        if sim is not None:
            poses = _plate_poses(sim)
            if self._poses is not None and poses != self._poses:  # a new reset: new errors
                self.set_plate_poses(*poses)
            self._poses = poses
            state.contact_pos, state.contact_force = sim.contact_arrays()
        self._draw(obs.t_s, state, note, now)
        return True

    def flush(self) -> None:
        """Draw the last pushed step if it was skipped (call at the end of an episode)."""
        if self._pending is None:
            return
        t_s, state = self._pending
        if (
            state.quat_world_pbar is None
            and state.pos_world_pbar is not None
            and hasattr(self, "_pending_R")
        ):
            state.quat_world_pbar = quat_from_matrix(self._pending_R)
        self._draw(t_s, state, getattr(self, "_note", ""), time.perf_counter(), force_plot=True)

    def _draw(
        self, t_s: float, state: FrameState, note: str, now: float, force_plot: bool = False
    ) -> None:
        self._pending = None
        self._last_draw = now
        if not self._camera_set:  # frame the plates where the first step has them
            pos, look = camera_for(self.model, state.q)
            self.server.initial_camera.position = pos
            self.server.initial_camera.look_at = look
            for client in self.server.get_clients().values():
                client.camera.position = pos
                client.camera.look_at = look
            self._camera_set = True
        self.nodes.update(state)
        self.n_drawn += 1
        w = state.wrench_pbar
        ftxt = "" if w is None else f" · F = ({w[0]:.2f}, {w[1]:.2f}, {w[2]:.2f}) N"
        self.readout.content = f"**t = {t_s:.3f} s**{ftxt}" + (f"  \n{note}" if note else "")
        if force_plot or now - self._last_plot >= 1.0 / PLOT_RATE_HZ:
            self._last_plot = now
            self._update_plot()

    def _update_plot(self) -> None:
        if len(self._t) < 2:
            return
        from viser import uplot

        t = np.asarray(self._t)
        i0 = int(np.searchsorted(t, t[-1] - PLOT_WINDOW_S))
        idx = np.unique(np.linspace(i0, len(t) - 1, min(1000, len(t) - i0)).round().astype(int))
        f = np.asarray(self._f)[idx]
        data = (t[idx], f[:, 0], f[:, 1], f[:, 2])
        if self._plot is None:
            series = (
                uplot.Series(label="t [s]"),
                uplot.Series(label="f_x", stroke="#d62728", width=1.5),
                uplot.Series(label="f_y", stroke="#2ca02c", width=1.5),
                uplot.Series(label="f_z", stroke="#1f77b4", width=1.5),
            )
            self._plot = self.server.gui.add_uplot(
                data=data,
                series=series,
                title=f"Force in {{p̄}} [N], last {PLOT_WINDOW_S:.0f} s",
                scales={"x": uplot.Scale(time=False, auto=True)},
                aspect=2.0,
            )
        else:
            self._plot.data = data
        if len(self._t) > 200_000:  # keep memory bounded on long runs
            self._t = self._t[-100_000:]
            self._f = self._f[-100_000:]

    def finish(self, block: bool | None = None) -> None:
        """End of the episode: draw the last step; with ``block``, serve until Ctrl-C; close.

        Args:
            block: keep the page up until Ctrl-C; ``None`` = only when stdin is a terminal (so
                scripts and CI never hang).
        """
        self.flush()
        if block is None:
            block = sys.stdin is not None and sys.stdin.isatty()
        if block:
            print(f"  live view stays at {self.url} — Ctrl-C to quit", flush=True)
            try:
                while True:
                    time.sleep(1.0)
            except KeyboardInterrupt:
                pass
        self.close()

    def close(self) -> None:
        """Stop the server."""
        self.server.stop()

    def __enter__(self) -> LiveViewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


__all__ = ["LiveViewer"]
