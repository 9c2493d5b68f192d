"""The stage-2 moment model checked against MuJoCo's measured (noise-free) wrench.

Short wrist-drive presses on Q1–Q3 (ideal sensor, 96 ring boxes): a static hold, and the
rocking press of the estimation protocol. Findings these tests pin down (docs/estimation.md):

- a static hold leaves friction statically indeterminate and MuJoCo carries almost none: the
  measured m_y equals the frictionless model;
- while the plate turns slowly about Y_p̄ (θ growing), friction slides at its limit and the
  3-D wedge model (μ/ρ at N2) fits; the paper's planar model does not.
"""

from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np
import pytest

from multipih.estimation import (
    CalibrationSamples,
    estimate_friction,
    predict_moment_y_pbar,
)
from multipih.experiment.estimation import PressProtocol, geometry_of, press_trial
from multipih.geometry import load_set

Q1 = load_set("Q1")
GEOM = geometry_of(Q1)
MU = Q1.friction
TILTS_DEG = {
    "Q1": (22.0, 30.0, 40.0, 50.0, 58.0),
    "Q2": (25.0, 32.0, 40.0, 48.0),
    "Q3": (22.0, 35.0, 48.0, 58.0),
}


def _spec(theta_deg: float, protocol: PressProtocol, set_name: str = "Q1") -> dict[str, object]:
    ps = load_set(set_name)
    return {
        "id": f"t{theta_deg:.0f}",
        "kind": "cal",
        "set": set_name,
        "friction": None,
        "noise": False,
        "drive": "wrist",
        "protocol": asdict(protocol),
        "theta_rad": math.radians(theta_deg),
        "seed": 0,
        "peg_diameter_mm": ps.peg_diameter_mm,
        "hole_diameter_mm": ps.hole_diameter_mm,
    }


def _mean(rec: dict[str, object]) -> tuple[float, float, float, float]:
    fx = float(np.mean(rec["fx_h_true"]))  # type: ignore[arg-type]
    fz = float(np.mean(rec["fz_h_true"]))  # type: ignore[arg-type]
    my = float(np.mean(rec["my_true"]))  # type: ignore[arg-type]
    return fx, fz, my, float(rec["plate_tilt_mean_rad"])  # type: ignore[arg-type]


@pytest.fixture(scope="module", params=sorted(TILTS_DEG))
def rocking(request: pytest.FixtureRequest) -> tuple[str, list[tuple[float, float, float, float]]]:
    proto = PressProtocol()
    out = []
    for deg in TILTS_DEG[request.param]:
        rec = press_trial(_spec(deg, proto, request.param))
        assert "error" not in rec, rec.get("error")
        out.append(_mean(rec))
    return request.param, out


def test_static_hold_carries_no_friction_moment() -> None:
    proto = PressProtocol(rock_rate_rad_s=0.0)
    for deg in (25.0, 45.0):
        rec = press_trial(_spec(deg, proto))
        assert "error" not in rec
        fx, fz, my, th = _mean(rec)
        frictionless = float(predict_moment_y_pbar(fx, fz, th, 0.0, GEOM))
        at_limit = float(predict_moment_y_pbar(fx, fz, th, MU, GEOM))
        assert abs(my - frictionless) < 0.03 * abs(frictionless)
        assert abs(my - at_limit) > 5 * abs(my - frictionless)


def _r2(y: np.ndarray, pred: np.ndarray) -> float:
    return 1.0 - float(np.sum((y - pred) ** 2) / np.sum((y - y.mean()) ** 2))


def test_rocking_press_matches_the_wedge_model_with_r2_above_0_95(
    rocking: tuple[str, list[tuple[float, float, float, float]]],
) -> None:
    name, data = rocking
    ps = load_set(name)
    geom = geometry_of(ps)
    fx, fz, my, th = (np.array(c) for c in zip(*data, strict=True))
    wedge = predict_moment_y_pbar(fx, fz, th, ps.friction, geom, wedge=True)
    planar = predict_moment_y_pbar(fx, fz, th, ps.friction, geom, wedge=False)
    r2_wedge, r2_planar = _r2(my, wedge), _r2(my, planar)
    assert r2_wedge >= 0.95
    assert r2_wedge > r2_planar
    # the press held the two-point state: the pegs stayed on their rims
    assert np.all(fz > 5.0)


def test_friction_fit_on_rocking_presses_recovers_mu(
    rocking: tuple[str, list[tuple[float, float, float, float]]],
) -> None:
    name, data = rocking
    ps = load_set(name)
    fx, fz, my, th = (np.array(c) for c in zip(*data, strict=True))
    fe = estimate_friction(CalibrationSamples(fx, fz, my, th), geometry_of(ps), mu0=0.4)
    assert fe.success, fe.message
    assert abs(fe.value - ps.friction) <= 0.02
