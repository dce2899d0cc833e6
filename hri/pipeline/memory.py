"""Process memory of a long-running node: glibc allocator settings and the resident set.

The perception node frees most of what it allocates (network tensors, crops, KCF patches)
from several threads; glibc keeps freed memory in per-thread arenas instead of returning it,
so its resident set grew in steps for the whole soak while the live heap did not (measured
in-process, tools/soak.py --in-process: 127 MiB of 653 MiB were free-but-held after 4000
frames, all returned by one ``malloc_trim(0)``). Two settings bound it: fewer arenas (set
before the node's threads start) and a periodic trim. Both are no-ops off glibc.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools
import math
from collections.abc import Callable
from pathlib import Path

from hri.core.errors import ConfigError

M_ARENA_MAX = -8  # glibc <malloc.h> mallopt parameter number


@functools.cache
def _libc() -> ctypes.CDLL | None:
    # once: a CDLL per call would build new function-pointer classes each time
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    try:
        lib = ctypes.CDLL(name)
    except OSError:
        return None
    if not (hasattr(lib, "mallopt") and hasattr(lib, "malloc_trim")):
        return None  # not glibc (musl, macOS): nothing to tune
    return lib


def limit_arenas(n: int) -> bool:
    """Let glibc use at most ``n`` malloc arenas; True when the setting was accepted.

    glibc fixes its arena limit when a second thread first allocates: call this before the
    process starts threads (network runtime, zenoh, worker pools), or it changes nothing.
    """
    if n < 1:
        raise ConfigError(f"arena limit {n}; accepted: >= 1")
    lib = _libc()
    return bool(lib is not None and lib.mallopt(M_ARENA_MAX, n) == 1)


def trim_heap() -> bool:
    """Return free heap pages of every arena to the system (``malloc_trim(0)``).

    True when some memory was released. Costs a walk over the heap (a few ms for ~500 MiB).
    """
    lib = _libc()
    return bool(lib is not None and lib.malloc_trim(0) == 1)


def rss_mib(pid: int | str = "self") -> float:
    """Resident set size of a process [MiB] (Linux ``/proc/PID/status`` VmRSS); NaN if unknown."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return math.nan


class HeapTrimmer:
    """Calls ``trim`` at most once per ``period_s`` of the injected clock's time.

    ``maybe_trim(now_s)`` is cheap between trims; ``trims`` counts the calls made and
    ``released`` those that returned memory.
    """

    def __init__(self, period_s: float, trim: Callable[[], bool] = trim_heap) -> None:
        if not period_s > 0.0:
            raise ConfigError(f"trim period {period_s} s; accepted: > 0")
        self.period_s = period_s
        self._trim = trim
        self._next_s: float | None = None
        self.trims = 0
        self.released = 0

    def maybe_trim(self, now_s: float) -> bool:
        """Trim when a period has passed since the last trim (the first call only arms it)."""
        if self._next_s is None:
            self._next_s = now_s + self.period_s
            return False
        if now_s < self._next_s:
            return False
        self._next_s = now_s + self.period_s
        self.trims += 1
        done = self._trim()
        self.released += int(done)
        return True
