"""The UR5e built from DH with MjSpec, and Pinocchio kinematics/IK on the same MJCF.

Seeds are fixed; the measured servo figures are printed (``pytest -s``) for the record.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from multipih.exceptions import ConfigError, KinematicsError, ModelBuildError
from multipih.model.ur5e import (
    UR5E_HOME_Q,
    UR5E_JOINTS,
    UR5eParams,
    add_ur5e,
)
from multipih.sim.kinematics import ArmKinematics

SEED = 20261201
PAYLOAD_KG = 0.3
DT = 0.002
# A stiff contact, as the F/T payload will see on the plates (SIMNOTES, 2 ms steps).
CONTACT_SOLREF = (0.004, 1.0)
CONTACT_SOLIMP = (0.1, 0.99, 1e-5, 0.5, 2.0)


def _set_options(spec: mujoco.MjSpec) -> None:
    spec.compiler.degree = False
    spec.option.timestep = DT
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.solver = mujoco.mjtSolver.mjSOL_NEWTON


def _add_payload(flange: mujoco.MjsBody) -> None:
    """A 0.3 kg block (40 mm cube) under the flange, with a site on its bottom face.

    A box, not a cylinder: a cylinder's flat end face resting on a box chatters by itself in
    MuJoCo (±1 % normal force, no arm involved), which would hide what the servos do.
    """
    payload = flange.add_body(name="payload", pos=[0.0, 0.0, 0.02])
    payload.explicitinertial = True
    payload.mass = PAYLOAD_KG
    payload.inertia = [1.6e-4, 1.6e-4, 2.4e-4]
    geom = payload.add_geom(name="payload_geom", type=mujoco.mjtGeom.mjGEOM_BOX)
    geom.size = [0.02, 0.02, 0.02]
    geom.solref = CONTACT_SOLREF
    geom.solimp = CONTACT_SOLIMP
    payload.add_site(name="tip", pos=[0.0, 0.0, 0.02])


def _scene_spec(params: UR5eParams | None = None, box_top_z: float | None = None) -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    _set_options(spec)
    flange = add_ur5e(spec, spec.worldbody, params=params or UR5eParams())
    _add_payload(flange)
    if box_top_z is not None:
        box = spec.worldbody.add_body(name="box", pos=[0.45, 0.13, box_top_z - 0.02])
        geom = box.add_geom(name="box_geom", type=mujoco.mjtGeom.mjGEOM_BOX)
        geom.size = [0.1, 0.1, 0.02]
        geom.solref = CONTACT_SOLREF
        geom.solimp = CONTACT_SOLIMP
    return spec


@pytest.fixture(scope="session")
def scene() -> dict:
    """World + UR5e + 0.3 kg payload; MuJoCo and Pinocchio both load the same MJCF text."""
    xml = _scene_spec().to_xml()
    model = mujoco.MjModel.from_xml_string(xml)
    return {"xml": xml, "model": model, "kin": ArmKinematics(xml)}


def _pose_mj(model: mujoco.MjModel, data: mujoco.MjData, site: str) -> np.ndarray:
    T = np.eye(4)
    sid = model.site(site).id
    T[:3, :3] = data.site_xmat[sid].reshape(3, 3)
    T[:3, 3] = data.site_xpos[sid]
    return T


def _random_q(rng: np.random.Generator) -> np.ndarray:
    """A random configuration away from the elbow and wrist singularities."""
    while True:
        q = rng.uniform(-math.pi, math.pi, 6)
        q[2] = rng.uniform(-2.8, 2.8)
        if abs(math.sin(q[2])) > 0.2 and abs(math.sin(q[4])) > 0.2:
            return q


def _settle(model: mujoco.MjModel, q: np.ndarray, n_steps: int = 250) -> mujoco.MjData:
    data = mujoco.MjData(model)
    data.qpos[:6] = q
    data.ctrl[:6] = q
    mujoco.mj_forward(model, data)
    for _ in range(n_steps):
        mujoco.mj_step(model, data)
    return data


# ---------------------------------------------------------------------------- parameters


def test_params_are_validated_naming_the_field() -> None:
    with pytest.raises(ConfigError, match="link_mass_kg"):
        UR5eParams(link_mass_kg=(1.0, 1.0, 1.0, 1.0, 1.0))
    with pytest.raises(ConfigError, match=r"kp_nm_per_rad\[2\] \(elbow\)"):
        UR5eParams(kp_nm_per_rad=(1e5, 1e5, -1.0, 1e4, 1e4, 1e4))
    with pytest.raises(ConfigError, match="d_m"):
        UR5eParams(d_m=(0.1625, 0.0, math.nan, 0.1333, 0.0997, 0.0996))
    with pytest.raises(ConfigError, match="link_com_m"):
        UR5eParams(link_com_m=((0.0, 0.0),) * 6)
    with pytest.raises(ConfigError, match="joint_lower_rad"):
        UR5eParams(joint_lower_rad=(1.0,) * 6, joint_upper_rad=(0.5,) * 6)
    p = UR5eParams()
    assert isinstance(p.kp_nm_per_rad, tuple)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.d_m = (0.0,) * 6  # type: ignore[misc]


def test_add_ur5e_refuses_a_taken_name() -> None:
    spec = mujoco.MjSpec()
    add_ur5e(spec, spec.worldbody)
    with pytest.raises(ModelBuildError, match="already exists"):
        add_ur5e(spec, spec.worldbody)


def test_model_has_named_joints_servos_and_no_colliding_geoms(scene: dict) -> None:
    m = scene["model"]
    p = UR5eParams()
    for i, name in enumerate(UR5E_JOINTS):
        j = m.joint(name)
        assert m.jnt_type[j.id] == mujoco.mjtJoint.mjJNT_HINGE
        limits = (p.joint_lower_rad[i], p.joint_upper_rad[i])
        np.testing.assert_allclose(m.jnt_range[j.id], limits, atol=1e-5)  # MJCF text: 6 digits
        a = m.actuator(name)
        assert m.actuator_gainprm[a.id, 0] == pytest.approx(p.kp_nm_per_rad[i])
        assert m.actuator_biasprm[a.id, 2] == pytest.approx(-p.kv_nms_per_rad[i])
        np.testing.assert_allclose(
            m.actuator_forcerange[a.id], np.array([-1, 1]) * p.torque_limit_nm[i]
        )
        body = m.jnt_bodyid[j.id]
        assert m.body_mass[body] == pytest.approx(p.link_mass_kg[i])
        assert m.body_gravcomp[body] == 1.0
    for g in range(m.ngeom):
        if m.geom(g).name.startswith("ur5e_"):
            assert m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0
    assert m.body_gravcomp[m.body("payload").id] == 0.0


# ---------------------------------------------------------------------------- kinematics


def _dh(d: float, a: float, alpha: float, theta: float) -> np.ndarray:
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ]
    )


@pytest.mark.parametrize("q", [np.zeros(6), np.array(UR5E_HOME_Q)], ids=["zero", "home"])
def test_fk_equals_the_published_dh_product(scene: dict, q: np.ndarray) -> None:
    d = (0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996)
    a = (0.0, -0.425, -0.3922, 0.0, 0.0, 0.0)
    alpha = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)
    T = np.eye(4)
    for i in range(6):
        T = T @ _dh(d[i], a[i], alpha[i], q[i])
    np.testing.assert_allclose(scene["kin"].fk(q), T, atol=1e-12)
    data = mujoco.MjData(scene["model"])
    data.qpos[:6] = q
    mujoco.mj_kinematics(scene["model"], data)
    np.testing.assert_allclose(_pose_mj(scene["model"], data, "ur5e_flange"), T, atol=1e-12)


def test_home_points_the_tool_down_in_front_of_the_base(scene: dict) -> None:
    T = scene["kin"].fk(UR5E_HOME_Q)
    np.testing.assert_allclose(T[:3, 2], (0.0, 0.0, -1.0), atol=1e-12)
    assert math.hypot(T[0, 3], T[1, 3]) == pytest.approx(0.47, abs=0.03)
    assert 0.25 <= T[2, 3] <= 0.35
    assert abs(math.sin(UR5E_HOME_Q[4])) > 0.9 and abs(UR5E_HOME_Q[2]) > 1.0
    assert abs(np.linalg.det(scene["kin"].jacobian(UR5E_HOME_Q))) > 1e-3


def test_pinocchio_matches_mujoco_poses_and_jacobians(scene: dict) -> None:
    m, kin = scene["model"], scene["kin"]
    data = mujoco.MjData(m)
    rng = np.random.default_rng(SEED)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    worst_pos = worst_rot = worst_jac = 0.0
    for _ in range(25):
        q = rng.uniform(-math.pi, math.pi, 6)
        data.qpos[:6] = q
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        for site in ("ur5e_flange", "tip"):
            T_mj, T_pin = _pose_mj(m, data, site), kin.fk(q, site)
            worst_pos = max(worst_pos, float(np.abs(T_pin[:3, 3] - T_mj[:3, 3]).max()))
            worst_rot = max(worst_rot, float(np.abs(T_pin[:3, :3] - T_mj[:3, :3]).max()))
            mujoco.mj_jacSite(m, data, jacp, jacr, m.site(site).id)
            J_mj = np.vstack((jacp, jacr))
            worst_jac = max(worst_jac, float(np.abs(kin.jacobian(q, site) - J_mj).max()))
        mujoco.mj_jacBody(m, data, jacp, jacr, m.body("payload").id)
        J_body = np.vstack((jacp, jacr))
        worst_jac = max(worst_jac, float(np.abs(kin.jacobian(q, "payload") - J_body).max()))
    assert worst_pos <= 1e-9 and worst_rot <= 1e-9 and worst_jac <= 1e-9


def test_jacobian_matches_finite_differences(scene: dict) -> None:
    kin = scene["kin"]
    q = np.array(UR5E_HOME_Q) + 0.1
    J = kin.jacobian(q, "tip")
    h = 1e-6
    for i in range(6):
        dq = np.zeros(6)
        dq[i] = h
        Tp, Tm = kin.fk(q + dq, "tip"), kin.fk(q - dq, "tip")
        np.testing.assert_allclose((Tp[:3, 3] - Tm[:3, 3]) / (2 * h), J[:3, i], atol=1e-8)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ kin.fk(q, "tip")[:3, :3].T
        np.testing.assert_allclose((dR[2, 1], dR[0, 2], dR[1, 0]), J[3:, i], atol=1e-8)


def _rotated_scene_spec() -> mujoco.MjSpec:
    """A hole plate first under the world, then the arm on a tilted, turned table."""
    spec = mujoco.MjSpec()
    _set_options(spec)
    plate = spec.worldbody.add_body(name="hole_plate", pos=[0.5, 0.0, 0.05], quat=[0.9, 0, 0, 0.2])
    plate.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.1, 0.1, 0.01])
    plate.add_site(name="hole_site", pos=[0.01, 0.02, 0.01])
    table = spec.worldbody.add_body(name="table", pos=[0.1, -0.2, 0.3], quat=[0.9, 0.1, 0.2, 0.3])
    mount = table.add_body(name="mount", pos=[0.05, 0.0, 0.02], quat=[0.8, 0.0, 0.0, 0.6])
    flange = add_ur5e(spec, mount, base_pos=(0.01, 0.02, 0.03))
    _add_payload(flange)
    loose = spec.worldbody.add_body(name="loose", pos=[0.0, 1.0, 0.1])
    loose.add_freejoint()
    loose.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.02, 0.0, 0.0])
    return spec


def test_root_pose_dropped_by_the_parser_is_restored() -> None:
    xml = _rotated_scene_spec().to_xml()
    m = mujoco.MjModel.from_xml_string(xml)
    kin = ArmKinematics(xml)
    data = mujoco.MjData(m)
    mujoco.mj_kinematics(m, data)
    T_world_table = np.eye(4)
    T_world_table[:3, :3] = data.xmat[m.body("table").id].reshape(3, 3)
    T_world_table[:3, 3] = data.xpos[m.body("table").id]
    # what Pinocchio's parser did: the table's pose is absent from its model ...
    np.testing.assert_allclose(kin.T_world_root, T_world_table, atol=1e-12)
    assert np.abs(kin.T_world_root - np.eye(4)).max() > 0.1
    # ... and restored here, for every frame, including static ones outside the arm.
    rng = np.random.default_rng(SEED + 1)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    cols = [m.jnt_dofadr[m.joint(n).id] for n in UR5E_JOINTS]
    for _ in range(20):
        q = rng.uniform(-math.pi, math.pi, 6)
        data.qpos[:] = m.qpos0
        data.qpos[[m.jnt_qposadr[m.joint(n).id] for n in UR5E_JOINTS]] = q
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        for site in ("ur5e_flange", "tip", "hole_site"):
            np.testing.assert_allclose(kin.fk(q, site), _pose_mj(m, data, site), atol=1e-9)
            mujoco.mj_jacSite(m, data, jacp, jacr, m.site(site).id)
            J_mj = np.vstack((jacp, jacr))[:, cols]
            np.testing.assert_allclose(kin.jacobian(q, site), J_mj, atol=1e-9)
        res = kin.ik(kin.fk(q), q + 0.05)
        assert res.success, res.message


def test_loads_from_a_path(tmp_path, scene: dict) -> None:
    path = tmp_path / "scene.xml"
    path.write_text(scene["xml"])
    kin = ArmKinematics(path)
    np.testing.assert_allclose(kin.fk(UR5E_HOME_Q), scene["kin"].fk(UR5E_HOME_Q), atol=1e-15)


def test_missing_frame_and_joint_list_the_available_names(scene: dict) -> None:
    with pytest.raises(KinematicsError, match=r"frame 'ft'.*Available frame names: \[.*'tip'"):
        scene["kin"].fk(UR5E_HOME_Q, "ft")
    with pytest.raises(KinematicsError, match=r"joint 'ur5e_wrist_4'.*Available joint names"):
        ArmKinematics(scene["xml"], joint_names=(*UR5E_JOINTS[:5], "ur5e_wrist_4"))
    with pytest.raises(KinematicsError, match="frame 'nope'"):
        ArmKinematics(scene["xml"], flange_frame="nope")


@pytest.mark.parametrize(
    "bad",
    [np.zeros(5), np.zeros((6, 1)), np.array([0.0, 0.0, math.nan, 0.0, 0.0, 0.0]), "abc"],
    ids=["short", "column", "nan", "string"],
)
def test_bad_q_is_refused(scene: dict, bad: object) -> None:
    kin = scene["kin"]
    T = kin.fk(UR5E_HOME_Q)
    for call in (
        lambda: kin.fk(bad),
        lambda: kin.jacobian(bad),
        lambda: kin.ik(T, bad),
        lambda: kin.ik_step(T, bad),
    ):
        with pytest.raises(KinematicsError, match="expected"):
            call()


def test_bad_target_is_refused(scene: dict) -> None:
    kin, q = scene["kin"], np.array(UR5E_HOME_Q)
    with pytest.raises(KinematicsError, match=r"shape \(4, 4\)"):
        kin.ik(np.eye(3), q)
    with pytest.raises(KinematicsError, match="finite"):
        kin.ik_step(np.full((4, 4), math.inf), q)
    with pytest.raises(KinematicsError, match="proper rotation"):
        kin.ik(np.diag([2.0, 1.0, 1.0, 1.0]), q)


# ---------------------------------------------------------------------------- IK


def test_ik_round_trip(scene: dict) -> None:
    kin = scene["kin"]
    rng = np.random.default_rng(SEED + 2)
    iterations = []
    for _ in range(25):
        q_true = _random_q(rng)
        T = kin.fk(q_true)
        res = kin.ik(T, q_true + rng.normal(0.0, 0.2, 6))
        assert res.success, res.message
        T_sol = kin.fk(res.q)
        assert np.abs(T_sol[:3, 3] - T[:3, 3]).max() <= 1e-9
        assert np.abs(T_sol[:3, :3] - T[:3, :3]).max() <= 1e-9
        assert res.pos_error_m <= 1e-9 and res.rot_error_rad <= 1e-9
        assert not res.q.flags.writeable
        iterations.append(res.iterations)
    assert max(iterations) <= 20


def test_ik_wraps_towards_q_init(scene: dict) -> None:
    kin = scene["kin"]
    q_true = np.array(UR5E_HOME_Q)
    q_init = q_true + np.array([-2 * math.pi + 0.05, 0.02, -0.02, 0.02, 2 * math.pi - 0.05, 0.0])
    res = kin.ik(kin.fk(q_true), q_init)
    assert res.success, res.message
    assert np.abs(res.q - q_init).max() < 0.2  # the 2π-equivalent next to q_init, not q_true
    np.testing.assert_allclose(kin.fk(res.q), kin.fk(q_true), atol=1e-9)


def test_ik_unreachable_target_fails_with_a_reason(scene: dict) -> None:
    kin = scene["kin"]
    T = kin.fk(UR5E_HOME_Q)
    T[:3, 3] = (1.5, 0.3, 0.4)  # beyond the 0.85 m reach
    q_init = np.array(UR5E_HOME_Q)
    res = kin.ik(T, q_init)
    assert not res.success
    assert "no convergence" in res.message and res.pos_error_m > 0.3
    np.testing.assert_array_equal(res.q, q_init)


def test_ik_refuses_a_solution_outside_the_joint_limits() -> None:
    lower = (-0.5, *UR5eParams().joint_lower_rad[1:])
    upper = (0.5, *UR5eParams().joint_upper_rad[1:])
    params = UR5eParams(joint_lower_rad=lower, joint_upper_rad=upper)
    kin = ArmKinematics(_scene_spec(params).to_xml())
    np.testing.assert_allclose(kin.q_lower[0], -0.5)
    q_true = np.array([0.9, -1.55, 2.05, -2.07, -1.57, 0.0])
    q_init = q_true.copy()
    q_init[0] = 0.3
    res = kin.ik(kin.fk(q_true), q_init)
    assert not res.success
    assert "joint limits" in res.message and "ur5e_shoulder_pan" in res.message
    np.testing.assert_array_equal(res.q, q_init)
    q_edge = q_true.copy()
    q_edge[0] = 0.4999
    T = kin.fk(np.array([0.5005, *q_true[1:]]))
    with pytest.raises(KinematicsError, match="ur5e_shoulder_pan"):
        kin.ik_step(T, q_edge)


def test_ik_step_reaches_a_nearby_target(scene: dict) -> None:
    kin = scene["kin"]
    q = np.array(UR5E_HOME_Q)
    T = kin.fk(q)
    T[:3, 3] += (2e-5, -1e-5, 1e-5)  # one 2 ms step at ~12 mm/s
    q_next = kin.ik_step(T, q)
    assert np.abs(kin.fk(q_next)[:3, 3] - T[:3, 3]).max() < 1e-8
    assert q_next is not q


# ---------------------------------------------------------------------------- servos


def test_servos_hold_home_under_gravity(scene: dict) -> None:
    m = scene["model"]
    q_home = np.array(UR5E_HOME_Q)
    data = _settle(m, q_home, n_steps=0)
    p0 = _pose_mj(m, data, "ur5e_flange")[:3, 3]
    drift = 0.0
    for _ in range(int(1.0 / DT)):
        mujoco.mj_step(m, data)
        drift = max(drift, float(np.linalg.norm(data.site_xpos[m.site("ur5e_flange").id] - p0)))
    print(f"\nhome hold, 1 s, 0.3 kg payload: max flange drift {drift * 1e6:.1f} µm")
    assert drift < 1e-4


def test_flange_is_stiff(scene: dict) -> None:
    m = scene["model"]
    q_home = np.array(UR5E_HOME_Q)
    payload = m.body("payload").id
    k = []
    for axis in range(3):
        data = _settle(m, q_home)
        p0 = data.site_xpos[m.site("ur5e_flange").id].copy()
        data.xfrc_applied[payload, axis] = 20.0
        for _ in range(400):
            mujoco.mj_step(m, data)
        k.append(20.0 / np.linalg.norm(data.site_xpos[m.site("ur5e_flange").id] - p0))
    print(f"\nflange stiffness at home (x, y, z) [N/m]: {np.array(k).round(-3)}")
    assert min(k) >= 1e5


def test_step_response_is_fast_and_well_damped(scene: dict) -> None:
    m, kin = scene["model"], scene["kin"]
    q_home = np.array(UR5E_HOME_Q)
    site = m.site("ur5e_flange").id
    for axis in range(3):
        data = _settle(m, q_home)
        p0 = data.site_xpos[site].copy()
        T = kin.fk(q_home)
        T[axis, 3] += 1e-3
        res = kin.ik(T, q_home)
        assert res.success
        data.ctrl[:6] = res.q
        x = []
        for _ in range(75):
            mujoco.mj_step(m, data)
            x.append((data.site_xpos[site][axis] - p0[axis]) / 1e-3)
        x = np.asarray(x)
        t_ms = DT * 1e3 * (1 + np.arange(x.size))
        t90 = t_ms[np.argmax(x >= 0.9)]
        overshoot = x.max() - 1.0
        settled = t_ms[np.flatnonzero(np.abs(x - 1.0) > 0.05).max() + 1]
        crossings = int(np.count_nonzero(np.diff(np.sign(x[x.size // 3 :] - 1.0))))
        print(
            f"\n1 mm step along {'xyz'[axis]}: t90 {t90:.0f} ms, settled (5 %) {settled:.0f} ms, "
            f"overshoot {overshoot * 100:.1f} %, final {x[-1]:.3f}"
        )
        assert t90 <= 40.0 and settled <= 60.0
        assert overshoot < 0.1 and crossings <= 2
        assert abs(x[-1] - 1.0) < 0.02


def test_ik_step_drives_the_servos_along_a_line(scene: dict) -> None:
    m, kin = scene["model"], scene["kin"]
    q_cmd = np.array(UR5E_HOME_Q)
    data = _settle(m, q_cmd)
    T0 = kin.fk(q_cmd)
    speed = 0.02  # [m/s] along world y
    worst_cmd = 0.0
    for i in range(1, 201):
        T = T0.copy()
        T[1, 3] += speed * DT * i
        q_cmd = kin.ik_step(T, q_cmd)
        worst_cmd = max(worst_cmd, float(np.abs(kin.fk(q_cmd)[:3, 3] - T[:3, 3]).max()))
        data.ctrl[:6] = q_cmd
        mujoco.mj_step(m, data)
    lag = abs(data.site_xpos[m.site("ur5e_flange").id][1] - T[1, 3])
    print(
        f"\nik_step line at 20 mm/s: command error {worst_cmd:.1e} m, servo lag {lag * 1e3:.2f} mm"
    )
    assert worst_cmd < 1e-8 and lag < 5e-4  # one DLS step leaves ≈ λ/σ² of the increment


@pytest.mark.parametrize("press_m", [2e-5, 2e-4], ids=["light", "firm"])
def test_servo_stays_stable_pressed_on_a_stiff_surface(press_m: float) -> None:
    spec = _scene_spec(box_top_z=0.0)  # the box is moved to contact height below
    kin = ArmKinematics(spec.to_xml())
    q_home = np.array(UR5E_HOME_Q)
    T_home = kin.fk(q_home)
    bottom_z = T_home[2, 3] - 0.04  # payload face 40 mm below the flange, tool pointing down
    gap = 5e-4
    spec.body("box").pos = [T_home[0, 3], T_home[1, 3], bottom_z - gap - 0.02]
    m = spec.compile()
    data = _settle(m, q_home, n_steps=100)
    T = T_home.copy()
    T[2, 3] -= gap + press_m  # command press_m into the surface
    res = kin.ik(T, q_home)
    assert res.success
    q_target = np.asarray(res.q)
    box_geom = m.geom("box_geom").id
    fz, qvel = [], []
    force = np.zeros(6)
    for k in range(int(1.0 / DT)):
        alpha = min(1.0, (k + 1) / 50)  # 0.1 s ramp
        data.ctrl[:6] = q_home + alpha * (q_target - q_home)
        mujoco.mj_step(m, data)
        total = 0.0
        for c in range(data.ncon):
            if box_geom in (data.contact[c].geom1, data.contact[c].geom2):
                mujoco.mj_contactForce(m, data, c, force)
                total += force[0]
        fz.append(total)
        qvel.append(float(np.abs(data.qvel[:6]).max()))
    fz_arr = np.asarray(fz)
    tail = fz_arr[-250:]
    jump = float(np.abs(np.diff(tail)).max())
    print(
        f"\npressed {press_m * 1e3:.2f} mm into a stiff box: normal force {tail.mean():.2f} N "
        f"(range {np.ptp(tail):.3f} N over 0.5 s, largest step-to-step change {jump:.4f} N), "
        f"max |qdot| {max(qvel[-250:]):.1e} rad/s"
    )
    assert np.all(np.isfinite(fz_arr)) and fz_arr.max() < 5.0 * tail.mean()
    assert tail.mean() > 2.0
    assert jump < 0.005 * tail.mean()  # no chatter, no limit cycle
    assert max(qvel[-250:]) < 1e-3
