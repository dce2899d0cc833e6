"""Exact rational simulation of the joint ODE, used to replay Z3 counterexamples independently.

The flow of θ' = ω, ω' = a (a constant) is computed as the matrix exponential of the
nilpotent system y' = N·y, y = (θ, ω, a), summed until Nᵏ = 0 — exact in `Fraction`
arithmetic and independent of the closed forms in `control.motion.model`, so a replay is a second
opinion on the Z3 counterexample, not the same formula evaluated again.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

Matrix = list[list[Fraction]]

# y = (position, speed, acceleration): position' = speed, speed' = acceleration, accel' = 0.
_N: Matrix = [[Fraction(0), Fraction(1), Fraction(0)],
              [Fraction(0), Fraction(0), Fraction(1)],
              [Fraction(0), Fraction(0), Fraction(0)]]


def _matmul(a: Matrix, b: Matrix) -> Matrix:
    return [[sum((a[i][k] * b[k][j] for k in range(3)), Fraction(0)) for j in range(3)]
            for i in range(3)]


def _expm_nilpotent(t: Fraction) -> Matrix:
    """exp(N·t) = Σ (N·t)ᵏ/k!, which ends because N is nilpotent."""
    result = [[Fraction(int(i == j)) for j in range(3)] for i in range(3)]
    power = [row[:] for row in result]
    k = 0
    factorial = Fraction(1)
    while True:
        k += 1
        power = _matmul(power, _N)
        if all(x == 0 for row in power for x in row):
            return result
        factorial *= k
        scale = t**k / factorial
        result = [[result[i][j] + power[i][j] * scale for j in range(3)] for i in range(3)]


@dataclass(frozen=True)
class State1D:
    """Position [rad or m] and speed [rad/s or m/s] of one joint, exactly."""

    position: Fraction
    speed: Fraction


def flow(state: State1D, accel: Fraction, t: Fraction) -> State1D:
    """State after time t [s] at constant acceleration (no evolution domain)."""
    e = _expm_nilpotent(t)
    y0 = (state.position, state.speed, accel)
    y = [sum((e[i][j] * y0[j] for j in range(3)), Fraction(0)) for i in range(2)]
    return State1D(y[0], y[1])


def flow_in_domain(state: State1D, accel: Fraction, t: Fraction) -> tuple[State1D, Fraction]:
    """Evolve for up to t with domain speed >= 0: stops where the speed reaches 0 (KeYmaera X).

    Returns the final state and the time actually evolved.
    """
    if accel < 0 and state.speed >= 0:
        t_zero = -state.speed / accel
        if t_zero < t:
            return flow(state, accel, t_zero), t_zero
    return flow(state, accel, t), t


def stop_position(state: State1D, brake: Fraction) -> Fraction:
    """Where braking with deceleration `brake` > 0 brings a forward-moving joint to rest."""
    if state.speed <= 0:
        return state.position
    stopped, _ = flow_in_domain(state, -brake, state.speed / brake + 1)
    return stopped.position
