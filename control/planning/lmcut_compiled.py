"""Compiled (Numba) kernel of the planner's incremental LM-cut: same algorithm, flat arrays.

The pure-Python `LMCut` in heuristics.py is the reference; this kernel runs its fast-cut
variant on CSR arrays (operator -> preconditions/adds, fact -> operators/achievers), about
20x faster per evaluation, which is what lets A* finish the 10-block tasks within a minute.
Numba is optional: `available()` is False without it and make_heuristic keeps the pure-Python
LMCut (the kernel then still runs uncompiled, which the tests use).

A memo (the cuts of one evaluation) is an int32 array [n_cuts, len_1, ops_1..., len_2, ...].
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:  # pragma: no cover - depends on the environment
    import numba

    _NUMBA = True
except ImportError:  # pragma: no cover - depends on the environment
    _NUMBA = False

INF32 = np.int32(1 << 30)


def available() -> bool:
    """Whether the compiled kernel can be used (Numba importable)."""
    return _NUMBA


def csr(rows: list[tuple[int, ...]] | list[list[int]]) -> tuple[np.ndarray, np.ndarray]:
    """Return (start, index) int32 arrays: row r is index[start[r]:start[r + 1]]."""
    start = np.zeros(len(rows) + 1, dtype=np.int32)
    for r, row in enumerate(rows):
        start[r + 1] = start[r] + len(row)
    flat = np.fromiter((x for row in rows for x in row), dtype=np.int32, count=int(start[-1]))
    return start, flat


def _kernel(state_bytes: np.ndarray, parent: np.ndarray, op: int, nf: int, n_ops: int,
            pre_s: np.ndarray, pre_i: np.ndarray, add_s: np.ndarray, add_i: np.ndarray,
            p2o_s: np.ndarray, p2o_i: np.ndarray, ach_s: np.ndarray, ach_i: np.ndarray,
            goal: np.ndarray, pre_count: np.ndarray, out: np.ndarray, free: np.ndarray,
            packed: np.ndarray) -> int:
    """LM-cut of a state from `parent`'s memo without the cut holding `op`.

    state_bytes: the state bitset as little-endian bytes (uint8). Writes the memo of this
    evaluation into `out` (size >= 3 * n_ops + 2) and returns its length, or -1 for a dead
    end; `free` (bool, n_ops) ends up marking the operators of all its cuts, and `packed`
    (uint8, ceil(n_ops / 8)) holds the same as a little-endian bitset. op < 0 or an empty
    parent memo: from scratch.
    """
    inf = 1 << 30
    free[:] = False
    w = 1
    n_cuts = 0
    # Inherited cuts: copy every parent cut that does not hold `op`; its operators cost 0.
    if parent.shape[0] > 0:
        k = 1
        for _ in range(parent[0]):
            ln = parent[k]
            keep = True
            for j in range(k + 1, k + 1 + ln):
                if parent[j] == op:
                    keep = False
                    break
            if keep:
                out[w] = ln
                w += 1
                for j in range(k + 1, k + 1 + ln):
                    o = parent[j]
                    out[w] = o
                    w += 1
                    free[o] = True
                n_cuts += 1
            k += 1 + ln
    hmax = np.full(nf, inf, dtype=np.int32)
    opval = np.full(n_ops, inf, dtype=np.int32)
    pcf = np.full(n_ops, -1, dtype=np.int32)
    counter = pre_count.copy()
    cur = np.empty(nf + 1, dtype=np.int32)
    nxt = np.empty(nf + 1, dtype=np.int32)
    n_cur = 0
    for k in range(state_bytes.shape[0]):
        byte = state_bytes[k]
        b = 0
        while byte:
            if byte & 1:
                f = 8 * k + b
                hmax[f] = 0
                cur[n_cur] = f
                n_cur += 1
            byte >>= 1
            b += 1
    n_nxt = 0
    for o in range(n_ops):
        if pre_count[o] == 0:
            opval[o] = 0
            nc = 0 if free[o] else 1
            for j in range(add_s[o], add_s[o + 1]):
                q = add_i[j]
                if hmax[q] > nc:
                    hmax[q] = nc
                    if nc == 0:
                        cur[n_cur] = q
                        n_cur += 1
                    else:
                        nxt[n_nxt] = q
                        n_nxt += 1
    # 0-1 pass level by level; free operators add to the level being read.
    c = 0
    while n_cur > 0:
        c1 = c + 1
        i = 0
        while i < n_cur:
            f = cur[i]
            i += 1
            if hmax[f] != c:
                continue
            for j in range(p2o_s[f], p2o_s[f + 1]):
                o = p2o_i[j]
                counter[o] -= 1
                if counter[o] != 0:
                    continue
                opval[o] = c
                pcf[o] = f
                if free[o]:
                    for jj in range(add_s[o], add_s[o + 1]):
                        q = add_i[jj]
                        if hmax[q] > c:
                            hmax[q] = c
                            cur[n_cur] = q
                            n_cur += 1
                else:
                    for jj in range(add_s[o], add_s[o + 1]):
                        q = add_i[jj]
                        if hmax[q] > c1:
                            hmax[q] = c1
                            nxt[n_nxt] = q
                            n_nxt += 1
        cur, nxt = nxt, cur
        n_cur = n_nxt
        n_nxt = 0
        c = c1
    levels = c
    zone = np.zeros(nf, dtype=np.bool_)
    stack = np.empty(nf + 1, dtype=np.int32)
    stamp = np.zeros(n_ops, dtype=np.int32)
    bucket = np.empty((max(levels, 1), nf + 1), dtype=np.int32)
    b_len = np.zeros(max(levels, 1), dtype=np.int32)
    it = 0
    while True:
        goal_cost = 0
        g_star = -1
        for g in goal:
            if hmax[g] > goal_cost:
                goal_cost = hmax[g]
                g_star = g
        if goal_cost >= inf:
            return -1
        if goal_cost == 0:
            out[0] = n_cuts
            packed[:] = 0
            for o in range(n_ops):
                if free[o]:
                    packed[o >> 3] |= np.uint8(1 << (o & 7))
            return w
        it += 1
        # Goal zone over zero-cost justification edges; costly achievers are candidates.
        zone[:] = False
        zone[g_star] = True
        stack[0] = g_star
        sp = 1
        cand_start = w + 1  # candidates are written where the new cut will be stored
        n_cand = 0
        while sp > 0:
            sp -= 1
            q = stack[sp]
            for j in range(ach_s[q], ach_s[q + 1]):
                o = ach_i[j]
                if not free[o]:
                    if stamp[o] != it and opval[o] < inf:
                        stamp[o] = it
                        out[cand_start + n_cand] = o
                        n_cand += 1
                    continue
                f = pcf[o]
                if f >= 0 and not zone[f]:
                    zone[f] = True
                    stack[sp] = f
                    sp += 1
        n_cut = 0
        for j in range(cand_start, cand_start + n_cand):
            o = out[j]
            p = pcf[o]
            if p < 0 or not zone[p]:
                out[cand_start + n_cut] = o
                n_cut += 1
        if n_cut == 0:
            raise AssertionError("LM-cut found an empty cut for a positive h_max")
        out[w] = n_cut
        w = cand_start + n_cut
        n_cuts += 1
        # Incremental h_max repair in increasing cost order.
        b_len[:] = 0
        lowest = goal_cost
        for j in range(cand_start, cand_start + n_cut):
            o = out[j]
            free[o] = True
            v = opval[o]
            for jj in range(add_s[o], add_s[o + 1]):
                q = add_i[jj]
                if v < hmax[q]:
                    hmax[q] = v
                    bucket[v, b_len[v]] = q
                    b_len[v] += 1
                    if v < lowest:
                        lowest = v
        for cc in range(lowest, levels):
            i = 0
            while i < b_len[cc]:
                f = bucket[cc, i]
                i += 1
                if hmax[f] != cc:
                    continue
                for j in range(p2o_s[f], p2o_s[f + 1]):
                    o = p2o_i[j]
                    if pcf[o] != f:
                        continue
                    best = f
                    best_v = cc
                    for jj in range(pre_s[o], pre_s[o + 1]):
                        p = pre_i[jj]
                        if hmax[p] > best_v:
                            best_v = hmax[p]
                            best = p
                    pcf[o] = best
                    if best_v >= opval[o]:
                        continue
                    opval[o] = best_v
                    nc = best_v if free[o] else best_v + 1
                    for jj in range(add_s[o], add_s[o + 1]):
                        q = add_i[jj]
                        if nc < hmax[q]:
                            hmax[q] = nc
                            bucket[nc, b_len[nc]] = q
                            b_len[nc] += 1


_compiled: Any = None


def kernel() -> Any:
    """Return the jitted kernel (compiled on first use, cached on disk by Numba).

    Without Numba, the same function uncompiled (slow: tests only, so they check this
    algorithm everywhere; make_heuristic then picks the pure-Python LMCut).
    """
    global _compiled
    if _compiled is None:
        _compiled = numba.njit(cache=True, nogil=True)(_kernel) if _NUMBA else _kernel
    return _compiled


def decode(memo: np.ndarray) -> tuple[tuple[int, ...], ...]:
    """Return a memo's cuts as operator-id tuples, in the order they were found."""
    cuts = []
    k = 1
    for _ in range(int(memo[0])):
        n = int(memo[k])
        cuts.append(tuple(int(o) for o in memo[k + 1:k + 1 + n]))
        k += 1 + n
    return tuple(cuts)
