"""Where the arm stands in a recording without a reference: beside the people perception sees.

With a reference skeleton the arm is placed from it (`hri.pipeline.scene.place_robot`). A
user's own recording has none, and the fixed default base may stand inside the people (a
replay then only ever stops). Here the cell's own perception stage runs over the recording's
first second; the arm goes at ``[robot].offset_m`` from the centre of the people it saw,
facing them, or the run is refused in one line naming ``[robot]`` (nobody seen, or a person
within `MIN_CLEARANCE_M` of that base).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.arm.robots import get_robot
from hri.core.errors import ConfigError
from hri.core.messages import KEYPOINT_NAMES
from hri.pipeline.config import CellConfig, RobotConfig

FloatArray = NDArray[np.float64]

OPENING_S = 1.0
"""Play time perceived before placing the arm [s]."""
MIN_CLEARANCE_M = 0.5
"""Least horizontal distance from the base to any keypoint seen in the opening [m]."""
_HIPS = (KEYPOINT_NAMES.index("r_hip"), KEYPOINT_NAMES.index("l_hip"))


@dataclass(frozen=True)
class OpeningPeople:
    """What perception saw in the opening: each track's mean hip and every keypoint.

    hips: (P, 3) mean hip position per track [m, world]; points: (N, 3) every valid keypoint;
    frames: perception frames run; seconds: play time covered [s].
    """

    hips: FloatArray
    points: FloatArray
    frames: int
    seconds: float


def perceive_opening(cfg: CellConfig, seconds: float = OPENING_S) -> OpeningPeople:
    """Run the cell's perception stage (no transport) over the first ``seconds`` of its source."""
    from hri.pipeline.nodes.perception import PerceptionNode, make_detector
    from hri.pipeline.nodes.source import RecordingSource

    views = cfg.perception.views or cfg.source.views
    probe = RecordingSource(cfg.source.path, views=views, image_scale=cfg.source.image_scale)
    ticks = max(1, math.ceil(seconds * probe.fps))
    src = RecordingSource(cfg.source.path, views=views, image_scale=cfg.source.image_scale,
                          max_ticks=ticks)
    node = PerceptionNode(cfg.perception, src.rig,
                          make_detector(cfg.perception, src.recording, cfg.source.image_scale,
                                        src.rig, src.fps))
    by_track: dict[int, list[FloatArray]] = {}
    points: list[FloatArray] = []
    frames = 0
    for item in src:
        if item.tick % cfg.perception.every:
            continue
        frames += 1
        for s in node.step(item).skeletons.skeletons:
            points.append(s.keypoints[s.valid])
            hips = [s.keypoints[j] for j in _HIPS if s.valid[j]]
            centre = np.mean(hips, axis=0) if hips else np.mean(s.keypoints[s.valid], axis=0)
            by_track.setdefault(s.track_id, []).append(np.asarray(centre, dtype=np.float64))
    hips_out = np.array([np.mean(v, axis=0) for v in by_track.values()]).reshape(-1, 3)
    pts = np.concatenate(points) if points else np.zeros((0, 3))
    return OpeningPeople(hips_out, pts, frames, ticks / src.fps)


def place_beside_people(cfg: RobotConfig, people: OpeningPeople, recording: str) -> Robot:
    """Return the robot at ``offset_m`` from the people's centre, facing it; refuse when unsafe.

    The base's z is ``offset_m[2]`` (the floor, z = 0, plus the offset), as with a reference.
    """
    where = f"recording {recording!r} has no reference skeleton"
    if len(people.hips) == 0:
        raise ConfigError(f"[robot] placement = \"beside-person\": {where} and nobody was "
                          f"perceived in its first {people.seconds:.1f} s; set [robot] placement "
                          "= \"fixed\" with base_xyz")
    centre = people.hips.mean(axis=0)
    base = np.array([centre[0] + cfg.offset_m[0], centre[1] + cfg.offset_m[1], cfg.offset_m[2]])
    gaps = np.linalg.norm(people.points[:, :2] - base[:2], axis=1)
    if gaps.size and float(gaps.min()) < MIN_CLEARANCE_M:
        raise ConfigError(f"[robot] placement = \"beside-person\": {where}; at offset_m = "
                          f"{list(cfg.offset_m)} from the {len(people.hips)} people perceived in "
                          f"its first {people.seconds:.1f} s the base would stand "
                          f"{float(gaps.min()):.2f} m from one of them (at least "
                          f"{MIN_CLEARANCE_M} m needed); set [robot] offset_m, or placement = "
                          "\"fixed\" with base_xyz")
    from hri.pipeline.scene import T_yaw

    yaw = math.atan2(centre[1] - base[1], centre[0] - base[0])
    return replace(get_robot(cfg.name),
                   T_world_base=T_yaw(float(base[0]), float(base[1]), float(base[2]), yaw))
