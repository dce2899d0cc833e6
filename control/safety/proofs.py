"""Speed-and-separation obligations for ``hri prove``, in a 1-D closing-distance abstraction.

One link and one body part on the line through their closest points: gap g [m], link speed v
towards the person, the link keeps v for the reaction time T_r and then brakes at a_s until
its speed is v_c (0 where contact is not allowed); the person's closing travel h(t) is bounded
as in `separation` (those bounds are the hypotheses: a closing speed that starts ≤ v_n, grows
by ≤ a_h per second and never exceeds v_cap integrates to exactly them). The claims: if
g ≥ S_p(v), the gap stays ≥ the margin until the link is down to v_c — so the arm has stopped
before contact, or touches at no more than the region's allowed speed. Plus the closed-form
inverse: the root `max_link_speed` takes really satisfies g ≥ S_p(v), and nothing above it does.
And the contact speed: a link allowed v_c = max(0, V − v_cap, (V − v_n⁺ − a_h·T_r)/(1 + a_h/a_s))
(`separation.contact_link_speed`) touches a person who accelerated since the stamp — over the
reaction time and the braking stretch v_c/a_s until the link can be at rest — at no more than
the region's V (the closing speed at the stamp alone, or a_h·T_r without the braking stretch,
would not do: the mutation tests).
The formulas come from the operator-only functions of `separation`, shared with the numerics.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import z3

from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.safety import separation as sep

_BASE = ("g", "v", "v_c", "T_r", "a_s", "M", "t", "h")


def _robot_travel_at(t: Any, v: Any, T_r: Any, a_s: Any) -> Any:
    """Link travel [m] by time t: cruise for T_r, then brake (valid while still moving)."""
    cruise = v * t
    dt = t - T_r
    return z3.If(t <= T_r, cruise, v * T_r + v * dt - a_s * dt * dt / 2)


def _common(v: Vars) -> tuple[tuple[str, Any], ...]:
    vv, vc, tr, a, m, t = (v[k] for k in ("v", "v_c", "T_r", "a_s", "M", "t"))
    return (
        ("params", z3.And(tr > 0, a > 0, m >= 0, vc >= 0, vv >= vc)),
        ("time", z3.And(t >= 0, t <= sep.closing_time(vv, vc, tr, a))),
    )


def _const_claim(v: Vars) -> Claim:
    g, vv, vc, tr, a, m, t, h, vh = (v[k] for k in (*_BASE, "v_h"))
    return Claim(
        (*_common(v),
         ("human_speed", vh >= 0),
         ("human_travel", h <= sep.human_travel_const(vh, t)),
         ("separation", g >= sep.separation_const_speed(vv, vc, vh, tr, a, m))),
        g - _robot_travel_at(t, vv, tr, a) - h >= m,
    )


def _accel_claim(v: Vars) -> Claim:
    # S_h = min(cap piece, accel piece), so g ≥ R + S_h + M means one of the two pieces fits;
    # this claim is the accel piece (the cap piece is `ssm-stop-before-contact` with v_h = cap).
    g, vv, vc, tr, a, m, t, h = (v[k] for k in _BASE)
    vn, ah, T = v["v_n"], v["a_h"], v["T"]
    x_T = sep.human_travel_accel(vn, ah, T)
    return Claim(
        (*_common(v),
         ("human_accel", ah >= 0),
         ("horizon", sep.closing_time(vv, vc, tr, a) == T),
         ("human_travel", h <= sep.human_travel_accel(vn, ah, t)),
         ("separation", g >= z3.If(x_T >= 0, x_T, 0 * T) + sep.robot_travel(vv, vc, tr, a) + m)),
        g - _robot_travel_at(t, vv, tr, a) - h >= m,
    )


def _root_claim(v: Vars) -> Claim:
    c2, c1, c0, r, w = v["c2"], v["c1"], v["c0"], v["r"], v["w"]
    x = (-c1 + r) / (2 * c2)
    return Claim(
        (("convex", c2 > 0),
         ("real_roots", c1 * c1 - 4 * c2 * c0 >= 0),
         ("sqrt", z3.And(r >= 0, r * r == c1 * c1 - 4 * c2 * c0)),
         ("above", w > x)),
        z3.And(c2 * x * x + c1 * x + c0 <= 0, c2 * w * w + c1 * w + c0 > 0),
    )


def contact_speed_bound(V: Any, v_n: Any, v_cap: Any, a_h: Any, T_r: Any, a_s: Any) -> Any:
    """`separation.contact_link_speed` on Z3 terms (see there for the formula)."""
    rising = (V - z3.If(v_n >= 0, v_n, 0 * v_n) - a_h * T_r) / (1 + a_h / a_s)
    capped = V - v_cap
    best = z3.If(capped >= rising, capped, rising)
    return z3.If(best >= 0, best, 0 * V)


def _contact_claim(v: Vars) -> Claim:
    # The decided v_c holds for the reaction time; then the link may have to brake to rest (a
    # later, stricter decision) at ≥ a_s, which ends by T_r + v_c/a_s: until then only this
    # decision's bound on the person holds. The person's closing speed u at a time t in that
    # window started ≤ v_n, grew ≤ a_h per second and never exceeds v_cap; the link's speed w
    # never rises above its speed v ≤ v_c at the decision.
    vv, vc, tr, a, vn, cap, ah, t, u, w, V = (
        v[k] for k in ("v", "v_c", "T_r", "a_s", "v_n", "v_cap", "a_h", "t", "u", "w", "V"))
    return Claim(
        (("params", z3.And(tr > 0, a > 0, ah >= 0, V >= 0, cap >= 0)),
         ("time", z3.And(t >= 0, t <= tr + vc / a)),
         ("human_speed", z3.And(u <= vn + ah * t, u <= cap)),
         ("contact_speed", vc == contact_speed_bound(V, vn, cap, ah, tr, a)),
         ("link_speed", z3.And(vv >= 0, vv <= vc, w >= 0, w <= vv))),
        z3.Or(w + u <= V, w == 0),
    )


def _replay_contact(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    # The fastest person the hypotheses allow: from v_n at a_h, capped at v_cap, at time t.
    t, w, V = values["t"], values["w"], values["V"]
    human = min(values["v_cap"], values["v_n"] + values["a_h"] * t)
    rel = w + human
    return Replay(violated=w > 0 and rel > V,
                  detail=f"at t={float(t):.6g} s the person closes at {float(human):.6g} m/s, "
                         f"the link at {float(w):.6g} m/s: contact at {float(rel):.6g} m/s "
                         f"against the region's {float(V):.6g} m/s")


def _replay_travel(values: Mapping[str, Fraction], human: Fraction) -> Replay:
    t, vv, tr, a = values["t"], values["v"], values["T_r"], values["a_s"]
    robot = vv * t if t <= tr else vv * tr + vv * (t - tr) - a * (t - tr) ** 2 / 2
    left = values["g"] - robot - human
    return Replay(violated=left < values["M"],
                  detail=f"at t={float(t):.6g} s the link travelled {float(robot):.6g} m and "
                         f"the person {float(human):.6g} m; gap left {float(left):.6g} m "
                         f"(margin {float(values['M']):.6g} m)")


# Replays take the (possibly mutated) obligation as an optional second argument, so they fit
# both the one- and the two-argument `Replayer` of control.proofs.obligation.
def _replay_const(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    return _replay_travel(values, values["v_h"] * values["t"])


def _replay_accel(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    t = values["t"]
    return _replay_travel(values, values["v_n"] * t + values["a_h"] * t * t / 2)


SP_CONST = Obligation(
    name="ssm-stop-before-contact",
    statement="T_r,a_s>0, M≥0, v≥v_c≥0, v_h≥0, h(t)≤v_h·t, g ≥ S_p(v) = v_h(T_r+(v−v_c)/a_s) "
              "+ v·T_r + (v²−v_c²)/(2a_s) + M, 0≤t≤T_r+(v−v_c)/a_s ⟹ g − x_robot(t) − h(t) ≥ M",
    variables=(*_BASE, "v_h"), build=_const_claim, replay=_replay_const,
    meaning="with the ISO 13855 (or any constant) human speed bound, the link is down to its "
            "contact speed v_c (at rest when v_c = 0) before the gap closes to the margin",
)

SP_ACCEL = Obligation(
    name="ssm-direction-aware",
    statement="as ssm-stop-before-contact, but the person's closing travel is bounded by "
              "h(t) ≤ v_n·t + a_h·t²/2 (a_h≥0; v_n may be negative: moving away, then turning) "
              "and S_h = max(0, v_n·T + a_h·T²/2) at T = T_r + (v−v_c)/a_s",
    variables=(*_BASE, "v_n", "a_h", "T"), build=_accel_claim, replay=_replay_accel,
    meaning="the direction-aware margin (less for a person moving away) still covers turning "
            "and accelerating within the reaction and stopping time; with the cap piece "
            "(ssm-stop-before-contact at v_h = v_cap) it covers S_h = min(v_cap·T, that)",
)

SP_ROOT = Obligation(
    name="ssm-inverse-root",
    statement="c2>0, D=c1²−4c2c0≥0, r≥0, r²=D, x=(−c1+r)/(2c2), w>x ⟹ "
              "c2x²+c1x+c0 ≤ 0 ∧ c2w²+c1w+c0 > 0",
    variables=("c2", "c1", "c0", "r", "w"), build=_root_claim,
    meaning="the closed-form speed limit satisfies gap ≥ S_p(v) and is the largest such speed "
            "(S_p(v) − gap is the convex quadratic c2v²+c1v+c0 in each piece)",
)


SP_CONTACT = Obligation(
    name="ssm-contact-speed",
    statement="T_r,a_s>0, a_h≥0, V≥0, 0≤t≤T_r+v_c/a_s, u(t)≤v_n+a_h·t, u(t)≤v_cap, "
              "v_c = max(0, V − v_cap, (V − max(v_n,0) − a_h·T_r)/(1 + a_h/a_s)), "
              "0≤w(t)≤v≤v_c ⟹ w(t) + u(t) ≤ V ∨ w(t) = 0",
    variables=("v", "v_c", "T_r", "a_s", "v_n", "v_cap", "a_h", "t", "u", "w", "V"),
    build=_contact_claim, replay=_replay_contact,
    meaning="a link at its allowed contact speed touches the body part at no more than the "
            "region's limit, although the person accelerated after the perception stamp, over "
            "the reaction time and the braking stretch until the link can be at rest",
)


def obligations() -> list[Obligation]:
    """Speed-and-separation obligations (registered through control.proofs.registry)."""
    return [SP_CONST, SP_ACCEL, SP_ROOT, SP_CONTACT]
