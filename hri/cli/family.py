"""Shared plumbing for command families (`hri bench NAME`, `hri eval NAME`) with JSON output.

A family member is a module exposing ``add_arguments(parser)`` and
``run(args) -> dict[str, Any]``; the family command prints the JSON result and writes it to
``--json FILE``. The exit status is non-zero when the result says ``"ok": false``.

Building the parser imports no member: the help line of each comes from its module docstring
read from source, and a member's module is imported (and its ``add_arguments`` called) only
when the command line names it. Some members pull in heavy libraries at module level
(``hri.evaluation.perception`` → scipy, OpenCV), which made ``hri --help`` take ~0.5 s.
"""

from __future__ import annotations

import argparse
import ast
import importlib
import importlib.util
import json
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any


def module_docstring(module_name: str) -> str:
    """Return a module's docstring from its source file without importing the module.

    Only the parent packages are imported (to locate the file); an unreadable source gives "".
    """
    spec = importlib.util.find_spec(module_name)
    if spec is None or spec.origin is None or not spec.origin.endswith(".py"):
        return ""
    try:
        tree = ast.parse(Path(spec.origin).read_text(encoding="utf-8"))
    except (OSError, SyntaxError, UnicodeDecodeError):
        return ""
    return ast.get_docstring(tree) or ""


class _LazyMembers(argparse._SubParsersAction):  # type: ignore[type-arg]
    """Sub-parsers whose options are added only when the command line chooses one.

    ``fill`` maps a member name to the function that adds its options; it runs once, just
    before argparse hands the remaining arguments to that member's parser.
    """

    fill: dict[str, Callable[[], None]]

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: str | Sequence[Any] | None, option_string: str | None = None) -> None:
        if isinstance(values, Sequence) and values and isinstance(values[0], str):
            add = self.fill.pop(values[0], None)
            if add is not None:
                add()
        super().__call__(parser, namespace, values, option_string)


def register_family(subparsers: argparse._SubParsersAction[argparse.ArgumentParser], *,
                    command: str, help_text: str, description: str,
                    members: Mapping[str, str],
                    run: Callable[[argparse.Namespace], int]) -> None:
    """Add `hri COMMAND NAME` with one sub-subcommand per member module (imported lazily)."""
    parser = subparsers.add_parser(command, help=help_text, description=description)
    inner = parser.add_subparsers(dest="member", metavar="NAME", required=True,
                                  action=_LazyMembers)
    assert isinstance(inner, _LazyMembers)
    inner.fill = {}
    for name, module_name in members.items():
        doc = module_docstring(module_name)
        sub = inner.add_parser(name, help=(doc.strip().splitlines() or [""])[0],
                               description=doc)
        sub.add_argument("--json", type=Path, default=None, metavar="FILE",
                         help="also write the result to FILE")
        sub.set_defaults(func=run, member_module=module_name)
        inner.fill[name] = _adder(sub, module_name)


def _adder(sub: argparse.ArgumentParser, module_name: str) -> Callable[[], None]:
    def add() -> None:
        importlib.import_module(module_name).add_arguments(sub)
    return add


def run_member(args: argparse.Namespace) -> dict[str, Any]:
    """Run the chosen member module and return its JSON-ready result."""
    module = importlib.import_module(args.member_module)
    result: dict[str, Any] = module.run(args)
    return result


def emit(args: argparse.Namespace, result: Mapping[str, Any]) -> int:
    """Print the result as JSON, write it to --json FILE, return the exit status."""
    text = json.dumps(result, indent=2, sort_keys=True)
    if args.json is not None:
        args.json.write_text(text + "\n")
    print(text)
    return 0 if result.get("ok", True) else 1
