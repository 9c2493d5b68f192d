"""Contact-state monitoring from the wrist wrench: true labels from the simulator, seed 000's
EM-GMM monitor and its baselines (issue: contact-state monitoring)."""

from multipih.monitoring.features import (
    HOLE_INVARIANT_SIGNALS,
    N_SIGNALS,
    POSE_FRAMES,
    SIGNALS,
    check_signals,
    in_believed_frame,
    signals,
)
from multipih.monitoring.gmm import BoostingClassifier, FuzzyClassifier, GMMMonitor
from multipih.monitoring.labels import (
    STATE_NAMES,
    ContactState,
    LabelRules,
    label_state,
    parts_in_contact,
    tilt_deg,
)
from multipih.monitoring.online import MonitorReading, OnlineMonitor, OnlineMonitorConfig

__all__ = [
    "HOLE_INVARIANT_SIGNALS",
    "N_SIGNALS",
    "POSE_FRAMES",
    "SIGNALS",
    "STATE_NAMES",
    "BoostingClassifier",
    "ContactState",
    "FuzzyClassifier",
    "GMMMonitor",
    "LabelRules",
    "MonitorReading",
    "OnlineMonitor",
    "OnlineMonitorConfig",
    "check_signals",
    "in_believed_frame",
    "label_state",
    "parts_in_contact",
    "signals",
    "tilt_deg",
]
