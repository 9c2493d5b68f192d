"""The MuJoCo contact and solver settings that make 0.03 mm clearance behave — in one place.

Measured (``../shared/SIMNOTES.md`` and ``multipih validate-sim``):

- ``ccd_tolerance`` <= 1e-8 is essential: at MuJoCo's default 1e-6, cylinder-vs-box normals came
  out wrong at sub-µm gaps (spurious jams, kN forces).
- A ramped impedance (solimp dmin 0.1 rising to 0.99 over ``width`` ~ clearance/3) keeps
  penetration at a few µm without F/T chatter; MuJoCo's default solref/solimp penetrate 4–6x the
  clearance.
- ``margin`` must stay 0 (it is an activation distance summed over both geoms and blocks
  insertion), the friction cone elliptic (pyramidal biases friction and chatters).
- A 2 ms step with solref 0.004 stays smooth and is twice as fast as 1 ms with 0.002.

**Options that follow the part** (:meth:`PhysicsOptions.for_set`, what a scene uses unless it is
given options): the settings above were tuned on 0.03 mm radial clearance, and are kept exactly
for every part at or above it (Q1–Q3, THT4: bit-identical). Below it, validate-sim's penetration
limit (clearance / 3) shrinks with the clearance while the contact forces do not, so the contact
is made stiffer in proportion: the impedance ramp's width and the solref time constant scale with
c / 0.03 mm (the steady penetration under a given force scales with the time constant squared
and the ramp width), and the physics step shrinks to keep the time constant ≥ 2 steps (MuJoCo's
stability rule) at a whole number of steps per 2 ms control period. That costs physics time: 1 ms
steps (2 per control period) at c ≥ 0.015 mm, 0.5 ms (4) down to 0.01 mm — measured in
docs/sets.md ("Physics that follows the part").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco

from multipih._validate import check_positive, check_range

if TYPE_CHECKING:
    from multipih.geometry import PegHoleSet

#: the radial clearance the default options were tuned on [mm]; at or above it they apply as
#: they are
REFERENCE_CLEARANCE_MM = 0.03
#: the control period the physics step must divide [s] (SimConfig.control_period_s)
CONTROL_PERIOD_S = 0.002
#: physics steps per control period the finer options may use
_SUBSTEPS = (1, 2, 4, 5, 8, 10)


@dataclass(frozen=True)
class PhysicsOptions:
    """Solver and contact settings for the peg-hole scene.

    Attributes:
        timestep_s: physics step [s].
        solref_timeconst_s: contact solref time constant [s] (~2x the timestep).
        solref_dampratio: contact solref damping ratio.
        solimp_dmin, solimp_dmax: impedance at zero and full penetration width.
        solimp_width_m: penetration over which impedance ramps from dmin to dmax [m].
        iterations: Newton solver iterations.
        tolerance: solver tolerance.
        ccd_tolerance: convex collision tolerance (keep <= 1e-8).
        ccd_iterations: convex collision iterations.
        torsional_friction, rolling_friction: the 2nd and 3rd friction coefficients.
        condim: contact dimensionality (3 = sliding friction).
    """

    timestep_s: float = 0.002
    solref_timeconst_s: float = 0.004
    solref_dampratio: float = 1.0
    solimp_dmin: float = 0.1
    solimp_dmax: float = 0.9995
    solimp_width_m: float = 5e-6
    iterations: int = 100
    tolerance: float = 1e-8
    ccd_tolerance: float = 1e-9
    ccd_iterations: int = 50
    torsional_friction: float = 0.005
    rolling_friction: float = 0.0001
    condim: int = 3

    def __post_init__(self) -> None:
        check_range("timestep_s", self.timestep_s, 1e-5, 0.01)
        check_positive("solref_timeconst_s", self.solref_timeconst_s)
        check_positive("solref_dampratio", self.solref_dampratio)
        check_range("solimp_dmin", self.solimp_dmin, 0.0, 1.0, lo_open=True, hi_open=True)
        check_range("solimp_dmax", self.solimp_dmax, self.solimp_dmin, 1.0, hi_open=True)
        check_positive("solimp_width_m", self.solimp_width_m)
        check_range("iterations", self.iterations, 1, 10000)
        check_positive("tolerance", self.tolerance)
        check_range("ccd_tolerance", self.ccd_tolerance, 0.0, 1e-6, lo_open=True)
        check_range("ccd_iterations", self.ccd_iterations, 1, 10000)
        if self.condim not in (1, 3, 4, 6):
            from multipih.exceptions import ConfigError

            raise ConfigError(f"condim: expected one of 1, 3, 4, 6, got {self.condim!r}")

    @classmethod
    def for_set(cls, peg_set: PegHoleSet) -> PhysicsOptions:
        """The options for a part: the defaults at or above :data:`REFERENCE_CLEARANCE_MM` of
        radial clearance (Q1–Q3 and THT4 get them exactly), stiffer contact and a finer step
        below it (module docstring)."""
        return cls.for_clearance_mm(peg_set.radial_clearance_mm)

    @classmethod
    def for_clearance_mm(cls, clearance_mm: float) -> PhysicsOptions:
        """:meth:`for_set` from the radial clearance alone [mm]."""
        base = cls()
        c = check_positive("clearance_mm", clearance_mm)
        # (Q1's 14.01 − 13.95 is 0.0299999… in floating point: a µm-fraction tolerance)
        if c >= REFERENCE_CLEARANCE_MM - 1e-6:
            return base
        ratio = math.sqrt(c / REFERENCE_CLEARANCE_MM)
        timeconst = base.solref_timeconst_s * ratio
        # whole steps per control period, at least 2 per time constant, and a step the MJCF
        # text writes exactly (2, 1, 0.5, 0.4, 0.25, 0.2 ms)
        need = math.ceil(2.0 * CONTROL_PERIOD_S / timeconst - 1e-9)
        n_sub = next((n for n in _SUBSTEPS if n >= need), _SUBSTEPS[-1])
        return cls(
            timestep_s=CONTROL_PERIOD_S / n_sub,
            solref_timeconst_s=timeconst,
            solimp_width_m=base.solimp_width_m * ratio,
        )

    @property
    def solref(self) -> tuple[float, float]:
        return (self.solref_timeconst_s, self.solref_dampratio)

    @property
    def solimp(self) -> tuple[float, float, float, float, float]:
        return (self.solimp_dmin, self.solimp_dmax, self.solimp_width_m, 0.5, 2.0)

    def apply(self, spec: mujoco.MjSpec) -> None:
        """Write the global options into a spec."""
        opt = spec.option
        opt.timestep = self.timestep_s
        opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
        opt.impratio = 1.0
        opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
        opt.iterations = int(self.iterations)
        opt.tolerance = self.tolerance
        opt.ccd_tolerance = self.ccd_tolerance
        opt.ccd_iterations = int(self.ccd_iterations)
        # native CCD and multi-CCD are on unless disabled: make sure they are.
        opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_NATIVECCD)
        opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_MULTICCD)

    def contact_geom(self, geom: mujoco.MjsGeom, friction: float) -> None:
        """Set the contact parameters of one colliding geom."""
        geom.condim = int(self.condim)
        geom.friction = [friction, self.torsional_friction, self.rolling_friction]
        geom.solref = list(self.solref)
        geom.solimp = list(self.solimp)
        geom.margin = 0.0
        geom.gap = 0.0
