"""The stage-3 insertion controller (the paper's Algorithm 1, method E) and its baselines A–D.

Per control period, in the nominal peg frame {p̄}:

- z: PD force control holding the reading f_z at ``force_z_n`` (5 N):
  v_z = −(k_p e + k_d ė), e = f_z,des − f_z (too little push → move down), with a guarded
  approach, a faster slide once the pegs are in their holes, and a slower end (see the config).
- x, y, α, γ: impedance (admittance, :class:`~multipih.control.AdmittanceController`) with the
  wanted wrench 0 — f_x near 0 in the equivalent plane, large inertia and damping out of it.
- β (about Y_p̄): switched per step between that impedance (IMC) and the regressor's ω_y:

  ======  =============================================================
  method  β branch
  ======  =============================================================
  A       IMC only
  B       GMR expectation ω_y = E[ω_y | f_x, f_z, m_y] (Eq. 12)
  C       a draw from the conditional mixture P(ω_y | f_x, f_z, m_y)
  D       GMR and IMC alternating, one step each
  E       s_p = Σ_{k∈S} h_k vs Q ~ U(0, 1): GMR if s_p < Q, else IMC
  ======  =============================================================

The five methods are one class with one frozen :class:`InsertionConfig`; only ``method``
differs. Q is drawn every step from the config's seeded generator for every method (so the
streams stay aligned; method C also draws its samples from it), and the regressor is evaluated
every step whenever one is given (so s_p is logged, and timed, for every method).

**Rotation pivot.** Rotations are commanded about ``pivot_pbar_m`` (default: the origin O_p̄;
the experiments put it at the peg tips' centroid, see ``docs/stage3.md``), by adding the
translation c × δr to every rotation increment δr. The impedance sees the moment about the same
point, m_c = m − c × f. The regressor's input is the raw reading (f_x, f_z, m_y about O_p̄), as
recorded in the demonstrations.

The controller depends on no learner: the regressor is anything with
``predict(x) -> (y, h)`` (and ``sample_conditional(x, rng)`` for method C); S is a sequence of
component indices.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from multipih._validate import as_vector, check_finite, check_nonneg, check_positive
from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.control.base import Controller
from multipih.exceptions import ConfigError
from multipih.sim.types import Observation, PoseIncrement

__all__ = [
    "BRANCH_GMR",
    "BRANCH_IMC",
    "BRANCH_SAMPLE",
    "BRANCH_TEACHER",
    "METHODS",
    "InsertionConfig",
    "InsertionController",
    "InsertionLog",
    "Regressor",
]

METHODS = ("A", "B", "C", "D", "E")
"""The paper's methods: A impedance only, B GMR, C GMM sample, D alternation, E proposed."""

BRANCH_IMC = 0
"""Branch code: β by impedance."""
BRANCH_GMR = 1
"""Branch code: β from the GMR expectation."""
BRANCH_SAMPLE = 2
"""Branch code: β from a conditional-mixture sample (method C)."""
BRANCH_TEACHER = 3
"""Branch code: β given from outside (a demonstrator), ``step_with_omega``."""
BRANCH_HOLD = 4
"""Branch code: free space before the first contact, only the approach moves
(``InsertionConfig.hold_until_contact``)."""


class Regressor(Protocol):
    """What the controller needs from a learner (e.g. ``multipih.learning.GMR``)."""

    def predict(self, x_in: Any) -> tuple[np.ndarray, np.ndarray]:
        """(E[ω_y | x], responsibilities h) for one input x = (f_x, f_z, m_y)."""
        ...


def _default_impedance() -> AdmittanceConfig:
    # x: compliant in the equivalent plane (4 mm/s per N); y, α, γ: large inertia and damping;
    # β (IMC branch): a damper on the moment about the pivot; z is not used (PD force control).
    # D_x = 250, D_y = 1000 (were 500, 3000): with the stiffer x, y the methods that turn by the
    # GMR often ended flat on the bores' edges 0.05 mm off the holes (docs/stage3.md).
    return AdmittanceConfig(
        mass=(3.0, 10.0, 3.0, 0.1, 0.04, 0.1),
        stiffness=0.0,
        damping=(250.0, 1000.0, 1000.0, 10.0, 5.0, 10.0),
        max_vel=(0.005, 0.002, 0.005, 0.02, 0.05, 0.02),
        max_wrench_error=(20.0, 20.0, 20.0, 1.0, 1.0, 1.0),
    )


@dataclass(frozen=True)
class InsertionConfig:
    """Parameters of Algorithm 1 (one config per method; nothing else differs).

    Attributes:
        method: "A" | "B" | "C" | "D" | "E" (see the module docstring).
        seed: seed of the generator that draws Q(t) (and method C's samples).
        force_z_n: wanted reading f_z (the insertion force) [N].
        kp_z: PD proportional gain on the f_z error [m/(s·N)].
        kd_z: PD derivative gain on the low-passed rate of the f_z error [m/N].
        kd_tau_s: time constant of that low-pass [s] (an unfiltered derivative of a reading
            against a stiff contact makes a period-2 limit cycle).
        max_vz: speed limit along z [m/s].
        approach_vz: downward speed limit until the press is reached (``load_hold_s``)
            (a guarded move: a stiff arm meeting the plate at ``max_vz`` makes an impact spike,
            and at 2 mm/s a Q3 tip tilted by 9° wedged at a bore's edge with 60 N) [m/s].
        contact_force_n: the reading f_z that counts as the first contact [N].
        load_hold_s: the press counts as reached (ending the guarded approach) once the reading
            has met ``force_z_n`` within one unbroken contact (f_z >= ``contact_force_n``) that
            has lasted this long: an impact spike at the touch, after which the contact is lost,
            is not a press (measured, Q3 seed 004 ±7°: a 6 ms spike to 4.7 N as a tilted tip met
            a chamfer ended the guard, the command then chased 5 N at ``max_vz`` into repeated
            impacts and saturated the sensor 150 ms later); 0: the first reading at
            ``force_z_n`` [s].
        slide_vz: downward speed limit once the command has gone ``slide_after_m`` below the
            first-contact height (or below the start without contact, when ``contact_within_m``
            is set) — the pegs are then in their holes and slide [m/s].
        slide_after_m: that depth of the command [m].
        contact_within_m: where the start is known to be close above the hole plate (Table III's
            start: 0.5 mm), the depth below the start within which the first contact is
            expected: a first contact deeper than this came in the holes (Q2's loose pegs often
            fall 16 mm before they rub) and the stroke's zones stay counted from the start, and
            without any contact the pegs are taken to be in their holes (the slide zone) once the
            command is this far below the start. ``None`` (the default): the zones count from
            the first contact, wherever it comes, and the descent stays guarded until then. The
            strategy sets it from its return gap [m].
        slide_until_m: below this depth of the command (from the first contact) the speed limit
            is ``max_vz`` again, so that the plate does not reach the hole plate's top at
            ``slide_vz`` (set from CAD: l − 4 mm); ``None`` for no such limit [m].
        finish_after_m: below this depth of the command (from the first contact) the downward
            speed limit is ``finish_vz``: the peg plate meets the hole plate's top at the end of
            the stroke, a stiff plate-on-plate contact (set from CAD: l − 2 mm; at 5 mm/s a plate
            tilted by 0.5° met it with 51 N on Q2); ``None`` for no such zone [m].
        finish_vz: that speed limit [m/s].
        impedance: admittance of x, y, α, β (IMC branch), γ; its z entry is unused.
        max_omega_y: limit on the regressor's |ω_y| [rad/s].
        press_out_n: from the first contact until the command is ``press_out_until_m`` below
            it, the x impedance tracks f_x = −press_out_n instead of 0: it pushes the plate
            outward (+X), so a tip whose high edge rests on the inward rim slides off it and the
            pegs reach the two-point contact of the constrained state (0 = the paper) [N].
        press_out_until_m: that depth of the command [m].
        press_out_imc: β by impedance while the outward press is on (the demonstrations that
            taught the regressor had no such press: its f_x input is off by the press then).
        hold_until_contact: until the first contact (``|f| >= contact_force_n``, or the pegs
            fell in untouched, see ``contact_within_m``) only z moves: x, y and the rotations
            hold and the impedance and the regressor wait (a demonstrator's own turn,
            ``step_with_omega``, still turns: a person in ``multipih teach`` turns at will).
            In free space the F/T reads noise, which an impedance without stiffness integrates
            into a drift (measured, Table III Q1 trial 32 at fe02273: 1.0 mm sideways over the
            7 mm approach from a start that clears a 10° tilt — the pegs then landed beside
            their 0.5 mm chamfers); the scripted teacher also holds its turn until the touch.
            ``False``: the impedance acts from the start (before the ninth session).
        guard_lost_contact: at the entry (the command at most ``slide_after_m`` below the first
            contact), once the press was reached, a reading under ``contact_force_n`` guards the
            descent at ``approach_vz`` again until the next contact: a tilted plate whose tips
            slip off a rim edge or out of a chamfer loses the contact, and the force loop then
            chased 5 N at ``max_vz`` into the next edge (measured, Table III at eff151e: Q1
            trial 30 at 9.1°, Q1 trial 15 at −8.2°, Q3 trial 17 at −7.5° — the reading fell to
            0 N, 40 ms later 57–62 N and a force-limit stop). ``False``: only the first
            approach is guarded (before the tenth session).
        pivot_pbar_m: the rotation pivot in {p̄} [m].
        dt_s: control period [s].
        log_capacity: steps the log holds (longer episodes keep the first ones).
    """

    method: str = "E"
    seed: int = 0
    force_z_n: float = 5.0
    kp_z: float = 2e-3
    kd_z: float = 2e-5
    kd_tau_s: float = 0.05
    max_vz: float = 0.005
    approach_vz: float = 0.001
    contact_force_n: float = 1.0
    load_hold_s: float = 0.05
    slide_vz: float = 0.015
    slide_after_m: float = 0.003
    contact_within_m: float | None = None
    slide_until_m: float | None = None
    finish_after_m: float | None = None
    finish_vz: float = 0.002
    impedance: AdmittanceConfig = field(default_factory=_default_impedance)
    max_omega_y: float = 0.05
    press_out_n: float = 0.0
    press_out_until_m: float = 0.002
    press_out_imc: bool = True
    hold_until_contact: bool = True
    guard_lost_contact: bool = True
    pivot_pbar_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    dt_s: float = 0.002
    log_capacity: int = 60_000

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ConfigError(f"method: expected one of {list(METHODS)}, got {self.method!r}")
        if not isinstance(self.seed, (int, np.integer)) or isinstance(self.seed, bool):
            raise ConfigError(f"seed: expected an int, got {self.seed!r}")
        if self.seed < 0:
            raise ConfigError(f"seed: expected an int >= 0, got {self.seed!r}")
        check_finite("force_z_n", self.force_z_n)
        check_positive("kp_z", self.kp_z)
        check_nonneg("kd_z", self.kd_z)
        check_positive("kd_tau_s", self.kd_tau_s)
        check_positive("max_vz", self.max_vz)
        check_positive("approach_vz", self.approach_vz)
        check_positive("contact_force_n", self.contact_force_n)
        check_nonneg("load_hold_s", self.load_hold_s)
        check_positive("slide_vz", self.slide_vz)
        check_positive("slide_after_m", self.slide_after_m)
        if self.contact_within_m is not None:
            check_positive("contact_within_m", self.contact_within_m)
        if self.slide_until_m is not None:
            check_positive("slide_until_m", self.slide_until_m)
        if self.finish_after_m is not None:
            check_positive("finish_after_m", self.finish_after_m)
        check_positive("finish_vz", self.finish_vz)
        check_positive("max_omega_y", self.max_omega_y)
        check_nonneg("press_out_n", self.press_out_n)
        check_positive("press_out_until_m", self.press_out_until_m)
        if not isinstance(self.press_out_imc, bool):
            raise ConfigError(f"press_out_imc: expected a bool, got {self.press_out_imc!r}")
        if not isinstance(self.hold_until_contact, bool):
            raise ConfigError(
                f"hold_until_contact: expected a bool, got {self.hold_until_contact!r}"
            )
        if not isinstance(self.guard_lost_contact, bool):
            raise ConfigError(
                f"guard_lost_contact: expected a bool, got {self.guard_lost_contact!r}"
            )
        check_positive("dt_s", self.dt_s)
        if not isinstance(self.impedance, AdmittanceConfig):
            raise ConfigError(
                f"impedance: expected an AdmittanceConfig, got {type(self.impedance).__name__}"
            )
        if abs(self.impedance.dt_s - self.dt_s) > 1e-12:
            raise ConfigError(
                f"impedance.dt_s: expected the controller's dt_s {self.dt_s}, "
                f"got {self.impedance.dt_s}"
            )
        piv = as_vector("pivot_pbar_m", self.pivot_pbar_m, 3)
        if np.max(np.abs(piv)) > 1.0:
            raise ConfigError(f"pivot_pbar_m: expected |entries| <= 1 m, got {piv.tolist()}")
        object.__setattr__(self, "pivot_pbar_m", tuple(float(v) for v in piv))
        if (
            not isinstance(self.log_capacity, (int, np.integer))
            or isinstance(self.log_capacity, bool)
            or self.log_capacity < 1
        ):
            raise ConfigError(f"log_capacity: expected an int >= 1, got {self.log_capacity!r}")

    @property
    def needs_regressor(self) -> bool:
        """Whether the β branch can use the regressor (every method but A)."""
        return self.method != "A"


@dataclass(frozen=True)
class InsertionLog:
    """Per-step record of one episode (copies).

    Attributes:
        t_s: observation time of each step [s].
        s_p: Σ_{k∈S} h_k (NaN without a regressor).
        q: the draw Q(t) ~ U(0, 1).
        branch: BRANCH_IMC / BRANCH_GMR / BRANCH_SAMPLE / BRANCH_TEACHER per step.
        omega_y: the commanded rotation rate about Y_p̄ [rad/s].
        wrench: the reading (f_x, f_z, m_y) used [N, N·m].
    """

    t_s: np.ndarray
    s_p: np.ndarray
    q: np.ndarray
    branch: np.ndarray
    omega_y: np.ndarray
    wrench: np.ndarray

    @property
    def n_steps(self) -> int:
        return int(self.t_s.shape[0])

    def branch_fraction(self, code: int) -> float:
        """Fraction of steps that ran the given branch (NaN for an empty log)."""
        n = self.n_steps
        return float(np.count_nonzero(self.branch == code)) / n if n else float("nan")


class InsertionController(Controller):
    """Algorithm 1: PD force on z, impedance on x, y, α, γ, β switched between IMC and GMR.

    Args:
        config: The method and its parameters.
        regressor: Anything with ``predict(x) -> (y, h)`` (and ``sample_conditional(x, rng)``
            for method C); required for methods B–E, optional for A (then s_p is logged).
        S: Indices of the compliant components (required with a regressor).

    Raises:
        ConfigError: If a needed regressor, S or ``sample_conditional`` is missing.
    """

    def __init__(
        self,
        config: InsertionConfig | None = None,
        regressor: Regressor | None = None,
        S: Sequence[int] | np.ndarray | None = None,
    ) -> None:
        cfg = config or InsertionConfig()
        self.config = cfg
        if cfg.needs_regressor and regressor is None:
            raise ConfigError(f"regressor: method {cfg.method} needs a regressor, got None")
        if regressor is not None and not callable(getattr(regressor, "predict", None)):
            raise ConfigError(
                f"regressor: expected an object with predict(x) -> (y, h), "
                f"got {type(regressor).__name__}"
            )
        if cfg.method == "C" and not callable(getattr(regressor, "sample_conditional", None)):
            raise ConfigError(
                "regressor: method C needs sample_conditional(x, rng), "
                f"{type(regressor).__name__} has none"
            )
        self.regressor = regressor
        self._mask: np.ndarray | None = None
        if regressor is not None:
            if S is None:
                raise ConfigError("S: expected the compliant component indices, got None")
            idx = np.asarray(S)
            if idx.ndim != 1 or (idx.size and idx.dtype.kind not in "iu"):
                raise ConfigError(f"S: expected a 1-D sequence of component indices, got {S!r}")
            self._S = idx.astype(np.intp)
        else:
            self._S = np.zeros(0, dtype=np.intp)
        self._imp = AdmittanceController(cfg.impedance)
        self._c = np.array(cfg.pivot_pbar_m, dtype=float)
        self._dt = cfg.dt_s
        self._x_in = np.zeros(3)
        self._w = np.zeros(6)
        self._delta = np.zeros(6)
        self._v_hold = np.zeros(6)  # the impedance's "velocity" while holding
        cap = cfg.log_capacity
        self._log_t = np.zeros(cap)
        self._log_sp = np.zeros(cap)
        self._log_q = np.zeros(cap)
        self._log_branch = np.zeros(cap, dtype=np.int8)
        self._log_omega = np.zeros(cap)
        self._log_w = np.zeros((cap, 3))
        self._rng = np.random.default_rng(cfg.seed)
        self._n = 0
        self._k = 0
        self._e_prev = math.nan
        self._de = 0.0
        self._touched = False
        self._released = not cfg.hold_until_contact  # x, y, rotations move (see the config)
        self._loaded = False  # the press has been reached (see load_hold_s)
        self._t_in_contact = 0.0  # how long f_z has stayed >= contact_force_n [s]
        self._met_press = False  # ... and whether it met force_z_n in that time
        self._last_omega = 0.0
        self._z_travel = 0.0  # commanded z since reset [m]
        self._z_contact = 0.0  # ... at the first contact (0 until then)
        self._backoff_left_m = 0.0  # lift still to do (back_off) [m]
        self._a_d = min(1.0, cfg.dt_s / cfg.kd_tau_s)

    # -- Controller API ----------------------------------------------------------------------

    def reset(self, obs: Observation) -> None:
        """Start an episode: fresh generator (from the seed), impedance state and log."""
        self._imp.reset(obs)
        self._rng = np.random.default_rng(self.config.seed)
        self._n = 0
        self._k = 0
        self._e_prev = math.nan
        self._de = 0.0
        self._touched = False
        self._released = not self.config.hold_until_contact
        self._loaded = False
        self._t_in_contact = 0.0
        self._met_press = False
        self._last_omega = 0.0
        self._z_travel = 0.0
        self._z_contact = 0.0
        self._backoff_left_m = 0.0

    def back_off(self, lift_m: float) -> None:
        """Lift the plate by ``lift_m`` along z at ``approach_vz`` (x, y and the rotations
        held), then come down again as from a first approach: guarded at ``approach_vz`` until
        the press is held again (jam detection, :mod:`multipih.monitoring.jam`). The stroke's
        zones keep counting from the first contact.

        Raises:
            ConfigError: a lift that is not a finite value > 0.
        """
        self._backoff_left_m = check_positive("lift_m", lift_m)

    @property
    def backing_off(self) -> bool:
        """Whether a back-off lift is under way."""
        return self._backoff_left_m > 0.0

    def step(self, obs: Observation) -> PoseIncrement:
        """One period of Algorithm 1."""
        if self._backoff_left_m > 0.0:
            return self._backoff_step(obs)
        return self._step(obs, None)

    def _backoff_step(self, obs: Observation) -> PoseIncrement:
        cfg = self.config
        dz = min(cfg.approach_vz * cfg.dt_s, self._backoff_left_m)
        self._backoff_left_m -= dz
        if self._backoff_left_m <= 1e-12:
            self._backoff_left_m = 0.0
            # down again as at the first approach: guarded until the press is held
            self._loaded = False
            self._t_in_contact = 0.0
            self._met_press = False
            self._e_prev = math.nan
            self._de = 0.0
        self._z_travel += dz
        self._last_omega = 0.0
        w = obs.wrench_pbar
        self._log(
            obs.t_s, math.nan, math.nan, BRANCH_HOLD, 0.0, float(w[0]), float(w[2]), float(w[4])
        )
        d = np.zeros(6)
        d[2] = dz
        return PoseIncrement(d)

    def step_with_omega(self, obs: Observation, omega_y: float) -> PoseIncrement:
        """One period with β's rate given from outside (a demonstrator); the rest as in ``step``."""
        return self._step(obs, float(omega_y))

    # -- internals ---------------------------------------------------------------------------

    def _mask_for(self, k: int) -> np.ndarray:
        if self._mask is None or self._mask.shape[0] != k:
            if self._S.size and (self._S.min() < 0 or self._S.max() >= k):
                raise ConfigError(f"S: expected indices in [0, {k - 1}], got {self._S.tolist()}")
            m = np.zeros(k)
            m[self._S] = 1.0
            self._mask = m
        return self._mask

    def _step(self, obs: Observation, omega_teacher: float | None) -> PoseIncrement:
        cfg = self.config
        w_in = obs.wrench_pbar
        fx, fy, fz = float(w_in[0]), float(w_in[1]), float(w_in[2])
        my = float(w_in[4])
        c = self._c
        # moments about the pivot: m_c = m − c × f
        w = self._w
        w[0] = fx
        w[1] = fy
        w[2] = fz
        w[3] = float(w_in[3]) - (c[1] * fz - c[2] * fy)
        w[4] = my - (c[2] * fx - c[0] * fz)
        w[5] = float(w_in[5]) - (c[0] * fy - c[1] * fx)
        pressing = False
        if cfg.press_out_n > 0.0 and self._touched:
            if self._z_contact - self._z_travel < cfg.press_out_until_m:
                w[0] = fx + cfg.press_out_n  # the error of f_x against −press_out_n
                pressing = True
        q = float(self._rng.random())
        if not self._released:
            within = cfg.contact_within_m
            self._released = (
                fx * fx + fy * fy + fz * fz >= cfg.contact_force_n * cfg.contact_force_n
                or (within is not None and -self._z_travel > within)  # fell in untouched
            )
        sp = math.nan
        omega_reg = 0.0
        # in free space (hold_until_contact) the regressor and the impedance wait
        if self._released and self.regressor is not None:
            x = self._x_in
            x[0] = fx
            x[1] = fz
            x[2] = my
            y, h = self.regressor.predict(x)
            omega_reg = float(y[0])
            sp = float(h @ self._mask_for(h.shape[0]))
        v = self._imp.velocity(w) if self._released else self._v_hold
        # β branch
        method = cfg.method
        if not self._released and omega_teacher is None:
            branch = BRANCH_HOLD
            omega = 0.0
        elif omega_teacher is not None:  # a demonstrator's turn is theirs, in free space too
            branch = BRANCH_TEACHER
            omega = omega_teacher
        elif method == "A" or (pressing and cfg.press_out_imc):
            branch = BRANCH_IMC
        elif method == "B":
            branch = BRANCH_GMR
        elif method == "C":
            branch = BRANCH_SAMPLE
        elif method == "D":
            branch = BRANCH_GMR if self._k % 2 == 0 else BRANCH_IMC
        else:  # E
            branch = BRANCH_GMR if sp < q else BRANCH_IMC
        if branch == BRANCH_GMR:
            omega = omega_reg
        elif branch == BRANCH_SAMPLE:
            omega = float(self.regressor.sample_conditional(self._x_in, self._rng)[0])  # type: ignore[union-attr]
        elif branch == BRANCH_IMC:
            omega = float(v[4])
        lim = cfg.max_omega_y
        omega = lim if omega > lim else (-lim if omega < -lim else omega)
        self._last_omega = omega
        # z: PD force control on the f_z error
        e = cfg.force_z_n - fz
        if not math.isnan(self._e_prev):
            self._de += self._a_d * ((e - self._e_prev) / self._dt - self._de)
        self._e_prev = e
        vz = -(cfg.kp_z * e + cfg.kd_z * self._de)
        if not self._loaded:
            # the press is reached once the reading has met force_z_n within one unbroken
            # contact (f_z >= contact_force_n) that has lasted load_hold_s
            if fz >= cfg.contact_force_n:
                self._t_in_contact += self._dt
                self._met_press = self._met_press or fz >= cfg.force_z_n
                # (a tolerance: the sum of dt_s steps is not exactly the hold)
                self._loaded = self._met_press and self._t_in_contact >= cfg.load_hold_s - 1e-9
            else:
                self._t_in_contact = 0.0
                self._met_press = False
        if not self._touched and fz >= cfg.contact_force_n:
            self._touched = True
            if cfg.contact_within_m is None or -self._z_travel < cfg.contact_within_m:
                self._z_contact = self._z_travel
            # else: the first contact came in the holes (loose pegs fall in untouched); the
            # stroke's zones keep counting from the start, so the end is slowed where it should
        vmax = cfg.max_vz
        below = self._z_contact - self._z_travel
        until = math.inf if cfg.slide_until_m is None else cfg.slide_until_m
        finish = math.inf if cfg.finish_after_m is None else cfg.finish_after_m
        within = cfg.contact_within_m
        # untouched, past where the plate's top must be: the pegs fell into their holes
        fell_in = not self._touched and within is not None and -self._z_travel > within
        if below >= finish:
            vmin = -cfg.finish_vz  # the end of the stroke: the plates meet
        elif cfg.slide_after_m < below < until and (self._touched or fell_in):
            vmin = -cfg.slide_vz  # well below the first contact (or the start): in the holes
        elif not self._loaded and (
            (self._touched and below <= cfg.slide_after_m) or not (self._touched or fell_in)
        ):
            # guarded until the press is first reached: a tilted tip that touches lightly and
            # then slides down a chamfer must not be driven into the bore's edge at max_vz
            # (measured, Q3 at −9.2°: 1.0 N at the touch, 54 N 40 ms later at 5 mm/s)
            vmin = -cfg.approach_vz
        elif (
            cfg.guard_lost_contact
            and self._touched
            and below <= cfg.slide_after_m
            and fz < cfg.contact_force_n
        ):
            vmin = -cfg.approach_vz  # the contact was lost at the entry: guarded to the next
        else:
            vmin = -vmax
        vz = vmax if vz > vmax else (vmin if vz < vmin else vz)
        dt = self._dt
        d = self._delta
        da, db, dg = float(v[3]) * dt, omega * dt, float(v[5]) * dt
        # turn about the pivot: add c × δr to the translation
        d[0] = float(v[0]) * dt + (c[1] * dg - c[2] * db)
        d[1] = float(v[1]) * dt + (c[2] * da - c[0] * dg)
        d[2] = vz * dt + (c[0] * db - c[1] * da)
        self._z_travel += vz * dt
        d[3] = da
        d[4] = db
        d[5] = dg
        self._log(obs.t_s, sp, q, branch, omega, fx, fz, my)
        return PoseIncrement(d)

    def _log(
        self,
        t_s: float,
        sp: float,
        q: float,
        branch: int,
        omega: float,
        fx: float,
        fz: float,
        my: float,
    ) -> None:
        """Count the step and keep it in the log (while it has room)."""
        n = self._n
        if n < self._log_t.shape[0]:
            self._log_t[n] = t_s
            self._log_sp[n] = sp
            self._log_q[n] = q
            self._log_branch[n] = branch
            self._log_omega[n] = omega
            lw = self._log_w[n]
            lw[0] = fx
            lw[1] = fz
            lw[2] = my
            self._n = n + 1
        self._k += 1

    @property
    def last_omega_y(self) -> float:
        """The rotation rate about Y_p̄ commanded by the last step (0 before the first) [rad/s]."""
        return self._last_omega

    @property
    def log(self) -> InsertionLog:
        """The steps since the last reset (copies)."""
        n = self._n
        return InsertionLog(
            t_s=self._log_t[:n].copy(),
            s_p=self._log_sp[:n].copy(),
            q=self._log_q[:n].copy(),
            branch=self._log_branch[:n].copy(),
            omega_y=self._log_omega[:n].copy(),
            wrench=self._log_w[:n].copy(),
        )
