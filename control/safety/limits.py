"""Speed-limit rules (ours and the baselines), combined into one trajectory time scaling.

Every rule maps a `SafetyScene` (arm link capsules, their speeds at nominal timing, the
perceived people, the clock) to an allowed speed per link [m/s]. Along a fixed path the link
speeds scale linearly with the time scaling s (v_link(s) = s·v_link(1)), so `decide` turns the
per-link limits into s = min(1, min_i allowed_i / v_link_i(1)) and applies the fail-safe:
perception that is invalid or older than `SafetyParams.max_perception_age_s` means brake.

Rules: ``hri`` (per link × per hitbox S_p, body regions, direction-aware, plus the unknown-
occupancy heat-map), ``ssm-classic`` (one scale from the minimum distance, ISO 13855 speeds, no
regions, no direction), ``fixed-zones`` (laser-scanner zones around the base), ``unguarded``.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import ClassVar, Literal

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import chain
from control.arm.robot import Robot
from control.compiled import compiled
from control.safety.hitboxes import HitboxArrays
from control.safety.pairs import (
    DirectedRates,
    PreparedHitboxes,
    SafetyParams,
    fast_link_limits,
    pair_geometry,
    prepare,
)
from control.safety.separation import iso13855_speed, max_link_speed
from hri.core.errors import ConfigError, choices
from hri.core.messages import SafetyMap, SpeedCommand, SpeedLimits

FloatArray = NDArray[np.float64]

RuleName = Literal["hri", "ssm-classic", "fixed-zones", "unguarded"]
RULE_NAMES: tuple[RuleName, ...] = ("hri", "ssm-classic", "fixed-zones", "unguarded")
DecisionReason = Literal["ok", "limited", "stopped", "stale", "invalid"]


@dataclass(frozen=True, eq=False)
class SafetyScene:
    """What a rule sees in one control cycle.

    now_s: controller clock [s]; link_segments: (n, 2, 3) link capsule axes [m, world];
    link_radii: (n,) [m]; link_speed_nominal: (n,) speed [m/s] of each link's fastest point at
    time scale 1 (`link_speeds`), the largest over the coming control period, since the limit
    must hold for the whole cycle; base_world: (3,) robot base position [m];
    hitboxes: the perceived people; perception_stamp_s: stamp of that perception [s];
    perception_valid: False when the perception stage reported a fault;
    unknown_map: heat-map of occupancy no skeleton explains (`heatmap.build_safety_map`), or
    None; link_points: (n, k, 3) sample points on each link for the heat-map lookup, or None;
    link_decel: (n,) each link's guaranteed stopping deceleration [m/s²]
    (`human_aware.stop_decels`), or None: `SafetyParams.stop_decel` for every link (the ``hri``
    rule uses it; the baselines take the parameters' single value);
    directed: the links' directed rates (`pairs.DirectedRates`), or None: the ``hri`` rule
    charges every link its full speed towards every hitbox (the baselines always do).
    """

    now_s: float
    link_segments: FloatArray
    link_radii: FloatArray
    link_speed_nominal: FloatArray
    base_world: FloatArray
    hitboxes: HitboxArrays
    perception_stamp_s: float
    perception_valid: bool = True
    unknown_map: SafetyMap | None = None
    link_points: FloatArray | None = None
    link_decel: FloatArray | None = None
    directed: DirectedRates | None = None

    @property
    def n_links(self) -> int:
        """Number of links."""
        return int(self.link_segments.shape[0])

    @property
    def age_s(self) -> float:
        """Perception age [s] at now_s."""
        return self.now_s - self.perception_stamp_s


@dataclass(frozen=True, eq=False)
class SpeedDecision:
    """One cycle's outcome: time scale s in [0, 1], per-link allowed speed, brake flag."""

    time_scale: float
    link_speed: FloatArray
    brake: bool
    reason: DecisionReason

    def to_command(self, stamp_s: float, seq: int = 0) -> SpeedCommand:
        """Return the message form (link speeds clipped to the finite range the wire accepts)."""
        return SpeedCommand(stamp_s=stamp_s, time_scale=self.time_scale,
                            link_speed=np.minimum(self.link_speed, FREE_SPEED), brake=self.brake,
                            seq=seq)

    def to_limits(self, stamp_s: float, seq: int = 0) -> SpeedLimits:
        """Return the per-link limits as a message (no limit shown as FREE_SPEED)."""
        return SpeedLimits(stamp_s=stamp_s, link_speed=np.minimum(self.link_speed, FREE_SPEED),
                           seq=seq)


FREE_SPEED = 100.0
"""Stand-in [m/s] for "no limit" where a finite number is needed (messages, heat-map)."""


class SpeedRule(ABC):
    """A speed-limit rule: per-link allowed speed [m/s] (inf = unconstrained)."""

    name: ClassVar[str]
    uses_perception: ClassVar[bool] = True

    @abstractmethod
    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """Return the allowed speed per link, shape (n_links,) [m/s]."""


@dataclass(frozen=True, eq=False)
class PaddedMap:
    """A heat-map prepared for fast lookups: the grid with a one-voxel border of 0 around it.

    Equal to `heatmap.lookup` (outside = 0, fail-safe) without its inside test: indices are
    clamped into the border, whose voxels hold 0. source: the map; origin: (3,) [m];
    inv_voxel: 1/voxel_size [1/m]; top: (3,) the grid's shape (the largest clamped index);
    strides: (3,) of the padded grid; offset: () flat index of padded voxel (1, 1, 1); values:
    the padded grid, flat, float64.
    """

    source: SafetyMap
    origin: FloatArray
    inv_voxel: float
    top: NDArray[np.int64]
    strides: NDArray[np.int64]
    offset: NDArray[np.int64]
    values: FloatArray

    @classmethod
    def of(cls, safety_map: SafetyMap) -> PaddedMap:
        """Prepare safety_map (once per map: it changes at perception rate)."""
        grid = safety_map.allowed_speed
        nx, ny, nz = grid.shape
        padded = np.zeros((nx + 2, ny + 2, nz + 2))
        padded[1:-1, 1:-1, 1:-1] = grid
        strides = np.array([(ny + 2) * (nz + 2), nz + 2, 1], dtype=np.int64)
        return cls(source=safety_map, origin=safety_map.origin,
                   inv_voxel=1.0 / safety_map.voxel_size,
                   top=np.array(grid.shape, dtype=np.int64), strides=strides,
                   offset=np.array(strides.sum(), dtype=np.int64), values=padded.reshape(-1))

    def lookup(self, points: FloatArray) -> FloatArray:
        """Return the allowed speed (P,) [m/s] at points (P, 3); 0 outside the grid."""
        pts = np.asarray(points, dtype=np.float64)
        out = np.empty(pts.shape[0])
        _lookup(pts, self.origin, self.inv_voxel, self.top, self.strides, int(self.offset),
                self.values, out)
        return out


@compiled
def _lookup(points: FloatArray, origin: FloatArray, inv_voxel: float, top: NDArray[np.int64],
            strides: NDArray[np.int64], offset: int, values: FloatArray, out: FloatArray
            ) -> None:
    """`PaddedMap.lookup` into out (P,)."""
    for p in range(points.shape[0]):
        flat = offset
        for a in range(3):
            x = np.floor((points[p, a] - origin[a]) * inv_voxel)
            # Index -1 and the shape itself are border voxels of the padded grid (value 0); a
            # NaN coordinate is outside too.
            i = -1 if not x >= -1.0 else (top[a] if x >= top[a] else int(x))
            flat += i * strides[a]
        out[p] = values[flat]


class HriRule(SpeedRule):
    """Ours: per link × hitbox protective separation with body regions and direction.

    Direction on both sides: the person's closing speed along the pair's normal and, where
    the scene has `DirectedRates` and the body region allows contact, the link's speed
    towards the hitbox (`pairs.hitbox_limits`; head, face and eyes keep its full speed).

    Keeps the per-hitbox constants of the last perception frame (`pairs.prepare`): the
    cycle runs several times per frame. The cache is an optimisation only; results equal
    `pairs.hitbox_limits` on `pairs.pair_geometry` (tested). The contact speed allows for the
    person accelerating over the reaction time and the braking stretch
    (`separation.contact_link_speed`); each link
    brakes at the scene's `link_decel` where given, else at `SafetyParams.stop_decel`.
    """

    name = "hri"

    def __init__(self) -> None:
        self._prepared: PreparedHitboxes | None = None
        self._prepared_params: SafetyParams | None = None
        self._map: PaddedMap | None = None

    def prepared(self, hb: HitboxArrays, params: SafetyParams) -> PreparedHitboxes:
        """Per-hitbox constants for these hitboxes and parameters.

        Cached by identity: a new perception frame brings new hitboxes.
        """
        prep = self._prepared
        if prep is None or prep.source is not hb or self._prepared_params is not params:
            prep = prepare(hb, params)
            self._prepared, self._prepared_params = prep, params
        return prep

    def padded_map(self, safety_map: SafetyMap) -> PaddedMap:
        """Return the heat-map prepared for lookups (cached by identity, like the hitboxes)."""
        padded = self._map
        if padded is None or padded.source is not safety_map:
            padded = self._map = PaddedMap.of(safety_map)
        return padded

    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """Minimum over hitboxes of the pair limit, then over the heat-map samples."""
        if len(scene.hitboxes):
            limits: FloatArray = fast_link_limits(
                scene.link_segments, scene.link_radii,
                self.prepared(scene.hitboxes, params),
                params.reaction_time(scene.age_s),
                params.stop_decel if scene.link_decel is None else scene.link_decel,
                scene.directed).min(axis=1)
        else:
            limits = np.full(scene.n_links, np.inf)
        if scene.unknown_map is not None and scene.link_points is not None:
            pts = scene.link_points
            values = self.padded_map(scene.unknown_map).lookup(pts.reshape(-1, 3))
            limits = np.minimum(limits, values.reshape(pts.shape[:2]).min(axis=1))
        return limits


class SsmClassicRule(SpeedRule):
    """Textbook SSM: one limit for the whole robot from the minimum link–person distance.

    Worst-case human speed (ISO 13855 1.6/2.0 m/s), no body regions, no direction, no contact.
    """

    name = "ssm-classic"

    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """Return the same allowed speed for every link."""
        if not len(scene.hitboxes):
            return np.full(scene.n_links, np.inf)
        gap, _ = pair_geometry(scene.link_segments, scene.link_radii, scene.hitboxes)
        d_min = float(gap.min())
        k = iso13855_speed(d_min)
        v = max_link_speed(d_min, v_n=k, v_cap=k, a_h=0.0, v_c=0.0, margin=params.margin,
                           T_r=params.reaction_time(scene.age_s), a_s=params.stop_decel)
        return np.full(scene.n_links, float(v))


@dataclass(frozen=True)
class FixedZonesRule(SpeedRule):
    """Laser-scanner zones around the base: full speed beyond outer, slow within, stop within stop.

    Distance: from the robot base position to the closest point of any hitbox surface.
    """

    outer_m: float = 2.5
    stop_m: float = 1.5
    slow_scale: float = 0.3
    name: ClassVar[str] = "fixed-zones"

    def __post_init__(self) -> None:
        if not 0.0 <= self.stop_m <= self.outer_m:
            raise ConfigError(f"fixed zones need 0 <= stop ({self.stop_m}) <= outer "
                              f"({self.outer_m}) [m]")
        if not 0.0 <= self.slow_scale <= 1.0:
            raise ConfigError(f"slow_scale must lie in [0, 1], got {self.slow_scale}")

    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """Nominal speeds times the zone's scale (1, slow_scale or 0)."""
        hb = scene.hitboxes
        if not len(hb):
            return np.full(scene.n_links, np.inf)
        ab = hb.p1 - hb.p0
        den = np.einsum("ij,ij->i", ab, ab)
        t = np.clip(np.einsum("ij,ij->i", scene.base_world - hb.p0, ab)
                    / np.where(den > 1e-18, den, 1.0), 0.0, 1.0)
        closest = hb.p0 + t[:, None] * ab
        d = float(np.min(np.linalg.norm(scene.base_world - closest, axis=1) - hb.radius))
        scale = 1.0 if d > self.outer_m else (self.slow_scale if d > self.stop_m else 0.0)
        return scale * scene.link_speed_nominal


class UnguardedRule(SpeedRule):
    """Ignores people (shows the scenarios are dangerous)."""

    name = "unguarded"
    uses_perception = False

    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """No limit on any link."""
        return np.full(scene.n_links, np.inf)


@dataclass(frozen=True)
class MinOfRules(SpeedRule):
    """The strictest of several rules, link by link."""

    rules: tuple[SpeedRule, ...]
    name: ClassVar[str] = "min-of"

    def link_limits(self, scene: SafetyScene, params: SafetyParams) -> FloatArray:
        """Element-wise minimum of the parts' limits."""
        out = np.full(scene.n_links, np.inf)
        for rule in self.rules:
            out = np.minimum(out, rule.link_limits(scene, params))
        return out


def make_rule(name: str) -> SpeedRule:
    """Return the rule called name (one of RULE_NAMES)."""
    if name == "hri":
        return HriRule()
    if name == "ssm-classic":
        return SsmClassicRule()
    if name == "fixed-zones":
        return FixedZonesRule()
    if name == "unguarded":
        return UnguardedRule()
    raise ConfigError(f"unknown speed rule {name!r}; accepted: {choices(RULE_NAMES)}")


REST_LINK_SPEED = 1e-12
"""Link speed [m/s] at or below which a link is at rest for the time scaling: rounding noise of
a resting link's kinematics, far below any physical effect (a finer bound than the 1e-9 m/s
used before, which let a link with a zero limit creep at up to 1 nm/s)."""


def time_scale(limits: FloatArray, nominal: FloatArray) -> float:
    """Largest s in [0, 1] with s·nominal_i ≤ limits_i for every link (links at rest ignored).

    A link counts as at rest below REST_LINK_SPEED; it then overshoots its limit by at most
    that speed. A NaN limit on a moving link gives 0 (brake): an undefined limit is no licence
    to move.
    """
    s = 1.0
    # Plain floats: a handful of links, every control cycle.
    for lim, nom in zip(limits.tolist(), nominal.tolist(), strict=True):
        if nom > REST_LINK_SPEED:
            ratio = lim / nom
            if not ratio >= s:
                s = ratio if ratio == ratio else 0.0
    return s if s > 0.0 else 0.0


def decide(rule: SpeedRule, scene: SafetyScene, params: SafetyParams) -> SpeedDecision:
    """Apply rule and the fail-safe: invalid or stale perception → brake (s = 0)."""
    n = scene.n_links
    if rule.uses_perception:
        if not scene.perception_valid:
            return SpeedDecision(0.0, np.zeros(n), True, "invalid")
        age = scene.age_s
        if age > params.max_perception_age_s or age < -params.control_period_s:
            # Data from the future means the clocks disagree: as untrustworthy as stale data.
            return SpeedDecision(0.0, np.zeros(n), True, "stale")
    limits = np.maximum(rule.link_limits(scene, params), 0.0)
    s = time_scale(limits, scene.link_speed_nominal)
    reason: DecisionReason = "ok" if s >= 1.0 else ("stopped" if s <= 0.0 else "limited")
    return SpeedDecision(s, limits, False, reason)


def link_speeds(link_segments_at: FloatArray, link_segments_next: FloatArray,
                dt: float) -> FloatArray:
    """Speed [m/s] of each link's fastest point from its segments at two times dt apart.

    A rigid link's point velocities are affine along its axis, so the fastest axis point is
    an endpoint. The gap between capsules is the axis distance minus the radii, so it
    changes no faster than the axis points move: spin adds nothing. link_segments_*: (n, 2, 3).
    """
    if not dt > 0.0:
        raise ConfigError(f"dt must be > 0 s, got {dt}")
    disp = np.linalg.norm(link_segments_next - link_segments_at, axis=2)
    result: FloatArray = disp.max(axis=1) / dt
    return result


def _lambdas(samples_per_link: int) -> FloatArray:
    """Evenly spaced parameters 0..1 (ends included) along a link axis, shape (1, k, 1)."""
    lam = _LAMBDAS.get(samples_per_link)
    if lam is None:
        lam = np.linspace(0.0, 1.0, samples_per_link)[None, :, None]
        lam.setflags(write=False)
        _LAMBDAS[samples_per_link] = lam
    return lam


_LAMBDAS: dict[int, FloatArray] = {}


def _fd_link_speeds(flat_at: list[float], flat_next: list[float], dt: float) -> FloatArray:
    """`link_speeds` on the flat float form of the segments (`link_segments_flat`), (n,)."""
    d = [math.hypot(flat_next[i] - flat_at[i], flat_next[i + 1] - flat_at[i + 1],
                    flat_next[i + 2] - flat_at[i + 2]) for i in range(0, len(flat_at), 3)]
    return np.array([(a if a > b else b) / dt for a, b in zip(d[::2], d[1::2], strict=True)])


def arm_scene(robot: Robot, q: FloatArray, qd_nominal: FloatArray, hitboxes: HitboxArrays,
              now_s: float, *, perception_valid: bool = True,
              unknown_map: SafetyMap | None = None, samples_per_link: int = 5,
              dt: float = 1e-6, link_segments: FloatArray | None = None,
              link_speed_nominal: FloatArray | None = None,
              link_decel: FloatArray | None = None,
              directed: DirectedRates | None = None) -> SafetyScene:
    """Build the `SafetyScene` of an arm at q moving with joint velocity qd_nominal at s = 1.

    qd_nominal: (dof,) the task trajectory's joint velocity at nominal timing [rad/s or m/s]
    (use its largest value over the coming control period: the limit holds for the cycle).
    The perception stamp is the hitboxes' stamp; link points for the heat-map are spaced
    evenly on each link axis (samples_per_link ≥ 2, ends included). Link speeds are the
    finite difference of the segments over dt [s] (`link_speeds`).
    link_segments: (dof, 2, 3) the segments at q [m] when the caller already has them (the
    control cycle shares them with `control.motion.multi.cycle`); link_speed_nominal: (dof,) [m/s]
    when the caller already knows them; each is computed from q, qd_nominal when None.
    link_decel: (dof,) each link's guaranteed stopping deceleration [m/s²] (`SafetyScene`);
    directed: the links' directed rates (`SafetyScene`).
    """
    if samples_per_link < 2:
        raise ConfigError(f"samples_per_link must be >= 2, got {samples_per_link}")
    q_ = robot.check_q(q)
    qd = np.asarray(qd_nominal, dtype=np.float64)
    if qd.shape != (robot.dof,):
        raise ConfigError(f"qd_nominal must have shape ({robot.dof},), got {qd.shape}")
    if link_segments is None:
        flat = chain(robot).segments_fn(q_.tolist())  # q_ is checked: `link_segments_flat`
        seg: FloatArray = np.array(flat).reshape(robot.dof, 2, 3)
    else:
        seg = np.asarray(link_segments, dtype=np.float64)
        if seg.shape != (robot.dof, 2, 3):
            raise ConfigError(f"link_segments must have shape ({robot.dof}, 2, 3), got "
                              f"{seg.shape}")
        flat = seg.reshape(-1).tolist()
    if link_speed_nominal is None:
        if not dt > 0.0:
            raise ConfigError(f"dt must be > 0 s, got {dt}")
        q_next = [a + b * dt for a, b in zip(q_.tolist(), qd.tolist(), strict=True)]
        nominal = _fd_link_speeds(flat, chain(robot).segments_fn(q_next), dt)
    else:
        nominal = np.asarray(link_speed_nominal, dtype=np.float64)
        if nominal.shape != (robot.dof,):
            raise ConfigError(f"link_speed_nominal must have shape ({robot.dof},), got "
                              f"{nominal.shape}")
    if link_decel is not None and np.shape(link_decel) != (robot.dof,):
        raise ConfigError(f"link_decel must have shape ({robot.dof},), got "
                          f"{np.shape(link_decel)}")
    start = seg[:, :1]
    points = start + _lambdas(samples_per_link) * (seg[:, 1:] - start)
    c = chain(robot)  # link_radii, base_world: read-only, shared by every scene of this robot
    return SafetyScene(now_s=now_s, link_segments=seg, link_radii=c.radii,
                       link_speed_nominal=nominal, base_world=c.base_origin,
                       hitboxes=hitboxes, perception_stamp_s=hitboxes.stamp_s,
                       perception_valid=perception_valid, unknown_map=unknown_map,
                       link_points=points, link_decel=link_decel, directed=directed)
