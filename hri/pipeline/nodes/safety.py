"""Safety-model node: `SkeletonSet` → body-region hitboxes (`HitboxSet`) and the speed heat-map.

The hitboxes are what the controller guards against; the heat-map (allowed speed per voxel
around the arm) is published at a lower rate for the recorder and for tools. In a cell with
depth it also turns each `DepthCloud` into the `Occupancy` no skeleton, background or robot
link explains (`control.safety.occupancy`), with the cloud's stamp: the hitboxes of the same
frame, and only those, explain it (it waits ``depth_wait_s`` for them), the arm state nearest
its stamp filters the robot out.
"""

from __future__ import annotations

import collections
import dataclasses
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from control.arm.kinematics import reach
from control.arm.robot import Robot
from control.safety.calibration import UncertaintyCalibration
from control.safety.decider import decision_params
from control.safety.heatmap import build_safety_map
from control.safety.hitboxes import HitboxArrays, HitboxModel, KeypointHold, keypoint_accels
from control.safety.occupancy import OccupancyResult, RobotCapsules, UnexplainedOccupancy
from control.safety.pairs import SafetyParams
from control.safety.regions import load_regions
from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import (
    ArmState,
    DepthCloud,
    HitboxSet,
    Occupancy,
    SafetyMap,
    SkeletonSet,
    implied_speed_bound,
)
from hri.pipeline.config import CellConfig, ControllerConfig, SafetyConfig
from hri.pipeline.nodes.lockstep import pull
from hri.pipeline.window import SampleWindow
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, TypedSubscriber

SAME_FRAME_S = 1e-6
"""Stamps this close [s] are one camera frame (the depth pair and the pose views)."""


def safety_calibration(cfg: SafetyConfig, k_sigma: float) -> UncertaintyCalibration:
    """Return the keypoint uncertainty calibration the cell's ``[safety].uncertainty`` names.

    ``profile``: the calibration of the cell's perception profile (``[safety].profile``; its
    velocity part falls back to k · velocity_sigma when the profile has no velocity
    measurements); ``reported``: none. A profile that cannot be read is a `ConfigError`
    naming it (the node must not run on bounds it does not have).
    """
    reported = UncertaintyCalibration.reported(k_sigma, cfg.velocity_sigma)
    if cfg.uncertainty == "reported":
        return reported
    from control.safety.profile import load_profile

    try:
        profile = load_profile(cfg.profile)
    except InputDataError as exc:
        raise ConfigError(f"[safety].profile: {exc}") from None
    cal = profile.calibration(k_sigma)
    if cal.velocity_fallback_mps.max() <= 0.0:  # no velocity section: the configured sigma
        cal = dataclasses.replace(cal, velocity_floor_mps=reported.velocity_floor_mps,
                                  velocity_factor=reported.velocity_factor,
                                  velocity_fallback_mps=reported.velocity_fallback_mps)
    return cal


_REMEASURE = (": its keypoint bounds may not cover this cell's errors; measure the cell with "
              "`hri eval cell --config CELL --json E` and `tools/perception_profile.py --eval "
              "E --out P`, then set [safety].profile = P")


def profile_mismatch(cfg: CellConfig) -> str | None:
    """Say why the cell's perception profile was not measured for its perception, or None.

    Compares the views and the ``people_config_sha256`` the profile's eval recorded with the
    cell's views, the digest of the tracking stage its perception node builds
    (`nodes.perception.run_options`) and the crop network's precision. None too when the cell
    does not calibrate with a profile or its detector is not the tracking stage (nothing to
    compare). Not compared:
    ``[source].image_scale`` (the profile does not record it).
    """
    if cfg.safety.uncertainty != "profile" or cfg.perception.detector != "people":
        return None
    from control.safety.profile import load_profile
    from hri.pipeline.nodes.perception import run_options
    from perception.builder import people_config_digest

    try:
        profile = load_profile(cfg.safety.profile)
    except InputDataError as exc:
        return str(exc)
    views = list(cfg.perception.views or cfg.source.views)
    if cfg.source.kind == "recording":
        from perception.recording import read_recording_info

        info = read_recording_info(cfg.source.path)
        fps = info.fps
        views = views or list(info.views)
    else:
        fps = cfg.source.fps
    measured_views = profile.provenance.get("eval_views")
    if measured_views is not None and sorted(measured_views) != sorted(views):
        return (f"perception profile {cfg.safety.profile} was measured with views "
                f"{sorted(measured_views)}, this cell's perception uses {sorted(views)}"
                + _REMEASURE)
    options = run_options(cfg.perception, frame_gap_s=cfg.perception.every / fps)
    mine = people_config_digest(options.config)
    measured = profile.provenance.get("eval_config") or {}
    theirs = measured.get("people_config_sha256")
    if theirs == mine:
        if options.config.keypoints != "movenet":
            return None
        # Profiles from before the INT8 crop network record only the networks' precision.
        crops = measured.get("crop_precision", measured.get("precision"))
        if crops is None or crops == options.keypoint_precision:
            return None
        return (f"perception profile {cfg.safety.profile} was measured with the crop network "
                f"at {crops}, this cell runs it at {options.keypoint_precision} "
                "([perception].crop_precision)" + _REMEASURE)
    return (f"perception profile {cfg.safety.profile} was measured for another perception "
            f"configuration (people_config_sha256 {str(theirs)[:12]}…, this cell "
            f"{mine[:12]}…)" + _REMEASURE)


def safety_params(cfg: SafetyConfig, controller: ControllerConfig) -> SafetyParams:
    """Return the `control.safety` parameters of a cell (`decider.decision_params`).

    The arm applies the newest speed command until its watchdog brakes it
    (``command_timeout_s`` without a command), so a decided cap holds that long at most:
    that is the hold the rules add to the reaction time (at least the control period).
    """
    return decision_params(controller.period_s,
                           max(controller.period_s, controller.command_timeout_s),
                           SafetyParams(max_perception_age_s=cfg.max_perception_age_s,
                                        stop_decel=cfg.stop_decel, robot_z_r=cfg.robot_z_r,
                                        sensing_z_d=cfg.sensing_z_d))


@dataclass(frozen=True)
class MapGrid:
    """The heat-map grid: origin (3,) [m, world], shape in voxels, voxel size [m]."""

    origin: np.ndarray
    shape: tuple[int, int, int]
    voxel_size: float

    @staticmethod
    def around(robot: Robot, voxel_size: float) -> MapGrid:
        """Return a box covering everything the arm can reach (plus one voxel)."""
        r = reach(robot) + voxel_size
        base = robot.T_world_base[:3, 3]
        lo = base - np.array([r, r, 0.0])
        n_xy = int(np.ceil(2 * r / voxel_size))
        n_z = int(np.ceil((base[2] + r) / voxel_size))
        return MapGrid(lo, (n_xy, n_xy, max(n_z, 1)), voxel_size)


class SafetyNode:
    """Turns each received skeleton set into hitboxes (and every n-th into a heat-map).

    history: samples kept per statistics series (None: all, for a replay's summary; a live
    node keeps a bounded window). occupancy: the cell's depth stage (None: no depth);
    clock: monotonic seconds, for how long a depth cloud waits for its frame's hitboxes.
    """

    def __init__(self, cfg: SafetyConfig, params: SafetyParams, robot: Robot,
                 node: Node | None = None, model: HitboxModel | None = None, *,
                 history: int | None = None, occupancy: UnexplainedOccupancy | None = None,
                 clock: Callable[[], float] = time.monotonic,
                 depth_wait_s: float = 0.05) -> None:
        self.cfg = cfg
        self.params = params
        self.robot = robot
        self.model = model if model is not None else HitboxModel(
            velocity_sigma=cfg.velocity_sigma)
        self.calibration = safety_calibration(cfg, self.model.k_sigma)
        """Applied to every received skeleton first: the bounds the safety suite measures."""
        # One hold for the stream (it keeps each track apart); the suite measures with it.
        self.hold = KeypointHold(self.model.k_sigma * self.model.velocity_sigma,
                                 self.model.k_sigma,
                                 accel=keypoint_accels(load_regions().human_accels)) \
            if cfg.keypoint_hold else None
        self._hold_stamp = -math.inf
        self.grid = MapGrid.around(robot, cfg.map_voxel_m)
        self.processed = 0
        # SampleWindow: a live node's window takes its memory at once (a deque grows until full)
        self.speed_bounds = SampleWindow(history)
        """Per set: the fastest measured hitbox's speed bound max(|v0|, |v1|) + k·sigma [m/s]."""
        self.unmeasured_share = SampleWindow(history)
        """Per set: the share of hitboxes without measured endpoints (ISO speed, grown radius)."""
        self.on_processed: Callable[[float], None] | None = None
        """Called with the perception stamp once a set's hitboxes are published."""
        self.link_faults: Callable[[HitboxSet], list[HitboxSet]] | None = None
        """Fault injection on the hop to the controller (tests): new message → messages to send."""
        self.occupancy = occupancy
        self.depth_wait_s = depth_wait_s
        self.on_occupancy: Callable[[OccupancyResult], None] | None = None
        """Called with each depth frame's result once its occupancy is published (sinks)."""
        self.on_depth_taken: Callable[[float], None] | None = None
        """Called with a depth cloud's stamp when the node takes it off its subscriber."""
        self.depth_counts: collections.Counter[str] = collections.Counter()
        """Depth frames: processed, invalid, with unexplained occupancy, without arm state."""
        self._clock = clock
        self._recent: collections.deque[HitboxArrays] = collections.deque(maxlen=32)
        self._arm: collections.deque[ArmState] = collections.deque(maxlen=256)
        self._pending: collections.deque[tuple[float, DepthCloud]] = collections.deque(
            maxlen=16)
        self._sub: TypedSubscriber[SkeletonSet] | None = None
        self._pub_hb: TypedPublisher[HitboxSet] | None = None
        self._pub_map: TypedPublisher[SafetyMap] | None = None
        self._sub_depth: TypedSubscriber[DepthCloud] | None = None
        self._sub_arm: TypedSubscriber[ArmState] | None = None
        self._pub_occ: TypedPublisher[Occupancy] | None = None
        self._wake = threading.Event()
        """Set when a skeleton set or a depth cloud is queued (what a depth cell waits on)."""
        if node is not None:
            self._sub = node.subscriber(Topic.SKELETONS, queue_size=64, wake=self._wake)
            self._pub_hb = node.publisher(Topic.HITBOXES)
            self._pub_map = node.publisher(Topic.SAFETY_MAP)
            if occupancy is not None:
                self._sub_depth = node.subscriber(Topic.DEPTH, queue_size=16, wake=self._wake)
                self._sub_arm = node.subscriber(Topic.ARM_STATE, queue_size=256)
                self._pub_occ = node.publisher(Topic.OCCUPANCY)

    def process(self, skeletons: SkeletonSet, *, poll_depth: bool = False
                ) -> tuple[HitboxSet, SafetyMap | None]:
        """Hitboxes of one set, plus the heat-map when it is due; publishes both.

        In a cell with depth the clouds whose frame's hitboxes are in are judged between the
        two; poll_depth: take the clouds that came off the subscriber first (the live node;
        lock-step replay hands them in with `sync_depth`).
        """
        hb = self._hitboxes(skeletons)
        if self.occupancy is not None:
            self._recent.append(dataclasses.replace(hb, stamp_s=skeletons.stamp_s))
        msg = hb.to_message()
        if len(hb):
            bound = implied_speed_bound(hb.v0, hb.v1, hb.speed_sigma)[hb.measured]
            self.speed_bounds.append(float(bound.max()) if bound.size else math.nan)
            self.unmeasured_share.append(float(np.mean(~hb.measured)))
        due = self.processed % self.cfg.map_every == 0
        self.processed += 1
        if self._pub_hb is not None:
            for out in (self.link_faults(msg) if self.link_faults is not None else [msg]):
                self._pub_hb.publish(out)
        if self.on_processed is not None:
            self.on_processed(skeletons.stamp_s)
        if self.occupancy is not None:  # the occupancy goes to the controller: before the map
            if poll_depth:
                self._poll_depth()
            else:
                self._flush_depth(force=False)
        # The heat-map (~15 ms of CPU) is for the recorder and tools, never on the path to the
        # controller: it is built after the hitboxes went out (built before, it held every
        # n-th set back by its build time: the safety stage's p99 in `hri bench e2e`).
        heat = self.heatmap(hb) if due else None
        if heat is not None and self._pub_map is not None:
            self._pub_map.publish(heat)
        return msg, heat

    # -- depth -----------------------------------------------------------------------------------
    def offer_arm_state(self, msg: ArmState) -> None:
        """Hand the arm's measured state in (the self-filter's input)."""
        self._arm.append(msg)

    def _robot_at(self, stamp_s: float) -> RobotCapsules | None:
        """Return the self-filter's capsules at the arm state nearest stamp_s (None: none in 0.5 s).

        The links at that state and carried by its velocity to stamp_s (`RobotCapsules.swept`).
        """
        if self.occupancy is None or not self._arm:
            return None
        arm = min(self._arm, key=lambda a: abs(a.stamp_s - stamp_s))
        dt = abs(arm.stamp_s - stamp_s)
        if dt > 0.5:
            return None
        return RobotCapsules.swept(self.robot, np.asarray(arm.q), np.asarray(arm.qd),
                                   stamp_s - arm.stamp_s, self.occupancy.params.self_margin)

    def process_depth(self, cloud: DepthCloud) -> Occupancy:
        """Judge one depth cloud with the hitboxes of its own frame; publish its occupancy.

        Only the same frame's hitboxes explain it: an earlier set would explain away a person
        perception has lost since (the controller then guards the newer set, without them).
        A frame perception withheld explains nothing (everything it saw is unexplained).
        """
        assert self.occupancy is not None, "process_depth needs the node's occupancy stage"
        people = next((h for h in reversed(self._recent)
                       if abs(h.stamp_s - cloud.stamp_s) <= SAME_FRAME_S),
                      HitboxArrays.empty(cloud.stamp_s))
        robot = self._robot_at(cloud.stamp_s)
        res = self.occupancy(cloud, people, robot)
        self.depth_counts["frames"] += 1
        self.depth_counts["invalid"] += int(not res.valid)
        self.depth_counts["unexplained"] += int(len(res.hitboxes) > 0)
        self.depth_counts["no_arm_state"] += int(robot is None)
        msg = res.to_message()
        if self._pub_occ is not None:
            self._pub_occ.publish(msg)
        if self.on_occupancy is not None:
            self.on_occupancy(res)
        return msg

    def _flush_depth(self, force: bool) -> None:
        """Judge the waiting clouds whose frame's hitboxes came, or that waited long enough."""
        newest = self._recent[-1].stamp_s if self._recent else -math.inf
        now = self._clock()
        while self._pending:
            received, cloud = self._pending[0]
            if not (force or cloud.stamp_s <= newest + 1e-9
                    or now - received >= self.depth_wait_s):
                break
            self._pending.popleft()
            self.process_depth(cloud)

    def _poll_depth(self) -> None:
        if self._sub_arm is not None:
            for a in self._sub_arm.drain():
                self.offer_arm_state(a)
        if self._sub_depth is not None:
            now = self._clock()
            for c in self._sub_depth.drain():
                self._pending.append((now, c))
                if self.on_depth_taken is not None:
                    self.on_depth_taken(c.stamp_s)
        self._flush_depth(force=False)

    def sync_depth(self, depth_sent: int, arm_states_sent: int, timeout_s: float) -> bool:
        """Lock-step: take that many arm states, then judge that many depth clouds in order.

        The clouds' frames were synced (`sync`) before, so each finds its own hitboxes.
        """
        ok = True
        if self._sub_arm is not None:
            ok &= pull(self._sub_arm, arm_states_sent, timeout_s, self.offer_arm_state)
        if self._sub_depth is not None:
            ok &= pull(self._sub_depth, depth_sent, timeout_s,
                       lambda c: self._pending.append((-math.inf, c)))
        self._flush_depth(force=True)
        return ok

    @property
    def occupancy_sent(self) -> int:
        """Occupancy frames published so far."""
        return 0 if self._pub_occ is None else self._pub_occ.sent

    def _hitboxes(self, skeletons: SkeletonSet) -> HitboxArrays:
        """Return the set's hitboxes, with the keypoints it lost held forward.

        A set older than the last one (the transport refuses those already) is taken as it is,
        without the hold.
        """
        people = [self.calibration.apply(s) for s in skeletons.skeletons]
        if self.hold is None or skeletons.stamp_s < self._hold_stamp \
                or any(s.stamp_s < self._hold_stamp for s in people):
            return self.model.from_skeletons(people, skeletons.stamp_s)
        parts = []
        for sk in sorted(people, key=lambda s: s.stamp_s):
            parts.append(self.model.from_skeleton(*self.hold.apply(sk)))
            self._hold_stamp = max(self._hold_stamp, sk.stamp_s)
        self._hold_stamp = max(self._hold_stamp, skeletons.stamp_s)
        stamps = [s.stamp_s for s in skeletons.skeletons]
        return HitboxArrays.concat(parts, min([skeletons.stamp_s, *stamps]))

    def heatmap(self, hb: HitboxArrays) -> SafetyMap:
        """Build the allowed speed over the arm's reach for these hitboxes."""
        g = self.grid
        return build_safety_map(hb, self.params, origin=g.origin, shape=g.shape,
                                voxel_size=g.voxel_size, point_radius=float(self.robot.radii.max()))

    def sync(self, skeletons_sent: int, timeout_s: float) -> list[HitboxSet]:
        """Lock-step: process skeleton sets until that many reached the subscriber."""
        out: list[HitboxSet] = []
        if self._sub is not None:
            pull(self._sub, skeletons_sent, timeout_s, lambda m: out.append(self.process(m)[0]))
        return out

    @property
    def hitboxes_sent(self) -> int:
        """Hitbox sets published so far."""
        return 0 if self._pub_hb is None else self._pub_hb.sent

    @property
    def maps_sent(self) -> int:
        """Heat-maps published so far."""
        return 0 if self._pub_map is None else self._pub_map.sent

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait until the hitbox (and occupancy) publishers have a subscriber."""
        return ((self._pub_hb is None or self._pub_hb.wait_matched(timeout_s))
                and (self._pub_occ is None or self._pub_occ.wait_matched(timeout_s)))

    def step(self, timeout_s: float) -> HitboxSet | None:
        """Wait up to ``timeout_s`` for one skeleton set and process it.

        A cell with depth wakes for a depth cloud too: its occupancy is judged as soon as the
        cloud and its frame's hitboxes are in (or it waited ``depth_wait_s``), not when the
        next skeleton set comes.
        """
        if self._sub is None:
            return None
        if self.occupancy is None:
            msg = self._sub.recv(timeout_s)
            return None if msg is None else self.process(msg)[0]
        self._wake.clear()  # before looking: whatever is queued from now on sets it again
        msg = self._sub.try_recv()
        if msg is None:
            self._poll_depth()
            wait = timeout_s
            if self._pending:  # a cloud waiting for its hitboxes: not longer than depth_wait_s
                wait = min(wait, self._pending[0][0] + self.depth_wait_s - self._clock())
            self._wake.wait(max(wait, 0.0))
            msg = self._sub.try_recv()
        out = None if msg is None else self.process(msg, poll_depth=True)[0]
        self._poll_depth()
        return out
