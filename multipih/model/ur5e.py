"""A UR5e arm built from Universal Robots' published DH parameters with ``mujoco.MjSpec``.

The kinematic chain follows UR's DH convention exactly: body ``i + 1`` sits at
``Tz(d_i) · Tx(a_i) · Rx(alpha_i)`` in body ``i``'s frame and every joint turns about its
body's local z axis, so the flange pose is the plain DH product
``prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`` in the arm's base frame. The flange body follows
UR's ``tool0`` convention (z out of the flange). Geoms are capsules/cylinders for the viewer
only (they never collide); inertials are explicit (UR's masses and centres of mass, diagonal
inertia of a primitive approximation).

Sources: Universal Robots, "DH parameters for calculations of kinematics and dynamics"
(UR5e table: d, a, alpha, link masses, centres of mass); UR5e technical specification (joint
ranges ±360°, joint speeds 180°/s); the elbow range ±180° is the one UR's own ROS description
(``Universal_Robots_ROS2_Description``, ``joint_limits.yaml``) uses to keep the forearm out of
the upper arm. Servo gains, armature and damping are ours, tuned for a stiff, well-damped
position-controlled arm at a 2 ms timestep with ``implicitfast`` (see ``tests/test_ur5e.py``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from multipih._validate import as_vector
from multipih.exceptions import ConfigError, ModelBuildError

__all__ = [
    "UR5E_FLANGE_BODY",
    "UR5E_FLANGE_SITE",
    "UR5E_HOME_Q",
    "UR5E_JOINTS",
    "UR5E_JOINT_NAMES",
    "UR5E_PREFIX",
    "UR5eParams",
    "add_ur5e",
    "dh_transform",
    "ur5e_joint_names",
]

#: Joint names without prefix, base to tool.
UR5E_JOINT_NAMES: tuple[str, ...] = (
    "shoulder_pan",
    "shoulder_lift",
    "elbow",
    "wrist_1",
    "wrist_2",
    "wrist_3",
)

#: Default name prefix of ``add_ur5e``.
UR5E_PREFIX = "ur5e_"

_PI = math.pi
_TWO_PI = 2.0 * math.pi

# Home: tool z straight down (q2 + q3 + q4 = -pi/2, q5 = -pi/2), shoulder_pan = pi so that the
# arm reaches along +x of the base; flange about 0.45 m out and 0.30 m above the base plane.
_HOME_Q2 = -1.55
_HOME_Q3 = 2.05
#: Home configuration [rad]: flange at (0.453, 0.133, 0.300) m in the base frame, tool z
#: pointing along world -z, elbow bent (q3 = 2.05 rad), wrist_2 = -pi/2.
UR5E_HOME_Q: tuple[float, ...] = (
    _PI,
    _HOME_Q2,
    _HOME_Q3,
    -0.5 * _PI - _HOME_Q2 - _HOME_Q3,
    -0.5 * _PI,
    0.0,
)


def ur5e_joint_names(prefix: str = "ur5e_") -> tuple[str, ...]:
    """Joint (and actuator) names of an arm added with ``add_ur5e(..., prefix=prefix)``."""
    return tuple(f"{prefix}{n}" for n in UR5E_JOINT_NAMES)


#: Joint (and actuator) names of an arm added with the default prefix, base to tool.
UR5E_JOINTS: tuple[str, ...] = ur5e_joint_names(UR5E_PREFIX)
#: Flange body (UR ``tool0``) and flange site names with the default prefix.
UR5E_FLANGE_BODY = f"{UR5E_PREFIX}flange"
UR5E_FLANGE_SITE = f"{UR5E_PREFIX}flange"


def dh_transform(d: float, a: float, alpha: float, theta: float = 0.0) -> np.ndarray:
    """UR/standard DH link transform ``Rz(theta) Tz(d) Tx(a) Rx(alpha)`` as a 4x4 array."""
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def _tuple(name: str, value: Any, size: int) -> tuple[float, ...]:
    return tuple(float(v) for v in as_vector(name, value, size, ConfigError))


def _check_all(name: str, values: tuple[float, ...], *, strict: bool) -> None:
    for i, v in enumerate(values):
        if (strict and v <= 0.0) or (not strict and v < 0.0):
            rel = "> 0" if strict else ">= 0"
            raise ConfigError(f"{name}[{i}] ({UR5E_JOINT_NAMES[i]}): expected {rel}, got {v!r}")


@dataclass(frozen=True)
class UR5eParams:
    """UR5e kinematics, dynamics and servo parameters (SI units; index 0 = shoulder_pan).

    Attributes:
        d_m, a_m, alpha_rad: UR's DH parameters.
        link_mass_kg: masses of links 1..6.
        link_com_m: centres of mass of links 1..6 in UR's DH frame ``i`` (the frame at the
            link's distal end, as UR publishes them).
        link_radius_m, link_length_m: solid-cylinder approximation of each link, used for the
            diagonal inertia (cylinder axes: links 1, 4, 5, 6 along body z, links 2, 3 along x).
        joint_lower_rad, joint_upper_rad: joint position limits.
        max_joint_speed_rad_s: joint speed limits (for trajectory generation).
        torque_limit_nm: actuator force range ±limit.
        kp_nm_per_rad, kv_nms_per_rad: position-servo gains.
        armature_kgm2: reflected rotor inertia per joint.
        damping_nms_per_rad: passive viscous joint damping.
        base_mass_kg: mass of the (fixed) base body, not published by UR; kinematically inert.
    """

    d_m: tuple[float, ...] = (0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996)
    a_m: tuple[float, ...] = (0.0, -0.425, -0.3922, 0.0, 0.0, 0.0)
    alpha_rad: tuple[float, ...] = (0.5 * _PI, 0.0, 0.0, 0.5 * _PI, -0.5 * _PI, 0.0)
    link_mass_kg: tuple[float, ...] = (3.761, 8.058, 2.846, 1.37, 1.3, 0.365)
    link_com_m: tuple[tuple[float, ...], ...] = (
        (0.0, -0.02561, 0.00193),
        (0.2125, 0.0, 0.11336),
        (0.15, 0.0, 0.0265),
        (0.0, -0.0018, 0.01634),
        (0.0, 0.0018, 0.01634),
        (0.0, 0.0, -0.001159),
    )
    link_radius_m: tuple[float, ...] = (0.06, 0.054, 0.04, 0.045, 0.045, 0.04)
    link_length_m: tuple[float, ...] = (0.16, 0.425, 0.3922, 0.12, 0.12, 0.05)
    joint_lower_rad: tuple[float, ...] = (-_TWO_PI, -_TWO_PI, -_PI, -_TWO_PI, -_TWO_PI, -_TWO_PI)
    joint_upper_rad: tuple[float, ...] = (_TWO_PI, _TWO_PI, _PI, _TWO_PI, _TWO_PI, _TWO_PI)
    max_joint_speed_rad_s: tuple[float, ...] = (_PI,) * 6
    torque_limit_nm: tuple[float, ...] = (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)
    kp_nm_per_rad: tuple[float, ...] = (1.0e5, 1.0e5, 6.0e4, 1.0e4, 1.0e4, 1.0e4)
    kv_nms_per_rad: tuple[float, ...] = (1.3e3, 1.3e3, 7.0e2, 70.0, 70.0, 70.0)
    armature_kgm2: tuple[float, ...] = (2.0, 2.0, 1.0, 0.1, 0.1, 0.1)
    damping_nms_per_rad: tuple[float, ...] = (5.0, 5.0, 3.0, 1.0, 1.0, 1.0)
    base_mass_kg: float = 4.0

    def __post_init__(self) -> None:
        six = (
            "d_m",
            "a_m",
            "alpha_rad",
            "link_mass_kg",
            "link_radius_m",
            "link_length_m",
            "joint_lower_rad",
            "joint_upper_rad",
            "max_joint_speed_rad_s",
            "torque_limit_nm",
            "kp_nm_per_rad",
            "kv_nms_per_rad",
            "armature_kgm2",
            "damping_nms_per_rad",
        )
        for name in six:
            object.__setattr__(self, name, _tuple(name, getattr(self, name), 6))
        try:
            com = np.asarray(self.link_com_m, dtype=float)
        except (TypeError, ValueError):
            raise ConfigError(
                f"link_com_m: expected 6 triples of numbers, got {self.link_com_m!r}"
            ) from None
        if com.shape != (6, 3):
            raise ConfigError(f"link_com_m: expected shape (6, 3), got shape {com.shape}")
        if not np.all(np.isfinite(com)):
            raise ConfigError(f"link_com_m: expected finite values, got {com.tolist()}")
        object.__setattr__(self, "link_com_m", tuple(tuple(float(x) for x in r) for r in com))
        for name in (
            "link_mass_kg",
            "link_radius_m",
            "link_length_m",
            "max_joint_speed_rad_s",
            "torque_limit_nm",
            "kp_nm_per_rad",
            "kv_nms_per_rad",
        ):
            _check_all(name, getattr(self, name), strict=True)
        _check_all("armature_kgm2", self.armature_kgm2, strict=False)
        _check_all("damping_nms_per_rad", self.damping_nms_per_rad, strict=False)
        for i, (lo, hi) in enumerate(zip(self.joint_lower_rad, self.joint_upper_rad, strict=True)):
            if not lo < hi:
                raise ConfigError(
                    f"joint_lower_rad[{i}] / joint_upper_rad[{i}] ({UR5E_JOINT_NAMES[i]}): "
                    f"expected lower < upper, got {lo!r} >= {hi!r}"
                )
        bm = float(self.base_mass_kg)
        if not (math.isfinite(bm) and bm > 0.0):
            raise ConfigError(
                f"base_mass_kg: expected a finite value > 0, got {self.base_mass_kg!r}"
            )
        object.__setattr__(self, "base_mass_kg", bm)

    def link_transform(self, i: int, theta: float = 0.0) -> np.ndarray:
        """DH transform of link ``i`` (0-based) at joint angle ``theta`` [rad], 4x4."""
        return dh_transform(self.d_m[i], self.a_m[i], self.alpha_rad[i], theta)

    def fk_flange(self, q: Sequence[float]) -> np.ndarray:
        """``T_base_flange`` from the DH product (numpy reference, not for control loops)."""
        T = np.eye(4)
        for i in range(6):
            T = T @ self.link_transform(i, float(q[i]))
        return T


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R, dtype=float).reshape(9))
    return quat


def _cylinder_inertia(mass: float, radius: float, length: float, axis: int) -> np.ndarray:
    """Diagonal inertia [kg·m²] of a solid cylinder about its centre, its axis along ``axis``."""
    i_axis = 0.5 * mass * radius**2
    i_perp = mass * (3.0 * radius**2 + length**2) / 12.0
    inertia = np.full(3, i_perp)
    inertia[axis] = i_axis
    return inertia


_DEFAULT_PARAMS = UR5eParams()
_CYL_AXIS = (2, 0, 0, 2, 2, 2)
_RGBA_LINK = (0.62, 0.66, 0.70, 1.0)
_RGBA_JOINT = (0.15, 0.35, 0.60, 1.0)
_VISUAL_GROUP = 2


def _visual_geoms(params: UR5eParams, i: int) -> list[tuple[str, tuple[float, ...], float, bool]]:
    """Viewer geoms of link ``i`` in its body frame: (kind, fromto, radius, is_joint_housing)."""
    d, a = params.d_m, params.a_m
    if i == 0:  # shoulder: column up to the shoulder axis, housing along joint 2 (body -y)
        return [
            ("cyl", (0, 0, 0.0, 0, 0, d[0]), 0.06, False),
            ("cyl", (0, 0.03, d[0], 0, -0.18, d[0]), 0.06, True),
        ]
    if i == 1:  # upper arm, offset along the joint axis by ~0.12 m
        return [
            ("cap", (0, 0, 0.12, a[1], 0, 0.12), 0.05, False),
            ("cyl", (a[1], 0, -0.01, a[1], 0, 0.17), 0.05, True),
        ]
    if i == 2:  # forearm
        return [("cap", (0, 0, 0.02, a[2], 0, 0.02), 0.04, False)]
    if i == 3:  # wrist 1 housing along its axis up to the wrist-2 axis
        return [("cyl", (0, 0, 0.0, 0, 0, d[3] + 0.045), 0.045, True)]
    if i == 4:  # wrist 2 housing
        return [("cyl", (0, 0, 0.045, 0, 0, d[4] + 0.045), 0.045, True)]
    return [("cyl", (0, 0, 0.045, 0, 0, d[5]), 0.04, True)]  # wrist 3 and flange disc


def _add_visual(
    body: mujoco.MjsBody,
    name: str,
    kind: str,
    fromto: Sequence[float],
    radius: float,
    rgba: Sequence[float],
) -> None:
    geom = body.add_geom()
    geom.name = name
    geom.type = mujoco.mjtGeom.mjGEOM_CAPSULE if kind == "cap" else mujoco.mjtGeom.mjGEOM_CYLINDER
    geom.fromto = np.asarray(fromto, dtype=float)
    geom.size = np.array([radius, 0.0, 0.0])
    geom.contype = 0
    geom.conaffinity = 0
    geom.group = _VISUAL_GROUP
    geom.rgba = np.asarray(rgba, dtype=float)


def add_ur5e(
    spec: mujoco.MjSpec,
    parent: mujoco.MjsBody,
    *,
    params: UR5eParams = _DEFAULT_PARAMS,
    base_pos: Sequence[float] = (0.0, 0.0, 0.0),
    prefix: str = UR5E_PREFIX,
) -> mujoco.MjsBody:
    """Add a UR5e under ``parent``: bodies, hinge joints, position servos, visual geoms.

    Args:
        spec: the spec to add to (its ``compiler.degree`` setting is honoured).
        parent: body the arm base is attached to (identity orientation, at ``base_pos``).
        params: arm parameters.
        base_pos: position of the base frame in ``parent`` [m].
        prefix: prefix of every name (bodies ``{prefix}base``, ``{prefix}shoulder_link`` ...,
            joints and actuators ``{prefix}<joint>``, site ``{prefix}flange``).

    Returns:
        The flange body ``{prefix}flange`` (UR ``tool0``: z out of the flange). Attach payloads
        under it; they are not gravity-compensated.

    Raises:
        ModelBuildError: a name is already taken in ``spec`` or ``base_pos`` is invalid.
    """
    if not isinstance(params, UR5eParams):
        raise ModelBuildError(f"params: expected UR5eParams, got {type(params).__name__}")
    try:
        pos = as_vector("base_pos", base_pos, 3, ConfigError)
    except ConfigError as exc:
        raise ModelBuildError(str(exc)) from None
    names = [f"{prefix}base", f"{prefix}flange"]
    names += [f"{prefix}{n}_link" for n in UR5E_JOINT_NAMES]
    for name in names:
        if spec.body(name) is not None:
            raise ModelBuildError(f"add_ur5e: a body named {name!r} already exists in the spec")
    angle_scale = 180.0 / math.pi if spec.compiler.degree else 1.0

    base = parent.add_body()
    base.name = f"{prefix}base"
    base.pos = pos
    base.quat = np.array([1.0, 0.0, 0.0, 0.0])
    base.explicitinertial = True
    base.mass = params.base_mass_kg
    base.ipos = np.array([0.0, 0.0, 0.045])
    base.inertia = _cylinder_inertia(params.base_mass_kg, 0.075, 0.09, 2)
    _add_visual(base, f"{prefix}base_visual", "cyl", (0, 0, 0, 0, 0, 0.09), 0.075, _RGBA_JOINT)

    body = base
    placement = np.eye(4)  # pose of the next body in the current body's frame
    for i, jname in enumerate(UR5E_JOINT_NAMES):
        link = body.add_body()
        link.name = f"{prefix}{jname}_link"
        link.pos = placement[:3, 3].copy()
        link.quat = _quat_from_matrix(placement[:3, :3])
        link.gravcomp = 1.0

        joint = link.add_joint()
        joint.name = f"{prefix}{jname}"
        joint.type = mujoco.mjtJoint.mjJNT_HINGE
        joint.axis = np.array([0.0, 0.0, 1.0])
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        joint.range = np.array([params.joint_lower_rad[i], params.joint_upper_rad[i]]) * angle_scale
        joint.armature = params.armature_kgm2[i]
        joint.damping = np.array([params.damping_nms_per_rad[i], 0.0, 0.0])

        to_next = params.link_transform(i)  # Tz(d_i) Tx(a_i) Rx(alpha_i)
        com_body = to_next[:3, :3] @ np.asarray(params.link_com_m[i]) + to_next[:3, 3]
        link.explicitinertial = True
        link.mass = params.link_mass_kg[i]
        link.ipos = com_body
        link.iquat = np.array([1.0, 0.0, 0.0, 0.0])
        link.inertia = _cylinder_inertia(
            params.link_mass_kg[i], params.link_radius_m[i], params.link_length_m[i], _CYL_AXIS[i]
        )
        for k, (kind, fromto, radius, housing) in enumerate(_visual_geoms(params, i)):
            rgba = _RGBA_JOINT if housing else _RGBA_LINK
            _add_visual(link, f"{prefix}{jname}_visual{k}", kind, fromto, radius, rgba)

        act = spec.add_actuator()
        act.name = f"{prefix}{jname}"
        act.target = joint.name
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        act.set_to_position(kp=params.kp_nm_per_rad[i], kv=params.kv_nms_per_rad[i])
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = np.array([params.joint_lower_rad[i], params.joint_upper_rad[i]])
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = np.array([-params.torque_limit_nm[i], params.torque_limit_nm[i]])

        body = link
        placement = to_next

    flange = body.add_body()
    flange.name = f"{prefix}flange"
    flange.pos = placement[:3, 3].copy()
    flange.quat = _quat_from_matrix(placement[:3, :3])
    site = flange.add_site()
    site.name = f"{prefix}flange"
    site.size = np.array([0.005, 0.005, 0.005])
    site.group = _VISUAL_GROUP
    return flange
