"""The arm side's watchdog: which speed command, if any, the arm may apply this period.

A command is used only while it is recent (``[controller].command_timeout_s`` since it
arrived) and built on recent perception (``[controller].max_command_age_s`` from the camera
stamp it carries to now). The second rule refuses a delayed command and a replayed one: a
signed command captured on the wire and sent again to an arm that restarted since (its
sequence filter starts empty) carries its old stamp. A braking command is always applied.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from hri.core.messages import SpeedCommand
from hri.pipeline.config import ControllerConfig

Refusal = Literal["none", "timed_out", "stale_perception"]


@dataclass(frozen=True)
class ArmWatchdog:
    """The two limits of `ControllerConfig` the arm applies to every command it holds."""

    command_timeout_s: float
    max_command_age_s: float

    @classmethod
    def of(cls, cfg: ControllerConfig) -> ArmWatchdog:
        """Return the watchdog of a cell's ``[controller]``."""
        return cls(cfg.command_timeout_s, cfg.max_command_age_s)

    def check(self, cmd: SpeedCommand | None, received_at_s: float, now_s: float) -> Refusal:
        """Return why the arm may not apply ``cmd`` now ("none": it may)."""
        if cmd is None or now_s - received_at_s > self.command_timeout_s:
            return "timed_out"
        if not cmd.brake and now_s - cmd.stamp_s > self.max_command_age_s:
            return "stale_perception"
        return "none"
