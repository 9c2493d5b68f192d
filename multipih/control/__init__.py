"""Controllers: ``reset(obs)`` / ``step(obs) -> Command``; one controller per file."""

from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.control.base import Controller

__all__ = ["AdmittanceConfig", "AdmittanceController", "Controller"]
