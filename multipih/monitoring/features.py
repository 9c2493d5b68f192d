"""What a contact-state monitor sees: seed 000's twelve signals, from measurements only.

Seed 000 monitors the state from the wrist wrench and the part's pose. Here the twelve signals
of one control step are the measured wrench in {p̄} (f_x, f_y, f_z, m_x, m_y, m_z) and the
measured pose of the part through the nominal grasp — O_p̄'s position in the nominal hole frame
and {p̄}'s rotation vector in it (x, y, z, r_x, r_y, r_z) — in N, N·m, mm and degrees (one
scale per kind, so that a GMM's covariances are not dominated by the units).

**Two frames for the tilts** (:data:`POSE_FRAMES`). ``"pbar"``: {p̄}'s rotation, as recorded
— {p̄} is fixed to the flange, and the pegs are turned from it about Y_p̄ by the grasp tilt θ
(T_p = T_p̄ R_y(θ), up to the grasp's out-of-plane errors), which the cell knows only as its
belief θ₀ ± 10°. ``"believed"``: the rotation of the *believed* peg frame T_p̄ R_y(θ_b), θ_b the
grasp tilt the cell believes at that step — θ₀ until stage 2's estimate, θ̂ (MAE 0.2–0.5°)
after it (:func:`in_believed_frame`, ``signals(..., theta_belief_rad=)``). The position is the
same in both (the frames share the origin).
"""

from __future__ import annotations

import numpy as np

from multipih.exceptions import ConfigError
from multipih.geometry.transforms import inv_T, roty, so3_exp, so3_log
from multipih.sim.types import Observation

#: the twelve signals, in order
SIGNALS = (
    "f_x_n",
    "f_y_n",
    "f_z_n",
    "m_x_nm",
    "m_y_nm",
    "m_z_nm",
    "x_mm",
    "y_mm",
    "z_mm",
    "r_x_deg",
    "r_y_deg",
    "r_z_deg",
)
N_SIGNALS = len(SIGNALS)

#: the signals the cell's hole-pose uncertainty does not shift: the wrench, the height along the
#: hole axis and the two tilts. The pose's x, y and r_z are measured in the *nominal* hole
#: frame, and the true hole lies ±2 mm and ±3° about it (the honest protocol, seed 004's
#: production line more): in those three the episode's drawn hole pose is as large as the
#: plate's motion within a contact state, so a monitor fitted on some episodes learns their
#: hole poses. The plate sits on the table: its height is not drawn. (The tilts carry the
#: grasp's error, ±10° about θ₀ in r_y, against the ~40° the plate turns between the
#: constrained state and the insertion: kept.)
HOLE_INVARIANT_SIGNALS = tuple(s for s in SIGNALS if s not in ("x_mm", "y_mm", "r_z_deg"))


#: the frames the tilts r_x, r_y, r_z can be in (see the module docstring)
POSE_FRAMES = ("pbar", "believed")


def signals(
    obs: Observation, T_world_h: np.ndarray, theta_belief_rad: float | None = None
) -> np.ndarray:
    """The twelve signals of one step (see the module docstring); ``T_world_h`` is the
    *nominal* hole frame (what the cell knows). With ``theta_belief_rad`` (θ_b [rad]) the tilts
    are the believed peg frame's, else {p̄}'s."""
    return signals_in(
        obs, inv_T(np.asarray(T_world_h, dtype=float)), np.empty(N_SIGNALS), theta_belief_rad
    )


def signals_in(
    obs: Observation,
    T_h_world: np.ndarray,
    out: np.ndarray,
    theta_belief_rad: float | None = None,
) -> np.ndarray:
    """:func:`signals` with the nominal hole frame's inverse given, written into ``out`` (the
    in-loop monitor keeps both)."""
    T = T_h_world @ obs.T_world_pbar
    out[:6] = obs.wrench_pbar
    out[6:9] = T[:3, 3] * 1e3
    out[9:] = _tilts_deg(T[:3, :3], theta_belief_rad)
    return out


def _tilts_deg(R_h_pbar: np.ndarray, theta_belief_rad: float | None) -> np.ndarray:
    """r_x, r_y, r_z [deg] of {p̄} (``None``) or of the believed peg frame {p̄} R_y(θ_b)."""
    R = R_h_pbar if theta_belief_rad is None else R_h_pbar @ roty(theta_belief_rad)
    return np.degrees(so3_log(R))


def in_believed_frame(X: np.ndarray, theta_belief_rad: np.ndarray) -> np.ndarray:
    """Recorded signals (tilts in {p̄}) with the tilts of the believed peg frame T_p̄ R_y(θ_b),
    θ_b per sample [rad] (a copy; the wrench and the position unchanged)."""
    A = check_signals("X", X)
    th = np.asarray(theta_belief_rad, dtype=float).reshape(-1)
    if th.shape != (A.shape[0],) or not np.all(np.isfinite(th)):
        raise ConfigError(
            f"theta_belief_rad: expected {A.shape[0]} finite angles [rad], got shape {th.shape}"
        )
    out = A.copy()
    for k in range(A.shape[0]):
        out[k, 9:12] = _tilts_deg(so3_exp(np.radians(A[k, 9:12])), float(th[k]))
    return out


def check_signals(name: str, X: object, n: int = N_SIGNALS) -> np.ndarray:
    """``X`` as a finite float array of shape (N, n), else a ConfigError naming ``name``."""
    try:
        A = np.asarray(X, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(f"{name}: expected a numeric array, got {type(X).__name__}") from None
    if A.ndim == 1 and A.shape[0] == n:
        A = A[None, :]
    if A.ndim != 2 or A.shape[1] != n:
        raise ConfigError(f"{name}: expected shape (N, {n}), got {A.shape}")
    if A.shape[0] == 0:
        raise ConfigError(f"{name}: expected at least one sample, got none")
    if not np.all(np.isfinite(A)):
        k = int(np.argwhere(~np.isfinite(A))[0][0])
        raise ConfigError(f"{name}: expected finite values, row {k} has NaN or inf")
    return A
