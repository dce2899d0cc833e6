from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from control.arm.robots import get_robot
from control.tasks.reach import ReachConfig, run_reach
from hri.cli.main import main


@pytest.mark.parametrize(("robot", "mode", "controller"), [
    ("planar2r", "parallel", "max-admissible"),
    ("planar2r", "sequential", "seed"),
    ("cartesian3p", "sequential", "max-admissible"),
    ("arm4", "parallel", "seed"),
])
def test_hri_sim_reach(robot: str, mode: str, controller: str, tmp_path: Path,
                       capsys: pytest.CaptureFixture[str]) -> None:
    out_json = tmp_path / "r.json"
    rc = main(["sim", "--robot", robot, "--task", "reach", "--seed", "2", "--mode", mode,
               "--controller", controller, "--json", str(out_json)])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "safety invariant held at every cycle: yes" in out
    assert "runtime monitor: 0 mismatch(es)" in out
    res = json.loads(out_json.read_text())
    assert res["arrived"] and res["invariant_held"]
    assert res["joint_error"] <= 1e-4 + res["tolerance"]
    # The printed target is the forward kinematics of the joint target.
    assert res["cycles"] > 10 and res["monitor"]["cycles_checked"] == res["cycles"] - 1


def test_reach_on_a_seven_dof_arm_keeps_links_apart() -> None:
    robot = get_robot("panda")
    result = run_reach(robot, np.random.default_rng(5), mode="parallel",
                       config=ReachConfig(T=0.004, sub_period=0.001, max_cycles=6000))
    assert result.invariant_held, result.violations
    assert result.arrived
    assert result.tool_error < 1e-3
    assert math.isfinite(result.min_gap) and result.min_gap >= 0.0


def test_seed_controller_stall_is_reported_in_simulation(
        capsys: pytest.CaptureFixture[str]) -> None:
    # arm4's wrist has a large A, so its stall distance (A + B)·A·T²/(2B) exceeds the 1e-4 tol.
    rc = main(["sim", "--robot", "arm4", "--controller", "seed", "--seed", "3"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "arrived: no (stalled at rest short of the target: the seed controller's liveness" in out
    assert "safety invariant held at every cycle: yes" in out
    rc = main(["sim", "--robot", "arm4", "--controller", "max-admissible", "--seed", "3"])
    assert rc == 0 and "arrived: yes" in capsys.readouterr().out


def test_seed_2r_example_in_mujoco(capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(["sim", "--robot", "planar2r", "--task", "seed-2r", "--mode", "parallel"])
    err = capsys.readouterr().err
    assert rc == 2
    assert "parallel motion refused" in err and "link 2 folds onto link 1" in err
    rc = main(["sim", "--robot", "planar2r", "--task", "seed-2r", "--mode", "sequential"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "arrived: yes" in out and "safety invariant held at every cycle: yes" in out
    with pytest.raises(SystemExit):
        main(["sim", "--task", "wave"])
    assert main(["sim", "--robot", "panda", "--task", "seed-2r"]) == 2
    assert "task 'seed-2r' needs --robot planar2r" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["planar2r", "panda"])
def test_weak_brake_in_mujoco_trips_monitor_and_stops_short(name: str) -> None:
    robot = get_robot(name)
    result = run_reach(robot, np.random.default_rng(1), mode="parallel",
                       config=ReachConfig(brake_fault=0.8, max_cycles=20000))
    assert result.monitor["tripped"]
    assert result.extra["stopped_by_monitor"]
    # No joint passed its target and every joint invariant held (checked inside each cycle).
    assert result.invariant_held, result.violations
    faithful = run_reach(robot, np.random.default_rng(1), mode="parallel")
    assert not faithful.monitor["tripped"] and faithful.arrived


def test_unknown_robot_message(capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(["sim", "--robot", "r2d2"])
    assert rc == 2
    assert "r2d2" in capsys.readouterr().err
