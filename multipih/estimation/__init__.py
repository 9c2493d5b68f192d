"""multipih.estimation: stage-2 quasi-static moment model, friction and tilt estimators.

numpy + scipy only. Wrenches are the wrench the environment exerts on the peg plate, at O_p,
in the nominal peg frame {p̄} unless a name says ``_p`` (true peg frame).
"""

from __future__ import annotations

from multipih.estimation.friction import CalibrationSamples, FrictionEstimate, estimate_friction
from multipih.estimation.statics import (
    ContactForces,
    ContactGeometry,
    PegHoleGeometry,
    contact_geometry,
    moment_coefficients_p,
    moment_coefficients_pbar,
    moment_small_angle_p,
    predict_moment_y_p,
    predict_moment_y_pbar,
    root_offset_m,
    solve_contact_forces_pbar,
    tip_offset_m,
    wrench_p_from_pbar,
    wrench_pbar_from_p,
)
from multipih.estimation.tilt import (
    TiltEstimate,
    TiltGrid,
    estimate_tilt,
    estimate_tilt_steps,
    tilt_grid,
)

__all__ = [
    "CalibrationSamples",
    "ContactForces",
    "ContactGeometry",
    "FrictionEstimate",
    "PegHoleGeometry",
    "TiltEstimate",
    "TiltGrid",
    "contact_geometry",
    "estimate_friction",
    "estimate_tilt",
    "estimate_tilt_steps",
    "moment_coefficients_p",
    "moment_coefficients_pbar",
    "moment_small_angle_p",
    "predict_moment_y_p",
    "predict_moment_y_pbar",
    "root_offset_m",
    "solve_contact_forces_pbar",
    "tilt_grid",
    "tip_offset_m",
    "wrench_p_from_pbar",
    "wrench_pbar_from_p",
]
