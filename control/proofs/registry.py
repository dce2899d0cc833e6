"""The table of obligations that ``hri prove`` discharges; later parts register theirs here.

Two ways in: a module listed in `PROVIDERS` exposes ``obligations() -> list[Obligation]``
(add one line to the tuple), or code calls `register(obligation)` before `all_obligations()`.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable, Sequence

from control.proofs.obligation import Obligation
from hri.core.errors import ConfigError

# Modules whose ``obligations()`` make up the built-in table; keep in reading order.
PROVIDERS: tuple[str, ...] = (
    "control.proofs.joint1d",
    "control.proofs.liveness",
    "control.proofs.reflected",
    "control.proofs.relative",
    "control.proofs.lever",
    "control.proofs.directed",
    "control.proofs.fk_box",
    "control.safety.proofs",
)


class Registry:
    """An ordered, name-unique collection of obligations."""

    def __init__(self, providers: Sequence[str] = ()) -> None:
        self._providers = tuple(providers)
        self._loaded = False
        self._items: dict[str, Obligation] = {}

    def register(self, obligation: Obligation) -> Obligation:
        """Add one obligation; a second one with the same name is an error."""
        if obligation.name in self._items and self._items[obligation.name] is not obligation:
            raise ConfigError(f"an obligation named {obligation.name!r} is already registered")
        self._items[obligation.name] = obligation
        return obligation

    def extend(self, obligations: Iterable[Obligation]) -> None:
        """Register several."""
        for ob in obligations:
            self.register(ob)

    def _load(self) -> None:
        if self._loaded:
            return
        self._loaded = True
        # Provider obligations first, in PROVIDERS order, then anything registered directly.
        direct = list(self._items.values())
        self._items = {}
        for module_name in self._providers:
            self.extend(importlib.import_module(module_name).obligations())
        self.extend(direct)

    def all(self) -> list[Obligation]:
        """Every obligation, providers' first."""
        self._load()
        return list(self._items.values())

    def select(self, names: Sequence[str] | None) -> list[Obligation]:
        """Return the named obligations (all when names is None or empty), in table order."""
        obs = self.all()
        if not names:
            return obs
        known = {ob.name for ob in obs}
        unknown = [n for n in names if n not in known]
        if unknown:
            raise ConfigError(
                f"unknown obligation(s) {', '.join(map(repr, unknown))}; known: "
                f"{', '.join(sorted(known))}"
            )
        wanted = set(names)
        return [ob for ob in obs if ob.name in wanted]


default_registry = Registry(PROVIDERS)


def register(obligation: Obligation) -> Obligation:
    """Add `obligation` to the table `hri prove` uses."""
    return default_registry.register(obligation)


def all_obligations() -> list[Obligation]:
    """Every obligation in the default table."""
    return default_registry.all()
