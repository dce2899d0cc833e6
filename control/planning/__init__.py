"""Task planning: PDDL (STRIPS + typing) parsing, grounding, heuristic search, plan checks."""

from __future__ import annotations

from control.planning.ground import ground
from control.planning.heuristics import HEURISTICS, HeuristicName, make_heuristic
from control.planning.moves import BlockLayout, Configuration, Move, moves_from_plan
from control.planning.pddl import Domain, PddlError, Problem, parse_domain, parse_problem
from control.planning.planner import PlanResult, solve, solve_files
from control.planning.search import SEARCHES, SearchName
from control.planning.strips import Operator, StripsTask
from control.planning.validate import PlanInvalidError, validate_plan

__all__ = [
    "BlockLayout",
    "Configuration",
    "Move",
    "moves_from_plan",
    "HEURISTICS",
    "SEARCHES",
    "Domain",
    "HeuristicName",
    "Operator",
    "PddlError",
    "PlanInvalidError",
    "PlanResult",
    "Problem",
    "SearchName",
    "StripsTask",
    "ground",
    "make_heuristic",
    "parse_domain",
    "parse_problem",
    "solve",
    "solve_files",
    "validate_plan",
]
