"""Facts of the machine a benchmark ran on, stamped into every `hri bench` JSON.

Timings mean little without them: the pose networks run in bfloat16 only on CPUs with AMX or
AVX-512 BF16 (2-4x faster than float32 here), and the development and CI machines can be an
Intel Xeon with AMX or an AMD EPYC with AVX-512 BF16 and no AMX.
"""

from __future__ import annotations

import os
import platform
from pathlib import Path
from typing import Any


def cpu_facts(cpuinfo: str | None = None) -> dict[str, Any]:
    """CPU model and its bfloat16 instruction sets, from /proc/cpuinfo (Linux) or platform.

    cpuinfo: the text of /proc/cpuinfo (read when None); amx: AMX tiles with bf16
    (`amx_bf16`), avx512_bf16: the AVX-512 BF16 instructions.
    """
    if cpuinfo is None:
        try:
            cpuinfo = Path("/proc/cpuinfo").read_text()
        except OSError:
            cpuinfo = ""
    model = platform.processor() or "unknown"
    flags: set[str] = set()
    for line in cpuinfo.splitlines():
        key, _, value = line.partition(":")
        if key.strip() == "model name" and model in ("unknown", platform.processor()):
            model = value.strip()
        elif key.strip() == "flags" and not flags:
            flags = set(value.split())
    return {"cpu_model": model, "cpu_count": os.cpu_count(), "amx": "amx_bf16" in flags,
            "avx512_bf16": "avx512_bf16" in flags}


def openvino_bf16() -> bool | None:
    """Whether OpenVINO's CPU plugin runs bf16 here (None: OpenVINO is not installed)."""
    try:
        import openvino as ov
    except ImportError:
        return None
    return "BF16" in ov.Core().get_property("CPU", "OPTIMIZATION_CAPABILITIES")


def machine_facts() -> dict[str, Any]:
    """Return the `machine` block of a benchmark's JSON: Python, platform, CPU, bf16, load.

    network_precision: the precision the pose networks run at here with their default
    request ("bf16": bfloat16 where the CPU has it, else float32).
    """
    bf16 = openvino_bf16()
    return {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "processor": platform.processor(),
        **cpu_facts(),
        "openvino_bf16": bf16,
        "network_precision": None if bf16 is None else ("bf16" if bf16 else "f32"),
        "load_average_1min": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
    }


def precision_used(backend: object) -> str:
    """Return the precision a network backend runs ("f32" unless it reports otherwise)."""
    return str(getattr(backend, "precision_used", "f32"))
