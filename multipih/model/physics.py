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
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco

from multipih._validate import check_positive, check_range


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
