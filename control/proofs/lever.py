"""Obligations for parallel control's lever-arm reduction: joint braking bounds Cartesian approach.

`control.motion.multi` guards a non-adjacent link pair (i, j) with `model.relative_guard(g, c,
A_close, B_close, T)`, where the terms are lever-weighted sums over the joints k = i+1..j that move
link j relative to link i (`pair_terms` below, the formulas of `multi.relative_terms`). Its
soundness rests on this lemma (module docstring of `control.motion.multi`):

  Lever-arm lemma. Let every point of link j lie within R_k of joint k's axis (prismatic:
  R_k = 1). Let joint k start the cycle with speed s_k = |ω_k|, get a command whose speeding-up
  part is a_k = max(0, α_k) (α_k signed along its motion; a brake decelerates to rest and holds),
  and brake with at least B_k afterwards. If the guard holds, then for every time t_k ∈ [0, T]
  each joint has run, the Cartesian approach of the pair during the cycle plus during braking
  every joint afterwards is at most the gap g:  Σ_k L_k·(x_k + v_k²/(2B_k)) ≤ g, for true lever
  arms L_k ≤ R_k, travel x_k = position_after(0, s_k, α_k, t_k), speed v_k = speed_after(…).

The proof splits into machine-checked steps:
1. Point speed (`lever-arm-identity`, `lever-arm-point-speed`): a point at w from a unit axis
   z moves at |q̇·(z × w)| ≤ R|q̇| when |w| ≤ R (Lagrange's identity |z×w|² + (z·w)² = |z|²|w|²,
   proved as a polynomial identity, then the inequality over the scalar norms).
2. Sum over joints (`lever-arm-triangle`): |v₁ + v₂| ≤ m₁ + m₂ when |vᵢ| ≤ mᵢ (Cauchy–Schwarz
   from the same identity); by induction a point of link j moves relative to link i at most at
   Σ_k R_k|q̇_k|, so (integrating, each joint monotone in the cycle by the brake semantics) the
   pair's distance changes by at most Σ_k R_k|Δq_k| — 1-Lipschitz distance, the step that is
   argued, not checked.
3. Per joint (`lever-arm-joint-reach`): x_k + v_k²/(2B_k) ≤ s_kT + a_kT²/2 + u_k²/(2B_k),
   u_k = s_k + a_kT, with x_k ≥ 0 (the joint only moves forward: |Δq_k| = x_k).
4. Aggregation (`lever-arm-aggregate`, any number of joints): the R-weighted sum of step 3 is
   cT + A_close·T²/2 + S/2 with S = Σ R_k u_k²/B_k; B_close·S = (c + A_close·T)² (the code's
   B_close), and `relative_guard` says exactly that this is ≤ g.
5. End to end for two joints (`lever-arm-reduction`): steps 3–4 in one formula with the
   per-joint model variables and true lever arms L_k ≤ R_k (the mutation "break the lever-arm
   bound" lets L_k exceed R_k, and Z3 finds a pair that closes through the gap).
Nested-vector claims are stated over scalar norms because nlsat does not decide the
component form in reasonable time; the identities that connect them are proved separately.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any

import z3

from control.motion import model
from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.proofs.simulate import State1D, flow_in_domain, stop_position

N_JOINTS = 2  # joints in the end-to-end obligation (step 5); step 4 covers any number


def speed_up_part(alpha: Any) -> Any:
    """Return a⁺ = max(0, α), the part of a command (along the motion) that speeds a joint up."""
    if isinstance(alpha, z3.ExprRef):
        return z3.If(alpha > 0, alpha, 0 * alpha)
    return alpha if alpha > 0 else alpha - alpha  # a zero of alpha's own type


def pair_terms(levers: Sequence[Any], speeds: Sequence[Any], a_ups: Sequence[Any],
               brakes: Sequence[Any], T: Any) -> tuple[Any, Any, Any, Any]:
    """Lever-weighted closing terms of one link pair: (c, A_close, c_end, stop).

    c = Σ R_k s_k, A_close = Σ R_k a_k, c_end = Σ R_k u_k with u_k = s_k + a_k T, stop = Σ R_k
    u_k²/B_k; `control.motion.multi` uses B_close = c_end²/stop (1 when stop = 0). Plain arithmetic:
    floats or Z3 terms (tested equal to `multi.relative_terms`).
    """
    c: Any = 0 * T
    A_close: Any = 0 * T
    c_end: Any = 0 * T
    stop: Any = 0 * T
    for R, s, a, B in zip(levers, speeds, a_ups, brakes, strict=True):
        u = s + a * T
        c = c + R * s
        A_close = A_close + R * a
        c_end = c_end + R * u
        stop = stop + R * u * u / B
    return c, A_close, c_end, stop


def closing_brake(c_end: float, stop: float) -> float:
    """B_close = c_end²/stop, or 1 when nothing moves (floats; the code's convention)."""
    return c_end * c_end / stop if c_end > 0.0 and stop > 0.0 else 1.0


def _norm2(*xs: Any) -> Any:
    return sum((x * x for x in xs[1:]), xs[0] * xs[0])


# Step 1a: Lagrange's identity, in components.
IDENTITY_VARS: tuple[str, ...] = ("zx", "zy", "zz", "wx", "wy", "wz")


def _cross(z: Sequence[Any], w: Sequence[Any]) -> tuple[Any, Any, Any]:
    return (z[1] * w[2] - z[2] * w[1], z[2] * w[0] - z[0] * w[2], z[0] * w[1] - z[1] * w[0])


def _identity(v: Vars) -> Claim:
    z = (v["zx"], v["zy"], v["zz"])
    w = (v["wx"], v["wy"], v["wz"])
    dot = z[0] * w[0] + z[1] * w[1] + z[2] * w[2]
    return Claim((), _norm2(*_cross(z, w)) + dot * dot == _norm2(*z) * _norm2(*w))


def _replay_identity(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    z = [values[n] for n in ("zx", "zy", "zz")]
    w = [values[n] for n in ("wx", "wy", "wz")]
    cross = _cross(z, w)
    lhs = sum(x * x for x in cross) + sum(a * b for a, b in zip(z, w, strict=True)) ** 2
    rhs = sum(x * x for x in z) * sum(x * x for x in w)
    return Replay(violated=lhs != rhs, detail=f"|z×w|²+(z·w)² = {lhs}, |z|²|w|² = {rhs}")


# Step 1b: speed of a point on a rotating link, over the scalar norms of step 1a.
POINT_VARS: tuple[str, ...] = ("Z2", "W2", "C2", "D2", "R", "qd")


def _point_speed(v: Vars) -> Claim:
    Z2, W2, C2, D2, R, qd = (v[n] for n in POINT_VARS)
    return Claim(
        (
            ("unit-axis", Z2 == 1),
            ("lever", z3.And(W2 >= 0, W2 <= R * R, R >= 0)),
            ("squares", z3.And(C2 >= 0, D2 >= 0)),
            ("lagrange", C2 + D2 == Z2 * W2),
        ),
        qd * qd * C2 <= (R * qd) * (R * qd),
    )


def _replay_point(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    # A witness in components: axis of length √Z2 along x is not rational in general, so
    # take the squared quantities as given and check the speed² against (R·q̇)².
    speed2 = values["qd"] ** 2 * values["C2"]
    bound2 = (values["R"] * values["qd"]) ** 2
    return Replay(violated=speed2 > bound2,
                  detail=f"point speed² {float(speed2):.6g} vs (R·q̇)² {float(bound2):.6g}")


# Step 2: the triangle inequality for two velocity contributions, over scalar norms.
TRIANGLE_VARS: tuple[str, ...] = ("X2", "Y2", "P", "S2", "m1", "m2")


def _triangle(v: Vars) -> Claim:
    X2, Y2, P, S2, m1, m2 = (v[n] for n in TRIANGLE_VARS)
    return Claim(
        (
            ("bounds", z3.And(m1 >= 0, m2 >= 0, X2 >= 0, Y2 >= 0, m1 * m1 >= X2,
                              m2 * m2 >= Y2)),
            ("cauchy-schwarz", P * P <= X2 * Y2),  # |a×b|² ≥ 0 in Lagrange's identity
            ("expansion", S2 == X2 + 2 * P + Y2),  # |a+b|² = |a|² + 2a·b + |b|²
        ),
        (m1 + m2) * (m1 + m2) >= S2,
    )


def _replay_triangle(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    bound = (values["m1"] + values["m2"]) ** 2
    return Replay(violated=values["S2"] > bound,
                  detail=f"|v₁+v₂|² {float(values['S2']):.6g} vs (m₁+m₂)² {float(bound):.6g}")


# Step 3: one joint's reach during the cycle plus braking afterwards.
REACH_VARS: tuple[str, ...] = ("s", "alpha", "B", "T", "t")


def _motion_hypotheses(s: Any, alpha: Any, B: Any, T: Any, t: Any, tag: str
                       ) -> tuple[tuple[str, Any], ...]:
    return (
        (f"brake{tag}", B > 0),
        (f"moving{tag}", s >= 0),
        (f"time{tag}", z3.And(t >= 0, t <= T)),
        (f"domain{tag}", model.speed_after(s, alpha, t) >= 0),
    )


def _reach(v: Vars) -> Claim:
    s, alpha, B, T, t = (v[n] for n in REACH_VARS)
    x = model.position_after(0 * s, s, alpha, t)
    w = model.speed_after(s, alpha, t)
    a = speed_up_part(alpha)
    u = s + a * T
    return Claim(
        (("period", T > 0), *_motion_hypotheses(s, alpha, B, T, t, "")),
        z3.And(x >= 0, 2 * B * x + w * w <= 2 * B * (s * T + a * T * T / 2) + u * u),
    )


def _replay_reach(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    s, alpha, B, T = values["s"], values["alpha"], values["B"], values["T"]
    end, evolved = flow_in_domain(State1D(Fraction(0), s), alpha, values["t"])
    reach = stop_position(end, B)
    a = max(Fraction(0), alpha)
    u = s + a * T
    bound = s * T + a * T * T / 2 + u * u / (2 * B)
    return Replay(violated=reach > bound or end.position < 0,
                  detail=f"{float(evolved):.6g} s of the cycle then braking: reach "
                         f"{float(reach):.9g} vs bound {float(bound):.9g}")


# Step 4: aggregation over any number of joints.
AGGREGATE_VARS: tuple[str, ...] = ("C", "A_close", "S", "B_close", "T", "gap", "X")


def _aggregate(v: Vars) -> Claim:
    C, Ac, S, Bc, T, g, X = (v[n] for n in AGGREGATE_VARS)
    E = C + Ac * T
    return Claim(
        (
            ("params", z3.And(T > 0, C >= 0, Ac >= 0, S >= 0)),
            ("reach", 2 * C * T + Ac * T * T + S >= 2 * X),
            ("effective-brake", z3.And(z3.Implies(E > 0, Bc * S == E * E),
                                       z3.Implies(E == 0, z3.And(Bc == 1, S == 0)))),
            ("guard", model.relative_guard(g, C, Ac, Bc, T)),
        ),
        g >= X,
    )


def _replay_aggregate(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    return Replay(violated=values["X"] > values["gap"],
                  detail=f"approach bound {float(values['X']):.9g} vs gap "
                         f"{float(values['gap']):.9g}")


# Step 5: two joints end to end, with true lever arms.
def reduction_vars(n: int = N_JOINTS) -> tuple[str, ...]:
    """Variables of the end-to-end obligation for n joints."""
    per = ("s", "alpha", "B", "t", "R", "L")
    return (*(f"{p}{k}" for k in range(1, n + 1) for p in per), "T", "gap", "B_close")


def _reduction(v: Vars, n: int = N_JOINTS) -> Claim:
    T, g, Bc = v["T"], v["gap"], v["B_close"]
    joints = [tuple(v[f"{p}{k}"] for p in ("s", "alpha", "B", "t", "R", "L"))
              for k in range(1, n + 1)]
    # gap ≥ 0 follows from the guard (B_close > 0); stating it steers nlsat (60 s → ~2 s).
    hyps: list[tuple[str, Any]] = [("period", T > 0), ("gap", g >= 0)]
    approach: Any = 0 * T
    for k, (s, alpha, B, t, _R, L) in enumerate(joints, start=1):
        hyps.extend(_motion_hypotheses(s, alpha, B, T, t, str(k)))
        w = model.speed_after(s, alpha, t)
        approach = approach + L * (model.position_after(0 * s, s, alpha, t) + w * w / (2 * B))
    hyps.append(("lever", z3.And(*[z3.And(j[5] >= 0, j[5] <= j[4]) for j in joints])))
    c, A_close, c_end, stop = pair_terms([j[4] for j in joints], [j[0] for j in joints],
                                         [speed_up_part(j[1]) for j in joints],
                                         [j[2] for j in joints], T)
    hyps.append(("effective-brake", z3.And(z3.Implies(c_end > 0, Bc * stop == c_end * c_end),
                                           z3.Implies(c_end == 0, Bc == 1))))
    hyps.append(("guard", model.relative_guard(g, c, A_close, Bc, T)))
    return Claim(tuple(hyps), approach <= g)


def replay_reduction(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
    """Run each joint exactly for its time, then brake it; violated if the pair closes the gap."""
    approach = Fraction(0)
    parts = []
    k = 1
    while f"s{k}" in values:
        end, evolved = flow_in_domain(State1D(Fraction(0), values[f"s{k}"]),
                                      values[f"alpha{k}"], values[f"t{k}"])
        reach = stop_position(end, values[f"B{k}"])
        approach += values[f"L{k}"] * reach
        parts.append(f"joint {k}: {float(evolved):.4g} s, reach {float(reach):.6g} × lever "
                     f"{float(values[f'L{k}']):.6g}")
        k += 1
    return Replay(violated=approach > values["gap"],
                  detail="; ".join(parts) + f"; approach {float(approach):.9g} vs gap "
                                            f"{float(values['gap']):.9g}")


LEVER_IDENTITY = Obligation(
    name="lever-arm-identity",
    statement="|z×w|² + (z·w)² = |z|²|w|²   [Lagrange, z, w ∈ ℝ³]",
    variables=IDENTITY_VARS, build=_identity, replay=_replay_identity,
    meaning="connects the component form of a point's rotational velocity (and of "
            "Cauchy–Schwarz) to the scalar norms the next two obligations use",
)
LEVER_POINT_SPEED = Obligation(
    name="lever-arm-point-speed",
    statement="|z|²=1, 0≤|w|²≤R², R≥0, |z×w|²+(z·w)²=|z|²|w|² ⟹ |q̇·(z×w)|² ≤ (R·q̇)²",
    variables=POINT_VARS, build=_point_speed, replay=_replay_point,
    meaning="a point within R of a revolute joint's axis moves at most at R·|q̇| (prismatic: "
            "|q̇|, R = 1)",
)
LEVER_TRIANGLE = Obligation(
    name="lever-arm-triangle",
    statement="|a|²≤m₁², |b|²≤m₂², m≥0, (a·b)²≤|a|²|b|², |a+b|²=|a|²+2a·b+|b|² "
              "⟹ |a+b|² ≤ (m₁+m₂)²",
    variables=TRIANGLE_VARS, build=_triangle, replay=_replay_triangle,
    meaning="by induction over the joints k = i+1..j: a point of link j moves relative to "
            "link i at most at Σ_k R_k|q̇_k|",
)
LEVER_JOINT_REACH = Obligation(
    name="lever-arm-joint-reach",
    statement="B,T>0, s≥0, 0≤t≤T, s+αt≥0, a=max(0,α) ⟹ x(t) ≥ 0 ∧ "
              "x(t) + v(t)²/(2B) ≤ sT + aT²/2 + (s+aT)²/(2B)",
    variables=REACH_VARS, build=_reach, replay=_replay_reach,
    meaning="whatever a joint is commanded, its travel in the cycle plus braking afterwards "
            "is bounded by the terms the relative guard sums",
)
LEVER_AGGREGATE = Obligation(
    name="lever-arm-aggregate",
    statement="X ≤ cT + A_cT²/2 + S/2 [Σ_k R_k·reach_k], B_c·S = (c + A_cT)², "
              "relative_guard(g, c, A_c, B_c, T) ⟹ X ≤ g   [any number of joints]",
    variables=AGGREGATE_VARS, build=_aggregate, replay=_replay_aggregate,
    meaning="the code's effective brake B_close = c_end²/Σ R_k u_k²/B_k makes the relative "
            "guard exactly the lever-weighted reach bound",
)
LEVER_REDUCTION = Obligation(
    name="lever-arm-reduction",
    statement="two joints: B_k,T>0, s_k≥0, 0≤t_k≤T, s_k+α_kt_k≥0, 0≤L_k≤R_k, "
              "B_c = (Σ R_k u_k)²/Σ R_k u_k²/B_k, relative_guard(g, ΣR_ks_k, ΣR_ka_k⁺, B_c, T) "
              "⟹ Σ L_k(x_k(t_k) + v_k(t_k)²/(2B_k)) ≤ g",
    variables=reduction_vars(), build=_reduction, replay=replay_reduction,
    meaning="the relative guard of `control.motion.multi` keeps a link pair apart through the "
            "cycle and the brake after it, from the joints' own motions and their lever arms",
)


def obligations() -> list[Obligation]:
    """Lever-arm obligations, in proof order."""
    return [LEVER_IDENTITY, LEVER_POINT_SPEED, LEVER_TRIANGLE, LEVER_JOINT_REACH,
            LEVER_AGGREGATE, LEVER_REDUCTION]
