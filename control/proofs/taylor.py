"""Certified Taylor polynomials for sin and cos, so proofs and kinematics can avoid transcendentals.

A `TaylorPolynomial` carries exact rational coefficients and a PROVEN bound on its error over
|r| ≤ radius: the Lagrange remainder M·radius^(m+1)/(m+1)! with M = 1, which bounds every
derivative of sin and cos (seed eq (1) bounds the function instead; the derivative is what the
theorem needs). `certified_sin` / `certified_cos` reduce any float angle to r = x − k·π/2 with
|r| ≤ π/4 (quadrant identities) and return a value plus an error bound that covers:

- truncation (Lagrange remainder, exact rational arithmetic);
- π: the reduction uses an enclosure PI_LO ≤ π ≤ PI_HI (35 correct decimals) and charges
  |k|·(PI_HI − PI_LO)/2 to r; sin and cos are 1-Lipschitz, so that is also their error;
- rounding: r is reduced exactly in rationals and rounded once; the float Horner evaluation
  and the rounding of the coefficients get the standard γ_{2n} bound (IEEE-754 binary64,
  round to nearest).

Not covered: non-finite input and |x| > MAX_ARGUMENT (refused), and hardware or compiler
behaviour outside IEEE-754 (x87 extended precision, fused multiply-add changes nothing here
since every FMA rounds once, i.e. less).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Any, Literal, TypeVar

from hri.core.errors import ConfigError

TrigName = Literal["sin", "cos"]
TRIG_NAMES: tuple[TrigName, ...] = ("sin", "cos")

# π = 3.14159265358979323846264338327950288419716939937510...; truncated after 35 decimals.
PI_LO = Fraction(314159265358979323846264338327950288, 10**35)
PI_HI = PI_LO + Fraction(1, 10**35)
# A rational just above π/4, the largest |r| the reduction can produce (plus rounding).
REDUCED_RADIUS = Fraction(7854, 10000)
MAX_ARGUMENT = 2.0**40
UNIT_ROUNDOFF = Fraction(1, 2**53)

N = TypeVar("N")


def _taylor_coefficient(func: TrigName, k: int) -> Fraction:
    """Coefficient of x^k in the Maclaurin series of func."""
    if func == "sin":
        if k % 2 == 0:
            return Fraction(0)
        return Fraction((-1) ** ((k - 1) // 2), math.factorial(k))
    if k % 2 == 1:
        return Fraction(0)
    return Fraction((-1) ** (k // 2), math.factorial(k))


def _gamma(n: int) -> Fraction:
    """Higham's γ_n = n·u/(1 − n·u): bound on relative error of n rounded operations."""
    return n * UNIT_ROUNDOFF / (1 - n * UNIT_ROUNDOFF)


def _round_up(x: Fraction) -> float:
    """Return the smallest float >= x (x >= 0)."""
    f = float(x)
    return f if Fraction(f) >= x else math.nextafter(f, math.inf)


@dataclass(frozen=True)
class TaylorPolynomial:
    """Maclaurin polynomial of sin or cos with a proven error bound on |x| ≤ radius.

    coefficients: c_0..c_degree (exact), p(x) = Σ c_k x^k; remainder: proven bound on
    |f(x) − p(x)| for |x| ≤ radius; order: the m in the Lagrange bound radius^(m+1)/(m+1)!
    (m = degree, or degree + 1 when the next coefficient is zero so p is also that Taylor
    polynomial).
    """

    func: TrigName
    degree: int
    coefficients: tuple[Fraction, ...]
    radius: Fraction
    order: int
    remainder: Fraction

    def horner(self, x: N, lift: Callable[[Fraction], Any]) -> N:
        """Evaluate p(x) by Horner's rule on any number-like x (float, Fraction, Z3 term)."""
        acc: Any = lift(self.coefficients[-1])
        for c in reversed(self.coefficients[:-1]):
            acc = acc * x + lift(c)
        result: N = acc
        return result

    def __call__(self, x: float) -> float:
        """Evaluate p(x) in floating point."""
        return float(self.horner(x, float))

    def remainder_at(self, r_abs: float) -> Fraction:
        """Lagrange bound on |f(r) − p(r)| at one |r| ≤ radius (tighter than `remainder`)."""
        r = Fraction(r_abs)
        if r > self.radius:
            raise ConfigError(f"|r| = {r_abs} exceeds the polynomial's radius {float(self.radius)}")
        return r ** (self.order + 1) / math.factorial(self.order + 1)

    @cached_property
    def rounding_bound(self) -> Fraction:
        """`float_error_bound` over the whole radius (computed once)."""
        return self.float_error_bound(float(self.radius))

    def float_error_bound(self, r_abs: float) -> Fraction:
        """Bound on |p_float(r) − p(r)| for |r| ≤ r_abs: coefficient rounding plus Horner."""
        r = Fraction(r_abs)
        coeff_err = sum((abs(Fraction(float(c)) - c) * r**k
                         for k, c in enumerate(self.coefficients)), Fraction(0))
        magnitude = sum((abs(Fraction(float(c))) * r**k
                         for k, c in enumerate(self.coefficients)), Fraction(0))
        return coeff_err + _gamma(2 * self.degree) * magnitude


def taylor(func: TrigName, degree: int, radius: Fraction = REDUCED_RADIUS) -> TaylorPolynomial:
    """Maclaurin polynomial of `func` of the given degree with its Lagrange bound on |x| ≤ radius.

    Raises ConfigError for an unknown function, degree < 0 or radius <= 0.
    """
    if func not in TRIG_NAMES:
        raise ConfigError(f"taylor: function {func!r} is not one of 'sin', 'cos'")
    if degree < 0:
        raise ConfigError(f"taylor: degree must be >= 0, got {degree}")
    if radius <= 0:
        raise ConfigError(f"taylor: radius must be positive, got {radius}")
    coefficients = tuple(_taylor_coefficient(func, k) for k in range(degree + 1))
    order = degree + 1 if _taylor_coefficient(func, degree + 1) == 0 else degree
    # Lagrange: f − p = f^(m+1)(ξ)·x^(m+1)/(m+1)!, and |f^(m+1)| ≤ 1 for sin and cos.
    remainder = radius ** (order + 1) / math.factorial(order + 1)
    return TaylorPolynomial(func, degree, coefficients, Fraction(radius), order, remainder)


@dataclass(frozen=True)
class ReducedAngle:
    """x = k·π/2 + r_true with |r − r_true| ≤ error; quadrant = k mod 4."""

    k: int
    r: float
    error: Fraction

    @property
    def quadrant(self) -> int:
        """Return k mod 4."""
        return self.k % 4


def reduce_angle(x: float) -> ReducedAngle:
    """Range reduction to |r| ≤ π/4 (plus rounding), exact in rationals against a π enclosure."""
    if not math.isfinite(x) or abs(x) > MAX_ARGUMENT:
        raise ConfigError(f"angle {x!r} must be finite with |x| <= {MAX_ARGUMENT:g}")
    xf = Fraction(x)
    k = round(xf / (PI_LO / 2))
    r_lo_pi = xf - k * PI_LO / 2  # r computed with PI_LO; true r differs by ≤ |k|·Δπ/2
    r = float(r_lo_pi)
    error = abs(Fraction(r) - r_lo_pi) + abs(k) * (PI_HI - PI_LO) / 2
    return ReducedAngle(k, r, error)


@dataclass(frozen=True)
class CertifiedValue:
    """A float with a proven bound on its distance from the exact real value."""

    value: float
    error: float


@dataclass(frozen=True)
class TrigApproximation:
    """Polynomial sin/cos on the reduced interval with everything needed to bound the error."""

    sin_poly: TaylorPolynomial
    cos_poly: TaylorPolynomial

    def _evaluate(self, reduced: ReducedAngle, shift: int) -> CertifiedValue:
        # sin(kπ/2 + r) and cos(kπ/2 + r) = sin((k+1)π/2 + r): quadrant identities.
        quadrant = (reduced.k + shift) % 4
        poly = self.sin_poly if quadrant % 2 == 0 else self.cos_poly
        sign = 1.0 if quadrant in (0, 1) else -1.0
        value = sign * poly(reduced.r)
        bound = poly.remainder_at(abs(reduced.r)) + reduced.error + poly.rounding_bound
        return CertifiedValue(value, _round_up(bound))

    def sin(self, x: float) -> CertifiedValue:
        """Return the sine of x with a proven error bound."""
        return self._evaluate(reduce_angle(x), 0)

    def cos(self, x: float) -> CertifiedValue:
        """Return the cosine of x with a proven error bound."""
        return self._evaluate(reduce_angle(x), 1)


def trig_approximation(degree: int = 9) -> TrigApproximation:
    """Sin and cos polynomials of (at most) this degree on the reduced interval |r| ≤ π/4⁺."""
    if degree < 1:
        raise ConfigError(f"trig_approximation: degree must be >= 1, got {degree}")
    sin_degree = degree if degree % 2 == 1 else degree - 1
    cos_degree = degree if degree % 2 == 0 else degree - 1
    return TrigApproximation(taylor("sin", sin_degree), taylor("cos", cos_degree))
