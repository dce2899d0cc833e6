from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from control.arm.kinematics import (
    check_link_lengths,
    forward_kinematics,
    jacobian,
    link_segments,
    tool_pose,
)
from control.arm.robot import Robot
from control.arm.robots import ROBOT_NAMES, get_robot
from control.sim import Simulation, build_mjcf
from control.sim.mjcf import SceneExtras
from control.sim.simulation import acceleration_schedule
from hri.core.errors import ConfigError, InputDataError, SimulationError

ROBOTS: dict[str, Robot] = {name: get_robot(name) for name in ROBOT_NAMES}


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_fk_matches_mujoco_sites_and_geoms(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(1)
    with Simulation(robot, floor=False) as sim:
        for _ in range(10):
            q = robot.random_q(rng)
            sim.reset(q)
            F = forward_kinematics(robot, q)
            np.testing.assert_allclose(sim.frame_positions(), F[:, :3, 3], rtol=0, atol=1e-9)
            np.testing.assert_allclose(sim.frame_poses(), F, rtol=0, atol=1e-9)
            np.testing.assert_allclose(sim.tool_pose(), tool_pose(robot, q), rtol=0, atol=1e-9)
            np.testing.assert_allclose(
                sim.link_capsules(), link_segments(robot, q), rtol=0, atol=1e-9
            )


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_link_length_invariant_holds_in_the_simulator(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(2)
    with Simulation(robot, floor=False) as sim:
        sim.reset(robot.random_q(rng), rng.normal(size=robot.dof))
        for _ in range(50):
            sim.step(rng.uniform(-robot.a_max, robot.a_max))
        p = sim.frame_positions()
        assert check_link_lengths(robot, sim.q, p, tol=1e-9) == ()
        p[-1] += 0.01
        assert check_link_lengths(robot, sim.q, p, tol=1e-9) != ()


@pytest.mark.parametrize("people", [0, 3])
@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_scene_compiles_and_steps_one_second_without_warnings(name: str, people: int) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(3)
    q_mid = 0.5 * (robot.q_min + robot.q_max)
    with Simulation(robot, people_capsules=people) as sim:
        sim.reset(robot.random_q(rng))
        n_periods = round(1.0 / sim.control_period)
        touched = 0
        for k in range(n_periods):
            if people and k % 100 == 0:
                # People wander through the workspace around the arm's current links.
                seg = link_segments(robot, sim.q)[rng.integers(0, robot.dof, size=people)]
                centre = seg.mean(axis=1) + rng.normal(scale=0.1, size=(people, 3))
                axis = rng.normal(size=(people, 3)) * 0.2
                caps = np.stack([centre - axis, centre + axis], axis=1)
                sim.set_person_capsules(
                    caps, rng.uniform(0.05, 0.15, people), rng.normal(size=(people, 3))
                )
            # Random accelerations with a weak pull to the middle of the range (stays sane).
            a = rng.uniform(-1.0, 1.0, robot.dof) * robot.a_max
            a += -4.0 * (sim.q - q_mid) - 2.0 * sim.qd
            sim.step(np.clip(a, -robot.a_max, robot.a_max))
            touched += sum(c.other == "person" for c in sim.contacts())
        assert sim.time == pytest.approx(1.0, abs=1e-9)
        assert np.all(np.isfinite(sim.q))
        if people:
            assert touched > 0, "the people capsules never touched the arm"


def test_control_period_not_a_multiple_of_the_timestep_is_refused() -> None:
    robot = ROBOTS["planar2r"]
    with pytest.raises(ConfigError) as e:
        Simulation(robot, timestep=3e-4, control_period=1e-3)
    assert "control period 0.001 s is not a whole multiple of the physics timestep 0.0003 s" in str(
        e.value
    )
    with pytest.raises(ConfigError, match="needs k >= 2 physics steps per period"):
        Simulation(robot, timestep=1e-3, control_period=1e-3)
    with pytest.raises(ConfigError, match="positive"):
        Simulation(robot, timestep=-1e-3, control_period=1e-3)


@given(n=st.integers(2, 200))
def test_acceleration_schedule_gives_exact_velocity_and_position(n: int) -> None:
    w = acceleration_schedule(n)
    # Semi-implicit Euler over n steps, unit acceleration, from rest, h = 1/n.
    h, q, qd = 1.0 / n, 0.0, 0.0
    for a in w:
        qd += h * a
        q += h * qd
    assert qd == pytest.approx(1.0, abs=1e-12)
    assert q == pytest.approx(0.5, abs=1e-12)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_commanded_accelerations_are_realised(name: str) -> None:
    # Stated tolerance: 1e-9 in q and qd per period (rounding error of inverse dynamics).
    robot = ROBOTS[name]
    rng = np.random.default_rng(4)
    with Simulation(robot, floor=False, timestep=2e-4, control_period=2e-3) as sim:
        T = sim.control_period
        for _ in range(10):
            q, qd = robot.random_q(rng), rng.normal(size=robot.dof)
            qdd = rng.uniform(-robot.a_max, robot.a_max)
            sim.reset(q, qd)
            sim.step(qdd)
            np.testing.assert_allclose(sim.q, q + qd * T + 0.5 * qdd * T**2, rtol=0, atol=1e-9)
            np.testing.assert_allclose(sim.qd, qd + qdd * T, rtol=0, atol=1e-9)
            assert sim.time == pytest.approx(T, abs=1e-12)


def test_gravity_is_on_and_needs_torque() -> None:
    robot = ROBOTS["ur5e"]
    with Simulation(robot, floor=False) as sim:
        q = np.array([0.0, -np.pi / 2 + 0.3, 0.2, 0.0, 0.0, 0.0])
        sim.reset(q)
        sim.step(np.zeros(6))
        np.testing.assert_allclose(sim.q, q, atol=1e-12)
        # Holding the shoulder against gravity takes a real torque (tens of N·m).
        assert abs(sim.applied_torques[1]) > 10.0


def test_contact_with_a_person_reports_link_person_and_relative_speed() -> None:
    robot = ROBOTS["panda"]
    rng = np.random.default_rng(5)
    q = np.array([0.0, 0.3, 0.0, -1.8, 0.0, 1.9, 0.0])
    qd = rng.normal(size=7) * 0.5
    with Simulation(robot, people_capsules=2) as sim:
        sim.reset(q, qd)
        seg = link_segments(robot, q)
        link = 3
        centre = seg[link].mean(axis=0)
        v_person = np.array([0.3, -0.2, 0.1])
        sim.set_person_capsules(
            np.array([[centre - [0, 0.2, 0], centre + [0, 0.2, 0]]]),
            np.array([0.05]),
            v_person[None],
        )
        contacts = [c for c in sim.contacts() if c.other == "person"]
        assert contacts, "a capsule through link 3 must touch it"
        # The Panda's elbow links overlap, so a neighbour may be touched as well.
        assert link in {c.link for c in contacts}
        assert {c.other_index for c in contacts} == {0}
        frames = forward_kinematics(robot, q)
        for c in contacts:
            assert c.distance < 0.0
            F = frames[c.link + 1]  # the DH frame rigidly attached to link c.link
            p_frame = F[:3, :3].T @ (c.p_world - F[:3, 3])
            v_arm = jacobian(robot, q, frame=c.link + 1, p_frame=p_frame)[:3] @ qd
            np.testing.assert_allclose(c.v_rel_world, v_arm - v_person, atol=1e-9)
            assert c.relative_speed == pytest.approx(np.linalg.norm(v_arm - v_person))
            assert c.approach_speed == pytest.approx((v_arm - v_person) @ c.normal_world)
        # Moving the person away ends the contact.
        sim.set_person_capsules(np.zeros((0, 2, 3)), np.zeros(0))
        assert [c for c in sim.contacts() if c.other == "person"] == []


def test_person_capsule_input_is_validated() -> None:
    with Simulation(ROBOTS["planar2r"], people_capsules=1) as sim:
        with pytest.raises(InputDataError, match="2 person capsules given but the scene holds 1"):
            sim.set_person_capsules(np.zeros((2, 2, 3)), np.ones(2))
        with pytest.raises(InputDataError, match="radii must be positive"):
            sim.set_person_capsules(np.zeros((1, 2, 3)), np.zeros(1))
        with pytest.raises(InputDataError, match=r"segments must have shape \(k, 2, 3\)"):
            sim.set_person_capsules(np.zeros((1, 3)), np.ones(1))


def test_mujoco_warnings_raise() -> None:
    robot = ROBOTS["planar2r"]
    with Simulation(robot) as sim:
        with pytest.raises(
            SimulationError, match=r"MuJoCo warned at t=0\.000250 s: mjWARN_BADCTRL"
        ):
            sim.step(np.array([1e12, 0.0]))
        sim.reset()
        sim.step(np.zeros(2))  # usable again after reset


def test_closed_simulation_refuses_use() -> None:
    sim = Simulation(ROBOTS["planar2r"])
    sim.close()
    with pytest.raises(SimulationError, match="closed"):
        sim.step(np.zeros(2))


def test_generated_mjcf_names_frames_tool_and_people() -> None:
    xml = build_mjcf(ROBOTS["ur5e"], people_capsules=2)
    for name in [f"frame_{i}" for i in range(7)] + ["tool", "person0", "person1", "floor"]:
        assert f'name="{name}"' in xml
    with pytest.raises(ConfigError, match="people_capsules must be >= 0"):
        build_mjcf(ROBOTS["ur5e"], people_capsules=-1)


# A free box isolated from everything by its own contact bit, and a weld that can tie it to the
# planar arm's last link.
BOX = SceneExtras(
    worldbody=(
        '<body name="box" pos="0.5 0.2 1.0"><freejoint name="box"/>'
        '<geom name="box" type="box" size="0.02 0.02 0.02" contype="16" conaffinity="16"/></body>',
    ),
    equality=('<weld name="hold" body1="link1" body2="box" active="false"/>',),
)


def test_extra_free_body_falls_and_a_weld_carries_it_with_the_arm() -> None:
    robot = ROBOTS["planar2r"]
    with Simulation(robot, floor=False, extras=BOX) as sim:
        assert sim.body_pose("box")[:3, 3] == pytest.approx([0.5, 0.2, 1.0], abs=1e-12)
        assert not sim.weld_active("hold")
        for _ in range(100):
            sim.step(np.zeros(2))
        # Free fall for 0.1 s: v = −g t, Δz = −g t²/2 (semi-implicit Euler: +g t h/2).
        t = sim.time
        assert sim.free_body_velocity("box") == pytest.approx([0.0, 0.0, -9.81 * t], abs=1e-9)
        dz = float(sim.body_pose("box")[2, 3]) - 1.0
        assert dz == pytest.approx(-0.5 * 9.81 * t * t, abs=9.81 * t * sim.timestep)
        sim.reset()
        assert sim.body_pose("box")[:3, 3] == pytest.approx([0.5, 0.2, 1.0], abs=1e-12)
        for _ in range(50):  # away from the model's reference pose before the weld takes hold
            sim.step(np.array([3.0, -2.0]))
        T_link_box = np.linalg.inv(sim.body_pose("link1")) @ sim.body_pose("box")
        sim.set_weld("hold", True)
        assert sim.weld_active("hold")
        for _ in range(200):
            sim.step(np.array([3.0, -2.0]))
        assert np.linalg.norm(sim.q) > 0.05  # the arm really moved
        moved = np.linalg.inv(sim.body_pose("link1")) @ sim.body_pose("box")
        np.testing.assert_allclose(moved, T_link_box, atol=2e-3)
        sim.set_weld("hold", False)
        z = float(sim.body_pose("box")[2, 3])
        for _ in range(50):
            sim.step(np.zeros(2))
        assert float(sim.body_pose("box")[2, 3]) < z - 1e-3  # released: it falls again


def test_prescribed_arm_realises_the_exact_state_with_one_physics_step_per_period() -> None:
    robot = ROBOTS["panda"]
    rng = np.random.default_rng(6)
    with Simulation(robot, floor=False, extras=BOX, timestep=5e-4, control_period=5e-4,
                    arm_motion="prescribed") as sim:
        assert sim.n_substeps == 1
        q, qd = robot.random_q(rng), rng.normal(size=robot.dof)
        sim.reset(q, qd)
        qdd = rng.uniform(-robot.a_max, robot.a_max)
        for _ in range(4):
            sim.step(qdd)
        t = sim.time
        np.testing.assert_allclose(sim.q, q + qd * t + 0.5 * qdd * t**2, rtol=0, atol=1e-12)
        np.testing.assert_allclose(sim.qd, qd + qdd * t, rtol=0, atol=1e-12)


def test_extras_accessors_and_arm_motion_are_validated() -> None:
    robot = ROBOTS["planar2r"]
    with pytest.raises(ConfigError, match="arm_motion must be one of computed_torque, prescribed"):
        Simulation(robot, arm_motion="teleport")  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="not a whole multiple .* integer k >= 1"):
        Simulation(robot, timestep=5e-4, control_period=7.5e-4, arm_motion="prescribed")
    with pytest.raises(ConfigError, match="does not compile"):
        Simulation(robot, extras=SceneExtras(worldbody=('<geom name="bad" type="nosuch"/>',)))
    with Simulation(robot, extras=BOX) as sim:
        with pytest.raises(InputDataError, match="no body named 'crate'; it has .*'box'"):
            sim.body_pose("crate")
        with pytest.raises(InputDataError, match="body 'link0' has no free joint"):
            sim.free_body_velocity("link0")
        with pytest.raises(InputDataError, match="no weld named 'grip'; it has \\['hold'\\]"):
            sim.set_weld("grip", True)
