"""The virtual stereo camera: its calibration matches MuJoCo's images, and the real SGBM stage
on the rendered pair finds the scenario's people (and, self-filtered, not the arm)."""

from __future__ import annotations

import numpy as np
import pytest

from control.safety.hitboxes import HitboxArrays
from control.safety.occupancy import RobotCapsules, UnexplainedOccupancy, UnexplainedParams
from control.sim.oracle import true_capsules
from control.sim.stereo_camera import StereoCameraSpec, StereoRenderer
from control.tasks.pick_place import pick_place_task
from hri.core.errors import ConfigError
from hri.evaluation.scenarios.people import generate
from perception.depth.stage import DepthParams, DepthStage
from perception.stereo import RectifiedGeometry

NONE = (np.zeros((0, 2, 3)), np.zeros(0))


@pytest.fixture(scope="module")
def renderer() -> StereoRenderer:
    with StereoRenderer(pick_place_task().robot) as r:
        yield r  # type: ignore[misc]


def test_calibration_projects_where_mujoco_draws(renderer: StereoRenderer) -> None:
    rig = renderer.spec.rig()
    assert RectifiedGeometry.from_rig(rig).baseline == pytest.approx(renderer.spec.baseline)
    q = pick_place_task().waypoints[0]
    empty = renderer.render(q, *NONE)
    for p in (np.array([1.6, 0.3, 1.2]), np.array([2.4, -0.8, 0.5])):
        seg = np.stack([p, p + [0.0, 0.0, 1e-4]])[None]
        with_ball = renderer.render(q, seg, np.array([0.1]))
        for k, cam in enumerate(rig):
            diff = np.abs(with_ball[k].astype(int) - empty[k].astype(int)).sum(axis=2) > 20
            v, u = np.nonzero(diff)
            assert len(u) > 40
            np.testing.assert_allclose([u.mean(), v.mean()], cam.project(p[None])[0], atol=1.0)


def test_sgbm_on_the_rendered_pair_finds_the_person(renderer: StereoRenderer) -> None:
    task = pick_place_task()
    person = generate("reacher", np.random.default_rng(3), 12.0, 0.05,
                      workspace=task.workspace())
    truth = true_capsules([person])
    i = int(6.0 / 0.05)
    seg = np.stack([truth.p0[i], truth.p1[i]], axis=1)
    stage = DepthStage(renderer.spec.rig(), DepthParams(scale=1.0))
    res = stage(*renderer.render(task.waypoints[0], seg, truth.radius), stamp_s=6.0,
                frame_index=i)
    pts = res.cloud.points.astype(np.float64)
    hb = truth.at(i, 6.0)
    ab = hb.p1 - hb.p0
    t = np.clip(np.einsum("phk,hk->ph", pts[:, None] - hb.p0, ab)
                / np.maximum(np.einsum("hk,hk->h", ab, ab), 1e-12), 0, 1)
    surface = (np.linalg.norm(pts[:, None] - (hb.p0 + t[..., None] * ab), axis=2)
               - hb.radius).min(axis=1)
    on_person = np.abs(surface) < 0.15
    assert on_person.sum() > 150
    # Voxel centroids of a curved surface sit a little inside it: a few cm.
    assert np.median(np.abs(surface[on_person])) < 0.03


def test_rendered_person_is_unknown_occupancy_and_the_arm_is_not(
        renderer: StereoRenderer) -> None:
    task = pick_place_task()
    robot = task.robot
    stage = DepthStage(renderer.spec.rig(), DepthParams(scale=1.0))
    params = UnexplainedParams()
    q_work = task.waypoints[3]

    def arm(q: np.ndarray) -> RobotCapsules:
        return RobotCapsules.at(robot, q, params.self_margin)

    # The background of the empty cell, captured while the arm runs its cycle (a single pose
    # would leave the floor it hides out of the background).
    frames = [(stage(*renderer.render(q, *NONE), stamp_s=0.0, frame_index=k).cloud, arm(q))
              for k, q in enumerate(task.waypoints)]
    bg = UnexplainedOccupancy.background_of(frames, params)
    occ = UnexplainedOccupancy(params, bg)
    # The empty cell with the arm between waypoints: nothing unexplained once it is filtered.
    q_mid = 0.5 * (task.waypoints[2] + q_work)
    moved = stage(*renderer.render(q_mid, *NONE), stamp_s=1.0, frame_index=2).cloud
    clean = occ(moved, HitboxArrays.empty(1.0), arm(q_mid))
    assert clean.valid and len(clean.hitboxes) == 0, clean.counts
    blind = occ(moved, HitboxArrays.empty(1.0), None)
    assert len(blind.hitboxes) >= 1  # without the self-filter the arm is unexplained
    # A person at the table edge the network never saw: covered by an UNKNOWN capsule.
    person = generate("leaner", np.random.default_rng(5), 12.0, 0.05,
                      workspace=task.workspace())
    truth = true_capsules([person])
    i = int(np.argmin(truth.p0[:, :, 0].min(axis=1)))  # nearest the arm
    seg = np.stack([truth.p0[i], truth.p1[i]], axis=1)
    seen = occ(stage(*renderer.render(q_work, seg, truth.radius), stamp_s=2.0,
                     frame_index=3).cloud, HitboxArrays.empty(2.0), arm(q_work))
    assert seen.valid and len(seen.hitboxes) >= 1
    hb = seen.hitboxes
    head = 0.5 * (truth.p0[i, 0] + truth.p1[i, 0])  # the head capsule's centre (COCO nose)
    gaps = []
    for a, b, r in zip(hb.p0, hb.p1, hb.radius, strict=True):
        s = float(np.clip((head - a) @ (b - a) / max(float((b - a) @ (b - a)), 1e-12), 0, 1))
        gaps.append(float(np.linalg.norm(head - (a + s * (b - a))) - r))
    assert min(gaps) < 0.05
    msg = seen.to_message()
    assert msg.voxels > 50 and all(not h.measured for h in msg.hitboxes)


def test_spec_refuses_bad_geometry() -> None:
    with pytest.raises(ConfigError, match="stereo baseline is 0.0 m"):
        StereoCameraSpec(baseline=0.0)
    with pytest.raises(ConfigError, match="looks along its up direction"):
        StereoCameraSpec(position=(0.0, 0.0, 3.0), target=(0.0, 0.0, 0.0))
