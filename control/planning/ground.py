"""Grounding stage of the planner: turns a lifted domain and problem into a StripsTask.

Only operators reachable in the delete relaxation are instantiated: bindings come from joining
each action's preconditions against the facts reached so far, until no new fact appears.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator

from control.planning.pddl import ActionSchema, Atom, Domain, Problem, TypedName
from control.planning.strips import Operator, StripsTask

GroundAtom = tuple[str, tuple[str, ...]]


def _fmt(pred: str, args: tuple[str, ...]) -> str:
    return "(" + " ".join((pred, *args)) + ")"


def _objects_of_type(domain: Domain, problem: Problem) -> dict[str, list[str]]:
    types = {"object", *domain.types, *domain.types.values()}
    out: dict[str, list[str]] = {t: [] for t in types}
    for obj in problem.objects:
        for t in types:
            if domain.is_subtype(obj.type, t):
                out[t].append(obj.name)
    return out


def _bindings(schema: ActionSchema, facts: dict[str, set[tuple[str, ...]]],
              typed: dict[str, list[str]], obj_type_ok: dict[str, set[str]]
              ) -> Iterator[dict[str, str]]:
    """Every binding of the schema's parameters whose preconditions all hold in `facts`."""
    param_type = {p.name: p.type for p in schema.params}
    remaining = list(schema.precondition)

    def rec(binding: dict[str, str], todo: list[Atom]) -> Iterator[dict[str, str]]:
        if not todo:
            free = [p for p in schema.params if p.name not in binding]
            yield from rec_free(binding, free)
            return
        # Join on the atom with most bound arguments first, then the rarest predicate.
        best = min(todo, key=lambda a: (-sum(1 for x in a.args if x in binding or
                                             not x.startswith("?")),
                                        len(facts.get(a.predicate, ()))))
        rest = [a for a in todo if a is not best]
        for args in facts.get(best.predicate, ()):
            new = dict(binding)
            ok = True
            for var, val in zip(best.args, args, strict=True):
                if not var.startswith("?"):
                    ok = var == val
                elif var in new:
                    ok = new[var] == val
                else:
                    ok = val in obj_type_ok[param_type[var]]
                    new[var] = val
                if not ok:
                    break
            if ok:
                yield from rec(new, rest)

    def rec_free(binding: dict[str, str], free: list[TypedName]) -> Iterator[dict[str, str]]:
        if not free:
            yield binding
            return
        for val in typed[free[0].type]:
            yield from rec_free({**binding, free[0].name: val}, free[1:])

    yield from rec({}, remaining)


def ground(domain: Domain, problem: Problem) -> StripsTask:
    """Ground the problem: relaxed-reachable operators over non-constant facts."""
    typed = _objects_of_type(domain, problem)
    obj_type_ok = {t: set(v) for t, v in typed.items()}
    reached: set[GroundAtom] = {(a.predicate, a.args) for a in problem.init}
    ground_ops: dict[tuple[str, tuple[str, ...]], tuple[list[GroundAtom], list[GroundAtom],
                                                       list[GroundAtom]]] = {}
    while True:
        index: dict[str, set[tuple[str, ...]]] = defaultdict(set)
        for pred, args in reached:
            index[pred].add(args)
        new: set[GroundAtom] = set()
        for schema in domain.actions:
            for b in _bindings(schema, index, typed, obj_type_ok):
                args = tuple(b[p.name] for p in schema.params)
                key = (schema.name, args)
                if key in ground_ops:
                    continue

                def inst(atom: Atom, b: dict[str, str] = b) -> GroundAtom:
                    return atom.predicate, tuple(b.get(x, x) for x in atom.args)

                adds = [inst(a) for a in schema.add]
                ground_ops[key] = ([inst(a) for a in schema.precondition], adds,
                                   [inst(a) for a in schema.delete])
                new.update(a for a in adds if a not in reached)
        if not new:
            break
        reached |= new
    init = {(a.predicate, a.args) for a in problem.init}
    # A fact in init that no operator deletes is always true; a reached fact that is not in
    # init was added by some operator, so it is "changing". Everything else is constant.
    deleted = {d for _, _, dels in ground_ops.values() for d in dels}
    variable = {f for f in reached if f not in init or f in deleted}
    goal_atoms = [(a.predicate, a.args) for a in problem.goal]
    unreachable = [g for g in goal_atoms if g not in reached]
    names = sorted({_fmt(*f) for f in variable} | {_fmt(*g) for g in unreachable})
    fid = {n: i for i, n in enumerate(names)}

    def ids(atoms: list[GroundAtom]) -> tuple[int, ...]:
        return tuple(sorted({fid[_fmt(*a)] for a in atoms if _fmt(*a) in fid}))

    operators = []
    for (aname, args), (pre, adds, dels) in sorted(ground_ops.items()):
        add_ids = ids([a for a in adds if a in variable])
        del_ids = ids([d for d in dels if d in variable])
        pre_ids = ids([p for p in pre if p in variable])
        effective_del = set(del_ids) - set(add_ids)
        # An operator that deletes nothing it does not re-add and adds only what it requires
        # is a self-loop in every state (e.g. gripper's (move rooma rooma)).
        if not effective_del and set(add_ids) <= set(pre_ids):
            continue
        operators.append(Operator(_fmt(aname, args), pre_ids, add_ids, del_ids))
    init_state = 0
    for f in init:
        if f in variable:
            init_state |= 1 << fid[_fmt(*f)]
    goal = ids([g for g in goal_atoms if g in variable or g in unreachable])
    return StripsTask(problem.name, tuple(names), init_state, goal, tuple(operators))
