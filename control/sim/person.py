"""A person as the simulator plays them: ground-truth keypoints and velocities on the control grid.

The simulation holds people as kinematic capsules built from these motions (`control.sim.oracle`);
the scenario suite generates them (`hri.evaluation.scenarios.people`), a replay takes the
recording's reference skeleton.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError
from hri.core.messages import N_KEYPOINTS

FloatArray = NDArray[np.float64]

PersonKind = Literal["recorded", "walker", "reacher", "leaner", "worker"]
PERSON_KINDS: tuple[PersonKind, ...] = ("recorded", "walker", "reacher", "leaner", "worker")


@dataclass(frozen=True, eq=False)
class PersonMotion:
    """One person's ground truth on the control grid.

    dt: sample period [s]; keypoints, velocity: (N, 18, 3) [m, m/s, world]; track_id: the
    identity perception reports. Sample i is time i·dt.
    """

    dt: float
    keypoints: FloatArray
    velocity: FloatArray
    track_id: int
    kind: PersonKind

    def __post_init__(self) -> None:
        n = self.keypoints.shape[0]
        shape = (n, N_KEYPOINTS, 3)
        if self.keypoints.shape != shape or self.velocity.shape != shape:
            raise ConfigError(f"person motion needs (N, 18, 3) keypoints and velocities, got "
                              f"{self.keypoints.shape} and {self.velocity.shape}")
        if not self.dt > 0.0:
            raise ConfigError(f"sample period must be > 0 s, got {self.dt}")

    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return int(self.keypoints.shape[0])

    def index(self, t: float) -> int:
        """Sample index at time t [s] (nearest, clipped to the motion)."""
        return int(min(max(round(t / self.dt), 0), self.n_samples - 1))
