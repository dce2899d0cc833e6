from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.robot import DHJoint
from control.motion.joint import (
    JointLimits,
    check_kind,
    integrate,
    joint_accel,
)
from control.motion.model import invariant, position_after, speed_after
from hri.core.errors import ConfigError

KINDS = ("seed", "max-admissible")
SAMPLES = (0.0, 0.125, 0.25, 0.5, 0.75, 0.9, 1.0)


def _start(draw_d: float, draw_u: float, B: float) -> tuple[float, float]:
    """Distance and speed towards the target satisfying the invariant."""
    return draw_d, draw_u * math.sqrt(2.0 * B * draw_d)


@settings(max_examples=150, deadline=None)
@given(
    A=st.floats(0.1, 50.0), B=st.floats(0.1, 50.0), T=st.floats(1e-3, 0.1),
    d=st.floats(0.0, 3.0), u=st.floats(0.0, 1.0), theta0=st.floats(-3.0, 3.0),
    direction=st.sampled_from((1.0, -1.0)), kind=st.sampled_from(KINDS),
    v_max=st.floats(0.05, 20.0), brake_ratio=st.sampled_from((1.0, 1.0, 1.3, 2.0)),
)
def test_never_passes_target_and_invariant_holds_within_each_cycle(
    A: float, B: float, T: float, d: float, u: float, theta0: float, direction: float,
    kind: str, v_max: float, brake_ratio: float,
) -> None:
    # brake_ratio > 1: braking is commanded harder than the model's B (it must stay safe).
    d, v0 = _start(d, u, B)
    limits = JointLimits(A=A, B=B, v_max=max(v_max, v0 * 1.01 + 1e-9), tol=1e-6,
                         brake_cmd=B * brake_ratio)
    theta, omega = theta0, direction * v0
    theta_f = theta0 + direction * d
    eps = 1e-9 * max(1.0, 2.0 * B * d)
    k = check_kind(kind)
    for _ in range(150):
        a = joint_accel(theta, omega, theta_f, limits, T, k)
        for frac in SAMPLES:
            th, om = integrate(theta, omega, a, frac * T)
            # Towards-target frame: x = s·θ, v = s·ω.
            x, v, x_f = direction * th, direction * om, direction * theta_f
            assert v >= -eps, "the joint reversed"
            assert x <= x_f + eps, "the joint passed its target"
            assert v * v <= 2.0 * B * (x_f - x) + eps, "invariant broken inside a cycle"
            assert bool(invariant(x, max(v, 0.0), x_f + eps, B))
        theta, omega = integrate(theta, omega, a, T)


@settings(max_examples=100, deadline=None)
@given(
    A=st.floats(0.5, 20.0), B=st.floats(0.5, 20.0), T=st.floats(2e-3, 0.05),
    d=st.floats(0.0, 2.0), u=st.floats(0.0, 1.0), direction=st.sampled_from((1.0, -1.0)),
    v_max=st.floats(0.2, 5.0),
)
def test_max_admissible_reaches_target_in_bounded_cycles(
    A: float, B: float, T: float, d: float, u: float, direction: float, v_max: float,
) -> None:
    d, v0 = _start(d, u, B)
    v_max = max(v_max, v0)
    limits = JointLimits(A=A, B=B, v_max=v_max, tol=1e-4)
    theta, omega, theta_f = 0.0, direction * v0, direction * d
    # Time to cover d at the speed limit, plus ramps, plus a bounded creep at the end.
    bound = math.ceil((d / v_max + 2.0 * v_max / min(A, B)) / T) + 300
    for _ in range(bound + 1):
        if abs(theta_f - theta) <= 1e-3 and abs(omega) <= 1e-6:
            break
        a = joint_accel(theta, omega, theta_f, limits, T, "max-admissible")
        theta, omega = integrate(theta, omega, a, T)
    else:
        pytest.fail(f"not within 1e-3 of the target after {bound} cycles")
    assert abs(theta_f - theta) <= 1e-3


@settings(max_examples=60, deadline=None)
@given(A=st.floats(0.5, 20.0), B=st.floats(0.5, 20.0), T=st.floats(5e-3, 0.1),
       frac=st.floats(0.05, 0.95))
def test_seed_controller_stalls_at_rest_short_of_target(
    A: float, B: float, T: float, frac: float,
) -> None:
    stall = (A + B) * A * T * T / (2.0 * B)
    d = frac * stall
    limits = JointLimits(A=A, B=B, v_max=100.0, tol=1e-9)
    theta, omega = 0.0, 0.0
    for _ in range(100):
        theta, omega = integrate(theta, omega, joint_accel(theta, omega, d, limits, T, "seed"),
                                 T)
    assert theta == 0.0 and omega == 0.0, "the seed controller moved"
    # The same start is live for the max-admissible controller.
    theta = 0.0
    for _ in range(2000):
        theta, omega = integrate(
            theta, omega, joint_accel(theta, omega, d, limits, T, "max-admissible"), T)
    assert abs(d - theta) <= 1e-3 * max(d, 1e-9) + 1e-12


def test_speed_limit_respected() -> None:
    limits = JointLimits(A=10.0, B=10.0, v_max=0.5)
    theta, omega, T = 0.0, 0.0, 0.01
    peak = 0.0
    for _ in range(1000):
        theta, omega = integrate(theta, omega, joint_accel(theta, omega, 3.0, limits, T), T)
        peak = max(peak, abs(omega))
    assert peak <= 0.5 + 1e-12
    assert abs(theta - 3.0) < 1e-3


def test_moving_away_brakes_then_returns() -> None:
    limits = JointLimits(A=5.0, B=5.0, v_max=2.0, tol=1e-5)
    theta, omega, T = 0.0, -1.0, 0.01  # target ahead, moving away
    a = joint_accel(theta, omega, 1.0, limits, T)
    assert a == pytest.approx(5.0)
    for _ in range(2000):
        theta, omega = integrate(theta, omega, joint_accel(theta, omega, 1.0, limits, T), T)
    assert abs(theta - 1.0) < 1e-3


def test_holds_at_target() -> None:
    limits = JointLimits(A=5.0, B=5.0, v_max=2.0, tol=1e-4)
    assert joint_accel(1.00005, 0.0, 1.0, limits, 0.01) == 0.0
    assert joint_accel(1.0, 0.0, 1.0, limits, 0.01, "seed") == 0.0


def test_integrate_matches_model_and_never_reverses() -> None:
    th, om = integrate(0.2, 1.5, 2.0, 0.1)
    assert th == pytest.approx(position_after(0.2, 1.5, 2.0, 0.1))
    assert om == pytest.approx(speed_after(1.5, 2.0, 0.1))
    th, om = integrate(0.0, 0.3, -10.0, 0.1)  # stops after 0.03 s
    assert om == 0.0
    assert th == pytest.approx(0.3 * 0.3 / 20.0)
    th, om = integrate(0.0, -0.3, 10.0, 0.1)
    assert om == 0.0 and th == pytest.approx(-0.3 * 0.3 / 20.0)


def test_prismatic_limits_from_dh() -> None:
    joint = DHJoint(a=0.0, alpha=0.0, d=0.0, theta=0.0, kind="prismatic", q_min=0.0,
                    q_max=0.5, v_max=0.3, a_max=2.0, radius=0.02, name="x")
    lim = JointLimits.from_dh(joint, brake=1.5)
    assert (lim.A, lim.B, lim.v_max, lim.brake_cmd) == (2.0, 1.5, 0.3, 2.0)
    with pytest.raises(ConfigError, match="brake 3.0 exceeds its acceleration limit 2.0"):
        JointLimits.from_dh(joint, brake=3.0)


def test_bad_config_messages() -> None:
    with pytest.raises(ConfigError, match="joint limit B must be positive"):
        JointLimits(A=1.0, B=0.0, v_max=1.0)
    with pytest.raises(ConfigError, match="brake_cmd 1.0 is below the model's brake B 2.0"):
        JointLimits(A=1.0, B=2.0, v_max=1.0, brake_cmd=1.0)
    with pytest.raises(ConfigError, match="controller 'bang' is not one of 'seed', "
                                          "'max-admissible'"):
        check_kind("bang")


@settings(max_examples=60, deadline=None)
@given(robot=st.sampled_from(("cartesian3p", "planar2r", "panda")), joint=st.integers(0, 6),
       a=st.floats(0.0, 1.0), b=st.floats(0.0, 1.0), u=st.floats(0.0, 1.0),
       kind=st.sampled_from(KINDS), T=st.sampled_from((1e-3, 4e-3, 2e-2)))
def test_limits_of_real_joints_revolute_and_prismatic(
    robot: str, joint: int, a: float, b: float, u: float, kind: str, T: float,
) -> None:
    from control.arm.robots import get_robot

    r = get_robot(robot)
    j = r.joints[joint % r.dof]
    lim = JointLimits.from_dh(j, brake=0.7 * j.a_max)
    theta = j.q_min + a * (j.q_max - j.q_min)
    theta_f = j.q_min + b * (j.q_max - j.q_min)
    s = 1.0 if theta_f >= theta else -1.0
    omega = s * min(u * math.sqrt(2.0 * lim.B * abs(theta_f - theta)), j.v_max)
    eps = 1e-9
    for _ in range(400):
        acc = joint_accel(theta, omega, theta_f, lim, T, check_kind(kind))
        for frac in SAMPLES:
            th, om = integrate(theta, omega, acc, frac * T)
            x, v, x_f = s * th, s * om, s * theta_f
            assert x <= x_f + eps and v * v <= 2.0 * lim.B * (x_f - x) + eps
            assert j.q_min - eps <= th <= j.q_max + eps
            assert abs(om) <= j.v_max + eps
        theta, omega = integrate(theta, omega, acc, T)
