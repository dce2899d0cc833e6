"""``cell.toml``: one work cell's configuration, validated field by field into frozen dataclasses.

Every section is optional; defaults give the bundled demo (Pose2Sim recording, Panda beside the
person, zenoh on loopback). A wrong field raises ``ConfigError`` naming the section, the key,
the value and what is accepted; so does a value past the safe limits below (``MAX_*``,
``MIN_*``), which would switch a protection off. Relative paths are taken from the file's folder.
"""

from __future__ import annotations

import math
import os
import tomllib
from collections.abc import Collection, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal, TypeVar, get_args

from control.safety.profile import PROFILES_DIR
from hri.core.errors import ConfigError, choices
from hri.core.paths import demo_recording
from hri.ros2.graph import (
    RELIABILITIES,
    Reliability,
    check_domain_id,
    check_namespace,
    check_node_name,
    check_topic_name,
)
from hri.transport.config import NodeRole, TransportConfig, check_endpoint, from_table

DEFAULT_CELL_PROFILE = PROFILES_DIR / "demo-cell.json"
"""The demo cell's measured perception profile (`hri eval cell`, `tools/perception_profile.py`)."""

SourceKind = Literal["recording", "cameras"]
LoopMode = Literal["none", "restart", "bounce"]
DetectorKind = Literal["people", "network", "keypoints2d"]
RuleName = Literal["hri", "ssm-classic", "fixed-zones", "unguarded"]
RestartPolicy = Literal["always", "on-failure", "never"]
UncertaintySource = Literal["profile", "reported"]
Schedule = Literal["alternate", "all"]
"""`perception.people.SCHEDULES` (not imported: the config must load without perception)."""
KeypointSource = Literal["movenet", "openpose"]
"""`perception.people.KEYPOINT_SOURCES` (not imported, as `Schedule`)."""
CropPrecision = Literal["f32", "bf16", "int8"]
"""`perception.pose.movenet.CROP_PRECISIONS` (not imported, as `Schedule`)."""
NodeName = Literal["perception", "safety", "controller", "simulation", "recorder", "ros2"]
TaskKind = Literal["blocks", "waypoints"]
NODE_NAMES: tuple[NodeName, ...] = get_args(NodeName)

_T = TypeVar("_T")

# Safe limits: past them a value switches a protection off (issue 16), so they are refused.
MAX_PERCEPTION_AGE_S = 1.0
"""[safety].max_perception_age_s: older perception is trusted as the scene (0.3 s by default;
a person at the ISO 13855 2 m/s moves 2 m in 1 s)."""
MAX_STOP_DECEL = 10.0
"""[safety].stop_decel [m/s²]: the heat-map assumes every link point brakes this hard; more
than a collaborative arm's braking shrinks the separation it keeps to nothing."""
MAX_PERIOD_S = 0.05
"""[controller].period_s: one decision holds for a whole period."""
MAX_COMMAND_TIMEOUT_S = 0.1
"""[controller].command_timeout_s: the arm keeps its last command this long on its own."""
MAX_COMMAND_AGE_S = 1.5
"""[controller].max_command_age_s: the arm takes commands built on perception up to this old
(the perception age limit plus every hop; more lets a replayed command move the arm)."""
MIN_BRAKE_FRACTION = 0.5
"""[controller].brake_fraction: the arm brakes at this fraction of its deceleration limits
(the controller's per-link stopping decelerations follow from it); a weak brake would keep
the arm stopped near people."""
MAX_STALL_S = 5.0
"""[source].stall_s: a camera silent this long is reported as stopped."""
MAX_LEASE_S = 10.0
"""[transport].lease_s: a hung peer is declared gone after it (zenoh's default)."""
MAX_STOP_TIMEOUT_S = 30.0
"""[supervisor].stop_timeout_s: SIGINT/SIGTERM stops the daemon within this."""
MAX_BACKOFF_S = 60.0
"""[supervisor].backoff_initial_s and backoff_max_s: a node is away this long at most."""
MAX_CLOCK_OFFSET_S = 0.05
"""[clock].max_offset_s: the controller misjudges perception ages by up to this much."""


def _unknown(table: Mapping[str, Any], allowed: set[str], where: str) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise ConfigError(f"{where} has unknown keys {extra}; accepted: {choices(sorted(allowed))}")


def _number(table: Mapping[str, Any], key: str, where: str, default: float, *,
            low: float | None = None, high: float | None = None,
            low_open: bool = False, why: str = "") -> float:
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ConfigError(f"{where}.{key} is {value!r}; a finite number is required")
    v = float(value)
    reason = f" ({why})" if why else ""
    if low is not None and (v <= low if low_open else v < low):
        raise ConfigError(f"{where}.{key} is {v}; it must be {'>' if low_open else '>='} {low}"
                          + reason)
    if high is not None and v > high:
        raise ConfigError(f"{where}.{key} is {v}; it must be <= {high}{reason}")
    return v


def _integer(table: Mapping[str, Any], key: str, where: str, default: int, *, low: int = 0,
             high: int = 2**31 - 1) -> int:
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{where}.{key} is {value!r}; an integer is required")
    if not low <= value <= high:
        raise ConfigError(f"{where}.{key} is {value}; accepted range is [{low}, {high}]")
    return int(value)


def _choice(table: Mapping[str, Any], key: str, where: str, default: str,
            accepted: tuple[str, ...]) -> Any:
    value = table.get(key, default)
    if value not in accepted:
        raise ConfigError(f"{where}.{key} is {value!r}; accepted: {choices(accepted)}")
    return value


def _bool(table: Mapping[str, Any], key: str, where: str, default: bool) -> bool:
    value = table.get(key, default)
    if not isinstance(value, bool):
        raise ConfigError(f"{where}.{key} is {value!r}; accepted: true, false")
    return value


def _strings(table: Mapping[str, Any], key: str, where: str,
             default: tuple[str, ...]) -> tuple[str, ...]:
    value = table.get(key, list(default))
    if isinstance(value, str) or not isinstance(value, list) or not all(
            isinstance(v, str) and v for v in value):
        raise ConfigError(f"{where}.{key} is {value!r}; a list of non-empty strings is required")
    return tuple(value)


def _vector(table: Mapping[str, Any], key: str, where: str, default: tuple[float, ...],
            size: int) -> tuple[float, ...]:
    value = table.get(key, list(default))
    if (not isinstance(value, list) or len(value) != size or not all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
            for v in value)):
        raise ConfigError(f"{where}.{key} is {value!r}; a list of {size} finite numbers is "
                          "required")
    return tuple(float(v) for v in value)


def _table(raw: Mapping[str, Any], key: str) -> Mapping[str, Any]:
    value = raw.get(key, {})
    if not isinstance(value, Mapping):
        raise ConfigError(f"[{key}] must be a table, got {value!r}")
    return value


def _profile_path(value: Any, where: str, base_dir: Path) -> Path:
    """Resolve a shipped profile's name (``demo-cell``, ``fast``) or a path relative to the file."""
    if isinstance(value, str) and value and "/" not in value and not value.endswith(".json"):
        path = PROFILES_DIR / f"{value}.json"
        if not path.is_file():
            names = sorted(p.stem for p in PROFILES_DIR.glob("*.json"))
            raise ConfigError(f"{where} is {value!r}; accepted: a shipped profile {names} or "
                              "a path to a profile JSON file")
        return path
    return _path(value, where, base_dir).resolve()


def _path(value: Any, where: str, base_dir: Path) -> Path:
    if not isinstance(value, str) or not value:
        raise ConfigError(f"{where} is {value!r}; a path string is required")
    p = Path(value)
    return p if p.is_absolute() else base_dir / p


@dataclass(frozen=True)
class SourceConfig:
    """Where frames come from: a recording (optionally looped) or camera devices.

    loop: ``restart`` jumps back to frame 0, ``bounce`` plays forward then backward so the
    person's motion stays continuous (no teleport for the trackers and the oracle);
    devices: OpenCV capture indices or URLs (kind ``cameras``), one per view, named ``views``;
    fps: capture rate asked of the cameras [Hz]; stall_s: a view silent this long is reported
    as stopped [s].
    """

    kind: SourceKind = "recording"
    path: Path = field(default_factory=demo_recording)
    loop: LoopMode = "bounce"
    views: tuple[str, ...] = ()
    devices: tuple[str, ...] = ()
    fps: float = 30.0
    stall_s: float = 0.5
    image_scale: float = 0.25
    """Recorded frames are shrunk by this factor once (memory for looping; the network's input
    is smaller still)."""


@dataclass(frozen=True)
class PerceptionConfig:
    """How skeletons are made.

    detector: ``people`` — the tracking stage (`perception.people`: ROI network, KCF,
    cross-view association, Kalman filter, track ids); ``network`` — the pose network with the
    pipeline's thin adapter (largest person per view, finite-difference velocity);
    ``keypoints2d`` — the recording's own OpenPose keypoints with that adapter (fast replays).

    views: the views used (empty: all of the source's); every: run on every n-th source frame
    (the rest are dropped); network_every: of those, the network runs on every n-th
    (``people`` only: the image-motion stage carries the keypoints between, so skeletons come
    at the source rate / every while the network runs at a fraction of it; the motion stage
    runs only on frames at most 40 ms apart, so a decimated cell keeps network_every = 1);
    input_width/height: network input box [px]; threads: network threads per pose worker
    (the backend, its precision and the workers — at least one per view — are
    `hri.evaluation.perception.RunOptions()` defaults, what `hri bench perception` measures).

    kalman_accel_std: the ``people`` stage's Kalman process noise, the std of a keypoint's
    white acceleration [m/s²] (``perception.kalman.KalmanParams.accel_std``). At a decimated
    rate a large value lets every measurement's noise into the velocity; the person's real
    acceleration over the reaction time is bounded separately by the safety rule's per-region
    acceleration, so this only has to track the current velocity. kalman_max_age_gaps: a
    keypoint not updated for this many network periods is reported invalid (its covariance
    keeps growing meanwhile, so its hitbox grows with it).

    schedule: the ``people`` stage's network schedule (`perception.people.PeopleConfig.
    schedule`): ``alternate`` runs the network on half of the views each frame (KCF bridges
    the others), ``all`` on every view each frame (twice the network passes; at a decimated
    rate the alternate schedule leaves each view's keypoints a whole extra period old).
    keypoints: where the ``people`` stage's keypoints come from: ``movenet`` — a top-down
    crop of each tracked person through MoveNet Thunder (the default operating point,
    `perception.people.PeopleConfig()`), ``openpose`` — the OpenPose-style network itself
    (the previous operating point, `perception.people.PROFILES["openpose"]`).
    crop_precision: the MoveNet crop network's precision when it differs from the pose
    network's (``int8``: the INT8 model, `perception.pose.movenet`); unset: the same.

    The defaults are the demo cell's (``configs/cell.toml``: 4 views on quarter-size frames,
    skeletons at 30 Hz, the networks at 10 Hz), but for ``crop_precision``, which the cell sets
    to ``int8`` (four views on two cores); what the cell does not set comes from the tracking
    stage's own defaults (`perception.people.PeopleConfig`, `perception.builder.RunOptions`).
    """

    detector: DetectorKind = "people"
    views: tuple[str, ...] = ()
    every: int = 2
    network_every: int = 3
    input_width: int = 136
    input_height: int = 240
    threads: int = 2
    min_views: int = 2
    kalman_accel_std: float = 1.0
    kalman_max_age_gaps: float = 5.0
    schedule: Schedule = "all"
    keypoints: KeypointSource = "movenet"
    crop_precision: CropPrecision | None = None


@dataclass(frozen=True)
class SafetyConfig:
    """Speed rule and fail-safe thresholds (``control.safety``).

    max_perception_age_s: perception older than this means brake [s]; map_every: publish the
    heat-map every n-th hitbox set; map_voxel_m: its voxel size [m]; stop_decel: the stopping
    deceleration [m/s²] the heat-map and the replay's oracle assume (the controller takes each
    link's own from the task path: `control.safety.decider`).

    uncertainty: how each received keypoint's reported covariances become the bounds the
    hitboxes inflate by (`control.safety.calibration`): ``profile`` (default) calibrates them
    with the perception profile ``profile`` (made by `tools/perception_profile.py`: per
    keypoint floor + factor · reported std covering 95 % of the measured position and velocity
    errors; the safety suite measures the rules with such bounds); ``reported``: k · the
    reported position std and velocity_sigma for every velocity (no calibration).

    profile: the perception profile ``profile`` calibrates with: a shipped profile's name
    (``demo-cell``, ``fast``: `control/safety/profiles/`) or a path relative to the
    ``cell.toml``, measured for THIS cell's perception settings: the bounds are only as good
    as the errors they were calibrated on. `hri eval cell --config cell.toml --json E`, then
    `tools/perception_profile.py --eval E --out P`. Default: ``demo-cell``. A profile measured for
    other perception settings (its recorded ``people_config_sha256`` differs from the cell's) is
    reported by `hri run --check` and the safety node's log.

    velocity_sigma: std [m/s] of a perceived keypoint's velocity error, per axis, where no
    calibrated velocity bound exists (``reported``, or a profile without velocities); the
    hitboxes' speed bound adds k·sigma to every closing speed (0.6: the per-axis error RMS
    the ``people`` stage measured on the demo recording).

    keypoint_hold: carry a keypoint the skeletons lose for a moment forward from its last
    measurement under the human-motion bounds (`control.safety.hitboxes.KeypointHold`; the
    safety suite measures with it), instead of an unmeasured hitbox at once.

    max_arm_state_age_s: the live controller brakes when the newest arm state is older than
    this [s] (the arm may have moved since: at 2 rad/s, 0.1 s is 0.2 rad); the simulation
    publishes one each period, a ROS 2 arm driver through the bridge at its own rate.
    """

    rule: RuleName = "hri"
    max_perception_age_s: float = 0.3
    stop_decel: float = 3.0
    robot_z_r: float = 0.02
    sensing_z_d: float = 0.02
    map_every: int = 20
    map_voxel_m: float = 0.15
    velocity_sigma: float = 0.6
    keypoint_hold: bool = True
    uncertainty: UncertaintySource = "profile"
    profile: Path = DEFAULT_CELL_PROFILE
    max_arm_state_age_s: float = 0.1


@dataclass(frozen=True)
class DepthConfig:
    """Stereo depth in the loop (`perception.depth`, `control.safety.occupancy`).

    enabled: the cell declares depth — its controller then guards the occupancy no skeleton
    explains like a person of unknown speed, and brakes when that depth is missing, late
    (older than ``[safety].max_perception_age_s``) or invalid; a cell without depth runs as
    before. left, right: the source's rectified stereo views (their calibration a rectified
    pair, posed in the world like the pose views; they are not pose views and are not shrunk
    by ``[source].image_scale``); scale: the pair is shrunk by this before SGBM;
    num_disparities, block_size: SGBM's search range [px at that scale] and window;
    max_depth_m: farther points are dropped; voxel_m: the cloud's voxel [m]; every: the depth
    stage runs on every n-th perception frame (its cost per frame is the pose stage's order:
    a 30 Hz pose stage keeps depth at 10 Hz with 3; the occupancy must still arrive within
    ``[safety].max_perception_age_s``).

    background: ``"start"`` — the first ``background_frames`` depth frames are the empty
    cell (nobody may be in view then; the arm is filtered out) — or the path of a recording
    of the empty cell (its stereo views, same names). min_valid_fraction: a depth frame with
    fewer valid pixels is invalid; self_margin_m: the robot's links grow by this in the
    self-filter; explained_margin_m: the hitboxes grow by this; shadow_m: unknown capsules
    cover this stretch behind what the camera sees; min_cluster_voxels: smaller clusters are
    noise; roi_min, roi_max: the monitored box [m, world] (empty: everything in range).
    """

    enabled: bool = False
    left: str = ""
    right: str = ""
    scale: float = 0.5
    num_disparities: int = 64
    block_size: int = 5
    max_depth_m: float = 6.0
    voxel_m: float = 0.05
    every: int = 1
    background: str = "start"
    background_frames: int = 5
    min_valid_fraction: float = 0.2
    self_margin_m: float = 0.08
    explained_margin_m: float = 0.05
    shadow_m: float = 0.3
    min_cluster_voxels: int = 10
    roi_min: tuple[float, ...] = ()
    roi_max: tuple[float, ...] = ()

    @property
    def views(self) -> tuple[str, ...]:
        """The stereo views when depth is enabled, else none."""
        return (self.left, self.right) if self.enabled else ()


@dataclass(frozen=True)
class ControllerConfig:
    """The time-triggered loop: period T [s], physics step h [s], braking fraction of a_max.

    The simulator plays each period as sub-periods of 2h that follow the controller's model
    exactly, so T must be a whole multiple of 2h.

    command_timeout_s: the arm brakes on its own when no command came for this long [s];
    max_command_age_s: it brakes on a command built on perception older than this [s] (camera
    stamp to now: a delayed or replayed command; `hri.pipeline.nodes.arm_watchdog`). It must
    exceed ``[safety].max_perception_age_s``, past which the controller brakes anyway (not
    given: 0.5 s, or that age + 0.2 s when it is larger).
    """

    period_s: float = 0.01
    physics_step_s: float = 0.001
    brake_fraction: float = 1.0
    command_timeout_s: float = 0.05
    max_command_age_s: float = 0.5


@dataclass(frozen=True)
class RobotConfig:
    """The arm and where it stands.

    placement ``beside-person``: base on the floor at ``offset_m`` (world x, y; z added to the
    floor height) from the recorded person's mean hip position, facing them (the default
    puts the arm 1.5 m to the side of the Pose2Sim subject, who sways towards it);
    ``fixed``: base at ``base_xyz`` [m, world] turned ``base_yaw_deg``.
    """

    name: str = "panda"
    placement: Literal["beside-person", "fixed"] = "beside-person"
    offset_m: tuple[float, float, float] = (0.0, 1.5, 0.0)
    base_xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    base_yaw_deg: float = 0.0


@dataclass(frozen=True)
class TaskConfig:
    """The pick-and-place cycle, visited in order and repeated.

    kind: ``blocks`` — a blocks task planned by `control.planning` (stack ``blocks`` blocks
    into a tower, put them back) turned into joint targets (`control.tasks.cycle.planned_cycle`),
    the table turned ``table_yaw_deg`` about the base's z axis from the base's x axis (which
    faces the person); ``waypoints`` — the joint-space ``waypoints`` [rad] as given.
    """

    kind: TaskKind = "blocks"
    blocks: int = 2
    table_yaw_deg: float = 90.0
    waypoints: tuple[tuple[float, ...], ...] = (
        (0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8),
        (0.9, 0.4, 0.0, -1.8, 0.0, 2.2, 0.8),
        (0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8),
        (-0.9, 0.4, 0.0, -1.8, 0.0, 2.2, 0.8),
    )


@dataclass(frozen=True)
class ReplayConfig:
    """Deterministic replay: perception of frame k is used from stamp + latency_s on [s]."""

    latency_s: float = 0.1
    step_timeout_s: float = 5.0


@dataclass(frozen=True)
class SupervisorConfig:
    """Daemon process policy (`hri.pipeline.supervisor`).

    restart: which exits are restarted; backoff_initial_s / backoff_max_s: the wait before a
    restart, doubling after each failed run up to the cap [s]; window_s: a run shorter than
    this is a failed run [s] (a longer one resets the count and the backoff); max_restarts:
    the daemon gives up after this many failed runs in a row plus one; stop_timeout_s: on
    SIGINT/SIGTERM every node is stopped (the arm first) or killed within this [s].
    """

    restart: RestartPolicy = "always"
    backoff_initial_s: float = 0.5
    backoff_max_s: float = 10.0
    max_restarts: int = 20
    window_s: float = 60.0
    stop_timeout_s: float = 3.0
    nodes: tuple[NodeName, ...] = ("perception", "safety", "controller", "simulation")


ROS2_ROUTER = "tcp/127.0.0.1:7447"
"""Where rmw_zenoh's router (``ros2 run rmw_zenoh_cpp rmw_zenohd``) listens by default."""


@dataclass(frozen=True)
class Ros2Config:
    """The ROS 2 bridge (`hri node ros2`): hri in a ROS 2 graph over rmw_zenoh.

    The bridge joins the ROS graph with a zenoh session of its own (``mode``, ``connect`` to
    the rmw_zenoh router, ``listen``), never the cell's: ROS peers cannot reach the cell's
    keys through it. It is ROS node ``namespace``/``node_name`` in ``domain_id``
    (``ROS_DOMAIN_ID``) and publishes, with ``reliability`` and keep-last ``depth``:
    the speed override on ``speed_override_topic`` (std_msgs/msg/Float64, 0–1, like
    ssm_safety_ros's ``/speed_ovr``) and the per-link speed limits on ``link_limits_topic``
    (std_msgs/msg/Float64MultiArray [m/s]) ``publish_rate_hz`` times a second, 0 / zeros when
    the controller's command is older than ``[controller].command_timeout_s`` (a ROS consumer
    that keeps the last value must never keep a stale "go"); the hitboxes on
    ``hitboxes_topic`` (visualization_msgs/msg/MarkerArray, markers expiring after
    ``marker_lifetime_s``); each person's keypoints on ``people_prefix``/person_<track id>/
    keypoints (geometry_msgs/msg/PoseArray), at most ``max_people`` at once, a person's topic
    withdrawn ``person_timeout_s`` after the track was last seen.

    arm_state: the bridge is the cell's arm-state source: it subscribes to
    ``joint_states_topic`` (sensor_msgs/msg/JointState) and publishes the arm state of the
    joints named ``joint_names`` (the ROS names, in the robot's joint order). That is the one
    thing it may publish into the cell, and then the simulation node must not run. A joint
    state older than ``joint_state_timeout_s`` is a fault: the bridge publishes no arm state
    and a speed override of 0 until fresh ones come, and the controller brakes
    (``[safety].max_arm_state_age_s``).
    """

    domain_id: int = 0
    namespace: str = "/"
    node_name: str = "hri_bridge"
    mode: Literal["peer", "client"] = "peer"
    connect: tuple[str, ...] = (ROS2_ROUTER,)
    listen: tuple[str, ...] = ("tcp/127.0.0.1:0",)
    reliability: Reliability = "reliable"
    depth: int = 10
    speed_override_topic: str = "/speed_ovr"
    link_limits_topic: str = "/hri/link_speed_limits"
    hitboxes_topic: str = "/hri/hitboxes"
    people_prefix: str = "/hri/people"
    publish_rate_hz: float = 50.0
    marker_lifetime_s: float = 0.5
    person_timeout_s: float = 2.0
    max_people: int = 8
    arm_state: bool = False
    joint_states_topic: str = "/joint_states"
    joint_names: tuple[str, ...] = ()
    joint_state_timeout_s: float = 0.1

    def transport(self) -> TransportConfig:
        """Build the zenoh configuration of the bridge's ROS-side session."""
        return TransportConfig(cell="ros2", mode=self.mode, listen=self.listen,
                               connect=self.connect)


@dataclass(frozen=True)
class ClockConfig:
    """The cell's time base (`hri.pipeline.cellclock`).

    max_offset_s: a node whose clock parts from the daemon's by more than this stops [s] (the
    perception age the controller sees is off by up to this much); join_timeout_s: how long a
    node started alone waits for the daemon's clock [s].
    """

    max_offset_s: float = 0.01
    join_timeout_s: float = 10.0


@dataclass(frozen=True)
class CellConfig:
    """The whole ``cell.toml``."""

    transport: TransportConfig = field(default_factory=TransportConfig)
    source: SourceConfig = field(default_factory=SourceConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    depth: DepthConfig = field(default_factory=DepthConfig)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    robot: RobotConfig = field(default_factory=RobotConfig)
    task: TaskConfig = field(default_factory=TaskConfig)
    replay: ReplayConfig = field(default_factory=ReplayConfig)
    supervisor: SupervisorConfig = field(default_factory=SupervisorConfig)
    clock: ClockConfig = field(default_factory=ClockConfig)
    ros2: Ros2Config = field(default_factory=Ros2Config)
    path: Path | None = None

    def with_source(self, path: Path) -> CellConfig:
        """Return the same cell reading another recording."""
        return replace(self, source=replace(self.source, kind="recording", path=path))


_SECTIONS = {"transport", "source", "perception", "safety", "depth", "controller", "robot",
             "task", "replay", "supervisor", "clock", "ros2"}


def _source(t: Mapping[str, Any], base: Path) -> SourceConfig:
    w = "[source]"
    _unknown(t, {"kind", "path", "loop", "views", "devices", "fps", "stall_s", "image_scale"}, w)
    d = SourceConfig()
    kind = _choice(t, "kind", w, d.kind, get_args(SourceKind))
    devices = _strings(t, "devices", w, ())
    views = _strings(t, "views", w, ())
    if kind == "cameras":
        if not devices:
            raise ConfigError(f"{w}.devices is empty; kind 'cameras' needs one device per view "
                              "(an OpenCV index like \"0\" or a URL)")
        if views and len(views) != len(devices):
            raise ConfigError(f"{w}.views has {len(views)} names but devices has "
                              f"{len(devices)}; give one name per device")
    path = _path(t["path"], f"{w}.path", base) if "path" in t else d.path
    return SourceConfig(kind=kind, path=path, loop=_choice(t, "loop", w, d.loop,
                                                            get_args(LoopMode)),
                        views=views, devices=devices,
                        fps=_number(t, "fps", w, d.fps, low=0.0, low_open=True, high=1000.0),
                        stall_s=_number(t, "stall_s", w, d.stall_s, low=0.0, low_open=True,
                                        high=MAX_STALL_S,
                                        why="a silent camera must be reported"),
                        image_scale=_number(t, "image_scale", w, d.image_scale, low=0.0,
                                            low_open=True, high=1.0))


def _perception(t: Mapping[str, Any]) -> PerceptionConfig:
    w = "[perception]"
    _unknown(t, {"detector", "views", "every", "network_every", "input_width", "input_height",
                 "threads", "min_views", "kalman_accel_std", "kalman_max_age_gaps",
                 "schedule", "keypoints", "crop_precision"}, w)
    d = PerceptionConfig()
    size = []
    for key, default in (("input_width", d.input_width), ("input_height", d.input_height)):
        v = _integer(t, key, w, default, low=8, high=4096)
        if v % 8:
            raise ConfigError(f"{w}.{key} is {v}; it must be a multiple of 8 px")
        size.append(v)
    views = _strings(t, "views", w, d.views)
    min_views = _integer(t, "min_views", w, d.min_views, low=2, high=64)
    if views and len(views) < min_views:
        raise ConfigError(f"{w}.views has {len(views)} views; triangulation needs at least "
                          f"min_views = {min_views}")
    return PerceptionConfig(
        detector=_choice(t, "detector", w, d.detector, get_args(DetectorKind)), views=views,
        every=_integer(t, "every", w, d.every, low=1, high=1000),
        network_every=_integer(t, "network_every", w, d.network_every, low=1, high=100),
        input_width=size[0],
        input_height=size[1], threads=_integer(t, "threads", w, d.threads, low=1, high=64),
        min_views=min_views,
        kalman_accel_std=_number(t, "kalman_accel_std", w, d.kalman_accel_std, low=0.0,
                                 low_open=True, high=100.0),
        kalman_max_age_gaps=_number(t, "kalman_max_age_gaps", w, d.kalman_max_age_gaps,
                                    low=1.0, high=20.0),
        schedule=_choice(t, "schedule", w, d.schedule, get_args(Schedule)),
        keypoints=_choice(t, "keypoints", w, d.keypoints, get_args(KeypointSource)),
        crop_precision=None if "crop_precision" not in t else _choice(
            t, "crop_precision", w, "bf16", get_args(CropPrecision)))


def _safety(t: Mapping[str, Any], base: Path) -> SafetyConfig:
    w = "[safety]"
    d = SafetyConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    rule = _choice(t, "rule", w, d.rule, get_args(RuleName))
    if rule == "unguarded":
        guarded = [r for r in get_args(RuleName) if r != "unguarded"]
        raise ConfigError(f"{w}.rule is 'unguarded', which ignores people; accepted: "
                          f"{choices(guarded)} ('unguarded' is a baseline of `hri eval "
                          "safety` only)")
    return SafetyConfig(
        rule=rule,
        max_perception_age_s=_number(t, "max_perception_age_s", w, d.max_perception_age_s,
                                     low=0.0, low_open=True, high=MAX_PERCEPTION_AGE_S,
                                     why="older perception would still count as the scene"),
        stop_decel=_number(t, "stop_decel", w, d.stop_decel, low=0.0, low_open=True,
                           high=MAX_STOP_DECEL,
                           why="the rule would count on braking no arm here has"),
        robot_z_r=_number(t, "robot_z_r", w, d.robot_z_r, low=0.0),
        sensing_z_d=_number(t, "sensing_z_d", w, d.sensing_z_d, low=0.0),
        map_every=_integer(t, "map_every", w, d.map_every, low=1),
        map_voxel_m=_number(t, "map_voxel_m", w, d.map_voxel_m, low=0.01, high=1.0),
        velocity_sigma=_number(t, "velocity_sigma", w, d.velocity_sigma, low=0.0, high=10.0),
        keypoint_hold=_bool(t, "keypoint_hold", w, d.keypoint_hold),
        uncertainty=_choice(t, "uncertainty", w, d.uncertainty, get_args(UncertaintySource)),
        profile=(_profile_path(t["profile"], f"{w}.profile", base) if "profile" in t
                 else d.profile),
        max_arm_state_age_s=_number(t, "max_arm_state_age_s", w, d.max_arm_state_age_s,
                                    low=0.0, low_open=True, high=1.0))


def _depth(t: Mapping[str, Any], base: Path) -> DepthConfig:
    w = "[depth]"
    d = DepthConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    enabled = _bool(t, "enabled", w, d.enabled)
    left, right = (str(t.get(k, "")) for k in ("left", "right"))
    if enabled and not (left and right and left != right):
        raise ConfigError(f"{w}.enabled needs the stereo views: left and right, two different "
                          f"view names of the source (got left={left!r}, right={right!r})")
    nd = _integer(t, "num_disparities", w, d.num_disparities, low=16, high=512)
    if nd % 16:
        raise ConfigError(f"{w}.num_disparities is {nd}; it must be a multiple of 16")
    block = _integer(t, "block_size", w, d.block_size, low=1, high=31)
    if block % 2 == 0:
        raise ConfigError(f"{w}.block_size is {block}; it must be odd")
    background = t.get("background", d.background)
    if not isinstance(background, str) or not background:
        raise ConfigError(f"{w}.background is {background!r}; accepted: \"start\" or the path "
                          "of a recording of the empty cell")
    if background != "start":
        background = str(_path(background, f"{w}.background", base))
    roi = [_vector(t, k, w, (), 3) if k in t else () for k in ("roi_min", "roi_max")]
    if bool(roi[0]) != bool(roi[1]):
        raise ConfigError(f"{w}.roi_min and roi_max go together; give both or neither")
    if roi[0] and not all(a < b for a, b in zip(roi[0], roi[1], strict=True)):
        raise ConfigError(f"{w}.roi_min {list(roi[0])} must lie below roi_max {list(roi[1])} "
                          "on every axis")
    return DepthConfig(
        enabled=enabled, left=left, right=right,
        scale=_number(t, "scale", w, d.scale, low=0.0, low_open=True, high=1.0),
        num_disparities=nd, block_size=block,
        max_depth_m=_number(t, "max_depth_m", w, d.max_depth_m, low=0.5, high=50.0),
        voxel_m=_number(t, "voxel_m", w, d.voxel_m, low=0.005, high=0.5),
        every=_integer(t, "every", w, d.every, low=1, high=100),
        background=background,
        background_frames=_integer(t, "background_frames", w, d.background_frames, low=1,
                                   high=1000),
        min_valid_fraction=_number(t, "min_valid_fraction", w, d.min_valid_fraction, low=0.0,
                                   high=1.0),
        self_margin_m=_number(t, "self_margin_m", w, d.self_margin_m, low=0.0, high=1.0),
        explained_margin_m=_number(t, "explained_margin_m", w, d.explained_margin_m, low=0.0,
                                   high=1.0),
        shadow_m=_number(t, "shadow_m", w, d.shadow_m, low=0.0, high=2.0),
        min_cluster_voxels=_integer(t, "min_cluster_voxels", w, d.min_cluster_voxels, low=1,
                                    high=100_000),
        roi_min=roi[0], roi_max=roi[1])


def _controller(t: Mapping[str, Any]) -> ControllerConfig:
    w = "[controller]"
    d = ControllerConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    period = _number(t, "period_s", w, d.period_s, low=1e-4, high=MAX_PERIOD_S,
                     why="one decision holds for a whole period")
    step = _number(t, "physics_step_s", w, d.physics_step_s, low=1e-5, high=period)
    n = round(period / (2 * step))
    if n < 1 or abs(n * 2 * step - period) > 1e-9 * period:
        raise ConfigError(f"[controller].period_s {period} is not k x 2 x physics_step_s "
                          f"({2 * step}) for an integer k >= 1")
    timeout = _number(t, "command_timeout_s", w, d.command_timeout_s, low=period,
                      high=MAX_COMMAND_TIMEOUT_S,
                      why="the arm's watchdog: it brakes when commands stop")
    age = _number(t, "max_command_age_s", w, d.max_command_age_s, low=period,
                  high=MAX_COMMAND_AGE_S,
                  why="the arm refuses commands built on perception older than this")
    return ControllerConfig(period_s=period, physics_step_s=step,
                            brake_fraction=_number(t, "brake_fraction", w, d.brake_fraction,
                                                   low=MIN_BRAKE_FRACTION, high=1.0,
                                                   why="the arm must brake as hard as the "
                                                   "speed rule counts on"),
                            command_timeout_s=timeout, max_command_age_s=age)


def _robot(t: Mapping[str, Any]) -> RobotConfig:
    w = "[robot]"
    d = RobotConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    name = t.get("name", d.name)
    from control.arm.robots import ROBOT_NAMES

    if name not in ROBOT_NAMES:
        raise ConfigError(f"{w}.name is {name!r}; accepted: {choices(ROBOT_NAMES)}")
    off = _vector(t, "offset_m", w, d.offset_m, 3)
    return RobotConfig(name=name, placement=_choice(t, "placement", w, d.placement,
                                                    ("beside-person", "fixed")),
                       offset_m=(off[0], off[1], off[2]),
                       base_xyz=(lambda v: (v[0], v[1], v[2]))(
                           _vector(t, "base_xyz", w, d.base_xyz, 3)),
                       base_yaw_deg=_number(t, "base_yaw_deg", w, d.base_yaw_deg,
                                            low=-360.0, high=360.0))


def _task(t: Mapping[str, Any], dof: int) -> TaskConfig:
    w = "[task]"
    _unknown(t, {"kind", "blocks", "table_yaw_deg", "waypoints"}, w)
    d = TaskConfig()
    kind = _choice(t, "kind", w, d.kind, get_args(TaskKind))
    blocks = _integer(t, "blocks", w, d.blocks, low=2, high=8)
    yaw = _number(t, "table_yaw_deg", w, d.table_yaw_deg, low=-180.0, high=180.0)
    if "waypoints" not in t:
        if kind == "waypoints":
            raise ConfigError(f"{w}.kind is 'waypoints' but {w}.waypoints is missing; give "
                              "the joint vectors or use kind = 'blocks'")
        return TaskConfig(kind=kind, blocks=blocks, table_yaw_deg=yaw)
    value = t["waypoints"]
    if not isinstance(value, list) or len(value) < 2:
        raise ConfigError(f"{w}.waypoints must be a list of at least 2 joint vectors")
    out = []
    for i, wp in enumerate(value):
        out.append(_vector({"w": wp}, "w", f"{w}.waypoints[{i}]", (), dof))
    return TaskConfig(kind=kind, blocks=blocks, table_yaw_deg=yaw, waypoints=tuple(out))


def _replay(t: Mapping[str, Any]) -> ReplayConfig:
    w = "[replay]"
    d = ReplayConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    return ReplayConfig(latency_s=_number(t, "latency_s", w, d.latency_s, low=0.0, high=5.0),
                        step_timeout_s=_number(t, "step_timeout_s", w, d.step_timeout_s,
                                               low=0.0, low_open=True, high=600.0))


def _supervisor(t: Mapping[str, Any]) -> SupervisorConfig:
    w = "[supervisor]"
    d = SupervisorConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    nodes = _strings(t, "nodes", w, d.nodes)
    for n in nodes:
        if n not in NODE_NAMES:
            raise ConfigError(f"{w}.nodes has {n!r}; accepted: {choices(NODE_NAMES)}")
    away = "a node is away, the arm braked, that long"
    initial = _number(t, "backoff_initial_s", w, d.backoff_initial_s, low=0.0, low_open=True,
                      high=MAX_BACKOFF_S, why=away)
    return SupervisorConfig(
        restart=_choice(t, "restart", w, d.restart, get_args(RestartPolicy)),
        backoff_initial_s=initial,
        backoff_max_s=_number(t, "backoff_max_s", w, d.backoff_max_s, low=initial,
                              high=MAX_BACKOFF_S, why=away),
        max_restarts=_integer(t, "max_restarts", w, d.max_restarts, low=0, high=1000),
        window_s=_number(t, "window_s", w, d.window_s, low=0.0, low_open=True, high=3600.0),
        stop_timeout_s=_number(t, "stop_timeout_s", w, d.stop_timeout_s, low=0.0,
                               low_open=True, high=MAX_STOP_TIMEOUT_S,
                               why="SIGINT must stop the daemon"),
        nodes=tuple(nodes))  # type: ignore[arg-type]  # each checked against NODE_NAMES


def _clock(t: Mapping[str, Any]) -> ClockConfig:
    w = "[clock]"
    d = ClockConfig()
    _unknown(t, set(d.__dataclass_fields__), w)
    return ClockConfig(
        max_offset_s=_number(t, "max_offset_s", w, d.max_offset_s, low=0.0, low_open=True,
                             high=MAX_CLOCK_OFFSET_S,
                             why="the controller would misjudge perception ages by that"),
        join_timeout_s=_number(t, "join_timeout_s", w, d.join_timeout_s, low=0.0,
                               low_open=True, high=600.0))


def _transport(t: Mapping[str, Any], base_dir: Path,
               env: Mapping[str, str] | None) -> TransportConfig:
    out = from_table(t, base_dir=base_dir, env=env)
    if out.lease_s is not None and out.lease_s > MAX_LEASE_S:
        raise ConfigError(f"[transport].lease_s is {out.lease_s}; it must be <= {MAX_LEASE_S} "
                          "(a hung node must be declared gone)")
    return out


def _ros2(t: Mapping[str, Any], dof: int) -> Ros2Config:
    w = "[ros2]"
    d = Ros2Config()
    _unknown(t, set(d.__dataclass_fields__), w)
    mode = _choice(t, "mode", w, d.mode, ("peer", "client"))
    connect = tuple(check_endpoint(e) for e in _strings(t, "connect", w, d.connect))
    listen = tuple(check_endpoint(e) for e in _strings(t, "listen", w, d.listen))
    if mode == "client" and not connect:
        raise ConfigError(f"{w}.mode is 'client' but {w}.connect is empty; give the rmw_zenoh "
                          f"router, e.g. {ROS2_ROUTER!r}")
    if not connect and not listen:
        raise ConfigError(f"{w} has neither connect nor listen endpoints; give the rmw_zenoh "
                          f"router in connect, e.g. {ROS2_ROUTER!r}")
    topics = {}
    for key in ("speed_override_topic", "link_limits_topic", "hitboxes_topic", "people_prefix",
                "joint_states_topic"):
        value = t.get(key, getattr(d, key))
        topics[key] = check_topic_name(value, f"{w}.{key}")
    named = [topics[k] for k in topics if k != "people_prefix"]
    if len(set(named)) != len(named):
        raise ConfigError(f"{w} topics {named} must be distinct")
    for k, v in topics.items():
        if k != "people_prefix" and v.startswith(topics["people_prefix"] + "/"):
            raise ConfigError(f"{w}.{k} is {v!r}, inside people_prefix "
                              f"{topics['people_prefix']!r} where the per-person topics live")
    arm_state = _bool(t, "arm_state", w, d.arm_state)
    joint_names = _strings(t, "joint_names", w, d.joint_names)
    if arm_state and len(joint_names) != dof:
        raise ConfigError(f"{w}.joint_names has {len(joint_names)} names but the robot has "
                          f"{dof} joints; with arm_state = true give each joint's ROS name, in "
                          "the robot's joint order")
    if len(set(joint_names)) != len(joint_names):
        raise ConfigError(f"{w}.joint_names {list(joint_names)} has repeated names")
    reliability: Reliability = _choice(t, "reliability", w, d.reliability, RELIABILITIES)
    return Ros2Config(
        domain_id=check_domain_id(t.get("domain_id", d.domain_id), f"{w}.domain_id"),
        namespace=check_namespace(t.get("namespace", d.namespace), f"{w}.namespace"),
        node_name=check_node_name(t.get("node_name", d.node_name), f"{w}.node_name"),
        mode=mode, connect=connect, listen=listen, reliability=reliability,
        depth=_integer(t, "depth", w, d.depth, low=1, high=10_000),
        speed_override_topic=topics["speed_override_topic"],
        link_limits_topic=topics["link_limits_topic"], hitboxes_topic=topics["hitboxes_topic"],
        people_prefix=topics["people_prefix"],
        publish_rate_hz=_number(t, "publish_rate_hz", w, d.publish_rate_hz, low=1.0,
                                high=1000.0),
        marker_lifetime_s=_number(t, "marker_lifetime_s", w, d.marker_lifetime_s, low=0.0,
                                  low_open=True, high=60.0),
        person_timeout_s=_number(t, "person_timeout_s", w, d.person_timeout_s, low=0.0,
                                 low_open=True, high=600.0),
        max_people=_integer(t, "max_people", w, d.max_people, low=1, high=64),
        arm_state=arm_state, joint_states_topic=topics["joint_states_topic"],
        joint_names=joint_names,
        joint_state_timeout_s=_number(t, "joint_state_timeout_s", w, d.joint_state_timeout_s,
                                      low=0.0, low_open=True, high=1.0))


def check_roles(cfg: CellConfig, nodes: Collection[str] | None = None) -> None:
    """Refuse a cell whose nodes would clash: two arm-state sources, ROS on the cell's hub.

    Only the simulation or the ROS 2 bridge (``[ros2].arm_state``) may publish the arm
    state; the bridge's ROS session must not join the cell's own hub. nodes: the nodes that
    run (default ``[supervisor].nodes``).
    """
    nodes = cfg.supervisor.nodes if nodes is None else nodes
    r = cfg.ros2
    if "ros2" in nodes and r.arm_state and "simulation" in nodes:
        raise ConfigError("[supervisor].nodes runs both 'simulation' and 'ros2' with "
                          "[ros2].arm_state = true: the arm state has one source; drop "
                          "'simulation' (a ROS 2 arm driver replaces it) or set arm_state = "
                          "false")
    hub = set(cfg.transport.listen)
    clash = sorted(hub & set(r.connect)) + sorted(set(cfg.transport.connect) & set(r.connect))
    if "ros2" in nodes and clash:
        raise ConfigError(f"[ros2].connect {list(r.connect)} reaches the cell's own zenoh "
                          f"network at {clash}; the bridge's ROS session must join the "
                          "rmw_zenoh router, apart from the cell (move [transport].listen to "
                          "another port if rmw_zenohd uses 7447)")


def from_mapping(raw: Mapping[str, Any], *, base_dir: Path = Path("."),
                 env: Mapping[str, str] | None = None) -> CellConfig:
    """Validate a parsed ``cell.toml`` (a mapping of sections) into a ``CellConfig``."""
    _unknown(raw, _SECTIONS, "cell.toml")
    robot = _robot(_table(raw, "robot"))
    from control.arm.robots import get_robot

    dof = get_robot(robot.name).dof
    task = _task(_table(raw, "task"), dof)
    if "waypoints" not in _table(raw, "task") and dof != 7:
        raise ConfigError(f"robot {robot.name!r} has {dof} joints; the default task is for a "
                          "7-joint arm, give [task].waypoints")
    cfg = CellConfig(
        transport=_transport(_table(raw, "transport"), base_dir, env),
        source=_source(_table(raw, "source"), base_dir),
        perception=_perception(_table(raw, "perception")),
        safety=_safety(_table(raw, "safety"), base_dir),
        depth=_depth(_table(raw, "depth"), base_dir),
        controller=_controller(_table(raw, "controller")),
        robot=robot, task=task, replay=_replay(_table(raw, "replay")),
        supervisor=_supervisor(_table(raw, "supervisor")), clock=_clock(_table(raw, "clock")),
        ros2=_ros2(_table(raw, "ros2"), dof))
    check_roles(cfg)
    needed = cfg.safety.max_perception_age_s + 2 * cfg.controller.period_s
    if "max_command_age_s" not in _table(raw, "controller"):  # follows the perception age
        cfg = replace(cfg, controller=replace(cfg.controller, max_command_age_s=max(
            cfg.controller.max_command_age_s, cfg.safety.max_perception_age_s + 0.2)))
    elif cfg.controller.max_command_age_s < needed:
        raise ConfigError(
            f"[controller].max_command_age_s = {cfg.controller.max_command_age_s} s refuses the "
            f"controller's own commands: they may be built on perception up to "
            f"[safety].max_perception_age_s = {cfg.safety.max_perception_age_s} s old plus "
            f"two periods; accepted: >= {needed:.3f} s")
    if cfg.ros2.arm_state:  # the bridge is the arm: every node accepts its arm state only
        cfg = replace(cfg, transport=replace(cfg.transport, arm_state_sender=NodeRole.ROS2))
    return cfg


def load_cell_config(path: str | Path) -> CellConfig:
    """Read and validate ``cell.toml``; ``ConfigError`` says which field is wrong and why."""
    p = Path(path)
    try:
        raw = tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"cell configuration {p} does not exist") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"cell configuration {p} is not valid TOML: {exc}") from None
    cfg = from_mapping(raw, base_dir=p.resolve().parent, env=os.environ)
    return replace(cfg, path=p.resolve())


__all__ = [
    "NODE_NAMES", "CellConfig", "ClockConfig", "ControllerConfig", "DepthConfig",
    "PerceptionConfig", "ReplayConfig", "RobotConfig", "Ros2Config", "SafetyConfig",
    "SourceConfig", "SupervisorConfig", "TaskConfig", "check_roles", "from_mapping",
    "load_cell_config",
]
