"""The 3-D scene on a viser server: body meshes, the wrist wrench and contact forces, per frame.

Shared by the episode viewer, the live viewer and the HTML export. One scene node per drawn
body (its meshes are children in the body frame), so a frame is a pose per *moving* body plus
two arrow sets: the cost per frame does not grow with the number of ring boxes.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from multipih.experiment.episode import Episode
from multipih.viewer.scene import SceneModel

if TYPE_CHECKING:  # pragma: no cover
    import viser

FORCE_RGB = (220, 40, 40)
MOMENT_RGB = (150, 60, 210)
CONTACT_RGB = (20, 150, 240)
ARM_PREFIX = "ur5e_"
XRAY_BODIES = ("tool", "ur5e_flange")  # drawn see-through: the sensor and {p̄} are inside
XRAY_OPACITY = 0.3


@dataclass
class FrameState:
    """What one frame draws.

    Attributes:
        q: drive joints (nq,).
        wrench_pbar: the F/T reading in {p̄} (6,) [N, N·m], or None.
        pos_world_pbar, quat_world_pbar: the nominal peg frame (3,), (4,) wxyz, or None.
        contact_pos, contact_force: (k, 3) world [m], [N] (the active contacts), or None.
    """

    q: np.ndarray
    wrench_pbar: np.ndarray | None = None
    pos_world_pbar: np.ndarray | None = None
    quat_world_pbar: np.ndarray | None = None
    contact_pos: np.ndarray | None = None
    contact_force: np.ndarray | None = None


def episode_frame(ep: Episode, k: int) -> FrameState:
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
    )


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
        force_scale_m_per_n, moment_scale_m_per_nm, contact_scale_m_per_n: arrow lengths.
        xray: draw the tool and flange see-through, so the wrench arrows inside them show.
    """

    def __init__(
        self,
        server: viser.ViserServer,
        model: SceneModel,
        root: str = "/scene",
        *,
        force_scale_m_per_n: float = 0.008,
        moment_scale_m_per_nm: float = 0.1,
        contact_scale_m_per_n: float = 0.02,
        xray: bool = True,
    ) -> None:
        self.server = server
        self.model = model
        self.root = root
        self.force_scale_m_per_n = force_scale_m_per_n
        self.moment_scale_m_per_nm = moment_scale_m_per_nm
        self.contact_scale_m_per_n = contact_scale_m_per_n
        self.show_wrench = True
        self.show_contacts = True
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
        for i, bm in enumerate(model.meshes):
            rgb = (round(255 * bm.rgba[0]), round(255 * bm.rgba[1]), round(255 * bm.rgba[2]))
            self.meshes.append(
                scene.add_mesh_simple(
                    f"{root}/{bm.body}/mesh{i}",
                    vertices=bm.vertices_b,
                    faces=bm.faces,
                    color=rgb,
                    opacity=self._opacity(bm.body, bm.rgba[3], xray),
                    flat_shading=False,
                )
            )
        self.pbar = scene.add_frame(
            f"{root}/pbar", axes_length=0.015, axes_radius=0.0006, origin_radius=0.001
        )
        zero = np.zeros((2, 2, 3), dtype=np.float32)
        self.wrench = scene.add_arrows(
            f"{root}/wrench",
            points=zero,
            colors=np.array([FORCE_RGB, MOMENT_RGB], dtype=np.uint8),
            shaft_radius=0.0012,
            head_radius=0.0028,
            head_length=0.005,
        )
        self.contacts = scene.add_arrows(
            f"{root}/contacts",
            points=np.zeros((1, 2, 3), dtype=np.float32),
            colors=CONTACT_RGB,
            shaft_radius=0.0005,
            head_radius=0.0011,
            head_length=0.002,
            visible=False,
        )
        self._last_pose: dict[int, np.ndarray] = {}

    @staticmethod
    def _opacity(body: str, alpha: float, xray: bool) -> float | None:
        if xray and body in XRAY_BODIES:
            return min(XRAY_OPACITY, float(alpha))
        return None if alpha >= 1.0 else float(alpha)

    def set_xray(self, xray: bool) -> None:
        """Draw the tool and flange see-through (True) or as they are."""
        for i, bm in enumerate(self.model.meshes):
            if bm.body in XRAY_BODIES:
                self.meshes[i].opacity = self._opacity(bm.body, bm.rgba[3], xray)

    def set_arm_visible(self, visible: bool) -> None:
        """Show or hide the arm's links (bodies named ``ur5e_*``)."""
        for i, bm in enumerate(self.model.meshes):
            if bm.body.startswith(ARM_PREFIX):
                self.meshes[i].visible = visible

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

    def _update_wrench(self, state: FrameState) -> None:
        if state.pos_world_pbar is None or state.quat_world_pbar is None:
            self.pbar.visible = False
            self.wrench.visible = False
            return
        o = np.asarray(state.pos_world_pbar, dtype=float)
        qw = np.asarray(state.quat_world_pbar, dtype=float)
        self.pbar.position = o
        self.pbar.wxyz = qw
        self.pbar.visible = True
        if (
            state.wrench_pbar is None
            or not self.show_wrench
            or not np.all(np.isfinite(state.wrench_pbar))
        ):
            self.wrench.visible = False
            return
        w = np.asarray(state.wrench_pbar, dtype=float)
        f_world = _quat_rotate(qw, w[:3]) * self.force_scale_m_per_n
        m_world = _quat_rotate(qw, w[3:]) * self.moment_scale_m_per_nm
        pts = np.array([[o, o + f_world], [o, o + m_world]], dtype=np.float32)
        self.wrench.points = pts
        self.wrench.visible = True

    def _update_contacts(self, state: FrameState) -> None:
        cp, cf = state.contact_pos, state.contact_force
        if not self.show_contacts or cp is None or cf is None or len(cp) == 0:
            if self.contacts.visible:
                self.contacts.visible = False
            return
        cp = np.asarray(cp, dtype=np.float32)
        # the force on the second geom of each contact: drawn pointing into that body from the point
        tip = cp + np.asarray(cf, dtype=np.float32) * np.float32(self.contact_scale_m_per_n)
        self.contacts.points = np.stack([cp, tip], axis=1)
        self.contacts.visible = True

    def remove(self) -> None:
        """Remove every node of this scene."""
        for h in [*self.meshes, *self.bodies.values(), self.pbar, self.wrench, self.contacts]:
            h.remove()


def camera_for(model: SceneModel, q: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A camera (position, look-at) framing the two plates from the side, a little above.

    Args:
        model: the scene.
        q: the drive joints to frame (an episode's first frame); None keeps the last pose.
    """
    if q is not None:
        model.kinematics(np.asarray(q, dtype=float))
    centre, radius = model.extent_m(["hole_plate", "peg_plate"])
    distance = max(3.2 * radius, 0.15)
    direction = np.array([0.75, -0.55, 0.45])  # from the side away from the arm base
    return centre + distance * direction / np.linalg.norm(direction), centre


__all__ = ["FrameState", "SceneNodes", "camera_for", "episode_frame"]
