"""multipih: robotic multiple peg-in-hole insertion guided by force/torque.

Notation used across the package:

- Frames: ``world``; ``h`` the hole-plate frame (origin on the hole plate's top face at the
  hull pair's midpoint, Z_h up the hole axis); ``p`` the peg frame (origin O_p at the hull pair's
  midpoint on the peg roots, Z_p up the peg axis away from the tips, X_p in the equivalent plane
  pointing outward past the hull edge, Y_p along the hull edge); ``flange`` the robot flange;
  ``ft`` the force/torque sensor site. ``T_a_b`` is the pose of frame b in frame a (4x4).
- Units: SI everywhere in code (m, rad, s, N, N·m, kg) unless the name says otherwise
  (``_mm``, ``_deg``, ``_um``). Spec TOML files are written in millimetres with ``_mm`` keys.
- Wrench order: (f_x, f_y, f_z, m_x, m_y, m_z); twist/pose increment order (x, y, z, α, β, γ).
"""

from __future__ import annotations

import os as _os

__version__ = "0.1.0"

# MuJoCo picks its OpenGL backend when it is first imported: on a machine without a display the
# offscreen renderer (the RL environment's tool cameras) needs EGL. A user's choice is kept.
if not _os.environ.get("MUJOCO_GL") and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "egl"

from multipih.exceptions import (
    CommandError,
    ConfigError,
    DataFormatError,
    EstimationError,
    KinematicsError,
    ModelBuildError,
    MultipihError,
    NotFittedError,
    SensorError,
    SpecError,
)

__all__ = [
    "CommandError",
    "ConfigError",
    "DataFormatError",
    "EstimationError",
    "KinematicsError",
    "ModelBuildError",
    "MultipihError",
    "NotFittedError",
    "SensorError",
    "SpecError",
    "__version__",
]
