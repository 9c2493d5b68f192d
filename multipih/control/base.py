"""The controller extension point: ``reset(obs)`` and ``step(obs) -> Command``.

A controller sees only an :class:`~multipih.sim.Observation` (what a real cell measures) and
returns a command. It never holds the simulator and never steps physics.
"""

from __future__ import annotations

import abc

from multipih.sim.types import Command, Observation


class Controller(abc.ABC):
    """Base class of every controller."""

    @abc.abstractmethod
    def reset(self, obs: Observation) -> None:
        """Start from this observation (the robot's pose at the start is the reference)."""

    @abc.abstractmethod
    def step(self, obs: Observation) -> Command:
        """One control period: the command for the next period."""
