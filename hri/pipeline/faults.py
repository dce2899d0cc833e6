"""Fault injection on a hop of the pipeline: drop, delay and reorder messages (seeded, for tests).

`LinkFaults` sits in front of a publisher: given each new message it returns the messages to
send now — maybe none (dropped or held back), maybe several (held ones released, in shuffled
order). Delayed messages keep their camera stamps, so the receiver sees data that is old.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Generic, TypeVar

import numpy as np

from hri.core.errors import ConfigError

M = TypeVar("M")


@dataclass
class LinkFaults(Generic[M]):
    """Seeded faults of one link.

    drop: probability a message is lost; delay_max: hold a message up to this many later
    messages; reorder: release held messages in random order; rng: the randomness.
    """

    rng: np.random.Generator
    drop: float = 0.3
    delay_max: int = 3
    reorder: bool = True
    dropped: int = 0
    delayed: int = 0
    _held: list[tuple[int, M]] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not 0.0 <= self.drop < 1.0:
            raise ConfigError(f"drop probability {self.drop}; accepted: [0, 1)")
        if self.delay_max < 0:
            raise ConfigError(f"delay_max {self.delay_max}; accepted: >= 0")

    def __call__(self, msg: M) -> list[M]:
        """Messages to send now, given the newest one."""
        out: list[M] = []
        still: list[tuple[int, M]] = []
        for left, held in self._held:
            if left <= 0:
                out.append(held)
            else:
                still.append((left - 1, held))
        self._held = still
        if self.rng.random() < self.drop:
            self.dropped += 1
        else:
            wait = int(self.rng.integers(0, self.delay_max + 1)) if self.delay_max else 0
            if wait:
                self.delayed += 1
                self._held.append((wait - 1, msg))
            else:
                out.append(msg)
        if self.reorder and len(out) > 1:
            order = self.rng.permutation(len(out))
            out = [out[int(i)] for i in order]
        return out
