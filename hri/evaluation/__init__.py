"""Evaluation above the runtime: perception accuracy, the cell evaluation, scenarios, benchmarks."""
