"""Depth in the safety suite: the cell's virtual stereo camera, the real depth and occupancy stages.

At the depth rate the scenario's ground-truth people (their body capsules) and the arm at the
plant's state are rendered by MuJoCo (`control.sim.stereo_camera`), the depth stage runs SGBM
on the two images (`perception.depth`), and the unexplained-occupancy stage
(`control.safety.occupancy`) removes the empty cell's background, the arm (self-filter at the
rendered state) and the people perception delivered for that same frame (only that frame's:
hitboxes of an earlier one would explain away a person perception has lost since, while the
controller guards the newer set without them). The UNKNOWN capsules left
reach the controller ``latency_s`` after the frame's capture, like perception; a cell with
depth brakes while it has none (before the first frame, or when the newest is invalid).

The background is captured once per process from the empty cell with the arm at each task
waypoint and halfway between them (the arm hides floor in one pose that another shows).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from control.safety.hitboxes import HitboxArrays
from control.safety.occupancy import (
    Background,
    RobotCapsules,
    UnexplainedOccupancy,
    UnexplainedParams,
)
from control.sim.oracle import TrueCapsules
from control.sim.stereo_camera import StereoCameraSpec, StereoRenderer
from control.tasks.pick_place import pick_place_task
from hri.core.errors import ConfigError
from hri.evaluation.scenarios.perception_model import Observation
from perception.depth.stage import DepthParams, DepthStage

FloatArray = NDArray[np.float64]
PEOPLE_CAPACITY = 40
"""Person capsules the rendered cell holds (20 per person: two people)."""
SAME_FRAME_S = 1e-6
"""Stamps this close [s] are one camera frame (depth and pose views are captured together)."""
CELL_MIN = (-2.5, -4.2, 0.03)
CELL_MAX = (4.0, 4.2, 2.9)
"""The monitored volume [m, world]: where the scenario people go (x ≤ 3.5 m, |y| ≤ 3.5 m),
above the floor. Beyond it the walls are 5–6 m from the camera, where SGBM's depth error
(~0.2 m at 5.5 m) exceeds the background's dilation; below it, SGBM's rare outliers."""


@dataclass(frozen=True)
class SuiteDepth:
    """Depth settings of a suite run: rate [Hz], capture → controller latency [s], the stages.

    occupancy: monitors the volume CELL_MIN..CELL_MAX.

    The camera renders 320 × 240, and the stage matches at that size (scale 1: on 2 cores the
    rendering, not SGBM, is what a suite run pays for).
    """

    rate_hz: float = 10.0
    latency_s: float = 0.1
    camera: StereoCameraSpec = field(default_factory=StereoCameraSpec)
    stage: DepthParams = field(default_factory=lambda: DepthParams(scale=1.0))
    occupancy: UnexplainedParams = field(default_factory=lambda: UnexplainedParams(
        roi_min=CELL_MIN, roi_max=CELL_MAX))

    def __post_init__(self) -> None:
        if not self.rate_hz > 0.0:
            raise ConfigError(f"depth rate_hz is {self.rate_hz}; accepted: > 0")
        if not self.latency_s >= 0.0:
            raise ConfigError(f"depth latency_s is {self.latency_s}; accepted: >= 0")


@functools.lru_cache(maxsize=1)
def _renderer(camera: StereoCameraSpec) -> StereoRenderer:
    """One renderer per worker process (its GL context is the costly part)."""
    return StereoRenderer(pick_place_task().robot, camera, people_capsules=PEOPLE_CAPACITY)


def self_filter(cfg: SuiteDepth, q: FloatArray) -> RobotCapsules:
    """Return the suite arm's link capsules at q, grown by the self-filter margin."""
    return RobotCapsules.at(pick_place_task().robot, q, cfg.occupancy.self_margin)


@functools.lru_cache(maxsize=2)
def suite_background(cfg: SuiteDepth) -> Background:
    """Return the empty cell's background, the arm at each waypoint and halfway (module doc)."""
    task = pick_place_task()
    renderer = _renderer(cfg.camera)
    stage = DepthStage(cfg.camera.rig(), cfg.stage)
    empty = (np.zeros((0, 2, 3)), np.zeros(0))
    poses = []
    for k in range(task.n_segments):
        a, b = task.segment(k)
        poses.extend([a, 0.5 * (a + b)])
    clouds = [(stage(*renderer.render(q, *empty), stamp_s=0.0, frame_index=i).cloud,
               self_filter(cfg, q)) for i, q in enumerate(poses)]
    return UnexplainedOccupancy.background_of(clouds, cfg.occupancy)


@dataclass(frozen=True, eq=False)
class DepthFrame:
    """One depth frame as the controller gets it: delivery time [s], UNKNOWN capsules, valid."""

    deliver_s: float
    hitboxes: HitboxArrays
    valid: bool


class DepthFeed:
    """Captures depth frames during a run and hands the controller the newest delivered one.

    truth: the people's ground-truth capsules on the control grid (period dt [s]);
    observations: the scenario's perceived frames (the hitboxes that explain a depth frame are
    those perceived in the same frame; a frame perception missed explains nothing).
    """

    def __init__(self, cfg: SuiteDepth, truth: TrueCapsules, dt: float,
                 observations: tuple[Observation, ...]) -> None:
        if truth.n_hitboxes > PEOPLE_CAPACITY:
            raise ConfigError(f"{truth.n_hitboxes} person capsules; the rendered cell holds "
                              f"{PEOPLE_CAPACITY}")
        self.cfg = cfg
        self._truth = truth
        self._dt = dt
        self._renderer = _renderer(cfg.camera)
        self._stage = DepthStage(cfg.camera.rig(), cfg.stage)
        self._occupancy = UnexplainedOccupancy(cfg.occupancy, suite_background(cfg))
        by_stamp = sorted(observations, key=lambda o: o.stamp_s)
        self._stamps = np.array([o.stamp_s for o in by_stamp])
        self._perceived = [o.hitboxes for o in by_stamp]
        self._next_k = 0
        self._frames: list[DepthFrame] = []
        self._latest: DepthFrame | None = None
        self.captured = 0
        self.unknown_capsules: list[int] = []
        """Per captured frame: the UNKNOWN capsules it made."""

    def _explained_by(self, stamp_s: float) -> HitboxArrays:
        """Return the hitboxes perceived in the frame captured at stamp_s, or none."""
        i = int(np.searchsorted(self._stamps, stamp_s + SAME_FRAME_S)) - 1
        if i >= 0 and abs(self._stamps[i] - stamp_s) <= SAME_FRAME_S:
            return self._perceived[i]
        return HitboxArrays.empty(stamp_s)

    def capture(self, i: int, q: FloatArray) -> None:
        """Capture the depth frame due at control cycle i (time i·dt), the arm at q."""
        t = i * self._dt
        if t < self._next_k / self.cfg.rate_hz - 1e-9:
            return
        self._next_k += 1
        tr = self._truth
        j = min(i, tr.p0.shape[0] - 1)
        images = self._renderer.render(q, np.stack([tr.p0[j], tr.p1[j]], axis=1), tr.radius)
        cloud = self._stage(*images, stamp_s=t, frame_index=self._next_k - 1).cloud
        res = self._occupancy(cloud, self._explained_by(t), self_filter(self.cfg, q))
        self.captured += 1
        self.unknown_capsules.append(len(res.hitboxes))
        self._frames.append(DepthFrame(t + self.cfg.latency_s, res.hitboxes, res.valid))

    def latest(self, now_s: float) -> DepthFrame | None:
        """Return the newest frame delivered by now_s [s] (None before the first)."""
        while self._frames and self._frames[0].deliver_s <= now_s:
            self._latest = self._frames.pop(0)
        return self._latest
