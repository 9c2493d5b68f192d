"""Spec -> mujoco.MjSpec -> MjModel: hole rings, peg plate, F/T site, UR5e and wrist drives."""

from multipih.model.physics import PhysicsOptions
from multipih.model.scene import (
    DRIVES,
    SceneConfig,
    SceneInfo,
    build_model,
    build_spec,
    scene_info,
    to_mjcf,
)

__all__ = [
    "DRIVES",
    "PhysicsOptions",
    "SceneConfig",
    "SceneInfo",
    "build_model",
    "build_spec",
    "scene_info",
    "to_mjcf",
]
