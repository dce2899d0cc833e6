"""Entry point of the `hri` command: collects the subcommand modules and dispatches.

Each subcommand lives in its own module under `hri.cli` exposing
`register(subparsers) -> None`; the module sets `func` on its parser with
`parser.set_defaults(func=run)` where `run(args) -> int` returns the exit status.
Heavy imports (torch, mujoco, zenoh) belong inside `run`, so `hri --help` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable, Sequence

from hri import __version__
from hri.core.errors import HriError

# One line per subcommand module; keep sorted.
COMMANDS: tuple[str, ...] = (
    "hri.cli.bench",
    "hri.cli.calibrate",
    "hri.cli.demo",
    "hri.cli.eval",
    "hri.cli.node",
    "hri.cli.plan",
    "hri.cli.prove",
    "hri.cli.recording",
    "hri.cli.replay",
    "hri.cli.run",
    "hri.cli.sim",
)


def build_parser() -> argparse.ArgumentParser:
    """Build the full parser with every registered subcommand."""
    parser = argparse.ArgumentParser(
        prog="hri",
        description="Safe and efficient robot control beside people (research pipeline, "
        "not a certified safety device).",
    )
    parser.add_argument("--version", action="version", version=f"hri {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMANDS:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the process exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except HriError as exc:
        print(f"hri {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"hri {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
