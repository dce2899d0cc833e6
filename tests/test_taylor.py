"""Certified Taylor bounds and the polynomial FK against the exact functions on dense grids."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.robot import DHJoint, Robot
from control.proofs.planar_fk import PlanarArm, fk_polynomial
from control.proofs.taylor import (
    PI_HI,
    PI_LO,
    REDUCED_RADIUS,
    reduce_angle,
    taylor,
    trig_approximation,
)
from hri.core.errors import ConfigError

# math.sin/cos are within 1 ulp (glibc); that is the reference's own error.
REF_ULP = 2.0**-52


def test_pi_enclosure_contains_float_pi_and_is_tight() -> None:
    assert Fraction(1, 10**35) == PI_HI - PI_LO
    # π's float is below π by ≈ 1.22e-16: it must lie below the enclosure.
    assert Fraction(math.pi) < PI_LO
    assert PI_LO - Fraction(math.pi) < Fraction(2, 10**16)


@pytest.mark.parametrize("func", ["sin", "cos"])
@pytest.mark.parametrize("degree", [2, 3, 4, 5, 6, 7, 9])
def test_remainder_bound_holds_and_is_tight_on_reduced_interval(func: str, degree: int) -> None:
    poly = taylor(func, degree)  # type: ignore[arg-type]
    r = np.linspace(-float(REDUCED_RADIUS), float(REDUCED_RADIUS), 20001)
    exact = np.sin(r) if func == "sin" else np.cos(r)
    approx = np.array([poly(float(x)) for x in r])
    err = np.abs(approx - exact)
    bound = float(poly.remainder)
    assert np.all(err <= bound + 4 * REF_ULP)
    # The Lagrange bound uses max|f^(m+1)| ≤ 1: close to the truth at the interval's ends.
    assert err.max() >= 0.5 * bound


def test_lagrange_uses_the_derivative_bound_not_the_function() -> None:
    # For sin of degree 5 the next term is x^7/7!: the bound must be radius^7/7!.
    poly = taylor("sin", 5)
    assert poly.order == 6
    assert poly.remainder == REDUCED_RADIUS**7 / math.factorial(7)
    assert poly.coefficients[3] == Fraction(-1, 6)


@pytest.mark.parametrize("degree", [5, 9, 17])
def test_certified_sin_cos_over_wide_range(degree: int) -> None:
    trig = trig_approximation(degree)
    xs = np.concatenate([np.linspace(-40.0, 40.0, 4001), np.linspace(1e5, 1e5 + 10, 201)])
    for x in xs:
        s, c = trig.sin(float(x)), trig.cos(float(x))
        assert abs(s.value - math.sin(x)) <= s.error + REF_ULP
        assert abs(c.value - math.cos(x)) <= c.error + REF_ULP


@settings(max_examples=200, deadline=None)
@given(x=st.floats(-1e6, 1e6, allow_nan=False))
def test_certified_bound_property(x: float) -> None:
    trig = trig_approximation(9)
    s, c = trig.sin(x), trig.cos(x)
    assert abs(s.value - math.sin(x)) <= s.error + REF_ULP
    assert abs(c.value - math.cos(x)) <= c.error + REF_ULP
    assert s.error < 1e-7


def test_reduction_charges_the_error_of_pi() -> None:
    small, large = reduce_angle(1.0), reduce_angle(1e9)
    assert abs(small.r) <= math.pi / 4 + 1e-15 and abs(large.r) <= math.pi / 4 + 1e-15
    assert large.error >= abs(large.k) * (PI_HI - PI_LO) / 2 > small.error - Fraction(1, 2**53)
    # Quadrant identity: x = k·π/2 + r.
    assert abs(small.k * math.pi / 2 + small.r - 1.0) < 1e-15


@pytest.mark.parametrize("bad", [math.nan, math.inf, 2.0**41])
def test_reduction_refuses_what_it_does_not_cover(bad: float) -> None:
    with pytest.raises(ConfigError, match="must be finite with"):
        reduce_angle(bad)


def test_bad_taylor_arguments_are_refused() -> None:
    with pytest.raises(ConfigError, match="is not one of 'sin', 'cos'"):
        taylor("tan", 3)  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="degree must be >= 0"):
        taylor("sin", -1)


@pytest.mark.parametrize("lengths", [(0.5, 0.4), (0.4, 0.3, 0.2), (1.0, 0.01, 0.5, 0.25)])
@pytest.mark.parametrize("degree", [5, 9, 15])
def test_polynomial_fk_error_never_exceeds_its_bound(lengths: tuple[float, ...],
                                                     degree: int) -> None:
    rng = np.random.default_rng(7)
    arm = PlanarArm.from_lengths(lengths)
    trig = trig_approximation(degree)
    ratio = 0.0
    for q in rng.uniform(-2 * np.pi, 2 * np.pi, size=(400, len(lengths))):
        p = fk_polynomial(arm, q, trig)
        exact = arm.fk_exact(q)
        # numpy's own cos/sin and sums: a few ulps of Σl.
        slack = 8 * REF_ULP * sum(lengths)
        err = max(abs(p.x - exact[0]), abs(p.y - exact[1]))
        assert err <= p.error + slack
        ratio = max(ratio, err / p.error)
    if degree <= 9:
        assert ratio > 0.05  # the bound is not vacuous


def test_planar_arm_from_dh_robot() -> None:
    joints = tuple(DHJoint(a=a, alpha=0.0, d=0.0, theta=off, kind="revolute", q_min=-3.0,
                           q_max=3.0, v_max=1.0, a_max=1.0, radius=0.05, name=f"j{i}")
                   for i, (a, off) in enumerate([(0.5, 0.1), (0.4, -0.2)]))
    robot = Robot(name="planar2r", joints=joints)
    arm = PlanarArm.from_robot(robot)
    q = np.array([0.3, 0.7])
    phi1, phi2 = 0.3 + 0.1, 0.3 + 0.1 + 0.7 - 0.2
    expected = [0.5 * math.cos(phi1) + 0.4 * math.cos(phi2),
                0.5 * math.sin(phi1) + 0.4 * math.sin(phi2)]
    assert np.allclose(arm.fk_exact(q), expected, atol=1e-15)
    p = fk_polynomial(arm, q)
    assert abs(p.x - expected[0]) <= p.error + 1e-15


def test_non_planar_robot_is_refused() -> None:
    joint = DHJoint(a=0.3, alpha=math.pi / 2, d=0.0, theta=0.0, kind="revolute", q_min=-1.0,
                    q_max=1.0, v_max=1.0, a_max=1.0, radius=0.05, name="shoulder")
    with pytest.raises(ConfigError, match="needs revolute joints with alpha = 0"):
        PlanarArm.from_robot(Robot(name="arm", joints=(joint,)))
