"""`hri plan DOMAIN PROBLEM`: solve a PDDL task and print the validated plan and statistics.

With `--execute` (blocks world) the plan is also run by the simulated arm in the MuJoCo blocks
cell and the final simulated block configuration is checked against the goal.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri plan`."""
    from control.planning.heuristics import HEURISTICS
    from control.planning.search import SEARCHES

    parser = subparsers.add_parser(
        "plan", help="solve a PDDL (STRIPS + typing) task",
        description="Parse, ground and search a PDDL task; the plan is validated by replaying "
        "it on the domain. Exit status 1 when no plan is found.",
    )
    parser.add_argument("domain", type=Path, help="PDDL domain file")
    parser.add_argument("problem", type=Path, help="PDDL problem file")
    parser.add_argument("--search", choices=SEARCHES, default="lazy",
                        help="lazy: lazy greedy with helpful actions, the fastest satisficing "
                        "search (default); gbfs: eager greedy best-first; astar: A* (optimal "
                        "with hmax/lmcut/blind); bfs: breadth-first; backward: greedy "
                        "regression search")
    parser.add_argument("--heuristic", choices=HEURISTICS, default=None,
                        help="default: hff, or lmcut with --search astar")
    parser.add_argument("--time-limit-s", type=float, default=None,
                        help="give up after this many seconds")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="also write the result as JSON")
    parser.add_argument("--execute", action="store_true",
                        help="blocks world: run the plan on the simulated Panda (suction tool) "
                        "under the time-triggered controller and check the final simulated "
                        "configuration against the goal; exit status 1 when it is not met")
    parser.set_defaults(func=run)


def result_json(result: Any) -> dict[str, Any]:
    """JSON-ready form of a PlanResult."""
    return {
        "plan": list(result.plan) if result.plan is not None else None,
        "length": result.length,
        "status": result.status,
        "search": result.search,
        "heuristic": result.heuristic,
        "expanded": result.expanded,
        "generated": result.generated,
        "evaluated": result.evaluated,
        "facts": result.facts,
        "operators": result.operators,
        "seconds": result.seconds,
    }


def run(args: argparse.Namespace) -> int:
    """Solve and print; returns 0 with a plan, 1 without."""
    import time

    from control.planning import HeuristicName, solve_files

    heuristic: HeuristicName = args.heuristic or ("lmcut" if args.search == "astar" else "hff")
    result = solve_files(args.domain, args.problem, args.search, heuristic, time.perf_counter,
                         args.time_limit_s)
    if result.plan is not None:
        for step in result.plan:
            print(step)
        print(f"; plan length {result.length} (validated)")
    else:
        reason = "time limit reached" if result.status == "stopped" else "task is unsolvable"
        print(f"; no plan found: {reason}")
    print(f"; search {result.search}, heuristic {result.heuristic}: expanded {result.expanded}, "
          f"generated {result.generated}, evaluated {result.evaluated}, facts {result.facts}, "
          f"operators {result.operators}, {result.seconds:.3f} s")
    out = result_json(result)
    status = 0 if result.plan is not None else 1
    if args.execute and result.plan is not None:
        report = _execute(args, result.plan)
        out["execution"] = report.as_dict()
        status = 0 if report.goal_met else 1
    if args.json is not None:
        args.json.write_text(json.dumps(out, indent=2) + "\n")
    return status


def _execute(args: argparse.Namespace, plan: Any) -> Any:
    """Run the plan in the blocks cell, printing each move and the final check."""
    import time

    from control.planning import parse_domain, parse_problem
    from control.tasks.execute import MoveStatus, execute_plan

    problem = parse_problem(args.problem, parse_domain(args.domain))

    def show(m: MoveStatus) -> None:
        print(f"; {'ok  ' if m.ok else 'FAIL'} {m.step:<16} {m.kind} {m.block}: {m.detail} "
              f"({m.sim_seconds:.2f} s simulated)", flush=True)

    report = execute_plan(problem, plan, now_s=time.perf_counter, progress=show)
    for p in report.problems:
        print(f"; simulator: {p}")
    verdict = "goal met" if report.goal_met else "goal NOT met: " + " ".join(report.unmet)
    print(f"; executed {len(report.moves)} moves in {report.reaches} reaches, "
          f"{report.cycles} control cycles: {report.sim_seconds:.2f} s simulated, "
          f"{report.wall_seconds:.2f} s wall; final simulated configuration: {verdict}")
    return report
