"""`hri eval NAME [--json FILE]`: score one part of the system against reference data (JSON)."""

from __future__ import annotations

import argparse

from hri.cli.family import emit, register_family, run_member

# Evaluation name -> module exposing add_arguments(parser) and run(args) -> dict; keep sorted.
EVALS: dict[str, str] = {
    "cell": "hri.evaluation.cell",
    "perception": "hri.evaluation.perception",
    "stereo": "hri.evaluation.stereo",
    "safety": "hri.evaluation.scenarios.evaluate",
}


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri eval` and one sub-subcommand per evaluation."""
    register_family(
        subparsers, command="eval",
        help_text="evaluate accuracy or safety against reference data (JSON output)",
        description="Evaluate a part of the system; results are JSON (stdout, and --json FILE).",
        members=EVALS, run=run)


def run(args: argparse.Namespace) -> int:
    """Run the chosen evaluation, print and optionally write its JSON."""
    return emit(args, run_member(args))
