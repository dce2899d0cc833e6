"""Unexplained occupancy: the depth voxels no background, robot link or skeleton explains.

The safety model's depth stage. Each `DepthCloud` (perception's occupied voxels in the world)
loses, in order, the voxels of the empty cell (`Background`: captured at start or from a
background recording, dilated against stereo noise), those on the robot's own links (its
link capsules at the arm state of the frame, inflated: the self-filter) and those inside the
people's hitboxes. What remains is occupancy nothing explains — a person the pose network
missed, behind a shelf, crouching, in odd clothing — and becomes UNKNOWN capsules
(`heatmap.cluster_capsules`) that the rules guard like a person of unknown speed (the ISO
13855 bound: unmeasured hitboxes). A camera sees only the front of a body, so each capsule
also covers the stretch ``shadow`` behind its points along their viewing rays.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.arm.robot import Robot
from control.safety.heatmap import OccupancyParams, cluster_capsules, near_capsules
from control.safety.hitboxes import HitboxArrays
from hri.core.errors import ConfigError
from hri.core.messages import DepthCloud, Occupancy

FloatArray = NDArray[np.float64]
KeyArray = NDArray[np.int64]

_OFFSET = 1 << 20
"""Voxel indices are packed into one int64 as three 21-bit fields (±1 M voxels per axis)."""


def voxel_keys(points: FloatArray, voxel_size: float) -> KeyArray:
    """Pack the voxel index of each point (N, 3) [m] into one int64 key (N,)."""
    idx = np.floor(np.asarray(points, dtype=np.float64) / voxel_size).astype(np.int64)
    idx = np.clip(idx + _OFFSET, 0, 2 * _OFFSET - 1)
    keys: KeyArray = (idx[:, 0] << 42) | (idx[:, 1] << 21) | idx[:, 2]
    return keys


@dataclass(frozen=True, eq=False)
class Background:
    """The empty cell as a sorted set of voxel keys (already dilated), voxel_size [m]."""

    keys: KeyArray
    voxel_size: float
    frames: int

    def contains(self, points: FloatArray) -> NDArray[np.bool_]:
        """Which points (N, 3) [m] lie in a background voxel."""
        k = voxel_keys(points, self.voxel_size)
        if not self.keys.size:
            return np.zeros(k.shape[0], dtype=bool)
        pos = np.minimum(np.searchsorted(self.keys, k), self.keys.size - 1)
        result: NDArray[np.bool_] = self.keys[pos] == k
        return result


@dataclass
class BackgroundBuilder:
    """Accumulates the empty cell's occupied voxels over frames, then dilates them.

    dilation: voxels added around each occupied one per axis (SGBM's depth noise grows with
    distance; one voxel of 5 cm covers it to ~3 m with the cell's stereo pair).
    """

    voxel_size: float
    dilation: int = 1
    _keys: list[KeyArray] = field(default_factory=list)

    def add(self, points: FloatArray) -> None:
        """Add one frame's points (N, 3) [m, world] (already without the robot's links)."""
        self._keys.append(np.unique(voxel_keys(points, self.voxel_size)))

    @property
    def frames(self) -> int:
        """Frames added so far."""
        return len(self._keys)

    def build(self) -> Background:
        """Return the background of the frames added (dilated)."""
        if not self._keys:
            return Background(np.zeros(0, np.int64), self.voxel_size, 0)
        keys = np.unique(np.concatenate(self._keys))
        d = self.dilation
        fields_ = np.stack([(keys >> 42) & 0x1FFFFF, (keys >> 21) & 0x1FFFFF, keys & 0x1FFFFF],
                           axis=1)
        r = np.arange(-d, d + 1)
        offsets = np.stack(np.meshgrid(r, r, r, indexing="ij"), axis=-1).reshape(-1, 3)
        grown = (fields_[:, None, :] + offsets[None]).reshape(-1, 3)
        grown = np.clip(grown, 0, 2 * _OFFSET - 1)
        packed = np.unique((grown[:, 0] << 42) | (grown[:, 1] << 21) | grown[:, 2])
        return Background(packed, self.voxel_size, len(self._keys))


@dataclass(frozen=True)
class RobotCapsules:
    """The robot's link capsules for the self-filter: p0, p1 (n, 3) [m, world], radius (n,) [m]."""

    p0: FloatArray
    p1: FloatArray
    radius: FloatArray

    @staticmethod
    def at(robot: Robot, q: FloatArray, margin: float) -> RobotCapsules:
        """Return the links at joint values q, each radius grown by margin [m]."""
        seg = link_segments(robot, np.asarray(q, dtype=np.float64))
        return RobotCapsules(seg[:, 0].copy(), seg[:, 1].copy(), robot.radii + margin)

    @staticmethod
    def swept(robot: Robot, q: FloatArray, qd: FloatArray, dt: float, margin: float
              ) -> RobotCapsules:
        """Return the links at q and at q + qd·dt (a state dt [s] from the depth frame's).

        Both poses' capsules, grown by margin [m]: the arm between its measured state and the
        frame moves along qd (a constant-velocity stretch; the margin covers the rest).
        """
        q0 = np.asarray(q, dtype=np.float64)
        a = RobotCapsules.at(robot, q0, margin)
        if dt == 0.0:
            return a
        q1 = np.clip(q0 + np.asarray(qd, dtype=np.float64) * dt, robot.q_min, robot.q_max)
        b = RobotCapsules.at(robot, q1, margin)
        return RobotCapsules(np.concatenate([a.p0, b.p0]), np.concatenate([a.p1, b.p1]),
                             np.concatenate([a.radius, b.radius]))


@dataclass(frozen=True)
class UnexplainedParams:
    """Settings of the unexplained-occupancy stage (metres).

    self_margin: the robot's link capsules grow by this (its depth noise and model error);
    explained_margin: the hitboxes grow by this; shadow: each capsule covers this stretch
    behind its points along their viewing rays; min_valid_fraction: a depth frame with fewer
    valid pixels is invalid (a covered lens, a blinded camera); background_dilation: voxels
    grown around the background per axis; clusters: DBSCAN and capsule settings
    (`heatmap.OccupancyParams`; no floor removal: the background holds the floor);
    roi_min, roi_max: the monitored box [m, world] (points outside are ignored), or None.
    """

    self_margin: float = 0.08
    explained_margin: float = 0.05
    shadow: float = 0.3
    min_valid_fraction: float = 0.2
    background_dilation: int = 1
    clusters: OccupancyParams = field(
        default_factory=lambda: OccupancyParams(voxel_size=0.05, floor="none",
                                                dbscan_eps=0.09, dbscan_min_points=4,
                                                min_cluster_points=10))
    roi_min: tuple[float, float, float] | None = None
    roi_max: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        for name in ("self_margin", "explained_margin", "shadow"):
            if not getattr(self, name) >= 0.0:
                raise ConfigError(f"occupancy {name} is {getattr(self, name)} m; accepted: >= 0")
        if not 0.0 <= self.min_valid_fraction <= 1.0:
            raise ConfigError(f"occupancy min_valid_fraction is {self.min_valid_fraction}; "
                              "accepted: [0, 1]")
        if self.background_dilation < 0:
            raise ConfigError(f"occupancy background_dilation is {self.background_dilation}; "
                              "accepted: an integer >= 0")
        if (self.roi_min is None) != (self.roi_max is None):
            raise ConfigError("occupancy roi_min and roi_max go together; give both or neither")
        if self.roi_min is not None and self.roi_max is not None and not all(
                a < b for a, b in zip(self.roi_min, self.roi_max, strict=True)):
            raise ConfigError(f"occupancy roi_min {self.roi_min} must lie below roi_max "
                              f"{self.roi_max} on every axis")


@dataclass(frozen=True, eq=False)
class OccupancyResult:
    """One depth frame judged: the UNKNOWN capsules, the unexplained points, why it is invalid.

    points: (M, 3) [m, world] the unexplained voxels; counts: voxels in, and removed as
    background, robot, people, outside the box; reason: "" when valid, else why not.
    """

    hitboxes: HitboxArrays
    points: FloatArray
    frame_index: int
    valid: bool
    reason: str
    counts: dict[str, int]

    def to_message(self) -> Occupancy:
        """Return the message the safety node publishes."""
        if not self.valid:
            return Occupancy(stamp_s=self.hitboxes.stamp_s, frame_index=self.frame_index,
                             valid=False)
        msg = self.hitboxes.to_message()
        return Occupancy(stamp_s=self.hitboxes.stamp_s, frame_index=self.frame_index,
                         hitboxes=msg.hitboxes, voxels=int(self.points.shape[0]),
                         points=self.points.astype(np.float32))


def _invalid(cloud: DepthCloud, reason: str, counts: dict[str, int]) -> OccupancyResult:
    return OccupancyResult(HitboxArrays.empty(cloud.stamp_s), np.zeros((0, 3)),
                           cloud.frame_index, False, reason, counts)


class UnexplainedOccupancy:
    """Depth clouds → unexplained occupancy (module docstring), one frame at a time.

    background: the empty cell, or None to capture it from the first ``capture_frames``
    clouds (the cell must be empty of people then; the robot is filtered out first); until
    the capture is complete every frame is invalid ("capturing the background").
    """

    def __init__(self, params: UnexplainedParams | None = None,
                 background: Background | None = None, *, capture_frames: int = 0) -> None:
        self.params = params if params is not None else UnexplainedParams()
        if background is None and capture_frames < 1:
            raise ConfigError("occupancy needs a background: give one, or capture_frames >= 1 "
                              "to capture it from the first depth frames of the empty cell")
        self.background = background
        self.capture_frames = capture_frames
        self._builder = BackgroundBuilder(self.params.clusters.voxel_size,
                                          self.params.background_dilation)

    @staticmethod
    def background_of(clouds: Iterable[tuple[DepthCloud, RobotCapsules | None]],
                      params: UnexplainedParams | None = None) -> Background:
        """Build a background from clouds of the empty cell (each with its robot capsules)."""
        p = params if params is not None else UnexplainedParams()
        builder = BackgroundBuilder(p.clusters.voxel_size, p.background_dilation)
        for cloud, robot in clouds:
            builder.add(_without_robot(np.asarray(cloud.points, np.float64), robot))
        return builder.build()

    def __call__(self, cloud: DepthCloud, people: HitboxArrays,
                 robot: RobotCapsules | None) -> OccupancyResult:
        """Judge one cloud.

        people: the hitboxes of (or just before) its frame; robot: the self-filter's capsules
        at its stamp, None when no arm state is known (then the arm's own points stay
        unexplained: the fail-safe side).
        """
        p = self.params
        pts = np.asarray(cloud.points, dtype=np.float64)
        counts = {"voxels": int(pts.shape[0])}
        if cloud.valid_fraction < p.min_valid_fraction:
            return _invalid(cloud, f"{cloud.valid_fraction:.0%} of the pair's pixels have a "
                            f"depth, fewer than min_valid_fraction {p.min_valid_fraction:.0%}",
                            counts)
        if self.background is None:
            self._builder.add(_without_robot(pts, robot))
            if self._builder.frames >= self.capture_frames:
                self.background = self._builder.build()
            return _invalid(cloud, f"capturing the background ({self._builder.frames} of "
                            f"{self.capture_frames} frames)", counts)
        if p.roi_min is not None and p.roi_max is not None:
            inside = np.all((pts >= p.roi_min) & (pts <= p.roi_max), axis=1)
            counts["outside"] = int((~inside).sum())
            pts = pts[inside]
        bg = self.background.contains(pts) if pts.shape[0] else np.zeros(0, bool)
        counts["background"] = int(bg.sum())
        pts = pts[~bg]
        n = pts.shape[0]
        pts = _without_robot(pts, robot)
        counts["robot"] = n - pts.shape[0]
        n = pts.shape[0]
        if len(people) and n:
            pts = pts[~near_capsules(pts, people.p0, people.p1,
                                     people.radius + p.explained_margin)]
        counts["people"] = n - pts.shape[0]
        extra = None
        if p.shadow > 0.0 and pts.shape[0]:
            ray = pts - np.asarray(cloud.viewpoint)[None]
            ray /= np.maximum(np.linalg.norm(ray, axis=1, keepdims=True), 1e-9)
            steps = np.linspace(0.0, p.shadow, max(2, int(np.ceil(
                p.shadow / p.clusters.voxel_size)) + 1))[1:]
            extra = pts[:, None, :] + steps[None, :, None] * ray[:, None, :]
        hb = cluster_capsules(pts, p.clusters, stamp_s=cloud.stamp_s, extra=extra)
        return OccupancyResult(hb, pts, cloud.frame_index, True, "", counts)


def _without_robot(points: FloatArray, robot: RobotCapsules | None) -> FloatArray:
    if robot is None or not points.shape[0]:
        return points
    kept: FloatArray = points[~near_capsules(points, robot.p0, robot.p1, robot.radius)]
    return kept
