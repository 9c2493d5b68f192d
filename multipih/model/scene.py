"""Build the MuJoCo scene of a peg-hole set: hole plate, peg plate, F/T sensor, drive.

``build_spec(peg_set, config) -> mujoco.MjSpec`` builds; ``build_model`` compiles. Everything a
controller may know about the scene (nominal poses from CAD) is in :class:`SceneInfo`, computed
from the spec and the config alone, without MuJoCo.

Collision filtering (contype/conaffinity bits):

- bit 1: pegs (contype 1) against the hole rings and the hole bottom (conaffinity 1);
- bit 2: the peg plate disc (contype 2) against a plain top surface of the hole plate
  (conaffinity 2) that the pegs do not see. The disc seats on one flat geom instead of hundreds
  of ring-top contacts, which is the seated case's cost (SIMNOTES).

A set with ``through_holes`` (a board, e.g. THT4) has no hole bottom, and its board is solid
between the holes: the ring boxes of close holes are thin (they must not intrude into a
neighbour), so a lead landing millimetres beside its hole would find no top face. Boxes from a
quadtree cover the board's top face outside the rings (:func:`board_tiles`), the pegs' bit 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import mujoco
import numpy as np

from multipih._validate import as_vector, check_positive, check_range
from multipih.exceptions import ConfigError, ModelBuildError
from multipih.geometry import PegHoleSet, equivalent_plane
from multipih.geometry.transforms import inv_T, make_T, quat_from_matrix, rotx
from multipih.model.physics import PhysicsOptions

DRIVES = ("ur5e", "wrist")

# names used by the simulator
HOLE_PLATE = "hole_plate"
PEG_PLATE = "peg_plate"
TOOL = "tool"
FT_SITE = "ft"
FT_FORCE = "ft_force"
FT_TORQUE = "ft_torque"
PBAR_SITE = "peg_nominal"
P_SITE = "peg_true"
H_SITE = "hole_true"
WRIST_FLANGE = "flange"
WRIST_JOINTS = ("wrist_x", "wrist_y", "wrist_z", "wrist_rx", "wrist_ry", "wrist_rz")

_CONTYPE_PEG, _CONAFF_RING = 1, 1
_CONTYPE_DISC, _CONAFF_TOP = 2, 2


@dataclass(frozen=True)
class SceneConfig:
    """How the scene is built.

    Attributes:
        drive: ``"ur5e"`` (the arm, default, what results are reported on) or ``"wrist"`` (a stiff
            6-DoF Cartesian servo, for fast sweeps).
        n_segments: boxes per hole ring.
        ring_thickness_mm: radial thickness of the ring boxes (reduced where holes are close).
        physics: solver and contact settings; ``None`` (default): the part's own,
            :meth:`PhysicsOptions.for_set` (the tuned defaults for Q1–Q3). :meth:`resolved`
            fills it in; the built scene and the simulator's setup hold the resolved options.
        hole_plate_pos_world_m: nominal position of the hole plate's top-face centre [m].
        hole_plate_yaw_rad: nominal yaw of the hole plate about world z [rad].
        sensor_offset_m: flange to the F/T sensor's measuring face along the flange z [m].
        gripper_length_m: sensor face to the peg plate's top face [m].
        wrist_kp_lin, wrist_kv_lin: wrist drive translational servo gains [N/m], [N·s/m].
        wrist_kp_rot, wrist_kv_rot: wrist drive rotational servo gains [N·m/rad], [N·m·s/rad].
        wrist_mass_kg: mass of the wrist drive's moving flange [kg].
        wrist_armature_lin, wrist_armature_rot: reflected inertia of the wrist servo joints.
    """

    drive: str = "ur5e"
    n_segments: int = 24
    ring_thickness_mm: float = 10.0
    physics: PhysicsOptions | None = None
    hole_plate_pos_world_m: tuple[float, float, float] = (0.45, 0.10, 0.10)
    hole_plate_yaw_rad: float = 0.0
    sensor_offset_m: float = 0.035
    gripper_length_m: float = 0.03
    wrist_kp_lin: float = 2.0e5
    wrist_kv_lin: float = 2.0e3
    wrist_kp_rot: float = 2.0e3
    wrist_kv_rot: float = 20.0
    wrist_mass_kg: float = 1.0
    wrist_armature_lin: float = 1.0
    wrist_armature_rot: float = 0.01

    def __post_init__(self) -> None:
        if self.drive not in DRIVES:
            raise ConfigError(f"drive: expected one of {list(DRIVES)}, got {self.drive!r}")
        if not isinstance(self.n_segments, int) or not 8 <= self.n_segments <= 256:
            raise ConfigError(
                f"n_segments: expected an integer in [8, 256], got {self.n_segments!r}"
            )
        check_positive("ring_thickness_mm", self.ring_thickness_mm)
        if self.physics is not None and not isinstance(self.physics, PhysicsOptions):
            raise ConfigError(
                f"physics: expected PhysicsOptions or None, got {type(self.physics).__name__}"
            )
        pos = as_vector("hole_plate_pos_world_m", self.hole_plate_pos_world_m, 3)
        object.__setattr__(self, "hole_plate_pos_world_m", tuple(float(v) for v in pos))
        check_range("hole_plate_yaw_rad", self.hole_plate_yaw_rad, -math.pi, math.pi)
        check_positive("sensor_offset_m", self.sensor_offset_m)
        check_positive("gripper_length_m", self.gripper_length_m)
        for f in (
            "wrist_kp_lin",
            "wrist_kv_lin",
            "wrist_kp_rot",
            "wrist_kv_rot",
            "wrist_mass_kg",
            "wrist_armature_lin",
            "wrist_armature_rot",
        ):
            check_positive(f, getattr(self, f))

    def resolved(self, peg_set: PegHoleSet) -> SceneConfig:
        """This config with the part's physics filled in (unchanged when it has options)."""
        if self.physics is not None:
            return self
        return replace(self, physics=PhysicsOptions.for_set(peg_set))

    @property
    def physics_options(self) -> PhysicsOptions:
        """The options of a resolved config (:meth:`resolved`)."""
        if self.physics is None:
            raise ConfigError("physics: not resolved for a part (SceneConfig.resolved)")
        return self.physics


@dataclass(frozen=True)
class SceneInfo:
    """What the cell knows about the scene from CAD (nominal), computed without MuJoCo.

    Attributes:
        drive: the drive.
        T_world_hb: nominal pose of the hole plate's top-face centre.
        T_hb_h: the hole frame {h} (hull pair's hole midpoint on the top face) in {hb}.
        T_flange_tool: the F/T sensor frame (tool body) in the flange frame.
        T_tool_b: nominal pose of the peg plate frame {b} (bottom-face centre) in the tool frame.
        T_b_p: the peg frame {p} in {b}.
        flange_body: name of the flange body.
        arm_joints: names of the drive's joints, in actuator order.
        pair: the hull pair's peg indices.
    """

    drive: str
    T_world_hb: np.ndarray
    T_hb_h: np.ndarray
    T_flange_tool: np.ndarray
    T_tool_b: np.ndarray
    T_b_p: np.ndarray
    flange_body: str
    arm_joints: tuple[str, ...]
    pair: tuple[int, int]

    @property
    def T_world_h(self) -> np.ndarray:
        """Nominal hole frame in the world."""
        return self.T_world_hb @ self.T_hb_h

    @property
    def T_flange_pbar(self) -> np.ndarray:
        """Nominal peg frame {p̄} in the flange frame (the CAD tool transform)."""
        return self.T_flange_tool @ self.T_tool_b @ self.T_b_p

    @property
    def T_tool_pbar(self) -> np.ndarray:
        return self.T_tool_b @ self.T_b_p


def scene_info(peg_set: PegHoleSet, config: SceneConfig) -> SceneInfo:
    ep = equivalent_plane(peg_set)
    c, s = math.cos(config.hole_plate_yaw_rad), math.sin(config.hole_plate_yaw_rad)
    R_world_hb = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    T_world_hb = make_T(R_world_hb, np.asarray(config.hole_plate_pos_world_m))
    # the hole frame mirrors the peg frame: same layout, same axes
    T_hb_h = ep.T_b_p.copy()
    T_flange_tool = make_T(None, np.array([0.0, 0.0, config.sensor_offset_m]))
    z_bottom = config.gripper_length_m + peg_set.peg_plate_thickness_mm / 1000.0
    T_tool_b = make_T(rotx(math.pi), np.array([0.0, 0.0, z_bottom]))
    if config.drive == "ur5e":
        from multipih.model.ur5e import UR5E_FLANGE_BODY, UR5E_JOINTS

        flange, joints = UR5E_FLANGE_BODY, tuple(UR5E_JOINTS)
    else:
        flange, joints = WRIST_FLANGE, WRIST_JOINTS
    return SceneInfo(
        drive=config.drive,
        T_world_hb=T_world_hb,
        T_hb_h=T_hb_h,
        T_flange_tool=T_flange_tool,
        T_tool_b=T_tool_b,
        T_b_p=ep.T_b_p,
        flange_body=flange,
        arm_joints=joints,
        pair=ep.pair,
    )


def wrist_home_T_world_flange(peg_set: PegHoleSet, config: SceneConfig) -> np.ndarray:
    """The wrist drive's zero pose: the peg tips 20 mm above the nominal hole frame, aligned."""
    info = scene_info(peg_set, config)
    T_world_pbar = info.T_world_h @ make_T(None, np.array([0.0, 0.0, peg_set.peg_length_m + 0.02]))
    return T_world_pbar @ inv_T(info.T_flange_pbar)


# -- hole rings ------------------------------------------------------------------------------


def _box_rect_distance(
    point: np.ndarray, centre: np.ndarray, angle: float, half_radial: float, half_tangent: float
) -> float:
    """2-D distance from a point to a rectangle (centre, rotation, half extents)."""
    c, s = math.cos(angle), math.sin(angle)
    d = point - centre
    u = c * d[0] + s * d[1]
    v = -s * d[0] + c * d[1]
    du = max(abs(u) - half_radial, 0.0)
    dv = max(abs(v) - half_tangent, 0.0)
    return math.hypot(du, dv)


def ring_boxes(
    peg_set: PegHoleSet, n_segments: int, max_thickness_m: float
) -> list[list[tuple[np.ndarray, float, float, float]]]:
    """The boxes of each hole ring as (centre_xy, angle, half_radial, half_tangent) [m, rad].

    Each box's inner face is tangent to the hole circle (radius D/2). The radial thickness is
    the largest (up to ``max_thickness_m``) for which no box intrudes into another hole.
    """
    R = peg_set.hole_radius_m
    xy = peg_set.layout_m
    n = len(xy)
    rings = []
    for k in range(n):
        thickness = max_thickness_m
        while True:
            boxes = []
            half_t = (R + thickness) * math.tan(math.pi / n_segments) * 1.02
            for i in range(n_segments):
                a = 2 * math.pi * i / n_segments
                centre = xy[k] + (R + thickness / 2) * np.array([math.cos(a), math.sin(a)])
                boxes.append((centre, a, thickness / 2, half_t))
            intrudes = any(
                _box_rect_distance(xy[m], b[0], b[1], b[2], b[3]) < R + 1e-6
                for m in range(n)
                if m != k
                for b in boxes
            )
            if not intrudes:
                break
            thickness *= 0.9
            if thickness < 0.5e-3:
                raise ModelBuildError(
                    f"holes too close for ring boxes around hole {k}: even a 0.5 mm ring "
                    f"intrudes into a neighbouring hole"
                )
        rings.append(boxes)
    return rings


def _check_own_hole_clear(
    peg_set: PegHoleSet, rings: list[list[tuple[np.ndarray, float, float, float]]]
) -> None:
    """No box may intrude into its own hole (inner faces exactly tangent)."""
    R = peg_set.hole_radius_m
    for k, boxes in enumerate(rings):
        for b in boxes:
            dist = _box_rect_distance(peg_set.layout_m[k], b[0], b[1], b[2], b[3])
            if dist < R - 1e-9:
                raise ModelBuildError(
                    f"ring box of hole {k} intrudes into it: distance {dist:.9f} m < R = {R} m"
                )


def board_tiles(
    peg_set: PegHoleSet, rings: list[list[tuple[np.ndarray, float, float, float]]]
) -> list[tuple[np.ndarray, float]]:
    """Square boxes covering the board's top face outside the hole rings, as (centre_xy,
    half_side) [m] in the hole plate frame: a quadtree over the plate's square, a square kept
    when it stays at least R + t_k/2 from every hole k's axis (t_k its ring's radial
    thickness), split while larger than min_k t_k / (2√2) otherwise, and dropped below that
    size — what is dropped lies within R + t_k of a hole's axis, on its ring. Squares whose
    centre is beyond the plate's radius are left out.
    """
    R = peg_set.hole_radius_m
    xy = peg_set.layout_m
    t = np.array([2.0 * boxes[0][2] for boxes in rings])
    keep_out = R + 0.5 * t
    s_min = float(t.min()) / (2.0 * math.sqrt(2.0))
    rho = peg_set.hole_plate_radius_mm / 1000.0
    out: list[tuple[np.ndarray, float]] = []
    todo = [(np.zeros(2), rho)]
    while todo:
        c, h = todo.pop()
        if float(np.linalg.norm(c)) > rho + h * math.sqrt(2.0):
            continue  # wholly off the plate
        d = np.maximum(np.abs(xy - c) - h, 0.0)
        clear = bool(np.all(np.hypot(d[:, 0], d[:, 1]) >= keep_out))
        if clear:
            if float(np.linalg.norm(c)) <= rho:
                out.append((c, h))
            elif h > s_min:  # straddles the plate's rim: refine it
                todo.extend((c + h / 2 * np.array(q), h / 2) for q in _QUADS)
            continue
        if 2.0 * h > s_min:
            todo.extend((c + h / 2 * np.array(q), h / 2) for q in _QUADS)
    return sorted(out, key=lambda b: (round(float(b[0][0]), 9), round(float(b[0][1]), 9)))


_QUADS = ((-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0))


def _add_hole_plate(
    spec: mujoco.MjSpec, peg_set: PegHoleSet, config: SceneConfig, info: SceneInfo
) -> None:
    phys = config.physics_options
    body = spec.worldbody.add_body(name=HOLE_PLATE)
    body.pos = info.T_world_hb[:3, 3].tolist()
    body.quat = quat_from_matrix(info.T_world_hb[:3, :3]).tolist()
    depth = peg_set.hole_depth_m
    chamfer = peg_set.chamfer_mm / 1000.0
    rings = ring_boxes(peg_set, config.n_segments, config.ring_thickness_mm / 1000.0)
    _check_own_hole_clear(peg_set, rings)
    mu = peg_set.friction
    R = peg_set.hole_radius_m
    wall_top = -chamfer
    wall_h = depth - chamfer
    for k, boxes in enumerate(rings):
        for i, (centre, a, half_r, half_t) in enumerate(boxes):
            g = body.add_geom(
                name=f"hole{k}_seg{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[half_r, half_t, wall_h / 2],
                pos=[centre[0], centre[1], wall_top - wall_h / 2],
                quat=[math.cos(a / 2), 0.0, 0.0, math.sin(a / 2)],
                rgba=[0.62, 0.64, 0.68, 1.0],
            )
            g.contype, g.conaffinity = 0, _CONAFF_RING
            phys.contact_geom(g, mu)
            if chamfer > 0:
                _add_chamfer_box(body, peg_set, k, i, a, chamfer, half_t, R, mu, phys)
                # the plate top beside the chamfer: without it the top between R + chamfer and
                # the ring's outer edge would lie `chamfer` low and a flat peg tip landing there
                # would rest on the chamfer boxes' ridge (a degenerate contact)
                thickness = 2.0 * half_r
                if thickness > chamfer:
                    half_top = (thickness - chamfer) / 2.0
                    rc = R + chamfer + half_top
                    c_xy = peg_set.layout_m[k] + rc * np.array([math.cos(a), math.sin(a)])
                    g = body.add_geom(
                        name=f"hole{k}_top{i}",
                        type=mujoco.mjtGeom.mjGEOM_BOX,
                        size=[half_top, half_t, chamfer / 2],
                        pos=[c_xy[0], c_xy[1], -chamfer / 2],
                        quat=[math.cos(a / 2), 0.0, 0.0, math.sin(a / 2)],
                        rgba=[0.62, 0.64, 0.68, 1.0],
                    )
                    g.contype, g.conaffinity = 0, _CONAFF_RING
                    phys.contact_geom(g, mu)
    if peg_set.through_holes:
        # a board: solid between the holes, nothing under them
        for i, (c, h) in enumerate(board_tiles(peg_set, rings)):
            g = body.add_geom(
                name=f"hole_board{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[h, h, depth / 2],
                pos=[float(c[0]), float(c[1]), -depth / 2],
                rgba=[0.22, 0.45, 0.25, 1.0],
            )
            g.contype, g.conaffinity = 0, _CONAFF_RING
            phys.contact_geom(g, mu)
    else:
        # hole bottom
        base_t = 0.01
        g = body.add_geom(
            name="hole_bottom",
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            size=[peg_set.hole_plate_radius_mm / 1000.0, base_t / 2, 0.0],
            pos=[0.0, 0.0, -depth - base_t / 2],
            rgba=[0.5, 0.52, 0.56, 1.0],
        )
        g.contype, g.conaffinity = 0, _CONAFF_RING
        phys.contact_geom(g, mu)
    # a flat top surface only the peg plate disc collides with (invisible: group 3)
    g = body.add_geom(
        name="hole_top_surface",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[peg_set.hole_plate_radius_mm / 1000.0, 0.0005, 0.0],
        pos=[0.0, 0.0, -0.0005],
        rgba=[0.6, 0.6, 0.6, 0.0],
        group=3,
    )
    g.contype, g.conaffinity = 0, _CONAFF_TOP
    phys.contact_geom(g, mu)
    s = body.add_site(name=H_SITE, pos=info.T_hb_h[:3, 3].tolist())
    s.quat = quat_from_matrix(info.T_hb_h[:3, :3]).tolist()
    s.size = [0.002, 0, 0]
    s.group = 4


def _add_chamfer_box(
    body: mujoco.MjsBody,
    peg_set: PegHoleSet,
    k: int,
    i: int,
    a: float,
    chamfer: float,
    half_t: float,
    R: float,
    mu: float,
    phys: PhysicsOptions,
) -> None:
    """A 45° chamfer box: inner face on the cone from (R, -c) to (R + c, 0)."""
    thick = max(chamfer, 1e-3)
    half_len = chamfer * math.sqrt(2) / 2
    # face centre in (radial u, z)
    u0, z0 = R + chamfer / 2, -chamfer / 2
    # inward normal of the face points (-1, +1)/sqrt2; material centre lies opposite
    uc = u0 + (thick / 2) / math.sqrt(2)
    # 20 µm below the top face (more than a pressed contact penetrates): the box's ridge must
    # not touch a flat peg tip lying on the plate top (a degenerate edge-on-face contact in
    # MuJoCo's convex collision reported ~10 mm penetrations)
    zc = z0 - (thick / 2) / math.sqrt(2) - 2e-5
    xy = peg_set.layout_m[k] + uc * np.array([math.cos(a), math.sin(a)])
    # box axes: x radial-ish tilted 45° about the tangent (local y) axis
    qz = np.array([math.cos(a / 2), 0.0, 0.0, math.sin(a / 2)])
    qy = np.array([math.cos(math.pi / 8), 0.0, math.sin(math.pi / 8), 0.0])  # +45° about y
    q = _quat_mul(qz, qy)
    g = body.add_geom(
        name=f"hole{k}_chamfer{i}",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[thick / 2, half_t * (R + chamfer + thick) / R, half_len],
        pos=[xy[0], xy[1], zc],
        quat=q.tolist(),
        rgba=[0.62, 0.64, 0.68, 1.0],
    )
    g.contype, g.conaffinity = 0, _CONAFF_RING
    phys.contact_geom(g, mu)


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


# -- tool: sensor, gripper, peg plate ---------------------------------------------------------


def _add_tool(
    spec: mujoco.MjSpec,
    flange: mujoco.MjsBody,
    peg_set: PegHoleSet,
    config: SceneConfig,
    info: SceneInfo,
) -> None:
    phys = config.physics_options
    # sensor housing on the flange side (visual only)
    g = flange.add_geom(
        name="ft_housing",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[0.0375, config.sensor_offset_m / 2, 0.0],
        pos=[0.0, 0.0, config.sensor_offset_m / 2],
        rgba=[0.15, 0.15, 0.17, 1.0],
        mass=0.255,
    )
    g.contype = g.conaffinity = 0
    tool = flange.add_body(name=TOOL, pos=info.T_flange_tool[:3, 3].tolist())
    site = tool.add_site(name=FT_SITE)
    site.size = [0.003, 0, 0]
    site.group = 4
    g = tool.add_geom(
        name="gripper",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.02, 0.03, config.gripper_length_m / 2],
        pos=[0.0, 0.0, config.gripper_length_m / 2],
        rgba=[0.25, 0.3, 0.35, 1.0],
        mass=0.3,
    )
    g.contype = g.conaffinity = 0
    s = tool.add_site(name=PBAR_SITE, pos=info.T_tool_pbar[:3, 3].tolist())
    s.quat = quat_from_matrix(info.T_tool_pbar[:3, :3]).tolist()
    s.size = [0.002, 0, 0]
    s.group = 4

    plate = tool.add_body(name=PEG_PLATE, pos=info.T_tool_b[:3, 3].tolist())
    plate.quat = quat_from_matrix(info.T_tool_b[:3, :3]).tolist()
    t = peg_set.peg_plate_thickness_mm / 1000.0
    rho = peg_set.density_kg_m3
    mu = peg_set.friction
    g = plate.add_geom(
        name="peg_disc",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[peg_set.peg_plate_radius_mm / 1000.0, t / 2, 0.0],
        pos=[0.0, 0.0, t / 2],
        rgba=[0.20, 0.45, 0.80, 1.0],
        density=rho,
    )
    g.contype, g.conaffinity = _CONTYPE_DISC, 0
    phys.contact_geom(g, mu)
    r, l = peg_set.peg_radius_m, peg_set.peg_length_m
    for k, (x, y) in enumerate(peg_set.layout_m):
        hull = k in info.pair
        g = plate.add_geom(
            name=f"peg{k}",
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            size=[r, l / 2, 0.0],
            pos=[float(x), float(y), -l / 2],
            rgba=[0.95, 0.55, 0.10, 1.0] if hull else [0.95, 0.80, 0.20, 1.0],
            density=rho,
        )
        g.contype, g.conaffinity = _CONTYPE_PEG, 0
        phys.contact_geom(g, mu)
    s = plate.add_site(name=P_SITE, pos=info.T_b_p[:3, 3].tolist())
    s.quat = quat_from_matrix(info.T_b_p[:3, :3]).tolist()
    s.size = [0.002, 0, 0]
    s.group = 4
    for name, kind in (
        (FT_FORCE, mujoco.mjtSensor.mjSENS_FORCE),
        (FT_TORQUE, mujoco.mjtSensor.mjSENS_TORQUE),
    ):
        sens = spec.add_sensor(name=name, type=kind, objname=FT_SITE)
        sens.objtype = mujoco.mjtObj.mjOBJ_SITE


# -- drives -----------------------------------------------------------------------------------


def _add_wrist(spec: mujoco.MjSpec, peg_set: PegHoleSet, config: SceneConfig) -> mujoco.MjsBody:
    T0 = wrist_home_T_world_flange(peg_set, config)
    base = spec.worldbody.add_body(name="wrist_base", pos=T0[:3, 3].tolist())
    base.quat = quat_from_matrix(T0[:3, :3]).tolist()
    flange = base.add_body(name=WRIST_FLANGE)
    flange.mass = config.wrist_mass_kg
    flange.inertia = [2e-3, 2e-3, 2e-3]
    flange.explicitinertial = True
    axes = np.eye(3)
    for i, name in enumerate(WRIST_JOINTS):
        lin = i < 3
        j = flange.add_joint(
            name=name,
            type=mujoco.mjtJoint.mjJNT_SLIDE if lin else mujoco.mjtJoint.mjJNT_HINGE,
            axis=axes[i % 3].tolist(),
        )
        j.armature = config.wrist_armature_lin if lin else config.wrist_armature_rot
        kp = config.wrist_kp_lin if lin else config.wrist_kp_rot
        kv = config.wrist_kv_lin if lin else config.wrist_kv_rot
        act = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=kp, kv=kv)
    g = flange.add_geom(
        name="wrist_flange_geom",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[0.0315, 0.005, 0.0],
        pos=[0.0, 0.0, -0.005],
        rgba=[0.3, 0.3, 0.32, 1.0],
        mass=0.0,
    )
    g.contype = g.conaffinity = 0
    return flange


def build_spec(peg_set: PegHoleSet, config: SceneConfig | None = None) -> mujoco.MjSpec:
    """Build the scene's MjSpec (not compiled)."""
    config = (config or SceneConfig()).resolved(peg_set)
    info = scene_info(peg_set, config)
    spec = mujoco.MjSpec()
    spec.modelname = f"multipih_{peg_set.name}_{config.drive}"
    config.physics_options.apply(spec)
    spec.option.gravity = [0.0, 0.0, -9.81]
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.stat.center = info.T_world_hb[:3, 3].tolist()
    spec.stat.extent = 0.8
    floor = spec.worldbody.add_geom(
        name="table",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.6, 0.6, 0.005],
        pos=[0.35, 0.0, -0.005],
        rgba=[0.85, 0.85, 0.82, 1.0],
    )
    floor.contype = floor.conaffinity = 0
    light = spec.worldbody.add_light(name="key", pos=[0.4, -0.4, 1.2], dir=[0.0, 0.3, -1.0])
    light.castshadow = False
    _add_hole_plate(spec, peg_set, config, info)
    if config.drive == "ur5e":
        from multipih.model.ur5e import add_ur5e

        flange = add_ur5e(spec, spec.worldbody)
    else:
        flange = _add_wrist(spec, peg_set, config)
    if flange.name != info.flange_body:
        raise ModelBuildError(
            f"flange body: expected {info.flange_body!r}, the drive built {flange.name!r}"
        )
    _add_tool(spec, flange, peg_set, config, info)
    return spec


def build_model(
    peg_set: PegHoleSet, config: SceneConfig | None = None
) -> tuple[mujoco.MjModel, mujoco.MjSpec]:
    """Build and compile; returns the model and its spec."""
    spec = build_spec(peg_set, config)
    try:
        model = spec.compile()
    except Exception as exc:  # mujoco raises ValueError with the compiler's message
        raise ModelBuildError(f"MuJoCo could not compile the scene: {exc}") from exc
    return model, spec


def to_mjcf(peg_set: PegHoleSet, config: SceneConfig | None = None) -> str:
    """The scene as MJCF text (deterministic for a given spec and config)."""
    model, spec = build_model(peg_set, config)
    del model
    return spec.to_xml()
