"""The arm refuses a command built on old perception: a delayed or replayed one (a signed
command captured on the wire and sent to an arm that restarted since, whose sequence filter
starts empty, carries its old camera stamp)."""

from __future__ import annotations

import numpy as np
import pytest

from control.arm.robots import get_robot
from control.tasks.cycle import WaypointCycle
from hri.core.errors import ConfigError
from hri.core.messages import SpeedCommand
from hri.pipeline.config import ControllerConfig, TaskConfig, from_mapping
from hri.pipeline.nodes.arm_watchdog import ArmWatchdog
from hri.pipeline.nodes.simulation import SimulationNode


def _go(stamp_s: float, brake: bool = False) -> SpeedCommand:
    return SpeedCommand(stamp_s=stamp_s, time_scale=0.0 if brake else 1.0,
                        link_speed=np.full(7, 0.0 if brake else 2.0), brake=brake)


def test_the_watchdog_refuses_late_and_stale_commands_but_never_a_brake() -> None:
    w = ArmWatchdog(command_timeout_s=0.05, max_command_age_s=0.5)
    assert w.check(_go(9.8), received_at_s=9.99, now_s=10.0) == "none"
    assert w.check(None, received_at_s=10.0, now_s=10.0) == "timed_out"
    assert w.check(_go(9.9), received_at_s=9.9, now_s=10.0) == "timed_out"
    assert w.check(_go(9.4), received_at_s=10.0, now_s=10.0) == "stale_perception"
    assert w.check(_go(9.4, brake=True), received_at_s=10.0, now_s=10.0) == "none"




@pytest.mark.parametrize("age_s", [0.1, 2.0])
def test_the_simulated_arm_moves_only_on_commands_built_on_recent_perception(age_s: float
                                                                             ) -> None:
    robot = get_robot("panda")
    cfg = ControllerConfig()
    task = WaypointCycle.for_task(robot, TaskConfig(kind="waypoints"))
    sim = SimulationNode(robot, cfg, task, None, keep_series=False)
    try:
        start = 10.0
        T = cfg.period_s
        for k in range(60):  # each period a command whose camera stamp is age_s old
            now = start + k * T
            sim.offer_command(SpeedCommand(stamp_s=now - age_s, time_scale=1.0,
                                           link_speed=np.full(7, 2.0)), now)
            sim.step(now)
        speed = float(np.abs(sim.sim.qd).max())
        if age_s < cfg.max_command_age_s:
            assert speed > 0.05 and sim.stats.stale_commands == 0
        else:  # a replayed command: refused every period, the arm stays at rest
            assert speed == 0.0 and sim.stats.stale_commands == 60
    finally:
        sim.close()


def test_a_command_age_limit_that_would_refuse_the_controller_or_admit_replays_is_refused(
        ) -> None:
    with pytest.raises(ConfigError, match=r"max_command_age_s = 0.2 s refuses"):
        from_mapping({"controller": {"max_command_age_s": 0.2}})  # perception age 0.3 s
    with pytest.raises(ConfigError, match=r"\[controller\]\.max_command_age_s"):
        from_mapping({"controller": {"max_command_age_s": 5.0}})
    cfg = from_mapping({"controller": {"max_command_age_s": 0.4}})
    assert cfg.controller.max_command_age_s == 0.4
    # not given: it follows a longer perception age limit
    long = from_mapping({"safety": {"max_perception_age_s": 1.0}})
    assert long.controller.max_command_age_s == pytest.approx(1.2)
