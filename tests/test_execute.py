"""Plans executed by the simulated arm in the MuJoCo blocks cell, checked against the goal."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from control.arm.kinematics import tool_pose
from control.arm.robots import panda
from control.planning import (
    Domain,
    PlanInvalidError,
    Problem,
    parse_domain,
    parse_problem,
    solve,
    validate_plan,
)
from control.planning.domains import BLOCKS_DOMAIN as DOMAIN
from control.sim.blocks import BlocksSimulation, cell_layout, read_configuration
from control.tasks.execute import execute_plan, pick_and_place_targets

# Three blocks on the table; goal: the tower c (bottom), b, a.
PROBLEM = """
(define (problem tower3) (:domain blocks)
  (:objects a b c - block)
  (:init (clear a) (clear b) (clear c) (ontable a) (ontable b) (ontable c) (handempty))
  (:goal (and (on a b) (on b c))))
"""


@pytest.fixture(scope="module")
def task(tmp_path_factory: pytest.TempPathFactory) -> tuple[Domain, Problem]:
    d = tmp_path_factory.mktemp("pddl")
    (d / "domain.pddl").write_text(DOMAIN)
    (d / "tower3.pddl").write_text(PROBLEM)
    domain = parse_domain(d / "domain.pddl")
    return domain, parse_problem(Path(d / "tower3.pddl"), domain)


def test_planned_three_block_task_meets_the_goal_in_the_simulator(
        task: tuple[Domain, Problem]) -> None:
    domain, problem = task
    result = solve(domain, problem, "gbfs", "hff", time.perf_counter)
    assert result.plan is not None
    report = execute_plan(problem, result.plan)
    assert all(m.ok for m in report.moves), [m.detail for m in report.moves]
    assert len(report.moves) == len(result.plan)
    assert report.problems == ()
    assert report.goal_met, report.unmet
    # The simulated configuration itself, atom by atom against the goal.
    for atom in problem.goal:
        assert report.below[atom.args[0]] == atom.args[1]
    assert report.sim_seconds > 0.0


def test_wrong_plan_order_fails_the_simulated_goal_check(task: tuple[Domain, Problem]) -> None:
    domain, problem = task
    # The right steps in the wrong order: a goes onto b before b goes onto c, so b is covered
    # when the arm comes for it; the PDDL check and the simulator both refuse it.
    wrong = ("(pick-up a)", "(stack a b)", "(pick-up b)", "(stack b c)")
    with pytest.raises(PlanInvalidError):
        validate_plan(domain, problem, wrong)
    report = execute_plan(problem, wrong)
    assert not report.goal_met
    assert "(on b c)" in report.unmet
    failed = [m for m in report.moves if not m.ok]
    assert failed[0].step == "(pick-up b)"
    assert "covered by 'a'" in failed[0].detail


def test_waypoints_put_the_tool_on_their_points_pointing_down(
        task: tuple[Domain, Problem]) -> None:
    _, problem = task
    robot = panda()
    plan = ("(pick-up b)", "(stack b c)")
    layout = cell_layout(3)
    wps = pick_and_place_targets(robot, problem, plan, layout, rng=np.random.default_rng(3))
    assert [w.action for w in wps].count("attach") == 1
    assert [w.action for w in wps].count("release") == 1
    for w in wps:
        T = tool_pose(robot, w.q)
        assert np.allclose(T[:3, 3], w.p_world_tool, atol=1e-5)
        assert T[2, 2] < -0.999
        assert np.all(w.q >= robot.q_min) and np.all(w.q <= robot.q_max)
    contact = [w for w in wps if w.action == "attach"][0]
    # b's top face on the table: slot of b (name order a, b, c), one block high.
    assert np.allclose(contact.p_world_tool, np.array(layout.p_world(1, 0)) + (0, 0, 0.025))


def test_suction_needs_a_block_under_the_cup() -> None:
    robot = panda()
    layout = cell_layout(2)
    q_home = np.array((0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785))
    with BlocksSimulation(robot, {"a": layout.p_world(0, 0), "b": layout.p_world(1, 0)}, layout,
                          q0=q_home) as sim:
        ev = sim.suction_on()
        assert not ev.ok and "no block top face under the cup" in ev.detail
        assert not sim.suction_off().ok
        for _ in range(200):  # blocks at rest stay where they were put
            sim.step(np.zeros(robot.dof))
        simulated = read_configuration(sim.block_poses(), layout)
    assert simulated.problems == ()
    assert simulated.configuration.below == {"a": "table", "b": "table"}


def test_read_configuration_flags_blocks_off_the_grid() -> None:
    robot = panda()
    layout = cell_layout(2)
    # b between the two slots: not on any tower.
    p_b = (layout.p_world_slot0[0], layout.p_world_slot0[1] + 0.05, layout.p_world(0, 0)[2])
    with BlocksSimulation(robot, {"a": layout.p_world(0, 0), "b": p_b}, layout) as sim:
        simulated = read_configuration(sim.block_poses(), layout)
    assert len(simulated.problems) == 1
    assert "block 'b'" in simulated.problems[0] and "not on a table slot" in simulated.problems[0]
    assert simulated.configuration.below == {"a": "table"}


def test_cli_plan_execute_reports_the_simulated_goal_check(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import json

    from hri.cli.main import main

    (tmp_path / "domain.pddl").write_text(DOMAIN)
    (tmp_path / "tower3.pddl").write_text(PROBLEM)
    out = tmp_path / "out.json"
    status = main(["plan", str(tmp_path / "domain.pddl"), str(tmp_path / "tower3.pddl"),
                   "--execute", "--json", str(out)])
    printed = capsys.readouterr().out
    assert status == 0
    assert "final simulated configuration: goal met" in printed
    data = json.loads(out.read_text())
    assert data["execution"]["goal_met"] is True
    assert len(data["execution"]["moves"]) == data["length"]
    assert all(m["ok"] for m in data["execution"]["moves"])


def test_execution_refuses_a_task_without_blocks(tmp_path: Path) -> None:
    from hri.core.errors import ConfigError

    (tmp_path / "domain.pddl").write_text(DOMAIN)
    (tmp_path / "empty.pddl").write_text(
        "(define (problem empty) (:domain blocks) (:objects a - block) (:init (handempty))"
        " (:goal (and (handempty))))")
    domain = parse_domain(tmp_path / "domain.pddl")
    problem = parse_problem(tmp_path / "empty.pddl", domain)
    with pytest.raises(ConfigError, match="has no blocks .* accepts blocks-world tasks only"):
        execute_plan(problem, ())


def test_blocks_cell_raises_on_mujoco_warnings_and_refuses_a_bad_control_period() -> None:
    from hri.core.errors import ConfigError, SimulationError

    robot = panda()
    layout = cell_layout(2)
    blocks = {"a": layout.p_world(0, 0), "b": layout.p_world(1, 0)}
    with pytest.raises(ConfigError, match=r"control period 0\.00075 s is not a whole multiple of "
                       r"the physics timestep 0\.0005 s"):
        BlocksSimulation(robot, blocks, layout, timestep=5e-4, control_period=7.5e-4)
    q_home = np.array((0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785))
    with BlocksSimulation(robot, blocks, layout, q0=q_home) as sim:
        with pytest.raises(SimulationError,
                           match=r"MuJoCo warned at t=0\.000500 s: mjWARN_BADCTRL"):
            sim.step(np.full(robot.dof, 1e12))
        sim.reset(q_home)
        sim.step(np.zeros(robot.dof))  # usable again after reset
        assert sim.time == pytest.approx(5e-4)
        assert sim.held is None and sim.block_speed() < 1e-2


def test_built_in_blocks_domain_is_the_benchmark_domain() -> None:
    from control.planning.domains import BENCHMARKS
    from control.planning.pddl import parse_domain, parse_domain_text

    ours = parse_domain_text(DOMAIN, "blocks.pddl")
    theirs = parse_domain(BENCHMARKS / "ipc2000-blocks" / "domain.pddl")
    assert ours.predicates == theirs.predicates
    assert ours.actions == theirs.actions
