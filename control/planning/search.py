"""State-space search of the planner: forward greedy, A*, breadth-first and backward search.

Searches never read a clock: the caller passes `should_stop()` (polled every few hundred
expansions) to enforce a time limit.
"""

from __future__ import annotations

import heapq
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Final, Literal

from control.planning.heuristics import INF, Heuristic
from control.planning.strips import StripsTask

SearchName = Literal["gbfs", "lazy", "astar", "bfs", "backward"]
SEARCHES: Final[tuple[SearchName, ...]] = ("gbfs", "lazy", "astar", "bfs", "backward")
Status = Literal["solved", "unsolvable", "stopped"]
_POLL: Final = 256


@dataclass(frozen=True)
class SearchResult:
    """Outcome of one search: the plan as operator ids (None unless solved) and counters."""

    status: Status
    plan: tuple[int, ...] | None
    expanded: int
    generated: int
    evaluated: int


def _never() -> bool:
    return False


def _path(parents: dict[int, tuple[int, int]], state: int) -> tuple[int, ...]:
    ops: list[int] = []
    while True:
        parent, op = parents[state]
        if op < 0:
            break
        ops.append(op)
        state = parent
    return tuple(reversed(ops))


class _Successors:
    """Applicable operators and their successors, in operator-id order.

    Each operator is filed under its precondition fact that the fewest operators require
    (in blocks: on(x, y) for unstack, holding(x) for stack), so a state tests only the
    operators filed under its own facts instead of all of them; the order stays that of the
    operator ids, so searches break ties as before.
    """

    def __init__(self, task: StripsTask) -> None:
        nf = len(task.facts)
        uses = [0] * nf
        for op in task.operators:
            for f in op.pre:
                uses[f] += 1
        self.by_fact: list[list[tuple[int, int, int, int]]] = [[] for _ in range(nf)]
        self.always: list[tuple[int, int, int, int]] = []
        for o, op in enumerate(task.operators):
            entry = (o, op.pre_mask, op.del_mask, op.add_mask)
            if op.pre:
                self.by_fact[min(op.pre, key=lambda f: (uses[f], f))].append(entry)
            else:
                self.always.append(entry)
        self.nbytes = (nf + 7) // 8
        self.byte_bits = [tuple(i for i in range(8) if b >> i & 1) for b in range(256)]

    def __call__(self, state: int) -> list[tuple[int, int]]:
        out = [(o, (state & ~d) | a) for o, p, d, a in self.always if state & p == p]
        by_fact = self.by_fact
        table = self.byte_bits
        for k, byte in enumerate(state.to_bytes(self.nbytes, "little")):
            if byte:
                base = 8 * k
                for i in table[byte]:
                    for o, p, d, a in by_fact[base + i]:
                        if state & p == p:
                            out.append((o, (state & ~d) | a))
        out.sort()
        return out


def greedy(task: StripsTask, h: Heuristic, should_stop: Callable[[], bool] = _never
           ) -> SearchResult:
    """Eager greedy best-first search on h (FIFO tie-breaking), duplicate detection."""
    succ = _Successors(task)
    h0 = h(task.init)
    if h0 >= INF:
        return SearchResult("unsolvable", None, 0, 1, 1)
    parents: dict[int, tuple[int, int]] = {task.init: (-1, -1)}
    heap = [(h0, 0, task.init)]
    counter = 1
    expanded = 0
    goal_mask = task.goal_mask
    while heap:
        _, _, s = heapq.heappop(heap)
        if s & goal_mask == goal_mask:
            return SearchResult("solved", _path(parents, s), expanded, counter, counter)
        expanded += 1
        if expanded % _POLL == 0 and should_stop():
            return SearchResult("stopped", None, expanded, counter, counter)
        for o, t in succ(s):
            if t in parents:
                continue
            parents[t] = (s, o)
            ht = h(t)
            counter += 1
            if ht < INF:
                heapq.heappush(heap, (ht, counter, t))
    return SearchResult("unsolvable", None, expanded, counter, counter)


def lazy_greedy(task: StripsTask, h: Heuristic, should_stop: Callable[[], bool] = _never
                ) -> SearchResult:
    """Lazy greedy best-first with helpful actions (dual queue, as in Fast Downward).

    Successors enter the queues with their parent's estimate and are evaluated only when
    popped; the preferred queue holds successors through the parent's helpful actions and is
    popped with priority, which is what makes hFF-guided search fast on large tasks.
    """
    succ = _Successors(task)
    parents: dict[int, tuple[int, int]] = {task.init: (-1, -1)}
    closed: set[int] = set()
    queues: tuple[list[tuple[int, int, int, int, int]], ...] = ([], [])
    heapq.heappush(queues[0], (0, 0, task.init, -1, -1))
    counter = 1
    expanded = evaluated = 0
    goal_mask = task.goal_mask
    boost = 0
    turn = 0
    best_h = INF
    while queues[0] or queues[1]:
        # Alternate the queues; each new best estimate gives the preferred one 1000 extra turns.
        turn += 1
        use_pref = bool(queues[1]) and (boost > 0 or turn % 2 == 0 or not queues[0])
        q = queues[1] if use_pref else queues[0]
        if use_pref:
            boost -= 1
        _, _, s, parent, op = heapq.heappop(q)
        if s in closed:
            continue
        closed.add(s)
        if s not in parents:
            parents[s] = (parent, op)
        if s & goal_mask == goal_mask:
            return SearchResult("solved", _path(parents, s), expanded, counter, evaluated)
        hs = h(s)
        evaluated += 1
        if hs >= INF:
            continue
        if hs < best_h:
            best_h = hs
            boost = 1000
        expanded += 1
        if expanded % _POLL == 0 and should_stop():
            return SearchResult("stopped", None, expanded, counter, evaluated)
        preferred = set(h.preferred())
        for o, t in succ(s):
            if t in closed:
                continue
            counter += 1
            if o in preferred:
                heapq.heappush(queues[1], (hs, counter, t, s, o))
            heapq.heappush(queues[0], (hs, counter, t, s, o))
    return SearchResult("unsolvable", None, expanded, counter, evaluated)


def astar(task: StripsTask, h: Heuristic, should_stop: Callable[[], bool] = _never
          ) -> SearchResult:
    """Search with A* on unit costs, evaluating lazily and reopening states reached cheaper.

    A successor enters the open list keyed by g + max(h(parent) - 1, 0), a lower bound on
    its f because h*(parent) <= 1 + h*(child) with unit costs; its own h is computed only
    when it is popped, and it is pushed back if its real f is higher. States generated in the
    last f-layer and never popped are thus never evaluated (most of LM-cut's cost). The same
    bound is kept after evaluation (pathmax), which stays admissible. Ties on f go to lower
    h, then to the newest entry (LIFO), which shortens the final layer. With an admissible h
    the returned plan is optimal: a popped key never exceeds the optimal cost, and a goal's
    g is at most its key. A state is evaluated from its recorded parent's `memo()` through
    `h.evaluate_child` (LM-cut: incremental, from the parent's cuts); any admissible value
    keeps this argument, so which parent it was does not matter.
    """
    succ = _Successors(task)
    h0 = h(task.init)
    evaluated = 1
    if h0 >= INF:
        return SearchResult("unsolvable", None, 0, 1, evaluated)
    g_of = {task.init: 0}
    # Evaluated states: (estimate after pathmax, bitset of operators that may lower it).
    h_of = {task.init: (h0, h.lowering_ops())}
    # What each evaluated state's estimate leaves for its successors' (LM-cut: its cuts).
    memo_of: dict[int, object | None] = {task.init: h.memo()}
    parents: dict[int, tuple[int, int]] = {task.init: (-1, -1)}
    # (f, h, -counter, g, state); h is a lower bound until the state has been evaluated.
    heap = [(h0, h0, 0, 0, task.init)]
    counter = 1
    expanded = 0
    goal_mask = task.goal_mask
    while heap:
        f, hk, _, g, s = heapq.heappop(heap)
        if g != g_of[s]:
            continue
        if s & goal_mask == goal_mask:
            return SearchResult("solved", _path(parents, s), expanded, counter, evaluated)
        known = h_of.get(s)
        if known is None:
            parent, op = parents[s]
            hs = h.evaluate_child(s, memo_of[parent], op)
            evaluated += 1
            if hs >= INF:
                h_of[s] = (INF, 0)
                continue
            memo_of[s] = h.memo()
            lowering = h.lowering_ops()
            if hs < hk:
                # Pathmax: the parent's bound is still a lower bound; any successor may then
                # be one cheaper.
                hs = hk
                lowering = -1
            h_of[s] = (hs, lowering)
            if g + hs > f:
                counter += 1
                heapq.heappush(heap, (g + hs, hs, -counter, g, s))
                continue
        else:
            hs, lowering = known
            if hs >= INF:
                continue
        expanded += 1
        if expanded % _POLL == 0 and should_stop():
            return SearchResult("stopped", None, expanded, counter, evaluated)
        g1 = g + 1
        lower = hs - 1 if hs > 0 else 0
        for o, t in succ(s):
            counter += 1
            if g_of.get(t, INF) <= g1:
                continue
            kt = h_of.get(t)
            if kt is None:
                ht = lower if lowering >> o & 1 else hs
            elif kt[0] >= INF:
                continue
            else:
                ht = kt[0]
            g_of[t] = g1
            parents[t] = (s, o)
            heapq.heappush(heap, (g1 + ht, ht, -counter, g1, t))
    return SearchResult("unsolvable", None, expanded, counter, evaluated)


def breadth_first(task: StripsTask, should_stop: Callable[[], bool] = _never) -> SearchResult:
    """Breadth-first search: shortest plans, no heuristic (the reference for tests)."""
    succ = _Successors(task)
    parents: dict[int, tuple[int, int]] = {task.init: (-1, -1)}
    frontier = deque([task.init])
    expanded = 0
    goal_mask = task.goal_mask
    if task.is_goal(task.init):
        return SearchResult("solved", (), 0, 1, 0)
    while frontier:
        s = frontier.popleft()
        expanded += 1
        if expanded % _POLL == 0 and should_stop():
            return SearchResult("stopped", None, expanded, len(parents), 0)
        for o, t in succ(s):
            if t in parents:
                continue
            parents[t] = (s, o)
            if t & goal_mask == goal_mask:
                return SearchResult("solved", _path(parents, t), expanded, len(parents), 0)
            frontier.append(t)
    return SearchResult("unsolvable", None, expanded, len(parents), 0)


def backward(task: StripsTask, should_stop: Callable[[], bool] = _never) -> SearchResult:
    """Greedy best-first regression from the goal (HSP-r style).

    A search node is a subgoal (set of facts); an operator is relevant when it adds one of
    them and deletes none; regression gives (subgoal - add) | pre. Subgoals holding an
    h^2-mutex pair are pruned. The estimate is the sum of h_add costs from the initial state,
    computed once. Any subgoal contained in the initial
    state ends the search, so the plan (read forwards) is valid although regression also
    visits subgoals no real state satisfies.
    """
    from control.planning.heuristics import HAdd
    from control.planning.mutex import consistent, reachable_pairs

    pairs = reachable_pairs(task)
    hadd = HAdd(task)
    hadd.explore(task.init, combine_max=False, stop_at_goal=False)
    fact_cost = hadd.cost
    ops = [(o, op.add_mask, op.del_mask, op.pre_mask) for o, op in enumerate(task.operators)]
    by_add: list[list[int]] = [[] for _ in task.facts]
    for o, operator in enumerate(task.operators):
        for q in operator.add:
            by_add[q].append(o)

    def estimate(g: int) -> int:
        return sum(fact_cost[f] for f in hadd.facts_of(g))

    init = task.init
    g0 = task.goal_mask
    h0 = estimate(g0)
    if h0 >= INF:
        return SearchResult("unsolvable", None, 0, 1, 1)
    parents: dict[int, tuple[int, int]] = {g0: (-1, -1)}
    heap = [(h0, 0, g0)]
    counter = 1
    expanded = 0
    while heap:
        _, _, g = heapq.heappop(heap)
        if g & init == g:
            # Regression found operators last-to-first along parents: that is the forward plan.
            plan: list[int] = []
            while True:
                parent, op = parents[g]
                if op < 0:
                    break
                plan.append(op)
                g = parent
            return SearchResult("solved", tuple(plan), expanded, counter, counter)
        expanded += 1
        if expanded % _POLL == 0 and should_stop():
            return SearchResult("stopped", None, expanded, counter, counter)
        relevant: set[int] = set()
        for f in hadd.facts_of(g):
            relevant.update(by_add[f])
        for o in sorted(relevant):
            _, a, d, p = ops[o]
            if g & d:
                continue
            r = (g & ~a) | p
            if r in parents or not consistent(r, pairs):
                continue
            parents[r] = (g, o)
            counter += 1
            hr = estimate(r)
            if hr < INF:
                heapq.heappush(heap, (hr, counter, r))
    return SearchResult("unsolvable", None, expanded, counter, counter)
