from __future__ import annotations

import argparse
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import z3
from hypothesis import given, settings
from hypothesis import strategies as st
from proof_budget import PROOF_RLIMIT, prove

from control.motion import model
from control.motion.joint import JointLimits, integrate, joint_accel, towards_accel
from control.motion.multi import ControllerParams, relative_gaps, relative_terms
from control.proofs import fk_box, joint1d, lever, liveness, reflected, relative
from control.proofs.obligation import Claim, Obligation, discharge
from control.proofs.registry import PROVIDERS, Registry
from hri.cli.main import main
from hri.cli.prove import prove_and_report
from hri.core.errors import ConfigError

OURS = ("control.proofs.joint1d", "control.proofs.liveness", "control.proofs.reflected",
        "control.proofs.relative", "control.proofs.lever", "control.proofs.fk_box",
        "control.proofs.directed")


def test_every_builtin_obligation_is_proved() -> None:
    for module in OURS:
        assert module in PROVIDERS
    obligations = Registry(OURS).all()
    assert len(obligations) >= 19
    for ob in obligations:
        result = prove(ob)
        assert result.result == "proved", result.to_json()


def test_the_seed_controller_stalls_and_z3_shows_where() -> None:
    # DESIGN.md §2: from rest closer than (A+B)·A·T²/(2B) the seed brakes at zero speed.
    result = prove(joint1d.SEED_PROGRESS_AT_REST)
    assert result.result == "counterexample"
    assert result.replay is not None and result.replay.violated
    assert result.counterexample is not None
    values = {k: Fraction(v.split(" ")[0]) for k, v in result.counterexample.items()}
    A, B, T = values["A"], values["B"], values["T"]
    distance = values["theta_f"] - values["theta"]
    assert 0 < distance < (A + B) * A * T * T / (2 * B)


def _args(tmp_path: Path, only: list[str] | None = None, kyx: bool = False) -> argparse.Namespace:
    return argparse.Namespace(json=tmp_path / "p.json", kyx=tmp_path / "kyx" if kyx else None,
                              only=only, timeout_ms=None, rlimit=PROOF_RLIMIT)


def test_cli_json_schema_and_exit_status(tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                         ) -> None:
    code = main(["prove", "--only", "seed-accelerate", "relative-guard", "--json",
                 str(tmp_path / "out.json")])
    assert code == 0
    doc = json.loads((tmp_path / "out.json").read_text())
    assert [o["name"] for o in doc["obligations"]] == ["seed-accelerate", "relative-guard"]
    for o in doc["obligations"]:
        assert o["result"] == "proved" and o["seconds"] >= 0 and o["statement"]
    assert doc["total_seconds"] >= sum(o["seconds"] for o in doc["obligations"]) * 0.5
    assert "2/2 proved" in capsys.readouterr().out


def test_a_resource_limit_stops_a_proof_the_same_way_at_any_load(tmp_path: Path) -> None:
    # Z3's own step count, not the clock: far too small a budget stops the slowest proof.
    code = main(["prove", "--only", "lever-arm-reduction", "--rlimit", "1000", "--json",
                 str(tmp_path / "out.json")])
    assert code == 1
    (doc,) = json.loads((tmp_path / "out.json").read_text())["obligations"]
    assert doc["result"] == "unknown" and doc["reason"] == "max. resource limit exceeded"
    with pytest.raises(ConfigError, match="give timeout_ms, rlimit or both"):
        discharge(joint1d.SEED_BRAKE, timeout_ms=None)
    with pytest.raises(ConfigError, match="rlimit must be positive, got 0"):
        discharge(joint1d.SEED_BRAKE, rlimit=0)


def test_a_failing_obligation_makes_the_exit_status_non_zero(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    registry = Registry(())
    registry.register(joint1d.SEED_PROGRESS_AT_REST)
    registry.register(joint1d.SEED_BRAKE)
    assert prove_and_report(registry, _args(tmp_path)) == 1
    out = capsys.readouterr().out
    assert "counterexample: theta=" in out and "1/2 proved" in out
    doc = json.loads((tmp_path / "p.json").read_text())
    bad = doc["obligations"][0]
    assert bad["result"] == "counterexample" and set(bad["counterexample"]) == {
        "theta", "theta_f", "A", "B", "T"}
    assert bad["replay"]["violated"] is True


def test_registry_rejects_duplicates_and_unknown_names() -> None:
    registry = Registry(())
    registry.register(joint1d.SEED_BRAKE)
    twin = Obligation(name="seed-brake", statement="x", variables=("x",),
                      build=lambda v: Claim((), v["x"] == v["x"]))
    with pytest.raises(ConfigError, match="already registered"):
        registry.register(twin)
    with pytest.raises(ConfigError, match=r"unknown obligation\(s\) 'nope'; known: seed-brake"):
        registry.select(["nope"])


def test_unknown_cli_name_is_an_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["prove", "--only", "no-such-obligation"]) == 2
    assert "unknown obligation(s) 'no-such-obligation'" in capsys.readouterr().err


def _z3_eval(term: z3.ExprRef, subs: dict[str, float]) -> bool:
    pairs = [(z3.Real(k), z3.RealVal(str(Fraction(v)))) for k, v in subs.items()]
    out = z3.simplify(z3.substitute(term, *pairs))
    assert z3.is_true(out) or z3.is_false(out)
    return bool(z3.is_true(out))


finite = st.floats(-10.0, 10.0, allow_nan=False)
positive = st.floats(0.01, 10.0, allow_nan=False)


@settings(max_examples=150, deadline=None)
@given(th=finite, om=st.floats(0.0, 10.0), thf=finite, a=finite, A=positive, B=positive,
       T=st.floats(0.001, 1.0))
def test_guard_float_and_z3_agree(th: float, om: float, thf: float, a: float, A: float,
                                  B: float, T: float) -> None:
    # The controller's float guard and the proof's Z3 guard are the same expression:
    # evaluate both on the same exact inputs (floats are exact rationals).
    values = {"theta": th, "omega": om, "theta_f": thf, "a": a, "A": A, "B": B, "T": T}
    v = {k: z3.Real(k) for k in values}
    exact = {k: Fraction(x) for k, x in values.items()}
    assert _z3_eval(model.accel_guard(v["theta"], v["omega"], v["theta_f"], v["a"], v["B"],
                                      v["T"]), values) == model.accel_guard(
        exact["theta"], exact["omega"], exact["theta_f"], exact["a"], exact["B"], exact["T"])
    assert _z3_eval(model.seed_guard(v["theta"], v["omega"], v["theta_f"], v["A"], v["B"],
                                     v["T"]), values) == model.seed_guard(
        exact["theta"], exact["omega"], exact["theta_f"], exact["A"], exact["B"], exact["T"])
    assert _z3_eval(model.invariant(v["theta"], v["omega"], v["theta_f"], v["B"]), values) == \
        model.invariant(exact["theta"], exact["omega"], exact["theta_f"], exact["B"])
    gap = exact["theta_f"] - exact["theta"]
    values["gap"] = float(gap)  # exact: both are floats in [-10, 10], but check it
    if Fraction(values["gap"]) == gap:
        g = z3.Real("gap")
        assert _z3_eval(model.relative_guard(g, v["omega"], v["A"], v["B"], v["T"]), values) == \
            model.relative_guard(gap, exact["omega"], exact["A"], exact["B"], exact["T"])


@settings(max_examples=150, deadline=None)
@given(th=finite, om=st.floats(0.0, 5.0), d=st.floats(0.0, 20.0), A=positive, B=positive,
       T=st.floats(0.001, 0.5))
def test_controller_choice_is_in_the_proved_set(th: float, om: float, d: float, A: float,
                                                B: float, T: float) -> None:
    thf = th + d
    a = model.max_admissible_accel(th, om, thf, A, B, T)
    values = {"theta": th, "omega": om, "theta_f": thf, "a": a, "A": A, "B": B, "T": T}
    v = {k: z3.Real(k) for k in values}
    # The float choice itself (no step back): `model.guard_holds_robustly` makes it exact.
    assert _z3_eval(joint1d.max_admissible_choice(v), values)
    if om == 0.0 and d > 1e-9:
        # max-admissible-progress-at-rest + guard-downward-closed: at least min(A, B, d/T²).
        assert a >= min(A, B, d / (T * T)) * (1 - 1e-9)


def test_reflection_and_relative_obligations_quantify_over_both_signs() -> None:
    claim = reflected.BOTH_DIRECTIONS.claim()
    assert "s == -1" in str(claim.hypothesis("direction"))
    assert relative.RELATIVE_GUARD.claim().hypothesis("guard") is not None
    assert fk_box.obligations()[0].solver == "smt"


def test_kyx_written_by_cli(tmp_path: Path) -> None:
    assert prove_and_report(Registry(("control.proofs.relative",)),
                            _args(tmp_path, kyx=True)) == 0
    assert sorted(p.name for p in (tmp_path / "kyx").iterdir()) == [
        "both-directions.kyx", "lever-arm-2j.kyx", "max-admissible-1d.kyx",
        "max-admissible-ranking.kyx", "relative-guard.kyx", "seed-1d.kyx"]


def test_controller_choice_satisfies_the_exact_guard() -> None:
    th, om, thf, A, B, T = 0.0, 0.25, 0.5, 1.0, 1.0, 0.5
    a = model.max_admissible_accel(th, om, thf, A, B, T)
    exact = [Fraction(x) for x in (th, om, thf, a, B, T)]
    assert model.accel_guard(*exact)


# --- lever-arm reduction (control/proofs/lever.py) ------------------------------------------

GUARDED_ROBOTS = ("arm4", "panda", "ur5e", "iiwa14")


def _robot_params(name: str) -> ControllerParams:
    from control.arm.robots import get_robot
    return ControllerParams.for_robot(get_robot(name), T=0.004)


@pytest.mark.parametrize("name", GUARDED_ROBOTS)
def test_pair_gaps_move_at_most_by_the_lever_arm_bound(name: str) -> None:
    # The lemma's geometric premise, on the code's own R_k (build_guards): a pair's gap changes
    # by at most Σ_k R_k·|Δq_k|, for small and large joint moves.
    params = _robot_params(name)
    g = params.guards
    assert g.n_pairs > 0
    rng = np.random.default_rng(3)
    lo = np.array([j.q_min for j in params.robot.joints])
    hi = np.array([j.q_max for j in params.robot.joints])
    worst = 0.0
    for _ in range(300):
        q = rng.uniform(lo, hi)
        dq = rng.normal(size=q.shape) * rng.choice([1e-3, 0.05, 0.5])
        q2 = np.clip(q + dq, lo, hi)
        change = np.abs(relative_gaps(params.robot, g, q2)[:g.n_pairs]
                        - relative_gaps(params.robot, g, q)[:g.n_pairs])
        bound = g.lever @ np.abs(q2 - q)
        assert np.all(change <= bound + 1e-12), (q, q2, change, bound)
        worst = max(worst, float(np.max(change / np.maximum(bound, 1e-300))))
    assert worst > 0.05  # the bound is not vacuous: some moves use a good part of it


def _exact(term: object) -> Fraction:
    value = z3.simplify(term)
    return Fraction(value.numerator_as_long(), value.denominator_as_long())


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), name=st.sampled_from(GUARDED_ROBOTS))
def test_lever_terms_float_and_z3_agree_with_the_controller(seed: int, name: str) -> None:
    # The proof's pair terms (lever.pair_terms, on floats and on Z3 rationals) equal the
    # controller's (multi.relative_terms), and the exact guard decides like the float one.
    params = _robot_params(name)
    g = params.guards
    rng = np.random.default_rng(seed)
    n = params.robot.dof
    q = rng.uniform(-2, 2, n)
    qd = rng.normal(size=n) * rng.choice([0.0, 0.1, 1.0], size=n)
    qdd = rng.normal(size=n) * 5.0
    T = 0.004
    c, A_c, B_c = relative_terms(g, q, qd, qdd, T)
    gaps = relative_gaps(params.robot, g, q)
    for r in range(g.n_pairs):
        ks = np.flatnonzero(g.lever[r])
        alpha = [float(abs(qdd[k]) if qd[k] == 0.0 else qdd[k] * np.sign(qd[k])) for k in ks]
        args = ([float(g.lever[r, k]) for k in ks], [float(abs(qd[k])) for k in ks],
                [lever.speed_up_part(a) for a in alpha], [float(g.brake[k]) for k in ks])
        fc, fA, fend, fstop = lever.pair_terms(*args, T)
        assert fc == pytest.approx(c[r], rel=1e-12, abs=1e-300)
        assert fA == pytest.approx(A_c[r], rel=1e-12, abs=1e-300)
        assert lever.closing_brake(fend, fstop) == pytest.approx(B_c[r], rel=1e-12)
        def rv(xs: list[float]) -> list[object]:
            return [z3.RealVal(Fraction(x)) for x in xs]
        zc, zA, zend, zstop = lever.pair_terms(
            rv(args[0]), rv(args[1]), [lever.speed_up_part(a) for a in rv(alpha)], rv(args[3]),
            z3.RealVal(Fraction(T)))
        assert float(_exact(zc)) == pytest.approx(fc, rel=1e-12, abs=1e-300)
        assert float(_exact(zA)) == pytest.approx(fA, rel=1e-12, abs=1e-300)
        exact_Bc = (_exact(zend) ** 2 / _exact(zstop) if _exact(zend) > 0 else Fraction(1))
        gap = Fraction(float(gaps[r]))
        margin = 2 * exact_Bc * gap - (_exact(zc) ** 2 + (_exact(zA) + exact_Bc) * (
            _exact(zA) * Fraction(T) ** 2 + 2 * Fraction(T) * _exact(zc)))
        if abs(margin) > 1e-9 * (1 + abs(gap)):
            assert bool(model.relative_guard(gap, _exact(zc), _exact(zA), exact_Bc, Fraction(T))) \
                == bool(model.relative_guard(float(gaps[r]), c[r], A_c[r], B_c[r], T))


@settings(max_examples=100, deadline=None)
@given(s=st.lists(st.floats(0.0, 3.0), min_size=2, max_size=2),
       alpha=st.lists(st.floats(-20.0, 20.0), min_size=2, max_size=2),
       frac=st.lists(st.floats(0.0, 1.0), min_size=2, max_size=2),
       R=st.lists(st.floats(0.01, 1.5), min_size=2, max_size=2),
       B=st.lists(st.floats(0.5, 20.0), min_size=2, max_size=2), slack=st.floats(0.0, 0.1))
def test_reduction_holds_in_exact_simulation(s: list[float], alpha: list[float],
                                             frac: list[float], R: list[float], B: list[float],
                                             slack: float) -> None:
    # Float-vs-Z3 agreement on random states: at the smallest gap the guard accepts, the
    # exact joint motions (then braking) never close more than the gap, and the Z3 claim's
    # hypotheses and conclusion evaluate as the simulation says.
    T = Fraction(1, 250)
    sF = [Fraction(x) for x in s]
    aF = [Fraction(x) for x in alpha]
    c, A_c, c_end, stop = lever.pair_terms([Fraction(x) for x in R], sF,
                                           [lever.speed_up_part(a) for a in aF],
                                           [Fraction(x) for x in B], T)
    Bc = c_end * c_end / stop if c_end > 0 else Fraction(1)
    need = (c * c + (A_c + Bc) * (A_c * T * T + 2 * T * c)) / (2 * Bc)
    gap = need + Fraction(slack)
    assert model.relative_guard(gap, c, A_c, Bc, T)
    values: dict[str, Fraction] = {"T": T, "gap": gap, "B_close": Bc}
    for k in (1, 2):
        values |= {f"s{k}": sF[k - 1], f"alpha{k}": aF[k - 1], f"B{k}": Fraction(B[k - 1]),
                   f"R{k}": Fraction(R[k - 1]), f"L{k}": Fraction(R[k - 1])}
        # A time the joint really moves for: the cycle, or until a brake brings it to rest.
        stop_t = -sF[k - 1] / aF[k - 1] if aF[k - 1] < 0 else T
        values[f"t{k}"] = min(T, stop_t) * Fraction(frac[k - 1])
    replay = lever.replay_reduction(values, lever.LEVER_REDUCTION)
    assert not replay.violated, replay.detail
    hypotheses, conclusion = lever.LEVER_REDUCTION.holds_at(values)
    assert hypotheses and conclusion


# --- liveness (control/proofs/liveness.py) --------------------------------------------------

def _run_to_band(limits: JointLimits, T: float, q0: float, qf: float, max_cycles: int
                 ) -> tuple[int, list[float]]:
    """Cycles until |qf − q| ≤ tol, with every cycle's advance towards the target."""
    q, w = q0, 0.0
    advances: list[float] = []
    for n in range(max_cycles + 1):
        if abs(qf - q) <= limits.tol:
            return n, advances
        a = joint_accel(q, w, qf, limits, T)
        q_new, w = integrate(q, w, a, T)
        advances.append(abs(qf - q) - abs(qf - q_new))
        q = q_new
    raise AssertionError(f"not within tol after {max_cycles} cycles")


@settings(max_examples=40, deadline=None)
@given(A=st.floats(0.5, 20.0), B_frac=st.floats(0.2, 1.0), b_extra=st.floats(1.0, 2.0),
       T=st.sampled_from([0.001, 0.004, 0.01]), v_max=st.floats(0.2, 5.0),
       tol=st.sampled_from([1e-5, 1e-4, 1e-3]), d=st.floats(-3.0, 3.0))
def test_cycles_to_target_never_exceed_the_ranking_bound(
        A: float, B_frac: float, b_extra: float, T: float, v_max: float, tol: float,
        d: float) -> None:
    B = B_frac * A
    limits = JointLimits(A=A, B=B, v_max=v_max, tol=tol, brake_cmd=B * b_extra)
    b = limits.brake_cmd
    dist = abs((0.3 + d) - 0.3)  # the distance the joint really has, after rounding 0.3 + d
    bound = liveness.cycles_bound(dist, A, B, b, T, v_max, tol)
    single = liveness.cycles_bound_single(dist, A, B, b, T, v_max, tol)
    assert bound <= single + 64
    cycles, advances = _run_to_band(limits, T, 0.3, 0.3 + d, bound)
    assert cycles <= bound
    # Stronger, per cycle (the ranking itself, at every threshold δ the phased bound uses):
    # a cycle that starts beyond δ and does not end within δ advanced by ε(δ).
    left = [dist]
    for x in advances:
        left.append(left[-1] - x)
    for delta in {tol, 4 * tol, dist / 2, dist / 8}:
        if delta < tol:
            continue
        eps = float(liveness.ranking_epsilon(A, B, b, T, v_max, delta))
        for before, after, x in zip(left, left[1:], advances, strict=False):
            if before > delta and after > delta * (1 + 1e-9):
                assert x >= eps * (1 - 1e-9), (delta, before, after, x, eps)


@settings(max_examples=200, deadline=None)
@given(om_frac=st.floats(0.0, 1.0), d=st.floats(1e-4, 2.0), A=st.floats(0.5, 20.0),
       B=st.floats(0.5, 20.0), T=st.sampled_from([0.001, 0.004, 0.01]), v_max=st.floats(0.2, 5.0))
def test_float_controller_meets_the_ranking_choice_hypotheses(
        om_frac: float, d: float, A: float, B: float, T: float, v_max: float) -> None:
    # The obligation models the choice as: brake only when the robust zero guard fails, else
    # an exact-guard a ∈ [0, min(A, (v_max−ω)/T)] at least half any admissible witness w.
    om = min(v_max, om_frac * (2 * B * d) ** 0.5)
    limits = JointLimits(A=A, B=B, v_max=v_max, tol=1e-4)
    a = towards_accel(0.0, om, d, limits, T, "max-admissible")
    F = Fraction
    x0, v0, xf = F(0), F(om), F(d)
    if a < 0:
        assert not model.guard_holds_robustly(0.0, om, d, 0.0, B, T) or \
            not model.accel_guard(0.0, om, d, 0.0, B, T)
        return
    assert a <= A and a * T <= v_max - om + 1e-15
    assert model.accel_guard(x0, v0, xf, F(a), F(B), F(T))
    w = liveness.ranking_witness(F(A), F(B), F(T), F(v_max), F(1e-4))
    # Just above twice the choice must be inadmissible (else the choice was not near-maximal).
    for cand in (w, w / 3, 2 * F(a) * F(1_000_001, 1_000_000) + F(1, 10**12)):
        if cand * F(T) <= F(v_max) - F(om) and cand <= F(A) and model.accel_guard(
                x0, v0, xf, cand, F(B), F(T)):
            assert 2 * F(a) >= cand


def test_ranking_epsilon_is_the_minimum_of_its_terms() -> None:
    A, B, b, T, v_max, tol = (Fraction(x) for x in (10, 8, 10, "0.004", 2, "1e-4"))
    eps = liveness.ranking_epsilon(A, B, b, T, v_max, tol)
    w = min(A, B, v_max / (2 * T), tol / (4 * T * T))
    v0 = min(tol / (4 * T), B * T)
    assert eps == min(min(tol / 8, 8 * B * T * T, v_max * T / 2), w * T * T / 4,
                      b * T * T / 2, v0 * v0 / (2 * b))
    assert eps > 0
    assert liveness.cycles_bound_single(1.0, 10, 8, 10, 0.004, 2, 1e-4) == math.ceil(
        (Fraction(1) - Fraction(1e-4)) / liveness.ranking_epsilon(
            *(Fraction(x) for x in (10, 8, 10, 0.004, 2, 1e-4))))
    assert liveness.cycles_bound(1e-5, 10, 8, 10, 0.004, 2, 1e-4) == 0
    # The phased bound: one phase per halving of the threshold, each ⌈length/ε(threshold)⌉.
    phased = liveness.cycles_bound(0.4e-3, 10, 8, 10, 0.004, 2, 1e-4)
    fA, fB, fb, fT, fv = (Fraction(x) for x in (10, 8, 10, 0.004, 2))
    d0, tol_f = Fraction(0.4e-3), Fraction(1e-4)
    assert phased == sum(math.ceil((hi - lo) / liveness.ranking_epsilon(fA, fB, fb, fT, fv, lo))
                         for hi, lo in ((d0, d0 / 2), (d0 / 2, tol_f)))
