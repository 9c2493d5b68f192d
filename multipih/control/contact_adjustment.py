"""Stage 1: passive contact adjustment to the symmetric constrained state.

The controller sees only the F/T reading, its own pose and the CAD hole frame. Phases
(:class:`Phase`):

1. **approach** along the nominal hole axis (−Z of the CAD hole frame {h}) until |f| passes
   ``contact_force_n``;
2. **seat**: admittance on every axis but the tilt (rotation about Y_p̄, stage 2's unknown is
   held), a vertical press only (f_x wanted 0), the yaw held; it ends when the roll moment about
   the pivot has stayed small (both hull pegs carry load). With one peg loaded, m_z is friction
   and an outward press would swing the plate about that peg, so neither is used yet.
   After the first seat, if the roll it made predicts the tips well aside of their holes
   (``reaim_min_m``), **lift** clear, move across by that offset and approach again;
3. **align**: the outward press grows to ``press_out_n``; admittance along the error of
   f_y, m_x, m_z (wanted 0) and of the press. The outward press loads the outward rims (N1):
   only N1 on both pegs fixes the yaw to first order (on the bottom-rim seats N2 alone the yaw
   is free to first order, docs/stage1.md). If the plate climbs (the outward press starts to lift
   the pegs onto the outward rims, SIMNOTES' "slid off") the press is halved and frozen. A
   bounded integral **push** on those errors speeds up a plate that creeps against friction;
4. **probe**: when the residuals are small, the push quiet and the commanded motion has been at
   rest for ``hold_s``, each out-of-plane axis in turn gets a small wrench offset (+, then −).
   In the constrained state the contacts block the motion; a friction-held wrong state (a peg
   hanging on one rim, a yaw held by a wedge) moves. The probe passes when the motion stays
   below ``probe_max_fraction`` of what the offset would cause in free space;
5. **reached**: declared after a full probe cycle passes with the residuals still small; the
   press is held. A failed cycle returns to align.

**Pivot.** The out-of-plane rotations turn about a point fixed on the peg plate: by default the
nominal hole frame's origin O_h (the hull holes' midpoint on the top face), taken in {p̄} at
contact. The contacts sit there (within the hole offset and the tip's seat), so a rotation about
it does not drag the tips sideways, and the moment the admittance acts on is the contact moment
about that point, m_c = m − c × f. About O_p̄ (the peg roots, l above the tips and l·sin θ
aside) a rotation by α slides the tips by ~l·α and f_y leaks into m_x. ``pivot="roots"`` keeps
O_p̄ for comparison.

Nothing from the simulator's truth is used; the declaration is the controller's own claim, which
stage1's experiment scores against the truth.
"""

from __future__ import annotations

import enum
import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from multipih._validate import check_nonneg, check_positive, check_range
from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.control.base import Controller
from multipih.control.search import SearchConfig, SearchStatus, Stage1Prior, TopFaceSearch
from multipih.exceptions import ConfigError
from multipih.geometry.transforms import inv_T, so3_exp
from multipih.sim.types import Observation, PoseIncrement

PIVOTS = ("hole", "roots")


class Phase(enum.Enum):
    """Where the controller is."""

    APPROACH = "approach"  # moving down the nominal hole axis
    SEAT = "seat"  # vertical press; nulling f_y and m_x (yaw held)
    ALIGN = "align"  # outward press ramped in; nulling f_y, m_x and m_z
    PROBE = "probe"  # probing each out-of-plane axis with a small wrench offset
    REACHED = "reached"  # declared; holding the press
    LIFT = "lift"  # up out of the holes and across by the seat's predicted tip offset
    SEARCH = "search"  # on the top face: sliding at a constant press until a hole's rim blocks
    FAILED = "failed"  # the search ran out (``failure`` says how); holding still


#: out-of-plane axes probed, in order: rotation about X_p̄, about Z_p̄, translation along Y_p̄
PROBE_AXES = (3, 5, 1)


@dataclass(frozen=True)
class ContactAdjustmentConfig:
    """Parameters of the stage-1 contact adjustment.

    The press is what the robot does, in the nominal peg frame {p̄}: ``press_out_n`` along +X_p̄
    (outward, past the hull edge) and ``press_down_n`` along −Z_p̄; the wanted reading is then
    (f_x, f_z) = (−press_out_n, +press_down_n). See docs/stage1.md for why the default holds.

    Attributes:
        approach_speed_m_s: speed along the nominal hole axis before contact [m/s].
        contact_force_n: |f| of the reading that ends the approach [N].
        press_out_n: the largest outward push along +X_p̄ in the align phase [N].
        press_down_n: push along −Z_p̄ held in contact [N].
        mass_lin_kg: virtual mass of the translations [kg].
        damping_lin_ns_m: virtual damping of the translations [N·s/m] (force tracking, K = 0).
        mass_rot_kgm2: virtual inertia of the out-of-plane rotations [kg·m²].
        damping_rot_nms_rad: virtual damping of the out-of-plane rotations from the align
            phase on [N·m·s/rad].
        damping_rot_seat_nms_rad: the same in the seat phase; large enough that a one-peg
            contact stays loaded while the other peg comes down (docs/stage1.md) [N·m·s/rad].
        damping_y_seat_ns_m: damping along Y_p̄ in the seat phase [N·s/m].
        damping_rot_probe_nms_rad: the out-of-plane rotations' damping in the probe and
            reached phases [N·m·s/rad]: higher than in the align phase, which stops the UR5e's
            small limit cycle against the stiff constrained state (at large θ it lifted a peg
            off its inward rim and made the true state yield to the probe). Its inertia is
            raised with it to keep (D/M)·dt <= 1.
        max_speed_m_s: translational speed limit in contact [m/s].
        max_descent_m_s: in contact, the pivot never moves down the hole axis faster than this
            [m/s]; ``None`` = ``approach_speed_m_s``, the speed the robot makes contact at. A
            plate whose tips rest on a hole's edge slides in when the adjustment moves it
            across, the press then loses its contact and would follow at ``max_speed_m_s``
            into the constrained state's stiff wedge.
        max_rate_rad_s: rotation rate limit in contact [rad/s].
        max_force_error_n: force error clip [N].
        max_moment_error_nm: moment error clip [N·m].
        pivot: ``"hole"`` (nominal O_h at contact, default) or ``"roots"`` (O_p̄).
        filter_tau_s: time constant of the low-pass used by the phase tests [s].
        seat_tol_moment_nm: |m_c,x| below this ends the seat phase [N·m].
        seat_hold_s: the seat test must hold this long [s].
        press_ramp_s: the residual test waits this long after the align phase starts [s].
        press_rate_n_s: the outward press grows at this rate up to ``press_out_n`` [N/s].
        climb_tol_m: if the pivot rises this far along the hole axis above its lowest point
            in the align phase, the outward press is lifting the pegs onto the outward rim:
            the press is halved and stops growing [m].
        tol_force_y_n: |f_y| below this to declare [N].
        tol_moment_nm: |m_c,x| and |m_c,z| (about the pivot) below this to declare [N·m].
        tol_press_n: |f_x − f_x,des| and |f_z − f_z,des| below this to declare [N].
        tol_travel_m: the commanded translation over the last ``hold_s`` below this [m].
        tol_turn_rad: the commanded out-of-plane rotation over the last ``hold_s`` below
            this [rad].
        hold_s: the residual and steadiness tests must hold this long before probing [s].
        probe_moment_nm: moment offset of the roll probe (about X_p̄) [N·m].
        probe_moment_yaw_nm: moment offset of the yaw probe (about Z_p̄) [N·m]; ``None`` =
            ``probe_moment_nm``. In the constrained state the yaw turns one tip inward, off its
            outward rim, against the outward press alone at large θ (the inward rim's normal
            is nearly vertical there): keep it well below ``press_out_n`` × the hull pegs'
            spacing / 2 (docs/stage1.md).
        probe_force_n: force offset of the translation probe [N].
        probe_s: duration of each probe half (+ then −) [s].
        probe_settle_s: pause after each axis's probe [s].
        probe_max_fraction: a probe passes when the motion it causes stays below this fraction
            of the motion it would cause in free space (offset / damping × probe_s).
        probe_max_drift_rad: the commanded roll and yaw may drift by at most this over a whole
            probe cycle (end against start) [rad]; 0 = not tested. A state that creeps
            (a peg sliding down its outward rim) passes each short probe but drifts.
        probe_max_drift_m: the same for the translation along Y_p̄ [m]; 0 = not tested.
        decl_filter_tau_s: time constant of the slower low-pass the declaration's residual
            test uses (align and probe phases) [s]; 0 = the phase tests' ``filter_tau_s``.
            It averages out the small contact chatter of the stiff constrained state.
        push_tau_s: integral time of the align phase's push on the out-of-plane residuals (f_y,
            m_c,x, m_c,z) and on the outward press error (f_x) [s]; 0 = off. A friction-held error
            creeps with a small residual of constant sign (the restoring force barely above
            friction, or a tip sliding on the top face towards its hole); the integral adds to it
            until the plate slides. Against a stiff contact it decays: the robot's push there
            equals −integral, so the integral sees −itself (docs/stage1.md, "The push").
        push_max_n: the push's bound along Y_p̄ [N].
        push_max_x_n: the push's bound along X_p̄, on the error of the outward press (a plate
            creeping outward on friction towards the outward rims) [N]; 0 = no push along X.
            Zeroed for good when the plate climbs (``climb_tol_m``).
        push_max_nm: the push's bound on each rotation [N·m].
        push_quiet: the probe starts only when the push is below this fraction of its bound
            on every axis (a plate still creeping keeps its push up).
        reaim_min_m: after the first seat phase, when the tips' lateral offset predicted from
            the roll the seat made exceeds this, lift the plate clear, move it across by that
            offset and approach again [m]; 0 = never. A grasp roll error e about X_p turns
            the tips about the roots, l·e aside of where the robot expects them (3.5 mm for
            5° and l = 40 mm, more than a Q3 peg's radius with a 2 mm hole offset on top);
            levelling them about the pivot c turns them back but leaves them there. The seat
            measured the roll (its commanded turn ω), so the offset is known: ω × c, less
            what the seat itself moved the plate across.
        reaim_max_slide_m: no re-aim when the seat itself moved the plate across the hole axis
            by more than this: a hole's edge was guiding the tips (they are partly in it), and
            the prediction would take them out again [m].
        lift_clear_m: the lift goes this far above the deepest point of the seat [m].
        dt_s: control period [s].
    """

    approach_speed_m_s: float = 0.002
    contact_force_n: float = 1.0
    press_out_n: float = 1.0
    press_down_n: float = 5.0
    mass_lin_kg: float = 3.0
    damping_lin_ns_m: float = 1500.0
    mass_rot_kgm2: float = 0.006
    damping_rot_nms_rad: float = 3.0
    damping_rot_seat_nms_rad: float = 3.0
    damping_y_seat_ns_m: float = 6000.0
    damping_rot_probe_nms_rad: float = 6.0
    max_speed_m_s: float = 0.005
    max_descent_m_s: float | None = None
    max_rate_rad_s: float = 0.1
    max_force_error_n: float = 20.0
    max_moment_error_nm: float = 1.0
    pivot: str = "hole"
    filter_tau_s: float = 0.05
    seat_tol_moment_nm: float = 0.012
    seat_hold_s: float = 0.3
    press_ramp_s: float = 1.0
    press_rate_n_s: float = 1.0
    climb_tol_m: float = 1e-4
    tol_force_y_n: float = 0.15
    tol_moment_nm: float = 0.006
    tol_press_n: float = 0.5
    tol_travel_m: float = 3e-5
    tol_turn_rad: float = 0.002
    hold_s: float = 0.3
    probe_moment_nm: float = 0.02
    probe_moment_yaw_nm: float | None = 0.008
    probe_force_n: float = 0.2
    probe_s: float = 0.4
    probe_settle_s: float = 0.2
    probe_max_fraction: float = 0.35
    probe_max_drift_rad: float = 0.0
    probe_max_drift_m: float = 0.0
    decl_filter_tau_s: float = 0.2
    push_tau_s: float = 0.25
    push_max_n: float = 1.0
    push_max_x_n: float = 1.0
    push_max_nm: float = 0.04
    push_quiet: float = 0.125
    reaim_min_m: float = 0.001
    reaim_max_slide_m: float = 0.0005
    lift_clear_m: float = 0.002
    dt_s: float = 0.002

    def __post_init__(self) -> None:
        check_range("approach_speed_m_s", self.approach_speed_m_s, 0.0, 0.05, lo_open=True)
        check_positive("contact_force_n", self.contact_force_n)
        check_range("press_out_n", self.press_out_n, 0.0, 30.0)
        check_range("press_down_n", self.press_down_n, 0.0, 30.0, lo_open=True)
        if self.contact_force_n >= self.press_down_n:
            raise ConfigError(
                f"contact_force_n: expected a value < press_down_n = {self.press_down_n}, "
                f"got {self.contact_force_n!r}"
            )
        for name in (
            "mass_lin_kg",
            "damping_lin_ns_m",
            "mass_rot_kgm2",
            "damping_rot_nms_rad",
            "damping_rot_seat_nms_rad",
            "damping_y_seat_ns_m",
            "damping_rot_probe_nms_rad",
            "max_speed_m_s",
            "max_rate_rad_s",
            "max_force_error_n",
            "max_moment_error_nm",
            "filter_tau_s",
            "seat_tol_moment_nm",
            "seat_hold_s",
            "press_ramp_s",
            "press_rate_n_s",
            "climb_tol_m",
            "lift_clear_m",
            "reaim_max_slide_m",
            "tol_force_y_n",
            "tol_moment_nm",
            "tol_press_n",
            "tol_travel_m",
            "tol_turn_rad",
            "hold_s",
            "probe_s",
            "probe_settle_s",
            "probe_max_fraction",
            "dt_s",
        ):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        for name in (
            "probe_moment_nm",
            "probe_force_n",
            "probe_max_drift_rad",
            "probe_max_drift_m",
            "decl_filter_tau_s",
            "push_tau_s",
            "push_max_n",
            "push_max_x_n",
            "push_max_nm",
            "push_quiet",
            "reaim_min_m",
        ):
            object.__setattr__(self, name, check_nonneg(name, getattr(self, name)))
        desc = self.approach_speed_m_s if self.max_descent_m_s is None else self.max_descent_m_s
        object.__setattr__(self, "max_descent_m_s", check_positive("max_descent_m_s", desc))
        yaw = self.probe_moment_nm if self.probe_moment_yaw_nm is None else self.probe_moment_yaw_nm
        object.__setattr__(self, "probe_moment_yaw_nm", check_nonneg("probe_moment_yaw_nm", yaw))
        if self.pivot not in PIVOTS:
            raise ConfigError(f"pivot: expected one of {list(PIVOTS)}, got {self.pivot!r}")
        if self.approach_speed_m_s * self.dt_s > 0.002:
            raise ConfigError(
                f"approach_speed_m_s: expected <= {0.002 / self.dt_s} m/s (2 mm per period), "
                f"got {self.approach_speed_m_s!r}"
            )
        self.admittance().check_stable()
        self.admittance(seat=True).check_stable()
        self.admittance(probe=True).check_stable()

    @property
    def wrench_des_pbar(self) -> np.ndarray:
        """The wanted reading (f_x, f_y, f_z, m_x, m_y, m_z) with the full press [N, N·m]."""
        return np.array([-self.press_out_n, 0.0, self.press_down_n, 0.0, 0.0, 0.0])

    def admittance(self, seat: bool = False, probe: bool = False) -> AdmittanceConfig:
        """The admittance that runs in contact (force tracking, K = 0 on every axis): of the
        seat phase, of the probe and reached phases, or (default) of the align phase."""
        ml, dl, mr = self.mass_lin_kg, self.damping_lin_ns_m, self.mass_rot_kgm2
        dr = self.damping_rot_seat_nms_rad if seat else self.damping_rot_nms_rad
        if probe:
            dr = self.damping_rot_probe_nms_rad
            mr = max(mr, dr * self.dt_s)
        dy = self.damping_y_seat_ns_m if seat else dl
        my = max(ml, dy * self.dt_s)  # keeps (D/M)·dt <= 1 on a heavily damped axis
        return AdmittanceConfig(
            mass=(ml, my, ml, mr, mr, mr),
            stiffness=0.0,
            damping=(dl, dy, dl, dr, dr, dr),
            wrench_des=self.wrench_des_pbar,
            max_vel=(self.max_speed_m_s,) * 3 + (self.max_rate_rad_s,) * 3,
            max_wrench_error=(self.max_force_error_n,) * 3 + (self.max_moment_error_nm,) * 3,
            dt_s=self.dt_s,
        )

    def as_dict(self) -> dict[str, object]:
        return asdict(self)


def pivot_increment(pivot_pbar_m: np.ndarray, v: np.ndarray, dt_s: float) -> np.ndarray:
    """The {p̄} increment that moves the pivot by v[:3]·Δt and turns by v[3:]·Δt about it.

    With T_new = T @ [R, c + vΔt − R c; 0, 1] the pivot point c (in {p̄}) goes to c + vΔt
    and the frame turns by R = exp(ω Δt); returns (Δp, Δr) for :class:`PoseIncrement`.
    """
    c = np.asarray(pivot_pbar_m, dtype=float)
    rot = np.asarray(v[3:], dtype=float) * dt_s
    trans = c + np.asarray(v[:3], dtype=float) * dt_s - so3_exp(rot) @ c
    return np.concatenate([trans, rot])


class ContactAdjustmentController(Controller):
    """Approach, detect contact, adjust to the symmetric constrained state, declare it.

    Args:
        config: the parameters.
        T_world_h: the nominal hole frame from CAD (``sim.info.T_world_h``), 4x4.
        prior: the belief's numbers for the top-face search (:class:`~multipih.control.search.
            Stage1Prior`); ``None`` = no search (the seat starts at the first contact).
        search: the search's parameters (default :class:`~multipih.control.search.
            SearchConfig`).

    Attributes:
        phase: :class:`Phase` now.
        t_contact_s: time the approach ended (``None`` before).
        t_reached_s: time the constrained state was declared (``None`` before).
        probe_excursions: the last probe cycle's excursion per probed axis [rad, rad, m].
        probe_drift: the last full cycle's drift of the commanded pose (roll, yaw, y).
        push: the align phase's integral push (see ``ContactAdjustmentConfig.push_tau_s``).
        reaimed: the re-aim decision after the first seat has been taken.
        reaim_shift_pbar_m: the move across it made, in {p̄} [m] (zero if none).
        searches: one entry per search run (start and end time, status, travel, drop).
        failure: why the controller gave up (``"search_exhausted"``, ``"search_timeout"``),
            else ``None``.
    """

    def __init__(
        self,
        config: ContactAdjustmentConfig,
        T_world_h: np.ndarray,
        prior: Stage1Prior | None = None,
        search: SearchConfig | None = None,
    ) -> None:
        if not isinstance(config, ContactAdjustmentConfig):
            raise ConfigError(
                f"config: expected ContactAdjustmentConfig, got {type(config).__name__}"
            )
        T = np.asarray(T_world_h, dtype=float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ConfigError(f"T_world_h: expected a finite 4x4 pose, got shape {T.shape}")
        self.config = config
        self.T_world_h = T.copy()
        search = search or SearchConfig()
        self._search = (
            TopFaceSearch(search, prior, config.dt_s)
            if prior is not None and search.pattern != "off"
            else None
        )
        self._adm_seat = AdmittanceController(config.admittance(seat=True))
        self._adm_align = AdmittanceController(config.admittance())
        self._adm_probe = AdmittanceController(config.admittance(probe=True))
        self._adm = self._adm_seat
        self._wdes = config.wrench_des_pbar
        self._alpha = 1.0 - math.exp(-config.dt_s / config.filter_tau_s)
        tau_d = config.decl_filter_tau_s or config.filter_tau_s
        self._alpha_decl = 1.0 - math.exp(-config.dt_s / tau_d)
        self.reset()

    # -- state --------------------------------------------------------------------------------

    def reset(self, obs: Observation | None = None) -> None:
        self.phase = Phase.APPROACH
        self.t_contact_s: float | None = None
        self.t_reached_s: float | None = None
        self.probe_excursions = np.full(3, np.nan)
        self.n_probe_cycles = 0
        self.phase_log: list[tuple[float, str]] = []
        self._adm = self._adm_seat
        self._adm_seat.reset()
        self._adm_align.reset()
        self._adm_probe.reset()
        self._pivot_pbar = np.zeros(3)
        self._w_filt = np.zeros(6)
        self._w_decl = np.zeros(6)
        self._v_filt = np.zeros(6)
        self._v = np.zeros(6)
        self._ok_since: float | None = None
        self._t_phase = 0.0
        self._t_align = 0.0
        self._x_hist: list[tuple[float, np.ndarray]] = []
        self._press_out = 0.0
        self._press_frozen = False
        self._z_min = math.inf
        self.climbed = False
        self._wdes_now = self._wdes.copy()
        self._probe_lo = np.full(3, np.inf)
        self._probe_hi = np.full(3, -np.inf)
        self.probe_drift = np.full(3, np.nan)
        self._probe_x0 = np.zeros(6)
        self._probe_axis = 0
        self._push = np.zeros(6)
        c = self.config
        self._push_max = np.array(
            [c.push_max_x_n, c.push_max_n, 0.0, c.push_max_nm, 0.0, c.push_max_nm]
        )
        self.reaimed = False
        self.searches: list[dict[str, Any]] = []
        self.failure: str | None = None
        self.reaim_shift_pbar_m = np.zeros(3)
        self._legs: list[np.ndarray] = []
        self._z_contact = 0.0
        self._z_seat_min = math.inf
        self._up_pbar = self.T_world_h[:3, 2].copy()

    @property
    def search_budget_s(self) -> float:
        """The top-face search's time budget (0 without a search) [s]."""
        return 0.0 if self._search is None else float(self._search.budget_s)

    @property
    def push(self) -> np.ndarray:
        """The align phase's integral push now (f_x, f_y, m_x, m_z; 0 on f_z, m_y) [N, N·m]."""
        return self._push.copy()

    @property
    def reached(self) -> bool:
        return self.phase is Phase.REACHED

    @property
    def failed(self) -> bool:
        return self.phase is Phase.FAILED

    @property
    def search_time_s(self) -> float:
        """Time spent searching on the top face, over every search so far [s]."""
        done = 0.0
        for e in self.searches:
            done += float(e["t_end_s"]) - float(e["t_start_s"])
        if self.phase is Phase.SEARCH and self._search is not None:
            done += self._search.elapsed_s
        return done

    @property
    def pivot_pbar_m(self) -> np.ndarray:
        """The rotation pivot in {p̄} [m] (zero before contact)."""
        return self._pivot_pbar.copy()

    @property
    def filtered_wrench(self) -> np.ndarray:
        """The low-passed reading about the pivot (f, m_c) [N, N·m]."""
        return self._w_filt.copy()

    @property
    def wrench_wanted(self) -> np.ndarray:
        """The reading the admittance tracks now: the press and any probe offset [N, N·m]."""
        return self._wdes_now.copy()

    @property
    def press_out_n(self) -> float:
        """The outward press held now [N]."""
        return self._press_out

    @property
    def residuals(self) -> np.ndarray:
        """The low-passed out-of-plane residuals (f_y [N], m_c,x, m_c,z [N·m])."""
        w = self._w_filt
        return np.array([w[1], w[3], w[5]])

    # -- control ------------------------------------------------------------------------------

    def _about_pivot(self, w: np.ndarray) -> np.ndarray:
        """m_c = m − c × f (scalar arithmetic: np.cross's own products and differences, bit
        for bit, without its per-call overhead — a fifth of stage 1's step)."""
        c0, c1, c2 = self._pivot_pbar.tolist()
        f0, f1, f2, m0, m1, m2 = w.tolist()
        out = w.copy()
        out[3] = m0 - (c1 * f2 - c2 * f1)
        out[4] = m1 - (c2 * f0 - c0 * f2)
        out[5] = m2 - (c0 * f1 - c1 * f0)
        return out

    def _increment(self, v: np.ndarray) -> PoseIncrement:
        return PoseIncrement(pivot_increment(self._pivot_pbar, v, self.config.dt_s))

    def step(self, obs: Observation) -> PoseIncrement:
        cfg = self.config
        w = np.asarray(obs.wrench_pbar, dtype=float)
        t = obs.t_s
        self._up_pbar = obs.T_world_pbar[:3, :3].T @ self.T_world_h[:3, 2]
        if self.phase is Phase.LIFT:
            return self._lift_step(obs)
        if self.phase is Phase.FAILED:
            return PoseIncrement(np.zeros(6))
        if self.phase is Phase.APPROACH:
            if float(np.linalg.norm(w[:3])) < cfg.contact_force_n:
                v = np.zeros(6)
                v[:3] = -cfg.approach_speed_m_s * self._up_pbar
                self._v = v
                return PoseIncrement(v * cfg.dt_s)
            if self.t_contact_s is None:
                self.t_contact_s = t
            if self._search is not None:
                self._start_search(obs)
            else:
                self._start_seat(obs)
        if self.phase is Phase.SEARCH:
            inc = self._search_step(obs)
            if inc is not None:
                return inc
        wc = self._about_pivot(w)
        self._w_filt += self._alpha * (wc - self._w_filt)
        self._w_decl += self._alpha_decl * (wc - self._w_decl)
        wdes = self._wdes.copy()
        wa = wc.copy()
        if self.phase is Phase.SEAT:
            self._z_seat_min = min(self._z_seat_min, self._pivot_height(obs))
            wdes[0] = 0.0
            wa[5] = wdes[5]  # yaw held: with one peg loaded m_z is friction, not yaw error
        else:
            self._update_press(obs)
            wdes[0] = -self._press_out
            if self.phase is Phase.PROBE:
                wdes += self._probe_offset(t)
            elif self.phase is Phase.ALIGN:
                wa += self._update_push(wa, wdes)
        self._wdes_now = wdes
        wa[4] = wdes[4]  # hold the rotation about Y_p̄ (θ is stage 2's)
        self._adm.set_wrench_des(wdes)
        v = self._adm.velocity(wa)
        v[4] = 0.0
        self._limit_descent(v)
        self._v = v
        self._v_filt += self._alpha * (v - self._v_filt)
        self._advance(t)
        return self._increment(v)

    def _limit_descent(self, v: np.ndarray) -> None:
        """Clip the pivot's speed down the hole axis to ``max_descent_m_s`` (in place, and in
        the running admittance's state)."""
        up = self._up_pbar
        lim = float(self.config.max_descent_m_s)  # type: ignore[arg-type]
        vz = float(v[:3] @ up)
        if vz < -lim:
            dv = (vz + lim) * up
            v[:3] -= dv
            self._adm.v[:3] -= dv
            self._adm.x[:3] -= dv * self.config.dt_s

    # -- phases -------------------------------------------------------------------------------

    def _pivot_height(self, obs: Observation) -> float:
        """The pivot's height above the nominal top face, along the hole axis [m]."""
        p_world = obs.T_world_pbar[:3, :3] @ self._pivot_pbar + obs.T_world_pbar[:3, 3]
        return float((p_world - self.T_world_h[:3, 3]) @ self.T_world_h[:3, 2])

    def _update_press(self, obs: Observation) -> None:
        """Grow the outward press; halve and freeze it when the plate climbs."""
        cfg = self.config
        z = self._pivot_height(obs)
        self._z_min = min(self._z_min, z)
        if not self._press_frozen and z - self._z_min > cfg.climb_tol_m:
            self._press_out *= 0.5
            self._press_frozen = True
            self.climbed = True
            self._push_max[0] = 0.0
            self._push[0] = 0.0
        if not self._press_frozen:
            self._press_out = min(cfg.press_out_n, self._press_out + cfg.press_rate_n_s * cfg.dt_s)

    def _update_push(self, wa: np.ndarray, wdes: np.ndarray) -> np.ndarray:
        """Integrate the out-of-plane residuals into the push (bounded); returns it."""
        cfg = self.config
        if cfg.push_tau_s <= 0.0:
            return self._push
        p = self._push + (wa - wdes) * (cfg.dt_s / cfg.push_tau_s)
        self._push = np.clip(p, -self._push_max, self._push_max)
        return self._push

    def _start_search(self, obs: Observation) -> None:
        if self._search is None:
            raise ConfigError("search: no prior was given")
        self.phase = Phase.SEARCH
        self.phase_log.append((obs.t_s, Phase.SEARCH.value))
        self._search.start(obs.t_s, self._up_pbar)
        self._v = np.zeros(6)

    def _search_step(self, obs: Observation) -> PoseIncrement | None:
        """One search period; ``None`` once the search has handed over to the seat."""
        srch = self._search
        if srch is None:
            raise ConfigError("search: no prior was given")
        # the search only translates, so the pivot's height (O_p̄ before the first seat) falls
        # exactly as much as any point of the plate: its drop test is relative
        height = self._pivot_height(obs)
        inc, status = srch.step(obs.t_s, obs.wrench_pbar, height, self._up_pbar)
        if status is SearchStatus.RUNNING:
            self._v = inc / self.config.dt_s
            return PoseIncrement(inc)
        self.searches.append(
            {
                "t_start_s": srch.t_start_s,
                "t_end_s": srch.t_end_s,
                "status": status.value,
                "travel_mm": 1e3 * srch.travel_m,
                "path_mm": 1e3 * srch.path_m,
                "dropped": srch.dropped,
                "lateral_n": srch.lateral_n,
            }
        )
        if status in (SearchStatus.BLOCKED, SearchStatus.DROPPED):
            self._v = np.zeros(6)
            self._start_seat(obs)
            return None
        self.failure = f"search_{status.value}"
        self.phase = Phase.FAILED
        self.phase_log.append((obs.t_s, Phase.FAILED.value))
        self._v = np.zeros(6)
        return PoseIncrement(inc)

    def _start_seat(self, obs: Observation) -> None:
        self.phase = Phase.SEAT
        self.phase_log.append((obs.t_s, Phase.SEAT.value))
        if self.t_contact_s is None:
            self.t_contact_s = obs.t_s
        self._t_phase = obs.t_s
        if self.config.pivot == "hole":
            self._pivot_pbar = (inv_T(obs.T_world_pbar) @ self.T_world_h[:, 3])[:3]
        else:
            self._pivot_pbar = np.zeros(3)
        self._z_contact = self._pivot_height(obs)
        self._z_seat_min = self._z_contact
        self._w_filt = self._about_pivot(np.asarray(obs.wrench_pbar, dtype=float))
        self._w_decl = self._w_filt.copy()
        self._adm.reset()
        self._adm.set_velocity(self._v)
        self._v_filt = self._v.copy()
        self._ok_since = None

    def _residuals_ok(self, seat: bool) -> bool:
        cfg = self.config
        w = self._w_filt if seat else self._w_decl
        if seat:
            return (
                abs(w[3]) < cfg.seat_tol_moment_nm
                and abs(w[2] - self._wdes[2]) < 2.0 * cfg.tol_press_n
            )
        return (
            abs(w[1]) < cfg.tol_force_y_n
            and abs(w[3]) < cfg.tol_moment_nm
            and abs(w[5]) < cfg.tol_moment_nm
            and abs(w[0] + self._press_out) < cfg.tol_press_n
            and abs(w[2] - self._wdes[2]) < cfg.tol_press_n
        )

    def _steady(self, t: float) -> bool:
        """The robot's commanded motion over the last ``hold_s`` stayed within the limits."""
        cfg = self.config
        x = self._adm.x
        self._x_hist.append((t, x.copy()))
        while self._x_hist and self._x_hist[0][0] < t - cfg.hold_s - 1e-9:
            self._x_hist.pop(0)
        if t - self._x_hist[0][0] < cfg.hold_s - cfg.dt_s - 1e-9:
            return False
        d = x - self._x_hist[0][1]
        return (
            float(np.linalg.norm(d[:3])) < cfg.tol_travel_m
            and max(abs(d[3]), abs(d[5])) < cfg.tol_turn_rad
        )

    def _held(self, ok: bool, t: float, hold_s: float) -> bool:
        if not ok:
            self._ok_since = None
            return False
        if self._ok_since is None:
            self._ok_since = t
        return t - self._ok_since >= hold_s - 1e-9

    def _probe_period(self) -> float:
        """One probed axis: + offset for probe_s, − offset for probe_s, a pause."""
        return 2.0 * self.config.probe_s + self.config.probe_settle_s

    def _probe_offset(self, t: float) -> np.ndarray:
        cfg = self.config
        tau = t - self._t_phase
        k = int(tau // self._probe_period())
        r = tau - k * self._probe_period()
        out = np.zeros(6)
        if k >= len(PROBE_AXES):
            return out
        axis = PROBE_AXES[k]
        amp = self._probe_amplitude(k)
        if r < cfg.probe_s:
            out[axis] = amp
        elif r < 2.0 * cfg.probe_s:
            out[axis] = -amp
        return out

    def _advance(self, t: float) -> None:
        before = self.phase
        self._advance_phase(t)
        if self.phase is not before:
            self.phase_log.append((t, self.phase.value))

    def _advance_phase(self, t: float) -> None:
        cfg = self.config
        if self.phase is Phase.SEAT:
            if self._held(self._residuals_ok(seat=True), t, cfg.seat_hold_s):
                if self._start_lift():
                    return
                self._adm_align.reset()
                self._adm_align.set_velocity(self._adm_seat.v)
                self._adm = self._adm_align
                self._x_hist = []
                self.phase = Phase.ALIGN
                self._t_align = t
                self._t_phase = t
                self._ok_since = None
        elif self.phase is Phase.ALIGN:
            if t - self._t_align < cfg.press_ramp_s or (
                not self._press_frozen and self._press_out < cfg.press_out_n
            ):
                return
            steady = self._steady(t)
            quiet = bool(np.all(np.abs(self._push) <= cfg.push_quiet * self._push_max))
            if self._held(self._residuals_ok(seat=False) and quiet, t, cfg.hold_s) and steady:
                self._start_probe(t)
        elif self.phase is Phase.PROBE:
            self._probe_update(t)

    # -- re-aiming ----------------------------------------------------------------------------

    def _start_lift(self) -> bool:
        """After the first seat: lift and move across by the predicted tip offset if it is
        large (``reaim_min_m``); returns whether the lift started."""
        cfg = self.config
        if cfg.reaim_min_m <= 0.0 or self.reaimed:
            return False
        self.reaimed = True  # once per episode, whatever the outcome
        up = self._up_pbar

        def across(v: np.ndarray) -> np.ndarray:
            return v - float(v @ up) * up  # the part across the hole axis

        slid = across(self._adm_seat.x[:3])
        if float(np.linalg.norm(slid)) > cfg.reaim_max_slide_m:
            return False  # an edge of a hole guided the tips across: they are not on the flat
        shift = across(np.cross(self._adm_seat.x[3:], self._pivot_pbar) - slid)
        if float(np.linalg.norm(shift)) < cfg.reaim_min_m:
            return False
        self.reaim_shift_pbar_m = shift
        lift = max(0.0, self._z_contact - self._z_seat_min) + cfg.lift_clear_m
        self._legs = [up * lift, shift]
        self.phase = Phase.LIFT
        self._v = np.zeros(6)
        return True

    def _lift_step(self, obs: Observation) -> PoseIncrement:
        """Follow the legs at max_speed_m_s (pure translation in {p̄}), then approach again."""
        cfg = self.config
        step = cfg.max_speed_m_s * cfg.dt_s
        while self._legs and float(np.linalg.norm(self._legs[0])) < 1e-9:
            self._legs.pop(0)
        if not self._legs:
            # the seat admittance is still the one running; _start_seat resets it at contact
            self.phase = Phase.APPROACH
            self.phase_log.append((obs.t_s, Phase.APPROACH.value))
            return PoseIncrement(np.zeros(6))
        leg = self._legs[0]
        n = float(np.linalg.norm(leg))
        d = leg if n <= step else leg * (step / n)
        self._legs[0] = leg - d
        self._v = np.concatenate([d / cfg.dt_s, np.zeros(3)])
        return PoseIncrement(np.concatenate([d, np.zeros(3)]))

    def _switch(self, adm: AdmittanceController) -> None:
        """Run ``adm`` from now on, starting at the current commanded velocity."""
        v = self._adm.v.copy()
        adm.reset()
        adm.set_velocity(v)
        self._adm = adm

    def _start_probe(self, t: float) -> None:
        self._switch(self._adm_probe)
        self.phase = Phase.PROBE
        self._t_phase = t
        self._ok_since = None
        self._probe_lo[:] = np.inf
        self._probe_hi[:] = -np.inf
        self._probe_x0 = self._adm.x.copy()
        self._probe_axis = 0

    def _probe_amplitude(self, k: int) -> float:
        """The probe offset on axis PROBE_AXES[k] [N or N·m]."""
        cfg = self.config
        axis = PROBE_AXES[k]
        if axis < 3:
            return cfg.probe_force_n
        if axis == 5:
            return float(cfg.probe_moment_yaw_nm)  # type: ignore[arg-type]
        return cfg.probe_moment_nm

    def _free_motion(self, k: int) -> float:
        """What the probe offset on axis PROBE_AXES[k] would move in free space in probe_s."""
        cfg = self.config
        d = cfg.damping_lin_ns_m if PROBE_AXES[k] < 3 else cfg.damping_rot_probe_nms_rad
        return cfg.probe_s * self._probe_amplitude(k) / d

    def _probe_update(self, t: float) -> None:
        cfg = self.config
        x = self._adm.x
        tau = t - self._t_phase
        per = self._probe_period()
        k = int(tau // per)
        if k != self._probe_axis:
            # an axis finished: judge it; a failed axis ends the cycle at once
            k0 = self._probe_axis
            self.probe_excursions[k0] = self._probe_hi[k0] - self._probe_lo[k0]
            if self.probe_excursions[k0] >= cfg.probe_max_fraction * self._free_motion(k0):
                self._probe_failed(t)
                return
            self._probe_axis = k
            if k >= len(PROBE_AXES):
                self._probe_judge_cycle(t, x)
                return
        if tau - k * per < 2.0 * cfg.probe_s:
            axis = PROBE_AXES[k]
            self._probe_lo[k] = min(self._probe_lo[k], float(x[axis]))
            self._probe_hi[k] = max(self._probe_hi[k], float(x[axis]))

    def _probe_judge_cycle(self, t: float, x: np.ndarray) -> None:
        """Every axis passed: declare if the residuals are still small and the pose did not
        drift over the cycle."""
        cfg = self.config
        dx = x - self._probe_x0
        self.probe_drift = np.array([dx[3], dx[5], dx[1]])
        drift_ok = (
            cfg.probe_max_drift_rad <= 0.0 or max(abs(dx[3]), abs(dx[5])) < cfg.probe_max_drift_rad
        ) and (cfg.probe_max_drift_m <= 0.0 or abs(dx[1]) < cfg.probe_max_drift_m)
        if drift_ok and self._residuals_ok(seat=False):
            self.n_probe_cycles += 1
            self.phase = Phase.REACHED
            self.t_reached_s = t
        else:
            self._probe_failed(t)

    def _probe_failed(self, t: float) -> None:
        """Something moved: let it settle in the align phase, then probe again."""
        self.n_probe_cycles += 1
        self._switch(self._adm_align)
        self.phase = Phase.ALIGN
        self._t_align = t - self.config.press_ramp_s
        self._ok_since = None
        self._x_hist = []
