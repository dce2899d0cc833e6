"""The one speed decider: arm joint state + perceived people + parameters + clock → decision.

The scenario suite and the deployed controller node call the same `Decider.decide`, so the
suite's figures are those of the controller the daemon runs. The arm executes a closed cycle
of straight joint-space segments (`TaskPath`); the decider finds where the measured joint
state lies on it (`TaskPath.locate`), takes each link's nominal speed k_eff·v_σ and its
guaranteed stopping deceleration from that segment's profile (`human_aware.stop_decels`)
and, for ``hri``, the links' directed rates over the stopping stretch (`directed_rates`),
builds the rules' scene (`limits.arm_scene`, the one scene builder) and applies the rule:
``hri`` with every link's own deceleration, the baselines (one deceleration each) link group
by link group on a geometric grid rounded down. Where the state fits several segments equally
(at a waypoint, or on two segments along one line), it decides for each and keeps the
strictest. The decided cap holds until a newer one takes over, so that hold enters the
reaction time as a brake delay (`decision_params`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import chain
from control.arm.robot import Robot
from control.compiled import compiled
from control.safety.hitboxes import HitboxArrays
from control.safety.human_aware import (
    PathLimits,
    PathState,
    SegmentProfile,
    directed_rates,
    stop_decels,
)
from control.safety.limits import (
    DecisionReason,
    HriRule,
    SafetyScene,
    SpeedDecision,
    SpeedRule,
    arm_scene,
    decide,
    time_scale,
)
from control.safety.pairs import SafetyParams
from hri.core.errors import ConfigError
from hri.core.messages import SafetyMap

FloatArray = NDArray[np.float64]

DECEL_GRID = 2.0
"""Ratio between neighbouring deceleration groups of the baselines (each rounded down)."""
LOCATE_TOL = 1e-3
"""Joint-space distance [rad] within which two segments fit the arm's state equally well: above
the joints' arrival tolerance (1e-4 rad each), so that just after a waypoint both the finished
segment and the next one are decided."""
RATE_TOL = 1e-9
"""Progress rate [1/s] below which a backward σ̇ on a segment is rounding, not motion."""


def decision_params(control_period_s: float, hold_s: float, base: SafetyParams | None = None
                    ) -> SafetyParams:
    """Return the rules' parameters for a controller whose decided cap holds up to hold_s [s].

    A decision stays in force until a newer one takes over (the suite: the decision period;
    the deployed arm: its command watchdog), so the hold enters T_r as the brake delay.
    base: the other parameters (default `SafetyParams()`).
    """
    if not hold_s >= control_period_s > 0.0:
        raise ConfigError(f"decision hold {hold_s} s must be >= control period "
                          f"{control_period_s} s > 0")
    return dataclasses.replace(base if base is not None else SafetyParams(),
                               control_period_s=control_period_s, brake_delay_s=hold_s)


@dataclass(frozen=True)
class PathPoint:
    """Where the arm is on its task: segment index and progress on it (σ, σ̇ ≥ 0)."""

    segment: int
    state: PathState


@dataclass(frozen=True, eq=False)
class TaskPath:
    """The arm's task: the closed cycle of waypoints (W, dof) [rad], segment k from k to k+1.

    limits, profiles: per segment (`PathLimits`, `SegmentProfile`), built once; deltas:
    (W, dof) each segment's q_b − q_a; inv_norm2: (W,) 1/|q_b − q_a|².
    """

    robot: Robot
    waypoints: FloatArray
    limits: tuple[PathLimits, ...]
    profiles: tuple[SegmentProfile, ...]
    deltas: FloatArray = field(init=False, repr=False)
    inv_norm2: FloatArray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        w = self.waypoints
        if w.ndim != 2 or w.shape[0] < 2 or w.shape[1] != self.robot.dof:
            raise ConfigError(f"task waypoints have shape {w.shape}; expected (>= 2, "
                              f"{self.robot.dof}) for robot {self.robot.name!r}")
        if not len(self.limits) == len(self.profiles) == w.shape[0]:
            raise ConfigError(f"a task of {w.shape[0]} segments needs as many limits and "
                              f"profiles, got {len(self.limits)} and {len(self.profiles)}")
        deltas = np.roll(w, -1, axis=0) - w
        norm2 = np.einsum("wk,wk->w", deltas, deltas)
        if not np.all(norm2 > 0.0):
            k = int(np.flatnonzero(norm2 <= 0.0)[0])
            raise ConfigError(f"task segment {k} has equal ends (waypoint {k} repeats); "
                              f"accepted: consecutive waypoints that differ")
        object.__setattr__(self, "deltas", deltas)
        object.__setattr__(self, "inv_norm2", 1.0 / norm2)

    @staticmethod
    def build(robot: Robot, waypoints: FloatArray, brake_fraction: float, cells: int = 200
              ) -> TaskPath:
        """Limits and k profiles of every segment of the cycle through waypoints (W, dof)."""
        w = np.array(waypoints, dtype=np.float64)
        if w.ndim != 2 or w.shape[0] < 2:
            raise ConfigError(f"task waypoints have shape {w.shape}; expected (>= 2, dof)")
        ends = [(w[k], w[(k + 1) % len(w)]) for k in range(len(w))]
        return TaskPath(robot=robot, waypoints=w,
                        limits=tuple(PathLimits.for_segment(robot, a, b, brake_fraction)
                                     for a, b in ends),
                        profiles=tuple(SegmentProfile.build(robot, a, b, cells)
                                       for a, b in ends))

    @property
    def n_segments(self) -> int:
        """Segments per cycle (the last returns to the first waypoint)."""
        return int(self.waypoints.shape[0])

    def segment(self, k: int) -> tuple[FloatArray, FloatArray]:
        """Return segment k's ends (q_a, q_b) (k taken modulo the cycle)."""
        w = self.n_segments
        return self.waypoints[k % w], self.waypoints[(k + 1) % w]

    def locate(self, q: FloatArray, qd: FloatArray) -> tuple[PathPoint, ...]:
        """Return the segments the joint state (q, qd) lies on, each with its σ and σ̇.

        σ is q's projection on the segment (clipped to [0, 1]), σ̇ = qd's (≥ 0). The
        segments nearest to q within LOCATE_TOL are returned, those the arm moves backwards
        along (σ̇ < −RATE_TOL) dropped unless every one is.
        """
        w = self.n_segments
        sigma, rate, chosen = np.empty(w), np.empty(w), np.empty(w, dtype=np.int64)
        n = _locate(np.asarray(q, dtype=np.float64), np.asarray(qd, dtype=np.float64),
                    self.waypoints, self.deltas, self.inv_norm2, sigma, rate, chosen)
        return tuple(PathPoint(int(k), PathState(float(sigma[k]), max(float(rate[k]), 0.0)))
                     for k in chosen[:n])


@compiled
def _locate(q: FloatArray, qd: FloatArray, starts: FloatArray, deltas: FloatArray,
            inv_norm2: FloatArray, sigma: FloatArray, rate: FloatArray,
            chosen: NDArray[np.int64]) -> int:
    """`TaskPath.locate` into sigma, rate (W,) and the first n entries of chosen; returns n."""
    w, dof = starts.shape
    residual = np.empty(w)
    best = np.inf
    for k in range(w):
        dot = 0.0
        speed = 0.0
        for j in range(dof):
            dot += (q[j] - starts[k, j]) * deltas[k, j]
            speed += deltas[k, j] * qd[j]
        s = min(max(dot * inv_norm2[k], 0.0), 1.0)
        off2 = 0.0
        for j in range(dof):
            o = (q[j] - starts[k, j]) - s * deltas[k, j]
            off2 += o * o
        sigma[k], rate[k], residual[k] = s, speed * inv_norm2[k], off2
        best = min(best, off2)
    limit = (math.sqrt(best) + LOCATE_TOL) ** 2
    n = 0
    for k in range(w):  # near and moving forwards (or at rest)
        if residual[k] <= limit and rate[k] >= -RATE_TOL:
            chosen[n] = k
            n += 1
    if n == 0:
        for k in range(w):  # near, every one moving backwards along its segment
            if residual[k] <= limit:
                chosen[n] = k
                n += 1
    return n


@dataclass(frozen=True, eq=False)
class Decided:
    """One decision and what it was made from: the joint state, where on the task, the scene.

    scene.link_decel holds each link's stopping deceleration [m/s²] the rule used.
    """

    q: FloatArray
    qd: FloatArray
    point: PathPoint
    scene: SafetyScene
    decision: SpeedDecision


@dataclass
class Decider:
    """The controller's speed decision (see module docstring); pure apart from caches.

    rule: the speed rule; path: the task; params: the rules' parameters (`decision_params`;
    its control period is the arm's path-control cycle, `stop_decels`' T). The ``hri`` rule
    caches per-frame hitbox constants by identity, and the baselines' per-group parameters
    are built once per grid value: neither changes a decision.
    """

    rule: SpeedRule
    path: TaskPath
    params: SafetyParams
    _group_params: dict[int, SafetyParams] = field(default_factory=dict, repr=False)

    def group_params(self, grid_index: int) -> SafetyParams:
        """Return the parameters of deceleration DECEL_GRID**grid_index (baselines)."""
        p = self._group_params.get(grid_index)
        if p is None:
            p = dataclasses.replace(self.params, stop_decel=DECEL_GRID ** grid_index)
            self._group_params[grid_index] = p
        return p

    def decide(self, q: FloatArray, qd: FloatArray, hitboxes: HitboxArrays, now_s: float, *,
               perception_valid: bool = True, unknown_map: SafetyMap | None = None
               ) -> Decided:
        """Decide at now_s [s] for the arm at q (dof,) moving with qd (dof,) [rad, rad/s].

        hitboxes: the newest perceived people (their stamp is the perception's);
        perception_valid: False when the perception stage reported a fault (brake);
        unknown_map: heat-map of occupancy no skeleton explains, or None.
        """
        robot = self.path.robot
        q_ = robot.check_q(q)
        qd_ = np.asarray(qd, dtype=np.float64)
        if qd_.shape != (robot.dof,):
            raise ConfigError(f"qd must have shape ({robot.dof},), got {qd_.shape}")
        seg = np.array(chain(robot).segments_fn(q_.tolist())).reshape(robot.dof, 2, 3)
        best: Decided | None = None
        for point in self.path.locate(q_, qd_):
            decided = self.decide_at(point, q_, qd_, hitboxes, now_s,
                                     perception_valid=perception_valid,
                                     unknown_map=unknown_map, link_segments=seg)
            if best is None or _stricter(decided.decision, best.decision):
                best = decided
            if decided.decision.brake:
                break
        assert best is not None  # locate returns at least one segment
        return best

    def decide_at(self, point: PathPoint, q: FloatArray, qd: FloatArray,
                  hitboxes: HitboxArrays, now_s: float, *, perception_valid: bool = True,
                  unknown_map: SafetyMap | None = None,
                  link_segments: FloatArray | None = None) -> Decided:
        """Decide for the arm at q taken to be at point on the task (`decide`, one candidate).

        link_segments: (dof, 2, 3) the link capsule axes at q [m] when already computed.
        """
        k = point.segment % self.path.n_segments
        limits, profile = self.path.limits[k], self.path.profiles[k]
        T = self.params.control_period_s
        k_eff, decels = stop_decels(profile, point.state, limits, T, self.params.brake_delay_s)
        directed = (directed_rates(profile, point.state, limits, T, self.params.brake_delay_s,
                                   k_eff) if isinstance(self.rule, HriRule) else None)
        scene = arm_scene(self.path.robot, q, self.path.deltas[k] * limits.v, hitboxes, now_s,
                          perception_valid=perception_valid, unknown_map=unknown_map,
                          link_segments=link_segments, link_speed_nominal=k_eff * limits.v,
                          link_decel=decels, directed=directed)
        return Decided(np.asarray(q, dtype=np.float64), np.asarray(qd, dtype=np.float64),
                       point, scene, self._apply(scene, decels))

    def warm_up(self) -> None:
        """Decide once for a person far away: the compiled loops ready before the first period.

        Compiling them, or loading them from Numba's cache, takes seconds.
        """
        far = np.full((1, 3), 1e3)
        z = np.zeros((1, 3))
        hb = HitboxArrays(p0=far, p1=far.copy(), radius=np.array([0.1]),
                          region=np.zeros(1, np.int64), v0=z, v1=z.copy(),
                          speed_sigma=np.zeros(1), measured=np.ones(1, bool),
                          track_id=np.zeros(1, np.int64), stamp_s=0.0)
        self.decide(self.path.waypoints[0], np.zeros(self.path.robot.dof), hb, 0.0)

    def _apply(self, scene: SafetyScene, decels: FloatArray) -> SpeedDecision:
        """Apply the rule: per-link decelerations for ``hri``, grid groups for the others."""
        if isinstance(self.rule, HriRule):
            return decide(self.rule, scene, self.params)
        grid = np.floor(np.log(decels) / math.log(DECEL_GRID)).astype(np.int64)
        limits = np.full(scene.n_links, np.inf)
        for g in np.unique(grid):
            d = decide(self.rule, scene, self.group_params(int(g)))
            if d.brake:
                return d
            mask = grid == g
            limits[mask] = d.link_speed[mask]
        s = time_scale(limits, scene.link_speed_nominal)
        reason: DecisionReason = "ok" if s >= 1.0 else ("stopped" if s <= 0.0 else "limited")
        return SpeedDecision(s, limits, False, reason)


def _stricter(a: SpeedDecision, b: SpeedDecision) -> bool:
    """Whether decision a lets the arm move less than b (a brake is strictest)."""
    if a.brake != b.brake:
        return a.brake
    return a.time_scale < b.time_scale
