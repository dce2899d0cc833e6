"""Plan-to-motion stage of the planner: turns a blocks-world plan into pick and place targets.

A blocks plan alternates a grasp (pick-up / unstack) with a release (put-down / stack); each
becomes one `Move` at the block's centre in the world frame, with a hover point above it for
the approach. Table places are slots on a line; a block put down takes the first free slot.
The same bookkeeping tracks where every block is, so the final configuration can be checked
against the goal without a simulator (the MuJoCo cell checks the simulated one).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from control.planning.pddl import Problem
from control.planning.validate import PlanInvalidError, parse_step

MoveKind = Literal["pick", "place"]
TABLE = "table"


@dataclass(frozen=True)
class BlockLayout:
    """Geometry of the cell: cubes of edge `block_size` [m] in table slots along world y.

    p_world_slot0: centre of slot 0 on the table surface [m]; slot i is shifted by
    i * slot_pitch [m] along world y; hover: approach height above a grasp point [m].
    """

    block_size: float = 0.05
    p_world_slot0: tuple[float, float, float] = (0.5, -0.25, 0.0)
    slot_pitch: float = 0.1
    hover: float = 0.1
    slots: int = 17

    def __post_init__(self) -> None:
        from hri.core.errors import ConfigError

        if self.block_size <= 0 or self.slot_pitch < self.block_size or self.slots < 1:
            raise ConfigError(f"block layout needs block_size > 0, slot_pitch >= block_size "
                              f"and slots >= 1; got {self.block_size}, {self.slot_pitch}, "
                              f"{self.slots}")

    def p_world(self, slot: int, level: int) -> tuple[float, float, float]:
        """Centre of the block at height `level` (0 on the table) of the tower in `slot` [m]."""
        x, y, z = self.p_world_slot0
        return (x, y + slot * self.slot_pitch, z + (level + 0.5) * self.block_size)


@dataclass(frozen=True)
class Move:
    """One grasp or release: the PDDL step it comes from and where it happens [m, world]."""

    kind: MoveKind
    block: str
    step: str
    p_world: tuple[float, float, float]
    p_world_hover: tuple[float, float, float]


@dataclass(frozen=True)
class Configuration:
    """Where blocks are: `below[b]` is a block or "table"; `slot[b]` the tower's slot."""

    below: dict[str, str]
    slot: dict[str, int]

    def level(self, block: str) -> int:
        """Height of the block in its tower (0 on the table)."""
        n = 0
        while self.below[block] != TABLE:
            block = self.below[block]
            n += 1
        return n

    def satisfies(self, problem: Problem) -> list[str]:
        """Goal atoms (on / ontable) the configuration violates, as PDDL strings."""
        bad = []
        for g in problem.goal:
            if g.predicate == "on" and self.below.get(g.args[0]) != g.args[1] or \
                    g.predicate == "ontable" and self.below.get(g.args[0]) != TABLE:
                bad.append(str(g))
        return bad


def initial_configuration(problem: Problem, layout: BlockLayout) -> Configuration:
    """Read `on` / `ontable` from the initial state; table blocks get slots in name order."""
    below: dict[str, str] = {}
    for atom in problem.init:
        if atom.predicate == "on":
            below[atom.args[0]] = atom.args[1]
        elif atom.predicate == "ontable":
            below[atom.args[0]] = TABLE
    bottoms = sorted(b for b, s in below.items() if s == TABLE)
    if len(bottoms) > layout.slots:
        raise PlanInvalidError(f"{len(bottoms)} towers need more than the layout's "
                               f"{layout.slots} table slots")
    slot_of_bottom = {b: i for i, b in enumerate(bottoms)}
    slot: dict[str, int] = {}
    for b in below:
        base = b
        seen = set()
        while below.get(base, TABLE) != TABLE:
            if base in seen:
                raise PlanInvalidError(f"initial state has a cycle of 'on' facts at {b!r}")
            seen.add(base)
            base = below[base]
        if base not in slot_of_bottom:
            raise PlanInvalidError(f"block {base!r} is neither on the table nor on a block")
        slot[b] = slot_of_bottom[base]
    return Configuration(below, slot)


def moves_from_plan(problem: Problem, plan: Sequence[str], layout: BlockLayout
                    ) -> tuple[list[Move], Configuration]:
    """Return the pick and place moves of a (validated) blocks plan and the final layout."""
    config = initial_configuration(problem, layout)
    below = dict(config.below)
    slot = dict(config.slot)
    held: str | None = None
    moves: list[Move] = []

    def at(block: str) -> tuple[float, float, float]:
        return layout.p_world(slot[block], Configuration(below, slot).level(block))

    def hover(p: tuple[float, float, float]) -> tuple[float, float, float]:
        return (p[0], p[1], p[2] + layout.hover)

    for step in plan:
        name, args = parse_step(step)
        if name in ("pick-up", "unstack"):
            block = args[0]
            if held is not None:
                raise PlanInvalidError(f"{step}: the tool already holds {held!r}")
            p = at(block)
            moves.append(Move("pick", block, step, p, hover(p)))
            del below[block]
            held = block
        elif name in ("put-down", "stack"):
            block = args[0]
            if held != block:
                raise PlanInvalidError(f"{step}: the tool holds {held!r}, not {block!r}")
            if name == "stack":
                below[block] = args[1]
                slot[block] = slot[args[1]]
            else:
                used = {slot[b] for b, s in below.items() if s == TABLE}
                free = [i for i in range(layout.slots) if i not in used]
                if not free:
                    raise PlanInvalidError(f"{step}: no free table slot of {layout.slots}")
                below[block] = TABLE
                slot[block] = free[0]
            p = at(block)
            moves.append(Move("place", block, step, p, hover(p)))
            held = None
        else:
            raise PlanInvalidError(f"{step}: not a blocks-world action; accepted: 'pick-up', "
                                   "'unstack', 'put-down', 'stack'")
    return moves, Configuration(below, slot)
