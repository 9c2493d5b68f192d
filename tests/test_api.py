"""The public API and the one-way flow of data between layers."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

import multipih
from multipih.geometry.transforms import make_T, roty
from multipih.sim.motion import CartesianMove, MotionLimits

PKG = Path(multipih.__file__).resolve().parent
# a layer may import only layers to its left
ORDER = [
    "geometry",
    "model",
    "sim",
    "control|estimation|learning",
    "strategy",
    "experiment",
    "viewer|cli",
]


def _layer(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "multipih" or len(parts) < 2:
        return None
    name = parts[1]
    for i, group in enumerate(ORDER):
        if name in group.split("|") or name.removesuffix("_cli") in group.split("|"):
            return i
    return None


def test_star_import_gives_the_public_api() -> None:
    ns: dict[str, object] = {}
    exec("from multipih import *", ns)
    for name in multipih.__all__:
        assert name in ns


def test_layers_import_only_leftwards() -> None:
    bad = []
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG.parent).with_suffix("")
        mod = ".".join(rel.parts).removesuffix(".__init__")
        here = _layer(mod)
        if here is None:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module:
                targets = [node.module]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            else:
                continue
            for t in targets:
                there = _layer(t)
                same_group = there == here and t.split(".")[1] != mod.split(".")[1]
                if there is not None and (there > here or same_group):
                    bad.append(f"{mod} imports {t}")
    assert not bad, "\n".join(bad)


def test_a_ruckig_move_ends_at_the_goal_within_its_limits() -> None:
    goal = make_T(roty(0.2), [0.01, -0.02, 0.03])
    lim = MotionLimits(v_lin=0.05, v_rot=0.5)
    move = CartesianMove(np.eye(4), goal, lim)
    targets = [t.T_world_pbar for t in move.targets(0.002)]
    np.testing.assert_allclose(targets[-1], goal, atol=1e-12)
    vel = np.abs(np.diff([T[:3, 3] for T in targets], axis=0)) / 0.002
    assert vel.max() <= lim.v_lin * (1 + 1e-6)  # per axis
    assert move.duration_s == pytest.approx(len(targets) * 0.002, abs=0.002)
