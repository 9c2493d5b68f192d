"""The true contact state of an insertion, from the simulator's ground truth (for scoring).

The monitors of seeds 000 and 003 recognise the contact state from the wrench; the simulator
knows the truth of every step, which the papers never had. :func:`label_state` turns one
:class:`~multipih.sim.types.GroundTruth` into one of six states:

======================  =========================================================================
state                   rule (first that applies, top to bottom)
======================  =========================================================================
``SEATED``              every peg's tip at least ``l − seated_tol_m`` deep
``FREE``                no contact between the peg plate (pegs, underside) and the hole plate,
                        and no tip below the top face
``TOUCH``               otherwise, unless both hull pegs are in their holes: first contact, a
                        rim, the top face (stage 1's search), one peg in
``CONSTRAINED``         both hull pegs in their holes and the plate tilted by at least
                        ``constrained_min_tilt_deg`` (stages 1–2: θ = 20°–60°)
``TILTED``              hull pegs in, tilt between ``aligned_max_tilt_deg`` and that (stage 3's
                        tilted partial insertion, the paper's first insertion mode; its residual
                        tilt is ≤ 10°)
``ALIGNED``             every peg in its hole and the plate within ``aligned_max_tilt_deg`` of
                        upright (sliding in); upright with a peg not in is ``TOUCH``
======================  =========================================================================

A peg is **in its hole** when it touches that hole's own ring (a contact between ``peg{k}`` and
a ``hole{k}_…`` geom: in the constrained state the tilted tip dips into the mouth by a fraction
of a millimetre, its centre still above the top face) or its tip centre is below the top face
within the hole's mouth (``R + chamfer`` from the axis; loose pegs slide without touching). The
tilt is the angle between the peg plate's and the hole plate's normals (true frames).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from multipih._validate import check_nonneg, check_positive
from multipih.exceptions import ConfigError
from multipih.geometry import PegHoleSet, hull_pair
from multipih.sim.types import GroundTruth

#: geom name prefixes of the two parts (multipih.model.scene)
PEG_GEOMS = ("peg",)  # peg0.. and peg_disc (the plate's underside)
HOLE_GEOMS = ("hole",)  # hole0_seg0.., hole_top_surface, hole_bottom


class ContactState(enum.IntEnum):
    FREE = 0
    TOUCH = 1
    CONSTRAINED = 2
    TILTED = 3
    ALIGNED = 4
    SEATED = 5


#: the states' names in label order (tables, plots)
STATE_NAMES = tuple(s.name.lower() for s in ContactState)


@dataclass(frozen=True)
class LabelRules:
    """Thresholds of :func:`label_state` (see the module docstring).

    Attributes:
        seated_tol_m: a tip at least ``l`` minus this deep is seated (the simulator's success
            tolerance) [m].
        aligned_max_tilt_deg: upright within this [deg].
        constrained_min_tilt_deg: the constrained state's tilt at least this [deg]: between
            stage 3's residual tilts (≤ 10°) and the constrained states' (≥ 20°).
        in_hole_depth_m: a tip is in when deeper than this below the top face [m].
    """

    seated_tol_m: float = 2e-4
    aligned_max_tilt_deg: float = 1.0
    constrained_min_tilt_deg: float = 15.0
    in_hole_depth_m: float = 0.0

    def __post_init__(self) -> None:
        check_positive("seated_tol_m", self.seated_tol_m)
        check_positive("aligned_max_tilt_deg", self.aligned_max_tilt_deg)
        check_nonneg("in_hole_depth_m", self.in_hole_depth_m)
        if not self.aligned_max_tilt_deg < self.constrained_min_tilt_deg < 90.0:
            raise ConfigError(
                "constrained_min_tilt_deg: expected aligned_max_tilt_deg "
                f"({self.aligned_max_tilt_deg}) < value < 90, got {self.constrained_min_tilt_deg!r}"
            )


def tilt_deg(T_h_p: np.ndarray) -> float:
    """Angle between the peg plate's normal Z_p and the hole axis Z_h [deg]."""
    c = float(np.clip(np.asarray(T_h_p)[2, 2], -1.0, 1.0))
    return math.degrees(math.acos(c))


def parts_in_contact(gt: GroundTruth) -> bool:
    """A contact between the peg plate and the hole plate (needs ``with_contacts=True``)."""
    for c in gt.contacts:
        a, b = c.geom1, c.geom2
        if (a.startswith(PEG_GEOMS) and b.startswith(HOLE_GEOMS)) or (
            b.startswith(PEG_GEOMS) and a.startswith(HOLE_GEOMS)
        ):
            return True
    return False


def ring_contacts(gt: GroundTruth, n_pegs: int) -> np.ndarray:
    """Per peg: does it touch its own hole's ring (``peg{k}`` with a ``hole{k}_…`` geom)?"""
    out = np.zeros(n_pegs, dtype=bool)
    for c in gt.contacts:
        for a, b in ((c.geom1, c.geom2), (c.geom2, c.geom1)):
            if a.startswith("peg") and a[3:].isdigit() and b.startswith(f"hole{a[3:]}_"):
                k = int(a[3:])
                if k < n_pegs:
                    out[k] = True
    return out


def label_state(
    gt: GroundTruth, peg_set: PegHoleSet, rules: LabelRules | None = None
) -> ContactState:
    """The true contact state (see the module docstring). ``gt`` must carry its contacts
    (``Sim.ground_truth(with_contacts=True)``)."""
    r = rules or LabelRules()
    depth = np.asarray(gt.peg_depth_m, dtype=float)
    lateral = np.asarray(gt.peg_lateral_m, dtype=float)
    if depth.shape != (peg_set.n_pegs,) or lateral.shape != (peg_set.n_pegs,):
        raise ConfigError(
            f"gt: expected {peg_set.n_pegs} pegs' depths and lateral offsets, got "
            f"{depth.shape} and {lateral.shape}"
        )
    if float(depth.min()) >= peg_set.peg_length_m - r.seated_tol_m:
        return ContactState.SEATED
    touching = parts_in_contact(gt)
    if not touching and float(depth.max()) <= r.in_hole_depth_m:
        return ContactState.FREE
    mouth = peg_set.hole_radius_m + peg_set.chamfer_mm * 1e-3
    inside = ((depth > r.in_hole_depth_m) & (lateral <= mouth)) | ring_contacts(gt, peg_set.n_pegs)
    i, j = hull_pair(peg_set)
    if not (inside[i] and inside[j]):
        return ContactState.TOUCH
    tilt = tilt_deg(gt.T_h_p)
    if tilt >= r.constrained_min_tilt_deg:
        return ContactState.CONSTRAINED
    if tilt > r.aligned_max_tilt_deg:
        return ContactState.TILTED
    return ContactState.ALIGNED if bool(inside.all()) else ContactState.TOUCH
