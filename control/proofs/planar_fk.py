"""Polynomial forward kinematics of planar revolute arms with a proven error bound.

x = Σ l_i·cos(φ_i), y = Σ l_i·sin(φ_i), φ_i = q_1 + … + q_i (+ DH angle offsets); cos and sin
come from `taylor.TrigApproximation`, so the result is a polynomial in the reduced angles and
its distance from the exact kinematics is bounded by the propagated Taylor, π and rounding
errors — what lets a polynomial-only proof (Z3) speak about the real arm.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.proofs.taylor import UNIT_ROUNDOFF, TrigApproximation, _round_up, trig_approximation
from hri.core.errors import ConfigError


@dataclass(frozen=True)
class PlanarArm:
    """A planar serial arm of revolute joints in its base frame.

    lengths: link lengths l_i [m]; offsets: constant angle added to joint i [rad].
    """

    lengths: tuple[float, ...]
    offsets: tuple[float, ...]

    def __post_init__(self) -> None:
        if not self.lengths or len(self.lengths) != len(self.offsets):
            raise ConfigError(f"planar arm needs matching lengths and offsets, got "
                              f"{len(self.lengths)} and {len(self.offsets)}")
        if any(not math.isfinite(v) or v < 0.0 for v in self.lengths):
            raise ConfigError(f"link lengths must be finite and >= 0, got {self.lengths}")

    @classmethod
    def from_lengths(cls, lengths: Sequence[float]) -> PlanarArm:
        """Build an arm with no angle offsets."""
        return cls(tuple(float(v) for v in lengths), tuple(0.0 for _ in lengths))

    @classmethod
    def from_robot(cls, robot: Robot) -> PlanarArm:
        """Build the planar arm of a DH robot whose joints are all revolute with zero twist."""
        for j in robot.joints:
            if j.kind != "revolute" or j.alpha != 0.0:
                raise ConfigError(
                    f"robot {robot.name!r} joint {j.name!r} is {j.kind} with twist {j.alpha}; "
                    "a planar arm needs revolute joints with alpha = 0"
                )
        return cls(tuple(j.a for j in robot.joints), tuple(j.theta for j in robot.joints))

    def angles(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Absolute link angles φ_i, shape (n,)."""
        return np.cumsum(np.asarray(q, dtype=np.float64) + np.asarray(self.offsets))

    def fk_exact(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """End-effector position (x, y) [m] with numpy's cos/sin, shape (2,)."""
        phi = self.angles(q)
        lengths = np.asarray(self.lengths)
        return np.array([np.sum(lengths * np.cos(phi)), np.sum(lengths * np.sin(phi))])


@dataclass(frozen=True)
class CertifiedPoint:
    """(x, y) [m] with a proven per-coordinate error bound [m] against the exact kinematics."""

    x: float
    y: float
    error: float


def fk_polynomial(arm: PlanarArm, q: NDArray[np.float64],
                  trig: TrigApproximation | None = None) -> CertifiedPoint:
    """Polynomial FK of `arm` at q (shape (n,)) with its proven error bound.

    The bound adds, per link, l_i·(trig error of φ_i + error of the float angle sum), and the
    rounding of the final float sums (γ_{2n} of Σ l_i·(|c_i| + e_i)).
    """
    trig = trig or trig_approximation()
    q = np.asarray(q, dtype=np.float64)
    if q.shape != (len(arm.lengths),):
        raise ConfigError(f"planar arm takes {len(arm.lengths)} joint values, got {q.shape}")
    x = y = 0.0
    err = Fraction(0)
    magnitude = Fraction(0)
    phi = 0.0
    abs_sum = Fraction(0)
    n = len(arm.lengths)
    for i, (length, offset) in enumerate(zip(arm.lengths, arm.offsets, strict=True)):
        for term in (float(q[i]), offset):
            phi += term
            abs_sum += abs(Fraction(term))
        # Float angle sum of 2(i+1) terms: |φ_float − φ| ≤ γ_{2(i+1)}·Σ|terms| (Lipschitz 1).
        gamma = 2 * (i + 1) * UNIT_ROUNDOFF / (1 - 2 * (i + 1) * UNIT_ROUNDOFF)
        angle_err = gamma * abs_sum
        c, s = trig.cos(phi), trig.sin(phi)
        x += length * c.value
        y += length * s.value
        link_err = Fraction(length) * (Fraction(max(c.error, s.error)) + angle_err)
        err += link_err
        magnitude += Fraction(length) * (Fraction(max(abs(c.value), abs(s.value)))
                                         + Fraction(max(c.error, s.error)))
    rounding = 2 * n * UNIT_ROUNDOFF / (1 - 2 * n * UNIT_ROUNDOFF) * magnitude
    return CertifiedPoint(x, y, _round_up(err + rounding))
