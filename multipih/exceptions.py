"""One exception root for multipih, and a few subclasses.

Every message says what was expected and what came, naming the field or argument.
"""

from __future__ import annotations


class MultipihError(Exception):
    """Root of every error multipih raises on purpose."""


class SpecError(MultipihError, ValueError):
    """A peg-hole set specification is invalid (field, expected range, value)."""


class ModelBuildError(MultipihError):
    """A MuJoCo model could not be built from a specification."""


class ConfigError(MultipihError, ValueError):
    """A configuration dataclass got an invalid value."""


class SensorError(MultipihError, ValueError):
    """A measurement is unusable: a non-finite (NaN/inf) or wrongly shaped F/T reading.

    Not a :class:`ConfigError`: nothing the user configured is wrong, the data is.
    """


class CommandError(MultipihError, ValueError):
    """A command given to the simulator has the wrong shape, type or a non-finite value."""


class KinematicsError(MultipihError):
    """Inverse kinematics failed or a joint limit would be violated."""


class NotFittedError(MultipihError):
    """A learner was used before it was fitted."""


class EstimationError(MultipihError, ValueError):
    """An estimator got input it cannot use (too few samples, not in contact, NaN, ...)."""


class DataFormatError(MultipihError, ValueError):
    """A data file (demonstrations, episodes, models) is truncated, foreign or malformed."""
