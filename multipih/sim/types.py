"""What flows in and out of the simulator: commands, observations, ground truth, outcomes."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np

from multipih._validate import as_vector, check_finite, check_nonneg
from multipih.exceptions import CommandError, ConfigError


def _vec6_command(name: str, value: object) -> np.ndarray:
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise CommandError(
            f"{name}: expected 6 numbers (dx, dy, dz, dα, dβ, dγ), got {value!r}"
        ) from None
    if arr.shape != (6,):
        raise CommandError(f"{name}: expected shape (6,), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise CommandError(f"{name}: expected finite values, got {arr.tolist()}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class PoseIncrement:
    """Increment of the commanded peg-frame pose for one control period.

    ``delta_pbar`` = (Δx, Δy, Δz [m], Δα, Δβ, Δγ [rad]) in the current commanded nominal peg
    frame {p̄}; the rotation is about {p̄}'s axes through O_p̄ (a rotation vector).
    ``tare=True`` also zeroes the F/T sensor before the period, as a cell does in free space
    (e.g. UR's ``zero_ftsensor()``): whatever it reads then becomes its zero.
    """

    delta_pbar: np.ndarray
    tare: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "delta_pbar", _vec6_command("delta_pbar", self.delta_pbar))
        if not isinstance(self.tare, bool):
            raise CommandError(f"tare: expected a bool, got {self.tare!r}")

    @classmethod
    def zero(cls) -> PoseIncrement:
        return cls(np.zeros(6))


@dataclass(frozen=True)
class PoseTarget:
    """An absolute target for the nominal peg frame {p̄} in the world (4x4)."""

    T_world_pbar: np.ndarray

    def __post_init__(self) -> None:
        try:
            T = np.array(self.T_world_pbar, dtype=float)
        except (TypeError, ValueError):
            raise CommandError(
                f"T_world_pbar: expected a 4x4 matrix, got {self.T_world_pbar!r}"
            ) from None
        if T.shape != (4, 4):
            raise CommandError(f"T_world_pbar: expected shape (4, 4), got {T.shape}")
        if not np.all(np.isfinite(T)):
            raise CommandError("T_world_pbar: expected finite values, got NaN or inf")
        R = T[:3, :3]
        if np.max(np.abs(R.T @ R - np.eye(3))) > 1e-6 or np.linalg.det(R) < 0:
            raise CommandError("T_world_pbar: expected a rotation in the upper-left 3x3 block")
        T.setflags(write=False)
        object.__setattr__(self, "T_world_pbar", T)


Command = PoseIncrement | PoseTarget


@dataclass(frozen=True)
class Observation:
    """What a real cell measures, and nothing else.

    Attributes:
        t_s: time since reset [s].
        wrench_pbar: wrist F/T reading, tared for the payload's weight: the wrench the environment
            exerts on the peg plate, expressed in the nominal peg frame {p̄} (from the CAD tool
            transform), moment about O_p̄ — (f_x, f_y, f_z [N], m_x, m_y, m_z [N·m]).
        T_world_flange: the flange pose from the robot's joint encoders.
        T_world_pbar: the nominal peg frame's pose (flange pose x CAD tool transform).
        q: drive joint positions [m or rad].
        qd: drive joint velocities.
    """

    t_s: float
    wrench_pbar: np.ndarray
    T_world_flange: np.ndarray
    T_world_pbar: np.ndarray
    q: np.ndarray
    qd: np.ndarray

    @property
    def force_pbar(self) -> np.ndarray:
        return self.wrench_pbar[:3]

    @property
    def torque_pbar(self) -> np.ndarray:
        return self.wrench_pbar[3:]


@dataclass(frozen=True)
class InitialDeviation:
    """The scene's unknowns at reset (ground truth), and where the robot starts.

    Attributes:
        grasp_tilt_rad: θ, the grasp error about Y_p through O_p [rad] (> 0 lifts the inner pegs).
        grasp_rot_x_rad: out-of-plane grasp error about X_p [rad].
        grasp_rot_z_rad: out-of-plane grasp error about Z_p [rad].
        hole_offset_h_m: hole frame position error, in the nominal {h} [m].
        hole_rot_h_rad: hole frame rotation error (rotation vector in {h}) [rad].
        start_h_m: start position of O_p̄ (the peg roots) in the nominal {h} [m]; ``None``
            puts the peg tips 20 mm above the hole plate, aligned.
        start_rot_h_rad: start orientation of {p̄} relative to the nominal {h} (rotation vector).
    """

    grasp_tilt_rad: float = 0.0
    grasp_rot_x_rad: float = 0.0
    grasp_rot_z_rad: float = 0.0
    hole_offset_h_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    hole_rot_h_rad: tuple[float, float, float] = (0.0, 0.0, 0.0)
    start_h_m: tuple[float, float, float] | None = None
    start_rot_h_rad: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for name in ("grasp_tilt_rad", "grasp_rot_x_rad", "grasp_rot_z_rad"):
            v = check_finite(name, getattr(self, name))
            if abs(v) > math.radians(80):
                raise ConfigError(f"{name}: expected |value| <= 80° (1.396 rad), got {v!r}")
        for name in ("hole_offset_h_m", "hole_rot_h_rad", "start_h_m", "start_rot_h_rad"):
            if getattr(self, name) is None:
                continue
            vec = as_vector(name, getattr(self, name), 3)
            object.__setattr__(self, name, tuple(float(x) for x in vec))


class OutcomeKind(enum.Enum):
    RUNNING = "running"
    SUCCESS = "success"
    TIMEOUT = "timeout"
    FORCE_LIMIT = "force_limit"
    UNSTABLE = "unstable"
    IK_FAILURE = "ik_failure"
    JOINT_LIMIT = "joint_limit"
    SENSOR_FAULT = "sensor_fault"
    ABORTED = "aborted"
    #: the controller declared the insertion complete but a peg was not at full depth
    FALSE_COMPLETION = "false_completion"


@dataclass(frozen=True)
class Outcome:
    """How an episode ended (or that it is still running), measured from the simulator state."""

    kind: OutcomeKind
    t_s: float
    message: str = ""

    @property
    def done(self) -> bool:
        return self.kind is not OutcomeKind.RUNNING

    @property
    def success(self) -> bool:
        return self.kind is OutcomeKind.SUCCESS


@dataclass(frozen=True)
class Contact:
    """One contact from the simulator (ground truth)."""

    geom1: str
    geom2: str
    pos_world_m: np.ndarray
    normal_world: np.ndarray
    force_world_n: np.ndarray
    dist_m: float


@dataclass(frozen=True)
class GroundTruth:
    """The simulator's truth, for scoring and scripted demonstrators only — never controllers.

    Attributes:
        t_s: time [s].
        deviation: the reset's initial deviation (true grasp angle, hole pose error).
        T_world_p: the true peg frame.
        T_world_h: the true hole frame.
        T_h_p: the true peg frame in the true hole frame.
        peg_depth_m: per peg, insertion depth of the tip below the hole's top face [m].
        peg_lateral_m: per peg, tip centre's distance from its hole's axis [m].
        max_penetration_m: deepest contact penetration now [m] (>= 0).
        wrench_true_pbar: the noise-free reading.
        contacts: every active contact.
    """

    t_s: float
    deviation: InitialDeviation
    T_world_p: np.ndarray
    T_world_h: np.ndarray
    T_h_p: np.ndarray
    peg_depth_m: np.ndarray
    peg_lateral_m: np.ndarray
    max_penetration_m: float
    wrench_true_pbar: np.ndarray
    contacts: tuple[Contact, ...] = field(default_factory=tuple)


@dataclass(frozen=True)
class StepTruth:
    """The part of :class:`GroundTruth` an episode recorder needs every step, cheaply
    (:meth:`Sim.step_truth`; the same numbers as ``ground_truth()``'s fields of the same names).

    Attributes:
        t_s: time [s].
        peg_depth_m: per peg, insertion depth of the tip below the hole's top face [m].
        T_h_p: the true peg frame in the true hole frame (4x4).
        wrench_true_pbar: the noise-free reading.
    """

    t_s: float
    peg_depth_m: np.ndarray
    T_h_p: np.ndarray
    wrench_true_pbar: np.ndarray


@dataclass(frozen=True)
class SimConfig:
    """Episode-level settings of the simulator.

    Attributes:
        control_period_s: one command per this period [s] (2 ms, as a UR e-series).
        time_limit_s: timeout [s].
        force_limit_n: the measured |force| that stops the episode [N].
        penetration_limit_m: contact penetration beyond which physics is called unstable [m].
        success_tolerance_m: a peg counts as in when its depth >= l - this [m].
        settle_s: time the robot holds its start pose before t = 0 (servo settling) [s].
        max_step_m, max_step_rad: the largest per-period command change accepted.
        cull_ring_contacts: before each step, switch off collision for hole-ring boxes that no
            peg can reach in that step (an exact separating-plane test: every box lies beyond
            its inner face's plane, and a peg whose support along the face normal stays short of
            the plane by more than the step's travel cannot touch it). Results are the same as
            without culling (tested); it only saves narrow-phase work.
        stop_on_success: end the episode when every peg is in (off for benchmarks of the
            seated state, and for a controller that declares the insertion complete itself:
            :meth:`Sim.declare_inserted` scores its claim; the first time every peg was in is
            :attr:`Sim.full_depth_t_s` either way).
    """

    control_period_s: float = 0.002
    time_limit_s: float = 60.0
    force_limit_n: float = 50.0
    penetration_limit_m: float = 2e-4
    success_tolerance_m: float = 2e-4
    settle_s: float = 0.1
    max_step_m: float = 0.002
    max_step_rad: float = 0.02
    cull_ring_contacts: bool = True
    stop_on_success: bool = True

    def __post_init__(self) -> None:
        for name in (
            "control_period_s",
            "time_limit_s",
            "force_limit_n",
            "penetration_limit_m",
            "success_tolerance_m",
            "max_step_m",
            "max_step_rad",
        ):
            v = check_finite(name, getattr(self, name))
            if v <= 0:
                raise ConfigError(f"{name}: expected a value > 0, got {v!r}")
        check_nonneg("settle_s", self.settle_s)
