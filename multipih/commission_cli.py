"""Commission a new part in one command: `multipih commission --set part.toml --out DIR`.

The physics self-check, the supported tilt range and θ₀, stage 2's friction calibration (μ*),
scripted demonstrations with a correction round, the GMM/BIC fit and the compliant set S, and a
validation run of whole episodes — into one resumable skill bundle that ``multipih demo --skill
DIR`` and ``multipih experiment pipeline --skill DIR`` load
(:mod:`multipih.experiment.commission`).
"""

from __future__ import annotations

from multipih.experiment.commission import add_arguments, run

__all__ = ["add_arguments", "run"]
