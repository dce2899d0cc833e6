from __future__ import annotations

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from control.motion import model

pos = st.floats(min_value=1e-3, max_value=50.0)
period = st.floats(min_value=1e-4, max_value=0.2)


@settings(max_examples=400, deadline=None)
@given(theta=st.floats(-10, 10), dist=st.floats(0.0, 5.0), frac=st.floats(0.0, 1.0),
       A=pos, B=pos, T=period)
def test_max_admissible_choice_satisfies_the_exact_guard(theta: float, dist: float, frac: float,
                                                          A: float, B: float, T: float) -> None:
    theta_f = theta + dist
    omega = frac * (2.0 * B * (theta_f - theta)) ** 0.5
    a = model.max_admissible_accel(theta, omega, theta_f, A, B, T)
    assert a == -B or 0.0 <= a <= A
    if a >= 0.0:
        exact = [Fraction(x) for x in (theta, omega, theta_f, a, B, T)]
        assert model.accel_guard(*exact)


@settings(max_examples=200, deadline=None)
@given(dist=st.floats(1e-9, 5.0), A=pos, B=pos, T=period)
def test_at_rest_short_of_the_target_the_choice_moves(dist: float, A: float, B: float,
                                                       T: float) -> None:
    assert model.max_admissible_accel(0.0, 0.0, dist, A, B, T) > 0.0


@settings(max_examples=200, deadline=None)
@given(dist=st.floats(1e-6, 5.0), A=pos, B=pos, T=period)
def test_choice_is_maximal(dist: float, A: float, B: float, T: float) -> None:
    a = model.max_admissible_accel(0.0, 0.0, dist, A, B, T)
    if a < A:
        bigger = a * (1 + 1e-6) + 1e-12
        assert not model.accel_guard(0.0, 0.0, dist, bigger, B, T)
