"""Controllers: ``reset(obs)`` / ``step(obs) -> Command``; one controller per file."""

from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.control.base import Controller
from multipih.control.baseline import (
    BaselineConfig,
    BaselineController,
    BaselinePrior,
    BaselineStatus,
    seed004_admittance,
)
from multipih.control.contact_adjustment import (
    ContactAdjustmentConfig,
    ContactAdjustmentController,
    Phase,
)
from multipih.control.insertion import METHODS, InsertionConfig, InsertionController, InsertionLog

__all__ = [
    "METHODS",
    "AdmittanceConfig",
    "AdmittanceController",
    "BaselineConfig",
    "BaselineController",
    "BaselinePrior",
    "BaselineStatus",
    "ContactAdjustmentConfig",
    "ContactAdjustmentController",
    "Controller",
    "InsertionConfig",
    "InsertionController",
    "InsertionLog",
    "Phase",
    "seed004_admittance",
]
