"""Numba compilation of the control cycle's small loops (compiled on first call, cached on disk).

The decider runs every control period on a handful of links, hitboxes and segments, where each
numpy call costs more than the arithmetic; a compiled loop does the same arithmetic, in the
same order, without that overhead. Without Numba (it is a dependency) the Python function
runs as it is: the same results, slowly.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, cast

F = TypeVar("F", bound=Callable[..., Any])


def compiled(fn: F) -> F:
    """Return fn compiled by Numba (nopython, cached on disk) at its first call."""
    impl: list[Callable[..., Any]] = []

    def call(*args: Any) -> Any:
        if not impl:
            try:
                import numba
            except ImportError:  # pragma: no cover - numba is a dependency
                impl.append(fn)
            else:
                impl.append(numba.njit(cache=True, nogil=True)(fn))
        return impl[0](*args)

    call.__doc__, call.__name__, call.__wrapped__ = (  # type: ignore[attr-defined]
        fn.__doc__, fn.__name__, fn)
    return cast(F, call)
