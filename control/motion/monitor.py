"""Runtime monitor in the spirit of ModelPlex: checks that each observed cycle fits the model.

The safety proofs hold for the 1-D model of `control.motion.model` — constant commanded acceleration
for one period T, braking stopping at rest. Every cycle the monitor predicts the state from
the previous state and the command (`control.motion.model.position_after`/`speed_after`, through
`control.motion.joint.integrate`) and compares it with the measurement. A mismatch beyond the stated
tolerance means the proofs no longer describe the plant: the monitor latches, every joint is
braked from then on, and the event is counted and reported.

Why the arm still stops in time when the brake is weaker than modelled: the controller plans
with a model brake B below the actuator's rated deceleration and commands the rated value
when it brakes (`JointLimits.brake_cmd`). Braking harder than B preserves the invariant, so an
actuator that delivers at least B — e.g. 80% of its rating when B = 0.7·rating — stops before
the target even during the cycle in which the fault first shows. The monitor's job is to
notice that the model is wrong (the next cycle) and to stop relying on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from control.motion.joint import JointLimits, brake_accel, integrate
from hri.core.errors import ConfigError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class MonitorConfig:
    """Stated tolerance of the monitor.

    tol_pos: allowed |observed − predicted| position per cycle [rad or m];
    tol_vel: allowed |observed − predicted| speed per cycle [rad/s or m/s].
    The defaults allow for the simulator's integration and sensor rounding (≈1e-9) with a wide
    margin, and are far below what a 20% brake fault produces at speed (0.2·B·T, e.g. 2e-3).
    """

    tol_pos: float = 1e-6
    tol_vel: float = 1e-4

    def __post_init__(self) -> None:
        for label in ("tol_pos", "tol_vel"):
            value = getattr(self, label)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"monitor {label} must be positive and finite, got {value}")


@dataclass(frozen=True)
class MonitorEvent:
    """One cycle whose observed transition did not fit the model.

    cycle: index of the checked cycle; joint: joint index; predicted, observed: (θ, ω) pairs;
    error_pos [rad or m], error_vel [rad/s or m/s].
    """

    cycle: int
    joint: int
    predicted: tuple[float, float]
    observed: tuple[float, float]
    error_pos: float
    error_vel: float

    def describe(self) -> str:
        """One line for reports."""
        return (f"cycle {self.cycle}, joint {self.joint + 1}: predicted θ={self.predicted[0]:.6g}, "
                f"ω={self.predicted[1]:.6g}; observed θ={self.observed[0]:.6g}, "
                f"ω={self.observed[1]:.6g} (errors {self.error_pos:.3g}, {self.error_vel:.3g})")


def transition_fits(theta0: float, omega0: float, a: float, T: float, theta1: float,
                    omega1: float, config: MonitorConfig) -> tuple[bool, float, float, float,
                                                                   float]:
    """Check one joint's transition against the model.

    Returns (fits, predicted θ, predicted ω, |Δθ|, |Δω|).
    """
    p_theta, p_omega = integrate(theta0, omega0, a, T)
    e_pos, e_vel = abs(theta1 - p_theta), abs(omega1 - p_omega)
    return e_pos <= config.tol_pos and e_vel <= config.tol_vel, p_theta, p_omega, e_pos, e_vel


@dataclass
class RuntimeMonitor:
    """Checks every cycle and latches into braking on the first mismatch.

    T: control period [s]; limits: per joint (for the fallback brake); config: tolerance.
    State: `tripped`, `events` (every mismatch seen), `cycles_checked`.
    """

    T: float
    limits: tuple[JointLimits, ...]
    config: MonitorConfig = field(default_factory=MonitorConfig)
    tripped: bool = False
    tripped_at: int | None = None
    events: list[MonitorEvent] = field(default_factory=list)
    cycles_checked: int = 0

    def check(self, cycle: int, q0: FloatArray, qd0: FloatArray, qdd: FloatArray,
              q1: FloatArray, qd1: FloatArray) -> bool:
        """Check the transition (q0, qd0) --qdd for T--> (q1, qd1); False on a mismatch.

        All arguments (dof,) arrays; cycle: index of the cycle that applied qdd.
        """
        self.cycles_checked += 1
        ok = True
        for i in range(len(q0)):
            fits, pt, pw, ep, ev = transition_fits(float(q0[i]), float(qd0[i]), float(qdd[i]),
                                                   self.T, float(q1[i]), float(qd1[i]),
                                                   self.config)
            if not fits:
                ok = False
                self.events.append(MonitorEvent(cycle=cycle, joint=i, predicted=(pt, pw),
                                                observed=(float(q1[i]), float(qd1[i])),
                                                error_pos=ep, error_vel=ev))
        if not ok and not self.tripped:
            self.tripped = True
            self.tripped_at = cycle
        return ok

    def filter(self, qdd: FloatArray, qd: FloatArray) -> FloatArray:
        """Return the command to apply: qdd while the model holds, else brake every joint."""
        if not self.tripped:
            return qdd
        return np.array([brake_accel(float(w), lim) for w, lim in zip(qd, self.limits,
                                                                      strict=True)])

    def report(self) -> dict[str, object]:
        """JSON-ready summary: cycles checked, trips, mismatch count, first events."""
        return {
            "cycles_checked": self.cycles_checked,
            "tripped": self.tripped,
            "tripped_at_cycle": self.tripped_at,
            "mismatches": len(self.events),
            "first_events": [e.describe() for e in self.events[:5]],
            "tol_pos": self.config.tol_pos,
            "tol_vel": self.config.tol_vel,
        }
