"""Drives: how a flange target becomes servo targets (joint positions)."""

from __future__ import annotations

import math
from typing import Protocol

import mujoco
import numpy as np

from multipih.exceptions import KinematicsError
from multipih.geometry.transforms import inv_T, make_T, rotx, roty, rotz
from multipih.model.scene import SceneInfo


class Drive(Protocol):
    joint_names: tuple[str, ...]

    def fk(self, q: np.ndarray) -> np.ndarray:
        """T_world_flange for joint positions q."""
        ...

    def servo_targets(self, T_world_flange: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        """Joint targets that put the flange at the target, starting from q_ref.

        Raises:
            KinematicsError: if no such targets exist (IK failure or a joint limit).
        """
        ...

    def home_q(self) -> np.ndarray: ...


class WristDrive:
    """The stiff Cartesian servo: slides x, y, z then hinges x, y, z in the base frame."""

    def __init__(self, model: mujoco.MjModel, info: SceneInfo) -> None:
        self.joint_names = info.arm_joints
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "wrist_base")
        from multipih.geometry.transforms import matrix_from_quat

        self.T_world_base = make_T(
            matrix_from_quat(model.body_quat[bid]), model.body_pos[bid].copy()
        )
        self._T_base_world = inv_T(self.T_world_base)

    def fk(self, q: np.ndarray) -> np.ndarray:
        T = make_T(rotx(q[3]) @ roty(q[4]) @ rotz(q[5]), q[:3])
        return self.T_world_base @ T

    def servo_targets(self, T_world_flange: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        T = self._T_base_world @ T_world_flange
        R = T[:3, :3]
        # R = Rx(a) Ry(b) Rz(c)
        sb = max(-1.0, min(1.0, R[0, 2]))
        b = math.asin(sb)
        if abs(math.cos(b)) < 1e-6:
            raise KinematicsError("wrist drive: target at the Euler singularity (|β| = 90°)")
        a = math.atan2(-R[1, 2], R[2, 2])
        c = math.atan2(-R[0, 1], R[0, 0])
        q = np.array([T[0, 3], T[1, 3], T[2, 3], a, b, c])
        # unwrap towards the reference
        q[3:] = q_ref[3:] + (q[3:] - q_ref[3:] + math.pi) % (2 * math.pi) - math.pi
        return q

    def home_q(self) -> np.ndarray:
        return np.zeros(6)


class UR5eDrive:
    """The UR5e arm: inverse kinematics with Pinocchio on the scene's own MJCF."""

    def __init__(self, model: mujoco.MjModel, info: SceneInfo, mjcf_xml: str) -> None:
        from multipih.model.ur5e import UR5E_HOME_Q
        from multipih.sim.kinematics import ArmKinematics

        self.joint_names = info.arm_joints
        self.kin = ArmKinematics(
            mjcf_xml, flange_frame=info.flange_body, joint_names=info.arm_joints
        )
        self._home = np.asarray(UR5E_HOME_Q, dtype=float)

    def fk(self, q: np.ndarray) -> np.ndarray:
        return self.kin.fk(q)

    def servo_targets(self, T_world_flange: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        try:
            q, err = self.kin.ik_step_checked(T_world_flange, q_ref)
        except KinematicsError as exc:
            if "joint limits" in str(exc):
                raise KinematicsError(f"joint limit: {exc}") from None
            raise
        # one damped step per period: if it did not reach the target, the arm is near a
        # singularity or the target jumped — an IK failure, not a silent lag (err is the
        # flange position error at q, as from fk(q))
        if err > 1e-5:
            raise KinematicsError(f"IK step left {err * 1e3:.3f} mm of error (singularity or jump)")
        return q

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        return self.kin.jacobian(q)

    def solve(self, T_world_flange: np.ndarray, q_init: np.ndarray) -> np.ndarray:
        res = self.kin.ik(T_world_flange, q_init)
        if not res.success:
            raise KinematicsError(f"UR5e IK failed: {res.message}")
        return np.asarray(res.q, dtype=float)

    def home_q(self) -> np.ndarray:
        return self._home.copy()
