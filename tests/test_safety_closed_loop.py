"""Closed loop on a line: the `hri` rule, cycle by cycle, with stale perception and real braking.

Independent of the S_p algebra: a link moves towards a person's face; perception arrives in
frames, late; each control cycle the rule's limit is applied with a finite deceleration; the
person accelerates towards the arm within the assumed bounds. The face must never be touched
while the link moves.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.hitboxes import HitboxArrays
from control.safety.limits import HriRule, SafetyScene, decide
from control.safety.pairs import SafetyParams
from hri.core.messages import BodyRegion

LINK_R, FACE_R, LINK_LEN = 0.05, 0.10, 0.3


def _face(x: float, speed_towards: float, stamp: float, region: BodyRegion) -> HitboxArrays:
    p = np.array([[x, 0.0, 1.0]])
    v = np.array([[-speed_towards, 0.0, 0.0]])
    return HitboxArrays(p0=p, p1=p.copy(), radius=np.array([FACE_R]),
                        region=np.array([int(region)]), v0=v, v1=v.copy(),
                        speed_sigma=np.array([0.05]), measured=np.ones(1, bool),
                        track_id=np.zeros(1, dtype=np.int64), stamp_s=stamp)


def run_loop(gap0: float, u0: float, a_h: float, latency: float, v_nominal: float,
             region: BodyRegion = BodyRegion.FACE) -> list[tuple[float, float]]:
    """Return (true gap, link speed) at every sub-step of a 3 s run, up to the first contact.

    (The person is kinematic: after contact they would walk through the arm.)
    """
    params = SafetyParams(control_period_s=0.004, stop_decel=3.0, max_perception_age_s=0.3)
    rule = HriRule()
    frame_dt, sub = 1.0 / 30.0, 4
    x_r, v_r = 0.0, 0.0  # link tip position and speed (+x, towards the person)
    x_h, u = x_r + LINK_R + FACE_R + gap0, u0  # face centre and closing speed (−x)
    cap = 1.6
    frames: list[tuple[float, float, float]] = []  # (stamp, x_h, u) as the camera saw it
    out = []
    t = 0.0
    next_frame = 0.0
    for _ in range(int(3.0 / params.control_period_s)):
        if t >= next_frame:
            frames.append((t, x_h, u))
            next_frame += frame_dt
        seen = [f for f in frames if f[0] + latency <= t]
        if seen:
            stamp, xh_seen, u_seen = seen[-1]
            seg = np.array([[[x_r - LINK_LEN, 0.0, 1.0], [x_r, 0.0, 1.0]]])
            scene = SafetyScene(now_s=t, link_segments=seg, link_radii=np.array([LINK_R]),
                                link_speed_nominal=np.array([v_nominal]),
                                base_world=np.array([-1.0, 0.0, 0.0]),
                                hitboxes=_face(xh_seen, u_seen, stamp, region),
                                perception_stamp_s=stamp)
            allowed = decide(rule, scene, params).time_scale * v_nominal
        else:
            allowed = 0.0
        dt = params.control_period_s / sub
        for _ in range(sub):
            # The arm brakes at the guaranteed deceleration, accelerates at most as fast.
            v_r = max(allowed, v_r - params.stop_decel * dt) if v_r > allowed else \
                min(allowed, v_r + params.stop_decel * dt)
            x_r += v_r * dt
            u = min(cap, u + a_h * dt)
            x_h -= u * dt
            t += dt
            out.append((x_h - x_r - LINK_R - FACE_R, v_r))
            if out[-1][0] <= 0.0:
                return out
    return out


@settings(max_examples=12, deadline=None)
@given(gap0=st.floats(0.3, 1.5), u0=st.floats(-1.0, 1.5), a_h=st.floats(0.0, 5.0),
       latency=st.floats(0.02, 0.15), v_nominal=st.floats(0.2, 1.5))
def test_face_is_never_touched_while_the_link_moves(gap0: float, u0: float, a_h: float,
                                                    latency: float, v_nominal: float) -> None:
    trace = run_loop(gap0, u0, a_h, latency, v_nominal)
    gap, v_r = trace[-1]
    if gap <= 0.0:  # the person reached the arm: it must be at rest by then
        assert v_r == 0.0, (gap, v_r)
    assert all(g > 0.0 for g, _ in trace[:-1])


def test_the_link_works_near_a_person_standing_still() -> None:
    # Not a frozen arm: far from a still person the link runs, and it ends up stopped only
    # where the margin requires.
    trace = run_loop(gap0=1.2, u0=0.0, a_h=0.0, latency=0.05, v_nominal=0.5)
    speeds = np.array([v for _, v in trace])
    gaps = np.array([g for g, _ in trace])
    assert speeds.max() > 0.4
    assert gaps.min() > 0.0
    assert gaps.min() < 0.3  # it got close: the limit is not a fixed keep-out zone


@settings(max_examples=6, deadline=None)
@given(gap0=st.floats(0.3, 1.0), u0=st.floats(0.0, 1.0), latency=st.floats(0.02, 0.1))
def test_hand_is_touched_at_no_more_than_its_contact_speed(gap0: float, u0: float,
                                                           latency: float) -> None:
    trace = run_loop(gap0, u0, 0.0, latency, 1.5, region=BodyRegion.HAND)
    gap, v_r = trace[-1]
    if gap <= 0.0:
        limit = SafetyParams().regions[BodyRegion.HAND].contact_speed
        assert v_r <= limit - u0 + 1e-9  # relative speed: the hand's own approach counts
