"""Capsule geometry for the controller's guards: closest points between many segment pairs.

Used by parallel control (distances between non-adjacent link capsules) and by the human-aware
layer (robot links × person hitboxes). Everything is vectorised over pairs; the closest-point
computation is the standard clamped solution of the 2×2 normal equations (textbook formula,
e.g. Ericson, "Real-Time Collision Detection", §5.1.9), written here from the mathematics:
f(s, t) = |w + s·u − t·v|² is convex on [0, 1]²; clamping the line solution for s, then taking
the best clamped t for it and the best clamped s for that t gives the minimiser (if the line
minimiser is outside the square, the minimum lies on an edge; the two clamped 1-D steps find
the edge and the point on it). Degenerate segments fall out of the same steps.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

_TINY = 1e-18  # squared length [m²] below which a segment is treated as a point


def _clamp01(x: FloatArray) -> FloatArray:
    # np.minimum/np.maximum: np.clip costs ~2x more on the small arrays used every cycle.
    out: FloatArray = np.minimum(np.maximum(x, 0.0), 1.0)
    return out


def _gram(p0: FloatArray, p1: FloatArray, q0: FloatArray, q1: FloatArray
          ) -> tuple[FloatArray, FloatArray]:
    """Stack u = p1 − p0, v = q1 − q0, w = p0 − q0 as (n, 3, 3) and their Gram matrices."""
    M = np.empty((p0.shape[0], 3, 3))
    np.subtract(p1, p0, out=M[:, 0])
    np.subtract(q1, q0, out=M[:, 1])
    np.subtract(p0, q0, out=M[:, 2])
    G: FloatArray = M @ M.transpose(0, 2, 1)  # one batched product gives every dot product
    return M, G


def _params(G: FloatArray) -> tuple[FloatArray, FloatArray]:
    a, b, c = G[:, 0, 0], G[:, 0, 1], G[:, 1, 1]
    d, e = G[:, 0, 2], G[:, 1, 2]
    a_safe = np.maximum(a, _TINY)
    c_safe = np.maximum(c, _TINY)
    den = a * c - b * b
    # Unconstrained s on the infinite lines, then clamped; parallel lines (den ≈ 0) take s = 0
    # (the numerator b·e − c·d then also vanishes up to rounding, so den's floor is harmless).
    s = _clamp01((b * e - c * d) / np.maximum(den, _TINY))
    # Best t for that s, clamped; the best s for that t, clamped; the best t for that s. For
    # this convex problem on [0, 1]², this sequence ends at a minimiser (module docstring).
    t = _clamp01((b * s + e) / c_safe)
    s = _clamp01((b * t - d) / a_safe) * (a > _TINY)
    t = _clamp01((b * s + e) / c_safe) * (c > _TINY)
    return s, t


def segment_closest_params(p0: FloatArray, p1: FloatArray, q0: FloatArray, q1: FloatArray
                           ) -> tuple[FloatArray, FloatArray]:
    """Parameters (s, t) in [0, 1] of the closest points p0 + s(p1 − p0), q0 + t(q1 − q0).

    p0, p1, q0, q1: (n, 3) endpoints [m]; returns two (n,) arrays. Degenerate segments (points)
    are handled; for parallel segments one of the closest pairs is returned.
    """
    return _params(_gram(p0, p1, q0, q1)[1])


# Below this many pairs plain float arithmetic beats numpy's per-call overhead (measured: 8
# pairs ≈ 3x faster); above it the vectorised form wins (robot links × person hitboxes).
SMALL_N = 24


def segment_distance(p0: Sequence[float], p1: Sequence[float], q0: Sequence[float],
                     q1: Sequence[float]) -> float:
    """Shortest distance [m] between segments p0–p1 and q0–q1, each end 3 plain floats."""
    return segment_distances_flat([*p0, *p1, *q0, *q1], ((0, 6),))[0]


def segment_distances_flat(points: Sequence[float], pairs: Iterable[tuple[int, int]]
                           ) -> list[float]:
    """Shortest distances [m] between segment pairs stored as plain floats.

    points: flat coordinates; a segment at offset k runs from points[k:k+3] to
    points[k+3:k+6]; pairs: (offset of the first segment, offset of the second) per pair.
    The steps of `_params` on floats, for a few pairs many times faster than numpy (the
    control cycle's self-collision guards).
    """
    out: list[float] = []
    for i, j in pairs:
        ax, ay, az, bx, by, bz = points[i:i + 6]
        cx, cy, cz, dx, dy, dz = points[j:j + 6]
        ux, uy, uz = bx - ax, by - ay, bz - az
        vx, vy, vz = dx - cx, dy - cy, dz - cz
        wx, wy, wz = ax - cx, ay - cy, az - cz
        a = ux * ux + uy * uy + uz * uz
        b = ux * vx + uy * vy + uz * vz
        c = vx * vx + vy * vy + vz * vz
        d = ux * wx + uy * wy + uz * wz
        e = vx * wx + vy * wy + vz * wz
        a_ok, c_ok = a > _TINY, c > _TINY
        den = a * c - b * b
        # Clamps to [0, 1] written out: four calls per pair would cost more than the maths.
        s = (b * e - c * d) / (den if den > _TINY else _TINY)
        s = 0.0 if s < 0.0 else 1.0 if s > 1.0 else s
        if c_ok:
            t = (b * s + e) / c
            t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
        else:
            t = 0.0
        if a_ok:
            s = (b * t - d) / a
            s = 0.0 if s < 0.0 else 1.0 if s > 1.0 else s
        else:
            s = 0.0
        if c_ok:
            t = (b * s + e) / c
            t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
        else:
            t = 0.0
        x, y, z = wx + s * ux - t * vx, wy + s * uy - t * vy, wz + s * uz - t * vz
        out.append(math.sqrt(x * x + y * y + z * z))
    return out


def _distances_small(p0: FloatArray, p1: FloatArray, q0: FloatArray, q1: FloatArray
                     ) -> FloatArray:
    """Compute `segment_distances` pair by pair on floats (`segment_distance`)."""
    return np.array([segment_distance(a, b, c, d) for a, b, c, d in zip(
        p0.tolist(), p1.tolist(), q0.tolist(), q1.tolist(), strict=True)])


def segment_distances(p0: FloatArray, p1: FloatArray, q0: FloatArray, q1: FloatArray
                      ) -> FloatArray:
    """Shortest distance between segment pairs p0–p1 and q0–q1 [m], shape (n,).

    p0, p1, q0, q1: (n, 3) endpoints [m] of n segment pairs.
    """
    if p0.shape[0] <= SMALL_N:
        return _distances_small(p0, p1, q0, q1)
    return segment_distances_vectorised(p0, p1, q0, q1)


def segment_distances_vectorised(p0: FloatArray, p1: FloatArray, q0: FloatArray,
                                 q1: FloatArray) -> FloatArray:
    """`segment_distances` in numpy for any n, shape (n,) [m]."""
    M, G = _gram(p0, p1, q0, q1)
    s, t = _params(G)
    # diff = (p0 + s·u) − (q0 + t·v) = w + s·u − t·v; |diff|² from the Gram matrix would lose
    # precision at contact, so form the vector.
    diff = M[:, 2] + s[:, None] * M[:, 0] - t[:, None] * M[:, 1]
    out: FloatArray = np.sqrt((diff * diff).sum(axis=1))
    return out


def capsule_gaps(seg_a: FloatArray, r_a: FloatArray, seg_b: FloatArray, r_b: FloatArray
                 ) -> FloatArray:
    """Surface-to-surface gap between capsule pairs [m], negative when they overlap.

    seg_a, seg_b: (n, 2, 3) axis segments (start, end) [m]; r_a, r_b: (n,) radii [m].
    """
    dist = segment_distances(seg_a[:, 0], seg_a[:, 1], seg_b[:, 0], seg_b[:, 1])
    return dist - r_a - r_b


def all_pairs_gaps(seg_a: FloatArray, r_a: FloatArray, seg_b: FloatArray, r_b: FloatArray
                   ) -> FloatArray:
    """Gaps between every capsule of set a and every capsule of set b [m], shape (n_a, n_b).

    seg_a: (n_a, 2, 3), r_a: (n_a,); seg_b: (n_b, 2, 3), r_b: (n_b,). For robot links ×
    person hitboxes.
    """
    n_a, n_b = seg_a.shape[0], seg_b.shape[0]
    A = np.repeat(seg_a, n_b, axis=0)
    B = np.tile(seg_b, (n_a, 1, 1))
    gaps = capsule_gaps(A, np.repeat(r_a, n_b), B, np.tile(r_b, n_a))
    return gaps.reshape(n_a, n_b)
