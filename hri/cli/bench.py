"""`hri bench NAME [--json FILE]`: run one benchmark and print/write its JSON result."""

from __future__ import annotations

import argparse
import platform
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
    started = time.time()
    result = run_member(args)
    result.setdefault("machine", {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "processor": platform.processor(),
    })
    result.setdefault("wall_seconds", time.time() - started)
    return emit(args, result)
