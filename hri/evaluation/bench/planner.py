"""Planner benchmark: ours against pyperplan and Fast Downward on the IPC blocks and gripper tasks.

Every planner runs as one subprocess per task (a three-line driver over each library, Fast
Downward's own driver) with the same wall-clock limit, so each pays its interpreter start-up;
`seconds` is that subprocess wall time. The comparable pyperplan configuration is greedy
best-first search with hFF (`-s gbf -H hff`, eager, no preferred operators), matched by our
`--search gbfs --heuristic hff`; Fast Downward's lama-first (lazy greedy, hFF and landmarks,
preferred operators; `up-fast-downward`, optional) is the second anchor, the state of the art
that `hri plan`'s default (lazy greedy + hFF + helpful actions) is measured against. Ratios are
taken on the tasks both planners of a pair solve. Every plan of every planner is replayed on
the lifted domain by our validator. `--random-blocks` adds uniformly random blocks tasks larger
than the IPC ones. An optional column solves the blocks tasks of up to `--optimal-max-blocks`
blocks optimally (A* + incremental LM-cut, compiled by Numba when it is installed).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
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
    parser.add_argument("--no-fast-downward", action="store_true",
                        help="skip Fast Downward even when up-fast-downward is installed")
    parser.add_argument("--random-blocks", type=_int_list, default=[], metavar="N,N",
                        help="also uniformly random blocks tasks of these sizes, e.g. 24,27")
    parser.add_argument("--random-seeds", type=_int_list, default=[0, 1, 2], metavar="S,S",
                        help="seeds of the random blocks tasks (default 0,1,2)")


def _int_list(text: str) -> list[int]:
    try:
        return [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}"
                                         ) from None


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


def run_fast_downward(driver: Path, domain: Path, problem: Path,
                      limit_s: float) -> dict[str, Any]:
    """Solve one task with Fast Downward lama-first; its plan is checked by our validator."""
    from control.planning import PlanInvalidError, parse_domain, parse_problem, validate_plan
    from hri.evaluation.bench import fast_downward

    out = fast_downward.solve(driver, domain, problem, limit_s)
    plan = out["plan"]
    if plan is None:
        entry = _entry(None, out["seconds"], None, out["error"])
    else:
        d = parse_domain(domain)
        try:
            validate_plan(d, parse_problem(problem, d), plan)
            entry = _entry(plan, out["seconds"], True)
        except PlanInvalidError as exc:
            entry = _entry(plan, out["seconds"], False, str(exc))
    entry["search_seconds"] = out["search_seconds"]
    return entry


def _selected(benchmarks: Path, wanted: list[str] | None, random_dir: Path | None,
              sizes: list[int], seeds: list[int]) -> list[tuple[str, Path, Path]]:
    from hri.evaluation.bench.random_blocks import problem_text

    tasks = []
    for dom in DOMAINS:
        short = dom.split("-", 1)[1]
        for problem in sorted((benchmarks / dom).glob("task*.pddl")):
            name = f"{short}/{problem.stem}"
            if wanted is None or name in wanted:
                tasks.append((name, benchmarks / dom / "domain.pddl", problem))
    if random_dir is not None:
        for n in sizes:
            for seed in seeds:
                name = f"random/blocks{n}-seed{seed}"
                if wanted is None or name in wanted:
                    problem = random_dir / f"blocks{n}-seed{seed}.pddl"
                    problem.write_text(problem_text(n, seed))
                    tasks.append((name, benchmarks / DOMAINS[0] / "domain.pddl", problem))
    return tasks


def _is_blocks(name: str) -> bool:
    return name.startswith(("blocks/", "random/blocks"))


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run every selected task with both planners (and the optimal column); JSON-ready."""
    from hri.core.errors import ConfigError

    if not (args.benchmarks / DOMAINS[0]).is_dir():
        raise ConfigError(f"benchmark folder {args.benchmarks} has no {DOMAINS[0]}/; pass "
                          "--benchmarks DIR")
    from hri.evaluation.bench import fast_downward

    python = None if args.no_pyperplan else ensure_venv(args.venv)
    driver = None if args.no_fast_downward else fast_downward.locate()
    if driver is None and not args.no_fast_downward:
        print(f"hri bench planner: Fast Downward is not installed (pip install "
              f"{fast_downward.PACKAGE}, or the optional group planner-bench); its column is "
              "left out", file=sys.stderr, flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="hri-random-blocks-") as random_dir:
        tasks = _selected(args.benchmarks, args.tasks, Path(random_dir), args.random_blocks,
                          args.random_seeds)
        for name, domain, problem in tasks:
            row: dict[str, Any] = {"task": name}
            row["ours"] = run_ours(domain, problem, args.search, args.heuristic, args.limit_s)
            for extra in args.also:
                row[f"ours_{extra}"] = run_ours(domain, problem, extra, args.heuristic,
                                                args.limit_s)
            if python is not None:
                row["pyperplan"] = run_pyperplan(python, domain, problem, args.limit_s)
            if driver is not None:
                row["fast_downward"] = run_fast_downward(driver, domain, problem,
                                                         args.limit_s)
            if _is_blocks(name):
                n_blocks = _count_objects(domain, problem)
                row["blocks"] = n_blocks
                if 0 < n_blocks <= args.optimal_max_blocks:
                    row["optimal"] = run_ours(domain, problem, "astar", "lmcut", args.limit_s)
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
    result = summarize_rows(rows, args)
    result["config"]["fast_downward"] = (
        f"{fast_downward.PACKAGE} --alias {fast_downward.ALIAS}" if driver is not None
        else "skipped (--no-fast-downward)" if args.no_fast_downward
        else f"not installed (pip install {fast_downward.PACKAGE})")
    if args.random_blocks:
        result["config"]["random_blocks"] = {
            "sizes": args.random_blocks, "seeds": args.random_seeds,
            "generator": "uniform random initial and goal states "
                         "(hri.evaluation.bench.random_blocks)"}
    return result


def pair_ratio(rows: list[dict[str, Any]], ours: str, anchor: str) -> dict[str, Any] | None:
    """Time and plan-length totals of two columns on the tasks both solve; None if absent.

    speedup: anchor seconds / ours seconds (> 1: ours faster).
    """
    both = [r for r in rows if ours in r and anchor in r and r[ours]["solved"]
            and r[anchor]["solved"]]
    if not any(anchor in r for r in rows):
        return None
    mine = sum(r[ours]["seconds"] for r in both)
    theirs = sum(r[anchor]["seconds"] for r in both)
    return {"tasks": len(both), "tasks_solved_only_by_ours":
            sum(r[ours]["solved"] and not r[anchor]["solved"] for r in rows if anchor in r),
            "tasks_solved_only_by_anchor":
            sum(r[anchor]["solved"] and not r[ours]["solved"] for r in rows if anchor in r),
            "ours_seconds": mine, "anchor_seconds": theirs,
            "speedup": theirs / mine if both and mine > 0 else None,
            "plan_length_sum_ours": sum(r[ours]["plan_length"] for r in both),
            "plan_length_sum_anchor": sum(r[anchor]["plan_length"] for r in both)}


def _count_objects(domain: Path, problem: Path) -> int:
    from control.planning import parse_domain, parse_problem

    d = parse_domain(domain)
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
    blocks = [r for r in rows if _is_blocks(r["task"])]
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
    columns = ["ours", *(f"ours_{extra}" for extra in args.also)]
    result["solved"]["fast_downward"] = sum(r.get("fast_downward", {}).get("solved", False)
                                            for r in rows)
    result["vs_fast_downward"] = {c: pair_ratio(rows, c, "fast_downward") for c in columns}
    result["vs_pyperplan"] = {c: pair_ratio(rows, c, "pyperplan") for c in columns}
    result["ok"] = True
    return result
