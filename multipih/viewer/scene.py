"""The scene of an episode rebuilt from its MJCF: triangle meshes per body, body poses per frame.

No viser here: :class:`SceneModel` is numpy + MuJoCo (+ trimesh for capsules and spheres), so it
can be tested and benchmarked without a browser. Geoms are merged per (body, colour) into one
mesh in the body's frame; a frame is then just the poses of the bodies that move.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from multipih.exceptions import DataFormatError

HIDDEN_GROUP = 3  # MuJoCo geom groups >= 3 are collision-only / invisible here
PEG_PLATE = "peg_plate"
HOLE_PLATE = "hole_plate"
PBAR_SITE = "peg_nominal"  # the site of the nominal peg frame {p̄}
_PEG_GEOM = re.compile(r"peg(\d+)$")
TOUCH_TOL_M = 1e-3  # a contact this close to a peg's cylinder touches it [m]

#: per-peg states (:meth:`SceneModel.peg_states`)
FREE, TOUCHING, IN_HOLE, SEATED = 0, 1, 2, 3
PEG_STATE_NAMES = ("free", "touching", "in the hole", "seated")


@dataclass(frozen=True)
class BodyMesh:
    """One mesh of a body: all its visible geoms of one colour, in the body frame.

    Attributes:
        body: body name (``"world"`` for static world geoms).
        vertices_b: (V, 3) float32 vertices in the body frame [m].
        faces: (F, 3) uint32 triangle indices.
        rgba: colour, 4 floats in [0, 1].
        n_geoms: how many MuJoCo geoms were merged into it.
        peg: the peg's index for a peg's own mesh (geom ``peg{k}`` of body ``peg_plate``, one
            mesh per peg so each can show its state), else -1.
    """

    body: str
    vertices_b: np.ndarray
    faces: np.ndarray
    rgba: tuple[float, float, float, float]
    n_geoms: int
    peg: int = -1


def _box(half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A box with 4 vertices per face (so smooth shading stays flat)."""
    hx, hy, hz = (float(v) for v in half)
    corners = np.array(
        [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    )
    # faces as corner quads (outward, counter-clockwise)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    verts = np.concatenate([corners[list(q)] for q in quads])
    faces = np.concatenate(
        [[[4 * i, 4 * i + 1, 4 * i + 2], [4 * i, 4 * i + 2, 4 * i + 3]] for i in range(6)]
    )
    return verts, faces


def _cylinder(
    radius: float, half_height: float, sections: int = 32
) -> tuple[np.ndarray, np.ndarray]:
    """A closed cylinder along z; side and cap vertices separate (smooth sides, flat caps)."""
    a = np.linspace(0.0, 2 * np.pi, sections, endpoint=False)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)
    n = sections
    bot = np.column_stack([ring, np.full(n, -half_height)])
    top = np.column_stack([ring, np.full(n, half_height)])
    verts = np.concatenate([bot, top, bot, top, [[0, 0, -half_height], [0, 0, half_height]]])
    i = np.arange(n)
    j = (i + 1) % n
    side = np.concatenate([np.stack([i, j, n + j], 1), np.stack([i, n + j, n + i], 1)])
    cb, ct = 4 * n, 4 * n + 1
    bottom = np.stack([np.full(n, cb), 2 * n + j, 2 * n + i], 1)
    topcap = np.stack([np.full(n, ct), 3 * n + i, 3 * n + j], 1)
    return verts, np.concatenate([side, bottom, topcap])


def _trimesh_primitive(kind: str, size: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    if kind == "capsule":
        m = trimesh.creation.capsule(
            height=2 * float(size[1]), radius=float(size[0]), count=[16, 16]
        )
    elif kind == "sphere":
        m = trimesh.creation.icosphere(subdivisions=2, radius=float(size[0]))
    else:  # ellipsoid
        m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        m.apply_scale(np.asarray(size[:3], dtype=float))
    return np.asarray(m.vertices), np.asarray(m.faces)


def geom_mesh(model: mujoco.MjModel, g: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The triangle mesh of geom ``g`` in its own frame, or None for planes/heightfields."""
    t = int(model.geom_type[g])
    size = model.geom_size[g]
    G = mujoco.mjtGeom
    if t == G.mjGEOM_BOX:
        return _box(size)
    if t == G.mjGEOM_CYLINDER:
        return _cylinder(float(size[0]), float(size[1]))
    if t == G.mjGEOM_CAPSULE:
        return _trimesh_primitive("capsule", size)
    if t == G.mjGEOM_SPHERE:
        return _trimesh_primitive("sphere", size)
    if t == G.mjGEOM_ELLIPSOID:
        return _trimesh_primitive("ellipsoid", size)
    if t == G.mjGEOM_MESH:
        mid = int(model.geom_dataid[g])
        va, vn = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
        fa, fn = int(model.mesh_faceadr[mid]), int(model.mesh_facenum[mid])
        return model.mesh_vert[va : va + vn].copy(), model.mesh_face[fa : fa + fn].copy()
    return None  # plane, hfield, sdf: not drawn


def _quat_to_R(q: np.ndarray) -> np.ndarray:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, np.asarray(q, dtype=float))
    return R.reshape(3, 3)


class SceneModel:
    """An episode's scene: the MuJoCo model with the episode's plate poses, drawn as meshes.

    Args:
        mjcf: the scene's MJCF string (an episode's ``meta["mjcf"]``).
        joint_names: the drive joints that ``q`` rows set, in order.
        peg_plate_pose: pos (3) + quat wxyz (4) of body ``peg_plate`` (grasp error), or None.
        hole_plate_pose: pos + quat of body ``hole_plate`` (hole error), or None.

    Raises:
        DataFormatError: the MJCF does not compile or a named joint/body does not exist.
    """

    def __init__(
        self,
        mjcf: str,
        joint_names: Sequence[str],
        peg_plate_pose: Sequence[float] | None = None,
        hole_plate_pose: Sequence[float] | None = None,
    ) -> None:
        try:
            self.model = mujoco.MjModel.from_xml_string(mjcf)
        except (ValueError, TypeError) as exc:
            raise DataFormatError(f"episode mjcf: does not compile ({exc})") from None
        self.mjcf = mjcf
        m = self.model
        for body, pose in (("peg_plate", peg_plate_pose), ("hole_plate", hole_plate_pose)):
            if pose is None:
                continue
            bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
            if bid < 0:
                raise DataFormatError(f"episode mjcf: has no body {body!r} for its pose in meta")
            if len(pose) != 7:
                raise DataFormatError(
                    f"episode meta: {body}_pose: expected 7 numbers, got {len(pose)}"
                )
            m.body_pos[bid] = pose[:3]
            m.body_quat[bid] = pose[3:]
        self.data = mujoco.MjData(m)
        self.joint_names = list(joint_names)
        self._qadr = []
        for name in self.joint_names:
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(m.njnt)]
                raise DataFormatError(f"episode: joint {name!r} not in the mjcf; joints: {names}")
            if int(m.jnt_type[jid]) not in (
                mujoco.mjtJoint.mjJNT_HINGE,
                mujoco.mjtJoint.mjJNT_SLIDE,
            ):
                raise DataFormatError(f"episode: joint {name!r} is not a hinge or slide joint")
            self._qadr.append(int(m.jnt_qposadr[jid]))
        self._qadr_arr = np.asarray(self._qadr, dtype=int)
        self.body_names = [
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}" for b in range(m.nbody)
        ]
        self.meshes = self._build_meshes()
        drawn = sorted({self.body_names.index(bm.body) for bm in self.meshes})
        # bodies that move: a joint somewhere on the chain to the world (or a mocap body)
        moving = np.zeros(m.nbody, dtype=bool)
        for b in range(1, m.nbody):
            p = int(m.body_parentid[b])
            moving[b] = bool(m.body_jntnum[b] > 0 or m.body_mocapid[b] >= 0 or moving[p])
        self.drawn_bodies = drawn
        self.moving_bodies = [b for b in drawn if moving[b]]
        self.static_bodies = [b for b in drawn if not moving[b]]
        self.kinematics(np.zeros(len(self._qadr)))

    def _build_meshes(self) -> list[BodyMesh]:
        m = self.model
        groups: dict[tuple[int, tuple[float, ...], int], list[tuple[np.ndarray, np.ndarray]]] = {}
        plate = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, PEG_PLATE)
        self.peg_geoms: dict[int, int] = {}  # peg index -> geom id
        self._peg_g: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
        for g in range(m.ngeom):
            rgba = m.geom_rgba[g]
            if m.geom_matid[g] >= 0 and np.allclose(rgba, [0.5, 0.5, 0.5, 1.0]):
                rgba = m.mat_rgba[m.geom_matid[g]]
            if float(rgba[3]) <= 0.0 or int(m.geom_group[g]) >= HIDDEN_GROUP:
                continue
            mesh = geom_mesh(m, g)
            if mesh is None:
                continue
            v, f = mesh
            R = _quat_to_R(m.geom_quat[g])
            v_b = v @ R.T + m.geom_pos[g]
            peg = -1
            if int(m.geom_bodyid[g]) == plate:
                match = _PEG_GEOM.match(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "")
                if match:
                    peg = int(match.group(1))
                    self.peg_geoms[peg] = g
            key = (int(m.geom_bodyid[g]), tuple(round(float(c), 4) for c in rgba), peg)
            groups.setdefault(key, []).append((v_b, f))
        out = []
        for (b, rgba, peg), parts in groups.items():
            offs = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
            verts = np.concatenate([v for v, _ in parts]).astype(np.float32)
            faces = np.concatenate([f + o for (_, f), o in zip(parts, offs, strict=True)]).astype(
                np.uint32
            )
            out.append(
                BodyMesh(
                    self.body_names[b],
                    verts,
                    faces,
                    (rgba[0], rgba[1], rgba[2], rgba[3]),
                    len(parts),
                    peg,
                )
            )
        return out

    @property
    def nq(self) -> int:
        return len(self._qadr)

    def kinematics(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Set the drive joints to ``q`` and run forward kinematics.

        Returns:
            ``(pos_world (nbody, 3), quat_world_wxyz (nbody, 4))`` of every body (views into
            the model's data: copy them to keep them).
        """
        d = self.data
        d.qpos[self._qadr_arr] = q
        mujoco.mj_kinematics(self.model, d)
        return d.xpos, d.xquat

    def site_pos(self, name: str) -> np.ndarray | None:
        """World position of a site after the last :meth:`kinematics`, or None if absent."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        return None if sid < 0 else self.data.site_xpos[sid].copy()

    def body_pos(self, name: str) -> np.ndarray | None:
        bid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
        return None if bid < 0 else self.data.xpos[bid].copy()

    def peg_states(
        self, depth_m: np.ndarray, contact_pos: np.ndarray | None, seated_m: float
    ) -> np.ndarray:
        """Each peg's state after the last :meth:`kinematics`: :data:`FREE`, :data:`TOUCHING`,
        :data:`IN_HOLE` or :data:`SEATED`.

        Args:
            depth_m: the true depth of each peg's tip below its hole's top face (n_pegs,) [m]
                (an episode's ``gt_depth_m[k]``; < 0 above it).
            contact_pos: the frame's contact points (k, 3) world [m], or None.
            seated_m: the depth from which a peg is seated [m] (its length less the tolerance).

        A peg is seated at ``depth >= seated_m``, in the hole at ``depth > 0``, touching when a
        contact point lies on it (within :data:`TOUCH_TOL_M` of its cylinder), else free.
        """
        depth = np.asarray(depth_m, dtype=float)
        out = np.full(depth.shape, FREE, dtype=np.int8)
        if contact_pos is not None and len(contact_pos) and self.peg_geoms:
            if self._peg_g is None:
                ks = np.array(sorted(self.peg_geoms), dtype=int)
                gs = np.array([self.peg_geoms[k] for k in ks], dtype=int)
                size = self.model.geom_size[gs]
                self._peg_g = (ks, gs, size[:, 0] + TOUCH_TOL_M, size[:, 1] + TOUCH_TOL_M)
            ks, gs, r, half = self._peg_g
            d = self.data
            cp = np.asarray(contact_pos, dtype=float)
            # every contact in every peg's frame (its axis along z): (pegs, contacts, 3)
            local = np.matmul(
                cp[None, :, :] - d.geom_xpos[gs][:, None, :], d.geom_xmat[gs].reshape(-1, 3, 3)
            )
            on = (np.hypot(local[..., 0], local[..., 1]) <= r[:, None]) & (
                np.abs(local[..., 2]) <= half[:, None]
            )
            hit = ks[on.any(axis=1)]
            out[hit[hit < out.size]] = TOUCHING
        out[depth > 0.0] = IN_HOLE
        out[depth >= seated_m] = SEATED
        return out

    def T_tool_plate(self, theta_rad: float) -> np.ndarray | None:
        """The peg plate's pose in the tool body's frame for a grasp tilt ``theta_rad`` about
        Y_p through O_p (the simulator's grasp error, the other two angles zero): where the
        robot believes the plate is once it has estimated θ. None without the two sites.
        """
        m = self.model
        s_pbar = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "peg_nominal")
        s_p = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "peg_true")
        if s_pbar < 0 or s_p < 0:
            return None

        def T(pos: np.ndarray, quat: np.ndarray) -> np.ndarray:
            out = np.eye(4)
            out[:3, :3] = _quat_to_R(quat)
            out[:3, 3] = pos
            return out

        T_tool_pbar = T(m.site_pos[s_pbar], m.site_quat[s_pbar])
        T_b_p = T(m.site_pos[s_p], m.site_quat[s_p])
        c, s = np.cos(theta_rad), np.sin(theta_rad)
        R_y = np.eye(4)
        R_y[:3, :3] = [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
        T_p_b = np.eye(4)
        T_p_b[:3, :3] = T_b_p[:3, :3].T
        T_p_b[:3, 3] = -T_b_p[:3, :3].T @ T_b_p[:3, 3]
        return T_tool_pbar @ R_y @ T_p_b

    def site_in_body(self, name: str) -> tuple[str, np.ndarray, np.ndarray] | None:
        """The body a site is fixed to and the site's pose in it (pos (3), quat wxyz (4)), or
        None if absent."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        if sid < 0:
            return None
        m = self.model
        return (
            self.body_names[int(m.site_bodyid[sid])],
            m.site_pos[sid].copy(),
            m.site_quat[sid].copy(),
        )

    def site_parent(self, name: str) -> str | None:
        """The body a site is attached to, or None if absent."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        return None if sid < 0 else self.body_names[int(self.model.site_bodyid[sid])]

    def extent_m(self, bodies: Sequence[str]) -> tuple[np.ndarray, float]:
        """Centre and radius of the named bodies' meshes in the current pose (for the camera)."""
        pts = []
        for bm in self.meshes:
            if bm.body in bodies:
                b = self.body_names.index(bm.body)
                R = _quat_to_R(self.data.xquat[b])
                pts.append(bm.vertices_b @ R.T + self.data.xpos[b])
        if not pts:
            return np.zeros(3), 1.0
        allp = np.concatenate(pts)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        return (lo + hi) / 2, float(np.linalg.norm(hi - lo) / 2)


__all__ = [
    "FREE",
    "IN_HOLE",
    "PBAR_SITE",
    "PEG_STATE_NAMES",
    "SEATED",
    "TOUCHING",
    "BodyMesh",
    "SceneModel",
    "geom_mesh",
]
