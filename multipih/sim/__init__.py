"""The simulator core: Sim owns MjModel/MjData; observations, ground truth, outcomes, motion."""

from multipih.sim.sensor import SensorConfig, SensorModel
from multipih.sim.simulator import Sim, SimSetup
from multipih.sim.types import (
    Command,
    Contact,
    GroundTruth,
    InitialDeviation,
    Observation,
    Outcome,
    OutcomeKind,
    PoseIncrement,
    PoseTarget,
    SimConfig,
    StepTruth,
)

__all__ = [
    "Command",
    "Contact",
    "GroundTruth",
    "InitialDeviation",
    "Observation",
    "Outcome",
    "OutcomeKind",
    "PoseIncrement",
    "PoseTarget",
    "SensorConfig",
    "SensorModel",
    "Sim",
    "SimConfig",
    "SimSetup",
    "StepTruth",
]
