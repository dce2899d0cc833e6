"""The per-frame 3D people pipeline: RigFrame → 2D poses per view → tracks → Skeleton3D per person.

Per view: the frame is resampled to the working height (cameras rescaled with it). With
MoveNet keypoints (the default), the OpenPose-style network finds people on the whole image
every `full_every` frames (or when a view has no tracks), KCF carries their boxes, and every
person association tied to a track gets a square crop through MoveNet each frame
(`perception.topdown`). With the OpenPose-style network's own keypoints it runs on the region
the boxes predict instead; with `schedule="alternate"` on one view per frame in turn, the
other views contributing their KCF-shifted keypoints. Across views the people are grouped
(reprojection of the 3D tracks first, then epipolar geometry), triangulated with outlier
rejection and per-view quality weights (single-view keypoints take depth from a depth map
when one is given) and fused by a Kalman filter per keypoint into 3D tracks.

Identity: a 3D track keeps its id while it is seen; a track unseen for longer than `lost_s`
stops being published but is remembered for `reid_s`, and a new person appearing within
`reid_m` of where it was lost takes its id back (re-entry after occlusion). The subject is
the track nearest the point the cameras look at (least squares over their optical axes),
chosen once and kept while its track lives, so a bystander at the edge is never taken for it.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Literal

import cv2
import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices
from hri.core.messages import N_KEYPOINTS, Skeleton3D, SkeletonSet
from hri.core.skeleton import CocoPart as P
from perception.association import (
    AssociationParams,
    Group,
    Observation,
    TrackPrediction,
    associate,
    fix_left_right,
    merge_fragments,
)
from perception.calibration import CameraModel, Rig
from perception.kalman import KalmanParams, KeypointKalman
from perception.motion import (
    Displacement,
    KeypointFlow,
    MotionParams,
    MotionStage,
    carry_keypoints,
    carry_tracks,
    displacements,
)
from perception.pose.estimator import PoseEstimator
from perception.pose.movenet import CropParams, TopDownEstimator
from perception.pose.types import Detections2D, Pose2D
from perception.recording import RigFrame
from perception.stereo import backproject, depth_at
from perception.topdown import JOB_COST, CropJob, balance, crop_jobs, crop_targets
from perception.tracking import TrackingParams, ViewTracker, union_box
from perception.triangulation import Triangulated, TriangulationParams, triangulate
from perception.view_quality import ViewQuality, ViewQualityParams

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Schedule = Literal["all", "alternate"]
SCHEDULES: tuple[Schedule, ...] = ("all", "alternate")
KeypointSource = Literal["openpose", "movenet"]
KEYPOINT_SOURCES: tuple[KeypointSource, ...] = ("openpose", "movenet")
STAGES = ("resize", "motion", "tracking", "network", "grouping", "crops", "association",
          "triangulation", "kalman")


@dataclass(frozen=True)
class PeopleConfig:
    """Everything that decides accuracy and speed; eval and bench use the same object.

    image_height: working image height [px] (frames are resampled; 0 = native);
    input_width/input_height: the largest network input [px], multiples of 8;
    input_step: the network input of a crop is rounded up to multiples of this [px] (few
    distinct shapes: bounded runtime caches, no recompilation stalls);
    keypoints: where each view's keypoints of a person come from: "movenet" — a top-down
    crop of each associated person through MoveNet every frame (`perception.topdown`), the
    OpenPose-style network only finding people (full-image passes every `full_every` frames
    per view, and in a view without tracks); "openpose" — the OpenPose-style network on the
    region of the boxes (its passes follow `schedule`);
    crop: the top-down crops' settings;
    view_quality: weigh each view's keypoints by their measured residuals against the other
    views (`perception.view_quality`; with three views or more), None = equal weights;
    flip: average the network's maps over the input and its mirror (2x network cost);
    schedule: network on every view each frame ("all") or on half of them in turn
    ("alternate": one of two views, two of four);
    full_every: frames between full-image network passes per view (new people);
    roi_margin: growth of the union of a view's boxes for the network's crop (fraction);
    min_views_new: views that must agree before a new 3D track starts;
    min_keypoints: valid 3D keypoints a group needs to update or start a track;
    max_body_radius_m: a keypoint farther than this from the median of its person's keypoints
    is a mismatch (a limb of someone else, a left/right swap) and is dropped;
    bone_gate: drop a keypoint that makes a limb segment longer or shorter than any human's
    (`BONES`);
    reach_gate: drop a keypoint farther from the person's other keypoints (this frame's and the
    track's prediction) than its limbs can reach (`reach_plausible`);
    fix_left_right: swap a view's left/right limb labels when the swap fits the track better
    (for the OpenPose-style network, whose labels flip on people seen from behind; MoveNet's
    do not, and fitting them to a track started from the finder's keypoints kept the finder's
    swap alive);
    fragment_gate_px: a tracked person's missing parts are taken from other (untracked)
    detections of the view within this distance [px] of the track's prediction (0 = off);
    depth_rel_std: relative std of a depth-map value (for keypoints placed by depth);
    lost_s / reid_s / reid_m: see the module docstring;
    network_every: the keypoint networks (finder and crops) run on every n-th frame only; the
    frames between are carried by the image motion and the Kalman, so keypoints and
    velocities come at camera rate from networks at a fraction of it;
    motion: the image-motion stage (`perception.motion`): keypoints carried by flow between
    network passes and displacements fused by the Kalman (None: off, the Kalman alone).
    """

    image_height: int = 480
    input_width: int = 208
    input_height: int = 368
    input_step: int = 32
    keypoints: KeypointSource = "movenet"
    crop: CropParams = field(default_factory=lambda: CropParams(min_parts=6))
    view_quality: ViewQualityParams | None = field(default_factory=ViewQualityParams)
    flip: bool = False
    schedule: Schedule = "alternate"
    full_every: int = 30
    network_every: int = 1
    roi_margin: float = 0.15
    min_views_new: int = 2
    min_keypoints: int = 6
    max_body_radius_m: float = 1.2
    bone_gate: bool = True
    reach_gate: bool = True
    fix_left_right: bool = False
    fragment_gate_px: float = 12.0
    depth_rel_std: float = 0.02
    lost_s: float = 0.5
    reid_s: float = 10.0
    reid_m: float = 0.8
    tracking: TrackingParams = field(default_factory=TrackingParams)
    association: AssociationParams = field(default_factory=AssociationParams)
    # At 480 px high a 6 px reprojection gate is about 5 cm at 4 m (MoveNet's keypoints; the
    # OpenPose-style network's noisier ones need 10 px, PROFILES["openpose"]).
    triangulation: TriangulationParams = field(
        default_factory=lambda: TriangulationParams(max_reproj_px=6.0, sigma_px=3.0))
    kalman: KalmanParams = field(default_factory=KalmanParams)
    motion: MotionParams | None = field(default_factory=MotionParams)

    def __post_init__(self) -> None:
        if self.schedule not in SCHEDULES:
            raise InputDataError(f"schedule {self.schedule!r}; accepted: {choices(SCHEDULES)}")
        if self.keypoints not in KEYPOINT_SOURCES:
            raise InputDataError(f"keypoints {self.keypoints!r}; accepted: "
                                 f"{choices(KEYPOINT_SOURCES)}")
        if self.network_every < 1:
            raise InputDataError(f"PeopleConfig.network_every is {self.network_every}; "
                                 "accepted: >= 1")
        if self.image_height < 0 or self.full_every < 1 or self.min_views_new < 2:
            raise InputDataError("PeopleConfig: image_height >= 0, full_every >= 1 and "
                                 "min_views_new >= 2 are required")


ProfileName = Literal["fast", "openpose", "accurate"]
# Measured operating points (README performance table):
# fast: MoveNet crops of each tracked person, the OpenPose-style network finding people;
# openpose: that network's own keypoints, one view's pass per frame in turn at 208x368;
# accurate: that network on every view each frame at 288x512 with flip averaging (4x the cost).
_OPENPOSE = PeopleConfig(keypoints="openpose", view_quality=None, fix_left_right=True,
                         triangulation=TriangulationParams(max_reproj_px=10.0, sigma_px=3.0))
PROFILES: dict[ProfileName, PeopleConfig] = {
    "fast": PeopleConfig(),
    "openpose": _OPENPOSE,
    # every view each frame: a box may miss twice as many network passes for the same time
    # its sharper 2D keypoints keep the 6 px gate: at 10 px it adds keypoints at 40.0 mm
    # median (p90 112.7) against 39.0 (p90 101.9) with 6 px (Balancing, cam01+cam04)
    "accurate": replace(_OPENPOSE, input_width=288, input_height=512, flip=True,
                        schedule="all", tracking=TrackingParams(max_misses=10),
                        triangulation=TriangulationParams(max_reproj_px=6.0, sigma_px=3.0)),
}


@dataclass(frozen=True)
class PeopleResult:
    """The output of one frame: every published person, the subject's id, where time went.

    stages_ms: stage name → milliseconds spent in this frame; network_views: views the
    network ran on; skipped: why the frame was skipped ("" when processed); displacements:
    3D track id → view → the flow measurements of its keypoints this frame (for evaluation).
    """

    skeletons: SkeletonSet
    subject_id: int | None
    stages_ms: Mapping[str, float]
    network_views: tuple[str, ...]
    skipped: str = ""
    displacements: Mapping[int, Mapping[str, Displacement]] = field(default_factory=dict)


@dataclass
class _Track:
    track_id: int
    kalman: KeypointKalman
    last_seen_s: float
    confidence: FloatArray
    last_centre: FloatArray = field(default_factory=lambda: np.zeros(3))  # when last seen [m]
    lost_at: FloatArray | None = None  # centroid [m] when it was lost


def look_at_point(cameras: Sequence[CameraModel]) -> FloatArray:
    """Return the world point (3,) [m] nearest (least squares) to every camera's optical axis."""
    A = np.zeros((3, 3))
    b = np.zeros(3)
    for cam in cameras:
        d = cam.R[2]  # optical axis in the world frame
        M = np.eye(3) - np.outer(d, d)
        A += M
        b += M @ cam.centre_world
    return np.asarray(np.linalg.lstsq(A, b, rcond=None)[0])


def plausible(tri: Triangulated, max_radius_m: float) -> Triangulated:
    """Drop keypoints farther than max_radius_m [m] from the median of the valid ones."""
    if int(tri.valid.sum()) < 3:
        return tri
    centre = np.median(tri.points[tri.valid], axis=0)
    far = tri.valid & (np.linalg.norm(tri.points - centre, axis=1) > max_radius_m)
    if not far.any():
        return tri
    return _keep(tri, tri.valid & ~far)


def _keep(tri: Triangulated, valid: BoolArray) -> Triangulated:
    """Return tri with only `valid` keypoints (the others zeroed, as invalid ones are)."""
    return replace(tri, valid=valid, points=np.where(valid[:, None], tri.points, 0.0),
                   covariance=np.where(valid[:, None, None], tri.covariance, np.eye(3)),
                   inliers=tri.inliers & valid[None, :],
                   confidence=np.where(valid, tri.confidence, 0.0))


# Limb segments (COCO-18 indices) and the range of their length in adults [m], generous at
# both ends (anthropometric tables give upper arm ≈ 0.19·stature, forearm ≈ 0.15, thigh ≈ 0.25,
# shank ≈ 0.25, shoulder width ≈ 0.26 for statures 1.5–2.0 m; keypoints are not joint centres,
# so ±40 % more): a triangulated segment outside its range holds a mismatched keypoint.
BONES: tuple[tuple[int, int, float, float], ...] = (
    (P.R_SHOULDER, P.R_ELBOW, 0.15, 0.50), (P.R_ELBOW, P.R_WRIST, 0.12, 0.45),
    (P.L_SHOULDER, P.L_ELBOW, 0.15, 0.50), (P.L_ELBOW, P.L_WRIST, 0.12, 0.45),
    (P.R_HIP, P.R_KNEE, 0.22, 0.70), (P.R_KNEE, P.R_ANKLE, 0.22, 0.70),
    (P.L_HIP, P.L_KNEE, 0.22, 0.70), (P.L_KNEE, P.L_ANKLE, 0.22, 0.70),
    (P.R_SHOULDER, P.L_SHOULDER, 0.18, 0.60), (P.R_HIP, P.L_HIP, 0.10, 0.50),
    (P.NECK, P.R_SHOULDER, 0.08, 0.35), (P.NECK, P.L_SHOULDER, 0.08, 0.35),
)


# Upper bounds only [m], closing the tree of BONES over torso and head (neck to hip ≈ 0.30,
# neck to nose ≈ 0.12 of stature, generous as above).
_REACH_LINKS: tuple[tuple[int, int, float], ...] = (
    (P.NECK, P.R_HIP, 0.80), (P.NECK, P.L_HIP, 0.80), (P.NECK, P.NOSE, 0.35),
    (P.NOSE, P.R_EYE, 0.12), (P.NOSE, P.L_EYE, 0.12), (P.R_EYE, P.R_EAR, 0.18),
    (P.L_EYE, P.L_EAR, 0.18),
)


def _reach_table() -> FloatArray:
    """Longest possible distance (18, 18) [m] between two keypoints.

    The shortest path of upper bounds through the skeleton (triangle inequality along the limbs).
    """
    n = N_KEYPOINTS
    reach = np.full((n, n), np.inf)
    np.fill_diagonal(reach, 0.0)
    for a, b, hi in [(a, b, hi) for a, b, _, hi in BONES] + list(_REACH_LINKS):
        reach[a, b] = reach[b, a] = min(reach[a, b], hi)
    for k in range(n):
        reach = np.minimum(reach, reach[:, k:k + 1] + reach[k:k + 1, :])
    return reach


REACH_M = _reach_table()


def reach_plausible(tri: Triangulated, track: TrackPrediction | None = None,
                    slack_m: float = 0.15) -> Triangulated:
    """Drop keypoints farther from another keypoint than the limbs between them can reach.

    Two views' wrong detections can agree epipolar-wise by chance; when the keypoint's neighbours
    are missing the bone test cannot see it, but its distance to any other keypoint of the same
    person (this frame's, or the track's prediction for keypoints this frame lacks, with
    slack_m for the prediction's own error) is bounded by `REACH_M`. Keypoints are dropped
    greedily: most violations first, the less confident one on a tie.
    """
    valid = tri.valid.copy()
    if not valid.any() or (int(valid.sum()) < 2 and track is None):
        return tri
    d = np.linalg.norm(tri.points[:, None] - tri.points[None], axis=2)
    over = (d > REACH_M) & valid[:, None] & valid[None, :]
    far = np.zeros(len(valid), dtype=bool)
    if track is not None:
        dp = np.linalg.norm(tri.points[:, None] - track.points[None], axis=2)
        anchor = track.valid & ~valid
        far = valid & ((dp > REACH_M + slack_m) & anchor[None, :]).any(axis=1)
    if not over.any() and not far.any():
        return tri
    valid &= ~far
    over &= valid[:, None] & valid[None, :]
    while over.any():
        count = over.sum(axis=1)
        worst = np.flatnonzero(count == count.max())
        k = int(worst[np.argmin(tri.confidence[worst])])
        valid[k] = False
        over[k, :] = over[:, k] = False
    return _keep(tri, valid)


def bones_plausible(tri: Triangulated) -> Triangulated:
    """Drop keypoints that make limb segments longer or shorter than any human's.

    For each segment outside its range (`BONES`), of its two keypoints the one that breaks
    more segments goes (the less confident one on a tie).
    """
    bad = np.zeros(len(tri.valid), dtype=np.int64)
    broken: list[tuple[int, int]] = []
    for a, b, lo, hi in BONES:
        if tri.valid[a] and tri.valid[b]:
            length = float(np.linalg.norm(tri.points[a] - tri.points[b]))
            if not lo <= length <= hi:
                bad[a] += 1
                bad[b] += 1
                broken.append((a, b))
    if not broken:
        return tri
    drop = np.zeros(len(tri.valid), dtype=bool)
    for a, b in broken:
        if drop[a] or drop[b]:
            continue
        key_a = (bad[a], -tri.confidence[a])
        key_b = (bad[b], -tri.confidence[b])
        drop[a if key_a > key_b else b] = True
    return _keep(tri, tri.valid & ~drop)


def fill_from_depth(tri: Triangulated | None, cam: CameraModel, obs: Observation,
                    depth: NDArray[np.float32], rel_std: float,
                    sigma_px: float) -> Triangulated:
    """Place keypoints that triangulation left invalid at the depth map's z along their ray.

    depth: (H, W) [m] in cam's (working-size) image; covariance: sigma_px across the ray and
    rel_std · z along it, rotated into the world frame.
    """
    n = len(obs.confidence)
    if tri is None:
        tri = Triangulated(points=np.zeros((n, 3)), covariance=np.tile(np.eye(3), (n, 1, 1)),
                           valid=np.zeros(n, bool), inliers=np.zeros((1, n), bool),
                           reproj_px=np.full((1, n), np.nan), confidence=np.zeros(n))
    want = ~tri.valid & (obs.confidence > 0) & np.all(np.isfinite(obs.keypoints_px), axis=1)
    if not want.any():
        return tri
    z = np.full(n, np.nan)
    z[want] = depth_at(depth, obs.keypoints_px[want])
    ok = want & np.isfinite(z) & (z > 0)
    if not ok.any():
        return tri
    points = tri.points.copy()
    points[ok] = backproject(cam, obs.keypoints_px[ok], z[ok])
    cov_cam = np.zeros((int(ok.sum()), 3, 3))
    cov_cam[:, 0, 0] = (sigma_px * z[ok] / cam.K[0, 0]) ** 2
    cov_cam[:, 1, 1] = (sigma_px * z[ok] / cam.K[1, 1]) ** 2
    cov_cam[:, 2, 2] = (rel_std * z[ok]) ** 2
    cov = tri.covariance.copy()
    cov[ok] = cam.R.T @ cov_cam @ cam.R
    valid = tri.valid | ok
    return replace(tri, points=points, covariance=cov, valid=valid,
                   confidence=np.where(ok, obs.confidence, tri.confidence))


def _view_observations(tracker: ViewTracker, flows: Mapping[int, KeypointFlow] | None,
                       flow_moved: set[int]) -> list[Observation]:
    """One view's observations: its tracks' keypoints, those KCF carried moved by the flow.

    flows: this frame's flow of the view's tracks (None without the motion stage);
    flow_moved: the tracks whose boxes the flow itself moved (their keypoints are already).
    """
    if flows is not None:  # KCF's box shift, then the keypoints the flow followed
        carry_keypoints([t for t in tracker.tracks if not t.fresh
                         and t.track_id not in flow_moved], flows)
    return [Observation(t.keypoints_px, t.confidence) for t in tracker.tracks]


class PeoplePipeline:
    """Stateful per-frame pipeline over one rig; call `step(frame)` in frame order.

    rig: calibration at the recording's native resolution; estimator: the 2D pose network,
    or one per worker thread (views then run their network passes in parallel); use as a
    context manager (or call `close`) when there are several;
    clock: monotonic seconds, only for the timing breakdown; depth: optional view name →
    depth image source (a callable frame → (H, W) depth [m] at the working resolution) for
    keypoints that only one view sees; top_down: the crop network, one per estimator
    (worker), required when `config.keypoints` is "movenet".
    """

    def __init__(self, rig: Rig, estimator: PoseEstimator | Sequence[PoseEstimator],
                 config: PeopleConfig | None = None,
                 *, clock: Callable[[], float] = time.perf_counter,
                 depth: Mapping[str, Callable[[RigFrame], NDArray[np.float32]]] | None = None,
                 top_down: Sequence[TopDownEstimator] = ()) -> None:
        self.config = cfg = config if config is not None else PeopleConfig()
        self.native = {c.name: c.image_size for c in rig}
        cams = []
        for c in rig:
            if cfg.image_height and c.image_size[1] != cfg.image_height:
                h = cfg.image_height
                w = int(round(c.image_size[0] * h / c.image_size[1]))
                cams.append(c.with_image_size(w, h))
            else:
                cams.append(c)
        self.cameras = cams
        self.views = tuple(c.name for c in cams)
        self.estimators = [estimator] if isinstance(estimator, PoseEstimator) \
            else list(estimator)
        if not self.estimators:
            raise InputDataError("PeoplePipeline needs at least one pose estimator")
        self.top_down = list(top_down)
        if cfg.keypoints == "movenet" and len(self.top_down) != len(self.estimators):
            raise InputDataError(
                f"keypoints 'movenet' needs one top-down estimator per pose estimator "
                f"({len(self.estimators)}); got {len(self.top_down)}")
        # box tracks (per view) that association tied to a person: they get crops next frame
        self._crop_targets: dict[str, set[int]] = {}
        # One estimator per worker thread: ONNX Runtime releases the GIL, so two views'
        # network passes run at once (each session single-threaded, DESIGN.md §4).
        self._pool = ThreadPoolExecutor(len(self.estimators), thread_name_prefix="pose") \
            if len(self.estimators) > 1 else None
        self.trackers = {v: ViewTracker(v, cfg.tracking) for v in self.views}
        self.people = Tracks3D(cfg, look_at_point(cams))
        self.motion = MotionStage(cams, cfg.motion) if cfg.motion is not None else None
        self.quality = None if cfg.view_quality is None else ViewQuality(
            len(cams), N_KEYPOINTS, cfg.view_quality)
        self.depth = dict(depth or {})
        self._clock = clock
        self._frames = 0
        self._last_stamp_s: float | None = None
        self._counters: dict[str, int] = {
            "frames": 0, "skipped": 0, "network_passes": 0, "full_frame_passes": 0,
            "kcf_updates": 0, "depth_wrong_size": 0, "crops": 0, "crop_failures": 0}

    @property
    def counters(self) -> dict[str, int]:
        """Tallies of this run: frames, skipped frames, network passes, KCF updates, tracks."""
        return {**self._counters, **self.people.counters}

    @property
    def subject_id(self) -> int | None:
        """Track id of the subject (None before anyone was seen)."""
        return self.people.subject_id

    # ------------------------------------------------------------ per frame

    def step(self, frame: RigFrame) -> PeopleResult:
        """Process one rig frame; a frame with a bad view is counted and skipped, never raised."""
        cfg = self.config
        stages = dict.fromkeys(STAGES, 0.0)
        self._counters["frames"] += 1
        t0 = self._clock()
        images, why = self._check_and_resize(frame)
        last = self._last_stamp_s
        if images is not None and not (np.isfinite(frame.stamp_s) and frame.stamp_s >= 0.0
                                       and (last is None or frame.stamp_s >= last)):
            images, why = None, (f"stamp {frame.stamp_s} s is not finite, negative or before "
                                 f"the previous frame's {last} s; accepted: non-decreasing")
        stages["resize"] = 1e3 * (self._clock() - t0)
        if images is None:
            self._counters["skipped"] += 1
            return PeopleResult(self.people.publish(frame.stamp_s, frame.frame_index, empty=True),
                                self.people.subject_id, stages, (), why)

        k = self._frames
        self._frames += 1
        self._last_stamp_s = frame.stamp_s
        flows: dict[str, dict[int, KeypointFlow]] = {}

        def follow() -> None:  # the flow of the box tracks' keypoints since the last frame
            if self.motion is None:
                return
            t_m = self._clock()
            flows.update(self.motion.step(images, frame.stamp_s, {
                n: {t.track_id: np.where((t.confidence > 0)[:, None], t.keypoints_px, np.nan)
                    for t in tr.tracks} for n, tr in self.trackers.items()}))
            stages["motion"] += 1e3 * (self._clock() - t_m)

        # between network frames (network_every) no keypoint network runs on a tracked view
        network_frame = k % cfg.network_every == 0
        if cfg.keypoints == "movenet":  # the flow runs while the workers run the crops
            observations, network_views = self._top_down_observations(
                images, k, stages, flows, network_frame, follow)
        else:
            follow()
            observations, network_views = self._bottom_up_observations(
                images, k, stages, flows, network_frame)
        observed_ids = [[t.track_id for t in self.trackers[v].tracks] for v in self.views]

        t4 = self._clock()
        stamp = frame.stamp_s
        preds = self.people.predict(stamp)
        groups = associate(self.cameras, observations, preds, cfg.association)
        if cfg.keypoints == "movenet":
            self._crop_targets = crop_targets(self.views, groups, observed_ids)
        t5 = self._clock()
        stages["association"] = 1e3 * (t5 - t4)
        # a frame whose every view the flow carried: its keypoints are last frame's plus the
        # displacements the filter fuses anyway; triangulated and fused again as positions they
        # would count twice and outvote the next network pass that disagrees with them
        carried = self.motion is not None and not network_frame and not network_views
        return self._fuse(frame, observations, preds, groups, stages, network_views, t5,
                          flows, carried)

    def _full_pass_due(self, k: int, v: int) -> bool:
        """Whether view v's network pass of frame k looks at the whole image (new people).

        Counted in network frames: every full_every frames, whatever network_every is.
        """
        every = max(1, round(self.config.full_every / self.config.network_every))
        return (k // self.config.network_every + v) % every == 0

    def _bottom_up_observations(self, images: Mapping[str, NDArray[np.uint8]], k: int,
                                stages: dict[str, float],
                                flows: Mapping[str, Mapping[int, KeypointFlow]],
                                network_frame: bool
                                ) -> tuple[list[list[Observation]], list[str]]:
        """Each view's observations from the OpenPose-style network's ROI passes, flow, KCF."""
        cfg = self.config
        # "alternate": half the views (rounded up) get the network each network frame, in
        # turn; the others ride on the flow and KCF (every view between network frames)
        n_views = len(self.views)
        n_run = n_views if cfg.schedule == "all" else (n_views + 1) // 2
        n_pass = k // cfg.network_every
        run_on = {self.views[(n_pass * n_run + i) % n_views] for i in range(n_run)} \
            if network_frame else set()
        jobs: list[tuple[str, tuple[float, float, float, float] | None]] = []
        for v, name in enumerate(self.views):
            tr = self.trackers[name]
            if name in run_on or not tr.tracks:
                h, w = images[name].shape[:2]
                need_full = not tr.tracks or self._full_pass_due(k, v)
                # the ROI comes from the last boxes grown by the margin: at camera rates a
                # person moves a few pixels per frame, far less than the margin
                roi = None if need_full else union_box(tr.boxes(), cfg.roi_margin, w, h)
                jobs.append((name, roi))
        network_views = [name for name, _ in jobs]
        # KCF on the views the network skips runs beside the network passes (its own time
        # is what "tracking" reports, overlapped or not)
        kcf_views = [n for n in self.views if n not in network_views]
        # between network frames the flow moves the boxes it followed well, KCF the others;
        # on a network frame KCF moves the skipped views' boxes (measured: better p90)
        flow_moved = {n: carry_tracks(self.trackers[n].tracks, flows[n]) for n in kcf_views
                      if n in flows} if not network_frame else {}
        kcf_jobs = {n: self._pool.submit(self._kcf, n, images[n], flow_moved.get(n, set()))
                    for n in kcf_views} if self._pool is not None else {}
        dets = self._run_network(images, jobs)
        for n in kcf_views:
            updates, ms = kcf_jobs[n].result() if n in kcf_jobs \
                else self._kcf(n, images[n], flow_moved.get(n, set()))
            self._counters["kcf_updates"] += updates
            stages["tracking"] += ms
        observations: list[list[Observation]] = []
        for name in self.views:
            img = images[name]
            tr = self.trackers[name]
            t1 = self._clock()
            det = dets.get(name)
            if det is not None:
                stages["network"] += det.timing.network_ms + det.timing.preprocess_ms
                stages["grouping"] += det.timing.grouping_ms
                self._counters["network_passes"] += 1
                full = det.roi_px == (0, 0, *det.image_size_px)
                self._counters["full_frame_passes"] += full
                tr.update(img, [(p.keypoints_px, p.confidence) for p in det.poses],
                          full_frame=full)
                # KCF carries the tracks the network missed (occlusion) to this image
                self._counters["kcf_updates"] += tr.predict(img, stale_only=True)
            stages["tracking"] += 1e3 * (self._clock() - t1)
            observations.append(_view_observations(tr, flows.get(name),
                                                   flow_moved.get(name, set())))
        return observations, network_views

    def _top_down_observations(self, images: Mapping[str, NDArray[np.uint8]], k: int,
                               stages: dict[str, float],
                               flows: Mapping[str, Mapping[int, KeypointFlow]],
                               network_frame: bool, follow: Callable[[], None]
                               ) -> tuple[list[list[Observation]], list[str]]:
        """Each view's observations from top-down crops of the associated people.

        The finder (full-image passes) and the crops of the boxes as they were after the
        previous frame run side by side on the workers, while KCF carries the other tracks of
        the views the finder skips. Then per view: the finder's people update the box tracks,
        each crop's keypoints replace its track's, and KCF carries the tracks still stale. A
        crop that fails (the network raises, the box left the image, too few keypoints) is
        counted and skipped: its track rides on KCF. Between network frames neither runs on a
        tracked view: the flow carries the tracks it followed well, KCF the others; on every
        frame the keypoints the flow followed replace KCF's box shift. Only the boxes a 3D
        track claims (the crop targets) are carried keypoint by keypoint; the others keep
        their pose and move by the median flow or KCF. follow: fills flows (run by this
        thread while the workers run).
        """
        pose_jobs = [(name, None) for v, name in enumerate(self.views)
                     if not self.trackers[name].tracks
                     or (network_frame and self._full_pass_due(k, v))]
        crops = crop_jobs(self.views, {v: self.trackers[v].tracks for v in self.views},
                          self._crop_targets) if network_frame else []
        finder_views = {name for name, _ in pose_jobs}
        cropped = {v: {j.track_id for j in crops if j.view == v} for v in self.views}
        moved: dict[str, set[int]] = {v: set() for v in self.views}
        flow_moved: dict[str, set[int]] = {v: set() for v in self.views}

        def claimed(name: str) -> dict[int, KeypointFlow] | None:
            # keypoint by keypoint the flow carries only the boxes a 3D track claims; one no
            # track claims moves rigidly (flow chained over many frames drifts its keypoints
            # apart, and the views' poses of a new person then miss the epipolar gate)
            if name not in flows:
                return None
            ids = self._crop_targets.get(name, set())
            return {i: f for i, f in flows[name].items() if i in ids}

        def carry_others() -> None:
            follow()
            for name in self.views:
                if name in finder_views:
                    continue
                t0 = self._clock()
                tr = self.trackers[name]
                moved[name] = {t.track_id for t in tr.tracks} - cropped[name]
                own = claimed(name)
                if not network_frame and own is not None:
                    others = [t for t in tr.tracks if t.track_id in moved[name]]
                    flow_moved[name] = carry_tracks(
                        [t for t in others if t.track_id in own], own) | carry_tracks(
                        [t for t in others if t.track_id not in own], flows[name], rigid=True)
                    for t in others:
                        if t.track_id in flow_moved[name]:
                            t.fresh = False
                self._counters["kcf_updates"] += tr.carry(images[name],
                                                          moved[name] - flow_moved[name])
                stages["tracking"] += 1e3 * (self._clock() - t0)

        dets, poses = self._run_jobs(images, pose_jobs, crops, stages, meanwhile=carry_others)
        observations: list[list[Observation]] = []
        for name in self.views:
            img = images[name]
            tr = self.trackers[name]
            t1 = self._clock()
            det = dets.get(name)
            if det is not None:
                stages["grouping"] += det.timing.grouping_ms
                self._counters["network_passes"] += 1
                self._counters["full_frame_passes"] += 1
                tr.update(img, [(p.keypoints_px, p.confidence) for p in det.poses],
                          full_frame=True)
            for job, pose in zip(crops, poses, strict=True):
                if job.view != name:
                    continue
                self._counters["crops"] += 1
                if pose is None:
                    self._counters["crop_failures"] += 1
                # (a track the finder's pass just dropped takes no keypoints)
                elif tr.refresh(img, job.track_id, pose.keypoints_px, pose.confidence):
                    moved[name].add(job.track_id)
            if det is None:  # the finder's pass re-placed the tracks it matched
                stale = {t.track_id for t in tr.tracks} - moved[name]
            else:
                stale = {t.track_id for t in tr.tracks if not t.fresh} - moved[name]
            self._counters["kcf_updates"] += tr.carry(img, stale)
            stages["tracking"] += 1e3 * (self._clock() - t1)
            observations.append(_view_observations(tr, claimed(name), flow_moved[name]))
        return observations, [name for name, _ in pose_jobs]

    def _run_jobs(self, images: Mapping[str, NDArray[np.uint8]],
                  pose_jobs: Sequence[tuple[str, tuple[float, float, float, float] | None]],
                  crops: Sequence[CropJob], stages: dict[str, float],
                  meanwhile: Callable[[], None] = lambda: None
                  ) -> tuple[dict[str, Detections2D], list[Pose2D | None]]:
        """Finder passes and crops on the workers (worker k owns estimator k and crop net k).

        meanwhile: work for this thread while the workers run (it must not touch them).
        """
        costs = [JOB_COST["pose"]] * len(pose_jobs) + [JOB_COST["crop"]] * len(crops)
        shares = balance(costs, len(self.estimators)) \
            if self._pool is not None else [list(range(len(costs)))]
        shares = [s for s in shares if s]

        def run_share(worker: int, share: Sequence[int]
                      ) -> list[tuple[int, Detections2D | Pose2D | None, float]]:
            out: list[tuple[int, Detections2D | Pose2D | None, float]] = []
            for i in share:
                t0 = self._clock()
                if i < len(pose_jobs):
                    name, roi = pose_jobs[i]
                    out.append((i, self.estimators[worker].estimate(images[name], roi), 0.0))
                    continue
                job = crops[i - len(pose_jobs)]
                try:
                    pose = self.top_down[worker].estimate(images[job.view], job.box)
                except (InputDataError, RuntimeError):
                    pose = None  # a failed crop is a skipped keypoint set, never a crash
                out.append((i, pose, 1e3 * (self._clock() - t0)))
            return out

        if self._pool is None or len(shares) < 2:
            meanwhile()
            results = run_share(0, shares[0]) if shares else []
        else:
            futures = [self._pool.submit(run_share, w, sh) for w, sh in enumerate(shares)]
            meanwhile()
            results = [r for f in futures for r in f.result()]
        dets: dict[str, Detections2D] = {}
        poses: list[Pose2D | None] = [None] * len(crops)
        for i, value, ms in results:
            if i < len(pose_jobs):
                assert isinstance(value, Detections2D)
                dets[pose_jobs[i][0]] = value
                stages["network"] += value.timing.network_ms + value.timing.preprocess_ms
            else:
                assert value is None or isinstance(value, Pose2D)
                poses[i - len(pose_jobs)] = value
                stages["crops"] += ms
        return dets, poses

    def _fuse(self, frame: RigFrame, observations: list[list[Observation]],
              preds: list[TrackPrediction], groups: list[Group], stages: dict[str, float],
              network_views: Sequence[str], t5: float,
              flows: Mapping[str, Mapping[int, KeypointFlow]], carried: bool) -> PeopleResult:
        """Triangulate each associated group, gate it, fuse it and its flow into the 3D tracks.

        carried: every view's keypoints came from the flow; only its displacements are fused.
        """
        cfg = self.config
        stamp = frame.stamp_s
        depth = self._depth_images(frame)
        fused = []
        by_track = {p.track_id: p for p in preds}
        # detections no track took: fragments of a tracked person (split by the network)
        free = [set(range(len(o))) - {g.members[v] for g in groups
                                       if g.track_id is not None and v in g.members}
                for v, o in enumerate(observations)]
        for g in () if carried else groups:
            pred = by_track.get(g.track_id) if g.track_id is not None else None
            if pred is not None and cfg.fragment_gate_px > 0:
                for v, k in g.members.items():
                    others = [observations[v][j] for j in sorted(free[v]) if j != k]
                    if others:
                        observations[v][k] = merge_fragments(
                            self.cameras[v], pred, observations[v][k], others,
                            cfg.fragment_gate_px)
            vs = sorted(g.members)
            if len(vs) < 2 and not any(self.views[v] in depth for v in vs):
                continue
            obs = [observations[v][g.members[v]] for v in vs]
            if pred is not None and cfg.fix_left_right:
                obs = [fix_left_right(self.cameras[v], pred, o) for v, o in zip(vs, obs,
                                                                                 strict=True)]
            tri: Triangulated | None = None
            if len(vs) >= 2:
                uv = np.stack([o.keypoints_px for o in obs])
                cf = np.stack([o.confidence for o in obs])
                if self.quality is not None:
                    cf = cf * self.quality.weights(vs)
                tri = triangulate([self.cameras[v] for v in vs], uv, cf, cfg.triangulation)
                if self.quality is not None:
                    self.quality.update(vs, tri)
            for v, o in zip(vs, obs, strict=True):
                if self.views[v] in depth:  # keypoints one view sees take the depth map's z
                    tri = fill_from_depth(tri, self.cameras[v], o, depth[self.views[v]],
                                          cfg.depth_rel_std, cfg.triangulation.sigma_px)
            assert tri is not None
            tri = plausible(tri, cfg.max_body_radius_m)
            if cfg.bone_gate:
                tri = bones_plausible(tri)
            if cfg.reach_gate:
                tri = reach_plausible(tri, pred)
            if int(tri.valid.sum()) < cfg.min_keypoints:
                continue
            fused.append((g.track_id, tri, len(vs)))
        t6 = self._clock()
        stages["triangulation"] = 1e3 * (t6 - t5)

        moved = self._displacements(groups, flows, preds)
        t7 = self._clock()
        stages["motion"] += 1e3 * (t7 - t6)
        self.people.update(stamp, fused, moved)
        stages["kalman"] = 1e3 * (self._clock() - t7)
        return PeopleResult(self.people.publish(stamp, frame.frame_index),
                            self.people.subject_id, stages, tuple(network_views),
                            displacements=moved)

    # ------------------------------------------------------------ helpers

    def _displacements(self, groups: Sequence[Group],
                       flows: Mapping[str, Mapping[int, KeypointFlow]],
                       preds: Sequence[TrackPrediction]
                       ) -> dict[int, dict[str, Displacement]]:
        """Each known 3D track's flow measurements, view by view (its groups' box tracks)."""
        cfg = self.config.motion
        if cfg is None or not flows:
            return {}
        by_track = {p.track_id: p for p in preds}
        out: dict[int, dict[str, Displacement]] = {}
        for g in groups:
            pred = by_track.get(g.track_id) if g.track_id is not None else None
            trk = self.people.track(g.track_id) if pred is not None else None
            if pred is None or trk is None:
                continue
            kf = trk.kalman
            known = pred.valid & kf.clone_ok
            if not known.any():
                continue
            views: dict[str, Displacement] = {}
            for v, k in g.members.items():
                name = self.views[v]
                box = self.trackers[name].tracks[k]
                flow = flows.get(name, {}).get(box.track_id)
                if flow is None or flow.t0_s != kf.clone_stamp_s:
                    continue
                views[name] = displacements(self.cameras[v], flow, pred.points, kf.clone,
                                            known, cfg)
            if views:
                out[pred.track_id] = views
        return out

    def _depth_images(self, frame: RigFrame) -> dict[str, NDArray[np.float32]]:
        out = {}
        for cam in self.cameras:
            source = self.depth.get(cam.name)
            if source is None:
                continue
            img = np.asarray(source(frame), dtype=np.float32)
            if img.shape != (cam.image_size[1], cam.image_size[0]):
                self._counters["depth_wrong_size"] += 1  # unusable this frame, never fatal
                continue
            out[cam.name] = img
        return out

    def _kcf(self, view: str, image: NDArray[np.uint8], moved: set[int]) -> tuple[int, float]:
        t0 = self._clock()
        n = self.trackers[view].predict(image, moved=moved)
        return n, 1e3 * (self._clock() - t0)

    def _run_network(self, images: Mapping[str, NDArray[np.uint8]],
                     jobs: Sequence[tuple[str, tuple[float, float, float, float] | None]]
                     ) -> dict[str, Detections2D]:
        """Pose network on each (view, roi); views run in parallel with several estimators.

        Job i goes to estimator i mod n, and each estimator runs its jobs one after the other:
        an estimator is never used by two threads at once (an OpenVINO infer request refuses
        that, "Infer Request is busy").
        """
        if self._pool is None or len(jobs) < 2:
            # one pass with flip and a second estimator idle: its backend takes the mirror
            mirror = (self.estimators[1].backend, self._pool) \
                if self._pool is not None and self.config.flip else None
            return {name: self.estimators[0].estimate(images[name], roi, mirror=mirror)
                    for name, roi in jobs}
        n = min(len(self.estimators), len(jobs))

        def run_share(k: int) -> dict[str, Detections2D]:
            est = self.estimators[k]
            return {name: est.estimate(images[name], roi) for name, roi in jobs[k::n]}

        out: dict[str, Detections2D] = {}
        for f in [self._pool.submit(run_share, k) for k in range(n)]:
            out.update(f.result())
        return {name: out[name] for name, _ in jobs}

    def close(self) -> None:
        """Stop the worker threads (if any)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None

    def __enter__(self) -> PeoplePipeline:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _check_and_resize(self, frame: RigFrame
                          ) -> tuple[dict[str, NDArray[np.uint8]] | None, str]:
        out: dict[str, NDArray[np.uint8]] = {}
        for cam in self.cameras:
            img = frame.views.get(cam.name)
            if img is None:
                return None, f"view {cam.name!r} is missing; the rig has {choices(self.views)}"
            if not isinstance(img, np.ndarray) or img.dtype != np.uint8 or img.ndim != 3 \
                    or img.shape[2] != 3 or img.size == 0:
                shape = getattr(img, "shape", None)
                return None, (f"view {cam.name!r} is not a non-empty (H, W, 3) uint8 image "
                              f"(shape {shape})")
            nw, nh = self.native[cam.name]
            w, h = cam.image_size
            size = (img.shape[1], img.shape[0])
            if size not in ((nw, nh), (w, h)):
                return None, (f"view {cam.name!r} is {size[0]}x{size[1]}, expected {nw}x{nh} "
                              f"(its calibration) or {w}x{h} (the working size)")
            out[cam.name] = img if size == (w, h) else np.asarray(cv2.resize(
                img, (w, h), interpolation=cv2.INTER_AREA), dtype=np.uint8)
        return out, ""


class Tracks3D:
    """The 3D tracks of one rig: Kalman per person, identities, re-entry, subject choice.

    centre_world: the point the cameras look at (3,) [m]; the subject is the person nearest
    to it in the ground plane when a subject has to be chosen.
    """

    def __init__(self, config: PeopleConfig, centre_world: FloatArray) -> None:
        self.config = config
        self.centre_world = np.asarray(centre_world, dtype=np.float64)
        self.tracks: list[_Track] = []
        self.lost: list[_Track] = []
        self.subject_id: int | None = None
        self._next_id = 0
        self._seq = 0
        self.counters: dict[str, int] = {"tracks_started": 0, "reidentified": 0}

    def predict(self, stamp_s: float) -> list[TrackPrediction]:
        """Advance every track to stamp_s [s]; their predicted keypoints for association."""
        preds = []
        for trk in self.tracks:
            trk.kalman.predict(stamp_s)
            s = trk.kalman.state()
            preds.append(TrackPrediction(trk.track_id, s.position, s.valid))
        return preds

    def track(self, track_id: int | None) -> _Track | None:
        """Return the live track of an id (None when there is none)."""
        return next((t for t in self.tracks if t.track_id == track_id), None)

    def update(self, stamp_s: float,
               fused: Sequence[tuple[int | None, Triangulated, int]],
               moved: Mapping[int, Mapping[str, Displacement]] | None = None) -> None:
        """Fuse this frame's people: (track id or None for a new person, points, n views).

        moved: track id → view → flow displacements of its keypoints since the last frame
        (fused first: the position gate then sees a prediction that knows the motion).
        """
        by_id = {t.track_id: t for t in self.tracks}
        motion = self.config.motion
        if motion is not None and motion.fuse:
            for moved_id, views in (moved or {}).items():
                trk = by_id.get(moved_id)
                if trk is None:
                    continue
                for d in views.values():
                    if trk.kalman.update_displacement(d.H_px, d.dz_px, d.R_px2, d.valid,
                                                      motion.gate).any():
                        trk.last_seen_s = stamp_s
        for track_id, tri, n_views in fused:
            known = by_id.get(track_id) if track_id is not None else None
            if known is None:
                if n_views < self.config.min_views_new:
                    continue
                known = self._start(tri.points, tri.valid, stamp_s)
                by_id[known.track_id] = known
            known.kalman.update(tri.points, tri.covariance, tri.valid)
            known.confidence = np.where(tri.valid, tri.confidence, known.confidence * 0.5)
            known.last_seen_s = stamp_s
            state = known.kalman.state()
            if state.valid.any():
                known.last_centre = state.position[state.valid].mean(axis=0)
        self._retire(stamp_s)
        self._select_subject()

    def _start(self, points: FloatArray, valid: NDArray[np.bool_], stamp_s: float) -> _Track:
        centre = points[valid].mean(axis=0)
        kf = KeypointKalman(N_KEYPOINTS, self.config.kalman)
        kf.predict(stamp_s)
        # A track not updated this frame whose keypoints all aged out of its filter can no
        # longer be associated (nothing to reproject), although it is not retired yet: the
        # same person coming back near where it was last seen continues it, like a lost one.
        stale = None
        stale_d = self.config.reid_m
        for trk in self.tracks:
            if trk.last_seen_s < stamp_s and not trk.kalman.state().valid.any():
                d = float(np.linalg.norm((trk.last_centre - centre)[:2]))
                if d < stale_d:
                    stale, stale_d = trk, d
        best, best_d = None, stale_d
        for old in self.lost:
            assert old.lost_at is not None
            d = float(np.linalg.norm((old.lost_at - centre)[:2]))
            if d < best_d:
                best, best_d = old, d
        self.counters["tracks_started"] += 1
        if best is None and stale is not None:
            self.counters["reidentified"] += 1
            stale.kalman = kf
            return stale
        if best is not None:
            self.lost.remove(best)
            track_id = best.track_id
            self.counters["reidentified"] += 1
        else:
            track_id = self._next_id
            self._next_id += 1
        trk = _Track(track_id, kf, stamp_s, np.zeros(N_KEYPOINTS))
        self.tracks.append(trk)
        return trk

    def _retire(self, stamp_s: float) -> None:
        keep = []
        for t in self.tracks:
            if stamp_s - t.last_seen_s <= self.config.lost_s:
                keep.append(t)
                continue
            t.lost_at = t.last_centre
            self.lost.append(t)
        self.tracks = keep
        self.lost = [t for t in self.lost if stamp_s - t.last_seen_s <= self.config.reid_s]

    def _select_subject(self) -> None:
        ids = {t.track_id for t in self.tracks} | {t.track_id for t in self.lost}
        if self.subject_id in ids:
            return  # latched: a subject stays the subject while its identity lives
        best, best_d = None, np.inf
        for t in self.tracks:
            s = t.kalman.state()
            if not s.valid.any():
                continue
            d = float(np.linalg.norm((s.position[s.valid].mean(0) - self.centre_world)[:2]))
            if d < best_d:
                best, best_d = t.track_id, d
        self.subject_id = best

    def publish(self, stamp_s: float, frame_index: int, *, empty: bool = False) -> SkeletonSet:
        """Return the SkeletonSet of the tracks seen within lost_s (none when empty)."""
        skeletons = []
        for t in () if empty else self.tracks:
            s = t.kalman.state()
            if not s.valid.any():
                continue
            skeletons.append(Skeleton3D(
                track_id=t.track_id, stamp_s=max(0.0, stamp_s), frame_index=frame_index,
                keypoints=s.position, covariance=s.covariance, velocity=s.velocity,
                confidence=np.clip(np.where(s.valid, t.confidence, 0.0), 0.0, 1.0),
                valid=s.valid, velocity_covariance=s.velocity_covariance, seq=self._seq))
        self._seq += 1
        return SkeletonSet(stamp_s=max(0.0, stamp_s), frame_index=frame_index,
                           skeletons=tuple(skeletons), seq=self._seq - 1)
