"""Fast Downward (lama-first) as an anchor of the planner benchmark, when it is installed.

The binaries come from the PyPI package `up-fast-downward` (optional group `planner-bench`);
only its `fast-downward.py` driver is run, in a subprocess with its own working folder (the
translator writes `output.sas` there), so the package's Unified Planning wrapper is never
imported. Its plan is checked by our validator like every other planner's.
"""

from __future__ import annotations

import importlib.util
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

PACKAGE = "up-fast-downward==1.0.0"
ALIAS = "lama-first"


def locate() -> Path | None:
    """Path of the installed `fast-downward.py` driver, or None when the package is absent."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for folder in spec.submodule_search_locations:
        driver = Path(folder) / "downward" / "fast-downward.py"
        if driver.is_file():
            return driver
    return None


def read_plan(text: str) -> list[str]:
    """Return the steps of a Fast Downward plan file (';' lines are comments)."""
    return [line.strip() for line in text.splitlines()
            if line.strip() and not line.lstrip().startswith(";")]


def solve(driver: Path, domain: Path, problem: Path, limit_s: float) -> dict[str, Any]:
    """Run lama-first on one task; `seconds` is the driver's wall time (translation included).

    Returns {"plan": [...] or None, "seconds", "search_seconds" (None unless reported),
    "error" (None or the tail of its output)}.
    """
    with tempfile.TemporaryDirectory(prefix="hri-fd-") as work:
        plan_file = Path(work) / "plan"
        cmd = [sys.executable, str(driver), "--alias", ALIAS, "--overall-time-limit",
               f"{max(1, int(limit_s))}s", "--plan-file", str(plan_file), str(domain),
               str(problem)]
        start = time.perf_counter()
        # Own process group: on a time-out the search binary dies with the driver.
        proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        try:
            out, _ = proc.communicate(timeout=limit_s + 5.0)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            return {"plan": None, "seconds": time.perf_counter() - start,
                    "search_seconds": None, "error": None}
        seconds = time.perf_counter() - start
        search_seconds = None
        for line in out.splitlines():
            if "] Search time:" in line:
                search_seconds = float(line.rsplit(":", 1)[1].strip().rstrip("s"))
        if not plan_file.is_file():
            # Exit codes 10-12 are "unsolvable" and 23 "out of time"; others are failures.
            error = None if proc.returncode in (10, 11, 12, 22, 23, 24) else out[-300:]
            return {"plan": None, "seconds": seconds, "search_seconds": search_seconds,
                    "error": error}
        return {"plan": read_plan(plan_file.read_text()), "seconds": seconds,
                "search_seconds": search_seconds, "error": None}
