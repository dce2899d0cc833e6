from __future__ import annotations

import itertools
import json
import time
from collections import deque
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.planning import (
    PddlError,
    PlanInvalidError,
    ground,
    lmcut_compiled,
    make_heuristic,
    parse_domain,
    parse_problem,
    solve,
    validate_plan,
)
from control.planning.domains import BENCHMARKS
from control.planning.heuristics import INF, CompiledLMCut, LMCut
from control.planning.pddl import Atom, Domain, Problem, parse_domain_text, parse_problem_text
from control.planning.strips import StripsTask
from hri.cli.main import main

BENCH = BENCHMARKS
BLOCKS = BENCH / "ipc2000-blocks"
GRIPPER = BENCH / "ipc1998-gripper"


def load(folder: Path, task: str) -> tuple[Domain, Problem]:
    d = parse_domain(folder / "domain.pddl")
    return d, parse_problem(folder / f"{task}.pddl", d)


def lifted_successors(domain: Domain, problem: Problem,
                      state: frozenset[Atom]) -> list[tuple[str, frozenset[Atom]]]:
    """Brute force over every binding of every action: no grounding code involved."""
    out = []
    objs = [o.name for o in problem.objects]
    for a in domain.actions:
        for args in itertools.product(objs, repeat=len(a.params)):
            b = {p.name: v for p, v in zip(a.params, args, strict=True)}

            def inst(x: Atom, b: dict[str, str] = b) -> Atom:
                return Atom(x.predicate, tuple(b.get(v, v) for v in x.args))

            if all(inst(p) in state for p in a.precondition):
                new = (state - {inst(x) for x in a.delete}) | {inst(x) for x in a.add}
                out.append(("(" + " ".join((a.name, *args)) + ")", new))
    return out


def lifted_bfs_length(domain: Domain, problem: Problem) -> int:
    start = problem.init
    dist = {start: 0}
    queue = deque([start])
    while queue:
        s = queue.popleft()
        if all(g in s for g in problem.goal):
            return dist[s]
        for _, t in lifted_successors(domain, problem, s):
            if t not in dist:
                dist[t] = dist[s] + 1
                queue.append(t)
    raise AssertionError("unsolvable")


def grounded_distance(task: StripsTask, state: int) -> int:
    """Goal distance by breadth-first search on the grounded task (INF if none)."""
    dist = {state: 0}
    queue = deque([state])
    while queue:
        s = queue.popleft()
        if task.is_goal(s):
            return dist[s]
        for op in task.applicable(s):
            t = op.apply(s)
            if t not in dist:
                dist[t] = dist[s] + 1
                queue.append(t)
    return INF


def test_every_benchmark_file_parses_and_grounds_to_the_closed_form_sizes() -> None:
    domain = parse_domain(BLOCKS / "domain.pddl")
    problems = sorted(BLOCKS.glob("task*.pddl"))
    assert len(problems) == 35
    for path in problems:
        task = ground(domain, parse_problem(path, domain))
        n = len(parse_problem(path, domain).objects)
        # on (n*n, a block "on itself" is relaxed-reachable), ontable, clear, holding, handempty
        assert len(task.facts) == n * n + 3 * n + 1, path.name
        assert len(task.operators) == 2 * n * n + 2 * n, path.name
    gdomain = parse_domain(GRIPPER / "domain.pddl")
    gproblems = sorted(GRIPPER.glob("task*.pddl"))
    assert len(gproblems) == 20
    for i, path in enumerate(gproblems, start=1):
        task = ground(gdomain, parse_problem(path, gdomain))
        balls = 2 * i + 2
        # at ball room (2 rooms), carry ball gripper (2), at-robby (2), free (2); static
        # room/ball/gripper facts are compiled away.
        assert len(task.facts) == 4 * balls + 4, path.name
        assert len(task.operators) == 2 + 8 * balls, path.name


@pytest.mark.parametrize(("folder", "task"), [(BLOCKS, "task01"), (BLOCKS, "task02"),
                                              (BLOCKS, "task04"), (GRIPPER, "task01")])
def test_optimal_searches_match_an_independent_lifted_bfs(folder: Path, task: str) -> None:
    d, p = load(folder, task)
    optimum = lifted_bfs_length(d, p)
    for search, heuristic in [("astar", "lmcut"), ("astar", "hmax"), ("astar", "blind"),
                              ("bfs", "blind")]:
        r = solve(d, p, search, heuristic, time.perf_counter)  # type: ignore[arg-type]
        assert r.plan is not None
        validate_plan(d, p, r.plan)
        assert r.length == optimum, (search, heuristic)


@pytest.mark.parametrize("task", ["task05", "task07", "task09"])
def test_astar_with_incremental_lmcut_finds_plans_as_short_as_breadth_first(task: str) -> None:
    # 5-6 blocks: deep enough that most evaluations inherit cuts through several ancestors.
    d, p = load(BLOCKS, task)
    blind = solve(d, p, "bfs", "blind", time.perf_counter)
    for heuristic in ("lmcut", "hmax"):
        r = solve(d, p, "astar", heuristic, time.perf_counter)
        assert r.plan is not None and blind.plan is not None
        assert r.length == blind.length, heuristic
        assert r.expanded < blind.expanded, heuristic


@pytest.mark.parametrize("search", ["gbfs", "lazy", "backward", "astar"])
@pytest.mark.parametrize(("folder", "task"), [(BLOCKS, "task03"), (BLOCKS, "task08"),
                                              (GRIPPER, "task02")])
def test_every_search_returns_a_valid_plan(search: str, folder: Path, task: str) -> None:
    d, p = load(folder, task)
    r = solve(d, p, search, "hff", time.perf_counter)  # type: ignore[arg-type]
    assert r.status == "solved" and r.plan is not None
    validate_plan(d, p, r.plan)
    # The plan really changes the state: replaying all but the last step misses the goal.
    with pytest.raises(PlanInvalidError, match="goal"):
        validate_plan(d, p, r.plan[:-1])


def test_greedy_solves_the_largest_blocks_task() -> None:
    d, p = load(BLOCKS, "task35")
    r = solve(d, p, "lazy", "hff", time.perf_counter)
    assert r.plan is not None
    validate_plan(d, p, r.plan)


def _random_states(task: StripsTask, seed: int, n: int) -> list[int]:
    import numpy as np

    rng = np.random.default_rng(seed)
    s = task.init
    out = [s]
    for _ in range(n):
        ops = task.applicable(s)
        s = ops[int(rng.integers(len(ops)))].apply(s)
        out.append(s)
    return out


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 10_000), which=st.sampled_from(["task01", "task04", "gripper"]))
def test_heuristics_are_ordered_and_admissible_ones_never_overestimate(seed: int,
                                                                       which: str) -> None:
    folder, name = (GRIPPER, "task01") if which == "gripper" else (BLOCKS, which)
    d, p = load(folder, name)
    task = ground(d, p)
    hmax, lmcut, hadd, hff = (make_heuristic(n, task)
                              for n in ("hmax", "lmcut", "hadd", "hff"))
    exact = LMCut(task)
    exact.fast_cut = False
    for s in _random_states(task, seed, 8):
        dist = grounded_distance(task, s)
        vmax, vcut, vadd, vff = hmax(s), lmcut(s), hadd(s), hff(s)
        assert vmax <= vcut <= dist
        assert vmax <= exact(s) <= dist
        assert vmax <= vff <= vadd
        assert (vcut == 0) == (dist == 0)


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 10_000), which=st.sampled_from(["task01", "task04", "gripper"]))
def test_lmcut_successors_outside_its_cuts_keep_the_estimate_as_a_lower_bound(
        seed: int, which: str) -> None:
    # A* keys unevaluated successors with this bound, so it must never exceed the true cost.
    folder, name = (GRIPPER, "task01") if which == "gripper" else (BLOCKS, which)
    task = ground(*load(folder, name))
    lmcut = make_heuristic("lmcut", task)
    for s in _random_states(task, seed, 6):
        hs = lmcut(s)
        lowering = lmcut.lowering_ops()
        for o, op in enumerate(task.operators):
            if not op.applicable(s):
                continue
            bound = hs - 1 if lowering >> o & 1 else hs
            dist = grounded_distance(task, op.apply(s))
            assert bound <= dist, (task.describe(s), op.name)
    if which != "gripper":
        assert lmcut(task.init) > 0 and lmcut.lowering_ops() != -1


def _lmcut(task: StripsTask, impl: str, exact_cut: bool = False) -> LMCut:
    h = CompiledLMCut(task) if impl == "compiled" else LMCut(task)
    h.fast_cut = not exact_cut
    return h


def _cuts(memo: object) -> tuple[tuple[int, ...], ...]:
    if isinstance(memo, tuple):
        return memo
    import numpy as np

    assert isinstance(memo, np.ndarray)
    return lmcut_compiled.decode(memo)


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 10_000), which=st.sampled_from(["task01", "task04", "gripper"]),
       exact_cut=st.booleans())
def test_incremental_lmcut_from_a_parents_cuts_never_overestimates(seed: int, which: str,
                                                                   exact_cut: bool) -> None:
    _check_incremental_lmcut(seed, which, "python", exact_cut)


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 10_000), which=st.sampled_from(["task01", "task04", "gripper"]))
def test_compiled_incremental_lmcut_never_overestimates(seed: int, which: str) -> None:
    _check_incremental_lmcut(seed, which, "compiled", False)


def _check_incremental_lmcut(seed: int, which: str, impl: str, exact_cut: bool) -> None:
    # A* evaluates each state from its parent's cuts, and the parent itself was evaluated
    # that way: follow a random walk, each step inheriting from the previous evaluation.
    import numpy as np

    folder, name = (GRIPPER, "task01") if which == "gripper" else (BLOCKS, which)
    task = ground(*load(folder, name))
    lmcut = _lmcut(task, impl, exact_cut)
    hmax = make_heuristic("hmax", task)
    rng = np.random.default_rng(seed)
    s = task.init
    assert lmcut(s) == len(_cuts(lmcut.memo())) > 0
    memo = lmcut.memo()
    inherited_ever = False
    for _ in range(10):
        ops = [o for o, op in enumerate(task.operators) if op.applicable(s)]
        for o in ops:  # every successor from the same parent memo
            t = task.operators[o].apply(s)
            value = lmcut.evaluate_child(t, memo, o)
            assert hmax(t) <= value <= grounded_distance(task, t), (task.describe(s), o)
            assert (value == 0) == task.is_goal(t)
            assert lmcut(t) <= grounded_distance(task, t)
        o = ops[int(rng.integers(len(ops)))]
        parent_cuts = _cuts(memo)
        s = task.operators[o].apply(s)
        value = lmcut.evaluate_child(s, memo, o)
        memo = lmcut.memo()
        cuts = _cuts(memo)
        kept = [c for c in parent_cuts if o not in c]
        # The inherited landmarks are reported again, disjoint from the new ones, and the
        # lowering set is exactly their operators.
        assert value == len(cuts)
        assert cuts[:len(kept)] == tuple(kept)
        flat = [x for c in cuts for x in c]
        assert len(flat) == len(set(flat))
        assert lmcut.lowering_ops() == sum(1 << x for x in flat)
        inherited_ever |= bool(kept)
    assert inherited_ever


def test_search_uses_the_compiled_lmcut_exactly_when_numba_is_there() -> None:
    # Without numba the kernel runs uncompiled (the tests above check it either way).
    task = ground(*load(BLOCKS, "task04"))
    assert isinstance(make_heuristic("lmcut", task), CompiledLMCut) == lmcut_compiled.available()
    # Same algorithm: from scratch on the initial state both find the same estimate.
    assert CompiledLMCut(task)(task.init) == LMCut(task)(task.init)


def test_unreachable_goal_is_reported_unsolvable(tmp_path: Path) -> None:
    domain = parse_domain_text(
        "(define (domain d) (:requirements :strips)\n (:predicates (p) (q) (r))\n"
        " (:action a :parameters () :precondition (p) :effect (and (q) (not (p)))))")
    problem = parse_problem_text("(define (problem x) (:domain d) (:init (p)) (:goal (r)))",
                                 domain)
    for search in ("gbfs", "lazy", "astar", "bfs", "backward"):
        r = solve(domain, problem, search, "hff", time.perf_counter)
        assert r.plan is None and r.status == "unsolvable", search
    (tmp_path / "d.pddl").write_text(
        "(define (domain d) (:predicates (p) (q) (r)) (:action a :parameters () "
        ":precondition (p) :effect (q)))")
    (tmp_path / "p.pddl").write_text("(define (problem x) (:domain d) (:init (p)) (:goal (r)))")
    out = tmp_path / "r.json"
    assert main(["plan", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"),
                 "--json", str(out)]) == 1
    assert json.loads(out.read_text())["plan"] is None


def test_cli_prints_and_writes_the_plan(tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "plan.json"
    rc = main(["plan", str(BLOCKS / "domain.pddl"), str(BLOCKS / "task01.pddl"),
               "--search", "astar", "--json", str(out)])
    assert rc == 0
    data = json.loads(out.read_text())
    assert data["length"] == len(data["plan"]) == 6
    assert all(s.startswith("(") and s.endswith(")") for s in data["plan"])
    assert data["expanded"] > 0 and data["seconds"] > 0
    printed = capsys.readouterr().out
    assert data["plan"][0] in printed and "plan length 6" in printed
    d, p = load(BLOCKS, "task01")
    validate_plan(d, p, data["plan"])


def test_validator_names_the_failing_step() -> None:
    d, p = load(BLOCKS, "task01")
    with pytest.raises(PlanInvalidError, match=r"step 1 \(stack b a\): precondition "
                       r"\(holding b\) does not hold"):
        validate_plan(d, p, ["(stack b a)"])
    with pytest.raises(PlanInvalidError, match="unknown action 'fly'"):
        validate_plan(d, p, ["(fly a)"])
    with pytest.raises(PlanInvalidError, match="unknown object 'z'"):
        validate_plan(d, p, ["(pick-up z)"])


DOMAIN_OK = """(define (domain bw)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (clear ?x - block))
  (:action move :parameters (?x - block ?y - block)
    :precondition (and (clear ?x) (clear ?y))
    :effect (and (on ?x ?y) (not (clear ?y)))))
"""


@pytest.mark.parametrize(("text", "message"), [
    (DOMAIN_OK[:-2], r"d\.pddl:7: expected '\)' to close the '\(' opened on line 1"),
    (DOMAIN_OK + ")", r"d\.pddl:8: expected end of file after the closing '\)' of "
     r"'\(define \.\.\.', found '\)'"),
    (")" + DOMAIN_OK, r"d\.pddl:1: unbalanced '\)': no '\(' is open"),
    (DOMAIN_OK.replace(":typing", ":typing :adl"),
     r"d\.pddl:2: unsupported requirement ':adl'; accepted: ':strips', ':typing'"),
    (DOMAIN_OK.replace("(and (clear ?x) (clear ?y))", "(and (clear ?x) (not (clear ?y)))"),
     r"d\.pddl:6: expected a positive atom in the precondition of 'move', found '\(not"),
    (DOMAIN_OK.replace("(on ?x ?y) (not", "(onn ?x ?y) (not"),
     r"d\.pddl:7: undeclared predicate 'onn' in action 'move'; declared: 'clear', 'on'"),
    (DOMAIN_OK.replace("(clear ?x) (clear ?y))", "(clear ?x ?y) (clear ?y))"),
     r"d\.pddl:6: predicate 'clear' takes 1 arguments, found 2 in \(clear \?x \?y\)"),
    (DOMAIN_OK.replace("(clear ?x) (clear ?y))", "(clear ?z) (clear ?y))"),
     r"d\.pddl:6: unknown variable '\?z' in \(clear \?z\)"),
    (DOMAIN_OK.replace("(:types block)", "(:functions (f))"),
     r"d\.pddl:3: unsupported domain section ':functions'"),
    (DOMAIN_OK.replace("?y - block)\n", "?y - box)\n", 1),
     r"d\.pddl:5: unknown type 'box' of parameter \?y in action 'move'"),
])
def test_malformed_domains_name_file_line_and_expectation(tmp_path: Path, text: str,
                                                          message: str) -> None:
    path = tmp_path / "d.pddl"
    path.write_text(text)
    with pytest.raises(PddlError, match=message):
        parse_domain(path)


@pytest.mark.parametrize(("text", "message"), [
    ("(define (problem p) (:domain bw) (:objects a b - block)\n (:init (clear a) (clear c))\n"
     " (:goal (on a b)))", r"p\.pddl:2: unknown object 'c' in \(clear c\) in ':init'"),
    ("(define (problem p) (:domain other) (:objects a - block) (:init) (:goal (clear a)))",
     r"p\.pddl:1: problem is for domain 'other' but the domain file defines 'bw'"),
    ("(define (problem p) (:domain bw) (:objects a - block) (:init))",
     r"p\.pddl:1: expected a '\(:goal \.\.\.\)' section, found none"),
    ("(define (problem p) (:domain bw) (:objects a - block) (:init)\n"
     " (:goal (or (clear a) (clear a))))", r"p\.pddl:2: expected an atom in the goal, found "
     r"'\(or \.\.\.' \(only conjunctions"),
    ("(define (problem p) (:domain bw)\n (:objects a - ) (:init) (:goal (clear a)))",
     r"p\.pddl:2: expected a type name after '-' in ':objects'"),
])
def test_malformed_problems_name_file_line_and_expectation(tmp_path: Path, text: str,
                                                           message: str) -> None:
    domain = parse_domain_text(DOMAIN_OK, "d.pddl")
    path = tmp_path / "p.pddl"
    path.write_text(text)
    with pytest.raises(PddlError, match=message):
        parse_problem(path, domain)


def test_pddl_is_case_insensitive_and_comments_are_ignored() -> None:
    domain = parse_domain_text(DOMAIN_OK.upper().replace("(:ACTION", "; a comment\n(:ACTION"))
    problem = parse_problem_text("(DEFINE (PROBLEM P) (:DOMAIN BW) (:OBJECTS A B - BLOCK)\n"
                                 "(:INIT (CLEAR A) (CLEAR B)) (:GOAL (ON A B)))", domain)
    r = solve(domain, problem, "astar", "lmcut", time.perf_counter)
    assert r.plan == ("(move a b)",)


def test_bench_runs_ours_and_the_optimal_column_on_one_task() -> None:
    import argparse

    from hri.evaluation.bench import planner as bench

    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    args = parser.parse_args(["--tasks", "blocks/task01", "--no-pyperplan",
                              "--benchmarks", str(BENCH), "--limit-s", "30"])
    result = bench.run(args)
    (row,) = result["tasks"]
    assert row["task"] == "blocks/task01" and row["blocks"] == 4
    assert row["ours"]["solved"] and row["ours"]["valid"]
    d, p = load(BLOCKS, "task01")
    assert row["optimal"]["plan_length"] == lifted_bfs_length(d, p)
    assert result["speedup_on_common"] is None
