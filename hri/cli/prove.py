"""`hri prove`: discharge every registered safety obligation with Z3 and print the table."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from control.proofs.registry import Registry


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri prove`."""
    parser = subparsers.add_parser(
        "prove", help="prove the controller's safety obligations with Z3",
        description="Discharge every registered obligation with Z3 (proved / counterexample / "
        "unknown). Exit status 1 if any is not proved.",
    )
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="also write the results as JSON to FILE")
    parser.add_argument("--kyx", type=Path, default=None, metavar="DIR",
                        help="also write the KeYmaera X models (.kyx) into DIR")
    parser.add_argument("--only", nargs="+", default=None, metavar="NAME",
                        help="prove only these obligations")
    parser.add_argument("--timeout-ms", type=int, default=20_000,
                        help="Z3 time limit per obligation [ms] (default 20000)")
    parser.add_argument("--rlimit", type=int, default=None, metavar="N",
                        help="also a Z3 resource limit per obligation: Z3's own step count, so "
                        "the verdict does not depend on the machine's load (default: none)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Prove the default table (or --only), print, optionally write JSON and .kyx files."""
    from control.proofs.registry import default_registry

    return prove_and_report(default_registry, args)


def prove_and_report(registry: Registry, args: argparse.Namespace) -> int:
    """Discharge the selected obligations of `registry`; 0 iff every one is proved."""
    from control.proofs.obligation import discharge

    obligations = registry.select(args.only)
    started = time.perf_counter()
    results = [discharge(ob, args.timeout_ms, rlimit=args.rlimit) for ob in obligations]
    total = time.perf_counter() - started
    width = max(len(r.name) for r in results)
    for r in results:
        print(f"{r.name:<{width}}  {r.result:<14}  {r.seconds * 1000:8.1f} ms  {r.statement}")
        if r.counterexample is not None:
            state = ", ".join(f"{k}={v}" for k, v in r.counterexample.items())
            print(f"{'':<{width}}  counterexample: {state}")
            if r.replay is not None:
                print(f"{'':<{width}}  replay: {r.replay.detail}")
        if r.reason:
            print(f"{'':<{width}}  reason: {r.reason}")
    proved = sum(r.result == "proved" for r in results)
    print(f"{proved}/{len(results)} proved in {total:.3f} s")
    if args.json is not None:
        doc: dict[str, Any] = {"obligations": [r.to_json() for r in results],
                               "total_seconds": total}
        args.json.write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n")
    if args.kyx is not None:
        from control.proofs.kyx import write_models

        for path in write_models(args.kyx):
            print(f"wrote {path}")
    return 0 if proved == len(results) else 1
