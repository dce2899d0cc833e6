from __future__ import annotations

import argparse
import collections
import json
import time
from pathlib import Path

import numpy as np
import pytest

from control.planning import parse_domain, solve, validate_plan
from control.planning.domains import BENCHMARKS
from control.planning.pddl import parse_problem_text
from hri.cli.main import main
from hri.evaluation.bench import fast_downward
from hri.evaluation.bench import planner as bench
from hri.evaluation.bench.random_blocks import lah, problem_text, random_state

DOMAIN = BENCHMARKS / "ipc2000-blocks" / "domain.pddl"
needs_fd = pytest.mark.skipif(fast_downward.locate() is None,
                              reason="up-fast-downward not installed (tools/setup.sh)")


def test_lah_numbers_count_blocks_world_states() -> None:
    # 1, 3, 13, 73, 501 states of 1..5 blocks (Slaney and Thiébaux).
    assert [sum(lah(n, k) for k in range(1, n + 1)) for n in range(1, 6)] == [1, 3, 13, 73, 501]


def test_random_states_are_uniform_over_the_13_states_of_three_blocks() -> None:
    rng = np.random.default_rng(7)
    counts = collections.Counter(
        frozenset(tuple(t) for t in random_state(["a", "b", "c"], rng)) for _ in range(13000))
    assert len(counts) == 13
    # 1000 expected each; 5 binomial standard deviations is about 150.
    assert all(850 < c < 1150 for c in counts.values()), counts


def test_random_task_is_a_valid_blocks_task_with_every_block_once() -> None:
    domain = parse_domain(DOMAIN)
    problem = parse_problem_text(problem_text(12, 3), domain)
    assert len(problem.objects) == 12
    assert problem_text(12, 3) == problem_text(12, 3) != problem_text(12, 4)
    on = [a for a in problem.init if a.predicate == "on"]
    table = [a for a in problem.init if a.predicate == "ontable"]
    assert len(on) + len(table) == 12  # each block stands on exactly one thing
    r = solve(domain, problem, "lazy", "hff", time.perf_counter, 30.0)
    assert r.plan is not None
    validate_plan(domain, problem, r.plan)


def test_hri_plan_defaults_to_lazy_greedy_and_solves_24_random_blocks(tmp_path: Path) -> None:
    # Eager greedy search ran past 120 s on such tasks; the default must not.
    (tmp_path / "p.pddl").write_text(problem_text(24, 0))
    out = tmp_path / "r.json"
    assert main(["plan", str(DOMAIN), str(tmp_path / "p.pddl"), "--time-limit-s", "30",
                 "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    assert (data["search"], data["heuristic"], data["status"]) == ("lazy", "hff", "solved")


def test_fast_downward_plan_file_comments_are_not_steps() -> None:
    assert fast_downward.read_plan("(pick-up a)\n(stack a b)\n; cost = 2 (unit cost)\n") == [
        "(pick-up a)", "(stack a b)"]


def _args(*extra: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    return parser.parse_args(["--no-pyperplan", "--also", "--optimal-max-blocks", "0",
                              "--limit-s", "30", *extra])


@needs_fd
def test_bench_runs_fast_downward_beside_ours_on_a_random_task() -> None:
    result = bench.run(_args("--search", "lazy", "--random-blocks", "20", "--random-seeds", "1",
                             "--tasks", "random/blocks20-seed1", "blocks/task02"))
    rows = {r["task"]: r for r in result["tasks"]}
    assert set(rows) == {"random/blocks20-seed1", "blocks/task02"}
    assert rows["random/blocks20-seed1"]["blocks"] == 20
    for row in rows.values():
        assert row["fast_downward"]["solved"] and row["fast_downward"]["valid"]
        assert row["ours"]["solved"] and row["ours"]["valid"]
    ratio = result["vs_fast_downward"]["ours"]
    assert ratio["tasks"] == 2 and ratio["speedup"] > 0
    assert result["config"]["fast_downward"].startswith(fast_downward.PACKAGE)


def test_bench_says_when_fast_downward_is_left_out() -> None:
    result = bench.run(_args("--no-fast-downward", "--tasks", "blocks/task01"))
    assert result["config"]["fast_downward"].startswith("skipped")
    assert result["vs_fast_downward"]["ours"] is None
    assert "fast_downward" not in result["tasks"][0]
