"""The soak tool's growth judgement: a least-squares slope with its standard error and noise."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

REPO = Path(__file__).resolve().parents[1]


def _soak() -> ModuleType:
    spec = importlib.util.spec_from_file_location("soak_tool", REPO / "tools" / "soak.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


soak = _soak()


@settings(max_examples=50, deadline=None)
@given(a=st.floats(50.0, 2000.0), b=st.floats(-5.0, 5.0), seed=st.integers(0, 2**31))
def test_trend_recovers_the_slope_of_a_noisy_line(a: float, b: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 30.0, 300)
    y = a + b * t + rng.normal(0.0, 0.5, t.size)
    fit = soak.trend(t, y)
    assert abs(fit["slope_per_min"] - b) < 5 * fit["slope_se"] + 1e-9
    assert 0.4 < fit["noise"] < 0.6
    assert fit["growth_over_run"] == fit["slope_per_min"] * 30.0
    if b > 0.2:  # 6 MiB over the run against 0.5 MiB of noise: a leak
        assert fit["beyond_noise"]


def test_flat_noise_is_not_growth_and_missing_samples_are_left_out() -> None:
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 30.0, 360)
    y = 700.0 + rng.normal(0.0, 2.0, t.size)
    y[::7] = np.nan  # a node being restarted has no RSS for a sample
    fit = soak.trend(t, y)
    assert not fit["beyond_noise"]
    assert fit["n"] == int(np.isfinite(y).sum())
    assert not soak.trend(t[:2], y[:2])["beyond_noise"]  # too few samples to judge
