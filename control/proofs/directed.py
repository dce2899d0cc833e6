"""Obligations for the directed robot term: a link is charged only its speed towards a hitbox.

ISO/TS 15066 §5.5.4 takes the robot's speed in the direction of the operator. The ``hri`` rule
(`pairs.hitbox_limits`, `pairs.DirectedRates`) uses, per link × hitbox pair, the separating
normal n at the decision (unit, hitbox → link, from the closest points c_L, c_H of the two axes)
and the link's rate towards the hitbox k_d ≥ max over its endpoints e and the stopping stretch
of −n·∂p_e/∂σ. The argument, in machine-checked steps:

1. `directed-projection`: for any two points x, y and a unit n, |x − y| ≥ n·(x − y).
2. `directed-support`: a point of a segment has n·x ≥ min over the endpoints, a point of the
   other segment n·y ≤ max over its endpoints. With 1: for ANY later poses of a rigid link
   (its axis the segment between its moved endpoints e′) and of a hitbox axis (h′), the axis
   distance is ≥ min_e n·e′ − max_h n·h′ with n fixed at the decision. At the decision that
   bound equals the axis distance (closest points of convex sets: the link lies in n·x ≥ n·c_L,
   the hitbox in n·y ≤ n·c_H), and the radii subtract from both alike.
3. `directed-box-support`: every grid value J_g of ∂p_e/∂σ over the stretch lies in the box
   [lo, hi] (`pairs.DirectedRates`), so −n·J_g ≤ K = Σ_a max(−n_a·lo_a, −n_a·hi_a).
   `directed-rate-pad`: between grid points ∂p_e/∂σ = J_g + δ with |δ| ≤ pad, so
   −n·∂p_e/∂σ ≤ K + pad = k_d. Integrating over σ (σ̇ ≥ 0, the path never reverses): each
   endpoint's n·e′ falls by at most k_d·Δσ — argued, not checked (an integral of a pointwise
   bound). That |δ| ≤ pad (the largest change between neighbouring grid values over the
   stretch) is the profile's smoothness premise, as `PROFILE_SLACK` is the full rule's:
   tested on the kinematics (tests/test_directed.py), not proved.
4. `directed-stop-before-contact`, `directed-direction-aware`: in σ terms the link's projected
   approach is at most k_d times σ's travel (σ̇ for T_r, then braking at B down to σ̇_c = v_c/k,
   the speed at which the link's FULL speed k·σ̇ is the allowed contact speed). With the code's
   terms — directed speed k_d·σ̇, deceleration B·k_d, contact speed v_c·k_d/k in `separation`'s
   S_p — the projected gap stays ≥ the margin until the link is down to σ̇_c (at rest for
   v_c = 0), for the constant (ISO) and the accelerating (measured) person alike. So the
   distance does too (steps 1–3), and the link reaches the person, if at all, with full speed
   ≤ v_c, the contact obligations' premise (`ssm-contact-speed`).
The mutation tests: the full contact speed v_c in the directed S_p (not scaled by k_d/k), the
full rate's deceleration B·k, a non-unit normal, a pad that does not cover the deviation, a
box support from one corner only — each gives Z3 a counterexample that the exact replay
confirms.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import z3

from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.safety import separation as sep

_XYZ = ("x", "y", "z")


def _vec(v: Vars, name: str) -> tuple[Any, Any, Any]:
    return (v[f"{name}x"], v[f"{name}y"], v[f"{name}z"])


def _dot(a: tuple[Any, ...], b: tuple[Any, ...]) -> Any:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


# Step 1: projection onto a unit direction never exceeds the distance.
PROJECTION_VARS: tuple[str, ...] = (*(f"n{c}" for c in _XYZ), *(f"w{c}" for c in _XYZ), "d")


def _projection(v: Vars) -> Claim:
    n, w, d = _vec(v, "n"), _vec(v, "w"), v["d"]
    return Claim(
        (("unit-normal", _dot(n, n) == 1),
         ("distance", z3.And(d >= 0, d * d == _dot(w, w)))),
        d >= _dot(n, w),
    )


def _replay_projection(values: Mapping[str, Fraction], _ob: Obligation | None = None
                       ) -> Replay:
    n = [values[f"n{c}"] for c in _XYZ]
    w = [values[f"w{c}"] for c in _XYZ]
    proj = sum(a * b for a, b in zip(n, w, strict=True))
    dist2 = sum(a * a for a in w)
    return Replay(violated=proj > 0 and proj * proj > dist2,
                  detail=f"n·w = {float(proj):.6g}, |w| = {float(dist2) ** 0.5:.6g}")


# Step 2: support of a segment along n is attained at an endpoint.
SUPPORT_VARS: tuple[str, ...] = ("a0", "a1", "b0", "b1", "lam", "mu", "m_L", "m_H")


def _support(v: Vars) -> Claim:
    a0, a1, b0, b1, lam, mu, mL, mH = (v[k] for k in SUPPORT_VARS)
    return Claim(
        (("on-segments", z3.And(lam >= 0, lam <= 1, mu >= 0, mu <= 1)),
         ("link-min", z3.And(mL <= a0, mL <= a1)),
         ("hitbox-max", z3.And(mH >= b0, mH >= b1))),
        # n·x − n·y for x = e0 + λ(e1 − e0), y = h0 + μ(h1 − h0): linear in the endpoints'.
        ((1 - lam) * a0 + lam * a1) - ((1 - mu) * b0 + mu * b1) >= mL - mH,
    )


def _replay_support(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    lam, mu = values["lam"], values["mu"]
    sep_ = ((1 - lam) * values["a0"] + lam * values["a1"]
            - ((1 - mu) * values["b0"] + mu * values["b1"]))
    claimed = values["m_L"] - values["m_H"]
    ends = min(values["a0"], values["a1"]) - max(values["b0"], values["b1"])
    return Replay(violated=sep_ < claimed,
                  detail=f"n·(x − y) = {float(sep_):.6g} vs claimed bound {float(claimed):.6g} "
                         f"(the endpoints' min − max: {float(ends):.6g})")


# Step 3a: the support of a box along −n.
BOX_VARS: tuple[str, ...] = (*(f"n{c}" for c in _XYZ), *(f"J{c}" for c in _XYZ),
                             *(f"lo{c}" for c in _XYZ), *(f"hi{c}" for c in _XYZ))


def box_support(n: tuple[Any, Any, Any], lo: tuple[Any, Any, Any],
                hi: tuple[Any, Any, Any]) -> Any:
    """Σ_a max(−n_a·lo_a, −n_a·hi_a): the kernel's k_d before the pad (Z3 terms)."""
    total: Any = 0 * n[0]
    for a in range(3):
        x, y = -n[a] * lo[a], -n[a] * hi[a]
        total = total + z3.If(x >= y, x, y)
    return total


def _box(v: Vars) -> Claim:
    n, J, lo, hi = _vec(v, "n"), _vec(v, "J"), _vec(v, "lo"), _vec(v, "hi")
    return Claim(
        (("in-box", z3.And(*[z3.And(lo[a] <= J[a], J[a] <= hi[a]) for a in range(3)])),),
        -_dot(n, J) <= box_support(n, lo, hi),
    )


def _replay_box(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    n = [values[f"n{c}"] for c in _XYZ]
    J = [values[f"J{c}"] for c in _XYZ]
    support = sum(max(-a * lo, -a * hi) for a, lo, hi in zip(
        n, [values[f"lo{c}"] for c in _XYZ], [values[f"hi{c}"] for c in _XYZ], strict=True))
    rate = -sum(a * b for a, b in zip(n, J, strict=True))
    return Replay(violated=rate > support,
                  detail=f"−n·J = {float(rate):.6g} vs the box's support {float(support):.6g}")


# Step 3b: a grid value plus a bounded deviation, seen along a unit normal.
PAD_VARS: tuple[str, ...] = (*(f"n{c}" for c in _XYZ), *(f"J{c}" for c in _XYZ),
                             *(f"D{c}" for c in _XYZ), "K", "pad")


def _rate_pad(v: Vars) -> Claim:
    n, J, D, K, pad = _vec(v, "n"), _vec(v, "J"), _vec(v, "D"), v["K"], v["pad"]
    return Claim(
        (("unit-normal", _dot(n, n) == 1),
         ("grid-bound", -_dot(n, J) <= K),
         ("deviation", z3.And(pad >= 0, _dot(D, D) <= pad * pad))),
        -(_dot(n, J) + _dot(n, D)) <= K + pad,
    )


def _replay_rate_pad(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    n = [values[f"n{c}"] for c in _XYZ]
    JD = [values[f"J{c}"] + values[f"D{c}"] for c in _XYZ]
    rate = -sum(a * b for a, b in zip(n, JD, strict=True))
    bound = values["K"] + values["pad"]
    return Replay(violated=rate > bound,
                  detail=f"−n·(J + δ) = {float(rate):.6g} vs k_d = {float(bound):.6g}")


# Step 4: the 1-D closing argument along the fixed normal, in σ terms.
_STOP_BASE = ("g", "sd", "v_c", "k", "kd", "B", "T_r", "M", "t", "h", "X")


def _sigma_travel(t: Any, sd: Any, T_r: Any, B: Any) -> Any:
    """σ's travel by time t: σ̇ for T_r, then braking at B (valid while still moving)."""
    dt = t - T_r
    return z3.If(t <= T_r, sd * t, sd * T_r + sd * dt - B * dt * dt / 2)


def directed_terms(sd: Any, v_c: Any, k: Any, kd: Any, B: Any) -> tuple[Any, Any, Any]:
    """Return the kernel's directed inputs to S_p: (k_d·σ̇, contact v_c·k_d/k, decel B·k_d)."""
    return kd * sd, v_c * (kd / k), B * kd


def _stop_common(v: Vars) -> tuple[tuple[str, Any], ...]:
    sd, vc, k, kd, B, tr, M, t, X = (v[n] for n in ("sd", "v_c", "k", "kd", "B", "T_r", "M",
                                                    "t", "X"))
    sdc = vc / k  # the rate at which the full link speed k·σ̇ is the contact speed
    return (
        ("params", z3.And(tr > 0, B > 0, M >= 0, vc >= 0, k > 0)),
        ("rates", kd > 0),
        ("above-contact", sd * k >= vc),
        ("time", z3.And(t >= 0, t <= tr + (sd - sdc) / B)),
        ("approach", kd * _sigma_travel(t, sd, tr, B) >= X),
    )


def _stop_const(v: Vars) -> Claim:
    g, sd, vc, k, kd, B, tr, M, t, h, X = (v[n] for n in _STOP_BASE)
    vh = v["v_h"]
    vv, vcd, a = directed_terms(sd, vc, k, kd, B)
    return Claim(
        (*_stop_common(v),
         ("human_speed", vh >= 0),
         ("human_travel", h <= sep.human_travel_const(vh, t)),
         ("separation", g >= sep.separation_const_speed(vv, vcd, vh, tr, a, M))),
        g - X - h >= M,
    )


def _stop_accel(v: Vars) -> Claim:
    g, sd, vc, k, kd, B, tr, M, t, h, X = (v[n] for n in _STOP_BASE)
    vn, ah, T = v["v_n"], v["a_h"], v["T"]
    vv, vcd, a = directed_terms(sd, vc, k, kd, B)
    x_T = sep.human_travel_accel(vn, ah, T)
    return Claim(
        (*_stop_common(v),
         ("human_accel", ah >= 0),
         ("horizon", sep.closing_time(vv, vcd, tr, a) == T),
         ("human_travel", h <= sep.human_travel_accel(vn, ah, t)),
         ("separation", g >= z3.If(x_T >= 0, x_T, 0 * T) + sep.robot_travel(vv, vcd, tr, a) + M)),
        g - X - h >= M,
    )


def _replay_stop(values: Mapping[str, Fraction], human: Fraction) -> Replay:
    t, sd, tr, B = values["t"], values["sd"], values["T_r"], values["B"]
    travel = sd * t if t <= tr else sd * tr + sd * (t - tr) - B * (t - tr) ** 2 / 2
    approach = values["kd"] * travel  # the most the hypotheses let the link approach
    left = values["g"] - approach - human
    return Replay(violated=left < values["M"],
                  detail=f"at t={float(t):.6g} s σ travelled {float(travel):.6g}, the link "
                         f"approached {float(approach):.6g} m along n and the person "
                         f"{float(human):.6g} m; projected gap left {float(left):.6g} m "
                         f"(margin {float(values['M']):.6g} m)")


def _replay_const(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    return _replay_stop(values, values["v_h"] * values["t"])


def _replay_accel(values: Mapping[str, Fraction], _ob: Obligation | None = None) -> Replay:
    t = values["t"]
    return _replay_stop(values, values["v_n"] * t + values["a_h"] * t * t / 2)


DIRECTED_PROJECTION = Obligation(
    name="directed-projection",
    statement="|n|² = 1, d ≥ 0, d² = |w|² ⟹ d ≥ n·w   [n, w ∈ ℝ³]",
    variables=PROJECTION_VARS, build=_projection, replay=_replay_projection,
    meaning="the distance between two points is at least their separation along any fixed "
            "unit direction, so a fixed normal keeps bounding the pair's distance as both move",
)
DIRECTED_SUPPORT = Obligation(
    name="directed-support",
    statement="0≤λ,μ≤1, m_L ≤ n·e₀, n·e₁, m_H ≥ n·h₀, n·h₁ ⟹ n·x − n·y ≥ m_L − m_H for "
              "x = e₀+λ(e₁−e₀), y = h₀+μ(h₁−h₀)",
    variables=SUPPORT_VARS, build=_support, replay=_replay_support,
    meaning="a rigid link's (and a hitbox axis') extent along n is set by its two endpoints: "
            "the link's approach along −n is at most its faster endpoint's",
)
DIRECTED_BOX_SUPPORT = Obligation(
    name="directed-box-support",
    statement="lo ≤ J ≤ hi (componentwise) ⟹ −n·J ≤ Σ_a max(−n_a·lo_a, −n_a·hi_a)",
    variables=BOX_VARS, build=_box, replay=_replay_box,
    meaning="the kernel's rate towards the hitbox from the box of an endpoint's derivatives "
            "over the stopping stretch bounds each of them",
)
DIRECTED_RATE_PAD = Obligation(
    name="directed-rate-pad",
    statement="|n|² = 1, −n·J ≤ K, pad ≥ 0, |δ|² ≤ pad² ⟹ −n·(J + δ) ≤ K + pad",
    variables=PAD_VARS, build=_rate_pad, replay=_replay_rate_pad,
    meaning="k_d = max over the stretch's grid values of −n·∂p_e/∂σ plus the profile's cell "
            "change bounds the endpoint's rate towards the hitbox between grid points too",
)
DIRECTED_STOP_CONST = Obligation(
    name="directed-stop-before-contact",
    statement="T_r,B>0, M≥0, k>0, k_d>0, k·σ̇ ≥ v_c ≥ 0, 0≤t≤T_r+(σ̇−v_c/k)/B, "
              "X ≤ k_d·σ(t), h ≤ v_h·t, g ≥ S_p(k_d·σ̇; v_c·k_d/k, a_s = B·k_d, v_h) "
              "⟹ g − X − h ≥ M",
    variables=(*_STOP_BASE, "v_h"), build=_stop_const, replay=_replay_const,
    meaning="charging a link its directed rate k_d (speed k_d·σ̇, deceleration B·k_d, contact "
            "speed scaled by k_d/k) keeps the projected gap above the margin until the link's "
            "full speed is down to v_c, with a constant (ISO 13855) human speed bound",
)
DIRECTED_STOP_ACCEL = Obligation(
    name="directed-direction-aware",
    statement="as directed-stop-before-contact with h ≤ v_n·t + a_h·t²/2 (a_h ≥ 0) and "
              "S_h = max(0, v_n·T + a_h·T²/2) at T = T_r + (k_d·σ̇ − v_c·k_d/k)/(B·k_d)",
    variables=(*_STOP_BASE, "v_n", "a_h", "T"), build=_stop_accel, replay=_replay_accel,
    meaning="the same for the measured, accelerating person (the accel piece of S_h; the cap "
            "piece is directed-stop-before-contact at v_h = v_cap)",
)


def obligations() -> list[Obligation]:
    """Return the directed robot term's obligations, in proof order."""
    return [DIRECTED_PROJECTION, DIRECTED_SUPPORT, DIRECTED_BOX_SUPPORT, DIRECTED_RATE_PAD,
            DIRECTED_STOP_CONST, DIRECTED_STOP_ACCEL]
