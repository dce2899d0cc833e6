"""Per-joint time-triggered controllers: each cycle picks one joint's acceleration (seed §III).

The decision is made in the "towards target" frame of `control.motion.model` (DESIGN.md §2): with
s = sign(θf − θ), x = s·θ, v = s·ω, x_f = s·θf the joint moves towards a larger target and the
model's formulas apply unchanged; the result is mapped back with a = s·a'. Revolute and
prismatic joints share the maths (rad or m). Every formula comes from `control.motion.model`.

Command semantics (the verified model's domain ω ≥ 0): a command opposing the current motion is
a *brake*; it decelerates until rest and then holds, it never reverses within a cycle.
`integrate` realises exactly that, and the simulator's actuation follows it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from control.arm.robot import DHJoint
from control.motion.model import (
    guard_holds_robustly,
    max_admissible_accel,
    position_after,
    seed_guard,
    speed_after,
)
from hri.core.errors import ConfigError, choices

ControllerKind = Literal["seed", "max-admissible"]
CONTROLLER_KINDS: tuple[ControllerKind, ...] = ("seed", "max-admissible")


@dataclass(frozen=True)
class JointLimits:
    """What one joint's controller may do.

    A: largest acceleration it may command [rad/s² or m/s²]; B: the braking deceleration the
    guards rely on (the verified model's B) [same unit]; v_max: speed limit [rad/s or m/s];
    tol: distance to the target at which a joint at rest counts as arrived [rad or m];
    brake_cmd: the deceleration actually commanded when braking (default B, never below B).

    Commanding a harder brake than the model's B keeps the invariant ω² ≤ 2B(θf − θ): its
    time derivative is 2(b − B)·ω ≥ 0 for a deceleration b ≥ B. So planning with B below the
    actuator's capacity and braking at full capacity tolerates an actuator whose brake is
    weaker than rated by up to 1 − B/brake_cmd, without overshoot (see `control.motion.monitor`).
    """

    A: float
    B: float
    v_max: float
    tol: float = 1e-4
    brake_cmd: float = 0.0

    def __post_init__(self) -> None:
        if self.brake_cmd == 0.0:
            object.__setattr__(self, "brake_cmd", self.B)
        for label in ("A", "B", "v_max", "tol", "brake_cmd"):
            value = getattr(self, label)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"joint limit {label} must be positive and finite, got {value}")
        if self.brake_cmd < self.B:
            raise ConfigError(f"brake_cmd {self.brake_cmd} is below the model's brake B "
                              f"{self.B}; accepted: brake_cmd >= B")

    @classmethod
    def from_dh(cls, joint: DHJoint, brake: float | None = None, tol: float = 1e-4
                ) -> JointLimits:
        """Limits of a DH joint: A = a_max, B = brake (default a_max), braking commanded at a_max.

        v_max from the table.
        """
        b = joint.a_max if brake is None else brake
        if b > joint.a_max:
            raise ConfigError(
                f"joint {joint.name!r}: brake {b} exceeds its acceleration limit {joint.a_max}; "
                f"accepted: 0 < brake <= a_max"
            )
        return cls(A=joint.a_max, B=b, v_max=joint.v_max, tol=tol, brake_cmd=joint.a_max)


def check_kind(kind: str) -> ControllerKind:
    """Return kind as a ControllerKind or raise naming the accepted values."""
    for k in CONTROLLER_KINDS:
        if kind == k:
            return k
    raise ConfigError(f"controller {kind!r} is not one of {choices(CONTROLLER_KINDS)}")


def integrate(theta: float, omega: float, a: float, T: float) -> tuple[float, float]:
    """Exact state after time T at acceleration a, where braking stops at rest.

    Works in any frame: if a opposes a non-zero ω the joint decelerates until ω = 0 and then
    holds (the domain ω ≥ 0 of the towards-target model); otherwise it is the plain constant-
    acceleration solution. Returns (theta, omega) after T.
    """
    if omega != 0.0 and a * omega < 0.0:
        t_stop = -omega / a
        if t_stop <= T:
            return position_after(theta, omega, a, t_stop), 0.0
    return position_after(theta, omega, a, T), speed_after(omega, a, T)


def towards_accel(x: float, v: float, x_f: float, limits: JointLimits, T: float,
                  kind: ControllerKind) -> float:
    """Acceleration in the towards-target frame (x ≤ x_f expected), before the rest rule.

    v may be negative (moving away, e.g. after a target change): then the joint brakes (+B
    here, i.e. decelerates its motion away), which is always safe for the target. Speeds above
    v_max brake. Otherwise: acceleration is capped by the speed limit, a ≤ (v_max − v)/T, and
    chosen among {−B} ∪ [0, A_eff] so that the proofs of `control.motion.model` cover it.
    """
    if v < 0.0:
        return limits.B
    A_eff = min(limits.A, (limits.v_max - v) / T)
    if A_eff < 0.0:
        return -limits.B
    if kind == "seed":
        # The seed's binary choice, with the speed cap: accelerate at A (or the capped value,
        # which the guard for A implies, as the guard is monotone in a >= 0) or brake.
        if seed_guard(x, v, x_f, limits.A, limits.B, T):
            return A_eff
        return -limits.B
    return max_admissible_accel(x, v, x_f, A_eff, limits.B, T) if A_eff > 0.0 else (
        0.0 if guard_holds_robustly(x, v, x_f, 0.0, limits.B, T) else -limits.B)


def joint_accel(theta: float, omega: float, theta_f: float, limits: JointLimits, T: float,
                kind: ControllerKind = "max-admissible") -> float:
    """Signed joint acceleration for one cycle [rad/s² or m/s²], in the joint's own frame.

    theta, omega: measured position and signed velocity; theta_f: target. Within `tol` of the
    target and at rest, the joint holds (0). A brake command at rest is a hold, never a reversal.
    """
    d = theta_f - theta
    if abs(d) <= limits.tol and omega == 0.0:
        return 0.0
    s = 1.0 if d > 0.0 else -1.0 if d < 0.0 else (-1.0 if omega > 0.0 else 1.0)
    v = s * omega
    a = towards_accel(s * theta, v, s * theta_f, limits, T, kind)
    if a < 0.0:
        # Brake: a hold at rest, else the commanded deceleration (>= the model's B).
        return 0.0 if v == 0.0 else -s * limits.brake_cmd
    if v < 0.0:
        return s * limits.brake_cmd
    return s * a


def brake_accel(omega: float, limits: JointLimits) -> float:
    """Acceleration that brakes a joint with signed velocity omega (0 when at rest)."""
    if omega > 0.0:
        return -limits.brake_cmd
    if omega < 0.0:
        return limits.brake_cmd
    return 0.0
