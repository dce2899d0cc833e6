"""Pairwise mutexes for the planner's regression search: h^2 reachability of fact pairs.

Backward search from the goal meets subgoals that no reachable state satisfies (a block held
and stacked at once); pruning the subgoals that contain an h^2-unreachable pair keeps the
search sound (h^2 only over-approximates reachable pairs) and removes most of them.
"""

from __future__ import annotations

from control.planning.strips import StripsTask, bits


def reachable_pairs(task: StripsTask) -> list[int]:
    """Per fact f, the bitset of facts g such that {f, g} may hold in one reachable state.

    Bit f of entry f is set exactly when f itself is reachable. Shape: (n_facts,) of bitsets.
    """
    n = len(task.facts)
    pm = [0] * n
    reach = task.init
    for f in bits(task.init):
        pm[f] = task.init
    ops = [(op.pre, op.pre_mask, op.add, op.add_mask, op.del_mask) for op in task.operators]
    changed = True
    while changed:
        changed = False
        for pre, pmask, add, amask, dmask in ops:
            if pmask & reach != pmask:
                continue
            if any(pm[p] & pmask != pmask for p in pre):
                continue
            if amask & ~reach:
                reach |= amask
                changed = True
            for a in add:
                if pm[a] & amask != amask:
                    pm[a] |= amask
                    changed = True
            # Facts that survive the operator and can hold with all its preconditions also
            # hold together with each of its adds afterwards.
            for r in bits(reach & ~dmask & ~amask):
                if pm[r] & pmask == pmask and pm[r] & amask != amask:
                    pm[r] |= amask
                    rbit = 1 << r
                    for a in add:
                        pm[a] |= rbit
                    changed = True
    return pm


def consistent(subgoal: int, pairs: list[int]) -> bool:
    """Whether no two facts of the subgoal (a bitset) are mutex."""
    return all(subgoal & ~pairs[f] == 0 for f in bits(subgoal))
