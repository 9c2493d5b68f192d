"""Two cameras on the tool (seed 004's vision tool): :class:`ToolCameras`.

Seed 004 mounts two cameras on the end-effector, one either side of the part, both looking at the
assembly place below the part's tips (its Fig. 2), and feeds two 128×128 RGB images to SAC-SV.
Here: two MuJoCo free cameras that move with the peg frame {p̄} — placed ``side_m`` either side of
O_p̄ along X_p̄ and ``up_m`` above it, looking at a point ``ahead_m`` below the tips — rendered
offscreen (``MUJOCO_GL=egl`` works headless; the shadow map is kept small). Rendering changes no
physics: only the model's visual options are touched.
"""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np

from multipih.exceptions import ConfigError
from multipih.sim import Sim

#: the shadow map's side [px]: MuJoCo's default 4096 costs ~10× the render time
SHADOW_SIZE = 512


def _check_offscreen() -> None:
    """A clear error instead of MuJoCo's fatal one when there is no display and the GL backend
    is GLFW (``MUJOCO_GL`` was not ``egl`` or ``osmesa`` when mujoco was first imported;
    importing multipih first sets ``egl`` on a machine without a display)."""
    from mujoco.rendering.classic import gl_context

    backend = getattr(getattr(gl_context, "GLContext", None), "__module__", "")
    if "glfw" in backend and not os.environ.get("DISPLAY"):
        raise ConfigError(
            "MUJOCO_GL: expected egl or osmesa for offscreen rendering without a display, got "
            f"{os.environ.get('MUJOCO_GL')!r} at mujoco's import (GLFW); set MUJOCO_GL=egl "
            "before importing mujoco"
        )


class ToolCameras:
    """Renders the two tool cameras' images, channel-first uint8 (3, n, n) each."""

    def __init__(
        self,
        sim: Sim,
        size: int = 128,
        *,
        side_m: float = 0.025,
        up_m: float = 0.015,
        ahead_m: float = 0.002,
    ) -> None:
        if size < 16 or size > 1024:
            raise ConfigError(f"size: expected 16..1024 px, got {size!r}")
        _check_offscreen()
        self.sim = sim
        m = sim.model
        m.vis.quality.shadowsize = SHADOW_SIZE
        m.vis.global_.offwidth = max(int(m.vis.global_.offwidth), size)
        m.vis.global_.offheight = max(int(m.vis.global_.offheight), size)
        self._renderer = mujoco.Renderer(m, size, size)
        self._side, self._up, self._ahead = float(side_m), float(up_m), float(ahead_m)
        self._cams = [mujoco.MjvCamera(), mujoco.MjvCamera()]
        for c in self._cams:
            c.type = mujoco.mjtCamera.mjCAMERA_FREE

    def _place(self, cam: mujoco.MjvCamera, eye: np.ndarray, target: np.ndarray) -> None:
        u = target - eye
        d = float(np.linalg.norm(u))
        u = u / d
        cam.lookat[:] = target
        cam.distance = d
        cam.azimuth = math.degrees(math.atan2(u[1], u[0]))
        cam.elevation = math.degrees(math.asin(max(-1.0, min(1.0, float(u[2])))))

    def render(self, T_world_pbar: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The two images now, the cameras placed on the tool pose ``T_world_pbar`` (the
        encoders' {p̄}: cameras on the tool move with the flange)."""
        T = np.asarray(T_world_pbar, dtype=float)
        R, p = T[:3, :3], T[:3, 3]
        l = self.sim.peg_set.peg_length_m
        target = p - R[:, 2] * (l + self._ahead)
        out = []
        for sign, cam in zip((1.0, -1.0), self._cams, strict=True):
            eye = p + R[:, 0] * (sign * self._side) + R[:, 2] * self._up
            self._place(cam, eye, target)
            self._renderer.update_scene(self.sim.data, camera=cam)
            img = self._renderer.render()
            out.append(np.ascontiguousarray(img.transpose(2, 0, 1)))
        return out[0], out[1]

    def close(self) -> None:
        self._renderer.close()
