"""Perception node: a rig frame → 2D keypoints per view → the subject triangulated → `SkeletonSet`.

Detectors are interchangeable: the pose network (`perception.pose`) or, for fast replays and
tests, the recording's own OpenPose keypoints. Until the tracking stage (`perception.people`:
Kalman filter, cross-view matching, track ids) lands, a thin adapter stands in: per view the
largest detected person is the subject, views that disagree are rejected by the triangulation's
consensus, and velocity is a finite difference of consecutive skeletons, exponentially smoothed
(``velocity_alpha``) because triangulation noise over a 0.1 s gap reads as ~0.5 m/s.
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import N_KEYPOINTS, DepthCloud, Skeleton3D, SkeletonSet
from hri.pipeline.config import PerceptionConfig
from hri.pipeline.nodes.source import SourceItem
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher
from perception.calibration import Rig
from perception.recording import Recording
from perception.triangulation import triangulate

if TYPE_CHECKING:
    from perception.builder import RunOptions
    from perception.depth.stage import DepthResult, DepthStage
    from perception.pose.estimator import PoseEstimator

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ViewKeypoints:
    """The people found in one view: keypoints (P, 18, 2) [px] (NaN = not found), conf (P, 18)."""

    keypoints_px: FloatArray
    confidence: FloatArray

    @property
    def n_people(self) -> int:
        """How many people were found."""
        return int(self.keypoints_px.shape[0])


def _empty_view() -> ViewKeypoints:
    return ViewKeypoints(np.zeros((0, N_KEYPOINTS, 2)), np.zeros((0, N_KEYPOINTS)))


class Detector(ABC):
    """2D keypoints of every person in every view of one frame."""

    makes_skeletons: ClassVar[bool] = False
    """True when the detector builds the 3D skeletons itself (``last``)."""
    last: SkeletonSet | None = None

    @abstractmethod
    def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
        """Return view name → people of that view."""


class NetworkDetector(Detector):
    """The OpenPose-style network through ONNX Runtime, one pass per view."""

    def __init__(self, cfg: PerceptionConfig) -> None:
        from perception.builder import make_estimator

        self._estimator = make_estimator(run_options(cfg))
        warm_up([self._estimator], cfg)

    def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
        """Run the network on each view (the whole image; ROI tracking is `perception.people`'s)."""
        out: dict[str, ViewKeypoints] = {}
        for name, image in item.frame.views.items():
            det = self._estimator.estimate(image, stamp_s=item.frame.stamp_s,
                                           frame_id=item.frame.frame_index, view=name)
            if not det.poses:
                out[name] = _empty_view()
                continue
            out[name] = ViewKeypoints(np.stack([p.keypoints_px for p in det.poses]),
                                      np.stack([p.confidence for p in det.poses]))
        return out


class RecordedDetector(Detector):
    """The recording's own OpenPose keypoints (rescaled to the delivered image size)."""

    def __init__(self, recording: Recording, image_scale: float) -> None:
        self._recording = recording
        self._scale = image_scale

    def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
        """Read each view's OpenPose JSON for the item's video frame.

        The file that frame shows: its index + `RecordingInfo.keypoints2d_frame_offset`. A
        video frame no file covers has no data (InputDataError: nothing is published, so the
        controller brakes), not an empty room.
        """
        out: dict[str, ViewKeypoints] = {}
        info = self._recording.info
        index = item.frame.frame_index + info.keypoints2d_frame_offset
        if not 0 <= index < info.frame_count:
            raise InputDataError(
                f"video frame {item.frame.frame_index} has no keypoint file (the keypoints "
                f"cover video frames {-info.keypoints2d_frame_offset}.."
                f"{info.frame_count - 1 - info.keypoints2d_frame_offset})")
        for name in item.frame.views:
            people = self._recording.read_keypoints2d(name, index)
            if not people:
                out[name] = _empty_view()
                continue
            k = np.stack([p.keypoints for p in people])  # (P, 18, 3): x, y, confidence
            conf = np.clip(k[..., 2], 0.0, 1.0)
            xy = (k[..., :2] + 0.5) * self._scale - 0.5
            xy = np.where((conf > 0)[..., None], xy, np.nan)
            out[name] = ViewKeypoints(xy, conf)
        return out


class TrackingDetector(Detector):
    """The tracking stage `perception.people.PeoplePipeline`, which makes the skeletons itself.

    ``detect`` gives the keypoints of its per-view box tracks (for the recorder) and leaves the
    frame's `SkeletonSet` in ``last`` (None when the stage skipped the frame as unreadable).
    """

    makes_skeletons = True

    def __init__(self, cfg: PerceptionConfig, rig: Rig, frame_rate_hz: float = 60.0) -> None:
        from perception.builder import make_estimators, make_top_down
        from perception.people import PeoplePipeline

        # At a decimated rate (every n-th frame) a keypoint's updates are n frames apart;
        # its Kalman state must outlive that gap or every track restarts each frame.
        gap_s = cfg.every / max(frame_rate_hz, 1e-9)
        options = run_options(cfg, frame_gap_s=gap_s, n_views=len(rig.names))
        estimators = make_estimators(options)
        warm_up(estimators, cfg)
        self.pipeline = PeoplePipeline(rig, estimators, options.config,
                                       top_down=make_top_down(options))
        self.last: SkeletonSet | None = None

    def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
        """Run the tracking stage on the frame; return each view's tracked 2D keypoints."""
        result = self.pipeline.step(item.frame)
        self.last = None if result.skipped else result.skeletons
        out: dict[str, ViewKeypoints] = {}
        for name, tr in self.pipeline.trackers.items():
            if not tr.tracks:
                out[name] = _empty_view()
                continue
            out[name] = ViewKeypoints(np.stack([t.keypoints_px for t in tr.tracks]),
                                      np.stack([t.confidence for t in tr.tracks]))
        if result.skipped:
            raise InputDataError(f"the tracking stage skipped the frame: {result.skipped}")
        return out


def warm_up(estimators: Sequence[PoseEstimator], cfg: PerceptionConfig) -> None:
    """Run each estimator once, one after the other, before they may run in parallel.

    OpenVINO's Python binding initialises a static on the first access to a tensor's data;
    two pool threads getting there at once deadlock (one holds the interpreter lock and waits
    for the static's guard, the other holds the guard and waits for the lock: `hri bench e2e
    --mode threads` hung for good in ``update_tensor``). Once done by one thread it is safe.
    """
    blank = np.zeros((cfg.input_height, cfg.input_width, 3), dtype=np.uint8)
    for est in estimators:
        est.estimate(blank)


# The image-motion stage follows keypoints between consecutive camera frames; over a decimated
# gap (a 10 Hz cell: 100 ms) a limb moves beyond the flow's window: the demo cell's left
# wrist p95 went from 87 to 238 mm with its displacements fused, so such a cell runs without it.
MAX_FLOW_GAP_S = 0.04


def run_options(cfg: PerceptionConfig, frame_gap_s: float | None = None,
                n_views: int = 0) -> RunOptions:
    """Return the perception stage's build options for a cell (on `RunOptions()` defaults).

    Backend, precision, workers and every tracking default come from `hri.evaluation.perception`
    (what `hri bench perception` and `hri eval perception` measure); the cell sets the network
    input, the threads per worker, the crop network's precision and, at a decimated rate
    (``frame_gap_s`` [s] between the frames perception sees), how long tracks and keypoints
    outlive a gap. Frames arrive at the source's scale already, so they are not resampled
    again (``image_height`` 0); the cell also sets the network schedule and the keypoint
    source (``openpose`` starts from the previous operating point,
    `perception.people.PROFILES["openpose"]`) and how often the network runs
    (``network_every``; ages are counted in network periods).

    Workers: at least one per view (``n_views``). The tracking stage hands a frame's network
    passes (at most one per view) to its estimators in turn; with fewer estimators than passes
    two pool threads can run the same estimator at once, which an OpenVINO infer request
    refuses ("Infer Request is busy": the perception node died on the 4-view demo cell).
    """
    from dataclasses import replace

    from perception.builder import RunOptions
    from perception.people import PROFILES

    base = RunOptions()
    people = replace(PROFILES["openpose"] if cfg.keypoints == "openpose" else base.config,
                     image_height=0, input_width=cfg.input_width,
                     input_height=cfg.input_height, schedule=cfg.schedule,
                     network_every=cfg.network_every)
    if frame_gap_s is not None:
        network_gap_s = frame_gap_s * cfg.network_every
        people = replace(people, lost_s=max(people.lost_s, 3 * network_gap_s),
                         kalman=replace(people.kalman, accel_std=cfg.kalman_accel_std,
                                        max_age_s=max(0.1, cfg.kalman_max_age_gaps
                                                      * network_gap_s)))
    if frame_gap_s is not None and frame_gap_s > MAX_FLOW_GAP_S:
        if cfg.network_every > 1:
            raise ConfigError(
                f"[perception].network_every = {cfg.network_every} needs the image-motion stage "
                f"to carry keypoints between network passes, which runs only on frames at most "
                f"{MAX_FLOW_GAP_S * 1e3:.0f} ms apart; these are {frame_gap_s * 1e3:.0f} ms apart "
                "([perception].every / the source's fps): lower every or set network_every = 1")
        people = replace(people, motion=None)
    if cfg.network_every > 1:
        # between network frames the flow alone carries a keypoint; one the next network pass
        # contradicts restarts from it at once rather than after three passes (the demo
        # cell's wrists: p95 273 / 481 mm after three, 76 / 167 mm at once)
        people = replace(people, kalman=replace(people.kalman, restart_after=1))
    return replace(base, threads=cfg.threads, workers=max(base.workers, n_views), config=people,
                   crop_precision=cfg.crop_precision)


def make_detector(cfg: PerceptionConfig, recording: Recording | None,
                  image_scale: float, rig: Rig | None = None,
                  frame_rate_hz: float = 60.0) -> Detector:
    """Build the configured detector; ``keypoints2d`` needs a recording that has them."""
    if cfg.detector == "people":
        if rig is None:
            raise ConfigError("the 'people' detector needs the source's rig")
        return TrackingDetector(cfg, rig, frame_rate_hz)
    if cfg.detector == "network":
        return NetworkDetector(cfg)
    if recording is None or not recording.info.keypoints2d:
        raise ConfigError("[perception].detector 'keypoints2d' needs a recording with "
                          "keypoints2d; accepted otherwise: 'network'")
    return RecordedDetector(recording, image_scale)


def _subject(view: ViewKeypoints, min_parts: int = 6) -> tuple[FloatArray, FloatArray] | None:
    """Pick the largest person of a view (bounding-box height), or None."""
    best, best_h = None, -1.0
    for p in range(view.n_people):
        found = view.confidence[p] > 0
        if found.sum() < min_parts:
            continue
        ys = view.keypoints_px[p, found, 1]
        h = float(ys.max() - ys.min())
        if h > best_h:
            best, best_h = p, h
    if best is None:
        return None
    return view.keypoints_px[best], view.confidence[best]


@dataclass(frozen=True)
class PerceptionResult:
    """What one frame gave: the published set, the 2D keypoints, the time spent [s].

    depth: the depth stage's result (a cell with depth), None without or when it failed;
    depth_s: how long the frame waited for it after its skeletons were published [s] (the
    stage runs beside the pose stage; its own time is in ``depth``).
    """

    skeletons: SkeletonSet
    keypoints: Mapping[str, ViewKeypoints]
    detect_s: float
    triangulate_s: float
    depth: DepthResult | None = None
    depth_s: float = 0.0


FrameObserver = Callable[[SourceItem, PerceptionResult], None]


@dataclass
class PerceptionCounters:
    """What the node did: frames, skeletons, frames without subject, failures, withheld frames.

    withheld: frames not published at all (fail safe, see `PerceptionNode.step`);
    depth_frames: depth clouds published; depth_missing: frames without the stereo pair;
    depth_failures: pairs the depth stage refused (named in notes).
    """

    frames: int = 0
    skeletons: int = 0
    no_subject: int = 0
    failures: int = 0
    withheld: int = 0
    depth_frames: int = 0
    depth_missing: int = 0
    depth_failures: int = 0
    notes: list[str] = field(default_factory=list)


class PerceptionNode:
    """RigFrame → SkeletonSet, published on ``Topic.SKELETONS`` when given a transport node.

    observers: sinks (e.g. the rerun recorder) that receive each frame and its result in-process —
    images and 2D keypoints never travel over zenoh. depth: the cell's depth stage; its
    stereo views are not pose views (``rig`` may hold them: they are left out), and each
    frame's `DepthCloud` (every ``depth_every``-th frame) is published on ``Topic.DEPTH``
    after the frame's skeletons.
    """

    def __init__(self, cfg: PerceptionConfig, rig: Rig, detector: Detector,
                 node: Node | None = None, *, clock: Callable[[], float] = time.perf_counter,
                 max_gap_s: float = 0.5, velocity_alpha: float = 0.3,
                 depth: DepthStage | None = None, depth_every: int = 1) -> None:
        self.cfg = cfg
        self.depth = depth
        self._pair: tuple[str, ...] = depth.names if depth is not None else ()
        if depth_every < 1:
            raise ConfigError(f"depth_every is {depth_every}; accepted: an integer >= 1")
        self._depth_every = depth_every
        self.rig = rig.select([n for n in rig.names if n not in self._pair])
        self.detector = detector
        self.counters = PerceptionCounters()
        self.observers: list[FrameObserver] = []
        self.on_taken: Callable[[float], None] | None = None
        """Called with the frame's stamp when a step starts on it (benchmarks)."""
        self.on_published: Callable[[float], None] | None = None
        """Called with the frame's stamp right after its set is published (benchmarks)."""
        self.on_depth_published: Callable[[float], None] | None = None
        """Called with the frame's stamp right after its depth cloud is published (benchmarks)."""
        self._clock = clock
        self._max_gap_s = max_gap_s
        self._alpha = velocity_alpha
        self._vel = np.zeros((N_KEYPOINTS, 3))
        self._last_seen: float | None = None
        self._pub: TypedPublisher[SkeletonSet] | None = (
            node.publisher(Topic.SKELETONS) if node is not None else None)
        self._pub_depth: TypedPublisher[DepthCloud] | None = (
            node.publisher(Topic.DEPTH) if node is not None and depth is not None else None)
        self._pool: ThreadPoolExecutor | None = None
        self._prev: tuple[float, FloatArray, NDArray[np.bool_]] | None = None

    def _skeleton(self, item: SourceItem, kps: Mapping[str, ViewKeypoints]) -> Skeleton3D | None:
        names, uv, conf = [], [], []
        for name in self.rig.names:
            view = kps.get(name)
            picked = _subject(view) if view is not None else None
            if picked is None:
                continue
            names.append(name)
            uv.append(picked[0])
            conf.append(picked[1])
        if len(names) < self.cfg.min_views:
            return None
        tri = triangulate([self.rig[n] for n in names], np.stack(uv), np.stack(conf))
        if tri.valid.sum() < 4:
            return None
        stamp = item.frame.stamp_s
        vel = np.zeros((N_KEYPOINTS, 3))
        if self._prev is not None:
            t0, p0, v0 = self._prev
            dt = stamp - t0
            if 0.0 < dt <= self._max_gap_s:
                both = v0 & tri.valid
                raw = (tri.points[both] - p0[both]) / dt
                vel[both] = self._alpha * raw + (1.0 - self._alpha) * self._vel[both]
        self._vel = vel
        self._prev = (stamp, tri.points, tri.valid)
        return Skeleton3D(track_id=1, stamp_s=stamp, frame_index=item.frame.frame_index,
                          keypoints=tri.points, covariance=tri.covariance, velocity=vel,
                          confidence=tri.confidence, valid=tri.valid)

    @property
    def sent(self) -> int:
        """Skeleton sets published so far."""
        return 0 if self._pub is None else self._pub.sent

    @property
    def depth_sent(self) -> int:
        """Depth clouds published so far."""
        return 0 if self._pub_depth is None else self._pub_depth.sent

    def _compute_depth(self, item: SourceItem) -> DepthResult | str | None:
        """Run the depth stage on the frame's pair (a worker thread).

        Returns its result, the refusal in words, or None when the frame has no pair.
        """
        assert self.depth is not None
        views = item.frame.views
        left, right = self.depth.names
        if left not in views or right not in views:
            return None
        try:
            return self.depth(views[left], views[right], stamp_s=item.frame.stamp_s,
                              frame_index=item.frame.frame_index)
        except InputDataError as exc:
            return f"frame {item.frame.frame_index} depth: {exc}"

    def _publish_depth(self, got: DepthResult | str | None) -> DepthResult | None:
        """Count the depth stage's outcome and publish its cloud (after the frame's skeletons)."""
        if got is None:
            self.counters.depth_missing += 1
            return None
        if isinstance(got, str):
            self.counters.depth_failures += 1
            if len(self.counters.notes) < 100:
                self.counters.notes.append(got)
            return None
        self.counters.depth_frames += 1
        if self._pub_depth is not None:
            self._pub_depth.publish(got.cloud)
            if self.on_depth_published is not None:
                self.on_depth_published(got.cloud.stamp_s)
        return got

    def close(self) -> None:
        """Stop the depth stage's worker thread."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait until the skeleton (and depth) publishers have a subscriber."""
        return ((self._pub is None or self._pub.wait_matched(timeout_s))
                and (self._pub_depth is None or self._pub_depth.wait_matched(timeout_s)))

    def step(self, item: SourceItem) -> PerceptionResult:
        """Process one frame; publish and hand it to the observers; never raises on bad input.

        Fail safe: a frame the detector cannot read, or one where the person seen less than
        ``max_gap_s`` ago is not found, publishes nothing (downstream, perception then ages and
        the controller brakes) rather than an empty set, which would mean "nobody is here".
        """
        if self.on_taken is not None:
            self.on_taken(item.frame.stamp_s)
        t0 = self._clock()
        self.counters.frames += 1
        pending: Future[DepthResult | str | None] | None = None
        if self.depth is not None and (self.counters.frames - 1) % self._depth_every == 0:
            # The pair's depth runs beside the pose stage (SGBM and open3d release the GIL).
            if self._pool is None:
                self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="depth")
            pending = self._pool.submit(self._compute_depth, item)
        failed = False
        pose_item = item
        if self._pair:
            pose_item = replace(item, frame=replace(item.frame, views={
                k: v for k, v in item.frame.views.items() if k not in self._pair}))
        try:
            kps = self.detector.detect(pose_item)
        except InputDataError as exc:  # a corrupt image: report it, publish nothing
            failed = True
            self.counters.failures += 1
            if len(self.counters.notes) < 100:
                self.counters.notes.append(f"frame {item.frame.frame_index}: {exc}")
            kps = {}
        t1 = self._clock()
        made: tuple[Skeleton3D, ...] = ()
        if self.detector.makes_skeletons:
            made = () if failed or self.detector.last is None else \
                self.detector.last.skeletons
        else:
            try:
                one = None if failed else self._skeleton(pose_item, kps)
            except InputDataError as exc:
                self.counters.failures += 1
                if len(self.counters.notes) < 100:
                    self.counters.notes.append(f"frame {item.frame.frame_index}: {exc}")
                one = None
            made = () if one is None else (one,)
        skel = made[0] if made else None
        t2 = self._clock()
        recent = (self._last_seen is not None
                  and item.frame.stamp_s - self._last_seen <= self._max_gap_s)
        if skel is None:
            self.counters.no_subject += 1
            withhold = failed or recent
            self.counters.withheld += int(withhold)
        else:
            self.counters.skeletons += 1
            self._last_seen = item.frame.stamp_s
            withhold = False
        out = SkeletonSet(stamp_s=item.frame.stamp_s, frame_index=item.frame.frame_index,
                          skeletons=made)
        if self._pub is not None and not withhold:
            self._pub.publish(out)
            if self.on_published is not None:
                self.on_published(out.stamp_s)
        t3 = self._clock()
        depth = self._publish_depth(pending.result()) if pending is not None else None
        result = PerceptionResult(out, kps, t1 - t0, t2 - t1, depth, self._clock() - t3)
        for obs in self.observers:
            obs(item, result)
        return result
