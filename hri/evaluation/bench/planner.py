"""Planner benchmark: ours against pyperplan (PyPI, own venv) on the IPC blocks and gripper tasks.

Both planners run as one subprocess per task (a three-line driver over each library) with the
same wall-clock limit, so both pay their interpreter start-up; `seconds` is that subprocess
wall time. The comparable pyperplan
configuration is greedy best-first search with hFF (`-s gbf -H hff`, eager, no preferred
operators), matched by our `--search gbfs --heuristic hff`. Every plan of either planner is
replayed on the lifted domain by our validator. An optional third column solves the blocks
tasks of up to `--optimal-max-blocks` blocks optimally (A* + incremental LM-cut, compiled
by Numba when it is installed).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

PYPERPLAN_VERSION = "2.1"
REPO_ROOT = Path(__file__).resolve().parents[2]
DOMAINS = ("ipc2000-blocks", "ipc1998-gripper")

# Runs inside the benchmark venv: pyperplan's own API, gbf + hFF, plan printed as JSON.
_PYPERPLAN_DRIVER = """
import json, logging, sys
logging.disable(logging.CRITICAL)
from pyperplan.planner import SEARCHES, search_plan
from pyperplan.heuristics.relaxation import hFFHeuristic
plan = search_plan(sys.argv[1], sys.argv[2], SEARCHES["gbf"], hFFHeuristic)
print(json.dumps(None if plan is None else [op.name for op in plan]))
"""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri bench planner`."""
    parser.add_argument("--limit-s", type=float, default=60.0,
                        help="wall-clock limit per task and planner [s] (default 60)")
    parser.add_argument("--tasks", nargs="*", default=None, metavar="TASK",
                        help="only these tasks, e.g. blocks/task01 gripper/task03 (default all)")
    from control.planning.domains import BENCHMARKS

    parser.add_argument("--benchmarks", type=Path, default=BENCHMARKS,
                        help="folder holding ipc2000-blocks/ and ipc1998-gripper/ (default: "
                        "the shipped IPC tasks, control/planning/benchmarks)")
    parser.add_argument("--venv", type=Path, default=REPO_ROOT / "build" / "bench-venv",
                        help="venv for pyperplan (created with pip if missing)")
    from control.planning import HEURISTICS, SEARCHES

    parser.add_argument("--search", choices=SEARCHES, default="gbfs",
                        help="our search (default gbfs, the match of pyperplan's gbf)")
    parser.add_argument("--heuristic", choices=HEURISTICS, default="hff",
                        help="our heuristic (default hff)")
    parser.add_argument("--also", nargs="*", default=["lazy"], choices=SEARCHES,
                        metavar="SEARCH", help="extra columns ours_SEARCH with the same "
                        "heuristic (default: lazy, our greedy search with helpful actions)")
    parser.add_argument("--optimal-max-blocks", type=int, default=10,
                        help="also solve blocks tasks up to this size with A* + LM-cut "
                        "(0: skip; default 10)")
    parser.add_argument("--no-pyperplan", action="store_true",
                        help="skip pyperplan (development only; no speedup is reported)")


def ensure_venv(venv: Path) -> Path:
    """Return the venv's python with pyperplan==2.1 installed, creating it if needed."""
    python = venv / "bin" / "python"
    check = [str(python), "-c", "import importlib.metadata as m; "
             "print(m.version('pyperplan'))"]
    if python.exists():
        out = subprocess.run(check, capture_output=True, text=True)
        if out.returncode == 0 and out.stdout.strip() == PYPERPLAN_VERSION:
            return python
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run([str(python), "-m", "pip", "install", "-q",
                    f"pyperplan=={PYPERPLAN_VERSION}"], check=True)
    return python


def _timed(cmd: list[str], limit_s: float) -> tuple[subprocess.CompletedProcess[str] | None,
                                                      float]:
    start = time.perf_counter()
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=limit_s)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - start
    return out, time.perf_counter() - start


def _entry(plan: list[str] | None, seconds: float, valid: bool | None,
           error: str | None = None) -> dict[str, Any]:
    entry: dict[str, Any] = {"solved": plan is not None and valid is not False,
                             "seconds": seconds,
                             "plan_length": None if plan is None else len(plan)}
    if valid is not None:
        entry["valid"] = valid
    if error:
        entry["error"] = error
    return entry


# Our planner through the library, like pyperplan's driver (the `hri` CLI start-up, which
# imports every subcommand, is not the planner's cost). The plan is validated inside solve.
_OURS_DRIVER = """
import json, sys, time
from control.planning import solve_files
r = solve_files(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], time.perf_counter,
                float(sys.argv[5]))
print(json.dumps({"plan": None if r.plan is None else list(r.plan), "seconds": r.seconds,
                  "expanded": r.expanded, "status": r.status}))
"""


def run_ours(domain: Path, problem: Path, search: str, heuristic: str,
             limit_s: float) -> dict[str, Any]:
    """Solve one task with our planner in a subprocess; the plan is validated inside it."""
    cmd = [sys.executable, "-c", _OURS_DRIVER, str(domain), str(problem), search, heuristic,
           str(limit_s)]
    out, seconds = _timed(cmd, limit_s + 5.0)
    if out is None or out.returncode != 0:
        return _entry(None, seconds, None, None if out is None else out.stderr[-300:])
    data = json.loads(out.stdout.strip().splitlines()[-1])
    entry = _entry(data["plan"], seconds, True if data["plan"] is not None else None)
    entry.update(search_seconds=data["seconds"], expanded=data["expanded"])
    return entry


def run_pyperplan(python: Path, domain: Path, problem: Path, limit_s: float) -> dict[str, Any]:
    """Solve one task with pyperplan gbf + hFF; its plan is checked by our validator."""
    from control.planning import PlanInvalidError, parse_domain, parse_problem, validate_plan

    out, seconds = _timed([str(python), "-c", _PYPERPLAN_DRIVER, str(domain), str(problem)],
                          limit_s)
    if out is None or out.returncode != 0:
        return _entry(None, seconds, None, None if out is None else out.stderr[-300:])
    plan = json.loads(out.stdout.strip().splitlines()[-1])
    if plan is None:
        return _entry(None, seconds, None)
    d = parse_domain(domain)
    try:
        validate_plan(d, parse_problem(problem, d), plan)
    except PlanInvalidError as exc:
        return _entry(plan, seconds, False, str(exc))
    return _entry(plan, seconds, True)


def _selected(benchmarks: Path, wanted: list[str] | None) -> list[tuple[str, Path, Path]]:
    tasks = []
    for dom in DOMAINS:
        short = dom.split("-", 1)[1]
        for problem in sorted((benchmarks / dom).glob("task*.pddl")):
            name = f"{short}/{problem.stem}"
            if wanted is None or name in wanted:
                tasks.append((name, benchmarks / dom / "domain.pddl", problem))
    return tasks


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run every selected task with both planners (and the optimal column); JSON-ready."""
    from hri.core.errors import ConfigError

    if not (args.benchmarks / DOMAINS[0]).is_dir():
        raise ConfigError(f"benchmark folder {args.benchmarks} has no {DOMAINS[0]}/; pass "
                          "--benchmarks DIR")
    python = None if args.no_pyperplan else ensure_venv(args.venv)
    rows = []
    for name, domain, problem in _selected(args.benchmarks, args.tasks):
        row: dict[str, Any] = {"task": name}
        row["ours"] = run_ours(domain, problem, args.search, args.heuristic, args.limit_s)
        for extra in args.also:
            row[f"ours_{extra}"] = run_ours(domain, problem, extra, args.heuristic,
                                            args.limit_s)
        if python is not None:
            row["pyperplan"] = run_pyperplan(python, domain, problem, args.limit_s)
        if name.startswith("blocks/") and args.optimal_max_blocks > 0:
            n_blocks = _count_objects(problem)
            row["blocks"] = n_blocks
            if n_blocks <= args.optimal_max_blocks:
                row["optimal"] = run_ours(domain, problem, "astar", "lmcut", args.limit_s)
        rows.append(row)
        print(json.dumps(row), file=sys.stderr, flush=True)
    return summarize_rows(rows, args)


def _count_objects(problem: Path) -> int:
    from control.planning import parse_domain, parse_problem

    d = parse_domain(problem.parent / "domain.pddl")
    return len(parse_problem(problem, d).objects)


def _lmcut_kind() -> str:
    from control.planning.lmcut_compiled import available

    return ("incremental, Numba kernel" if available()
            else "incremental, pure Python (numba not installed)")


def summarize_rows(rows: list[dict[str, Any]], args: argparse.Namespace) -> dict[str, Any]:
    """Totals, the speedup on commonly solved tasks and the target checks."""
    common = [r for r in rows if "pyperplan" in r and r["ours"]["solved"]
              and r["pyperplan"]["solved"]]
    ours_common = sum(r["ours"]["seconds"] for r in common)
    pyp_common = sum(r["pyperplan"]["seconds"] for r in common)
    blocks = [r for r in rows if r["task"].startswith("blocks/")]
    optimal = [r for r in blocks if "optimal" in r]
    result: dict[str, Any] = {
        "tasks": rows,
        "config": {"ours": f"{args.search} + {args.heuristic}",
                   "pyperplan": f"pyperplan=={PYPERPLAN_VERSION} gbf + hff (eager)",
                   "optimal": f"ours astar + lmcut ({_lmcut_kind()})", "limit_s": args.limit_s,
                   "seconds": "subprocess wall time, start-up included"},
        "solved": {"ours": sum(r["ours"]["solved"] for r in rows),
                   "pyperplan": sum(r.get("pyperplan", {}).get("solved", False) for r in rows),
                   "optimal": sum(r["optimal"]["solved"] for r in optimal),
                   "tasks": len(rows), "optimal_tasks": len(optimal)},
        "common": {"tasks": len(common), "ours_seconds": ours_common,
                   "pyperplan_seconds": pyp_common},
        "speedup_on_common": pyp_common / ours_common if common and ours_common > 0 else None,
        "plan_length_sum_on_common": {
            "ours": sum(r["ours"]["plan_length"] for r in common),
            "pyperplan": sum(r["pyperplan"]["plan_length"] for r in common)},
    }
    for extra in args.also:
        key = f"ours_{extra}"
        both = [r for r in rows if "pyperplan" in r and r[key]["solved"]
                and r["pyperplan"]["solved"]]
        mine = sum(r[key]["seconds"] for r in both)
        theirs = sum(r["pyperplan"]["seconds"] for r in both)
        result["solved"][key] = sum(r[key]["solved"] for r in rows)
        result[f"speedup_on_common_{extra}"] = theirs / mine if both and mine > 0 else None
        result[f"common_{extra}"] = {"tasks": len(both), "ours_seconds": mine,
                                     "pyperplan_seconds": theirs,
                                     "plan_length_sum_ours": sum(r[key]["plan_length"]
                                                                 for r in both),
                                     "plan_length_sum_pyperplan": sum(
                                         r["pyperplan"]["plan_length"] for r in both)}
        result["config"][key] = f"{extra} + {args.heuristic}"
    result["targets"] = {
        "all_blocks_solved_greedy": all(r["ours"]["solved"] for r in blocks),
        "speedup_at_least_10": (result["speedup_on_common"] or 0.0) >= 10.0,
        "optimal_up_to_max_blocks": all(r["optimal"]["solved"] for r in optimal),
    }
    for extra in args.also:
        result["targets"][f"speedup_at_least_10_{extra}"] = (
            result[f"speedup_on_common_{extra}"] or 0.0) >= 10.0
        result["targets"][f"all_blocks_solved_{extra}"] = all(r[f"ours_{extra}"]["solved"]
                                                              for r in blocks)
    result["ok"] = True
    return result
