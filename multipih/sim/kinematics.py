"""Arm kinematics with Pinocchio on the same MJCF that MuJoCo simulates.

``ArmKinematics`` parses the arm's subtree of an MJCF scene with ``pin.buildModelFromMJCF``
and gives forward kinematics, Jacobians and damped-least-squares IK in MuJoCo's world frame.

Two things Pinocchio's MJCF parser (pin 4.1) does that this module works around, both checked
against MuJoCo at construction and in ``tests/test_ur5e.py``:

- it parses only the *first* body under ``<worldbody>``; a scene with a hole plate before the
  arm would give a model without the arm. The scene is therefore pruned (with ``MjSpec``) to
  the one top-level body that holds the arm's joints before it is handed to Pinocchio.
- it drops the ``pos`` and ``quat`` of that top-level body. The missing transform
  ``T_world_root`` is taken from MuJoCo and applied to every pose, Jacobian and IK target.

Jacobians are ``(6, 6)`` in Pinocchio's LOCAL_WORLD_ALIGNED convention: rows 0-2 the linear
velocity of the frame origin, rows 3-5 the angular velocity, both in world axes (the same as
MuJoCo's ``mj_jacSite``/``mj_jacBody`` ``jacp`` over ``jacr``); columns in ``joint_names`` order.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dposv as _dposv

from multipih._validate import check_positive
from multipih.exceptions import ConfigError, KinematicsError
from multipih.model.ur5e import UR5E_FLANGE_SITE, UR5E_JOINTS

__all__ = ["ArmKinematics", "IKResult"]

_TWO_PI = 2.0 * math.pi
_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_LOCAL = pin.ReferenceFrame.LOCAL


@dataclass(frozen=True, eq=False)
class IKResult:
    """Outcome of ``ArmKinematics.ik``.

    Attributes:
        q: joint angles [rad], shape (6,), read-only. On failure this is a copy of ``q_init``,
            so a caller that ignores ``success`` never commands an unchecked configuration.
        success: the pose error fell below ``tol`` and the wrapped solution is within limits.
        iterations: DLS iterations run.
        pos_error_m: position error of the best iterate [m].
        rot_error_rad: rotation error angle of the best iterate [rad].
        message: what happened, with the evidence on failure.
    """

    q: np.ndarray
    success: bool
    iterations: int
    pos_error_m: float
    rot_error_rad: float
    message: str


def _wrap_towards(q: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
    """The 2π-equivalent of ``q`` nearest to ``q_ref``, joint by joint."""
    return q_ref + np.mod(q - q_ref + math.pi, _TWO_PI) - math.pi


class ArmKinematics:
    """Forward kinematics, Jacobians and IK of a serial arm in an MJCF scene (Pinocchio).

    Args:
        mjcf: an MJCF string (starting with ``<``) or a path to an MJCF file.
        joint_names: the arm's hinge joints, base to tool; ``q`` vectors follow this order.
        flange_frame: default frame of ``fk``/``jacobian``/``ik`` (a site or body name).
        step_damping: DLS damping λ² of ``ik_step`` [m², mixed units with rad²].
        step_iterations: DLS iterations per ``ik_step`` call (1 or 2 is plenty at 2 ms).

    Raises:
        KinematicsError: a joint or the flange frame is missing (the message lists what
            exists), a joint is not a hinge, or Pinocchio and MuJoCo disagree on the model.
        ConfigError: ``step_damping`` or ``step_iterations`` is invalid.

    Frames are looked up by name among the sites, then the bodies, of the arm's top-level
    subtree (payloads rigidly attached under the flange included).
    """

    def __init__(
        self,
        mjcf: str | os.PathLike[str],
        *,
        joint_names: Sequence[str] = UR5E_JOINTS,
        flange_frame: str = UR5E_FLANGE_SITE,
        step_damping: float = 1e-6,
        step_iterations: int = 1,
    ) -> None:
        self._step_damping = check_positive("step_damping", step_damping)
        if not isinstance(step_iterations, int) or not 1 <= step_iterations <= 10:
            raise ConfigError(
                f"step_iterations: expected an integer in [1, 10], got {step_iterations!r}"
            )
        self._step_iterations = step_iterations
        spec = _load_spec(mjcf)
        self._joint_names = tuple(str(n) for n in joint_names)
        if len(self._joint_names) == 0 or len(set(self._joint_names)) != len(self._joint_names):
            raise KinematicsError(
                f"joint_names: expected distinct joint names, got {list(self._joint_names)}"
            )
        try:
            mj_model = spec.compile()
        except ValueError as exc:
            raise KinematicsError(f"MuJoCo could not compile the MJCF: {exc}") from None
        root_name, T_world_root = self._check_mujoco(mj_model)
        self._model = self._build_pinocchio(spec, root_name)
        self._data = self._model.createData()
        self._q_pin = pin.neutral(self._model)
        self._eye6 = np.eye(6)
        self._n = len(self._joint_names)
        self._q_idx = np.array(
            [self._model.joints[self._model.getJointId(n)].idx_q for n in self._joint_names]
        )
        self._v_idx = np.array(
            [self._model.joints[self._model.getJointId(n)].idx_v for n in self._joint_names]
        )
        self._identity_order = bool(np.array_equal(self._q_idx, np.arange(self._n))) and bool(
            np.array_equal(self._v_idx, np.arange(self._n))
        )
        lower = self._model.lowerPositionLimit[self._q_idx].copy()
        upper = self._model.upperPositionLimit[self._q_idx].copy()
        self._q_lower, self._q_upper = lower, upper
        self._q_lower.flags.writeable = False
        self._q_upper.flags.writeable = False

        # Pinocchio drops the root body's pose: world = T_world_root · pin-world.
        pin.framesForwardKinematics(self._model, self._data, pin.neutral(self._model))
        T_pin_root = self._data.oMf[self._model.getFrameId(root_name, pin.FrameType.BODY)]
        self._C = pin.SE3(T_world_root) * T_pin_root.inverse()
        self._C_inv = self._C.inverse()
        self._R_C = self._C.rotation.copy()
        self._C_is_identity = bool(
            np.allclose(self._C.homogeneous, np.eye(4), rtol=0.0, atol=1e-15)
        )
        self._T_world_root = T_world_root
        self._T_world_root.flags.writeable = False

        self._q_mid = 0.5 * (lower + upper)
        self._q_half = 0.5 * (upper - lower)
        self._q_mid_f = tuple(self._q_mid.tolist())
        self._q_half_f = tuple(self._q_half.tolist())
        self._fast = self._identity_order and self._model.nq == self._n
        self._A_buf = np.empty((6, 6))
        self._lam_eye = self._step_damping * np.eye(6)
        # the joint angles (bytes) at which ``_data`` holds computeJointJacobians' results,
        # left there by ``ik_step_checked`` for the next control step; None when any other
        # method has used ``_data`` since
        self._jac_key: bytes | None = None

        self._frame_ids: dict[str, int] = {}
        self._bad_frames: dict[str, str] = {}
        self._setup_frames(mj_model, root_name)
        self._frame_names = tuple(self._frame_ids)
        self._flange_frame = flange_frame
        self._flange_id = self._frame_id(flange_frame)

    # ------------------------------------------------------------------ construction

    @classmethod
    def from_spec(cls, spec: mujoco.MjSpec, **kwargs: Any) -> ArmKinematics:
        """Build from an ``MjSpec`` (its MJCF text); keyword arguments as for ``__init__``."""
        try:
            xml = spec.to_xml()
        except ValueError as exc:
            raise KinematicsError(f"could not write the spec to MJCF: {exc}") from None
        return cls(xml, **kwargs)

    def _check_mujoco(self, m: mujoco.MjModel) -> tuple[str, np.ndarray]:
        """Check the joints in MuJoCo; return the arm's top-level body and its world pose."""
        all_joints = [m.joint(j).name for j in range(m.njnt)]
        roots = set()
        for name in self._joint_names:
            if name not in all_joints:
                raise KinematicsError(
                    f"joint {name!r} does not exist in the MJCF. Available joint names: "
                    f"{all_joints}"
                )
            j = m.joint(name).id
            if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                raise KinematicsError(f"joint {name!r}: expected a hinge joint")
            roots.add(int(m.body_rootid[m.jnt_bodyid[j]]))
        if len(roots) != 1:
            names = sorted(m.body(r).name for r in roots)
            raise KinematicsError(
                f"the arm's joints must sit under one top-level body, found {names}"
            )
        root = roots.pop()
        root_name = m.body(root).name
        if not root_name:
            raise KinematicsError("the arm's top-level body must have a name")
        d = mujoco.MjData(m)
        mujoco.mj_kinematics(m, d)
        T = np.eye(4)
        T[:3, :3] = d.xmat[root].reshape(3, 3)
        T[:3, 3] = d.xpos[root]
        return root_name, T

    def _build_pinocchio(self, spec: mujoco.MjSpec, root_name: str) -> pin.Model:
        """Prune the spec to the arm's top-level subtree and parse it with Pinocchio."""
        pruned = spec.copy()
        for body in list(pruned.worldbody.bodies):
            if body.name != root_name:
                pruned.delete(body)
        for group in (
            pruned.actuators,
            pruned.sensors,
            pruned.equalities,
            pruned.tendons,
            pruned.excludes,
            pruned.pairs,
            pruned.keys,
        ):
            for element in list(group):
                pruned.delete(element)
        try:
            xml = pruned.to_xml()
        except ValueError as exc:
            raise KinematicsError(f"could not write the pruned arm subtree: {exc}") from None
        with tempfile.TemporaryDirectory(prefix="multipih_kin_") as tmp:
            path = Path(tmp) / "arm.xml"
            path.write_text(xml)
            try:
                full = pin.buildModelFromMJCF(str(path))
            except (RuntimeError, ValueError) as exc:
                raise KinematicsError(f"Pinocchio could not parse the arm subtree: {exc}") from None
        pin_joints = [str(n) for n in full.names[1:]]
        for name in self._joint_names:
            if name not in pin_joints:
                raise KinematicsError(
                    f"joint {name!r} is missing from Pinocchio's model. Joints it found: "
                    f"{pin_joints}"
                )
            jm = full.joints[full.getJointId(name)]
            if jm.nq != 1 or jm.nv != 1:
                raise KinematicsError(
                    f"joint {name!r}: Pinocchio made a {jm.shortname()} with nq={jm.nq}; "
                    "expected a 1-DoF revolute joint"
                )
        lock = [full.getJointId(n) for n in pin_joints if n not in self._joint_names]
        if lock:
            return pin.buildReducedModel(full, lock, pin.neutral(full))
        return full

    def _setup_frames(self, m: mujoco.MjModel, root_name: str) -> None:
        """Register site and body frames, repair site placements, verify all against MuJoCo.

        Pinocchio 4.1 places a site on a body welded two or more levels below a joint as if
        the intermediate fixed bodies were not there; site frames are therefore rebuilt from
        their body's frame and MuJoCo's ``site_pos``/``site_quat``. Bodies and sites welded
        to the world outside the arm's subtree are added as static frames. A frame that still
        disagrees with MuJoCo is left out (``_frame_id`` then names the reason).
        """
        model = self._model
        root = m.body(root_name).id
        C_inv = self._C_inv
        d = mujoco.MjData(m)
        mujoco.mj_kinematics(m, d)
        site_ids: dict[str, int] = {}
        body_ids: dict[str, int] = {}
        for b in range(1, m.nbody):
            name = m.body(b).name
            if not name:
                continue
            if m.body_rootid[b] == root and model.existFrame(name, pin.FrameType.BODY):
                body_ids[name] = model.getFrameId(name, pin.FrameType.BODY)
            elif m.body_weldid[b] == 0:  # static in the world, outside the arm's subtree
                T = np.eye(4)
                T[:3, :3] = d.xmat[b].reshape(3, 3)
                T[:3, 3] = d.xpos[b]
                body_ids[name] = model.addFrame(
                    pin.Frame(name, 0, 0, C_inv * pin.SE3(T), pin.FrameType.BODY)
                )
        for sid in range(m.nsite):
            name = m.site(sid).name
            if not name:
                continue
            b = int(m.site_bodyid[sid])
            T_body_site = np.eye(4)
            R = np.empty(9)
            mujoco.mju_quat2Mat(R, m.site_quat[sid])
            T_body_site[:3, :3] = R.reshape(3, 3)
            T_body_site[:3, 3] = m.site_pos[sid]
            bname = m.body(b).name
            if b != 0 and m.body_rootid[b] == root and bname in body_ids:
                parent = model.frames[body_ids[bname]]
                placement = parent.placement * pin.SE3(T_body_site)
                frame = pin.Frame(
                    name, parent.parentJoint, body_ids[bname], placement, pin.FrameType.OP_FRAME
                )
            elif m.body_weldid[b] == 0:
                T = np.eye(4)
                T[:3, :3] = d.site_xmat[sid].reshape(3, 3)
                T[:3, 3] = d.site_xpos[sid]
                frame = pin.Frame(name, 0, 0, C_inv * pin.SE3(T), pin.FrameType.OP_FRAME)
            else:
                continue
            if model.existFrame(name, pin.FrameType.OP_FRAME):
                fid = model.getFrameId(name, pin.FrameType.OP_FRAME)
                model.frames[fid] = frame
            else:
                fid = model.addFrame(frame)
            site_ids[name] = fid
        self._data = model.createData()

        # Verify every frame against MuJoCo at a non-trivial arm configuration.
        q = np.clip(0.1 * np.arange(1, self._n + 1, dtype=float), self._q_lower, self._q_upper)
        for name, qi in zip(self._joint_names, q, strict=True):
            d.qpos[m.jnt_qposadr[m.joint(name).id]] = qi
        mujoco.mj_kinematics(m, d)
        qp = self._to_pin_q(q)
        pin.framesForwardKinematics(model, self._data, qp)
        candidates = [(n, i, True) for n, i in site_ids.items()]
        candidates += [(n, i, False) for n, i in body_ids.items() if n not in site_ids]
        for name, fid, is_site in candidates:
            T_mj = np.eye(4)
            if is_site:
                k = m.site(name).id
                T_mj[:3, :3], T_mj[:3, 3] = d.site_xmat[k].reshape(3, 3), d.site_xpos[k]
            else:
                k = m.body(name).id
                T_mj[:3, :3], T_mj[:3, 3] = d.xmat[k].reshape(3, 3), d.xpos[k]
            T_pin = (self._C * self._data.oMf[fid]).homogeneous
            err = float(np.abs(T_pin - T_mj).max())
            if err > 1e-9:
                self._bad_frames[name] = (
                    f"Pinocchio and MuJoCo disagree on it by {err:.3g} (below a non-arm joint, "
                    "or an MJCF feature the Pinocchio parser does not read)"
                )
            else:
                self._frame_ids[name] = fid

    # ------------------------------------------------------------------ properties

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Arm joint names; the order of every ``q``."""
        return self._joint_names

    @property
    def frame_names(self) -> tuple[str, ...]:
        """Names accepted as ``frame`` (sites first, then bodies)."""
        return self._frame_names

    @property
    def flange_frame(self) -> str:
        """Default frame name."""
        return self._flange_frame

    @property
    def q_lower(self) -> np.ndarray:
        """Lower joint limits [rad] (read-only)."""
        return self._q_lower

    @property
    def q_upper(self) -> np.ndarray:
        """Upper joint limits [rad] (read-only)."""
        return self._q_upper

    @property
    def T_world_root(self) -> np.ndarray:
        """Pose of the arm's top-level body in the world, the transform Pinocchio drops."""
        return self._T_world_root

    @property
    def model(self) -> pin.Model:
        """The (reduced) Pinocchio model; its world is the arm's top-level body frame."""
        return self._model

    # ------------------------------------------------------------------ helpers

    def _frame_id(self, frame: str | None) -> int:
        if frame is None:
            return self._flange_id
        fid = self._frame_ids.get(frame)
        if fid is None:
            if frame in self._bad_frames:
                raise KinematicsError(f"frame {frame!r} is unusable: {self._bad_frames[frame]}")
            raise KinematicsError(
                f"frame {frame!r} is neither a site nor a body of the arm or of the static "
                f"world. Available frame names: {list(self._frame_names)}"
            )
        return fid

    def _check_q(self, q: Any, name: str = "q") -> np.ndarray:
        try:
            arr = np.asarray(q, dtype=float)
        except (TypeError, ValueError):
            raise KinematicsError(f"{name}: expected {self._n} joint angles, got {q!r}") from None
        if arr.shape != (self._n,):
            raise KinematicsError(f"{name}: expected shape ({self._n},), got shape {arr.shape}")
        if not np.isfinite(arr).all():
            raise KinematicsError(f"{name}: expected finite values, got {arr.tolist()}")
        return arr

    def _check_pose(self, T: Any, name: str, *, strict: bool) -> np.ndarray:
        try:
            arr = np.asarray(T, dtype=float)
        except (TypeError, ValueError):
            raise KinematicsError(f"{name}: expected a 4x4 homogeneous transform") from None
        if arr.shape != (4, 4):
            raise KinematicsError(f"{name}: expected shape (4, 4), got shape {arr.shape}")
        if not np.isfinite(arr).all():
            raise KinematicsError(f"{name}: expected finite values, got {arr.tolist()}")
        if strict:
            R = arr[:3, :3]
            orth = float(np.abs(R.T @ R - np.eye(3)).max())
            if orth > 1e-6 or np.linalg.det(R) < 0.0:
                raise KinematicsError(
                    f"{name}: the rotation block is not a proper rotation (|RᵀR − I| = {orth:.3g})"
                )
            if np.abs(arr[3] - (0.0, 0.0, 0.0, 1.0)).max() > 1e-12:
                raise KinematicsError(f"{name}: expected a last row (0, 0, 0, 1), got {arr[3]}")
        return arr

    def _to_pin_q(self, q: np.ndarray) -> np.ndarray:
        if self._identity_order and self._model.nq == self._n:
            return q
        qp = self._q_pin.copy()
        qp[self._q_idx] = q
        return qp

    def _pose_pin(self, qp: np.ndarray, fid: int) -> pin.SE3:
        pin.forwardKinematics(self._model, self._data, qp)
        return pin.updateFramePlacement(self._model, self._data, fid)

    def _target_pin(self, T_world_target: np.ndarray) -> pin.SE3:
        target = pin.SE3(T_world_target)
        return target if self._C_is_identity else self._C_inv * target

    # ------------------------------------------------------------------ API

    def fk(self, q: Any, frame: str | None = None) -> np.ndarray:
        """World pose of a frame, ``T_world_frame`` (4x4).

        Args:
            q: joint angles [rad], shape (6,), in ``joint_names`` order.
            frame: site or body name; the flange when None.
        """
        qv = self._check_q(q)
        self._jac_key = None
        oMf = self._pose_pin(self._to_pin_q(qv), self._frame_id(frame))
        if self._C_is_identity:
            return oMf.homogeneous
        return (self._C * oMf).homogeneous

    def jacobian(self, q: Any, frame: str | None = None) -> np.ndarray:
        """Frame Jacobian (6, 6), LOCAL_WORLD_ALIGNED: rows (v_x, v_y, v_z, ω_x, ω_y, ω_z).

        Linear rows are the velocity of the frame origin [m/s per rad/s], angular rows the
        angular velocity [rad/s per rad/s], both in world axes; columns in ``joint_names`` order.
        """
        qv = self._check_q(q)
        self._jac_key = None
        J = pin.computeFrameJacobian(
            self._model, self._data, self._to_pin_q(qv), self._frame_id(frame), _LWA
        )
        if not (self._identity_order and self._model.nv == self._n):
            J = J[:, self._v_idx]
        if not self._C_is_identity:
            J = np.vstack((self._R_C @ J[:3], self._R_C @ J[3:]))
        return J

    def ik(
        self,
        T_world_target: Any,
        q_init: Any,
        *,
        frame: str | None = None,
        tol: float = 1e-10,
        max_iters: int = 200,
        damping: float = 1e-8,
        max_step_rad: float = 0.5,
    ) -> IKResult:
        """Damped-least-squares IK on the SE(3) log error, wrapped towards ``q_init``.

        Args:
            T_world_target: target pose of ``frame`` in the world (4x4).
            q_init: start configuration [rad], shape (6,); the solution is the 2π-equivalent
                nearest to it, joint by joint.
            frame: site or body name; the flange when None.
            tol: convergence threshold on the norm of the 6-D log error [m, rad].
            max_iters: iteration budget.
            damping: DLS damping λ² (a Levenberg-Marquardt term ∝ the squared error is added).
            max_step_rad: largest joint change per iteration [rad].

        Returns:
            An ``IKResult``; ``success`` False with the reason (no convergence, or a joint
            limit the solution would violate) instead of an out-of-range ``q``.
        """
        q0 = self._check_q(q_init, "q_init")
        T = self._check_pose(T_world_target, "T_world_target", strict=True)
        check_positive("tol", tol, KinematicsError)
        check_positive("damping", damping, KinematicsError)
        check_positive("max_step_rad", max_step_rad, KinematicsError)
        if not isinstance(max_iters, int) or max_iters < 1:
            raise KinematicsError(f"max_iters: expected an integer >= 1, got {max_iters!r}")
        fid = self._frame_id(frame)
        oMdes = self._target_pin(T)
        model, data = self._model, self._data
        self._jac_key = None
        q = q0.copy()
        best_q, best_err = q.copy(), math.inf
        stall = 0
        it = 0
        err_norm = math.inf
        for it in range(1, max_iters + 1):  # noqa: B007 (iteration count is reported)
            qp = self._to_pin_q(q)
            pin.computeJointJacobians(model, data, qp)
            oMf = pin.updateFramePlacement(model, data, fid)
            iMd = oMf.actInv(oMdes)
            err = pin.log6(iMd).vector
            err_norm = float(np.linalg.norm(err))
            if err_norm < best_err * (1.0 - 1e-3):
                stall = 0
            else:
                stall += 1
            if err_norm < best_err:
                best_q, best_err = q.copy(), err_norm
            if err_norm < tol or stall >= 20:
                break
            J = pin.getFrameJacobian(model, data, fid, _LOCAL)
            if not (self._identity_order and model.nv == self._n):
                J = J[:, self._v_idx]
            Je = pin.Jlog6(iMd.inverse()) @ J
            lam = damping + 1e-3 * err_norm**2
            dq = Je.T @ np.linalg.solve(Je @ Je.T + lam * self._eye6, err)
            step = float(np.abs(dq).max())
            if step > max_step_rad:
                dq *= max_step_rad / step
            q = q + dq
        pos_err, rot_err = self._errors(best_q, fid, T)
        fail_q = q0.copy()
        fail_q.flags.writeable = False
        if best_err >= tol:
            return IKResult(
                fail_q,
                False,
                it,
                pos_err,
                rot_err,
                f"no convergence after {it} iterations: best position error {pos_err:.3g} m, "
                f"rotation error {rot_err:.3g} rad (target out of reach or singular?)",
            )
        q_sol = _wrap_towards(best_q, q0)
        bad = np.flatnonzero((q_sol < self._q_lower) | (q_sol > self._q_upper))
        if bad.size:
            parts = []
            for i in bad:
                alt = [
                    v
                    for v in (q_sol[i] - _TWO_PI, q_sol[i] + _TWO_PI)
                    if self._q_lower[i] <= v <= self._q_upper[i]
                ]
                hint = f"; in-range equivalent {alt[0]:.4f} rad" if alt else ""
                parts.append(
                    f"{self._joint_names[i]} = {q_sol[i]:.4f} rad outside "
                    f"[{self._q_lower[i]:.4f}, {self._q_upper[i]:.4f}]{hint}"
                )
            return IKResult(
                fail_q,
                False,
                it,
                pos_err,
                rot_err,
                "solution violates joint limits (wrapped towards q_init): " + "; ".join(parts),
            )
        q_sol.flags.writeable = False
        return IKResult(
            q_sol,
            True,
            it,
            pos_err,
            rot_err,
            f"converged in {it} iterations",
        )

    def _errors(self, q: np.ndarray, fid: int, T_world_target: np.ndarray) -> tuple[float, float]:
        """Position [m] and rotation-angle [rad] errors of ``frame`` at ``q`` in the world."""
        oMf = self._pose_pin(self._to_pin_q(q), fid)
        T = oMf.homogeneous if self._C_is_identity else (self._C * oMf).homogeneous
        pos = float(np.linalg.norm(T[:3, 3] - T_world_target[:3, 3]))
        rot = float(np.linalg.norm(pin.log3(T[:3, :3].T @ T_world_target[:3, :3])))
        return pos, rot

    def ik_step(
        self, T_world_target: Any, q_current: Any, *, frame: str | None = None
    ) -> np.ndarray:
        """One (or ``step_iterations``) DLS iteration(s) towards a nearby target, for control loops.

        Args:
            T_world_target: target pose of ``frame`` (4x4); only shape and finiteness are
                checked here, for speed.
            q_current: current joint angles [rad], shape (6,).
            frame: site or body name; the flange when None.

        Returns:
            ``q_next`` [rad], shape (6,), a new array.

        Raises:
            KinematicsError: bad shapes or non-finite values, or ``q_next`` outside the limits.
        """
        # Inline, allocation-light checks: this runs every control step.
        q = q_current
        if (
            type(q) is not np.ndarray
            or q.shape != (self._n,)
            or q.dtype != np.float64
            or not math.isfinite(q @ q)
        ):
            q = self._check_q(q_current, "q_current")  # raises with the full message
            if not math.isfinite(q @ q):  # finite but huge
                raise KinematicsError(f"q_current: values too large, got {q.tolist()}")
        T = T_world_target
        if (
            type(T) is not np.ndarray
            or T.shape != (4, 4)
            or T.dtype != np.float64
            or not math.isfinite(float(np.vdot(T, T)))
        ):
            T = self._check_pose(T_world_target, "T_world_target", strict=False)
        fid = self._flange_id if frame is None else self._frame_id(frame)
        oMdes = pin.SE3(T) if self._C_is_identity else self._C_inv * pin.SE3(T)
        model, data = self._model, self._data
        fast = self._fast
        A, lam_eye = self._A_buf, self._lam_eye
        # the previous ik_step_checked left the Jacobians at its q_next in _data: when that is
        # this q_current, they need no recomputing (the same call on the same q)
        cached = self._jac_key is not None and self._jac_key == q.tobytes()
        self._jac_key = None
        for _ in range(self._step_iterations):
            if not cached:
                pin.computeJointJacobians(model, data, q if fast else self._to_pin_q(q))
            cached = False
            err = pin.log6(pin.updateFramePlacement(model, data, fid).actInv(oMdes)).vector
            J = pin.getFrameJacobian(model, data, fid, _LOCAL)
            if not fast:
                J = J[:, self._v_idx]
            np.matmul(J, J.T, out=A)
            np.add(A, lam_eye, out=A)
            _, x, info = _dposv(A, err)
            if info != 0:  # not positive definite: cannot happen with damping > 0
                x = np.linalg.solve(A, err)
            q = q + J.T @ x
        # |q − mid| > half per joint, in floats (the same arithmetic as the numpy expression)
        if any(
            abs(a - m) > h
            for a, m, h in zip(q.tolist(), self._q_mid_f, self._q_half_f, strict=True)
        ):
            bad = np.flatnonzero((q < self._q_lower) | (q > self._q_upper))
            raise KinematicsError(
                "ik_step: q_next leaves the joint limits at "
                + ", ".join(
                    f"{self._joint_names[i]} = {q[i]:.4f} rad "
                    f"(limits [{self._q_lower[i]:.4f}, {self._q_upper[i]:.4f}])"
                    for i in bad
                )
            )
        return q

    def ik_step_checked(self, T_world_target: Any, q_current: Any) -> tuple[np.ndarray, float]:
        """``ik_step`` for the flange, and the flange's position error at ``q_next`` [m].

        The error is ``|fk(q_next)[:3, 3] − T_world_target[:3, 3]|`` (the same numbers as
        ``fk``), from one ``computeJointJacobians`` at ``q_next`` whose Jacobians are kept for
        the next control step's ``ik_step`` (which would compute them at the same q) — one
        kinematics pass per control step instead of two.

        Raises:
            KinematicsError: as ``ik_step``.
        """
        q = self.ik_step(T_world_target, q_current)
        model, data = self._model, self._data
        pin.computeJointJacobians(model, data, q if self._fast else self._to_pin_q(q))
        oMf = pin.updateFramePlacement(model, data, self._flange_id)
        p = oMf.translation if self._C_is_identity else (self._C * oMf).translation
        self._jac_key = q.tobytes()
        T = T_world_target
        dx = float(p[0] - T[0, 3])
        dy = float(p[1] - T[1, 3])
        dz = float(p[2] - T[2, 3])
        return q, math.sqrt(dx * dx + dy * dy + dz * dz)


def _load_spec(mjcf: str | os.PathLike[str]) -> mujoco.MjSpec:
    try:
        if isinstance(mjcf, str) and mjcf.lstrip().startswith("<"):
            return mujoco.MjSpec.from_string(mjcf)
        path = Path(mjcf)
        if not path.is_file():
            raise KinematicsError(
                f"mjcf: expected an MJCF string or an existing file, got {mjcf!r}"
            )
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as exc:
        raise KinematicsError(f"mjcf: MuJoCo could not parse it: {exc}") from None
