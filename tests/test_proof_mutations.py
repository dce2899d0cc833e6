"""Each obligation can fail: mutants get a Z3 counterexample that exact simulation confirms."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pytest
import z3
from proof_budget import prove

from control.motion import model
from control.proofs import (
    directed,
    fk_box,
    joint1d,
    lever,
    liveness,
    mutate,
    reflected,
    relative,
)
from control.proofs.obligation import Obligation, TermTransform
from control.safety import separation as sep


def assert_real_counterexample(ob: Obligation) -> None:
    result = prove(ob)
    assert result.result == "counterexample", f"{ob.name}: {result.to_json()}"
    assert result.values is not None and result.exact, result.to_json()
    hypotheses, conclusion = ob.holds_at(result.values)
    assert hypotheses and not conclusion, f"{ob.name}: {result.values} is not a counterexample"
    assert result.replay is not None
    assert result.replay.violated, f"{ob.name}: simulation does not confirm: {result.replay}"


def negative_accel_other_than_brake(guarded: bool) -> TermTransform:
    def transform(_term: Any, v: Mapping[str, Any]) -> Any:
        a, B = v["a"], v["B"]
        inside = z3.And(a > -B, a < 0)
        if not guarded:
            return inside
        return z3.And(inside, model.accel_guard(v["theta"], v["omega"], v["theta_f"], a, B,
                                                v["T"]))
    return transform


def test_every_single_addend_drop_in_the_seed_guard_is_caught() -> None:
    choice = joint1d.SEED_ACCELERATE.claim().hypothesis("choice")
    sites = list(mutate.drop_addend_sites(choice))
    assert len(sites) >= 6
    for i in range(len(sites)):
        assert_real_counterexample(
            joint1d.SEED_ACCELERATE.mutated("choice", mutate.drop_addend(i), f"drop{i}"))


def test_flipped_seed_guard_is_caught() -> None:
    def flip_guard(term: Any, _v: Mapping[str, Any]) -> Any:
        return z3.And(mutate.flip_comparison(term.arg(0)), term.arg(1))
    assert_real_counterexample(joint1d.SEED_ACCELERATE.mutated("choice", flip_guard, "flip"))


@pytest.mark.parametrize("guarded", [False, True])
def test_negative_accelerations_other_than_minus_b_are_unsafe(guarded: bool) -> None:
    # DESIGN.md §2: a ∈ (−B, 0) is not covered by the guard, with or without it.
    base = joint1d.SEED_BRAKE if not guarded else joint1d.MAX_ADMISSIBLE_SAFE
    assert_real_counterexample(
        base.mutated("choice", negative_accel_other_than_brake(guarded), "neg"))


def test_max_admissible_mutants() -> None:
    ob = joint1d.MAX_ADMISSIBLE_SAFE
    # Accelerating beyond the guard: replace "a ≤ A under the guard" by "a ≤ A".
    def no_guard(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["a"] >= 0, v["a"] <= v["A"])
    assert_real_counterexample(ob.mutated("choice", no_guard, "no-guard"))
    # Dropping the domain lets braking run past rest: the invariant still holds (exactly
    # preserved by −B), so this mutant is proved — the domain is not what makes it safe.
    def no_domain(_t: Any, _v: Mapping[str, Any]) -> Any:
        return z3.BoolVal(True)
    assert prove(ob.mutated("domain", no_domain, "no-domain")).result == "proved"
    # A longer cycle than the guard assumed.
    def longer(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["t"] >= 0, v["t"] <= 2 * v["T"])
    assert_real_counterexample(ob.mutated("time", longer, "longer-cycle"))


def test_invariant_and_progress_mutants() -> None:
    assert_real_counterexample(joint1d.INVARIANT_SAFE.mutated(
        "invariant", mutate.flip_comparison, "flip"))
    def witness_without_b(_t: Any, v: Mapping[str, Any]) -> Any:
        w = v["w"]
        return z3.And(w > 0, w <= v["A"], w * v["T"] * v["T"] <= v["theta_f"] - v["theta"])
    assert_real_counterexample(joint1d.PROGRESS_AT_REST.mutated(
        "witness", witness_without_b, "no-B-bound"))
    def at_rest_too(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["omega"] >= 0
    assert_real_counterexample(joint1d.PROGRESS_MOVING.mutated("moving", at_rest_too, "rest"))


def test_reflection_mutants() -> None:
    # Forgetting to mirror the actuation (u = a instead of s·a) overshoots when s = −1.
    def unmirrored(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["u"] == v["a"]
    assert_real_counterexample(reflected.BOTH_DIRECTIONS.mutated(
        "actuation", unmirrored, "unmirrored"))
    def any_scale(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["s"] != 0
    result = prove(reflected.REFLECTION_IS_MODEL.mutated("direction", any_scale, "scale"))
    assert result.result == "counterexample"


def test_relative_guard_mutants() -> None:
    ob = relative.RELATIVE_GUARD
    def twice_a(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["alpha"] >= -v["B_close"], v["alpha"] <= 2 * v["A_close"])
    assert_real_counterexample(ob.mutated("choice", twice_a, "beyond-A"))
    sites = list(mutate.drop_addend_sites(ob.claim().hypothesis("guard")))
    caught = 0
    for i in range(len(sites)):
        mutant = ob.mutated("guard", mutate.drop_addend(i), f"drop{i}")
        if prove(mutant).result == "counterexample":
            assert_real_counterexample(mutant)
            caught += 1
    assert caught >= 3


def _flip_check(index: int) -> TermTransform:
    def transform(term: Any, _v: Mapping[str, Any]) -> Any:
        cases = []
        for case in term.children():
            parts = case.children()
            check = parts[-1].children()
            check[index] = mutate.flip_comparison(check[index])
            cases.append(z3.And(*parts[:-1], z3.And(*check)))
        return z3.Or(*cases)
    return transform


@pytest.mark.parametrize("index", [1, 3])
def test_fk_box_check_mutants(index: int) -> None:
    ob = fk_box.obligations()[0]
    assert_real_counterexample(ob.mutated("check", _flip_check(index), f"flip{index}"))


def test_brake_harder_fails_for_a_weaker_brake() -> None:
    # A brake that delivers only half of B: the invariant (planned with B) is lost.
    def weaker(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["a"] <= -v["B"] / 2
    assert prove(joint1d.BRAKE_HARDER).result == "proved"
    assert_real_counterexample(joint1d.BRAKE_HARDER.mutated("choice", weaker, "half-brake"))


def _scaled_lever(factor: int) -> TermTransform:
    """The real lever arms may exceed the guard's R_k by `factor` (a broken lever-arm bound)."""
    def transform(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(*[z3.And(v[f"L{k}"] >= 0, v[f"L{k}"] <= factor * v[f"R{k}"])
                        for k in range(1, lever.N_JOINTS + 1)])
    return transform


def test_breaking_the_lever_arm_bound_is_caught() -> None:
    ob = lever.LEVER_REDUCTION
    assert_real_counterexample(ob.mutated("lever", _scaled_lever(2), "lever-x2"))
    # The geometric steps: a longer lever than R, an axis that is not a unit vector.
    def long_lever(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["W2"] >= 0, v["W2"] <= 4 * v["R"] * v["R"], v["R"] >= 0)
    assert_real_counterexample(lever.LEVER_POINT_SPEED.mutated("lever", long_lever, "long"))
    def long_axis(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["Z2"] == 4
    assert_real_counterexample(lever.LEVER_POINT_SPEED.mutated("unit-axis", long_axis, "axis"))
    def no_cs(_t: Any, _v: Mapping[str, Any]) -> Any:
        return z3.BoolVal(True)
    assert_real_counterexample(lever.LEVER_TRIANGLE.mutated("cauchy-schwarz", no_cs, "no-cs"))


def test_reduction_mutants_on_the_effective_brake_and_the_cycle() -> None:
    # Claiming a stronger effective brake than c_end²/stop (e.g. the strongest joint's).
    def stronger(_t: Any, v: Mapping[str, Any]) -> Any:
        c_end = sum(v[f"R{k}"] * (v[f"s{k}"] + lever.speed_up_part(v[f"alpha{k}"]) * v["T"])
                    for k in range(1, lever.N_JOINTS + 1))
        return z3.And(v["B_close"] > 0, c_end * c_end > 0,
                      v["B_close"] >= 2 * v["B1"], v["B_close"] >= 2 * v["B2"])
    assert_real_counterexample(lever.LEVER_REDUCTION.mutated("effective-brake", stronger,
                                                             "strong-brake"))
    def double_brake(_t: Any, v: Mapping[str, Any]) -> Any:
        E = v["C"] + v["A_close"] * v["T"]
        return z3.And(E > 0, v["B_close"] * v["S"] == 2 * E * E)
    assert_real_counterexample(lever.LEVER_AGGREGATE.mutated("effective-brake", double_brake,
                                                             "double"))
    def longer(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["t"] >= 0, v["t"] <= 2 * v["T"])
    assert_real_counterexample(lever.LEVER_JOINT_REACH.mutated("time", longer, "longer-cycle"))


def test_ranking_mutants() -> None:
    # Without the v0 term in ε a brake to rest from a low speed advances less than ε.
    def no_v0(_t: Any, v: Mapping[str, Any]) -> Any:
        e = v["eps"]
        return z3.And(e > 0, e <= v["e1"], 4 * e <= v["w"] * v["T"] ** 2,
                      2 * e <= v["b"] * v["T"] ** 2)
    assert_real_counterexample(liveness.RANKING_BRAKE.mutated("eps", no_v0, "no-v0"))
    # A controller that may pick any admissible a (not near-maximal) can creep: a = 0.
    def any_admissible(_t: Any, v: Mapping[str, Any]) -> Any:
        th, om, thf, a, B, T = v["theta"], v["omega"], v["theta_f"], v["a"], v["B"], v["T"]
        return z3.And(a >= 0, a <= v["A"], a * T <= v["v_max"] - om,
                      model.accel_guard(th, om, thf, a, B, T))
    assert_real_counterexample(liveness.RANKING_ACCELERATE.mutated(
        "choice", any_admissible, "not-maximal"))
    # Braking with less than the model's B (b < B) loses the invariant.
    def weak_brake(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(v["A"] > 0, v["B"] > 0, v["T"] > 0, v["v_max"] > 0, v["tol"] > 0,
                      v["b"] > 0, 2 * v["b"] <= v["B"])
    assert_real_counterexample(liveness.RANKING_STATE.mutated("params", weak_brake, "weak"))


def _directed_separation(contact: str, decel: str) -> TermTransform:
    """The directed S_p with the contact speed and deceleration from the full rate or k_d."""
    def transform(_term: Any, v: Mapping[str, Any]) -> Any:
        sd, vc, k, kd, B = v["sd"], v["v_c"], v["k"], v["kd"], v["B"]
        vcd = vc if contact == "full" else vc * kd / k
        a = B * k if decel == "full" else B * kd
        return v["g"] >= sep.separation_const_speed(kd * sd, vcd, v["v_h"], v["T_r"], a, v["M"])
    return transform


def test_directed_mutants_are_caught() -> None:
    ob = directed.DIRECTED_STOP_CONST
    # The mutant helper with the code's terms is the obligation itself: proved.
    assert prove(ob.mutated("separation", _directed_separation("k_d", "k_d"), "same")
                 ).result == "proved"
    # The full contact speed v_c in the directed S_p (not v_c·k_d/k): braking to σ̇ = v_c/k_d
    # would be charged, so the link reaches the margin still too fast.
    assert_real_counterexample(ob.mutated("separation", _directed_separation("full", "k_d"),
                                          "unscaled-contact"))
    # The full rate's deceleration B·k with the directed speed: a stopping stretch too short.
    assert_real_counterexample(ob.mutated("separation", _directed_separation("k_d", "full"),
                                          "full-decel"))
    # Every addend dropped from S_p is caught but the two subtracted ones (the contact
    # speed's share of the stopping time and of the braking stretch: S_p only grows).
    sites = list(mutate.drop_addend_sites(ob.claim().hypothesis("separation")))
    caught = 0
    for i in range(len(sites)):
        result = prove(ob.mutated("separation", mutate.drop_addend(i), f"drop{i}"))
        caught += result.result == "counterexample"
    assert len(sites) == 12 and caught == 10, f"{caught} of {len(sites)} addend drops caught"
    # The accelerating person: a horizon shorter than the stopping time is caught.
    def short(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["T"] == v["T_r"]
    assert_real_counterexample(directed.DIRECTED_STOP_ACCEL.mutated("horizon", short, "short"))
    # Geometry: a normal that is not a unit vector, a pad that does not cover the deviation.
    def long_normal(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["nx"] * v["nx"] + v["ny"] * v["ny"] + v["nz"] * v["nz"] == 4
    # (its witness distance d = |w| is irrational in general: Z3's rounded value, replayed)
    result = prove(directed.DIRECTED_PROJECTION.mutated("unit-normal", long_normal, "long"))
    assert result.result == "counterexample" and result.replay is not None
    assert result.replay.violated, result.replay
    assert_real_counterexample(directed.DIRECTED_RATE_PAD.mutated("unit-normal", long_normal,
                                                                  "long"))
    def loose_pad(_t: Any, v: Mapping[str, Any]) -> Any:
        d2 = v["Dx"] * v["Dx"] + v["Dy"] * v["Dy"] + v["Dz"] * v["Dz"]
        return z3.And(v["pad"] >= 0, d2 <= 4 * v["pad"] * v["pad"])
    assert_real_counterexample(directed.DIRECTED_RATE_PAD.mutated("deviation", loose_pad,
                                                                  "loose"))
    # A box that holds the derivatives from below only (its upper corner forgotten).
    def lower_only(_t: Any, v: Mapping[str, Any]) -> Any:
        return z3.And(*[v[f"lo{c}"] <= v[f"J{c}"] for c in "xyz"])
    assert_real_counterexample(directed.DIRECTED_BOX_SUPPORT.mutated("in-box", lower_only,
                                                                     "lower-only"))
    # A link whose minimum along n is not below both endpoints'.
    def one_end(_t: Any, v: Mapping[str, Any]) -> Any:
        return v["m_L"] <= v["a0"]
    assert_real_counterexample(directed.DIRECTED_SUPPORT.mutated("link-min", one_end, "one"))
