"""The 3-D scene on a viser server: body meshes, the wrist wrench and contact forces, per frame.

Shared by the episode viewer, the live viewer and the HTML export. One scene node per drawn
body (its meshes are children in the body frame), so a frame is a pose per *moving* body plus
two arrow sets: the cost per frame does not grow with the number of ring boxes.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from multipih.exceptions import ConfigError
from multipih.experiment.episode import Episode
from multipih.viewer.scene import (
    FREE,
    HOLE_PLATE,
    IN_HOLE,
    PBAR_SITE,
    PEG_PLATE,
    SEATED,
    TOUCHING,
    BodyMesh,
    SceneModel,
)

if TYPE_CHECKING:  # pragma: no cover
    import viser

FORCE_RGB = (220, 40, 40)
MOMENT_RGB = (150, 60, 210)
CONTACT_RGB = (20, 150, 240)
GHOST_RGB = (60, 200, 90)
GHOST_OPACITY = 0.35
ARM_PREFIX = "ur5e_"
XRAY_BODIES = ("tool", "ur5e_flange")  # drawn see-through: the sensor and {p̄} are inside
XRAY_OPACITY = 0.3
HOLE_XRAY_OPACITY = 0.25
DISC_XRAY_OPACITY = 0.5
#: a peg's colour per state (free keeps the peg's own colour: orange the hull pair, yellow others)
PEG_STATE_RGB: dict[int, tuple[int, int, int] | None] = {
    FREE: None,
    TOUCHING: (225, 40, 170),
    IN_HOLE: (20, 200, 210),
    SEATED: (40, 185, 70),
}
# arrow lengths grow with the square root of the magnitude, so 0.5 N and 50 N both read
FORCE_SCALE_M_PER_SQRT_N = 0.010  # 1 N: 10 mm, 25 N: 50 mm
MOMENT_SCALE_M_PER_SQRT_NM = 0.05  # 0.1 N·m: 16 mm, 1 N·m: 50 mm
CONTACT_SCALE_M_PER_SQRT_N = 0.003  # 1 N: 3 mm, 25 N: 15 mm
CONTACT_MAX_M = 0.02  # no contact arrow longer than 20 mm
WRENCH_MIN_N = 0.05  # below this the wrench arrow is hidden [N]
WRENCH_MIN_M = 0.004  # a shown force or moment arrow is at least this long [m]
#: the wrench is drawn beside the peg plate, towards the front camera: its arrows start this far
#: beyond the plate's rim (inside the plate, viser's arrows would be hidden: they are depth-tested)
WRENCH_CLEARANCE_M = 0.012
LEVER_RGB = (90, 90, 90)


def arrow_length_m(magnitude: np.ndarray | float, scale_per_sqrt: float) -> np.ndarray:
    """The drawn length of an arrow: ``scale · sqrt(|v|)`` (readable over three decades)."""
    return scale_per_sqrt * np.sqrt(np.abs(np.asarray(magnitude, dtype=float)))


def scaled_arrow(
    vec: np.ndarray, scale_per_sqrt: float, max_m: float = np.inf, min_m: float = 0.0
) -> np.ndarray:
    """``vec`` (k, 3) rescaled to :func:`arrow_length_m` of its norm, within
    ``[min_m, max_m]`` (a zero vector stays zero)."""
    v = np.asarray(vec, dtype=float)
    n = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    length = np.clip(scale_per_sqrt * np.sqrt(n), min_m, max_m)
    return v * np.where(n > 0, length / np.where(n > 0, n, 1.0), 0.0)


@dataclass
class FrameState:
    """What one frame draws.

    Attributes:
        q: drive joints (nq,).
        wrench_pbar: the F/T reading in {p̄} (6,) [N, N·m], or None.
        pos_world_pbar, quat_world_pbar: the nominal peg frame (3,), (4,) wxyz, or None.
        contact_pos, contact_force: (k, 3) world [m], [N] (the active contacts), or None.
        peg_depth_m: the true depth of each peg (n_pegs,) [m] for the peg states, or None.
        ghost: show the plate at the estimated pose (after a θ estimate).
    """

    q: np.ndarray
    wrench_pbar: np.ndarray | None = None
    pos_world_pbar: np.ndarray | None = None
    quat_world_pbar: np.ndarray | None = None
    contact_pos: np.ndarray | None = None
    contact_force: np.ndarray | None = None
    peg_depth_m: np.ndarray | None = None
    ghost: bool = False


def seated_depth_m(meta: dict[str, Any]) -> float:
    """The depth from which a peg counts as seated: its length less the success tolerance [m]."""
    length = float((meta.get("set") or {}).get("peg_length_mm", float("nan"))) / 1000.0
    tol = float(((meta.get("setup") or {}).get("sim") or {}).get("success_tolerance_m", 2e-4))
    return length - tol if np.isfinite(length) else np.inf


def episode_frame(ep: Episode, k: int, ghost_from_s: float = np.inf) -> FrameState:
    """Frame ``k`` of an episode (its contacts cut to the recorded count, zero forces dropped)."""
    n = int(min(int(ep["contact_count"][k]), ep["contact_pos"].shape[1]))
    cp = ep["contact_pos"][k, :n]
    cf = ep["contact_force"][k, :n]
    keep = np.linalg.norm(cf, axis=1) > 1e-9
    return FrameState(
        q=ep["q"][k],
        wrench_pbar=ep["wrench_pbar"][k],
        pos_world_pbar=ep["pos_world_pbar"][k],
        quat_world_pbar=ep["quat_world_pbar"][k],
        contact_pos=cp[keep],
        contact_force=cf[keep],
        peg_depth_m=ep["gt_depth_m"][k],
        ghost=bool(ep["t_s"][k] >= ghost_from_s),
    )


def _scaled3(
    v: tuple[float, float, float], scale: float, min_m: float
) -> tuple[float, float, float]:
    """:func:`scaled_arrow` of one vector, in floats (a frame's wrench: no numpy overhead)."""
    n = math.hypot(*v)
    if n == 0.0:
        return (0.0, 0.0, 0.0)
    k = max(scale * math.sqrt(n), min_m) / n
    return (v[0] * k, v[1] * k, v[2] * k)


def _quat_rotate_inv(q_wxyz: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``v`` rotated by the inverse of ``q_wxyz``."""
    q = np.array([q_wxyz[0], -q_wxyz[1], -q_wxyz[2], -q_wxyz[3]], dtype=float)
    return _quat_rotate(q / np.linalg.norm(q), np.asarray(v, dtype=float))


def _quat_rotate(q_wxyz: np.ndarray, v: np.ndarray) -> np.ndarray:
    w, x, y, z = (float(c) for c in q_wxyz)
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


class SceneNodes:
    """The scene of one :class:`SceneModel` under ``root`` on a viser server.

    Args:
        server: the viser server.
        model: the scene model.
        root: scene-tree prefix.
        force_scale, moment_scale, contact_scale: arrow lengths per square root of the
            magnitude [m/√N], [m/√(N·m)], [m/√N] (see :func:`arrow_length_m`).
        xray: draw the tool, the flange and the peg plate's disc see-through, so {p̄} and the
            wrench arrows inside them show (viser's arrows cannot be drawn over other meshes).
        hole_xray: draw the hole plate see-through, so the pegs inside their holes show.
        seated_m: the depth from which a peg is seated [m] (for the peg state colours).
    """

    def __init__(
        self,
        server: viser.ViserServer,
        model: SceneModel,
        root: str = "/scene",
        *,
        force_scale: float = FORCE_SCALE_M_PER_SQRT_N,
        moment_scale: float = MOMENT_SCALE_M_PER_SQRT_NM,
        contact_scale: float = CONTACT_SCALE_M_PER_SQRT_N,
        xray: bool = True,
        hole_xray: bool = False,
        seated_m: float = np.inf,
    ) -> None:
        self.server = server
        self.model = model
        self.root = root
        self.force_scale = force_scale
        self.moment_scale = moment_scale
        self.contact_scale = contact_scale
        self.seated_m = seated_m
        self.show_wrench = True
        self.show_contacts = True
        self.show_peg_states = True
        self.show_ghost = True
        self._lock = threading.Lock()
        scene = server.scene
        pos, quat = model.kinematics(np.zeros(model.nq))
        self.bodies: dict[int, Any] = {}
        for b in model.drawn_bodies:
            name = model.body_names[b]
            self.bodies[b] = scene.add_frame(
                f"{root}/{name}", show_axes=False, position=pos[b].copy(), wxyz=quat[b].copy()
            )
        self.meshes: list[Any] = []
        self.peg_meshes: dict[int, int] = {}  # peg index -> index into meshes
        for i, bm in enumerate(model.meshes):
            self.meshes.append(
                scene.add_mesh_simple(
                    f"{root}/{bm.body}/mesh{i}",
                    vertices=bm.vertices_b,
                    faces=bm.faces,
                    color=_rgb(bm.rgba),
                    opacity=self._opacity(bm, xray, hole_xray),
                    flat_shading=False,
                )
            )
            if bm.peg >= 0:
                self.peg_meshes[bm.peg] = i
        self._xray, self._hole_xray = xray, hole_xray
        # {p̄}: a child of the body that carries the site peg_nominal (fixed there, so a frame
        # sets no pose for it), or, in a scene without that site, posed per frame from the state
        site = model.site_in_body(PBAR_SITE)
        if site is not None and model.body_names.index(site[0]) in self.bodies:
            self._pbar_fixed = True
            self.pbar = scene.add_frame(
                f"{root}/{site[0]}/pbar",
                position=site[1],
                wxyz=site[2],
                axes_length=0.015,
                axes_radius=0.0006,
                origin_radius=0.001,
                visible=False,
            )
        else:
            self._pbar_fixed = False
            self.pbar = scene.add_frame(
                f"{root}/pbar",
                axes_length=0.015,
                axes_radius=0.0006,
                origin_radius=0.001,
                visible=False,
            )
        self._pbar_visible = False
        # the wrench in {p̄} (the reading's own frame: no rotation per frame): a grey lever from
        # O_p̄ out to beside the plate, and the two arrows from its end (WRENCH_CLEARANCE_M)
        self.wrench_offset = wrench_offset_m(model)  # world axes; into {p̄} at the first frame
        self._offset_pbar: np.ndarray | None = None
        self.wrench_frame = scene.add_frame(
            f"{self.pbar.name}/wrench", show_axes=False, visible=False
        )
        self.lever = scene.add_line_segments(
            f"{self.pbar.name}/wrench/lever",
            points=np.zeros((1, 2, 3), dtype=np.float32),
            colors=LEVER_RGB,
            thickness=1.5,
            thickness_units="screen",
        )
        zero = np.zeros((2, 2, 3), dtype=np.float32)
        self.wrench = scene.add_arrows(
            f"{self.pbar.name}/wrench/arrows",
            points=zero,
            colors=np.array([FORCE_RGB, MOMENT_RGB], dtype=np.uint8),
            shaft_radius=0.0015,
            head_radius=0.0035,
            head_length=0.006,
        )
        self.contacts = scene.add_arrows(
            f"{root}/contacts",
            points=np.zeros((1, 2, 3), dtype=np.float32),
            colors=CONTACT_RGB,
            shaft_radius=0.0004,
            head_radius=0.0012,
            head_length=0.0025,
            visible=False,
        )
        self._wrench_visible = False
        self.ghost: Any = None
        self._ghost_visible = False
        self._peg_state: dict[int, int] = {}
        self.peg_state = np.zeros(0, dtype=np.int8)  # the last frame's states
        self._last_pose: dict[int, np.ndarray] = {}

    @staticmethod
    def _opacity(bm: BodyMesh, xray: bool, hole_xray: bool = False) -> float | None:
        alpha = float(bm.rgba[3])
        if xray and bm.body in XRAY_BODIES:
            return min(XRAY_OPACITY, alpha)
        if xray and bm.body == PEG_PLATE and bm.peg < 0:  # the disc: {p̄} and the wrench show
            return min(DISC_XRAY_OPACITY, alpha)
        if hole_xray and bm.body == HOLE_PLATE:
            return min(HOLE_XRAY_OPACITY, alpha)
        return None if alpha >= 1.0 else alpha

    def _apply_opacity(self) -> None:
        for i, bm in enumerate(self.model.meshes):
            if bm.body in (*XRAY_BODIES, HOLE_PLATE, PEG_PLATE) and bm.peg < 0:
                self.meshes[i].opacity = self._opacity(bm, self._xray, self._hole_xray)

    def set_xray(self, xray: bool) -> None:
        """Draw the tool and flange see-through (True) or as they are."""
        self._xray = bool(xray)
        self._apply_opacity()

    def set_hole_xray(self, see_through: bool) -> None:
        """Draw the hole plate see-through (True), so the pegs inside the holes show."""
        self._hole_xray = bool(see_through)
        self._apply_opacity()

    def set_arm_visible(self, visible: bool) -> None:
        """Show or hide the arm's links (bodies named ``ur5e_*``)."""
        for i, bm in enumerate(self.model.meshes):
            if bm.body.startswith(ARM_PREFIX):
                self.meshes[i].visible = visible

    def set_ghost(self, T_parent_plate: np.ndarray | None, parent: str = "tool") -> None:
        """The peg plate drawn see-through (green) at a believed pose ``T_parent_plate`` (4×4)
        in body ``parent``'s frame (moving with it); None removes it. Shown by frames whose
        :attr:`FrameState.ghost` is set.
        """
        if self.ghost is not None:
            self.ghost.remove()
            self.ghost = None
            self._ghost_visible = False
        if T_parent_plate is None or parent not in self.model.body_names:
            return
        b = self.model.body_names.index(parent)
        if b not in self.bodies:
            return
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, np.asarray(T_parent_plate[:3, :3], dtype=float).ravel())
        scene = self.server.scene
        self.ghost = scene.add_frame(
            f"{self.root}/{parent}/ghost_plate",
            show_axes=False,
            position=np.asarray(T_parent_plate[:3, 3], dtype=float),
            wxyz=q,
            visible=False,
        )
        for i, bm in enumerate(self.model.meshes):
            if bm.body == PEG_PLATE:
                scene.add_mesh_simple(
                    f"{self.root}/{parent}/ghost_plate/mesh{i}",
                    vertices=bm.vertices_b,
                    faces=bm.faces,
                    color=GHOST_RGB,
                    opacity=GHOST_OPACITY,
                    flat_shading=False,
                )

    def update(self, state: FrameState) -> None:
        """Move the scene to one frame (thread-safe; one batch of messages)."""
        with self._lock:
            pos, quat = self.model.kinematics(np.asarray(state.q, dtype=float))
            with self.server.atomic():
                for b in self.model.moving_bodies:
                    pose = np.concatenate([pos[b], quat[b]])
                    last = self._last_pose.get(b)
                    if last is not None and np.array_equal(last, pose):
                        continue
                    self._last_pose[b] = pose
                    h = self.bodies[b]
                    h.position = pose[:3]
                    h.wxyz = pose[3:]
                self._update_wrench(state)
                self._update_contacts(state)
                self._update_pegs(state)
                want = bool(state.ghost and self.show_ghost and self.ghost is not None)
                if want != self._ghost_visible and self.ghost is not None:
                    self.ghost.visible = want
                    self._ghost_visible = want

    def _update_pegs(self, state: FrameState) -> None:
        if state.peg_depth_m is None or not self.peg_meshes:
            return
        states = self.model.peg_states(state.peg_depth_m, state.contact_pos, self.seated_m)
        self.peg_state = states
        for k, i in self.peg_meshes.items():
            st = int(states[k]) if k < states.size and self.show_peg_states else FREE
            if self._peg_state.get(k) == st:
                continue
            self._peg_state[k] = st
            rgb = PEG_STATE_RGB.get(st)
            self.meshes[i].color = _rgb(self.model.meshes[i].rgba) if rgb is None else rgb

    def _set_wrench_visible(self, visible: bool) -> None:
        if visible != self._wrench_visible:
            self.wrench_frame.visible = visible
            self._wrench_visible = visible

    def _set_pbar_visible(self, visible: bool) -> None:
        if visible != self._pbar_visible:
            self.pbar.visible = visible
            self._pbar_visible = visible

    def _update_wrench(self, state: FrameState) -> None:
        if state.pos_world_pbar is None or state.quat_world_pbar is None:
            self._set_pbar_visible(False)
            return
        if not self._pbar_fixed:
            self.pbar.position = np.asarray(state.pos_world_pbar, dtype=float)
            self.pbar.wxyz = np.asarray(state.quat_world_pbar, dtype=float)
        self._set_pbar_visible(True)
        w = state.wrench_pbar
        if w is None or not self.show_wrench or not np.all(np.isfinite(w)):
            self._set_wrench_visible(False)
            return
        a = self._offset_pbar
        if a is None:  # the lever's world direction, in {p̄} as it is at the first frame
            a = _quat_rotate_inv(np.asarray(state.quat_world_pbar, float), self.wrench_offset)
            self._offset_pbar = a
            self.lever.points = np.array([[np.zeros(3), a]], dtype=np.float32)
        wf = float(w[0]), float(w[1]), float(w[2])
        if math.hypot(*wf) < WRENCH_MIN_N:
            f = (0.0, 0.0, 0.0)
        else:
            f = _scaled3(wf, self.force_scale, WRENCH_MIN_M)
        m = _scaled3((float(w[3]), float(w[4]), float(w[5])), self.moment_scale, WRENCH_MIN_M)
        self.wrench.points = np.array(
            [
                [a, (a[0] + f[0], a[1] + f[1], a[2] + f[2])],
                [a, (a[0] + m[0], a[1] + m[1], a[2] + m[2])],
            ],
            dtype=np.float32,
        )
        self._set_wrench_visible(True)

    def _update_contacts(self, state: FrameState) -> None:
        cp, cf = state.contact_pos, state.contact_force
        if not self.show_contacts or cp is None or cf is None or len(cp) == 0:
            if self.contacts.visible:
                self.contacts.visible = False
            return
        cp = np.asarray(cp, dtype=np.float32)
        # the force on the second geom of each contact: drawn pointing into that body from the point
        tip = cp + scaled_arrow(cf, self.contact_scale, CONTACT_MAX_M).astype(np.float32)
        self.contacts.points = np.stack([cp, tip], axis=1)
        self.contacts.visible = True

    def remove(self) -> None:
        """Remove every node of this scene."""
        self.set_ghost(None)
        for h in [
            self.wrench,
            self.lever,
            self.wrench_frame,
            self.pbar,
            self.contacts,
            *self.meshes,
            *self.bodies.values(),
        ]:
            h.remove()


def _rgb(rgba: tuple[float, ...]) -> tuple[int, int, int]:
    return (round(255 * rgba[0]), round(255 * rgba[1]), round(255 * rgba[2]))


def wrench_offset_m(model: SceneModel) -> np.ndarray:
    """Where the wrench arrows start, from O_p̄ [m] (world axes): level with it, just beyond
    the peg plate's rim, on the side the ``side`` camera looks from (so the ``front`` view
    shows them beside the plate, not over the pegs)."""
    radius = 0.03
    for bm in model.meshes:
        if bm.body == PEG_PLATE:
            radius = max(radius, float(np.max(np.hypot(bm.vertices_b[:, 0], bm.vertices_b[:, 1]))))
    model.kinematics(np.zeros(model.nq))
    holes = model.body_pos(HOLE_PLATE)  # it does not move: the same side in every frame
    h = _away_from_base(model, holes if holes is not None else np.zeros(3))
    return np.array([h[1], -h[0], 0.0]) * (radius + WRENCH_CLEARANCE_M)


CAMERA_PRESETS = ("front", "side", "close-up", "follow")
_ELEVATION_DEG = {"front": 22.0, "side": 18.0, "close-up": 30.0, "follow": 25.0}


def _away_from_base(model: SceneModel, centre: np.ndarray) -> np.ndarray:
    """The horizontal unit vector from the arm's base to ``centre`` (a default without an arm)."""
    base = model.body_pos("ur5e_base")
    if base is not None:
        d = (centre - base)[:2]
        if np.linalg.norm(d) > 1e-6:
            return d / np.linalg.norm(d)
    d = np.array([0.75, -0.55])
    return d / np.linalg.norm(d)


def camera_preset(
    model: SceneModel, name: str = "front", q: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """A camera (position, look-at) of one of :data:`CAMERA_PRESETS`.

    - ``front``: both plates from beyond them, the arm behind them, a little above;
    - ``side``: both plates from the side, at right angles to ``front``;
    - ``close-up``: the hole plate's top and the pegs, near;
    - ``follow``: near the peg plate, looking at it (re-aimed every frame by the viewer).

    Args:
        model: the scene.
        name: the preset.
        q: the drive joints to frame; None keeps the model's last pose.

    Raises:
        ConfigError: an unknown preset.
    """
    if name not in CAMERA_PRESETS:
        raise ConfigError(f"camera: expected one of {list(CAMERA_PRESETS)}, got {name!r}")
    if q is not None:
        model.kinematics(np.asarray(q, dtype=float))
    if name == "follow":
        centre, radius = model.extent_m([PEG_PLATE])
        distance = max(3.0 * radius, 0.08)
    elif name == "close-up":
        centre, radius = model.extent_m([HOLE_PLATE])
        top = model.body_pos(HOLE_PLATE)
        if top is not None:
            centre = np.array([centre[0], centre[1], top[2]])
        distance = max(2.2 * radius, 0.08)
    else:
        centre, radius = model.extent_m([HOLE_PLATE, PEG_PLATE])
        distance = max(2.4 * radius, 0.15)
    h = _away_from_base(model, centre)
    if name == "side":
        h = np.array([h[1], -h[0]])  # to the right of the arm's reach
    el = np.radians(_ELEVATION_DEG[name])
    direction = np.array([h[0] * np.cos(el), h[1] * np.cos(el), np.sin(el)])
    return centre + distance * direction, centre


def camera_for(model: SceneModel, q: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The initial camera: :func:`camera_preset` ``"front"`` at ``q``."""
    return camera_preset(model, "front", q)


__all__ = [
    "CAMERA_PRESETS",
    "PEG_STATE_RGB",
    "FrameState",
    "SceneNodes",
    "arrow_length_m",
    "camera_for",
    "camera_preset",
    "episode_frame",
    "scaled_arrow",
    "seated_depth_m",
    "wrench_offset_m",
]
