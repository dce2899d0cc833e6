"""Obligation for liveness: the maximal-admissible joint reaches its target in finitely many cycles.

Ranking argument, in the target-facing frame of `control.motion.model` (d = θf − θ ≥ 0, speed ω ≥
0), for the maximal-admissible controller of `control.motion.joint` with fixed limits A, B (planned
brake), b ≥ B (commanded brake), v_max, period T and arrival tolerance tol, and no people (or
any fixed admissible bound A' ≤ A in place of A):

  Rank d − tol. Every cycle from a state with 0 ≤ ω ≤ v_max, ω² ≤ 2Bd and d > tol either ends
  within tol of the target (d' ≤ tol) or advances by at least ε = `ranking_epsilon(...)` > 0,
  and ends in a state of the same kind (0 ≤ ω' ≤ v_max, invariant). Hence the joint is within
  tol of θf after at most N = ⌈(d₀ − tol)/ε⌉ cycles (`cycles_bound_single`). The claims hold
  for any threshold in place of tol, which gives the much tighter phased bound `cycles_bound`
  (halve the threshold from d₀ down to tol; sum each phase's ⌈length/ε(threshold)⌉).

ε = min(ε₁, w·T²/4, b·T²/2, v₀²/(2b)) with w = min(A, B, v_max/(2T), tol/(4T²)),
ε₁ = min(tol/8, 8BT², v_max·T/2), v₀ = min(tol/(4T), B·T). Why each term (cases of the proof):
accelerating (a ≥ 0): either ωT ≥ ε₁, or ω is so small that w is admissible and the
controller's choice is at least w/2; braking from ω ≥ bT advances ≥ bT²/2; braking to rest
from ω ≥ v₀ advances ≥ v₀²/(2b); braking to rest from ω < v₀ happens only when the guard for
a = 0 fails, which puts the joint within tol of the target.

The choice is modelled as the float controller makes it: brake (−b) only when
`model.guard_holds_robustly` fails for a = 0 (its rounding margins are in the hypothesis),
otherwise some a ∈ [0, min(A, (v_max − ω)/T)] satisfying the exact guard that is at least half
of any admissible witness (the exact maximum is the larger root; `max_admissible_accel` lands
within ~1e-12 of it; tested). A joint within tol and at rest holds (`joint_accel`); that the
joint also comes to rest in the band is not part of this bound (see the README).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from fractions import Fraction
from typing import Any, Literal

import z3

from control.motion import model
from control.proofs.obligation import Claim, Obligation, Replay, Replayer, Vars
from control.proofs.simulate import State1D, flow_in_domain

LIVENESS_VARS: tuple[str, ...] = ("theta", "omega", "theta_f", "A", "B", "b", "T", "v_max",
                                  "tol", "a", "te")
# The float guard's margins as exact rationals (the decimal the constants are written in).
ROUNDING_MARGIN = Fraction(str(model.GUARD_ROUNDING_MARGIN))
ABSOLUTE_MARGIN = Fraction(str(model.GUARD_ABSOLUTE_MARGIN))


def _min(*xs: Any) -> Any:
    """Minimum of floats, Fractions or Z3 terms (If-chain for Z3)."""
    out = xs[0]
    for x in xs[1:]:
        out = z3.If(x < out, x, out) if isinstance(out, z3.ExprRef) or isinstance(
            x, z3.ExprRef) else min(out, x)
    return out


def ranking_witness(A: Any, B: Any, T: Any, v_max: Any, tol: Any) -> Any:
    """Return w = min(A, B, v_max/(2T), tol/(4T²)), admissible at low speed when d > tol."""
    return _min(A, B, v_max / (2 * T), tol / (4 * T * T))


def ranking_epsilon(A: Any, B: Any, b: Any, T: Any, v_max: Any, tol: Any) -> Any:
    """ε > 0: the least advance of a cycle that does not end within tol (module docstring)."""
    w = ranking_witness(A, B, T, v_max, tol)
    eps1 = _min(tol / 8, 8 * B * T * T, v_max * T / 2)
    v0 = _min(tol / (4 * T), B * T)
    return _min(eps1, w * T * T / 4, b * T * T / 2, v0 * v0 / (2 * b))


def cycles_bound_single(distance: float, A: float, B: float, b: float, T: float,
                        v_max: float, tol: float) -> int:
    """Return N = ⌈(d₀ − tol)/ε(tol)⌉: cycles until a joint d₀ from its target is within tol."""
    if distance <= tol:
        return 0
    eps = Fraction(ranking_epsilon(*(Fraction(x) for x in (A, B, b, T, v_max, tol))))
    return math.ceil((Fraction(distance) - Fraction(tol)) / eps)


def cycles_bound(distance: float, A: float, B: float, b: float, T: float, v_max: float,
                 tol: float) -> int:
    """Return the phased bound Σ_j ⌈(δ_j − δ_{j+1})/ε(δ_{j+1})⌉, δ₀ = d₀, δ_{j+1} = max(tol, δ_j/2).

    The ranking obligations hold for every threshold in place of tol (the controller's own tol
    only enters its hold rule, inside the band), so while δ_{j+1} < d ≤ δ_j each cycle ends
    at or below δ_{j+1} or advances by ε(δ_{j+1}); d never increases. ε is non-decreasing
    in the threshold, so this is at most `cycles_bound_single` plus the number of phases,
    and in practice ~10³ times smaller.
    """
    if distance <= tol:
        return 0
    fA, fB, fb, fT, fv = (Fraction(x) for x in (A, B, b, T, v_max))
    hi, low, total = Fraction(distance), Fraction(tol), 0
    while hi > low:
        nxt = max(low, hi / 2)
        total += math.ceil((hi - nxt) / Fraction(ranking_epsilon(fA, fB, fb, fT, fv, nxt)))
        hi = nxt
    return total


def robust_zero_guard(d: Any, omega: Any, B: Any, T: Any) -> Any:
    """`model.guard_holds_robustly` at a = 0 with d ≥ 0, exactly (its margins as rationals)."""
    lhs = 2 * B * d
    v2 = omega * omega
    grow = B * (2 * T * omega)
    return lhs - v2 - grow >= ROUNDING_MARGIN * (lhs + v2 + grow) + ABSOLUTE_MARGIN


RANK_VARS: tuple[str, ...] = (*LIVENESS_VARS, "w", "e1", "v0", "eps")
Branch = Literal["accelerate", "brake", "either"]
Part = Literal["rank", "state"]


def _ranking(v: Vars, branch: Branch, part: Part = "rank") -> Claim:
    """One branch of the controller's choice; ε, w, ε₁, v₀ as variables below their bounds.

    Proving the claim for every w, ε₁, v₀, ε under their bounds proves it for the minima that
    `ranking_epsilon` takes (instantiate); the controller's "at least half of any admissible
    witness" implies the hypothesis for the particular w. Lower bounds instead of If-chains
    keep nlsat fast.
    """
    th, om, thf, A, B, b, T, vm, tol, a, te = (v[n] for n in LIVENESS_VARS)
    w, e1, v0, eps = v["w"], v["e1"], v["v0"], v["eps"]
    d = thf - th
    accelerate = z3.And(
        a >= 0, a <= A, a * T <= vm - om, model.accel_guard(th, om, thf, a, B, T),
        z3.Implies(z3.And(w * T <= vm - om, model.accel_guard(th, om, thf, w, B, T)),
                   2 * a >= w))
    brake = z3.And(a == -b, z3.Not(robust_zero_guard(d, om, B, T)))
    choice = (accelerate if branch == "accelerate" else brake if branch == "brake"
              else z3.Or(accelerate, brake))
    end_speed = model.speed_after(om, a, T)
    th2 = model.position_after(th, om, a, te)
    om2 = model.speed_after(om, a, te)
    return Claim(
        (
            ("params", z3.And(A > 0, B > 0, T > 0, vm > 0, tol > 0, b >= B,
                              B * tol >= ABSOLUTE_MARGIN)),
            ("witness", z3.And(w > 0, w <= A, w <= B, 2 * T * w <= vm, 4 * T * T * w <= tol)),
            ("eps1", z3.And(e1 > 0, 8 * e1 <= tol, e1 <= 8 * B * T * T, 2 * e1 <= vm * T)),
            ("v0", z3.And(v0 > 0, 4 * T * v0 <= tol, v0 <= B * T)),
            ("eps", z3.And(eps > 0, eps <= e1, 4 * eps <= w * T * T, 2 * eps <= b * T * T,
                           2 * b * eps <= v0 * v0)),
            ("speed", z3.And(om >= 0, om <= vm)),
            ("invariant", model.invariant(th, om, thf, B)),
            ("not-arrived", d > tol),
            ("choice", choice),
            # A brake decelerates to rest and holds (`joint.integrate`): te is when motion ends.
            ("cycle", z3.Or(z3.And(end_speed >= 0, te == T),
                            z3.And(end_speed < 0, om2 == 0))),
        ),
        # Split in two claims: nlsat takes ~10x longer on the conjunction than on its parts.
        z3.Or(thf - th2 <= tol, th2 - th >= eps) if part == "rank"
        else z3.And(om2 >= 0, om2 <= vm, model.invariant(th2, om2, thf, B)),
    )


def _replay(part: Part) -> Replayer:
    def replay(values: Mapping[str, Fraction], _ob: Obligation) -> Replay:
        """Run the cycle exactly (brake to rest and hold); check the ranking or the state."""
        th, om, thf = values["theta"], values["omega"], values["theta_f"]
        end, evolved = flow_in_domain(State1D(th, om), values["a"], values["T"])
        eps = values["eps"]  # the claim's ε (any value below the bounds; the minimum is one)
        arrived = thf - end.position <= values["tol"]
        advanced = end.position - th
        state_ok = (0 <= end.speed <= values["v_max"]
                    and bool(model.invariant(end.position, end.speed, thf, values["B"])))
        ok = (arrived or advanced >= eps) if part == "rank" else state_ok
        return Replay(
            violated=not ok,
            detail=f"a={float(values['a']):.6g} for {float(evolved):.6g} s: advance "
                   f"{float(advanced):.6g} vs ε={float(eps):.6g}, left "
                   f"{float(thf - end.position):.6g} vs tol {float(values['tol']):.6g}, speed "
                   f"{float(end.speed):.6g}, state {'kept' if state_ok else 'lost'}",
        )
    return replay


def _build_accelerate(v: Vars) -> Claim:
    return _ranking(v, "accelerate")


def _build_brake(v: Vars) -> Claim:
    return _ranking(v, "brake")


def _build_state(v: Vars) -> Claim:
    return _ranking(v, "either", "state")


_RANK_STATE = ("0≤ω≤v_max, ω²≤2B(θf−θ), θf−θ>tol, ε≤min(ε₁, wT²/4, bT²/2, v₀²/(2b)) "
               "[w, ε₁, v₀ below their bounds]")
_RANK_END = "⟹ θf−θ' ≤ tol ∨ θ'−θ ≥ ε"
_ACCEL = "a∈[0, min(A,(v_max−ω)/T)], guard(a), (wT≤v_max−ω ∧ guard(w) → a ≥ w/2)"
_BRAKE = "a=−b, ¬guard₀ (with the float margins)"
RANKING_ACCELERATE = Obligation(
    name="max-admissible-ranking-accelerate",
    statement=f"A,B,T,v_max,tol>0, {_RANK_STATE}, {_ACCEL}, θ'=θ(T) {_RANK_END}",
    variables=RANK_VARS, build=_build_accelerate, replay=_replay("rank"),
    meaning="a cycle that accelerates (or cruises) either ends within tol of θf or advances "
            "by ε",
)
RANKING_BRAKE = Obligation(
    name="max-admissible-ranking-brake",
    statement=f"A,B,T,v_max,tol>0, b≥B, {_RANK_STATE}, {_BRAKE}, θ' at T or at rest "
              f"{_RANK_END}",
    variables=RANK_VARS, build=_build_brake, replay=_replay("rank"),
    meaning="a braking cycle either ends within tol of θf or advances by ε; with the "
            "accelerate case: within tol after at most ⌈(d₀−tol)/ε⌉ cycles",
)
RANKING_STATE = Obligation(
    name="max-admissible-ranking-state",
    statement=f"same hypotheses, a ∈ {{{_ACCEL}}} ∪ {{{_BRAKE}}} "
              "⟹ 0≤ω'≤v_max ∧ ω'²≤2B(θf−θ')",
    variables=RANK_VARS, build=_build_state, replay=_replay("state"),
    meaning="the ranking's hypotheses on the state hold again after the cycle (induction)",
)


def obligations() -> list[Obligation]:
    """Liveness obligations."""
    return [RANKING_ACCELERATE, RANKING_BRAKE, RANKING_STATE]
