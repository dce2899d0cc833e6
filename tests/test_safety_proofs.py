from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import z3
from proof_budget import prove

from control.proofs.registry import PROVIDERS, Registry
from control.safety.proofs import SP_ACCEL, SP_CONST, SP_CONTACT, SP_ROOT, obligations


def test_safety_obligations_are_registered_and_proved() -> None:
    # Registered in the table `hri prove` uses (loaded alone: other providers are not ours).
    assert "control.safety.proofs" in PROVIDERS
    names = {ob.name for ob in Registry(("control.safety.proofs",)).all()}
    for ob in obligations():
        assert ob.name in names
        result = prove(ob)
        assert result.result == "proved", result.to_json()


def test_dropping_the_stopping_distance_gives_a_real_counterexample() -> None:
    # S_p without S_s (and without human travel during braking) is unsafe: Z3 must find a
    # case, and the exact replay must confirm the gap really closes below the margin.
    def weaker(_term: Any, v: Mapping[str, Any]) -> Any:
        g, vv, vh, tr, m = v["g"], v["v"], v["v_h"], v["T_r"], v["M"]
        return g >= vh * tr + vv * tr + m

    mutant = SP_CONST.mutated("separation", weaker, "no-stopping-distance")
    result = prove(mutant)
    assert result.result == "counterexample"
    assert result.replay is not None and result.replay.violated


def test_direction_aware_claim_needs_the_clamp_at_zero() -> None:
    # Without max(0, ·) a person moving away would lower S_p below the robot's own travel.
    def unclamped(_term: Any, v: Mapping[str, Any]) -> Any:
        from control.safety import separation as sep

        vn, ah, T = v["v_n"], v["a_h"], v["T"]
        vv, vc, tr, a, m, g = v["v"], v["v_c"], v["T_r"], v["a_s"], v["M"], v["g"]
        return g >= sep.human_travel_accel(vn, ah, T) + sep.robot_travel(vv, vc, tr, a) + m

    result = prove(SP_ACCEL.mutated("separation", unclamped))
    assert result.result == "counterexample"
    assert result.replay is not None and result.replay.violated


def test_root_claim_fails_for_the_smaller_root() -> None:
    def smaller(_term: Any, v: Mapping[str, Any]) -> Any:
        c2, c1, r, w = v["c2"], v["c1"], v["r"], v["w"]
        return w > (-c1 - r) / (2 * c2)

    assert prove(SP_ROOT.mutated("above", smaller)).result == "counterexample"
    assert z3.is_bool(SP_ROOT.claim().formula())


def test_contact_speed_from_the_stamp_speed_alone_is_refuted() -> None:
    # The old v_c = V − max(v_n, 0): a person accelerating after the stamp makes the contact
    # faster than the region allows; Z3 must find it and the exact replay confirm it.
    def stamp_speed_only(_term: Any, v: Mapping[str, Any]) -> Any:
        V, vn, vc = v["V"], v["v_n"], v["v_c"]
        closing = z3.If(vn >= 0, vn, 0 * vn)
        return vc == z3.If(V - closing >= 0, V - closing, 0 * V)

    result = prove(SP_CONTACT.mutated("contact_speed", stamp_speed_only, "stamp-speed"))
    assert result.result == "counterexample"
    assert result.replay is not None and result.replay.violated, result.replay
    # The claim as registered (with a_h·T_r) is proved.
    assert prove(SP_CONTACT).result == "proved"


def test_contact_speed_without_the_braking_stretch_is_refuted() -> None:
    # The former v_c = V − min(v_cap, v_n⁺ + a_h·T_r): over the braking stretch after the
    # reaction time the person keeps accelerating; Z3 must find it, the replay confirm it.
    def reaction_only(_term: Any, v: Mapping[str, Any]) -> Any:
        V, vn, vc, cap, ah, tr = v["V"], v["v_n"], v["v_c"], v["v_cap"], v["a_h"], v["T_r"]
        rising = z3.If(vn >= 0, vn, 0 * vn) + ah * tr
        closing = z3.If(cap <= rising, cap, rising)
        return vc == z3.If(V - closing >= 0, V - closing, 0 * V)

    result = prove(SP_CONTACT.mutated("contact_speed", reaction_only, "reaction-only"))
    assert result.result == "counterexample"
    assert result.replay is not None and result.replay.violated, result.replay
