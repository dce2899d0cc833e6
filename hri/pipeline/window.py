"""A node's statistics series: every sample (replay) or a fixed window, its memory taken at once.

A live node keeps the newest ``capacity`` samples of each series. A ``deque(maxlen=N)`` is
bounded, but it grows (a float object and a slot per sample) until it holds N samples: at a
perception rate of 10 Hz a 10 000-sample window fills only after ~17 minutes, and the soak's
second half saw that filling as a steady RSS slope (controller +0.004 MiB/min, until 1050 s,
then flat; reproduced in one process by ``tools/soak.py --in-process N --node controller``).
`SampleWindow` instead writes into one float64 array, allocated and touched when it is built,
so the series costs the same memory at its first sample as at its millionth.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError


class SampleWindow:
    """Float samples in arrival order: all of them (capacity None) or the newest ``capacity``.

    ``append(x)``, ``len()``, iteration (oldest first), ``w[i]`` (negative i from the newest)
    and ``values()`` (a copy, (n,)) work as on a list; numpy functions take it as an array.
    """

    def __init__(self, capacity: int | None = None) -> None:
        if capacity is not None and capacity < 1:
            raise ConfigError(f"sample window capacity {capacity}; accepted: >= 1 or None")
        self.capacity = capacity
        self._all: list[float] | None = [] if capacity is None else None
        # np.full writes every page now (np.zeros/np.empty leave them to the first write,
        # which would show as growth again)
        self._ring: NDArray[np.float64] = np.full(capacity or 0, np.nan)
        self._count = 0  # samples appended so far (the ring's write position is count % cap)

    def append(self, x: float) -> None:
        """Add a sample, dropping the oldest when the window is full."""
        if self._all is not None:
            self._all.append(float(x))
        else:
            self._ring[self._count % len(self._ring)] = x
        self._count += 1

    @property
    def appended(self) -> int:
        """Samples appended since the start (including those dropped from the window)."""
        return self._count

    def __len__(self) -> int:
        if self._all is not None:
            return len(self._all)
        return min(self._count, len(self._ring))

    def values(self) -> NDArray[np.float64]:
        """Return the samples (n,), oldest first (a copy)."""
        if self._all is not None:
            return np.array(self._all, dtype=np.float64)
        cap = len(self._ring)
        if self._count <= cap:
            return self._ring[: self._count].copy()
        k = self._count % cap
        return np.concatenate([self._ring[k:], self._ring[:k]])

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> NDArray[Any]:
        v = self.values()
        return v if dtype is None else v.astype(dtype)

    def __iter__(self) -> Iterator[float]:
        return iter(self.values().tolist())

    def __getitem__(self, i: int) -> float:
        n = len(self)
        if not -n <= i < n:
            raise IndexError(f"sample {i} of a window holding {n}")
        j = i % n
        if self._all is not None:
            return self._all[j]
        cap = len(self._ring)
        start = 0 if self._count <= cap else self._count % cap
        return float(self._ring[(start + j) % cap])

    def __repr__(self) -> str:
        return f"SampleWindow(capacity={self.capacity}, len={len(self)})"
