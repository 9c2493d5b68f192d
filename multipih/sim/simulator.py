"""The simulator core: one class owns MjModel/MjData and is the only place that steps physics."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from multipih.exceptions import CommandError, KinematicsError, MultipihError
from multipih.geometry import PegHoleSet
from multipih.geometry.transforms import (
    inv_T,
    make_T,
    quat_from_matrix,
    rotx,
    roty,
    rotz,
    so3_exp,
    so3_log,
)
from multipih.model import scene as sc
from multipih.sim._floats import increment_T
from multipih.sim.drives import Drive, UR5eDrive, WristDrive
from multipih.sim.sensor import SensorConfig, SensorModel
from multipih.sim.types import (
    Command,
    Contact,
    GroundTruth,
    InitialDeviation,
    Observation,
    Outcome,
    OutcomeKind,
    PoseIncrement,
    PoseTarget,
    SimConfig,
    StepTruth,
)

_WARNING_IDS = np.array(
    [
        int(mujoco.mjtWarning.mjWARN_BADQACC),
        int(mujoco.mjtWarning.mjWARN_BADQVEL),
        int(mujoco.mjtWarning.mjWARN_BADQPOS),
        int(mujoco.mjtWarning.mjWARN_CONTACTFULL),
        int(mujoco.mjtWarning.mjWARN_CNSTRFULL),
    ]
)


_ROWS3 = np.arange(3)


def _as_slice(idx: np.ndarray) -> slice | np.ndarray:
    """A contiguous ascending index array as a slice (a cheaper view), else itself."""
    if idx.size and np.array_equal(idx, np.arange(idx[0], idx[0] + idx.size)):
        return slice(int(idx[0]), int(idx[0]) + int(idx.size))
    return idx


#: a tip centre this far below the top face must be in a hole (else it went through the plate)
_THROUGH_DEPTH_M = 1e-3


@dataclass(frozen=True)
class SimSetup:
    """Everything that defines a simulator instance (and goes into result files)."""

    peg_set: PegHoleSet
    scene: sc.SceneConfig = field(default_factory=sc.SceneConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    sensor: SensorConfig = field(default_factory=SensorConfig)


class Sim:
    """A peg-hole cell in MuJoCo, driven like a real one.

    ``reset(seed, deviation)`` places the scene; ``step(command)`` runs one control period and
    returns an :class:`Observation` — only what a real cell measures. The truth for scoring is
    :meth:`ground_truth`; how the episode ended is :attr:`outcome` (failures are recorded there,
    never raised).
    """

    def __init__(
        self,
        peg_set: PegHoleSet,
        scene: sc.SceneConfig | None = None,
        sim: SimConfig | None = None,
        sensor: SensorConfig | None = None,
    ) -> None:
        self.setup = SimSetup(
            peg_set,
            # the part's own physics unless given (PhysicsOptions.for_set): the setup, and so
            # every result file, holds the options the scene was built with
            (scene or sc.SceneConfig()).resolved(peg_set),
            sim or SimConfig(),
            sensor or SensorConfig(),
        )
        self.peg_set = peg_set
        self.info = sc.scene_info(peg_set, self.setup.scene)
        # compile from the MJCF text (as committed under models/ and as Pinocchio reads it), so
        # that MuJoCo and Pinocchio see the very same numbers
        self.mjcf = sc.to_mjcf(peg_set, self.setup.scene)
        model = mujoco.MjModel.from_xml_string(self.mjcf)
        self.model = model
        self.data = mujoco.MjData(model)
        dt = model.opt.timestep
        n_sub = self.setup.sim.control_period_s / dt
        if abs(n_sub - round(n_sub)) > 1e-6 or round(n_sub) < 1:
            raise MultipihError(
                f"control_period_s: expected a multiple of the physics timestep {dt} s, got "
                f"{self.setup.sim.control_period_s}"
            )
        self.n_substeps = round(n_sub)
        self.drive: Drive
        if self.setup.scene.drive == "ur5e":
            self.drive = UR5eDrive(model, self.info, self.mjcf)
        else:
            self.drive = WristDrive(model, self.info)
        self._ids(model)
        self.sensor = SensorModel(self.setup.sensor, dt)
        self._T_pbar_flange = inv_T(self.info.T_flange_pbar)
        self._outcome = Outcome(OutcomeKind.ABORTED, 0.0, "not reset")
        self._full_depth_t_s: float | None = None
        self._deviation = InitialDeviation()
        # per-state caches (the true wrench, the peg state): valid while _cache_id equals
        # _state_id, which every reset and step advances — Sim is the only place that steps
        # the physics, so nothing else changes the state they were computed from
        self._state_id = 0
        self._cache_id = -1
        self._w_true_ft = np.zeros(6)
        self._peg_cache: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    # -- setup -----------------------------------------------------------------------------

    def _ids(self, m: mujoco.MjModel) -> None:
        def bid(name: str) -> int:
            return int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name))

        self._bid_flange = bid(self.info.flange_body)
        self._bid_tool = bid(sc.TOOL)
        self._bid_plate = bid(sc.PEG_PLATE)
        self._bid_holes = bid(sc.HOLE_PLATE)
        self._sid_ft = int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, sc.FT_SITE))
        jids = [
            int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)) for j in self.info.arm_joints
        ]
        self._qadr = np.array([m.jnt_qposadr[j] for j in jids])
        self._dadr = np.array([m.jnt_dofadr[j] for j in jids])
        aids = [
            int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, j)) for j in self.info.arm_joints
        ]
        self._aadr = np.array(aids)
        fs = int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, sc.FT_FORCE))
        ts = int(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, sc.FT_TORQUE))
        self._fadr = int(m.sensor_adr[fs])
        self._tadr = int(m.sensor_adr[ts])
        self._tool_mass = float(m.body_subtreemass[self._bid_tool])
        self._gravity = np.array(m.opt.gravity)
        self._fg_world = self._tool_mass * self._gravity
        self._fg_world_f = tuple(self._fg_world.tolist())
        self._warn_number = self.data.warning.number  # a view into MjData
        self._warn_ids = tuple(int(i) for i in _WARNING_IDS)
        self._qsl = _as_slice(self._qadr)
        self._asl = _as_slice(self._aadr)
        self._cull_on = self.setup.sim.cull_ring_contacts
        self._T_flange_pbar = self.info.T_flange_pbar  # a property that multiplies: once
        self._dsl = _as_slice(self._dadr)
        self._peg_geoms = np.array(
            [
                mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"peg{k}")
                for k in range(self.peg_set.n_pegs)
            ]
        )
        tips = np.column_stack(
            [self.peg_set.layout_m, np.full(self.peg_set.n_pegs, -self.peg_set.peg_length_m)]
        )
        self._tips_b = tips
        self._holes_hb = np.column_stack([self.peg_set.layout_m, np.zeros(self.peg_set.n_pegs)])
        # ring boxes for culling: inner-face normal n (plate frame, horizontal), plane offset o
        box_ids, normals, offsets, depths, tangents, t_centre, t_half = [], [], [], [], [], [], []
        R_hole = self.peg_set.hole_radius_m
        for k in range(self.peg_set.n_pegs):
            for i in range(self.setup.scene.n_segments):
                for kind in ("seg", "chamfer", "top"):
                    gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"hole{k}_{kind}{i}")
                    if gid < 0:
                        continue
                    a = 2 * math.pi * i / self.setup.scene.n_segments
                    n = np.array([math.cos(a), math.sin(a), 0.0])
                    box_ids.append(gid)
                    normals.append(n)
                    offsets.append(float(n[:2] @ self.peg_set.layout_m[k]) + R_hole)
                    # radial extent of the box beyond its inner plane (conservative)
                    size = m.geom_size[gid]
                    if kind == "chamfer":
                        far = 2.0 * math.hypot(size[0], size[2])
                    else:  # walls and top boxes: their radial extent beyond R (conservative)
                        far = 2.0 * size[0] + (
                            self.peg_set.chamfer_mm / 1000.0 if kind == "top" else 0.0
                        )
                    depths.append(float(far))
                    t = np.array([-math.sin(a), math.cos(a), 0.0])
                    tangents.append(t)
                    t_centre.append(float(t[:2] @ self.peg_set.layout_m[k]))
                    t_half.append(float(size[1]))
        self._box_ids = np.array(box_ids, dtype=int)
        self._box_n_hb = np.array(normals)
        self._box_o = np.array(offsets)
        self._box_o_far = self._box_o + np.array(depths)
        self._box_t_hb = np.array(tangents)
        self._box_t_lo = np.array(t_centre) - np.array(t_half)
        self._box_t_hi = np.array(t_centre) + np.array(t_half)
        self._box_aff = m.geom_conaffinity[self._box_ids].copy()
        self._cull_every = 4  # control steps between culling tests
        self._through_reach = self.peg_set.hole_radius_m + self.peg_set.chamfer_mm * 1e-3 + 5e-4
        self._roots_b = np.column_stack([self.peg_set.layout_m, np.zeros(self.peg_set.n_pegs)])
        self._cull_lever = self.peg_set.peg_length_m + self.peg_set.peg_plate_radius_mm / 1000.0
        shape = (self.peg_set.n_pegs, 2 * len(box_ids))
        self._cull_buf = {
            **{k: np.empty(shape) for k in ("pr", "pt", "hi", "lo")},
            **{k: np.empty(shape, dtype=bool) for k in ("ok", "cond")},
            "thr": np.empty(2 * len(box_ids)),
        }
        self._box_nt_hb = np.vstack([self._box_n_hb, self._box_t_hb])
        self._reach: np.ndarray | None = None
        self._obs_T_world_pbar: np.ndarray | None = None
        self._obs_id = -1
        T_tool_pbar = self.info.T_tool_pbar
        self._R_pbar_ft = T_tool_pbar[:3, :3].T  # ft site frame == tool frame
        self._p_pbar_ft = -T_tool_pbar[:3, :3].T @ T_tool_pbar[:3, 3]
        self._p_pbar_ft_f = tuple(self._p_pbar_ft.tolist())

    # -- public API ------------------------------------------------------------------------

    @property
    def dt_s(self) -> float:
        return self.setup.sim.control_period_s

    @property
    def outcome(self) -> Outcome:
        return self._outcome

    @property
    def done(self) -> bool:
        return self._outcome.done

    @property
    def time_s(self) -> float:
        return float(self.data.time)

    @property
    def full_depth_t_s(self) -> float | None:
        """The first time every peg was at full depth (truth, for scoring), ``None`` if never."""
        return self._full_depth_t_s

    def declare_inserted(self, message: str = "declared inserted") -> None:
        """End the episode on the controller's claim that the insertion is complete, scored
        against the truth now: SUCCESS if every peg is at full depth (within
        ``success_tolerance_m``), else FALSE_COMPLETION naming the shallowest peg."""
        if self._outcome.done:
            return
        depth, _ = self._peg_state()
        l = self.peg_set.peg_length_m
        k = int(np.argmin(depth))
        if float(depth[k]) >= l - self.setup.sim.success_tolerance_m:
            self._outcome = Outcome(
                OutcomeKind.SUCCESS, self.time_s, f"{message}; all pegs at full depth"
            )
        else:
            self._outcome = Outcome(
                OutcomeKind.FALSE_COMPLETION,
                self.time_s,
                f"{message}, but peg {k} is at {depth[k] * 1e3:.2f} mm of {l * 1e3:.2f} mm",
            )

    @property
    def T_world_pbar_cmd(self) -> np.ndarray:
        """The commanded nominal peg-frame pose (the robot's own set point)."""
        return self._T_cmd.copy()

    def reset(self, seed: int | None = 0, deviation: InitialDeviation | None = None) -> Observation:
        """Place the scene with the given unknowns and start pose; tare the sensor."""
        dev = deviation or InitialDeviation()
        if not isinstance(dev, InitialDeviation):
            raise MultipihError(f"deviation: expected InitialDeviation, got {type(dev).__name__}")
        self._deviation = dev
        self._rng = np.random.default_rng(seed)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        info = self.info
        # grasp error: rotate the plate about the axes of {p} through O_p
        R_err = roty(dev.grasp_tilt_rad) @ rotx(dev.grasp_rot_x_rad) @ rotz(dev.grasp_rot_z_rad)
        T_tool_b = info.T_tool_pbar @ make_T(R_err) @ inv_T(info.T_b_p)
        m.body_pos[self._bid_plate] = T_tool_b[:3, 3]
        m.body_quat[self._bid_plate] = quat_from_matrix(T_tool_b[:3, :3])
        # hole plate pose error, applied to {h}
        T_world_h = info.T_world_h @ make_T(
            so3_exp(np.array(dev.hole_rot_h_rad)), np.array(dev.hole_offset_h_m)
        )
        T_world_hb = T_world_h @ inv_T(info.T_hb_h)
        m.body_pos[self._bid_holes] = T_world_hb[:3, 3]
        m.body_quat[self._bid_holes] = quat_from_matrix(T_world_hb[:3, :3])
        self._T_world_hb_true = T_world_hb
        self._T_world_h_true = T_world_h
        self._R_hb_T = T_world_hb[:3, :3].T
        self._T_h_world_true = inv_T(T_world_h)
        self._holes_world = self._holes_hb @ T_world_hb[:3, :3].T + T_world_hb[:3, 3]
        self._z_holes = T_world_hb[:3, 2].copy()
        # start pose of the robot
        start = (
            np.array([0.0, 0.0, self.peg_set.peg_length_m + 0.02])
            if dev.start_h_m is None
            else np.array(dev.start_h_m)
        )
        T_start = info.T_world_h @ make_T(so3_exp(np.array(dev.start_rot_h_rad)), start)
        T_flange = T_start @ self._T_pbar_flange
        q0 = self.drive.home_q()
        try:
            if isinstance(self.drive, UR5eDrive):
                q = self.drive.solve(T_flange, q0)
            else:
                q = self.drive.servo_targets(T_flange, q0)
        except KinematicsError as exc:
            raise MultipihError(f"start pose unreachable: {exc}") from exc
        d.qpos[self._qadr] = q
        d.ctrl[self._aadr] = q
        mujoco.mj_forward(m, d)
        for _ in range(round(self.setup.sim.settle_s / m.opt.timestep)):
            mujoco.mj_step(m, d)
        d.time = 0.0
        self._warn0 = self._warning_count()
        self._T_cmd = T_start.copy()
        self._q_cmd = q.copy()
        self._state_id += 1
        self._cache_id = self._state_id
        self._w_true_ft = self._true_wrench_ft()
        self._peg_cache = None
        self.sensor.reset(self._rng, initial=self._w_true_ft)
        self._outcome = Outcome(OutcomeKind.RUNNING, 0.0)
        self._full_depth_t_s = None
        self._steps = 0
        self._prev_ends = None
        self._cull_countdown = 0
        self._cull_interval = 1
        m.geom_conaffinity[self._box_ids] = self._box_aff
        self._reach = None
        return self._observe()

    def step(self, command: Command | np.ndarray) -> Observation:
        """Run one control period with the command; returns the observation after it."""
        if self._outcome.done:
            raise MultipihError(
                f"step: the episode has ended ({self._outcome.kind.value}: "
                f"{self._outcome.message}); "
                f"call reset()"
            )
        T_new = self._next_target(command)
        try:
            q = self.drive.servo_targets(T_new @ self._T_pbar_flange, self._q_cmd)
        except KinematicsError as exc:
            kind = OutcomeKind.JOINT_LIMIT if "joint limit" in str(exc) else OutcomeKind.IK_FAILURE
            self._outcome = Outcome(kind, self.time_s, str(exc))
            return self._observe()
        self._T_cmd = T_new
        self._q_cmd = q
        m, d = self.model, self.data
        d.ctrl[self._asl] = q
        if self._cull_on:
            self._cull_countdown -= 1
            if self._cull_countdown <= 0:
                self._cull()
                self._cull_countdown = self._cull_every
        sensor = self.sensor
        for _ in range(self.n_substeps):
            mujoco.mj_step(m, d)
            w_true = self._true_wrench_ft()
            sensor.update(w_true)
        self._steps += 1
        # the truth of this state, computed once and shared (ground_truth() and the recorder
        # read it back): the last substep's true wrench; the peg state is filled in by _check
        self._state_id += 1
        self._cache_id = self._state_id
        self._w_true_ft = w_true
        self._peg_cache = None
        obs = self._observe()
        self._check(obs)
        return obs

    def abort(self, message: str) -> None:
        """End the episode on the caller's request (e.g. a controller's safe stop)."""
        if not self._outcome.done:
            self._outcome = Outcome(OutcomeKind.ABORTED, self.time_s, message)

    # -- internals ---------------------------------------------------------------------------

    def _next_target(self, command: Command | np.ndarray) -> np.ndarray:
        cfg = self.setup.sim
        if isinstance(command, PoseTarget):
            T = np.array(command.T_world_pbar)
            dp = float(np.linalg.norm(T[:3, 3] - self._T_cmd[:3, 3]))
            dr = float(np.linalg.norm(so3_log(self._T_cmd[:3, :3].T @ T[:3, :3])))
            if dp > cfg.max_step_m or dr > cfg.max_step_rad:
                raise CommandError(
                    f"PoseTarget: expected a step within {cfg.max_step_m} m and "
                    f"{cfg.max_step_rad} rad "
                    f"of the current command per period, got {dp:.6f} m and {dr:.6f} rad "
                    f"(plan a trajectory: multipih.sim.motion)"
                )
            return T
        if isinstance(command, PoseIncrement):
            delta = command.delta_pbar
            if command.tare:
                self.sensor.tare()
        else:
            delta = command
            if (
                type(delta) is not np.ndarray
                or delta.shape != (6,)
                or delta.dtype != np.float64
                or not math.isfinite(float(delta.sum()))
            ):
                delta = PoseIncrement(command).delta_pbar  # validates, with the full message
        x, y, z, a, b, c = delta.tolist()
        dp = math.sqrt(x * x + y * y + z * z)
        dr = math.sqrt(a * a + b * b + c * c)
        if dp > cfg.max_step_m or dr > cfg.max_step_rad:
            raise CommandError(
                f"PoseIncrement: expected |Δp| <= {cfg.max_step_m} m and "
                f"|Δr| <= {cfg.max_step_rad} "
                f"rad per period, got {dp:.6f} m and {dr:.6f} rad"
            )
        return self._T_cmd @ increment_T(delta)

    def _cull(self) -> None:
        """Switch off ring boxes that no peg can reach during the coming control period.

        The same numbers as the first version (tests/test_sim_equivalence.py), with
        preallocated (pegs x boxes) buffers, the flange pose of the last observation (the
        state it was computed from) and no box test at all when every peg is above the
        plate."""
        d = self.data
        R = d.xmat[self._bid_plate].reshape(3, 3)
        p = d.xpos[self._bid_plate]
        Thb = self._T_world_hb_true
        R_hb_T = self._R_hb_T
        # pegs' end centres in the hole-plate frame
        R_hb = R_hb_T @ R
        p_hb = R_hb_T @ (p - Thb[:3, 3])
        ends = np.vstack([self._roots_b @ R_hb.T, self._tips_b @ R_hb.T]) + p_hb
        if self._prev_ends is None:
            travel = 0.0
        else:
            travel = float(np.max(np.abs(ends - self._prev_ends))) / self._cull_interval
        self._prev_ends = ends
        self._cull_interval = self._cull_every
        # how far the pegs may move before the next test: 4x their recent travel over the
        # interval, plus twice the gap between the command and the flange (the servo closes
        # it when a contact lets go) — the gap's translation counts only towards a box
        if self._obs_T_world_pbar is not None and self._obs_id == self._state_id:
            T_world_pbar = self._obs_T_world_pbar
        else:
            T_world_pbar = self._body_T(self._bid_flange) @ self._T_flange_pbar
        gap_T = inv_T(T_world_pbar) @ self._T_cmd
        gap_hb = R_hb_T @ (T_world_pbar[:3, :3] @ gap_T[:3, 3])
        w = so3_log(gap_T[:3, :3])
        w0, w1, w2 = float(w[0]), float(w[1]), float(w[2])
        rot_gap = self._cull_lever * math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)  # = np.linalg.norm
        base = 4.0 * travel * self._cull_every + 2.0 * rot_gap + 1e-5
        g0, g1, g2 = float(gap_hb[0]), float(gap_hb[1]), float(gap_hb[2])
        margin = base + 2.0 * math.sqrt(g0 * g0 + g1 * g1 + g2 * g2)
        n = self.peg_set.n_pegs
        roots, tips = ends[:n], ends[n:]
        # boxes lie below the top face (z <= 0): clip each axis segment at z_c, the highest a
        # point of the axis can be while its rim still reaches z = margin
        axis = roots - tips
        tilt_xy = np.sqrt(axis[:, 0] ** 2 + axis[:, 1] ** 2) / self.peg_set.peg_length_m
        z_c = margin + self.peg_set.peg_radius_m * tilt_xy
        above_tip = tips[:, 2] > z_c
        if above_tip.all():  # no peg reaches below the top face: no box is reachable
            self._set_reach(None)
            return
        margin_near = base + 2.0 * np.maximum(self._box_n_hb @ gap_hb, 0.0)
        dz = np.where(np.abs(axis[:, 2]) > 1e-12, axis[:, 2], 1e-12)
        frac = np.clip((z_c - tips[:, 2]) / dz, 0.0, 1.0)
        roots = np.where((roots[:, 2] > z_c)[:, None], tips + frac[:, None] * axis, roots)
        b = self._cull_buf
        pr, pt, hi, lo, ok, cond = b["pr"], b["pt"], b["hi"], b["lo"], b["ok"], b["cond"]
        r = self.peg_set.peg_radius_m
        nb = len(self._box_ids)
        # a box lies between its inner-face plane and a plane beyond its far side, and within
        # its tangential half-width: three separating axes. Normal (first nb columns) and
        # tangent projections in one product each (the same numbers as two: checked in
        # tests/test_sim_equivalence.py)
        np.matmul(roots, self._box_nt_hb.T, out=pr)  # (n, 2B)
        np.matmul(tips, self._box_nt_hb.T, out=pt)
        np.maximum(pr, pt, out=hi)
        hi += r
        np.minimum(pr, pt, out=lo)
        lo -= r
        thr = b["thr"]
        np.subtract(self._box_o, margin_near, out=thr[:nb])  # sup >= o − margin_near
        np.subtract(self._box_t_lo, margin, out=thr[nb:])  # and within the tangential span
        np.greater_equal(hi, thr, out=ok)
        np.add(self._box_o_far, margin, out=thr[:nb])  # inf <= o_far + margin
        np.add(self._box_t_hi, margin, out=thr[nb:])
        np.less_equal(lo, thr, out=cond)
        ok &= cond
        ok = ok[:, :nb] & ok[:, nb:]
        ok[above_tip] = False
        self._set_reach(np.asarray(ok.any(axis=0)))

    def _set_reach(self, reach: np.ndarray | None) -> None:
        """Ring boxes' collision on where ``reach`` (None: none), writing the model only when
        it changes."""
        prev = self._reach
        if reach is None:
            if prev is not None and not prev.any():
                return
            reach = np.zeros(len(self._box_ids), dtype=bool)
        elif prev is not None and np.array_equal(prev, reach):
            return
        self._reach = reach
        self.model.geom_conaffinity[self._box_ids] = np.where(reach, self._box_aff, 0)

    def _true_wrench_ft(self) -> np.ndarray:
        """The tared wrench the environment exerts on the tool (sensor frame, about its origin).

        In float arithmetic: −f_raw − Rᵀ·(m g) and −t_raw − Rᵀ·(r × m g), with Rᵀ·v summed in
        numpy's order for a transposed 3x3 (row by row, left to right), so the numbers are
        those of ``R.T @ v`` (checked in tests/test_sim_equivalence.py)."""
        d = self.data
        fa, ta = self._fadr, self._tadr
        f0, f1, f2 = d.sensordata[fa : fa + 3].tolist()
        t0, t1, t2 = d.sensordata[ta : ta + 3].tolist()
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = d.site_xmat[self._sid_ft].tolist()
        c0, c1, c2 = d.subtree_com[self._bid_tool].tolist()
        s0, s1, s2 = d.site_xpos[self._sid_ft].tolist()
        g0, g1, g2 = self._fg_world_f
        x, y, z = c0 - s0, c1 - s1, c2 - s2
        # tg = r × g
        h0, h1, h2 = y * g2 - z * g1, z * g0 - x * g2, x * g1 - y * g0
        return np.array(
            [
                -f0 - (r00 * g0 + r10 * g1 + r20 * g2),
                -f1 - (r01 * g0 + r11 * g1 + r21 * g2),
                -f2 - (r02 * g0 + r12 * g1 + r22 * g2),
                -t0 - (r00 * h0 + r10 * h1 + r20 * h2),
                -t1 - (r01 * h0 + r11 * h1 + r21 * h2),
                -t2 - (r02 * h0 + r12 * h1 + r22 * h2),
            ]
        )

    def _to_pbar(self, w_ft: np.ndarray) -> np.ndarray:
        """A sensor-frame wrench in {p̄} about O_p̄: f = R f_ft, t = R t_ft + p × f (the
        products by numpy, the cross product and the sum in floats: elementwise, the same
        numbers)."""
        R = self._R_pbar_ft
        f0, f1, f2 = (R @ w_ft[:3]).tolist()
        t0, t1, t2 = (R @ w_ft[3:]).tolist()
        p0, p1, p2 = self._p_pbar_ft_f
        return np.array(
            [
                f0,
                f1,
                f2,
                t0 + (p1 * f2 - p2 * f1),
                t1 + (p2 * f0 - p0 * f2),
                t2 + (p0 * f1 - p1 * f0),
            ]
        )

    def _body_T(self, bid: int) -> np.ndarray:
        """A body's world pose from MuJoCo's kinematics, 4x4 (a new array)."""
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = self.data.xmat[bid].tolist()
        x, y, z = self.data.xpos[bid].tolist()
        return np.array(
            [[r00, r01, r02, x], [r10, r11, r12, y], [r20, r21, r22, z], [0.0, 0.0, 0.0, 1.0]]
        )

    def _observe(self) -> Observation:
        d = self.data
        T_flange = self._body_T(self._bid_flange)
        T_world_pbar = T_flange @ self._T_flange_pbar
        # kept for the next step's culling (the same state until then); a copy, the
        # observation's own arrays belong to the caller
        self._obs_T_world_pbar = T_world_pbar.copy()
        self._obs_id = self._state_id
        return Observation(
            t_s=float(d.time),
            wrench_pbar=self._to_pbar(self.sensor.held),
            T_world_flange=T_flange,
            T_world_pbar=T_world_pbar,
            q=d.qpos[self._qsl].copy(),
            qd=d.qvel[self._dsl].copy(),
        )

    def _warning_count(self) -> int:
        n = self._warn_number
        return sum(int(n[i]) for i in self._warn_ids)

    def _peg_tips(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Tip centres (world), their offsets to the holes' top centres, and the depths —
        computed once per state (cached until the next reset or step)."""
        if self._peg_cache is not None and self._cache_id == self._state_id:
            return self._peg_cache
        d = self.data
        R = d.xmat[self._bid_plate].reshape(3, 3)
        tips = self._tips_b @ R.T + d.xpos[self._bid_plate]
        rel = self._holes_world - tips
        depth = rel @ self._z_holes
        self._peg_cache = (tips, rel, depth)
        return self._peg_cache

    def _peg_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Per peg: depth below its hole's top face and distance from its axis (new arrays)."""
        _, rel, depth = self._peg_tips()
        lateral = np.linalg.norm(rel - np.outer(depth, self._z_holes), axis=1)
        return depth.copy(), lateral

    def _through_the_top_face(self, depth: np.ndarray) -> int | None:
        """The first peg whose tip centre is below the top face while no hole is under it
        (farther than R + chamfer + 0.5 mm from every hole's axis), else ``None``."""
        tips, rel_own, _ = self._peg_tips()
        reach = self._through_reach
        deep = depth > _THROUGH_DEPTH_M
        # a peg within reach of its own hole's axis is above a hole: only the others need the
        # distance to every hole (with a margin far above rounding, so the decision is the
        # full test's)
        lat_own = rel_own - np.outer(depth, self._z_holes)
        own_ok = (lat_own * lat_own).sum(axis=1) < (reach - 1e-9) ** 2
        if not (deep & ~own_ok).any():
            return None
        rel = self._holes_world[None, :, :] - tips[:, None, :]
        along = rel @ self._z_holes
        lateral = np.linalg.norm(rel - along[..., None] * self._z_holes, axis=2).min(axis=1)
        bad = np.flatnonzero(deep & (lateral > reach))
        return int(bad[0]) if bad.size else None

    def _max_penetration(self) -> float:
        d = self.data
        n = d.ncon
        if n == 0:
            return 0.0
        return max(0.0, -float(d.contact.dist[:n].min()))

    def _check(self, obs: Observation) -> None:
        cfg = self.setup.sim
        d = self.data
        t = float(d.time)
        if self._warning_count() > self._warn0 or not math.isfinite(float(d.qvel.sum())):
            self._outcome = Outcome(OutcomeKind.UNSTABLE, t, "MuJoCo warning or non-finite state")
            return
        pen = self._max_penetration()
        if pen > cfg.penetration_limit_m:
            self._outcome = Outcome(
                OutcomeKind.UNSTABLE,
                t,
                f"penetration {pen * 1e6:.1f} µm > {cfg.penetration_limit_m * 1e6:.1f} µm",
            )
            return
        w0, w1, w2, w3, w4, w5 = obs.wrench_pbar.tolist()
        if not math.isfinite(w0 + w1 + w2 + w3 + w4 + w5):
            self._outcome = Outcome(
                OutcomeKind.SENSOR_FAULT, t, "non-finite F/T reading (dropout or fault)"
            )
            return
        if self.sensor.saturated_now():
            self._outcome = Outcome(OutcomeKind.SENSOR_FAULT, t, "F/T reading saturated")
            return
        fn = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
        if fn > cfg.force_limit_n:
            self._outcome = Outcome(
                OutcomeKind.FORCE_LIMIT, t, f"|f| = {fn:.1f} N > {cfg.force_limit_n:.1f} N"
            )
            return
        _, _, depth = self._peg_tips()
        if float(depth.max()) > _THROUGH_DEPTH_M:
            k = self._through_the_top_face(depth)
            if k is not None:
                self._outcome = Outcome(
                    OutcomeKind.UNSTABLE,
                    t,
                    f"peg {k}'s tip went {depth[k] * 1e3:.1f} mm below the top face outside every "
                    "hole: the scene models the hole plate's top face only around the holes (its "
                    "ring boxes), so the plate is not solid there",
                )
                return
        if float(depth.min()) >= self.peg_set.peg_length_m - cfg.success_tolerance_m:
            if self._full_depth_t_s is None:
                self._full_depth_t_s = t
            if cfg.stop_on_success:
                self._outcome = Outcome(OutcomeKind.SUCCESS, t, "all pegs at full depth")
                return
        if t >= cfg.time_limit_s - 1e-9:
            self._outcome = Outcome(OutcomeKind.TIMEOUT, t, f"time limit {cfg.time_limit_s} s")

    # -- ground truth -----------------------------------------------------------------------

    def contact_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """All active contacts as arrays: positions (k, 3) and forces on geom2 (k, 3) [N], world.

        Vectorised (elliptic cones: the first constraint row of a contact is its normal force,
        the next two its friction along the contact frame's tangents); ground truth for
        recording and scoring only.
        """
        pos, force = self._contact_arrays()
        return pos.copy(), force

    def _contact_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """``contact_arrays`` with the positions as a view into MjData."""
        d = self.data
        n = d.ncon
        if n == 0:
            return np.zeros((0, 3)), np.zeros((0, 3))
        con = d.contact
        adr = con.efc_address[:n]
        frame = con.frame[:n].reshape(n, 3, 3)
        dim = con.dim[:n]
        if adr.min() >= 0 and dim.min() >= 3:  # every contact active, with friction
            f = d.efc_force[adr[:, None] + _ROWS3]
        else:
            valid = adr >= 0
            f = np.zeros((n, 3))
            f[valid, 0] = d.efc_force[adr[valid]]
            has_t = valid & (dim >= 3)
            f[has_t, 1] = d.efc_force[adr[has_t] + 1]
            f[has_t, 2] = d.efc_force[adr[has_t] + 2]
        force_world = np.einsum("ki,kij->kj", f, frame)
        return con.pos[:n], force_world

    def largest_contacts(self, k: int, pos_out: np.ndarray, force_out: np.ndarray) -> int:
        """The number of contacts; the ``k`` largest (by force magnitude, in the order of
        ``np.argsort`` on −|f|) written into ``pos_out`` and ``force_out`` ((k, 3) each:
        positions and forces on geom2, world; rows past the count are left as they are). For
        recording; ground truth."""
        n = self.data.ncon
        if n:
            p, f = self._contact_arrays()
            order = np.argsort(-np.linalg.norm(f, axis=1))[:k]
            m = len(order)
            pos_out[:m] = p[order]
            force_out[:m] = f[order]
        return int(n)

    def step_truth(self) -> StepTruth:
        """The truth an episode recorder takes every step (depths, T_h_p, true wrench): the
        same numbers as :meth:`ground_truth`, from what the step already computed."""
        _, _, depth = self._peg_tips()
        w_ft = self._w_true_ft if self._cache_id == self._state_id else self._true_wrench_ft()
        T_world_p = self._body_T(self._bid_plate) @ self.info.T_b_p
        return StepTruth(
            float(self.data.time),
            depth.copy(),
            self._T_h_world_true @ T_world_p,
            self._to_pbar(w_ft),
        )

    def ground_truth(self, with_contacts: bool = False) -> GroundTruth:
        """The simulator's truth now. For scoring and scripted demonstrators only."""
        m, d = self.model, self.data
        T_world_p = self._body_T(self._bid_plate) @ self.info.T_b_p
        T_world_h = self._T_world_h_true
        depth, lateral = self._peg_state()
        w_ft = self._w_true_ft if self._cache_id == self._state_id else self._true_wrench_ft()
        contacts: list[Contact] = []
        if with_contacts:
            f6 = np.zeros(6)
            for i in range(d.ncon):
                c = d.contact[i]
                mujoco.mj_contactForce(m, d, i, f6)
                frame = np.asarray(c.frame).reshape(3, 3)
                contacts.append(
                    Contact(
                        geom1=mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, c.geom1) or "",
                        geom2=mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, c.geom2) or "",
                        pos_world_m=np.array(c.pos),
                        normal_world=frame[0].copy(),
                        force_world_n=frame.T @ f6[:3],
                        dist_m=float(c.dist),
                    )
                )
        return GroundTruth(
            t_s=float(d.time),
            deviation=self._deviation,
            T_world_p=T_world_p,
            T_world_h=T_world_h.copy(),
            T_h_p=self._T_h_world_true @ T_world_p,
            peg_depth_m=depth,
            peg_lateral_m=lateral,
            max_penetration_m=self._max_penetration(),
            wrench_true_pbar=self._to_pbar(w_ft),
            contacts=tuple(contacts),
        )
