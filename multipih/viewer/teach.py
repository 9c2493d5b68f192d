"""Human demonstrations of stage 3 in the browser (``multipih teach --set Q1``).

The simulated cell starts where stage 2 leaves it (:func:`~multipih.experiment.demonstrations.
stage3_start`: {p̄} aligned with the nominal hole frame, the residual tilt θ0 of a pattern as the
grasp error, the pegs just above the plate) and runs live. The person turns the peg plate about
Y_p̄ — by dragging the ring of a transform gizmo at the rotation pivot, with the "Turn" buttons
or the ←/→ keys — and so sets a *target* angle; the plate turns towards it at
ω_y = clip(gain · (target − turned), ±max rate). Everything else is the stage-3 controller's own
loop (:meth:`~multipih.control.insertion.InsertionController.step_with_omega`: PD force control
to 5 N on z, admittance on x, y, α, γ), exactly as for the scripted teacher, so a person's
demonstrations are ξ = (f_x, f_z, m_y, ω_y) rows of the same file format
(:mod:`multipih.experiment.demonstrations`, ``driver = "teacher"``) and load with
:func:`~multipih.experiment.demonstrations.load_demos`.

:class:`TeachSession` is the cell and the recording (numpy + MuJoCo, no viser);
:class:`TeachApp` puts it in a viser page and steps it in a background thread at real time (or
slower, when the simulation cannot keep up).
"""

from __future__ import annotations

import dataclasses
import html
import math
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.control.insertion import InsertionController
from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.demonstrations import (
    PATTERNS,
    DemoSet,
    concat_demos,
    insertion_config,
    load_demos,
    pivot_pbar_m,
    save_demos,
    stage3_start,
    true_tilt_rad,
)
from multipih.geometry import PegHoleSet
from multipih.model import SceneConfig
from multipih.sim import Observation, SensorConfig, Sim, SimConfig
from multipih.viewer.server import serve_until_interrupt

DRIVES = ("ur5e", "wrist")


@dataclass(frozen=True)
class TeachConfig:
    """How the cell of a teaching session is set up and how the handle drives it.

    Attributes:
        pattern: the start's pattern (``large_pos``, ``large_neg``, ``small``: θ0 drawn as for the
            scripted teacher's demonstrations).
        theta0_deg: a given start tilt instead [°] (None: drawn from the pattern).
        offset_mm: |start offset| bound along X_p [mm].
        drive: ``"ur5e"`` (the committed demonstrations' drive) or ``"wrist"`` (faster).
        n_segments: boxes per hole ring.
        chamfer_mm: the hole-entry chamfer replacing the set's (the committed demonstrations'
            0.5 mm), or None to keep the set's.
        max_rate_deg_s: the fastest turn the handle commands [°/s].
        gain_per_s: turn rate per degree between the target and the turned angle [1/s].
        step_deg: one press of a Turn button or arrow key [°].
        max_target_deg: the handle's target is kept within ± this of the start [°].
        time_limit_s: the simulator's time limit per demonstration [s].
        record_every: keep every n-th control step (5: 100 Hz, as the committed files).
        realtime: simulated seconds per wall second at most (1: real time; slower if the
            simulation cannot keep up).
        sensor_noise: the simulated F/T sensor's noise on (as the committed demonstrations).
    """

    pattern: str = "large_pos"
    theta0_deg: float | None = None
    offset_mm: float = 0.3
    drive: str = "ur5e"
    n_segments: int = 16
    chamfer_mm: float | None = 0.5
    max_rate_deg_s: float = 3.0
    gain_per_s: float = 2.0
    step_deg: float = 1.0
    max_target_deg: float = 15.0
    time_limit_s: float = 60.0
    record_every: int = 5
    realtime: float = 1.0
    sensor_noise: bool = True

    def __post_init__(self) -> None:
        if self.pattern not in PATTERNS:
            raise ConfigError(f"--pattern: expected one of {list(PATTERNS)}, got {self.pattern!r}")
        if self.drive not in DRIVES:
            raise ConfigError(f"--drive: expected one of {list(DRIVES)}, got {self.drive!r}")
        if self.theta0_deg is not None and not (
            math.isfinite(self.theta0_deg) and abs(self.theta0_deg) <= 20.0
        ):
            raise ConfigError(f"--theta0-deg: expected a tilt within ±20°, got {self.theta0_deg!r}")
        for name in (
            "max_rate_deg_s",
            "gain_per_s",
            "step_deg",
            "max_target_deg",
            "time_limit_s",
            "realtime",
        ):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                flag = "--" + name.replace("_", "-")
                raise ConfigError(f"{flag}: expected a finite number > 0, got {v!r}")
        if not (math.isfinite(self.offset_mm) and self.offset_mm >= 0):
            raise ConfigError(f"offset_mm: expected >= 0, got {self.offset_mm!r}")
        if self.chamfer_mm is not None and not (
            math.isfinite(self.chamfer_mm) and self.chamfer_mm >= 0
        ):
            raise ConfigError(f"--chamfer-mm: expected >= 0, got {self.chamfer_mm!r}")
        if not isinstance(self.n_segments, int) or self.n_segments < 8:
            raise ConfigError(f"n_segments: expected an int >= 8, got {self.n_segments!r}")
        if not isinstance(self.record_every, int) or self.record_every < 1:
            raise ConfigError(f"record_every: expected an int >= 1, got {self.record_every!r}")


@dataclass
class _Demo:
    """One demonstration being recorded (or kept)."""

    pattern: str
    seed: int
    theta0_rad: float
    offset_x_m: float
    rows: list[tuple[float, np.ndarray, float, float, float, float]]
    success: bool = False
    outcome: str = "running"
    duration_s: float = 0.0


class TeachSession:
    """A stage-3 cell a person drives, and the demonstrations recorded so far.

    Args:
        peg_set: the peg-hole set (its chamfer replaced by ``config.chamfer_mm``).
        config: the session's settings.
        seed: the first demonstration's seed (each Start uses the next).

    Thread safety: every method takes the session's lock (the app's GUI callbacks and its
    stepping thread share it).
    """

    def __init__(
        self, peg_set: PegHoleSet, config: TeachConfig | None = None, *, seed: int = 0
    ) -> None:
        self.config = cfg = config or TeachConfig()
        if cfg.chamfer_mm is not None:
            peg_set = dataclasses.replace(peg_set, chamfer_mm=float(cfg.chamfer_mm))
        self.peg_set = peg_set
        self.sim = Sim(
            peg_set,
            SceneConfig(drive=cfg.drive, n_segments=cfg.n_segments),
            SimConfig(time_limit_s=cfg.time_limit_s),
            SensorConfig() if cfg.sensor_noise else SensorConfig.ideal(),
        )
        self.lock = threading.RLock()
        self.next_seed = int(seed)
        self.kept: list[_Demo] = []
        self.current: _Demo | None = None
        self.obs: Observation | None = None
        self.ctrl: InsertionController | None = None
        self.target_rad = 0.0  # the handle's angle about Y_p̄ from the start
        self.turned_rad = 0.0  # the turn commanded so far (∫ω_y dt)
        self.omega_y = 0.0  # the last step's commanded rate [rad/s]
        self._k = 0
        self._prior: DemoSet | None = None
        self._prior_path: Path | None = None

    # --- a demonstration -------------------------------------------------------------------

    @property
    def running(self) -> bool:
        return self.current is not None and not self.sim.done

    def start(self, pattern: str | None = None) -> Observation:
        """A new demonstration from a fresh stage-3 start (the one running is stopped first)."""
        with self.lock:
            if self.current is not None:
                self.stop()
            cfg = self.config
            pattern = pattern or cfg.pattern
            if pattern not in PATTERNS:
                raise ConfigError(f"pattern: expected one of {list(PATTERNS)}, got {pattern!r}")
            seed = self.next_seed
            self.next_seed += 1
            rng = np.random.default_rng(seed)
            if cfg.theta0_deg is not None:
                theta0 = math.radians(cfg.theta0_deg)
            elif pattern == "large_pos":
                theta0 = math.radians(rng.uniform(6.0, 10.0))
            elif pattern == "large_neg":
                theta0 = -math.radians(rng.uniform(6.0, 10.0))
            else:
                theta0 = math.radians(rng.uniform(-1.5, 1.5))
            offset = float(rng.uniform(-cfg.offset_mm, cfg.offset_mm)) * 1e-3
            obs = self.sim.reset(seed=seed, deviation=stage3_start(self.peg_set, theta0, offset))
            self.ctrl = InsertionController(insertion_config(self.peg_set, "A", seed))
            self.ctrl.reset(obs)
            self.obs = obs
            self.target_rad = 0.0
            self.turned_rad = 0.0
            self.omega_y = 0.0
            self._k = 0
            self.current = _Demo(pattern, seed, theta0, offset, [])
            return obs

    def set_target_deg(self, deg: float) -> float:
        """The handle's angle about Y_p̄ from the start [°] (where the person wants the plate),
        kept within ±``max_target_deg``; returns the target set [°]."""
        if not math.isfinite(deg):
            raise ConfigError(f"target: expected a finite angle, got {deg!r}")
        lim = self.config.max_target_deg
        with self.lock:
            self.target_rad = math.radians(min(max(float(deg), -lim), lim))
            return math.degrees(self.target_rad)

    def nudge_deg(self, deg: float) -> float:
        """Move the target by ``deg`` [°] from where the plate has turned to (a Turn button);
        returns the target set [°]."""
        with self.lock:
            return self.set_target_deg(math.degrees(self.turned_rad) + float(deg))

    def command_rad_s(self) -> float:
        """The rate the handle commands now: towards the target, at most the max rate [rad/s]."""
        cfg = self.config
        lim = math.radians(cfg.max_rate_deg_s)
        w = cfg.gain_per_s * (self.target_rad - self.turned_rad)
        return lim if w > lim else (-lim if w < -lim else w)

    def step(self, n: int = 1) -> int:
        """Up to ``n`` control steps of the running demonstration; returns how many ran (it
        ends, and is kept, when the simulator ends it)."""
        done = 0
        with self.lock:
            demo, ctrl = self.current, self.ctrl
            if demo is None or ctrl is None or self.obs is None:
                return 0
            sim, every = self.sim, self.config.record_every
            obs = self.obs
            for _ in range(n):
                if sim.done:
                    break
                omega = self.command_rad_s()
                inc = ctrl.step_with_omega(obs, omega)
                executed = ctrl.last_omega_y
                if self._k % every == 0:
                    gt = sim.ground_truth()
                    demo.rows.append(
                        (
                            obs.t_s,
                            obs.wrench_pbar.copy(),
                            omega,
                            true_tilt_rad(gt.T_h_p),
                            float(gt.peg_depth_m.min()),
                            executed,
                        )
                    )
                obs = sim.step(inc)
                self.turned_rad += executed * sim.dt_s
                self.omega_y = executed
                self._k += 1
                done += 1
            self.obs = obs
            if sim.done:
                self._finish(sim.outcome.kind.value, sim.outcome.success)
        return done

    def stop(self) -> _Demo | None:
        """End the running demonstration; it is kept if it recorded a step. Returns it."""
        with self.lock:
            if self.current is None:
                return None
            if self.sim.done:
                return self._finish(self.sim.outcome.kind.value, self.sim.outcome.success)
            return self._finish("stopped", False)

    def _finish(self, outcome: str, success: bool) -> _Demo | None:
        demo = self.current
        self.current = None
        if demo is None:
            return None
        demo.outcome = outcome
        demo.success = bool(success)
        demo.duration_s = float(self.obs.t_s) if self.obs is not None else 0.0
        if demo.rows:
            self.kept.append(demo)
        return demo

    def discard_last(self) -> bool:
        """Forget the last kept demonstration (a bad one); returns whether one was there."""
        with self.lock:
            if not self.kept:
                return False
            self.kept.pop()
            return True

    # --- the file ----------------------------------------------------------------------------

    def demo_set(self) -> DemoSet:
        """The kept demonstrations in the file format (``driver = "teacher"``).

        Raises:
            ConfigError: none is kept yet.
        """
        with self.lock:
            if not self.kept:
                raise ConfigError("teach: no demonstration recorded yet: press Start first")
            per = self.kept
            rows = [r for d in per for r in d.rows]
            w6 = np.array([r[1] for r in rows], dtype=float)
            om = np.array([r[2] for r in rows], dtype=float)
            return DemoSet(
                set_name=self.peg_set.name,
                drive=self.config.drive,
                chamfer_mm=float(self.peg_set.chamfer_mm),
                n_segments=int(self.config.n_segments),
                pivot_pbar_m=pivot_pbar_m(self.peg_set),
                xi=np.column_stack([w6[:, 0], w6[:, 2], w6[:, 4], om]),
                t_s=np.array([r[0] for r in rows], dtype=float),
                demo=np.concatenate([np.full(len(d.rows), j) for j, d in enumerate(per)]).astype(
                    np.int64
                ),
                wrench_pbar=w6,
                theta_true_rad=np.array([r[3] for r in rows], dtype=float),
                depth_min_m=np.array([r[4] for r in rows], dtype=float),
                pattern=np.array([d.pattern for d in per]),
                theta0_rad=np.array([d.theta0_rad for d in per], dtype=float),
                offset_x_m=np.array([d.offset_x_m for d in per], dtype=float),
                seed=np.array([d.seed for d in per], dtype=np.int64),
                success=np.array([d.success for d in per], dtype=bool),
                duration_s=np.array([d.duration_s for d in per], dtype=float),
                omega_exec=np.array([r[5] for r in rows], dtype=float),
                driver=np.full(len(per), "teacher"),
                outcome=np.array([d.outcome for d in per]),
            )

    def save(self, path: str | Path) -> Path:
        """Write the kept demonstrations to ``path`` (``.npz``, the demonstrations format).

        A file already at ``path`` when the session first saves there (an earlier session's
        demonstrations of the same scene) is kept: its demonstrations come first.

        Raises:
            ConfigError: none kept yet, or the file at ``path`` is of another scene.
            DataFormatError: the file at ``path`` is not a demonstrations file.
        """
        p = Path(path)
        with self.lock:
            mine = self.demo_set()
            if self._prior_path != p:
                self._prior_path = p
                self._prior = load_demos(p) if p.exists() else None
            out = concat_demos(self._prior, mine) if self._prior is not None else mine
            tmp = p.with_name(p.name + ".part")
            try:
                save_demos(out, tmp)
                tmp.replace(p)
            except OSError as exc:
                raise DataFormatError(f"{p}: cannot write ({exc.strerror or exc})") from None
            return p

    # --- what the page shows -----------------------------------------------------------------

    def status(self) -> dict[str, Any]:
        """The numbers of the readout (a snapshot)."""
        with self.lock:
            obs = self.obs
            gt = self.sim.ground_truth() if obs is not None else None
            return {
                "running": self.running,
                "t_s": float(obs.t_s) if obs is not None else 0.0,
                "wrench_pbar": obs.wrench_pbar.copy() if obs is not None else np.zeros(6),
                "theta_deg": math.degrees(true_tilt_rad(gt.T_h_p)) if gt is not None else 0.0,
                "target_deg": math.degrees(self.target_rad),
                "turned_deg": math.degrees(self.turned_rad),
                "omega_deg_s": math.degrees(self.omega_y),
                "depth_mm": (gt.peg_depth_m * 1e3) if gt is not None else np.zeros(0),
                "kept": len(self.kept),
                "outcome": (
                    self.sim.outcome.kind.value if obs is not None and self.sim.done else ""
                ),
            }


KEYS_JS = r"""
(function () {
  if (window.multipihTeachKeys) return;
  window.multipihTeachKeys = true;
  // ←/→ press the Turn buttons (not while typing into a field); in the capture phase, before
  // the 3-D view's own key handling
  window.addEventListener("keydown", function (e) {
    var t = e.target && e.target.tagName;
    if (t === "INPUT" || t === "TEXTAREA" || t === "SELECT") return;
    var want = e.key === "ArrowLeft" ? "Turn −" : e.key === "ArrowRight" ? "Turn +" : null;
    if (!want) return;
    var bs = document.querySelectorAll("button");
    for (var i = 0; i < bs.length; i++) {
      if ((bs[i].textContent || "").indexOf(want) >= 0) {
        bs[i].click();
        e.preventDefault();
        return;
      }
    }
  }, true);
})();
"""

DRAW_RATE_HZ = 20.0
GIZMO_SCALE_M = 0.06  # the handle's size [m]
PLOT_RATE_HZ = 4.0
PLOT_WINDOW_S = 10.0
MAX_STEPS_PER_TICK = 50  # control steps per loop pass at most (then the GUI gets the lock)


def _y_angle_rad(wxyz: np.ndarray) -> float:
    """The rotation about y of a quaternion (its rotation matrix's atan2(R02, R22))."""
    w, x, y, z = (float(c) for c in wxyz)
    r02 = 2.0 * (x * z + w * y)
    r22 = 1.0 - 2.0 * (x * x + y * y)
    return math.atan2(r02, r22)


def _y_quat(angle_rad: float) -> np.ndarray:
    return np.array([math.cos(angle_rad / 2), 0.0, math.sin(angle_rad / 2), 0.0])


class TeachApp:
    """The teaching page: the live cell, the gizmo, the wrench, Start / Stop / Save.

    Args:
        session: the cell and the recording.
        out: the file Save writes (``<set>_teach.npz`` in ``multipih teach``'s ``--out``).
        host, port: where to listen (loopback by default; port 0 = any free port).

    Raises:
        ViewerError: the port is taken or the host cannot be bound.
    """

    def __init__(
        self,
        session: TeachSession,
        out: str | Path,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
    ) -> None:
        from multipih.viewer.server import run_javascript, start_server

        self.session = session
        self.out = Path(out)
        self.server = start_server(host, port, label="multipih teach")
        run_javascript(self.server, KEYS_JS)
        self._draw_lock = threading.RLock()
        self.nodes: Any = None
        self.client_events = 0  # GUI events that came from a browser (for tests)
        self.n_nudges = 0  # Turn buttons and arrow keys
        self.saved: Path | None = None
        self.n_drawn = 0
        self._plot: Any = None
        self._plot_t: list[float] = []
        self._plot_w: list[np.ndarray] = []
        self._last_plot = -math.inf
        self._last_draw = -math.inf
        self._pace: tuple[float, float] | None = None  # (wall, sim) time at the last re-base
        self._build_gui()
        self._build_scene()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="multipih-teach", daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        from multipih.viewer.server import url_of

        return url_of(self.server)

    # --- the page ----------------------------------------------------------------------

    def _build_gui(self) -> None:
        gui = self.server.gui
        cfg = self.session.config
        self.readout: Any = gui.add_html(
            '<div class="multipih-teach-readout" style="font-size:0.8em" data-running="0">'
            f"<b>{html.escape(self.session.peg_set.name)}</b>: press Start, then turn the plate "
            "(drag the gizmo's ring, the Turn buttons or ←/→) and Save</div>"
        )
        self.pattern: Any = gui.add_dropdown(
            "Start pattern", list(PATTERNS), initial_value=cfg.pattern
        )
        self.start_button: Any = gui.add_button("Start", hint="a new demonstration")
        self.stop_button: Any = gui.add_button("Stop", hint="end it (kept if it recorded)")
        step = f"{cfg.step_deg:g}°"
        self.turn_neg: Any = gui.add_button(f"◀ Turn −{step}", hint="or the ← key")
        self.turn_pos: Any = gui.add_button(f"Turn +{step} ▶", hint="or the → key")
        self.save_button: Any = gui.add_button("Save", hint=f"write {self.out}")
        self.discard_button: Any = gui.add_button("Discard last", hint="forget the last one")
        self.files: Any = gui.add_markdown(f"Save writes `{self.out}`")

        def from_client(event: Any) -> None:
            if event.client is not None:
                self.client_events += 1

        @self.start_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.start(str(self.pattern.value))

        @self.stop_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.stop()

        @self.turn_neg.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.nudge(-cfg.step_deg)

        @self.turn_pos.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.nudge(+cfg.step_deg)

        @self.save_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            self.save()

        @self.discard_button.on_click
        def _(event: Any) -> None:
            from_client(event)
            with self.session.lock:
                gone = self.session.discard_last()
            self._notify("Discarded" if gone else "Nothing to discard", "")

    def _notify(self, title: str, body: str, color: str = "blue") -> None:
        from multipih.viewer.server import notify_all

        notify_all(self.server, title, body, color=color)

    def _build_scene(self) -> None:
        """The cell's scene at the simulator's plate poses (rebuilt per Start: new grasp tilt)."""
        from multipih.geometry.transforms import quat_from_matrix
        from multipih.viewer.draw import SceneNodes, camera_preset
        from multipih.viewer.live import _plate_poses
        from multipih.viewer.scene import SceneModel

        sim = self.session.sim
        with self._draw_lock:
            if self.nodes is not None:
                self.nodes.remove()
                self.nodes = None
            if self.session.obs is None:
                return
            pp, hp = _plate_poses(sim)
            model = SceneModel(sim.mjcf, list(sim.info.arm_joints), pp, hp)
            self.nodes = SceneNodes(self.server, model, hole_xray=True)
            obs = self.session.obs
            pos, look = camera_preset(model, "front", obs.q)
            self.server.initial_camera.position = pos
            self.server.initial_camera.look_at = look
            for client in self.server.get_clients().values():
                client.camera.position = pos
                client.camera.look_at = look
            # the handle: a gizmo at the rotation pivot, in {p̄} as at the start; its ring about
            # Y_p̄ sets the target angle
            T = obs.T_world_pbar
            pivot = np.asarray(pivot_pbar_m(self.session.peg_set))
            q = quat_from_matrix(T[:3, :3])
            self._handle_R = T[:3, :3].copy()
            self._pivot = pivot
            if getattr(self, "handle_frame", None) is not None:
                self.handle.remove()
                self.handle_frame.remove()
            self.handle_frame: Any = self.server.scene.add_frame(
                "/teach", show_axes=False, position=T[:3, :3] @ pivot + T[:3, 3], wxyz=q
            )
            self.handle: Any = self.server.scene.add_transform_controls(
                "/teach/handle",
                scale=GIZMO_SCALE_M,
                # drei draws the ring about y for the x and z axes together; no arrows, no planes
                active_axes=(True, False, True),
                disable_axes=True,
                disable_sliders=True,
                depth_test=False,
            )

            @self.handle.on_update
            def _(_: Any) -> None:
                self.client_events += 1
                want = math.degrees(_y_angle_rad(self.handle.wxyz))
                got = self.session.set_target_deg(want)
                if abs(got - want) > 1e-6:  # beyond the limit: the ring goes back to it
                    self.handle.wxyz = _y_quat(math.radians(got))

    # --- actions -----------------------------------------------------------------------

    def start(self, pattern: str | None = None) -> None:
        """A new demonstration (the running one is stopped and kept)."""
        with self.session.lock:
            self.session.start(pattern)
            self._pace = None
            self._plot_t.clear()
            self._plot_w.clear()
        self._build_scene()
        self._draw(force=True)

    def stop(self) -> None:
        with self.session.lock:
            demo = self.session.stop()
        if demo is not None:
            self._notify(
                "Demonstration ended",
                f"{demo.outcome} after {demo.duration_s:.1f} s; "
                f"{len(self.session.kept)} kept: Save writes them",
            )
        self._draw(force=True)

    def nudge(self, deg: float) -> None:
        """A Turn button or arrow key: the target ``deg`` [°] from where the plate has turned."""
        self.n_nudges += 1
        with self.session.lock:
            self.session.nudge_deg(deg)
            target = self.session.target_rad
        if getattr(self, "handle", None) is not None:
            self.handle.wxyz = _y_quat(target)

    def save(self) -> Path | None:
        """Write the kept demonstrations (a notification says where, or what is wrong)."""
        from multipih.exceptions import MultipihError

        try:
            p = self.session.save(self.out)
        except MultipihError as exc:
            self._notify("Not saved", str(exc), color="red")
            return None
        self.saved = p
        n = len(self.session.kept)
        self.files.content = f"Saved {n} demonstration{'s' if n != 1 else ''} to `{p}`"
        self._notify("Saved", f"{p}")
        return p

    # --- the loop ----------------------------------------------------------------------

    def _loop(self) -> None:
        s = self.session
        while not self._stop.is_set():
            ran = 0
            ended = False
            with s.lock:
                if s.running and s.obs is not None:
                    now = time.perf_counter()
                    if self._pace is None:
                        self._pace = (now, s.obs.t_s)
                    w0, t0 = self._pace
                    ahead = s.obs.t_s - (t0 + s.config.realtime * (now - w0))
                    if ahead < -0.2:  # behind by more than 0.2 s: run slower than real time
                        self._pace = (now, s.obs.t_s)
                        ahead = 0.0
                    if ahead < 0:
                        n = min(MAX_STEPS_PER_TICK, int(-ahead / s.sim.dt_s) + 1)
                        ran = s.step(n)
                        ended = not s.running
            if ended:
                self._draw(force=True)
                kept = self.session.kept[-1] if self.session.kept else None
                if kept is not None:
                    self._notify(
                        f"Demonstration ended: {kept.outcome}",
                        f"after {kept.duration_s:.1f} s; {len(self.session.kept)} kept",
                        color="green" if kept.success else "orange",
                    )
            elif ran:
                self._draw()
            self._stop.wait(0.004 if ran else 0.02)

    def _draw(self, force: bool = False) -> None:
        now = time.perf_counter()
        if not force and now - self._last_draw < 1.0 / DRAW_RATE_HZ:
            return
        from multipih.geometry.transforms import quat_from_matrix
        from multipih.viewer.draw import FrameState

        s = self.session
        with s.lock:
            obs = s.obs
            if obs is None:
                return
            st = s.status()
            cp, cf = s.sim.contact_arrays()
            T = obs.T_world_pbar.copy()
            state = FrameState(
                obs.q.copy(), obs.wrench_pbar.copy(), T[:3, 3], quat_from_matrix(T[:3, :3]), cp, cf
            )
        self._last_draw = now
        with self._draw_lock:
            if self.nodes is None:
                return
            self.nodes.update(state)
            self.handle_frame.position = T[:3, :3] @ self._pivot + T[:3, 3]
            self.n_drawn += 1
        self.readout.content = readout_html(st, self.session.config)
        self._plot_t.append(st["t_s"])
        self._plot_w.append(st["wrench_pbar"])
        if force or now - self._last_plot >= 1.0 / PLOT_RATE_HZ:
            self._last_plot = now
            self._update_plot()

    def _update_plot(self) -> None:
        if len(self._plot_t) < 2:
            return
        from viser import uplot

        t = np.asarray(self._plot_t)
        w = np.asarray(self._plot_w)
        keep = t >= t[-1] - PLOT_WINDOW_S
        t, w = t[keep], w[keep]
        data = (t, w[:, 0], w[:, 2], w[:, 4] * 10.0)
        if self._plot is None:
            self._plot = self.server.gui.add_uplot(
                data=data,
                series=(
                    uplot.Series(label="t [s]"),
                    uplot.Series(label="f_x [N]", stroke="#d62728", width=1.5),
                    uplot.Series(label="f_z [N]", stroke="#1f77b4", width=1.5),
                    uplot.Series(label="m_y [0.1 N·m]", stroke="#9467bd", width=1.5),
                ),
                title=f"Wrench in {{p̄}}, last {PLOT_WINDOW_S:.0f} s",
                scales={"x": uplot.Scale(time=False, auto=True)},
                aspect=2.0,
            )
        else:
            self._plot.data = data
        if len(self._plot_t) > 4 * PLOT_WINDOW_S * DRAW_RATE_HZ:
            self._plot_t = self._plot_t[-int(2 * PLOT_WINDOW_S * DRAW_RATE_HZ) :]
            self._plot_w = self._plot_w[-int(2 * PLOT_WINDOW_S * DRAW_RATE_HZ) :]

    def serve_forever(self) -> None:
        """Block until Ctrl-C."""
        serve_until_interrupt()

    def close(self) -> None:
        """Stop the stepping thread and the server."""
        self._stop.set()
        self._thread.join(timeout=5.0)
        self.server.stop()


def readout_html(st: dict[str, Any], cfg: TeachConfig) -> str:
    """The teaching readout: time, wrench, tilt, the handle, the depths, what is kept."""
    w = st["wrench_pbar"]
    depth = st["depth_mm"]
    state = "running" if st["running"] else (st["outcome"] or "stopped") if st["t_s"] else "idle"
    dtxt = f"{depth.min():.2f} to {depth.max():.2f} mm" if len(depth) else "—"
    lines = [
        f"<b>t = {st['t_s']:.2f} s</b> · {state} · {st['kept']} kept",
        f"F = ({w[0]:.2f}, {w[1]:.2f}, <b>{w[2]:.2f}</b>) N · m_y <b>{w[4]:.3f}</b> N·m",
        f"tilt θ {st['theta_deg']:+.2f}° (truth, in the hole frame)",
        f"handle: target {st['target_deg']:+.2f}° · turned {st['turned_deg']:+.2f}° · "
        f"ω_y {st['omega_deg_s']:+.2f}°/s (max {cfg.max_rate_deg_s:g})",
        f"peg depth {dtxt}",
    ]
    return (
        '<div class="multipih-teach-readout" style="font-size:0.8em;line-height:1.4" '
        f'data-t="{st["t_s"]:.4f}" data-running="{int(st["running"])}">'
        + "<br>".join(lines)
        + "</div>"
    )


__all__ = ["DRIVES", "TeachApp", "TeachConfig", "TeachSession", "readout_html"]
