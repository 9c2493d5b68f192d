"""Stage-3 demonstrations by a scripted teacher, their file format, and the stage-3 start state.

**The teacher** may use ground truth (it plays the person with the teaching handle): each step it
reads the true residual tilt θ of the peg frame in the hole frame (about Y_h) and commands the
rotation rate about Y_p̄

    ω_y = −sign(θ) · min(rate(t), gain·|θ|) + tremor,

once the pegs touch (f_z ≥ 1 N), with a per-demonstration rate (wandering slowly by
±``rate_wobble``) and gain and a low-passed tremor (human-like variation, seeded): a steady
turn while |θ| is large (contact mode 1) and a slowing, proportional approach below
|θ| ≈ rate/gain ≈ 1–2° (mode 2). Everything else is the insertion controller's own loop
(PD force control to 5 N on z, impedance on x, y, α, γ, the same rotation pivot), run through
:meth:`~multipih.control.insertion.InsertionController.step_with_omega` — so the demonstrations
see the wrench the controller will see. Three patterns (the paper's): ``large_pos`` (θ0 in
[+6°, +10°], contact mode 1 on the hull pair's side), ``large_neg`` (θ0 in [−10°, −6°], contact
mode 1 on the other side) and ``small`` (|θ0| ≤ 1.5°, mode 2, compliant insertion).

**Corrections** (``record_demos(..., learner=(regressor, S))``, DAgger): the plate is driven
by the learned skill itself (Algorithm 1, method E) while the teacher, watching, gives the ω_y it
would have commanded; that label goes into ξ and the executed rate into ``omega_exec``. A skill
fitted on the teacher's own demonstrations meets states the teacher never produced (its own
slower turns leave f_x near 0 where the teacher's made it negative) and stalls there; labelled
corrections from exactly those states fill the gap (docs/stage3.md).

**The start state** (:func:`stage3_start`): after stage 2 the commanded {p̄} is aligned with the
nominal hole frame, the peg plate sits on the tool with the residual tilt θ (the grasp error
``InitialDeviation.grasp_tilt_rad``; θ > 0 lifts the inner pegs), and the rotation pivot of the
tilted plate (:func:`pivot_pbar_m`, the peg tips' centroid by default) is above its aligned
position, off by ``offset_x_m`` along X_p (in the equivalent plane), with the lowest point of
any peg ``gap_m`` above the hole plate. The controller's z loop then brings the pegs into
contact.

**File format** (``.npz``, :func:`save_demos` / :func:`load_demos`), version 2 (version 1
files, without the last three keys, still load: every demonstration by the teacher):

==================  ==========  =============================================================
key                 shape       meaning
==================  ==========  =============================================================
``format``          ()          the string ``"multipih.demos"``
``version``         ()          2
``set_name``        ()          peg-hole set (e.g. ``"Q1"``)
``drive``           ()          ``"wrist"`` or ``"ur5e"``
``chamfer_mm``      ()          the hole-entry chamfer of the set as simulated [mm]
``n_segments``      ()          boxes per hole ring in the simulated scene
``pivot_pbar_m``    (3,)        the rotation pivot in {p̄} [m]
``columns``         (4,)        ``["f_x", "f_z", "m_y", "omega_y"]``
``xi``              (n, 4)      ξ per step: reading f_x, f_z [N], m_y [N·m], the teacher's
                                ω_y [rad/s]
``t_s``             (n,)        time of each step [s]
``demo``            (n,)        demonstration index of each step (0..m−1, non-decreasing)
``wrench_pbar``     (n, 6)      the full reading per step
``theta_true_rad``  (n,)        ground-truth tilt per step (the teacher's input)
``depth_min_m``     (n,)        smallest peg depth per step [m]
``pattern``         (m,)        pattern of each demonstration
``theta0_rad``      (m,)        initial tilt of each demonstration
``offset_x_m``      (m,)        initial offset of each demonstration
``seed``            (m,)        seed of each demonstration
``success``         (m,)        whether each ended with every peg in
``duration_s``      (m,)        its length [s]
``omega_exec``      (n,)        the ω_y executed per step [rad/s] (= ξ's for the teacher)
``driver``          (m,)        who drove: ``"teacher"`` or ``"learner"`` (a correction)
``outcome``         (m,)        how the simulator ended it (``"success"``, ``"timeout"``, ...)
==================  ==========  =============================================================

A truncated file, a foreign file, a missing key or a wrong shape raises
:class:`~multipih.exceptions.DataFormatError` naming the file and the problem.
"""

from __future__ import annotations

import math
import os
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from multipih._validate import check_positive
from multipih.control.insertion import InsertionConfig, InsertionController
from multipih.exceptions import ConfigError, DataFormatError
from multipih.geometry import PegHoleSet
from multipih.geometry.derived import equivalent_plane, tip_entry_dip_m
from multipih.model import SceneConfig
from multipih.sim import InitialDeviation, SensorConfig, Sim, SimConfig

__all__ = [
    "COLUMNS",
    "DEMO_FORMAT_TAG",
    "DEMO_FORMAT_VERSION",
    "DRIVERS",
    "PATTERNS",
    "PIVOTS",
    "DemoSet",
    "TeacherConfig",
    "concat_demos",
    "fit_mask",
    "insertion_config",
    "load_demos",
    "pivot_pbar_m",
    "record_demos",
    "save_demos",
    "stage3_start",
    "true_tilt_rad",
    "used_demos",
]

DEMO_FORMAT_TAG = "multipih.demos"
DEMO_FORMAT_VERSION = 2
DRIVERS = ("teacher", "learner")
COLUMNS = ("f_x", "f_z", "m_y", "omega_y")
PATTERNS = ("large_pos", "large_neg", "small")


PIVOTS = ("tips_centroid", "hull_tips")


def pivot_pbar_m(peg_set: PegHoleSet, kind: str = "tips_centroid") -> tuple[float, float, float]:
    """The rotation pivot in {p̄} from CAD geometry [m].

    ``"tips_centroid"`` (the default): the centroid of the peg tips, (x̄, 0, −l) with x̄ the
    layout's mean X_p (x̄ < 0, inside the hull edge; the layout's mean Y_p is near 0 and is
    ignored to keep the pivot in the equivalent plane). Contacts on the hull pair's side (θ > 0)
    and on the far side (θ < 0) then have moments of opposite signs about it, and a turn about it
    does not drag the pegs' tips as a whole sideways. ``"hull_tips"``: the hull pair's tip
    midpoint (0, 0, −l), the axis of the SIMNOTES constant-rate runs; the contacts of θ > 0 pass
    through it, so the impedance sees almost no moment there.
    """
    if kind == "hull_tips":
        return (0.0, 0.0, -peg_set.peg_length_m)
    if kind != "tips_centroid":
        raise ConfigError(f"pivot: expected one of {list(PIVOTS)}, got {kind!r}")
    lay = equivalent_plane(peg_set).layout_p_m(peg_set)
    return (float(lay[:, 0].mean()), 0.0, -peg_set.peg_length_m)


def insertion_config(
    peg_set: PegHoleSet,
    method: str = "E",
    seed: int = 0,
    pivot: str = "tips_centroid",
    contact_within_m: float = 0.003,
) -> InsertionConfig:
    """The stage-3 controller settings used by the demonstrations and by Table III.

    ``contact_within_m``: 3 mm for a start 0.5 mm above the plate at the true tilt (the
    demonstrations); Table III's start clears the worst tilt and passes
    :func:`contact_window_m`."""
    return InsertionConfig(
        method=method,
        seed=seed,
        pivot_pbar_m=pivot_pbar_m(peg_set, pivot),
        slide_until_m=max(peg_set.peg_length_m - 0.004, 0.004),
        finish_after_m=max(peg_set.peg_length_m - 0.002, 0.002),
        contact_within_m=contact_within_m,
    )


def _lowest_tip_m(peg_set: PegHoleSet, tilt_rad: float) -> float:
    """The lowest point of the tilted plate's tips, relative to O_p̄ along the hole axis [m]."""
    lay = equivalent_plane(peg_set).layout_p_m(peg_set)
    ca, sa = math.cos(tilt_rad), math.sin(tilt_rad)
    R_a = np.array([[ca, 0.0, sa], [0.0, 1.0, 0.0], [-sa, 0.0, ca]])
    tips = (lay + np.array([0.0, 0.0, -peg_set.peg_length_m])) @ R_a.T
    return float(tips[:, 2].min()) - peg_set.peg_radius_m * abs(sa)


def _tilt_grid(clear_tilt_rad: float) -> np.ndarray:
    a = abs(float(clear_tilt_rad))
    return np.linspace(-a, a, 41)


def contact_window_m(peg_set: PegHoleSet, clear_tilt_rad: float, gap_m: float = 5e-4) -> float:
    """How far below a start made with ``stage3_start(..., clear_tilt_rad=a)`` the first contact
    can come for a residual tilt within ±a: the gap, plus the spread of the lowest tip over
    those tilts, plus how far a tilted tip dips into its hole's mouth before it touches
    (:func:`~multipih.geometry.derived.tip_entry_dip_m` at ±a), plus 1 mm (as the strategy's
    own window). Deeper than this without a contact, the pegs are in their holes.

    (Without the dip — the window before — a tip at 9.6° on Q1 dipped 1–2 mm into a
    chamfered hole before it touched, past the window: the controller took the pegs for
    fallen in and drove on at the slide speed into the rim; 4 trials of each method saturated
    the sensor or stopped on the force limit 10.5 s in.)"""
    low = [_lowest_tip_m(peg_set, float(v)) for v in _tilt_grid(clear_tilt_rad)]
    dip = tip_entry_dip_m(peg_set, min(abs(float(clear_tilt_rad)), 1.5))
    return gap_m + (max(low) - min(low)) + dip + 1e-3


def stage3_start(
    peg_set: PegHoleSet,
    tilt_rad: float,
    offset_x_m: float,
    gap_m: float = 5e-4,
    pivot: str = "tips_centroid",
    clear_tilt_rad: float | None = None,
) -> InitialDeviation:
    """The state after stage 2 (see the module docstring): the pivot point of the tilted plate
    sits over its aligned position, off by ``offset_x_m`` along X_p.

    The height: the lowest tip ``gap_m`` over the top face at the true tilt (``clear_tilt_rad``
    None: the scripted teacher's demonstrations, which may see the truth), or for the worst tilt
    of magnitude up to ``clear_tilt_rad`` — what a cell that knows only its residual-tilt
    tolerance after stage 2 must clear (Table III's start)."""
    c, s = math.cos(tilt_rad), math.sin(tilt_rad)
    R_y = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    if clear_tilt_rad is None:
        lowest = _lowest_tip_m(peg_set, tilt_rad)
    else:
        lowest = min(_lowest_tip_m(peg_set, float(v)) for v in _tilt_grid(clear_tilt_rad))
    pc = np.array(pivot_pbar_m(peg_set, pivot))
    x0 = float(pc[0] - (R_y @ pc)[0]) + offset_x_m
    return InitialDeviation(grasp_tilt_rad=float(tilt_rad), start_h_m=(x0, 0.0, -lowest + gap_m))


def true_tilt_rad(T_h_p: np.ndarray) -> float:
    """The peg frame's rotation about Y_h in the hole frame (ground truth) [rad]."""
    return math.atan2(float(T_h_p[0, 2]), float(T_h_p[2, 2]))


@dataclass(frozen=True)
class TeacherConfig:
    """The scripted teacher's habits and the demonstration set.

    Attributes:
        n_per_pattern: demonstrations per pattern.
        rate_deg_s: range of the per-demonstration turning rate [°/s].
        rate_wobble: relative amplitude of the rate's slow wander (period 3-6 s).
        gain_per_s: range of the per-demonstration proportional gain near alignment [1/s].
        tremor_deg_s: standard deviation of the tremor on ω_y [°/s].
        tremor_tau_s: time constant of the tremor's low-pass [s].
        large_deg: |θ0| range of the large patterns [°].
        small_deg: |θ0| bound of the small pattern [°].
        offset_mm: |offset| bound along X_p of the demonstrations' starts [mm].
        time_limit_s: length limit of one demonstration [s].
        record_every: keep every n-th step.
        contact_force_n: the teacher starts turning once the reading f_z reaches this [N].
    """

    n_per_pattern: int = 4
    rate_deg_s: tuple[float, float] = (0.8, 1.2)
    gain_per_s: tuple[float, float] = (0.6, 1.0)
    rate_wobble: float = 0.2
    tremor_deg_s: float = 0.1
    tremor_tau_s: float = 0.2
    large_deg: tuple[float, float] = (6.0, 10.0)
    small_deg: float = 1.5
    offset_mm: float = 0.3
    time_limit_s: float = 30.0
    record_every: int = 5
    contact_force_n: float = 1.0

    def __post_init__(self) -> None:
        if not isinstance(self.n_per_pattern, int) or self.n_per_pattern < 1:
            raise ConfigError(f"n_per_pattern: expected an int >= 1, got {self.n_per_pattern!r}")
        for name in ("rate_deg_s", "gain_per_s", "large_deg"):
            lo, hi = getattr(self, name)
            if not 0 < lo <= hi:
                raise ConfigError(f"{name}: expected 0 < low <= high, got {(lo, hi)!r}")
        for name in ("small_deg", "time_limit_s", "tremor_tau_s", "contact_force_n"):
            check_positive(name, getattr(self, name))
        if not 0 <= self.rate_wobble < 1:
            raise ConfigError(f"rate_wobble: expected a value in [0, 1), got {self.rate_wobble!r}")
        if self.tremor_deg_s < 0 or self.offset_mm < 0:
            raise ConfigError(
                f"tremor_deg_s, offset_mm: expected >= 0, got {self.tremor_deg_s}, {self.offset_mm}"
            )
        if not isinstance(self.record_every, int) or self.record_every < 1:
            raise ConfigError(f"record_every: expected an int >= 1, got {self.record_every!r}")


@dataclass(frozen=True, eq=False)
class DemoSet:
    """Demonstrations of one set (the arrays of the file format; see the module docstring)."""

    set_name: str
    drive: str
    chamfer_mm: float
    n_segments: int
    pivot_pbar_m: tuple[float, float, float]
    xi: np.ndarray
    t_s: np.ndarray
    demo: np.ndarray
    wrench_pbar: np.ndarray
    theta_true_rad: np.ndarray
    depth_min_m: np.ndarray
    pattern: np.ndarray
    theta0_rad: np.ndarray
    offset_x_m: np.ndarray
    seed: np.ndarray
    success: np.ndarray
    duration_s: np.ndarray
    omega_exec: np.ndarray
    driver: np.ndarray
    outcome: np.ndarray
    columns: tuple[str, ...] = field(default=COLUMNS)

    def __post_init__(self) -> None:
        _check_shapes(self.__dict__, "DemoSet", ConfigError)

    @property
    def n_demos(self) -> int:
        return int(self.pattern.shape[0])


_PER_STEP = {
    "xi": 4,
    "t_s": None,
    "demo": None,
    "wrench_pbar": 6,
    "theta_true_rad": None,
    "depth_min_m": None,
    "omega_exec": None,
}
_PER_DEMO = (
    "pattern",
    "theta0_rad",
    "offset_x_m",
    "seed",
    "success",
    "duration_s",
    "driver",
    "outcome",
)
_V2_KEYS = ("omega_exec", "driver", "outcome")


def _check_shapes(d: dict[str, Any], where: str, err: type[Exception]) -> None:
    xi = np.asarray(d["xi"])
    if xi.ndim != 2 or xi.shape[1] != 4:
        raise err(f"{where}: xi: expected shape (n, 4), got {xi.shape}")
    n = xi.shape[0]
    for k, width in _PER_STEP.items():
        a = np.asarray(d[k])
        want = (n,) if width is None else (n, width)
        if a.shape != want:
            raise err(f"{where}: {k}: expected shape {want}, got {a.shape}")
    m = np.asarray(d["pattern"]).shape
    if len(m) != 1:
        raise err(f"{where}: pattern: expected shape (m,), got {m}")
    for k in _PER_DEMO:
        a = np.asarray(d[k])
        if a.shape != m:
            raise err(f"{where}: {k}: expected shape {m}, got {a.shape}")
    demo = np.asarray(d["demo"])
    if n and (demo.min() < 0 or demo.max() >= m[0] or np.any(np.diff(demo) < 0)):
        raise err(f"{where}: demo: expected non-decreasing indices in [0, {m[0] - 1}]")
    if not np.all(np.isfinite(xi)):
        raise err(f"{where}: xi: expected finite values")
    bad = sorted(set(np.asarray(d["driver"]).astype(str).tolist()) - set(DRIVERS))
    if bad:
        raise err(f"{where}: driver: expected entries in {list(DRIVERS)}, got {bad}")


def save_demos(demos: DemoSet, path: str | os.PathLike[str]) -> Path:
    """Write a :class:`DemoSet` in the documented ``.npz`` format."""
    p = Path(path)
    arrays = {k: np.asarray(getattr(demos, k)) for k in (*_PER_STEP, *_PER_DEMO)}
    for k in ("pattern", "driver", "outcome"):
        arrays[k] = np.asarray(getattr(demos, k), dtype=str)
    with open(p, "wb") as f:
        np.savez_compressed(
            f,
            format=np.array(DEMO_FORMAT_TAG),
            version=np.array(DEMO_FORMAT_VERSION),
            set_name=np.array(demos.set_name),
            drive=np.array(demos.drive),
            chamfer_mm=np.array(float(demos.chamfer_mm)),
            n_segments=np.array(int(demos.n_segments)),
            pivot_pbar_m=np.asarray(demos.pivot_pbar_m, dtype=float),
            columns=np.array(COLUMNS),
            **arrays,  # type: ignore[arg-type]
        )
    return p


def load_demos(path: str | os.PathLike[str]) -> DemoSet:
    """Read a file written by :func:`save_demos`.

    Raises:
        DataFormatError: If the file is missing, truncated, foreign, of another version, lacks a
            key or has an array of the wrong shape.
    """
    p = Path(path)
    need = (
        "version",
        "set_name",
        "drive",
        "chamfer_mm",
        "n_segments",
        "pivot_pbar_m",
        "columns",
        *_PER_STEP,
        *_PER_DEMO,
    )
    try:
        with open(p, "rb") as fh:
            data = np.load(fh, allow_pickle=False)
            if not isinstance(data, np.lib.npyio.NpzFile):
                raise DataFormatError(f"{p}: a single .npy array, not a demonstrations file")
            with data:
                files = set(data.files)
                if "format" not in files or str(data["format"][()]) != DEMO_FORMAT_TAG:
                    raise DataFormatError(
                        f"{p}: not a multipih demonstrations file (expected format "
                        f"{DEMO_FORMAT_TAG!r}; keys: {sorted(files)})"
                    )
                if "version" not in files:
                    raise DataFormatError(f"{p}: missing key(s) ['version']")
                version = int(data["version"][()])
                if version not in (1, DEMO_FORMAT_VERSION):
                    raise DataFormatError(
                        f"{p}: unsupported demonstrations version {version} "
                        f"(expected 1 or {DEMO_FORMAT_VERSION})"
                    )
                want = (
                    need
                    if version == DEMO_FORMAT_VERSION
                    else tuple(k for k in need if k not in _V2_KEYS)
                )
                missing = [k for k in want if k not in files]
                if missing:
                    raise DataFormatError(f"{p}: missing key(s) {missing}")
                d = {k: data[k] for k in want}
    except DataFormatError:
        raise
    except FileNotFoundError:
        raise DataFormatError(f"{p}: no such file") from None
    except (
        zipfile.BadZipFile,
        zlib.error,
        EOFError,
        OSError,
        ValueError,
        KeyError,
        TypeError,
    ) as exc:
        raise DataFormatError(f"{p}: damaged, truncated or not an .npz file ({exc})") from None
    if version == 1:  # every demonstration by the teacher; the executed ω_y is ξ's
        m1 = np.asarray(d["pattern"]).shape
        xi1 = np.asarray(d["xi"])
        ok = xi1.ndim == 2 and xi1.shape[1] == 4
        d["omega_exec"] = xi1[:, 3] if ok else np.zeros(xi1.shape[:1])
        d["driver"] = np.full(m1, "teacher")
        d["outcome"] = np.where(np.asarray(d["success"], dtype=bool), "success", "unknown")
    cols = tuple(str(c) for c in d["columns"])
    if cols != COLUMNS:
        raise DataFormatError(f"{p}: columns: expected {list(COLUMNS)}, got {list(cols)}")
    _check_shapes(d, str(p), DataFormatError)
    if d["pivot_pbar_m"].shape != (3,):
        raise DataFormatError(
            f"{p}: pivot_pbar_m: expected shape (3,), got {d['pivot_pbar_m'].shape}"
        )
    return DemoSet(
        set_name=str(d["set_name"][()]),
        drive=str(d["drive"][()]),
        chamfer_mm=float(d["chamfer_mm"][()]),
        n_segments=int(d["n_segments"][()]),
        pivot_pbar_m=tuple(float(v) for v in d["pivot_pbar_m"]),  # type: ignore[arg-type]
        xi=d["xi"].astype(float),
        t_s=d["t_s"].astype(float),
        demo=d["demo"].astype(np.int64),
        wrench_pbar=d["wrench_pbar"].astype(float),
        theta_true_rad=d["theta_true_rad"].astype(float),
        depth_min_m=d["depth_min_m"].astype(float),
        pattern=d["pattern"].astype(str),
        theta0_rad=d["theta0_rad"].astype(float),
        offset_x_m=d["offset_x_m"].astype(float),
        seed=d["seed"].astype(np.int64),
        success=d["success"].astype(bool),
        duration_s=d["duration_s"].astype(float),
        omega_exec=np.asarray(d["omega_exec"]).astype(float),
        driver=np.asarray(d["driver"]).astype(str),
        outcome=np.asarray(d["outcome"]).astype(str),
    )


def _one_demo(
    sim: Sim,
    peg_set: PegHoleSet,
    teacher: TeacherConfig,
    pattern: str,
    seed: int,
    learner: tuple[Any, Any] | None = None,
) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    lo, hi = teacher.large_deg
    if pattern == "large_pos":
        theta0 = math.radians(rng.uniform(lo, hi))
    elif pattern == "large_neg":
        theta0 = -math.radians(rng.uniform(lo, hi))
    else:
        theta0 = math.radians(rng.uniform(-teacher.small_deg, teacher.small_deg))
    offset = rng.uniform(-teacher.offset_mm, teacher.offset_mm) * 1e-3
    rate0 = math.radians(rng.uniform(*teacher.rate_deg_s))
    wobble_w = 2 * math.pi / rng.uniform(3.0, 6.0)
    wobble_ph = rng.uniform(0, 2 * math.pi)
    gain = rng.uniform(*teacher.gain_per_s)
    sigma = math.radians(teacher.tremor_deg_s)
    obs = sim.reset(seed=seed, deviation=stage3_start(peg_set, theta0, offset))
    if learner is None:
        ctrl = InsertionController(insertion_config(peg_set, "A", seed))
    else:  # a correction: the learned skill drives, the teacher only labels
        ctrl = InsertionController(insertion_config(peg_set, "E", seed), learner[0], learner[1])
    ctrl.reset(obs)
    a = sim.dt_s / teacher.tremor_tau_s
    tremor = 0.0
    touched = False
    rows: list[tuple[Any, ...]] = []
    k = 0
    while not sim.done:
        gt = sim.ground_truth()
        theta = true_tilt_rad(gt.T_h_p)
        tremor += a * (sigma * math.sqrt(2.0 / a) * rng.standard_normal() - tremor)
        rate = rate0 * (1.0 + teacher.rate_wobble * math.sin(wobble_w * obs.t_s + wobble_ph))
        touched = touched or float(obs.wrench_pbar[2]) >= teacher.contact_force_n
        if touched:  # like a person: first make contact, then turn
            omega = -math.copysign(min(rate, gain * abs(theta)), theta) + tremor
        else:
            omega = 0.0
        if learner is None:
            inc = ctrl.step_with_omega(obs, omega)
        else:
            inc = ctrl.step(obs)
        if k % teacher.record_every == 0:
            w = obs.wrench_pbar
            rows.append(
                (obs.t_s, w.copy(), omega, theta, float(gt.peg_depth_m.min()), ctrl.last_omega_y)
            )
        obs = sim.step(inc)
        k += 1
    t = np.array([r[0] for r in rows])
    w6 = np.array([r[1] for r in rows])
    om = np.array([r[2] for r in rows])
    return {
        "t_s": t,
        "wrench_pbar": w6,
        "xi": np.column_stack([w6[:, 0], w6[:, 2], w6[:, 4], om]),
        "theta_true_rad": np.array([r[3] for r in rows]),
        "depth_min_m": np.array([r[4] for r in rows]),
        "omega_exec": np.array([r[5] for r in rows]),
        "theta0_rad": theta0,
        "offset_x_m": offset,
        "success": sim.outcome.success,
        "duration_s": sim.outcome.t_s,
        "outcome": sim.outcome.kind.value,
    }


@dataclass(frozen=True)
class _DemoTask:
    """One demonstration to run (picklable, for a worker process)."""

    peg_set: PegHoleSet
    drive: str
    n_segments: int
    teacher: TeacherConfig
    sensor: SensorConfig
    pattern: str
    seed: int
    learner: tuple[Any, Any] | None


#: the simulator of this process, by scene (a worker runs many demonstrations on one)
_SIMS: dict[tuple[Any, ...], Sim] = {}


def _run_demo_task(
    task: _DemoTask, cache: dict[tuple[Any, ...], Sim] | None = None
) -> dict[str, Any]:
    """Run one demonstration on the cached simulator of its scene (a worker's: ``_SIMS``)."""
    sims = _SIMS if cache is None else cache
    key = (task.peg_set, task.drive, task.n_segments, task.teacher.time_limit_s, task.sensor)
    sim = sims.get(key)
    if sim is None:
        sims.clear()  # one scene at a time: a Sim holds a MuJoCo model and data
        sim = Sim(
            task.peg_set,
            SceneConfig(drive=task.drive, n_segments=task.n_segments),
            SimConfig(time_limit_s=task.teacher.time_limit_s),
            task.sensor,
        )
        sims[key] = sim
    rec = _one_demo(sim, task.peg_set, task.teacher, task.pattern, task.seed, task.learner)
    rec["seed"] = task.seed
    return rec


def record_demos(
    peg_set: PegHoleSet,
    teacher: TeacherConfig | None = None,
    *,
    drive: str = "wrist",
    seed: int = 0,
    sensor: SensorConfig | None = None,
    n_segments: int = 16,
    learner: tuple[Any, Any] | None = None,
    processes: int = 1,
) -> DemoSet:
    """Run the teacher's demonstrations of every pattern on one set (seeded).

    With ``learner = (regressor, S)`` they are corrections: the skill (Algorithm 1, method E,
    with that regressor and compliant set) drives and the teacher's ω_y is only recorded (ξ's
    last column; ``driver = "learner"``).

    ``processes`` > 1 runs the demonstrations in that many worker processes (one simulator each,
    one BLAS thread): each demonstration depends on its own seed only, so the set is the same
    as in one process (tested).
    """
    tc = teacher or TeacherConfig()
    if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise ConfigError(f"processes: expected an int >= 1, got {processes!r}")
    seeds = np.random.SeedSequence(seed).generate_state(len(PATTERNS) * tc.n_per_pattern)
    pats = [pattern for pattern in PATTERNS for _ in range(tc.n_per_pattern)]
    tasks = [
        _DemoTask(peg_set, drive, n_segments, tc, sensor or SensorConfig(), pat, int(sd), learner)
        for pat, sd in zip(pats, seeds, strict=True)
    ]
    if processes == 1 or len(tasks) <= 1:
        local: dict[tuple[Any, ...], Sim] = {}
        per = [_run_demo_task(t, local) for t in tasks]
    else:
        from multipih.experiment.runner import process_pool

        with process_pool(min(processes, len(tasks))) as pool:
            per = list(pool.map(_run_demo_task, tasks))
    cat = {k: np.concatenate([r[k] for r in per]) for k in _PER_STEP if k != "demo"}
    demo_idx = np.concatenate([np.full(r["t_s"].shape[0], j) for j, r in enumerate(per)])
    return DemoSet(
        set_name=peg_set.name,
        drive=drive,
        chamfer_mm=float(peg_set.chamfer_mm),
        n_segments=int(n_segments),
        pivot_pbar_m=pivot_pbar_m(peg_set),
        demo=demo_idx.astype(np.int64),
        pattern=np.array(pats),
        theta0_rad=np.array([r["theta0_rad"] for r in per]),
        offset_x_m=np.array([r["offset_x_m"] for r in per]),
        seed=np.array([r["seed"] for r in per], dtype=np.int64),
        success=np.array([r["success"] for r in per], dtype=bool),
        duration_s=np.array([r["duration_s"] for r in per]),
        driver=np.full(len(per), "teacher" if learner is None else "learner"),
        outcome=np.array([r["outcome"] for r in per]),
        **cat,  # type: ignore[arg-type]
    )


def concat_demos(first: DemoSet, *more: DemoSet) -> DemoSet:
    """One set of demonstrations from several of the same scene (e.g. demonstrations followed by
    corrections); the demonstration indices of the later ones are shifted.

    Raises:
        ConfigError: If the sets differ in set, drive, chamfer, ring segments or pivot.
    """
    parts = (first, *more)
    for d in more:
        same = (
            d.set_name == first.set_name
            and d.drive == first.drive
            and abs(d.chamfer_mm - first.chamfer_mm) < 1e-12
            and d.n_segments == first.n_segments
            and np.allclose(d.pivot_pbar_m, first.pivot_pbar_m)
        )
        if not same:
            raise ConfigError(
                f"concat_demos: expected demonstrations of one scene, got {first.set_name}/"
                f"{first.drive}/{first.chamfer_mm} mm/{first.n_segments} and {d.set_name}/"
                f"{d.drive}/{d.chamfer_mm} mm/{d.n_segments}"
            )
    shift = np.cumsum([0] + [p.n_demos for p in parts[:-1]])
    cat: dict[str, Any] = {
        k: np.concatenate([getattr(p, k) for p in parts]) for k in (*_PER_STEP, *_PER_DEMO)
    }
    cat["demo"] = np.concatenate([p.demo + o for p, o in zip(parts, shift, strict=True)])
    return DemoSet(
        set_name=first.set_name,
        drive=first.drive,
        chamfer_mm=first.chamfer_mm,
        n_segments=first.n_segments,
        pivot_pbar_m=first.pivot_pbar_m,
        **cat,
    )


def used_demos(demos: DemoSet) -> np.ndarray:
    """Per demonstration, whether a skill is fitted on it: the teacher's successful ones (a
    failed one is discarded, as a person's would be) and every correction the simulator did not
    stop for force (a correction that stalled until the time limit is where the labels are
    needed most)."""
    return np.where(
        demos.driver == "teacher", demos.success, demos.outcome != "force_limit"
    ).astype(bool)


def fit_mask(demos: DemoSet) -> np.ndarray:
    """The recorded steps a skill is fitted on: those of :func:`used_demos`."""
    return used_demos(demos)[demos.demo]
