"""Goal-distance estimates that guide the planner's search (delete-relaxation family).

All heuristics share one relaxed exploration (a Dijkstra over facts with a bucket queue; unit
action costs keep every cost an int): h_max takes the max over preconditions (admissible),
h_add the sum, hFF counts the actions of a relaxed plan extracted from h_add best supporters,
LM-cut sums the costs of disjunctive action landmarks cut from the h_max justification graph
(admissible, and much tighter than h_max). `INF` marks a state from which the goal is
unreachable even relaxed: such a state is a dead end, never a wrong estimate.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Final, Literal

from control.planning.strips import StripsTask

INF: Final = 1 << 60
HeuristicName = Literal["hff", "hadd", "hmax", "lmcut", "blind"]
HEURISTICS: Final[tuple[HeuristicName, ...]] = ("hff", "hadd", "hmax", "lmcut", "blind")
ADMISSIBLE: Final = frozenset({"hmax", "lmcut", "blind"})


class Heuristic(ABC):
    """Estimate of the number of actions from a state to the goal; INF for dead ends."""

    admissible: bool = False

    @abstractmethod
    def __call__(self, state: int) -> int:
        """Return the estimate for a state (a fact bitset)."""

    def preferred(self) -> list[int]:
        """Operator ids the last evaluation marks as helpful (empty if it does not know)."""
        return []

    def lowering_ops(self) -> int:
        """Bitset of operators whose application may lower the last estimate by one.

        Through any other operator the successor's optimal cost is at least the last
        estimate (for admissible h). -1 (every bit set) when the heuristic does not know.
        """
        return -1

    def memo(self) -> object | None:
        """Return what a successor's evaluation can reuse from the last one (or None)."""
        return None

    def evaluate_child(self, state: int, parent_memo: object, op: int) -> int:
        """Estimate for state = op(parent) given the parent's `memo()`; default: from scratch.

        Must return an admissible estimate when the heuristic is admissible, whatever the
        parent was.
        """
        return self(state)


class Blind(Heuristic):
    """0 on goal states, 1 elsewhere: admissible, uninformed (breadth-first with A*)."""

    admissible = True

    def __init__(self, task: StripsTask) -> None:
        self.goal_mask = task.goal_mask

    def __call__(self, state: int) -> int:
        """Return 0 for goal states and 1 otherwise."""
        return 0 if state & self.goal_mask == self.goal_mask else 1


class _Relaxed(Heuristic):
    """Shared tables and the relaxed exploration from a state."""

    def __init__(self, task: StripsTask) -> None:
        nf = len(task.facts)
        self.nf = nf
        self.op_pre: list[tuple[int, ...]] = [op.pre for op in task.operators]
        self.op_add: list[tuple[int, ...]] = [op.add for op in task.operators]
        self.pre_count = [len(p) for p in self.op_pre]
        self.pre_to_ops: list[list[int]] = [[] for _ in range(nf)]
        for o, pre in enumerate(self.op_pre):
            for f in pre:
                self.pre_to_ops[f].append(o)
        self.no_pre = [o for o, pre in enumerate(self.op_pre) if not pre]
        self.goal = task.goal
        self.is_goal = [False] * nf
        for g in task.goal:
            self.is_goal[g] = True
        self.cost: list[int] = []
        self.supporter: list[int] = []
        # Byte-wise decoding of the state bitset: 8 facts per table lookup.
        self.nbytes = (nf + 7) // 8
        self.byte_bits = [tuple(i for i in range(8) if b >> i & 1) for b in range(256)]

    def facts_of(self, state: int) -> list[int]:
        """Fact ids of a state, decoded 8 bits at a time."""
        out: list[int] = []
        table = self.byte_bits
        for k, byte in enumerate(state.to_bytes(self.nbytes, "little")):
            if byte:
                base = 8 * k
                out.extend(base + i for i in table[byte])
        return out

    def explore(self, state: int, combine_max: bool, stop_at_goal: bool = True) -> None:
        """Fill self.cost (INF if unreached) and self.supporter (-1 for facts of the state).

        With stop_at_goal, stops once every goal fact is closed; costs of unclosed facts are
        then upper bounds.
        """
        cost = [INF] * self.nf
        supporter = [-1] * self.nf
        counter = self.pre_count.copy()
        acc = [0] * len(counter)
        start = self.facts_of(state)
        for f in start:
            cost[f] = 0
        buckets: list[list[int]] = [start, []]
        for o in self.no_pre:
            for q in self.op_add[o]:
                if cost[q] > 1:
                    cost[q] = 1
                    supporter[q] = o
                    buckets[1].append(q)
        is_goal = self.is_goal
        # -1 never reaches 0: a full exploration.
        goals_left = len(self.goal) if stop_at_goal else -1
        pre_to_ops = self.pre_to_ops
        op_add = self.op_add
        c = 0
        while c < len(buckets) and goals_left:
            for f in buckets[c]:
                if cost[f] != c:
                    continue
                if is_goal[f]:
                    goals_left -= 1
                    if not goals_left:
                        break
                for o in pre_to_ops[f]:
                    counter[o] -= 1
                    if combine_max:
                        # Facts close in cost order, so the last precondition is the max.
                        if counter[o]:
                            continue
                        nc = c + 1
                    else:
                        acc[o] += c
                        if counter[o]:
                            continue
                        nc = acc[o] + 1
                    for q in op_add[o]:
                        if nc < cost[q]:
                            cost[q] = nc
                            supporter[q] = o
                            while len(buckets) <= nc:
                                buckets.append([])
                            buckets[nc].append(q)
            c += 1
        self.cost = cost
        self.supporter = supporter


class HMax(_Relaxed):
    """h_max: the costliest goal fact in the relaxation (admissible)."""

    admissible = True

    def __call__(self, state: int) -> int:
        """Return max over goal facts of their relaxed cost."""
        self.explore(state, combine_max=True)
        return max((self.cost[g] for g in self.goal), default=0)


class HAdd(_Relaxed):
    """h_add: the sum of the goal facts' relaxed costs (informative, not admissible)."""

    def __call__(self, state: int) -> int:
        """Return sum over goal facts of their relaxed cost."""
        self.explore(state, combine_max=False)
        total = sum(self.cost[g] for g in self.goal)
        return INF if total >= INF else total


class HFF(_Relaxed):
    """hFF: size of a relaxed plan from h_add best supporters; its first steps are helpful."""

    def __init__(self, task: StripsTask) -> None:
        super().__init__(task)
        self._preferred: list[int] = []

    def __call__(self, state: int) -> int:
        """Return the number of distinct actions in the extracted relaxed plan."""
        self.explore(state, combine_max=False)
        cost = self.cost
        supporter = self.supporter
        self._preferred = []
        if any(cost[g] >= INF for g in self.goal):
            return INF
        marked: set[int] = set()
        seen = [False] * self.nf
        stack = [g for g in self.goal if cost[g]]
        op_pre = self.op_pre
        while stack:
            f = stack.pop()
            if seen[f]:
                continue
            seen[f] = True
            o = supporter[f]
            if o in marked:
                continue
            marked.add(o)
            stack.extend(p for p in op_pre[o] if cost[p] and not seen[p])
        self._preferred = [o for o in marked if all(cost[p] == 0 for p in op_pre[o])]
        return len(marked)

    def preferred(self) -> list[int]:
        """Relaxed-plan actions applicable in the last evaluated state (FF's helpful actions)."""
        return self._preferred


class LMCut(_Relaxed):
    """LM-cut (Helmert & Domshlak 2009): admissible, at least as informed as h_max.

    With unit costs every cut operator costs 1 (a zero-cost operator into the goal zone has
    its precondition choice inside the zone), so operator costs stay 0 or 1: h_max is a 0-1
    breadth-first pass, and after each cut only the facts reached through the newly free
    operators can get cheaper, so h_max is repaired incrementally instead of recomputed.

    fast_cut (default) skips the forward pass from the state and cuts every costly operator
    that enters the goal zone from outside it: a superset of the exact cut, hence still a
    landmark, and a valid cost partitioning (each cut operator pays 1 of its cost 1), so the
    estimate stays admissible; it is about 2% lower on blocks states but 2x cheaper, which
    halved A* time on the 9-block task. fast_cut=False gives the textbook cut.

    Incremental evaluation (Pommerening & Helmert 2013, "Incremental LM-cut"): the cuts of a
    state s that do not contain operator o are landmarks of o(s) too (a plan from o(s),
    prefixed by o, is a plan from s and so holds an action of each; o is not one of them).
    `evaluate_child` starts from those inherited cuts with their operators already free and
    only cuts what remains, which skips most of the cut iterations.
    """

    admissible = True
    fast_cut = True

    def __init__(self, task: StripsTask) -> None:
        super().__init__(task)
        self._lowering = -1
        self._cuts: tuple[tuple[int, ...], ...] | None = None
        ach: list[list[int]] = [[] for _ in range(self.nf)]
        for o, adds in enumerate(self.op_add):
            for q in adds:
                ach[q].append(o)
        self.achievers = ach

    def __call__(self, state: int) -> int:
        """Return the sum of the landmark cut costs until the goal's h_max is 0."""
        return self._evaluate(state, ())

    def memo(self) -> object | None:
        """Return the last evaluation's cuts (disjoint operator-id tuples); None: dead end."""
        return self._cuts

    def evaluate_child(self, state: int, parent_memo: object, op: int) -> int:
        """Estimate for state = op(parent), starting from the parent's cuts without op."""
        if not isinstance(parent_memo, tuple):
            return self._evaluate(state, ())
        return self._evaluate(state, tuple(c for c in parent_memo if op not in c))

    def _evaluate(self, state: int, inherited: tuple[tuple[int, ...], ...]) -> int:
        """LM-cut with the operators of the `inherited` landmarks already at cost 0."""
        nf = self.nf
        n_ops = len(self.op_pre)
        op_pre = self.op_pre
        op_add = self.op_add
        pre_to_ops = self.pre_to_ops
        achievers = self.achievers
        goal = self.goal
        start = self.facts_of(state)
        free = [False] * n_ops  # cost 0: in an inherited landmark or cut once here
        cuts: list[tuple[int, ...]] = list(inherited)
        lowering = 0
        for cut_ops in inherited:
            for o in cut_ops:
                free[o] = True
                lowering |= 1 << o
        # Full 0-1 pass, level by level: hmax per fact, opval (max over preconditions) and pcf
        # per operator. Free operators add to the level being read, costly ones to the next.
        hmax = [INF] * nf
        opval = [INF] * n_ops
        pcf = [-1] * n_ops
        counter = self.pre_count.copy()
        for f in start:
            hmax[f] = 0
        cur = start
        nxt: list[int] = []
        for o in self.no_pre:
            opval[o] = 0
            nc = 0 if free[o] else 1
            for q in op_add[o]:
                if hmax[q] > nc:
                    hmax[q] = nc
                    (nxt if nc else cur).append(q)
        c = 0
        while cur:
            c1 = c + 1
            for f in cur:  # grows while iterated when zero-cost adds land in it
                if hmax[f] != c:
                    continue
                for o in pre_to_ops[f]:
                    counter[o] -= 1
                    if counter[o]:
                        continue
                    opval[o] = c
                    pcf[o] = f
                    if free[o]:
                        for q in op_add[o]:
                            if hmax[q] > c:
                                hmax[q] = c
                                cur.append(q)
                    else:
                        for q in op_add[o]:
                            if hmax[q] > c1:
                                hmax[q] = c1
                                nxt.append(q)
            cur = nxt
            nxt = []
            c = c1
        # Every finite hmax is below `levels`, and the repairs below only lower values.
        levels = c
        total = len(inherited)
        while True:
            goal_cost = 0
            g_star = -1
            for g in goal:
                if hmax[g] > goal_cost:
                    goal_cost = hmax[g]
                    g_star = g
            if goal_cost >= INF:
                self._lowering = -1
                self._cuts = None
                return INF
            if goal_cost == 0:
                # The cuts are disjoint landmarks of cost 1: a plan from a successor through
                # an operator outside every cut still needs one action from each cut.
                self._lowering = lowering
                self._cuts = tuple(cuts)
                return total
            # Goal zone: facts that reach g_star through zero-cost justification edges.
            zone = [False] * nf
            zone[g_star] = True
            stack = [g_star]
            # Costly achievers of zone facts, met on the way: the fast cut's candidates.
            entering: list[int] = []
            while stack:
                q = stack.pop()
                for o in achievers[q]:
                    if not free[o]:
                        entering.append(o)
                        continue
                    f = pcf[o]
                    if f >= 0 and not zone[f]:
                        zone[f] = True
                        stack.append(f)
            cut: list[int] = []
            if self.fast_cut:
                cut = list({o for o in entering if opval[o] < INF
                            and (pcf[o] < 0 or not zone[pcf[o]])})
            else:
                # Forward from the state over justification edges avoiding the zone; operators
                # that step into it form the cut.
                reached = [False] * nf
                for f in start:
                    reached[f] = True
                stack = list(start)
                in_cut = [False] * n_ops
                for o in self.no_pre:
                    for q in op_add[o]:
                        if zone[q]:
                            if not in_cut[o]:
                                in_cut[o] = True
                                cut.append(o)
                        elif not reached[q]:
                            reached[q] = True
                            stack.append(q)
                while stack:
                    f = stack.pop()
                    for o in pre_to_ops[f]:
                        if pcf[o] != f:
                            continue
                        for q in op_add[o]:
                            if zone[q]:
                                if not in_cut[o]:
                                    in_cut[o] = True
                                    cut.append(o)
                            elif not reached[q]:
                                reached[q] = True
                                stack.append(q)
            if not cut:  # pragma: no cover - impossible while h_max is exact
                raise AssertionError("LM-cut found an empty cut for a positive h_max")
            total += 1
            cuts.append(tuple(cut))
            # Incremental h_max repair: cut operators now cost 0, so only facts reached
            # through them can get cheaper; repair in increasing cost order.
            buckets: list[list[int]] = [[] for _ in range(levels)]
            lowest = goal_cost
            for o in cut:
                free[o] = True
                lowering |= 1 << o
                v = opval[o]
                for q in op_add[o]:
                    if v < hmax[q]:
                        hmax[q] = v
                        buckets[v].append(q)
                        if v < lowest:
                            lowest = v
            for c in range(lowest, levels):
                for f in buckets[c]:  # grows while iterated when zero-cost adds land in it
                    if hmax[f] != c:
                        continue
                    for o in pre_to_ops[f]:
                        if pcf[o] != f:
                            continue  # f was not the costliest precondition: opval unchanged
                        best = f
                        best_v = c
                        for p in op_pre[o]:
                            if hmax[p] > best_v:
                                best_v = hmax[p]
                                best = p
                        pcf[o] = best
                        if best_v >= opval[o]:
                            continue
                        opval[o] = best_v
                        nc = best_v if free[o] else best_v + 1
                        for q in op_add[o]:
                            if nc < hmax[q]:
                                hmax[q] = nc
                                buckets[nc].append(q)

    def lowering_ops(self) -> int:
        """Operators of the last evaluation's cuts: only they can lower the estimate."""
        return self._lowering


class CompiledLMCut(LMCut):
    """LMCut's fast-cut incremental variant run by the Numba kernel of lmcut_compiled.

    Same algorithm and admissibility argument; only the order in which a cut's operators are
    repaired differs (a cut is a list here, a set there), so h_max ties and hence some values
    may differ. Memos are int32/int16 arrays (see lmcut_compiled), not tuples.
    """

    def __init__(self, task: StripsTask) -> None:
        import numpy as np

        from control.planning import lmcut_compiled as lc

        super().__init__(task)
        n_ops = len(self.op_pre)
        self._np = np
        self._kernel = lc.kernel()
        dtype = np.int16 if n_ops < 1 << 15 else np.int32
        self._arrays = (*lc.csr(self.op_pre), *lc.csr(self.op_add), *lc.csr(self.pre_to_ops),
                        *lc.csr(self.achievers), np.asarray(self.goal, dtype=np.int32),
                        np.asarray(self.pre_count, dtype=np.int32))
        self._out = np.zeros(3 * n_ops + 2, dtype=dtype)
        self._free = np.zeros(n_ops, dtype=np.bool_)
        self._packed = np.zeros((n_ops + 7) // 8, dtype=np.uint8)
        self._empty = np.zeros(0, dtype=dtype)
        self._memo: object | None = None

    def __call__(self, state: int) -> int:
        """Return the LM-cut estimate of a state, from scratch."""
        return self._run(state, self._empty, -1)

    def memo(self) -> object | None:
        """Return the last evaluation's cuts as a flat array (lmcut_compiled); None: dead end."""
        return self._memo

    def evaluate_child(self, state: int, parent_memo: object, op: int) -> int:
        """Estimate for state = op(parent), starting from the parent's cuts without op."""
        if not isinstance(parent_memo, self._np.ndarray):
            return self._run(state, self._empty, -1)
        return self._run(state, parent_memo, op)

    def _run(self, state: int, parent: object, op: int) -> int:
        np = self._np
        raw = np.frombuffer(state.to_bytes(self.nbytes, "little"), dtype=np.uint8)
        n = self._kernel(raw, parent, op, self.nf, len(self.op_pre), *self._arrays,
                         self._out, self._free, self._packed)
        if n < 0:
            self._memo = None
            self._lowering = -1
            return INF
        self._memo = self._out[:n].copy()
        self._lowering = int.from_bytes(self._packed.tobytes(), "little")
        return int(self._out[0])


def make_heuristic(name: HeuristicName, task: StripsTask) -> Heuristic:
    """Build the named heuristic for a task."""
    table: dict[str, type[Heuristic]] = {"hff": HFF, "hadd": HAdd, "hmax": HMax,
                                          "lmcut": LMCut, "blind": Blind}
    if name == "lmcut":
        # Imported only here: numba costs about half a second of start-up, which greedy
        # searches (timed with their start-up by the benchmark) must not pay.
        from control.planning.lmcut_compiled import available

        if available():
            return CompiledLMCut(task)
    if name not in table:
        from hri.core.errors import ConfigError, choices

        raise ConfigError(f"unknown heuristic {name!r}; accepted: {choices(HEURISTICS)}")
    return table[name](task)  # type: ignore[call-arg]
