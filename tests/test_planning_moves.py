from __future__ import annotations

import time

import pytest

from control.planning import PlanInvalidError, parse_domain, parse_problem, solve
from control.planning.domains import BENCHMARKS
from control.planning.moves import BlockLayout, initial_configuration, moves_from_plan

BLOCKS = BENCHMARKS / "ipc2000-blocks"


@pytest.mark.parametrize("task", ["task01", "task08", "task20"])
def test_moves_follow_the_blocks_and_end_in_the_goal(task: str) -> None:
    d = parse_domain(BLOCKS / "domain.pddl")
    p = parse_problem(BLOCKS / f"{task}.pddl", d)
    r = solve(d, p, "lazy", "hff", time.perf_counter)
    assert r.plan is not None
    layout = BlockLayout()
    moves, final = moves_from_plan(p, r.plan, layout)
    assert len(moves) == len(r.plan)
    assert [m.kind for m in moves] == ["pick", "place"] * (len(moves) // 2)
    assert final.satisfies(p) == []
    assert initial_configuration(p, layout).satisfies(p) != []
    # Replay the moves geometrically: a pick happens where that block was last placed (or
    # starts), a place lands on the table or exactly one block edge above the support.
    where = {}
    start = initial_configuration(p, layout)
    for b in start.below:
        where[b] = layout.p_world(start.slot[b], start.level(b))
    for m in moves:
        if m.kind == "pick":
            assert m.p_world == pytest.approx(where.pop(m.block))
        else:
            occupied = list(where.values())
            assert all(abs(m.p_world[0] - q[0]) > 1e-9 or abs(m.p_world[1] - q[1]) > 1e-9 or
                       abs(m.p_world[2] - q[2]) > 1e-9 for q in occupied)
            z0 = layout.p_world_slot0[2] + layout.block_size / 2
            below = [q for q in occupied if abs(q[0] - m.p_world[0]) < 1e-9 and
                     abs(q[1] - m.p_world[1]) < 1e-9 and
                     abs(q[2] - (m.p_world[2] - layout.block_size)) < 1e-9]
            assert m.p_world[2] == pytest.approx(z0) or len(below) == 1
            where[m.block] = m.p_world
        assert m.p_world_hover[2] == pytest.approx(m.p_world[2] + layout.hover)


def test_moves_reject_a_plan_the_tool_cannot_do() -> None:
    d = parse_domain(BLOCKS / "domain.pddl")
    p = parse_problem(BLOCKS / "task01.pddl", d)
    with pytest.raises(PlanInvalidError, match=r"\(pick-up b\): the tool already holds 'a'"):
        moves_from_plan(p, ["(pick-up a)", "(pick-up b)"], BlockLayout())
    with pytest.raises(PlanInvalidError, match="not a blocks-world action"):
        moves_from_plan(p, ["(fly a)"], BlockLayout())
