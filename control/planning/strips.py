"""Grounded STRIPS task of the planner: facts are bit positions, a state is a Python int bitset.

An int rather than a frozenset of fact ids: the applicability test `state & pre == pre` and
the successor `(state & ~delete) | add` are single big-int operations, a state of 341 facts
(17 blocks) takes 72 bytes (a frozenset of 20 fact ids: 2264), and it hashes as an int for
the closed list. Search speed was not compared against frozensets.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Operator:
    """A ground action: `name` is its PDDL form, e.g. "(unstack a b)"; lists are fact ids."""

    name: str
    pre: tuple[int, ...]
    add: tuple[int, ...]
    delete: tuple[int, ...]
    pre_mask: int = field(init=False, repr=False, compare=False)
    add_mask: int = field(init=False, repr=False, compare=False)
    del_mask: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "pre_mask", mask(self.pre))
        object.__setattr__(self, "add_mask", mask(self.add))
        # PDDL applies deletes before adds, so a fact both deleted and added stays true.
        object.__setattr__(self, "del_mask", mask(self.delete) & ~self.add_mask)

    def applicable(self, state: int) -> bool:
        """Whether every precondition fact is in the state."""
        return state & self.pre_mask == self.pre_mask

    def apply(self, state: int) -> int:
        """Return the successor state (the caller checks applicability)."""
        return (state & ~self.del_mask) | self.add_mask


def mask(facts: Iterable[int]) -> int:
    """Return the bitset with the given fact ids set."""
    m = 0
    for f in facts:
        m |= 1 << f
    return m


def bits(state: int) -> Iterator[int]:
    """Yield the fact ids set in a bitset, in increasing order."""
    while state:
        low = state & -state
        yield low.bit_length() - 1
        state ^= low


@dataclass(frozen=True)
class StripsTask:
    """A grounded STRIPS task with unit action costs.

    facts: the PDDL form of each fact id, e.g. "(on a b)". Facts that never change (static or
    unaffected by any action) are compiled away; a goal fact that relaxed exploration cannot
    reach stays as a fact that no operator adds, so every search reports "no plan".
    """

    name: str
    facts: tuple[str, ...]
    init: int
    goal: tuple[int, ...]
    operators: tuple[Operator, ...]
    goal_mask: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "goal_mask", mask(self.goal))

    def is_goal(self, state: int) -> bool:
        """Whether the state satisfies every goal fact."""
        return state & self.goal_mask == self.goal_mask

    def applicable(self, state: int) -> list[Operator]:
        """Operators applicable in the state."""
        return [op for op in self.operators if state & op.pre_mask == op.pre_mask]

    def describe(self, state: int) -> list[str]:
        """Return the PDDL form of the facts true in a state."""
        return [self.facts[f] for f in bits(state)]
