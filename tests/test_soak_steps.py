"""tools/soak.py: the step finder (synthetic reports) and the /proc reader."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path
from types import ModuleType

import numpy as np


def _soak() -> ModuleType:
    path = Path(__file__).resolve().parents[1] / "tools" / "soak.py"
    spec = importlib.util.spec_from_file_location("soak_tool", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _report(rss: dict[str, list[float]], shmem: list[float]) -> dict[str, object]:
    n = len(rss["a"])
    t = [5.0 * i for i in range(n)]
    return {"nodes": list(rss), "window_s": 60.0,
            "rss_samples": [{"t_s": t[i], **{k: v[i] for k, v in rss.items()}}
                            for i in range(n)],
            "proc_samples": [{"t_s": t[i], "a": {"shmem_mib": shmem[i], "threads": 14.0}}
                             for i in range(n)]}


def test_a_step_is_named_with_its_parts_and_a_sawtooth_is_not() -> None:
    soak = _soak()
    rng = np.random.default_rng(3)
    n = 80
    step = np.where(np.arange(n) >= 50, 16.0, 0.0)
    flat = 130.0 + rng.normal(0.0, 0.01, n)
    saw = 520.0 + 4.0 * (np.arange(n) % 2)  # a trimmed heap: 4 MiB up and down every sample
    report = _report({"a": list(flat + step), "b": list(saw)}, list(0.1 + step))
    found = soak.steps(report)
    assert [s["t_s"] for s in found["a"]] == [250.0]
    assert abs(found["a"][0]["rss_mib"] - 16.0) < 0.1
    assert abs(found["a"][0]["shmem_mib"] - 16.0) < 1e-9 and found["a"][0]["threads"] == 0.0
    assert found["b"] == []


def test_proc_status_reads_this_process() -> None:
    st = _soak().proc_status(os.getpid())
    assert st["threads"] >= 1 and st["anon_mib"] > 0.0 and "file_mib" in st
