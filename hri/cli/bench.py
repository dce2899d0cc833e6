"""`hri bench NAME [--json FILE]`: run one benchmark and print/write its JSON result."""

from __future__ import annotations

import argparse
import time

from hri.cli.family import emit, register_family, run_member

# Benchmark name -> module exposing add_arguments(parser) and run(args) -> dict; keep sorted.
BENCHES: dict[str, str] = {
    "control": "hri.evaluation.bench.control",
    "e2e": "hri.evaluation.bench.e2e",
    "perception": "hri.evaluation.bench.perception",
    "planner": "hri.evaluation.bench.planner",
    "pose": "hri.evaluation.bench.pose",
    "transport": "hri.evaluation.bench.transport",
}


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri bench` and one sub-subcommand per benchmark."""
    register_family(subparsers, command="bench", help_text="run a benchmark (JSON output)",
                    description="Run a benchmark; results are JSON (stdout, and --json FILE).",
                    members=BENCHES, run=run)


def run(args: argparse.Namespace) -> int:
    """Run the chosen benchmark, stamp machine facts, print and optionally write JSON."""
    from hri.evaluation.bench.machine import machine_facts

    started = time.time()
    machine = machine_facts()  # the load average before the run, not the benchmark's own
    result = run_member(args)
    result.setdefault("machine", machine)
    result.setdefault("wall_seconds", time.time() - started)
    return emit(args, result)
