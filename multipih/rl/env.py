"""Seed 004's insertion task as a gymnasium environment: :class:`InsertionEnv`.

The task as seed 004 defines it (its Sections 2.3–2.6 and 3.2):

- **an outer loop at 10 Hz** commanding seed 004's admittance controller (K = diag(1000, 1000,
  1000, 20, 20, 20), M = diag(3, 3, 3, 0.04, 0.04, 0.04), ζ = 2.8, the wrench error limited to
  5 N and 1 N·m, a 25 Hz low-pass on the F/T data; :func:`multipih.control.baseline.
  seed004_admittance`), which runs every 2 ms control period in between (50 periods a step);
- **the action** [Δx, Δy, Δz, Δθ_z] in [−1, 1]⁴, scaled to ±1 mm and ±0.5°: the move of the
  admittance's rest pose x_d in the peg frame {p̄} (aligned with the nominal hole frame: the
  part is held upright);
- **at most 50 steps** (then ``truncated``);
- **the reward** −tanh(α·d) per step, d the distance of the TCP (O_p̄, the peg roots) from its
  full-insertion pose (the true hole frame's origin); +10 and ``terminated`` when every peg is at
  full depth (the simulator's truth test); −2 and ``terminated`` when the rotation limit (15°
  about any axis of the nominal hole frame) is exceeded; the step reward and ``terminated`` when
  the TCP leaves the workspace (a cylinder of radius 7 mm about the nominal hole axis);
  ``terminated`` when the simulator ends the episode (its force limit, unstable physics, a sensor
  fault: ``info["outcome"]`` says which) with the reward ``fault_penalty`` (−2) **minus one for
  every step the episode had left** — the worst the remaining steps could have earned (each
  step's reward is above −1). Not in the paper, whose robot had no such stop; with a flat −2
  here, ending an episode on the force stop paid better than trying (every step's reward is
  negative), and a first SAC-Force run learned exactly that (docs/rl.md). α is not given in
  the paper: ``reward_alpha_per_m`` (default 300 m⁻¹: the reward halves 1.8 mm from the goal,
  −0.96 at the workspace's edge);
- **the start** 2 mm above the nominal assembly pose (the tips ``start_gap_m`` above the nominal
  top face), with the **training noise** of seed 004: the start moved by U(±2 mm) in x and y and
  turned by U(±2°) about the hole axis (``start_noise``); an evaluation passes the hole plate's
  true pose instead (``reset(options={"hole_pose": InitialDeviation(...)})``, seed 004's
  scenarios) and no start noise.

Observations (``observation``):

- ``"force"`` (SAC-Force): the F/T reading averaged over the step's 50 periods, divided by
  (5, 5, 5, 1, 1, 1) N / N·m (the admittance's wrench limits) and clipped to ±10;
- ``"stereo"`` (SAC-SV): two 128×128 RGB images from two cameras on the tool
  (:class:`multipih.rl.cameras.ToolCameras`), a dict ``{"cam0", "cam1"}`` of channel-first
  uint8 arrays.

The agent sees nothing else: no pose, no truth. The reward and the success test use the truth
(the simulator's scoring), as seed 004's training used the known assembly pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

from multipih._validate import check_positive, check_range
from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.control.baseline import seed004_admittance
from multipih.exceptions import ConfigError
from multipih.geometry import PegHoleSet, load_set
from multipih.geometry.transforms import so3_log
from multipih.model import SceneConfig
from multipih.sim import InitialDeviation, PoseIncrement, SensorConfig, Sim, SimConfig

OBSERVATIONS = ("force", "stereo")
#: what ending an episode early costs (``InsertionEnvConfig.exit_rule``)
EXIT_RULES = ("paper", "penalty")
#: the scale of the force observation: the admittance's wrench limits [N, N·m]
FORCE_SCALE = np.array([5.0, 5.0, 5.0, 1.0, 1.0, 1.0])


@dataclass(frozen=True)
class InsertionEnvConfig:
    """Seed 004's task (see the module docstring).

    Attributes:
        set_name: the peg-hole set (a packaged name or a spec .toml path).
        observation: ``"force"`` (SAC-Force) or ``"stereo"`` (SAC-SV).
        drive: the robot drive (``"ur5e"``; ``"wrist"`` for fast tests).
        step_s: the outer loop's period [s] (seed 004: 10 Hz).
        max_steps: the steps of an episode at most (seed 004: 50).
        max_move_m, max_turn_rad: the action's range per step (seed 004: 1 mm, 0.5°).
        workspace_radius_m: the cylinder about the nominal hole axis (seed 004: 7 mm).
        exit_rule: what leaving the workspace and the rotation limit cost: ``"paper"`` (seed
            004: the step's reward, and −2) or ``"penalty"`` (either as a force stop:
            ``fault_penalty`` and −1 for every step left). With seed 004's rules ending early
            is the cheapest way out of a run of negative rewards, and SAC-Force runs that never
            found an insertion learned to leave the workspace, then to turn into the rotation
            limit (docs/rl.md); ``"penalty"`` is our deviation, named so.
        rotation_limit_rad: about any axis of the nominal hole frame (seed 004: 15°).
        rotation_penalty: the reward when the rotation limit ends the episode (seed 004: −2).
        fault_penalty: the reward when the simulator ends it short of success (force limit,
            unstable physics, a sensor fault; not in seed 004), to which −1 per step left is
            added (:meth:`InsertionEnv.fault_reward`).
        success_reward: the reward at full insertion (seed 004: 10).
        reward_alpha_per_m: α of −tanh(α·d) [1/m] (not given in the paper; our choice).
        start_gap_m: the tips above the nominal top face at the start [m] (seed 004: 2 mm).
        start_noise_m, start_noise_rad: the training noise of the start, U(±·) in x and y and
            about the hole axis (seed 004: 2 mm, 2°); 0 for none.
        filter_cutoff_hz: the F/T low-pass ahead of the admittance (seed 004: 25 Hz).
        admittance: the inner loop's law (seed 004's).
        image_size: the cameras' square image side [px] (seed 004: 128).
        sim_time_limit_s: the simulator's own backstop [s] (above the episode's 5 s).
    """

    set_name: str = "THT4"
    observation: str = "force"
    drive: str = "ur5e"
    step_s: float = 0.1
    max_steps: int = 50
    max_move_m: float = 0.001
    max_turn_rad: float = math.radians(0.5)
    workspace_radius_m: float = 0.007
    exit_rule: str = "paper"
    rotation_limit_rad: float = math.radians(15.0)
    rotation_penalty: float = -2.0
    fault_penalty: float = -2.0
    success_reward: float = 10.0
    reward_alpha_per_m: float = 300.0
    start_gap_m: float = 0.002
    start_noise_m: float = 0.002
    start_noise_rad: float = math.radians(2.0)
    filter_cutoff_hz: float = 25.0
    admittance: AdmittanceConfig = field(default_factory=seed004_admittance)
    image_size: int = 128
    sim_time_limit_s: float = 30.0

    def __post_init__(self) -> None:
        if not isinstance(self.set_name, str) or not self.set_name:
            raise ConfigError(f"set_name: expected a set name or path, got {self.set_name!r}")
        if self.observation not in OBSERVATIONS:
            raise ConfigError(
                f"observation: expected one of {list(OBSERVATIONS)}, got {self.observation!r}"
            )
        if not isinstance(self.admittance, AdmittanceConfig):
            raise ConfigError(
                f"admittance: expected AdmittanceConfig, got {type(self.admittance).__name__}"
            )
        dt = self.admittance.dt_s
        check_range("step_s", self.step_s, dt, 10.0)
        if abs(self.step_s / dt - round(self.step_s / dt)) > 1e-9:
            raise ConfigError(
                f"step_s: expected a multiple of the control period {dt} s, got {self.step_s!r}"
            )
        if not isinstance(self.max_steps, int) or isinstance(self.max_steps, bool):
            raise ConfigError(f"max_steps: expected an int, got {self.max_steps!r}")
        check_range("max_steps", self.max_steps, 1, 100_000)
        check_range("max_move_m", self.max_move_m, 0.0, 0.01, lo_open=True)
        check_range("max_turn_rad", self.max_turn_rad, 0.0, 0.2, lo_open=True)
        check_positive("workspace_radius_m", self.workspace_radius_m)
        if self.exit_rule not in EXIT_RULES:
            raise ConfigError(
                f"exit_rule: expected one of {list(EXIT_RULES)}, got {self.exit_rule!r}"
            )
        check_range("rotation_limit_rad", self.rotation_limit_rad, 0.0, math.pi, lo_open=True)
        check_range("rotation_penalty", self.rotation_penalty, -1e6, 0.0)
        check_range("fault_penalty", self.fault_penalty, -1e6, 0.0)
        check_positive("success_reward", self.success_reward)
        check_positive("reward_alpha_per_m", self.reward_alpha_per_m)
        check_range("start_gap_m", self.start_gap_m, 0.0, 0.05)
        check_range("start_noise_m", self.start_noise_m, 0.0, 0.5 * self.workspace_radius_m)
        check_range("start_noise_rad", self.start_noise_rad, 0.0, 0.5 * self.rotation_limit_rad)
        check_range("filter_cutoff_hz", self.filter_cutoff_hz, 0.0, 0.5 / dt, lo_open=True)
        if not isinstance(self.image_size, int) or isinstance(self.image_size, bool):
            raise ConfigError(f"image_size: expected an int, got {self.image_size!r}")
        check_range("image_size", self.image_size, 16, 1024)
        episode_s = self.max_steps * self.step_s
        if self.sim_time_limit_s <= episode_s:
            raise ConfigError(
                f"sim_time_limit_s: expected more than the episode's {episode_s:g} s, "
                f"got {self.sim_time_limit_s!r}"
            )

    @property
    def periods_per_step(self) -> int:
        return round(self.step_s / self.admittance.dt_s)


class InsertionEnv(gym.Env):  # type: ignore[misc]
    """Seed 004's insertion task over :class:`~multipih.sim.Sim` (see the module docstring).

    ``reset(seed=..., options={"hole_pose": InitialDeviation, "start_noise": bool})``: the hole
    plate's true offset and rotation (default nominal) and whether the start is perturbed
    (default: yes without a ``hole_pose``, no with one — training vs evaluation). ``info`` has
    ``outcome`` ("running", "success", "workspace", "rotation_limit", "time_limit" or the
    simulator's outcome kind), ``distance_m``, ``t_s``.
    """

    metadata = {"render_modes": []}  # noqa: RUF012 (gymnasium declares it per instance)

    def __init__(self, config: InsertionEnvConfig | None = None, *, sim: Sim | None = None):
        super().__init__()
        self.config = config or InsertionEnvConfig()
        if not isinstance(self.config, InsertionEnvConfig):
            raise ConfigError(
                f"config: expected InsertionEnvConfig, got {type(self.config).__name__}"
            )
        c = self.config
        spec: PegHoleSet = load_set(c.set_name) if sim is None else sim.peg_set
        self.sim = sim or Sim(
            spec,
            SceneConfig(drive=c.drive),
            SimConfig(time_limit_s=c.sim_time_limit_s, stop_on_success=True),
            SensorConfig(),
        )
        if abs(self.sim.dt_s - c.admittance.dt_s) > 1e-12:
            raise ConfigError(
                f"admittance.dt_s: expected the simulator's control period {self.sim.dt_s}, "
                f"got {c.admittance.dt_s!r}"
            )
        self.peg_set = spec
        self._T_h_world = np.linalg.inv(self.sim.info.T_world_h)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(4,), dtype=np.float32)
        self._cameras: Any = None
        if c.observation == "force":
            self.observation_space = gym.spaces.Box(-10.0, 10.0, shape=(6,), dtype=np.float32)
        else:
            n = c.image_size
            img = gym.spaces.Box(0, 255, shape=(3, n, n), dtype=np.uint8)
            self.observation_space = gym.spaces.Dict({"cam0": img, "cam1": img})
        self._adm = AdmittanceController(c.admittance)
        self._alpha_f = 1.0 - math.exp(-2.0 * math.pi * c.filter_cutoff_hz * c.admittance.dt_s)
        self._w_f = np.zeros(6)
        self._x_rest = np.zeros(6)
        self._obs: Any = None
        self._steps = 0
        self._T_goal_h = np.eye(4)

    # -- gymnasium API -----------------------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        super().reset(seed=seed)
        c = self.config
        opts = dict(options or {})
        unknown = set(opts) - {"hole_pose", "start_noise"}
        if unknown:
            raise ConfigError(
                f"options: expected keys among ['hole_pose', 'start_noise'], got {sorted(unknown)}"
            )
        hole = opts.get("hole_pose")
        if hole is not None and not isinstance(hole, InitialDeviation):
            raise ConfigError(f"hole_pose: expected an InitialDeviation, got {type(hole).__name__}")
        noise = bool(opts.get("start_noise", hole is None))
        rng = self.np_random
        dx, dy, dpsi = 0.0, 0.0, 0.0
        if noise:
            dx, dy = (float(v) for v in rng.uniform(-c.start_noise_m, c.start_noise_m, 2))
            dpsi = float(rng.uniform(-c.start_noise_rad, c.start_noise_rad))
        truth = InitialDeviation(
            hole_offset_h_m=(0.0, 0.0, 0.0) if hole is None else hole.hole_offset_h_m,
            hole_rot_h_rad=(0.0, 0.0, 0.0) if hole is None else hole.hole_rot_h_rad,
            start_h_m=(dx, dy, self.peg_set.peg_length_m + c.start_gap_m),
            start_rot_h_rad=(0.0, 0.0, dpsi),
        )
        sim_seed = int(rng.integers(0, 2**31 - 1))
        obs = self.sim.reset(sim_seed, truth)
        self._adm.reset(obs)
        self._x_rest = np.zeros(6)
        self._w_f = np.array(obs.wrench_pbar, dtype=float)
        self._obs = obs
        self._steps = 0
        # the full-insertion pose of O_p̄: the true hole frame's origin (in the nominal {h})
        gt = self.sim.ground_truth()
        self._T_goal_h = self._T_h_world @ gt.T_world_h
        w_mean = np.array(obs.wrench_pbar, dtype=float)
        return self._observation(w_mean), self._info("running")

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        c = self.config
        if self._obs is None:
            raise ConfigError("step: call reset() first")
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != (4,) or not np.all(np.isfinite(a)):
            raise ConfigError(f"action: expected 4 finite numbers, got {np.asarray(action)!r}")
        a = np.clip(a, -1.0, 1.0)
        self._x_rest[:3] += a[:3] * c.max_move_m
        self._x_rest[5] += a[3] * c.max_turn_rad
        self._adm.set_rest(self._x_rest)
        w_sum = np.zeros(6)
        n = 0
        obs = self._obs
        for _ in range(c.periods_per_step):
            if self.sim.done:
                break
            w = np.asarray(obs.wrench_pbar, dtype=float)
            if np.all(np.isfinite(w)):
                self._w_f += self._alpha_f * (w - self._w_f)
                w_sum += w
                n += 1
            v = self._adm.velocity(self._w_f)
            obs = self.sim.step(PoseIncrement(v * c.admittance.dt_s))
        self._obs = obs
        self._steps += 1
        w_mean = w_sum / max(n, 1)
        d = self._distance_m(obs)
        reward = -math.tanh(c.reward_alpha_per_m * d)
        terminated, truncated, outcome = False, False, "running"
        out = self.sim.outcome
        if self.sim.done:
            terminated = True
            outcome = out.kind.value
            reward = c.success_reward if out.success else self.fault_reward(self._steps)
        elif self._rotation_rad(obs) > c.rotation_limit_rad:
            terminated, outcome, reward = True, "rotation_limit", c.rotation_penalty
            if c.exit_rule == "penalty":
                reward = self.fault_reward(self._steps)
        elif self._radius_m(obs) > c.workspace_radius_m:
            terminated, outcome = True, "workspace"
            if c.exit_rule == "penalty":
                reward = self.fault_reward(self._steps)
        elif self._steps >= c.max_steps:
            truncated, outcome = True, "time_limit"
        if (terminated or truncated) and not self.sim.done:
            self.sim.abort(f"rl: {outcome}")
        info = self._info(outcome)
        info["distance_m"] = d
        return self._observation(w_mean), float(reward), terminated, truncated, info

    def fault_reward(self, steps_taken: int) -> float:
        """The reward when the simulator stops the episode after ``steps_taken`` steps:
        ``fault_penalty`` plus −1 for each of the steps left, so that no stop pays better than
        carrying on (a step's reward −tanh(α·d) is above −1)."""
        c = self.config
        return c.fault_penalty - float(max(c.max_steps - steps_taken, 0))

    def close(self) -> None:
        if self._cameras is not None:
            self._cameras.close()
            self._cameras = None

    # -- internals ---------------------------------------------------------------------------

    def _p_h(self, obs: Any) -> np.ndarray:
        """O_p̄ (the TCP) in the nominal hole frame [m]."""
        p = np.asarray(obs.T_world_pbar)[:, 3]
        return (self._T_h_world @ p)[:3]

    def _distance_m(self, obs: Any) -> float:
        return float(np.linalg.norm(self._p_h(obs) - self._T_goal_h[:3, 3]))

    def _radius_m(self, obs: Any) -> float:
        return float(np.hypot(*self._p_h(obs)[:2]))

    def _rotation_rad(self, obs: Any) -> float:
        R = self._T_h_world[:3, :3] @ np.asarray(obs.T_world_pbar)[:3, :3]
        return float(np.max(np.abs(so3_log(R))))

    def _observation(self, w_mean: np.ndarray) -> Any:
        if self.config.observation == "force":
            return np.clip(w_mean / FORCE_SCALE, -10.0, 10.0).astype(np.float32)
        if self._cameras is None:
            from multipih.rl.cameras import ToolCameras

            self._cameras = ToolCameras(self.sim, self.config.image_size)
        cam0, cam1 = self._cameras.render(self._obs.T_world_pbar)
        return {"cam0": cam0, "cam1": cam1}

    def _info(self, outcome: str) -> dict[str, Any]:
        return {"outcome": outcome, "t_s": float(self.sim.time_s), "steps": self._steps}
