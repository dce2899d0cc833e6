"""The violation oracle on constructed cases: real MuJoCo contacts and ground-truth separation."""

from __future__ import annotations

import numpy as np

from control.arm.kinematics import link_segments
from control.safety.hitboxes import HitboxArrays
from control.safety.pairs import SafetyParams
from control.sim import Simulation
from control.sim.oracle import Oracle, true_capsules
from control.tasks.pick_place import pick_place_task
from hri.core.messages import BodyRegion
from hri.evaluation.scenarios.people import generate

REGIONS = np.array([int(BodyRegion.FACE), int(BodyRegion.HAND)])


def _contacts_with_sphere_at_tool(offset: float) -> list[tuple[int, int]]:
    """Place one person sphere (index 0) overlapping the tool link; return (link, index)s."""
    task = pick_place_task()
    with Simulation(task.robot, people_capsules=1, timestep=0.002, control_period=0.004,
                    floor=False) as sim:
        q = task.waypoints[0]
        sim.reset(q)
        tip = link_segments(task.robot, q)[-1, 1]
        centre = tip + np.array([0.0, 0.0, offset])
        sim.set_person_capsules(np.stack([centre, centre])[None], np.array([0.08]))
        return [(c.link, c.other_index) for c in sim.contacts() if c.other == "person"]


def test_head_contact_while_moving_is_flagged_and_a_slow_hand_contact_is_not() -> None:
    touching = _contacts_with_sphere_at_tool(0.05)
    assert touching, "the constructed sphere must touch the arm in MuJoCo"
    assert not _contacts_with_sphere_at_tool(0.6)
    link, _ = touching[0]
    params = SafetyParams()
    hand_limit = params.regions[BodyRegion.HAND].contact_speed
    # The same MuJoCo contact, judged as a face (index 0) or as a hand (index 1).
    face = Oracle(params=params, T_r=0.04)
    face.check_contacts(1.0, [(link, 0, 0.2, 0.1)], REGIONS)
    assert [v.kind for v in face.violations] == ["head-contact"]
    hand = Oracle(params=params, T_r=0.04)
    hand.check_contacts(1.0, [(link, 1, 0.5, 0.8 * hand_limit)], REGIONS)
    assert hand.violations == []
    fast = Oracle(params=params, T_r=0.04)
    fast.check_contacts(1.0, [(link, 1, 1.5, 1.1 * hand_limit)], REGIONS)
    assert [v.kind for v in fast.violations] == ["contact-speed"]


def test_contact_with_an_arm_at_rest_is_not_the_robots_violation_and_onsets_count_once() -> None:
    oracle = Oracle(params=SafetyParams(), T_r=0.04)
    oracle.check_contacts(0.0, [(6, 0, 0.0, 0.3)], REGIONS)  # a face touches an arm at rest
    assert oracle.violations == []
    oracle.check_contacts(0.1, [(5, 0, 0.3, 0.3)], REGIONS)
    oracle.check_contacts(0.2, [(5, 0, 0.3, 0.3)], REGIONS)  # the same episode
    assert len(oracle.violations) == 1


def _face(x: float, region: BodyRegion) -> HitboxArrays:
    p = np.array([[x, 0.0, 1.0]])
    z = np.zeros((1, 3))
    return HitboxArrays(p0=p, p1=p.copy(), radius=np.array([0.1]), region=np.array([int(region)]),
                        v0=z, v1=z.copy(), speed_sigma=np.zeros(1), measured=np.ones(1, bool),
                        track_id=np.zeros(1, np.int64), stamp_s=0.0)


def test_separation_below_s_p_while_moving_is_flagged_by_region() -> None:
    seg = np.array([[[-0.3, 0.0, 1.0], [0.0, 0.0, 1.0]]])
    radii = np.array([0.05])
    params = SafetyParams()
    cases = {  # (hitbox centre x, region, link speed) -> violation expected
        (0.25, BodyRegion.FACE, 0.5): True,     # 10 cm from a face at 0.5 m/s
        (1.5, BodyRegion.FACE, 0.5): False,     # far away
        (0.25, BodyRegion.FACE, 0.0): False,    # at rest
        (0.25, BodyRegion.HAND, 0.3): False,    # a hand may be approached below its speed
        (0.25, BodyRegion.HAND, 2.0): True,     # but not faster than its contact speed
    }
    for (x, region, v), expected in cases.items():
        oracle = Oracle(params=params, T_r=0.04)
        oracle.check_separation(0.0, seg, radii, np.array([v]), np.array([3.0]),
                                _face(x, region))
        assert bool(oracle.violations) == expected, (x, region, v)


def test_true_capsules_follow_the_people() -> None:
    person = generate("walker", np.random.default_rng(0), 4.0, 0.004)
    caps = true_capsules([person, person])
    assert caps.n_hitboxes == 40 and caps.p0.shape == (person.n_samples, 40, 3)
    # Hitbox 4 (trunk core) runs neck → mid-hip; it moves with the body.
    np.testing.assert_allclose(caps.p0[:, 4], person.keypoints[:, 1])
    np.testing.assert_allclose(caps.v0[:, 4], person.velocity[:, 1])


def test_arm_motion_is_judged_from_the_plants_actual_joint_state() -> None:
    # One rule for the suite and the pipeline: MuJoCo's q, q̇ through the kinematics.
    from control.sim.oracle import (
        ARM_MOTION,
        MOVING_SPEED,
        arm_link_speeds,
        arm_moving,
    )

    task = pick_place_task()
    robot = task.robot
    dq = task.waypoints[1] - task.waypoints[0]
    with Simulation(robot, people_capsules=1, timestep=0.002, control_period=0.004,
                    floor=False, arm_motion=ARM_MOTION) as sim:
        sim.reset(task.waypoints[0])
        assert not arm_moving(arm_link_speeds(robot, sim.q, sim.qd))
        for _ in range(20):
            sim.step(0.5 * dq)  # accelerate along the first segment
        q, qd = sim.q, sim.qd
        speeds = arm_link_speeds(robot, q, qd)
        # Against a finite difference of the links over a short real step of the plant.
        before = link_segments(robot, q)
        sim.step(np.zeros_like(q))
        after = link_segments(robot, sim.q)
        moved = np.linalg.norm(after - before, axis=2).max(axis=1) / 0.004
        np.testing.assert_allclose(speeds, moved, rtol=0.02, atol=1e-4)
    assert arm_moving(speeds) and speeds.max() > 5 * MOVING_SPEED
    assert not arm_moving(np.full(7, MOVING_SPEED)) and arm_moving(np.array([2 * MOVING_SPEED]))
