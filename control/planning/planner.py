"""Front door of the planner: PDDL files in, a validated plan and search statistics out."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from control.planning.ground import ground
from control.planning.heuristics import HEURISTICS, HeuristicName, make_heuristic
from control.planning.pddl import Domain, Problem, parse_domain, parse_problem
from control.planning.search import (
    SEARCHES,
    SearchName,
    SearchResult,
    astar,
    backward,
    breadth_first,
    greedy,
    lazy_greedy,
)
from control.planning.strips import StripsTask
from control.planning.validate import validate_plan
from hri.core.errors import ConfigError, choices


@dataclass(frozen=True)
class PlanResult:
    """A validated plan (None when none was found) with the search statistics.

    seconds: wall time of parsing, grounding and search [s], measured by the injected clock.
    """

    plan: tuple[str, ...] | None
    status: str
    search: SearchName
    heuristic: HeuristicName
    expanded: int
    generated: int
    evaluated: int
    facts: int
    operators: int
    seconds: float

    @property
    def length(self) -> int | None:
        """Number of actions of the plan, None if unsolved."""
        return None if self.plan is None else len(self.plan)


def run_search(task: StripsTask, search: SearchName, heuristic: HeuristicName,
               should_stop: Callable[[], bool]) -> SearchResult:
    """Dispatch to one search algorithm (backward and bfs ignore the heuristic)."""
    if search not in SEARCHES:
        raise ConfigError(f"unknown search {search!r}; accepted: {choices(SEARCHES)}")
    if heuristic not in HEURISTICS:
        raise ConfigError(f"unknown heuristic {heuristic!r}; accepted: {choices(HEURISTICS)}")
    if search == "backward":
        return backward(task, should_stop)
    if search == "bfs":
        return breadth_first(task, should_stop)
    h = make_heuristic(heuristic, task)
    if search == "astar":
        return astar(task, h, should_stop)
    if search == "lazy":
        return lazy_greedy(task, h, should_stop)
    return greedy(task, h, should_stop)


def solve(domain: Domain, problem: Problem, search: SearchName, heuristic: HeuristicName,
          now_s: Callable[[], float], time_limit_s: float | None = None) -> PlanResult:
    """Ground, search and validate; the plan is replayed on the lifted domain before return."""
    start = now_s()
    task = ground(domain, problem)

    def should_stop() -> bool:
        return time_limit_s is not None and now_s() - start > time_limit_s

    result = run_search(task, search, heuristic, should_stop)
    # Report what guided the search: regression uses static h_add costs, bfs none.
    used: HeuristicName = heuristic
    if search == "backward":
        used = "hadd"
    elif search == "bfs":
        used = "blind"
    plan = None
    if result.plan is not None:
        plan = tuple(task.operators[o].name for o in result.plan)
        validate_plan(domain, problem, plan)
    return PlanResult(plan, result.status, search, used, result.expanded,
                      result.generated, result.evaluated, len(task.facts),
                      len(task.operators), now_s() - start)


def solve_files(domain_path: Path | str, problem_path: Path | str, search: SearchName,
                heuristic: HeuristicName, now_s: Callable[[], float],
                time_limit_s: float | None = None) -> PlanResult:
    """Parse the two PDDL files and solve; parsing time counts in `seconds`."""
    start = now_s()
    domain = parse_domain(domain_path)
    problem = parse_problem(problem_path, domain)
    r = solve(domain, problem, search, heuristic, now_s, time_limit_s)
    return PlanResult(r.plan, r.status, r.search, r.heuristic, r.expanded, r.generated,
                      r.evaluated, r.facts, r.operators, now_s() - start)
