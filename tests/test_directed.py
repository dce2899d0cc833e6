"""The directed robot term: kernel = reference, never stricter than full speed, its bound holds."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.kinematics import link_segments
from control.safety.hitboxes import HitboxArrays
from control.safety.human_aware import PathState, directed_rates, stop_decels
from control.safety.pairs import (
    DirectedRates,
    SafetyParams,
    directed_rate,
    fast_link_limits,
    hitbox_limits,
    pair_geometry,
    prepare,
)
from control.sim.oracle import Oracle, directed_separation_deficit, separation_deficit
from hri.core.messages import BodyRegion
from hri.evaluation.scenarios.suite import task_path

PATH = task_path(0.7)
ROBOT = PATH.robot
PARAMS = SafetyParams()
T, HOLD = 0.004, 1 / 30


Point = tuple[np.ndarray, np.ndarray, PathState, np.ndarray, DirectedRates, np.ndarray]


def _point(k: int, sigma: float, sigma_dot: float) -> Point:
    """(q_a, q_b, state, link decelerations, directed rates, link segments) on segment k."""
    q_a, q_b = PATH.segment(k)
    state = PathState(sigma, sigma_dot)
    lim, prof = PATH.limits[k], PATH.profiles[k]
    k_eff, decels = stop_decels(prof, state, lim, T, HOLD)
    rates = directed_rates(prof, state, lim, T, HOLD, k_eff)
    seg = link_segments(ROBOT, q_a + sigma * (q_b - q_a))
    return q_a, q_b, state, decels, rates, seg


def _people(rng: np.random.Generator, seg: np.ndarray, n: int) -> HitboxArrays:
    centre = seg[rng.integers(0, seg.shape[0]), rng.integers(0, 2)]
    p0 = centre + rng.normal(0.0, 0.4, (n, 3))
    p1 = np.where(rng.random((n, 1)) < 0.3, p0, p0 + rng.normal(0, 0.2, (n, 3)))
    return HitboxArrays(p0=p0, p1=p1, radius=rng.uniform(0.03, 0.15, n),
                        region=rng.integers(0, len(BodyRegion), n).astype(np.int64),
                        v0=rng.normal(0, 1, (n, 3)), v1=rng.normal(0, 1, (n, 3)),
                        speed_sigma=rng.uniform(0, 1.0, n) ** 2 * 2.5,
                        measured=rng.random(n) < 0.7, track_id=np.zeros(n, np.int64),
                        stamp_s=0.0)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), k=st.integers(0, 5), sigma=st.floats(0.0, 1.0),
       rate=st.floats(0.0, 1.2), n=st.integers(1, 20))
def test_directed_kernel_equals_reference_and_never_stricter_than_full_speed(
        seed: int, k: int, sigma: float, rate: float, n: int) -> None:
    rng = np.random.default_rng(seed)
    _, _, _, decels, rates, seg = _point(k, sigma, rate * PATH.limits[k].v)
    hb = _people(rng, seg, n)
    T_r = float(rng.uniform(0.01, 0.3))
    gap, normal = pair_geometry(seg, ROBOT.radii, hb)
    full = hitbox_limits(gap, normal, hb, PARAMS, T_r, a_s=decels)
    ref = hitbox_limits(gap, normal, hb, PARAMS, T_r, a_s=decels, directed=rates)
    fast = fast_link_limits(seg, ROBOT.radii, prepare(hb, PARAMS), T_r, decels, rates)
    assert np.allclose(fast, ref, rtol=1e-9, atol=1e-9)
    assert np.all(ref >= full - 1e-12)
    # Without rates the kernel is today's full-speed rule.
    plain = fast_link_limits(seg, ROBOT.radii, prepare(hb, PARAMS), T_r, decels)
    assert np.allclose(plain, full, rtol=1e-9, atol=1e-9)


def test_a_link_moving_parallel_to_a_torso_is_charged_less_than_one_moving_at_it() -> None:
    _, _, _, decels, rates, seg = _point(1, 0.4, PATH.limits[1].v)
    tip = seg[-1, 1]
    jac = PATH.profiles[1].jac[80, -1, 1]  # the tool tip's ∂p/∂σ at σ = 0.4
    motion = jac / np.linalg.norm(jac)
    side = np.cross(motion, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    limits = {}
    for name, where in (("ahead", tip + 0.6 * motion), ("beside", tip + 0.6 * side)):
        for region in (BodyRegion.TORSO, BodyRegion.FACE):
            c = where[None, :]
            hb = HitboxArrays(p0=c, p1=c.copy(), radius=np.array([0.1]),
                              region=np.array([int(region)]), v0=np.zeros((1, 3)),
                              v1=np.zeros((1, 3)), speed_sigma=np.zeros(1),
                              measured=np.ones(1, bool), track_id=np.zeros(1, np.int64),
                              stamp_s=0.0)
            gap, normal = pair_geometry(seg, ROBOT.radii, hb)
            full = hitbox_limits(gap, normal, hb, PARAMS, 0.1, a_s=decels)[-1, 0]
            directed = hitbox_limits(gap, normal, hb, PARAMS, 0.1, a_s=decels,
                                     directed=rates)[-1, 0]
            fast = fast_link_limits(seg, ROBOT.radii, prepare(hb, PARAMS), 0.1, decels,
                                    rates)[-1, 0]
            assert fast == pytest.approx(directed, rel=1e-9)
            limits[name, region] = (full, directed)
    # Straight at the torso the link's speed is its speed towards it: (nearly) no gain.
    ahead, beside = limits["ahead", BodyRegion.TORSO], limits["beside", BodyRegion.TORSO]
    assert ahead[1] <= ahead[0] * 1.2
    # Beside it the link approaches slowly, so it may move faster.
    assert beside[1] > 1.25 * beside[0]
    # A face (no contact allowed) keeps S_p with the link's full speed, wherever it is.
    for where in ("ahead", "beside"):
        full, directed = limits[where, BodyRegion.FACE]
        assert directed == full


def test_where_the_axes_meet_the_full_speed_applies() -> None:
    _, _, _, decels, rates, seg = _point(2, 0.5, PATH.limits[2].v)
    mid = 0.5 * (seg[-1, 0] + seg[-1, 1])[None, :]  # a point on the tool link's axis
    hb = HitboxArrays(p0=mid, p1=mid.copy(), radius=np.array([0.05]),
                      region=np.array([int(BodyRegion.HAND)]), v0=np.zeros((1, 3)),
                      v1=np.zeros((1, 3)), speed_sigma=np.zeros(1), measured=np.ones(1, bool),
                      track_id=np.zeros(1, np.int64), stamp_s=0.0)
    gap, normal = pair_geometry(seg, ROBOT.radii, hb)
    assert np.isnan(directed_rate(normal, rates)[-1, 0])
    full = fast_link_limits(seg, ROBOT.radii, prepare(hb, PARAMS), 0.1, decels)
    both = fast_link_limits(seg, ROBOT.radii, prepare(hb, PARAMS), 0.1, decels, rates)
    assert both[-1, 0] == full[-1, 0]


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), k=st.integers(0, 5), sigma=st.floats(0.0, 0.95),
       rate=st.floats(0.05, 1.0))
def test_the_directed_rate_bounds_the_true_approach_over_the_stretch(
        seed: int, k: int, sigma: float, rate: float) -> None:
    # The projection argument on the real kinematics: along the stopping stretch every link's
    # axis distance to a fixed point falls by at most k_d·Δσ.
    rng = np.random.default_rng(seed)
    q_a, q_b, state, _, rates, seg = _point(k, sigma, rate * PATH.limits[k].v)
    hb = _people(rng, seg, 6)
    gap, normal = pair_geometry(seg, ROBOT.radii, hb)
    kd = directed_rate(normal, rates)
    lim = PATH.limits[k]
    sd = max(state.sigma_dot, lim.v)
    reach = min(1.0, sigma + sd * (T + HOLD) + sd * sd / (2 * lim.B))
    for s in np.linspace(sigma, reach, 25)[1:]:
        moved = link_segments(ROBOT, q_a + s * (q_b - q_a))
        gap_s, _ = pair_geometry(moved, ROBOT.radii, hb)
        bound = np.where(np.isnan(kd), -np.inf, gap - kd * (s - sigma))
        assert np.all(gap_s >= bound - 1e-9), float(np.max(bound - gap_s))


def test_the_oracle_judges_directed_separation_beside_full_speed() -> None:
    seg = np.array([[[-0.3, 0.0, 1.0], [0.0, 0.0, 1.0]]])
    radii = np.array([0.05])
    c = np.array([[0.25, 0.0, 1.0]])
    face = HitboxArrays(p0=c, p1=c.copy(), radius=np.array([0.1]),
                        region=np.array([int(BodyRegion.FACE)]), v0=np.zeros((1, 3)),
                        v1=np.zeros((1, 3)), speed_sigma=np.zeros(1), measured=np.ones(1, bool),
                        track_id=np.zeros(1, np.int64), stamp_s=0.0)
    v, a = np.array([0.5]), np.array([3.0])
    towards = np.array([[[0.5, 0.0, 0.0], [0.5, 0.0, 0.0]]])  # at the face
    sideways = np.array([[[0.0, 0.5, 0.0], [0.0, 0.5, 0.0]]])  # parallel to it
    full, _ = separation_deficit(seg, radii, v, a, face, PARAMS, 0.04)
    assert np.allclose(directed_separation_deficit(seg, radii, v, towards, a, face, PARAMS,
                                                   0.04), full)
    side = directed_separation_deficit(seg, radii, v, sideways, a, face, PARAMS, 0.04)
    assert side[0, 0] > full[0, 0]
    kinds = {}
    for name, vel in (("towards", towards), ("sideways", sideways)):
        oracle = Oracle(params=PARAMS, T_r=0.04)
        oracle.check_separation(0.0, seg, radii, v, a, face, endpoint_velocity=vel)
        kinds[name] = sorted(x.kind for x in oracle.violations)
    assert kinds["towards"] == ["separation", "separation-directed"]
    # 10 cm from a face at 0.5 m/s sideways: a full-speed deficit, not a directed one.
    assert full[0, 0] < 0.0
    assert kinds["sideways"] == (["separation"] if side[0, 0] >= 0.0
                                 else ["separation", "separation-directed"])
