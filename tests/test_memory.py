"""Memory of long-running nodes: the heap trim returns freed pages, the trimmer's schedule."""

from __future__ import annotations

import ctypes
import ctypes.util

import pytest

from hri.core.errors import ConfigError
from hri.pipeline.memory import HeapTrimmer, limit_arenas, rss_mib, trim_heap

libc_name = ctypes.util.find_library("c")
glibc = libc_name is not None and hasattr(ctypes.CDLL(libc_name), "malloc_trim")


@pytest.mark.skipif(not glibc, reason="glibc only")
def test_trim_returns_freed_heap_pages() -> None:
    """Freed small blocks below a live one stay resident until trim_heap returns them."""
    lib = ctypes.CDLL(libc_name)
    lib.malloc.restype = ctypes.c_void_p
    lib.malloc.argtypes = [ctypes.c_size_t]
    lib.free.argtypes = [ctypes.c_void_p]
    block = 64 * 1024  # below the mmap threshold: heap memory, not a mapping of its own
    n = 1600  # 100 MiB
    ptrs = []
    for _ in range(n):
        p = lib.malloc(block)
        assert p
        ctypes.memset(p, 1, block)  # touch: resident
        ptrs.append(p)
    for p in ptrs[:-1]:  # the last one pins the heap top: no automatic trim
        lib.free(p)
    before = rss_mib()
    assert trim_heap()
    after = rss_mib()
    lib.free(ptrs[-1])
    assert before - after > 50.0, (before, after)


def test_trimmer_trims_once_per_period() -> None:
    """First call arms; then one trim per period of the injected clock, never more."""
    calls: list[int] = []

    def fake_trim() -> bool:
        calls.append(1)
        return len(calls) % 2 == 1

    t = HeapTrimmer(10.0, fake_trim)
    done = [t.maybe_trim(0.5 * k) for k in range(201)]  # 0 .. 100 s, exact in binary
    assert sum(done) == len(calls) == t.trims == 10  # at 10, 20, ..., 100 s
    assert t.released == 5
    assert not done[0]


@pytest.mark.skipif(not glibc, reason="glibc only")
def test_arena_limit_is_accepted_by_glibc() -> None:
    """mallopt takes the limit (64: above glibc's default here, so this process is unchanged)."""
    assert limit_arenas(64)


def test_bad_settings_are_refused() -> None:
    """Arena limit and period out of range raise ConfigError saying what is accepted."""
    with pytest.raises(ConfigError, match="accepted: >= 1"):
        limit_arenas(0)
    with pytest.raises(ConfigError, match="accepted: > 0"):
        HeapTrimmer(0.0)
