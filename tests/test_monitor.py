from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.motion.joint import JointLimits, integrate, joint_accel
from control.motion.monitor import MonitorConfig, RuntimeMonitor, transition_fits
from hri.core.errors import ConfigError

WEAK = 0.8  # the faulty actuator delivers 80% of any commanded deceleration


def _weak_plant(theta: float, omega: float, a: float, T: float, t: float
                ) -> tuple[float, float]:
    """An actuator whose brake is 20% weaker than commanded; accelerating is faithful."""
    braking = omega != 0.0 and a * omega < 0.0
    return integrate(theta, omega, WEAK * a if braking else a, t)


@settings(max_examples=80, deadline=None)
@given(rating=st.floats(1.0, 30.0), T=st.floats(2e-3, 0.03), reach=st.floats(20.0, 400.0),
       direction=st.sampled_from((1.0, -1.0)), v_frac=st.floats(0.3, 1.0))
def test_weak_brake_trips_within_one_cycle_and_still_stops_before_target(
    rating: float, T: float, reach: float, direction: float, v_frac: float,
) -> None:
    # Plan with B = 0.7·rating, brake at the full rating (control.motion.monitor docstring).
    d = reach * rating * T * T
    v_max = max(v_frac * (rating * d) ** 0.5, 2.0 * rating * T)
    lim = JointLimits(A=rating, B=0.7 * rating, v_max=v_max, tol=1e-6, brake_cmd=rating)
    mon = RuntimeMonitor(T=T, limits=(lim,))
    theta, omega, theta_f = 0.0, 0.0, direction * d
    first_brake: int | None = None
    for k in range(20000):
        a = float(mon.filter(np.array([joint_accel(theta, omega, theta_f, lim, T)]),
                             np.array([omega]))[0])
        if first_brake is None and a * omega < 0.0:
            first_brake = k
        for frac in (0.25, 0.5, 0.75, 1.0):
            th, _ = _weak_plant(theta, omega, a, T, frac * T)
            assert direction * (theta_f - th) >= -1e-12, "passed the target"
        new_theta, new_omega = _weak_plant(theta, omega, a, T, T)
        mon.check(k, np.array([theta]), np.array([omega]), np.array([a]),
                  np.array([new_theta]), np.array([new_omega]))
        theta, omega = new_theta, new_omega
        if mon.tripped and omega == 0.0:
            break
    assert first_brake is not None
    assert mon.tripped
    assert mon.tripped_at == first_brake, "not detected in the first braking cycle"
    assert omega == 0.0
    assert direction * (theta_f - theta) >= 0.0
    report = mon.report()
    assert report["tripped_at_cycle"] == first_brake and report["mismatches"] >= 1


def test_faithful_actuator_never_trips_over_long_runs() -> None:
    rng = np.random.default_rng(11)
    T = 0.001
    limits = tuple(JointLimits(A=a, B=0.7 * a, v_max=v, brake_cmd=a)
                   for a, v in zip(rng.uniform(2, 20, 7), rng.uniform(1.5, 3, 7), strict=True))
    mon = RuntimeMonitor(T=T, limits=limits, config=MonitorConfig())
    q = np.zeros(7)
    qd = np.zeros(7)
    for _ in range(6):
        target = rng.uniform(-2.0, 2.0, 7)
        for k in range(5000):
            qdd = mon.filter(np.array([joint_accel(float(q[i]), float(qd[i]), float(target[i]),
                                                   limits[i], T) for i in range(7)]), qd)
            step = [integrate(float(q[i]), float(qd[i]), float(qdd[i]), T) for i in range(7)]
            q1 = np.array([s[0] for s in step])
            qd1 = np.array([s[1] for s in step])
            assert mon.check(k, q, qd, qdd, q1, qd1)
            q, qd = q1, qd1
        np.testing.assert_allclose(q, target, atol=1e-3)
    assert not mon.tripped and mon.events == [] and mon.cycles_checked == 30000


def test_transition_check_and_config() -> None:
    fits, pt, pw, ep, ev = transition_fits(0.0, 1.0, -2.0, 0.1, 0.09, 0.8, MonitorConfig())
    assert fits and pt == pytest.approx(0.09) and pw == pytest.approx(0.8)
    fits, *_ = transition_fits(0.0, 1.0, -2.0, 0.1, 0.0905, 0.8, MonitorConfig())
    assert not fits
    with pytest.raises(ConfigError, match="monitor tol_vel must be positive"):
        MonitorConfig(tol_vel=0.0)
