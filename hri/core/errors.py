"""The one exception base of the project, shared by hri, control and perception.

Messages say what was wrong and what is accepted; the CLI prints them without a traceback.
"""

from __future__ import annotations

from collections.abc import Iterable


class HriError(Exception):
    """Base of every error the project raises on purpose."""


class ConfigError(HriError):
    """A configuration value, file or command-line argument is wrong."""


class UnreachableError(HriError):
    """A target cannot be reached by the robot (inverse kinematics, planning)."""


class SimulationError(HriError):
    """MuJoCo reported a warning or an invalid model/state."""


class InputDataError(HriError):
    """Recorded data, calibration or a message is malformed, truncated or inconsistent."""


def choices(values: Iterable[object]) -> str:
    """Format the accepted values of a closed choice for an error message."""
    return ", ".join(repr(v) for v in values)
