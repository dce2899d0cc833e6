"""Benchmarks behind `hri bench NAME`: each module exposes `add_arguments` and `run`.

A benchmark module `hri.evaluation.bench.<name>` provides
``add_arguments(parser: argparse.ArgumentParser) -> None`` and
``run(args: argparse.Namespace) -> dict[str, Any]`` returning JSON-ready results.
"""
