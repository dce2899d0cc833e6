from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.geometry import (
    all_pairs_gaps,
    capsule_gaps,
    segment_distance,
    segment_distances,
    segment_distances_vectorised,
)


def _brute(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray, n: int = 401
           ) -> float:
    s = np.linspace(0.0, 1.0, n)
    P = p0 + s[:, None] * (p1 - p0)
    Q = q0 + s[:, None] * (q1 - q0)
    return float(np.sqrt(((P[:, None, :] - Q[None, :, :]) ** 2).sum(-1)).min())


coords = st.lists(st.floats(-1.0, 1.0), min_size=12, max_size=12)


@settings(max_examples=200, deadline=None)
@given(c=coords, degenerate=st.sampled_from(("none", "p", "q", "both", "parallel")))
def test_segment_distance_matches_dense_search(c: list[float], degenerate: str) -> None:
    p0, p1, q0, q1 = (np.array(c[3 * k:3 * k + 3]) for k in range(4))
    if degenerate in ("p", "both"):
        p1 = p0.copy()
    if degenerate in ("q", "both"):
        q1 = q0.copy()
    if degenerate == "parallel":
        q1 = q0 + 0.7 * (p1 - p0)
    d = float(segment_distances(p0[None], p1[None], q0[None], q1[None])[0])
    d_vec = float(segment_distances_vectorised(p0[None], p1[None], q0[None], q1[None])[0])
    assert abs(d - d_vec) <= 1e-12
    assert segment_distance(p0.tolist(), p1.tolist(), q0.tolist(), q1.tolist()) == d
    brute = _brute(p0, p1, q0, q1)
    # d is attained by real points, so d >= true min; the grid min exceeds the true min by at
    # most the grid spacing times the segment lengths.
    step = (np.linalg.norm(p1 - p0) + np.linalg.norm(q1 - q0)) / 400
    assert d <= brute + 1e-12
    assert d >= brute - step - 1e-12


def test_vectorised_pairs_agree_with_one_by_one() -> None:
    rng = np.random.default_rng(0)
    a = rng.normal(size=(7, 2, 3))
    b = rng.normal(size=(20, 2, 3))
    ra, rb = rng.uniform(0.01, 0.1, 7), rng.uniform(0.01, 0.1, 20)
    G = all_pairs_gaps(a, ra, b, rb)
    assert G.shape == (7, 20)
    for i in range(7):
        for j in range(20):
            one = capsule_gaps(a[i:i + 1], ra[i:i + 1], b[j:j + 1], rb[j:j + 1])[0]
            assert abs(G[i, j] - one) <= 1e-12
            assert one <= _brute(a[i, 0], a[i, 1], b[j, 0], b[j, 1]) - ra[i] - rb[j] + 1e-12


def test_crossing_segments_touch() -> None:
    p = np.array([[[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]])
    q = np.array([[[0.0, -1.0, 0.5], [0.0, 1.0, 0.5]]])
    assert capsule_gaps(p, np.array([0.2]), q, np.array([0.1]))[0] == pytest.approx(0.2, abs=1e-15)
