"""Peg-hole sets as data (numpy only): the spec, TOML in/out, derived geometry."""

from multipih.geometry.derived import (
    EquivalentPlane,
    convex_hull_indices,
    equivalent_plane,
    hull_pair,
)
from multipih.geometry.spec import PegHoleSet, builtin_set_names, load_set

__all__ = [
    "EquivalentPlane",
    "PegHoleSet",
    "builtin_set_names",
    "convex_hull_indices",
    "equivalent_plane",
    "hull_pair",
    "load_set",
]
