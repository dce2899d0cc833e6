"""Summary statistics shared by every benchmark (medians and tails, never means alone)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def summarize(samples: Sequence[float] | np.ndarray, scale: float = 1.0) -> dict[str, float]:
    """Median, p90, p99, min, max and count of samples, each multiplied by scale."""
    arr = np.asarray(samples, dtype=np.float64) * scale
    if arr.size == 0:
        return {"median": float("nan"), "p50": float("nan"), "p90": float("nan"),
                "p99": float("nan"), "min": float("nan"), "max": float("nan"), "n": 0}
    median = float(np.median(arr))
    return {
        "median": median,
        "p50": median,
        "p90": float(np.percentile(arr, 90)),
        "p99": float(np.percentile(arr, 99)),
        "min": float(arr.min()),
        "max": float(arr.max()),
        "n": int(arr.size),
    }
