from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.robots import get_robot
from control.motion.joint import integrate
from control.motion.model import invariant
from control.motion.multi import (
    ControllerParams,
    MotionRefusedError,
    check_parallel_path,
    cycle,
    relative_gaps,
    relative_invariant_holds,
    wrap_target,
)
from hri.core.errors import ConfigError

DEG = math.pi / 180.0
SEED_START = np.array([-10.0, 170.0]) * DEG
# Both joints anticlockwise by 20°, as a continuous path (seed §I, Fig. 1).
SEED_PATH_END = np.array([10.0, 190.0]) * DEG


def _step(q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, T: float
          ) -> tuple[np.ndarray, np.ndarray]:
    out = [integrate(float(a), float(b), float(c), T) for a, b, c in zip(q, qd, qdd, strict=True)]
    return np.array([o[0] for o in out]), np.array([o[1] for o in out])


def _joint_invariants(q: np.ndarray, qd: np.ndarray, qf: np.ndarray,
                      params: ControllerParams) -> bool:
    for i, lim in enumerate(params.limits):
        s = 1.0 if qf[i] >= q[i] else -1.0
        v = s * qd[i]
        if v > 0 and not invariant(s * q[i], v, s * qf[i] + 1e-9, lim.B):
            return False
    return True


def _rollout(params: ControllerParams, q: np.ndarray, q_target: np.ndarray, cycles: int
             ) -> tuple[np.ndarray, np.ndarray, list[float], list[tuple[int, ...]], bool]:
    robot = params.robot
    qd = np.zeros_like(q)
    min_gap: list[float] = []
    braked: list[tuple[int, ...]] = []
    arrived = False
    cache = None
    for _ in range(cycles):
        cmd = cycle(q, qd, q_target, params, cache)
        cache = cmd.cache
        braked.append(cmd.guard_braked)
        if cmd.arrived:
            arrived = True
            break
        q, qd = _step(q, qd, cmd.qdd, params.T)
        gaps = relative_gaps(robot, params.guards, q)
        min_gap.append(float(gaps.min()) if gaps.size else math.inf)
        assert relative_invariant_holds(robot, params.guards, q, qd).all()
        assert _joint_invariants(q, qd, q_target, params)
    return q, qd, min_gap, braked, arrived


def test_seed_2r_example_refused_in_parallel_mode() -> None:
    robot = get_robot("planar2r")
    params = ControllerParams.for_robot(robot, T=0.005, mode="parallel")
    with pytest.raises(MotionRefusedError, match=r"link 2 folds onto link 1: \|θ2\| would pass "
                                                 r"170\.8°; use sequential control"):
        check_parallel_path(params, SEED_START, SEED_PATH_END)
    # Even when driven along that path anyway, the fold guard brakes joint 2 short of the fold:
    # the relative invariant holds every cycle, the fold is never crossed, the target not reached.
    q, _, min_gap, braked, arrived = _rollout(params, SEED_START.copy(), SEED_PATH_END, 1500)
    assert not arrived
    assert min(min_gap) >= 0.0
    assert any(1 in b for b in braked)
    assert q[1] < params.guards.fold_limit[0]


def test_seed_2r_example_completed_in_sequential_mode() -> None:
    robot = get_robot("planar2r")
    params = ControllerParams.for_robot(robot, T=0.005, mode="sequential")
    target = wrap_target(robot, SEED_PATH_END)
    assert target[1] == pytest.approx(-170.0 * DEG)
    q, _, min_gap, _, arrived = _rollout(params, SEED_START.copy(), target, 4000)
    assert arrived
    np.testing.assert_allclose(q, target, atol=1e-4)
    assert min(min_gap) >= 0.0  # never folded


def test_the_same_fold_guard_stops_a_careless_single_joint() -> None:
    # A sequential target inside the fold zone: the guard stops joint 2 before the fold.
    robot = get_robot("planar2r")
    params = ControllerParams.for_robot(robot, T=0.005, mode="sequential")
    q, _, min_gap, _, arrived = _rollout(params, np.array([0.0, 160.0 * DEG]),
                                         np.array([0.0, 178.0 * DEG]), 1500)
    assert not arrived and min(min_gap) >= 0.0


@pytest.mark.parametrize("name", ["arm4", "panda", "iiwa14"])
def test_parallel_reach_keeps_link_pairs_apart(name: str) -> None:
    robot = get_robot(name)
    params = ControllerParams.for_robot(robot, T=0.01, mode="parallel")
    assert params.guards.pairs.shape[0] > 0
    rng = np.random.default_rng(3)
    zeros = np.zeros(robot.dof)
    done = 0
    for _ in range(40):
        q0, qf = robot.random_q(rng), robot.random_q(rng)
        try:
            check_parallel_path(params, q0, qf)
        except MotionRefusedError:
            continue
        assert relative_invariant_holds(robot, params.guards, q0, zeros).all()
        q, _, min_gap, _, arrived = _rollout(params, q0, qf, 1500)
        assert min(min_gap) >= 0.0
        done += arrived
        if done >= 2:
            break
    assert done >= 1


def test_pair_guard_engages_when_links_close_in() -> None:
    # Drive two Panda links towards each other; the guard must brake before contact.
    robot = get_robot("panda")
    params = ControllerParams.for_robot(robot, T=0.01, mode="parallel")
    rng = np.random.default_rng(7)
    engaged = 0
    for _ in range(200):
        q0, qf = robot.random_q(rng), robot.random_q(rng)
        g0 = relative_gaps(robot, params.guards, q0)
        gf = relative_gaps(robot, params.guards, qf)
        if g0.min() < 0.05 or gf.min() >= 0.0:
            continue  # want: start clear, target in self-contact
        _, _, min_gap, braked, arrived = _rollout(params, q0, qf, 600)
        assert not arrived and min(min_gap) >= 0.0
        engaged += any(braked)
        if engaged >= 2:
            break
    assert engaged >= 1


def test_wrap_and_mode_errors() -> None:
    robot = get_robot("planar2r")
    with pytest.raises(ConfigError, match="mode 'both' is not one of 'sequential', 'parallel'"):
        ControllerParams.for_robot(robot, T=0.01, mode="both")  # type: ignore[arg-type]
    cart = get_robot("cartesian3p")
    with pytest.raises(ConfigError, match="target 9.0 is outside its limits"):
        wrap_target(cart, np.array([9.0, 0.1, 0.1]))


def test_cycle_float_guard_path_equals_vectorised_terms() -> None:
    from control.motion.model import relative_guard
    from control.motion.multi import relative_terms

    robot = get_robot("panda")
    params = ControllerParams.for_robot(robot, T=0.002, mode="parallel")
    g = params.guards
    rng = np.random.default_rng(4)
    braked_any = passed_any = False
    for _ in range(300):
        q = robot.random_q(rng)
        qd = rng.uniform(-1.0, 1.0, robot.dof) * rng.uniform(0.0, 1.0) ** 3
        cmd = cycle(q, qd, robot.random_q(rng), params)  # exact gaps (no cache)
        gaps = relative_gaps(robot, g, q)
        unguarded = cmd.qdd.copy()
        c, A_c, B_c = relative_terms(g, q, qd, unguarded, params.T)
        ok = np.asarray(relative_guard(gaps, c, A_c, B_c, params.T), dtype=bool)
        if cmd.guard_braked:
            braked_any = True
            # After braking, every row passes or only involves braked joints.
            for r in np.flatnonzero(~ok):
                assert set(np.flatnonzero(g.contributes[r])) <= set(cmd.guard_braked)
        else:
            passed_any = True
            assert ok.all(), "the float path let through a command the numpy form rejects"
    assert braked_any and passed_any


def test_cycle_with_shared_segments_equals_its_own_kinematics() -> None:
    from control.arm.kinematics import link_segments

    robot = get_robot("panda")
    params = ControllerParams.for_robot(robot, T=0.002, mode="parallel")
    rng = np.random.default_rng(9)
    for _ in range(50):
        q = robot.random_q(rng)
        qd = rng.uniform(-1.0, 1.0, robot.dof)
        target = robot.random_q(rng)
        own = cycle(q, qd, target, params)
        shared = cycle(q, qd, target, params, link_segments=link_segments(robot, q))
        np.testing.assert_array_equal(shared.qdd, own.qdd)
        assert shared.guard_braked == own.guard_braked and shared.exact_gaps
        assert own.cache is not None and shared.cache is not None
        np.testing.assert_array_equal(shared.cache.pair_gaps, own.cache.pair_gaps)
        # With a cache from a nearby configuration: the bound path decides the same.
        q_near = q + rng.normal(0.0, 0.01, robot.dof)
        bounded = cycle(q_near, qd, target, params, own.cache)
        exact = cycle(q_near, qd, target, params, own.cache,
                      link_segments=link_segments(robot, q_near))
        np.testing.assert_array_equal(bounded.qdd, exact.qdd)
        assert bounded.guard_braked == exact.guard_braked and exact.exact_gaps
        # The float pair gaps are the capsule gaps of the guarded pairs.
        np.testing.assert_allclose(own.cache.pair_gaps,
                                   relative_gaps(robot, params.guards, q)[:params.guards.n_pairs],
                                   rtol=0, atol=1e-12)


@settings(max_examples=300, deadline=None)
@given(gap=st.floats(-1.0, 1.0), c=st.floats(0.0, 5.0), A=st.floats(0.0, 50.0),
       B=st.floats(1e-3, 50.0), T=st.floats(1e-4, 1e-2), drift=st.floats(0.0, 0.1),
       use_drift=st.booleans())
def test_float_pair_guard_accepts_only_what_the_exact_guard_accepts(
        gap: float, c: float, A: float, B: float, T: float, drift: float, use_drift: bool
        ) -> None:
    from fractions import Fraction

    from control.motion.model import relative_guard
    from control.motion.multi import _failing

    failed = _failing([(c, A, B, drift)], [gap], T, use_drift)
    F = Fraction
    x = F(gap) - F(drift) if use_drift else F(gap)
    exact = bool(relative_guard(x, F(c), F(A), F(B), F(T)))
    if failed == []:
        assert exact  # sound: rounding never accepts a failing state
    else:
        # and not needlessly strict: a rejected state is within the margin of failing
        lhs = 2 * F(B) * x
        rhs = F(c) ** 2 + (F(A) + F(B)) * (F(A) * F(T) ** 2 + 2 * F(T) * F(c))
        assert lhs - rhs <= F(1e-9) * (abs(lhs) + abs(rhs)) + F(1e-190)


def test_float_pair_guard_rejects_a_state_rounding_would_accept() -> None:
    """A state exactly on the guard's boundary in floats but failing it exactly is braked."""
    from fractions import Fraction

    from control.motion.model import relative_guard
    from control.motion.multi import relative_guard_robust

    rng = np.random.default_rng(3)
    found = 0
    for _ in range(20000):
        c, A, B, T = rng.uniform(0, 3), rng.uniform(0, 20), rng.uniform(1, 20), 1e-3
        rhs = c * c + (A + B) * (A * T * T + 2 * T * c)
        gap = rhs / (2 * B)  # on the boundary up to rounding
        plain = 2 * B * gap >= rhs
        exact = bool(relative_guard(*(Fraction(v) for v in (gap, c, A, B, T))))
        if plain and not exact:
            found += 1
            assert not relative_guard_robust(gap, c, A, B, T)
    assert found > 0  # the case exists, so the margin matters
