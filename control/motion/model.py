"""The symbolic 1-D time-triggered joint model: the one source of truth for controller and proofs.

Every expression here is written with plain arithmetic and comparison operators, so the same
function evaluates on floats (the controller, the runtime monitor) and on Z3 terms (``hri prove``,
the ``.kyx`` export). Never restate these formulas elsewhere: import them.

One joint, in the frame where motion is towards the target (see DESIGN.md §2):
theta: position [rad or m]; omega >= 0: speed towards the target; theta_f: target;
A > 0: maximum acceleration; B > 0: braking deceleration; T > 0: control period [s];
a: the acceleration chosen for one cycle. Dynamics theta' = omega, omega' = a, domain omega >= 0.
"""

from __future__ import annotations

from typing import Any, TypeVar

# A number-like: float, or a Z3 arithmetic term. Kept as a TypeVar over Any so mypy accepts
# both without importing z3 here.
N = TypeVar("N", bound=Any)


def invariant(theta: N, omega: N, theta_f: N, B: N) -> Any:
    """Safety invariant: braking with B from here stops at or before the target.

    ω² ≤ 2B(θf − θ) (DESIGN.md §2; the seed's eq (8) prints it the wrong way round).
    """
    return omega * omega <= 2 * B * (theta_f - theta)


def accel_guard(theta: N, omega: N, theta_f: N, a: N, B: N, T: N) -> Any:
    """Guard for applying acceleration a >= 0 for one whole cycle (seed eq (10) with ≥).

    2B(θf − θ) ≥ ω² + (a + B)(a·T² + 2·T·ω): after a cycle at a, braking with B still stops
    in time.
    """
    return 2 * B * (theta_f - theta) >= omega * omega + (a + B) * (a * T * T + 2 * T * omega)


def seed_guard(theta: N, omega: N, theta_f: N, A: N, B: N, T: N) -> Any:
    """Guard Q_A of the seed's controller: accelerate with A only if this holds, else brake."""
    return accel_guard(theta, omega, theta_f, A, B, T)


def position_after(theta: N, omega: N, a: N, t: N) -> N:
    """Position after time t at constant acceleration a (no domain clipping)."""
    result: N = theta + omega * t + a * t * t / 2
    return result


def speed_after(omega: N, a: N, t: N) -> N:
    """Speed after time t at constant acceleration a (no domain clipping)."""
    result: N = omega + a * t
    return result


# Relative margin that makes the float guard sound: evaluating the guard's three terms and
# their difference in binary64 errs by at most ~10 ulp of the terms' magnitude (no
# cancellation inside the terms: a, omega >= 0), far below this margin, so a choice that
# passes `guard_holds_robustly` satisfies `accel_guard` in exact arithmetic on the same inputs.
# The absolute floor covers underflow (subnormal speeds whose square rounds to 0); it is far
# below any physical distance, so it costs nothing but a brake at rest on the target.
GUARD_ROUNDING_MARGIN = 1e-12
GUARD_ABSOLUTE_MARGIN = 1e-200


def guard_holds_robustly(theta: float, omega: float, theta_f: float, a: float, B: float,
                         T: float) -> bool:
    """`accel_guard` evaluated in floats with a margin that covers rounding (exact-sound)."""
    lhs = 2.0 * B * (theta_f - theta)
    v2 = omega * omega
    grow = (a + B) * (a * T * T + 2.0 * T * omega)
    return lhs - v2 - grow >= (GUARD_ROUNDING_MARGIN * (abs(lhs) + v2 + abs(grow))
                               + GUARD_ABSOLUTE_MARGIN)


def max_admissible_accel(theta: float, omega: float, theta_f: float, A: float, B: float,
                         T: float) -> float:
    """Largest a in [0, A] satisfying `accel_guard`, or -B when even a = 0 fails.

    The guard is the quadratic T²·a² + (2Tω + BT²)·a + (2BTω + ω² − 2B(θf − θ)) ≤ 0 in a;
    its larger root is the bound. Floats only (square root); the proofs quantify over every
    a in [0, A] that satisfies the guard, so they cover this choice. The returned a passes
    `guard_holds_robustly`, hence the exact guard too, despite rounding.
    """
    if not guard_holds_robustly(theta, omega, theta_f, 0.0, B, T):
        return -B
    slack = 2.0 * B * (theta_f - theta) - omega * omega
    c = 2.0 * B * T * omega - slack
    b = 2.0 * T * omega + B * T * T
    qa = T * T
    disc = max(0.0, b * b - 4.0 * qa * c)
    root: float = (-b + disc**0.5) / (2.0 * qa)
    a = min(A, max(0.0, root))
    # Rounding can put the root a hair outside the guard: step back inside, in growing steps.
    step = 1e-12
    while a > 0.0 and not guard_holds_robustly(theta, omega, theta_f, a, B, T):
        a = max(0.0, a * (1.0 - step) - 1e-300)
        step *= 10.0
    return a


def relative_guard(gap: N, closing_speed: N, A_close: N, B_close: N, T: N) -> Any:
    """Guard for parallel control on a relative coordinate (link fold angle, link-link gap).

    The same 1-D model in gap coordinates: position 0, target = gap to the closest allowed
    value, speed = closing speed (>= 0 when approaching), worst-case closing acceleration
    A_close (the sum of the contributions of every joint that moves the pair when each
    accelerates at its limit), and B_close the closing deceleration that braking all of those
    joints guarantees. When it holds, any closing acceleration in [-B_close, A_close] for one
    cycle keeps ``invariant(0, closing_speed, gap, B_close)``.
    """
    return accel_guard(0 * gap, closing_speed, gap, A_close, B_close, T)
