"""Obligations for one joint in its target-facing frame: the seed controller and the better one.

All formulas come from `control.motion.model`; this module only says which hypotheses go with which
conclusion. The ODE θ' = ω, ω' = a on [0, T] with domain ω ≥ 0 is represented by its solution
(`position_after`, `speed_after`) at every t in [0, T] that stays in the domain — the
arithmetic KeYmaera X is left with after its ODE solve step.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import z3

from control.motion import model
from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.proofs.simulate import State1D, flow_in_domain, stop_position

JOINT_VARS: tuple[str, ...] = ("theta", "omega", "theta_f", "A", "B", "T", "a", "t")


def _params(v: Vars) -> Any:
    return z3.And(v["A"] > 0, v["B"] > 0, v["T"] > 0)


def _cycle_hypotheses(v: Vars, choice: Any) -> tuple[tuple[str, Any], ...]:
    """Hypotheses shared by every 'one cycle keeps the invariant' claim."""
    th, om, thf, B, a, t = v["theta"], v["omega"], v["theta_f"], v["B"], v["a"], v["t"]
    return (
        ("params", _params(v)),
        ("moving", om >= 0),
        ("invariant", model.invariant(th, om, thf, B)),
        ("choice", choice),
        ("time", z3.And(t >= 0, t <= v["T"])),
        ("domain", model.speed_after(om, a, t) >= 0),
    )


def _invariant_after(v: Vars) -> Any:
    th, om, a, t = v["theta"], v["omega"], v["a"], v["t"]
    return model.invariant(model.position_after(th, om, a, t), model.speed_after(om, a, t),
                           v["theta_f"], v["B"])


def seed_accelerate_choice(v: Vars) -> Any:
    """Build the seed's accelerate branch: guard Q_A holds and a = A."""
    return z3.And(model.seed_guard(v["theta"], v["omega"], v["theta_f"], v["A"], v["B"], v["T"]),
                  v["a"] == v["A"])


def max_admissible_choice(v: Vars) -> Any:
    """Build the set the maximal-admissible controller picks from: −B, or a ∈ [0, A] under guard.

    `model.max_admissible_accel` picks the largest such a.
    """
    th, om, thf, a, B, T = v["theta"], v["omega"], v["theta_f"], v["a"], v["B"], v["T"]
    return z3.Or(a == -B, z3.And(a >= 0, a <= v["A"], model.accel_guard(th, om, thf, a, B, T)))


def replay_cycle(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Simulate one cycle exactly, then brake with B; violated if the joint stops beyond θf."""
    start = State1D(values["theta"], values["omega"])
    end, evolved = flow_in_domain(start, values["a"], values["t"])
    stop = stop_position(end, values["B"])
    inv = bool(model.invariant(end.position, end.speed, values["theta_f"], values["B"]))
    violated = stop > values["theta_f"]
    return Replay(
        violated=violated,
        detail=(f"θ={float(start.position):.6g}, ω={float(start.speed):.6g}, "
                f"a={float(values['a']):.6g} for {float(evolved):.6g} s -> "
                f"θ={float(end.position):.6g}, ω={float(end.speed):.6g}; invariant "
                f"{'holds' if inv else 'violated'}; braking with B stops at "
                f"{float(stop):.9g} vs θf={float(values['theta_f']):.9g}"),
    )


def replay_moving_progress(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Simulate one cycle exactly; violated if a moving joint does not advance."""
    start = State1D(values["theta"], values["omega"])
    end, evolved = flow_in_domain(start, values["a"], values["t"])
    return Replay(
        violated=end.position <= start.position,
        detail=(f"ω={float(start.speed):.6g}, a={float(values['a']):.6g} for "
                f"{float(evolved):.6g} s moves {float(end.position - start.position):.6g}"),
    )


def replay_rest_progress(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Run the float controller at rest; violated if it chooses less than the bound w."""
    chosen = model.max_admissible_accel(float(values["theta"]), 0.0, float(values["theta_f"]),
                                        float(values["A"]), float(values["B"]),
                                        float(values["T"]))
    return Replay(
        violated=chosen < float(values["w"]),
        detail=f"at rest, distance {float(values['theta_f'] - values['theta']):.6g}: controller "
               f"chooses a={chosen:.9g}, claimed lower bound w={float(values['w']):.9g}",
    )


def replay_seed_rest(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Run the seed controller at rest; violated if it never moves although short of target."""
    th, thf = values["theta"], values["theta_f"]
    A, B, T = values["A"], values["B"], values["T"]
    accelerates = bool(model.seed_guard(th, Fraction(0), thf, A, B, T))
    a = A if accelerates else -B
    end, _ = flow_in_domain(State1D(th, Fraction(0)), a, T)
    return Replay(
        violated=th < thf and end.position <= th,
        detail=f"at rest {float(thf - th):.6g} short of the target the seed picks "
               f"a={float(a):.6g} and moves {float(end.position - th):.6g}",
    )


def replay_safe_position(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Brake with B from the state; violated if the joint stops beyond θf."""
    stop = stop_position(State1D(values["theta"], values["omega"]), values["B"])
    return Replay(violated=stop > values["theta_f"],
                  detail=f"braking stops at {float(stop):.9g} vs θf={float(values['theta_f'])}")


def _seed_accelerate(v: Vars) -> Claim:
    return Claim(_cycle_hypotheses(v, seed_accelerate_choice(v)), _invariant_after(v))


def _seed_brake(v: Vars) -> Claim:
    return Claim(_cycle_hypotheses(v, v["a"] == -v["B"]), _invariant_after(v))


def _brake_harder(v: Vars) -> Claim:
    # The controller plans with B but commands its full deceleration when braking (so a brake
    # that delivers less than commanded, down to B, still stops in time): any a <= -B.
    return Claim(_cycle_hypotheses(v, v["a"] <= -v["B"]), _invariant_after(v))


def _max_admissible_safe(v: Vars) -> Claim:
    return Claim(_cycle_hypotheses(v, max_admissible_choice(v)), _invariant_after(v))


def _guard_downward_closed(v: Vars) -> Claim:
    th, om, thf, B, T, a, b = (v["theta"], v["omega"], v["theta_f"], v["B"], v["T"], v["a"],
                               v["b"])
    return Claim(
        (("params", z3.And(B > 0, T > 0)), ("moving", om >= 0),
         ("order", z3.And(a >= 0, a <= b)), ("guard", model.accel_guard(th, om, thf, b, B, T))),
        model.accel_guard(th, om, thf, a, B, T),
    )


def _progress_at_rest(v: Vars) -> Claim:
    th, thf, A, B, T, w = v["theta"], v["theta_f"], v["A"], v["B"], v["T"], v["w"]
    return Claim(
        (("params", _params(v)), ("short", th < thf),
         ("witness", z3.And(w > 0, w <= A, w <= B, w * T * T <= thf - th))),
        model.accel_guard(th, 0 * th, thf, w, B, T),
    )


def _seed_progress_at_rest(v: Vars) -> Claim:
    th, thf = v["theta"], v["theta_f"]
    return Claim(
        (("params", _params(v)), ("short", th < thf)),
        model.seed_guard(th, 0 * th, thf, v["A"], v["B"], v["T"]),
    )


def _progress_moving(v: Vars) -> Claim:
    th, om, a, t = v["theta"], v["omega"], v["a"], v["t"]
    hyps = dict(_cycle_hypotheses(v, max_admissible_choice(v)))
    hyps["moving"] = om > 0
    hyps["time"] = z3.And(t > 0, t <= v["T"])
    return Claim(tuple(hyps.items()), model.position_after(th, om, a, t) > th)


def _invariant_safe(v: Vars) -> Claim:
    th, om, thf, B = v["theta"], v["omega"], v["theta_f"], v["B"]
    return Claim((("params", B > 0), ("invariant", model.invariant(th, om, thf, B))), th <= thf)


SEED_ACCELERATE = Obligation(
    name="seed-accelerate",
    statement="A,B,T>0, ω≥0, ω²≤2B(θf−θ), Q_A(θ,ω) [eq 10], a=A, 0≤t≤T "
              "⟹ ω(t)² ≤ 2B(θf−θ(t))",
    variables=JOINT_VARS, build=_seed_accelerate, replay=replay_cycle,
    meaning="the seed's accelerate branch keeps the braking invariant at every instant of a cycle",
)
SEED_BRAKE = Obligation(
    name="seed-brake",
    statement="B,T>0, ω≥0, ω²≤2B(θf−θ), a=−B, 0≤t≤T, ω+at≥0 ⟹ ω(t)² ≤ 2B(θf−θ(t))",
    variables=JOINT_VARS, build=_seed_brake, replay=replay_cycle,
    meaning="braking with B keeps the invariant (the ODE's domain ω≥0 ends the motion at rest)",
)
BRAKE_HARDER = Obligation(
    name="brake-harder",
    statement="B,T>0, ω≥0, ω²≤2B(θf−θ), a≤−B, 0≤t≤T, ω+at≥0 ⟹ ω(t)² ≤ 2B(θf−θ(t))",
    variables=JOINT_VARS, build=_brake_harder, replay=replay_cycle,
    meaning="braking harder than the modelled B (the controller commands its full "
            "deceleration, planning with B) keeps the invariant too",
)
INVARIANT_SAFE = Obligation(
    name="invariant-before-target",
    statement="B>0, ω²≤2B(θf−θ) ⟹ θ ≤ θf",
    variables=("theta", "omega", "theta_f", "B"), build=_invariant_safe,
    replay=replay_safe_position,
    meaning="the invariant implies the joint has not passed its target (safety)",
)
MAX_ADMISSIBLE_SAFE = Obligation(
    name="max-admissible-safe",
    statement="A,B,T>0, ω≥0, ω²≤2B(θf−θ), a∈{−B} ∪ {a∈[0,A] : 2B(θf−θ) ≥ ω²+(a+B)(aT²+2Tω)}, "
              "0≤t≤T, ω+at≥0 ⟹ ω(t)² ≤ 2B(θf−θ(t))",
    variables=JOINT_VARS, build=_max_admissible_safe, replay=replay_cycle,
    meaning="every acceleration the maximal-admissible controller can choose is safe",
)
GUARD_DOWNWARD_CLOSED = Obligation(
    name="guard-downward-closed",
    statement="B,T>0, ω≥0, 0≤a≤b, guard(b) ⟹ guard(a)",
    variables=("theta", "omega", "theta_f", "B", "T", "a", "b"), build=_guard_downward_closed,
    meaning="the admissible accelerations form an interval [0, a_max], so the controller's "
            "largest choice is at least any admissible witness",
)
PROGRESS_AT_REST = Obligation(
    name="max-admissible-progress-at-rest",
    statement="A,B,T>0, θ<θf, 0<w≤min(A, B, (θf−θ)/T²) ⟹ guard(θ, ω=0, a=w)",
    variables=("theta", "theta_f", "A", "B", "T", "w"), build=_progress_at_rest,
    replay=replay_rest_progress,
    meaning="at rest short of the target the controller accelerates with at least "
            "min(A, B, (θf−θ)/T²) > 0 (with guard-downward-closed): it never stalls",
)
PROGRESS_MOVING = Obligation(
    name="max-admissible-progress-moving",
    statement="A,B,T>0, ω>0, ω²≤2B(θf−θ), a∈choice(θ,ω), 0<t≤T, ω+at≥0 ⟹ θ(t) > θ",
    variables=JOINT_VARS, build=_progress_moving, replay=replay_moving_progress,
    meaning="a moving joint advances towards the target during every cycle, whatever it chooses",
)
# Expected to FAIL: the seed's binary controller stalls (DESIGN.md §2). Not registered;
# the tests show Z3's counterexample and replay the stall.
SEED_PROGRESS_AT_REST = Obligation(
    name="seed-progress-at-rest",
    statement="A,B,T>0, θ<θf, ω=0 ⟹ Q_A(θ, 0)  (false: the seed stalls)",
    variables=("theta", "theta_f", "A", "B", "T"), build=_seed_progress_at_rest,
    replay=replay_seed_rest,
)


def obligations() -> list[Obligation]:
    """Return the one-joint obligations, in table order."""
    return [SEED_ACCELERATE, SEED_BRAKE, BRAKE_HARDER, INVARIANT_SAFE, MAX_ADMISSIBLE_SAFE,
            GUARD_DOWNWARD_CLOSED, PROGRESS_AT_REST, PROGRESS_MOVING]
