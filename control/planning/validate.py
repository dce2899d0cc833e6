"""Plan check of the planner: replays a plan on the lifted domain, independent of grounding.

The simulation works on ground atoms straight from the parsed domain and problem (static facts
included), so a grounding or search bug cannot hide behind the same compiled task.
"""

from __future__ import annotations

from collections.abc import Sequence

from control.planning.pddl import Atom, Domain, Problem
from hri.core.errors import HriError, choices


class PlanInvalidError(HriError):
    """A plan is not executable from the initial state or does not reach the goal."""


def parse_step(step: str) -> tuple[str, tuple[str, ...]]:
    """Split a ground action "(unstack a b)" into its name and arguments (lower-cased)."""
    text = step.strip()
    if not (text.startswith("(") and text.endswith(")")):
        raise PlanInvalidError(f"plan step {step!r} is not of the form '(action arg ...)'")
    parts = text[1:-1].lower().split()
    if not parts:
        raise PlanInvalidError("plan step '()' names no action")
    return parts[0], tuple(parts[1:])


def validate_plan(domain: Domain, problem: Problem, plan: Sequence[str]) -> None:
    """Simulate the plan with STRIPS semantics; raise PlanInvalidError naming the bad step."""
    actions = {a.name: a for a in domain.actions}
    obj_type = {o.name: o.type for o in problem.objects}
    state = set(problem.init)
    for i, step in enumerate(plan, start=1):
        name, args = parse_step(step)
        schema = actions.get(name)
        if schema is None:
            raise PlanInvalidError(f"step {i} {step}: unknown action {name!r}; domain actions: "
                                   f"{choices(sorted(actions))}")
        if len(args) != len(schema.params):
            raise PlanInvalidError(f"step {i} {step}: {name!r} takes {len(schema.params)} "
                                   f"arguments, got {len(args)}")
        binding: dict[str, str] = {}
        for param, arg in zip(schema.params, args, strict=True):
            if arg not in obj_type:
                raise PlanInvalidError(f"step {i} {step}: unknown object {arg!r}")
            if not domain.is_subtype(obj_type[arg], param.type):
                raise PlanInvalidError(f"step {i} {step}: object {arg!r} of type "
                                       f"{obj_type[arg]!r} is not a {param.type!r}")
            binding[param.name] = arg

        def inst(a: Atom, b: dict[str, str] = binding) -> Atom:
            return Atom(a.predicate, tuple(b.get(x, x) for x in a.args))

        missing = [str(inst(a)) for a in schema.precondition if inst(a) not in state]
        if missing:
            raise PlanInvalidError(f"step {i} {step}: precondition {', '.join(missing)} does "
                                   "not hold")
        state.difference_update(inst(a) for a in schema.delete)
        state.update(inst(a) for a in schema.add)
    unmet = [str(g) for g in problem.goal if g not in state]
    if unmet:
        raise PlanInvalidError(f"after {len(plan)} steps the goal {', '.join(unmet)} does not "
                               "hold")
