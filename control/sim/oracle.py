"""The violation oracle: judges a run from MuJoCo contacts and ground truth, never perception.

Four kinds of violation (issue 5), each counted once per episode (its onset):
- ``contact-speed``: a contact starts between a moving arm link and a body region at a relative
  speed above the region's allowed contact speed — the impact (normal) component of the
  relative velocity, MuJoCo's approach speed, which the energy balance of ISO/TS 15066 Annex A
  concerns (a hand sliding along the arm transfers little of its tangential speed);
- ``head-contact``: any contact with head, face or eyes starts while the arm moves;
- ``separation``: while the arm moves, a link is closer to a ground-truth hitbox than the
  protective separation S_p at its true speed (`pairs.closing_model` + `separation.
  protective_separation`, the same model as `pairs.required_separation`, with true positions and
  velocities, no sensing inflation, and T_r = decision hold + control period: the reaction time
  of a perfectly informed controller of this cell). Hands and torso may be approached at their
  contact speed; head and face never;
- ``separation-directed``: the same with ISO/TS 15066 §5.5.4's robot term, the link's speed
  towards the hitbox (max over its axis endpoints of −n·ṗ_e, n the true pair normal, hitbox →
  link; the full speed where n is undefined): the robot's travel is the full judgement's
  scaled by directed / full speed, the stopping time and the person's travel unchanged, the
  contact escape still by the full speed. Judged beside ``separation``, never instead of it
  (S_p directed ≤ S_p full, so each of its onsets is also a full-speed deficit).

One "arm moving" rule for the scenario suite and the pipeline's simulation node: the arm moves
when a link's fastest axis point, at the plant's actual joint state (`arm_link_speeds`: MuJoCo's
q and q̇ through the arm's kinematics), is faster than `MOVING_SPEED` (`arm_moving`); a person
walking into an arm at rest is not the robot's violation. Both run the arm with `ARM_MOTION`
("prescribed": the plant follows the controller's joint model exactly and the kinematic people
cannot shove it, so its actual velocity is the commanded one and never motion a person
imposed). Contacts are judged at onset: what follows is the same contact.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.arm.robot import Robot
from control.safety.hitboxes import (
    HAND_EXTRAPOLATION,
    LAYOUT,
    BodyDimensions,
    HitboxArrays,
)
from control.safety.limits import link_speeds
from control.safety.pairs import SafetyParams, closing_model, pair_geometry
from control.safety.separation import (
    closing_time,
    human_travel,
    protective_separation,
    robot_travel,
)
from control.sim.person import PersonMotion
from hri.core.messages import BodyRegion
from hri.core.skeleton import MIDPOINTS, N_EXTENDED, TIPS

FloatArray = NDArray[np.float64]

ViolationKind = Literal["contact-speed", "head-contact", "separation", "separation-directed"]
VIOLATION_KINDS: tuple[ViolationKind, ...] = ("contact-speed", "head-contact", "separation",
                                              "separation-directed")
MOVING_SPEED = 1e-3
"""Arm point speed [m/s] above which the arm counts as moving."""
NO_CONTACT_REGIONS = (int(BodyRegion.HEAD), int(BodyRegion.FACE), int(BodyRegion.EYES))
ARM_MOTION: Literal["prescribed"] = "prescribed"
"""`control.sim.Simulation` arm mode of every oracle-judged run (module docstring)."""
SPEED_PROBE_S = 1e-4
"""Time step [s] of the linearised link-speed probe (the kinematics are smooth)."""


def arm_link_speeds(robot: Robot, q: FloatArray, qd: FloatArray,
                    segments: FloatArray | None = None) -> FloatArray:
    """Speed [m/s] of each link's fastest axis point at joint state (q, q̇), shape (dof,).

    The plant's actual motion: q, q̇ as MuJoCo reports them; the segments at q and at
    q + q̇·dt for a small dt (`SPEED_PROBE_S`), as `limits.link_speeds`. segments:
    `link_segments(robot, q)` when already computed.
    """
    at = link_segments(robot, q) if segments is None else segments
    return link_speeds(at, link_segments(robot, q + qd * SPEED_PROBE_S), SPEED_PROBE_S)


def arm_endpoint_velocities(robot: Robot, q: FloatArray, qd: FloatArray,
                            segments: FloatArray | None = None) -> FloatArray:
    """Velocity [m/s] of each link's two axis endpoints at (q, q̇), (dof, 2, 3).

    The same probe as `arm_link_speeds` (whose speeds are these vectors' larger norm).
    """
    at = link_segments(robot, q) if segments is None else segments
    out: FloatArray = (link_segments(robot, q + qd * SPEED_PROBE_S) - at) / SPEED_PROBE_S
    return out


def arm_moving(link_speed: FloatArray | float) -> bool:
    """Return True when any link speed [m/s] exceeds `MOVING_SPEED` (the one "moving" rule)."""
    return bool(np.max(link_speed) > MOVING_SPEED)


@dataclass(frozen=True)
class Violation:
    """One violation episode: when, which link and hitbox, and the value that broke the rule.

    value: contact speed [m/s] (contact kinds) or gap − S_p [m] (separation, negative).
    """

    kind: ViolationKind
    t: float
    link: int
    hitbox: int
    region: str
    value: float


@dataclass(frozen=True, eq=False)
class TrueCapsules:
    """Ground-truth hitboxes on the control grid: p0, p1, v0, v1 (N, H, 3); radius, region (H,)."""

    p0: FloatArray
    p1: FloatArray
    v0: FloatArray
    v1: FloatArray
    radius: FloatArray
    region: NDArray[np.int64]

    @property
    def n_hitboxes(self) -> int:
        """Hitboxes H (20 per person)."""
        return int(self.radius.shape[0])

    def at(self, i: int, stamp_s: float) -> HitboxArrays:
        """Return the ground truth at sample i as exact, measured hitboxes."""
        h = self.n_hitboxes
        return HitboxArrays(p0=self.p0[i], p1=self.p1[i], radius=self.radius, region=self.region,
                            v0=self.v0[i], v1=self.v1[i], speed_sigma=np.zeros(h),
                            measured=np.ones(h, dtype=bool), track_id=np.zeros(h, np.int64),
                            stamp_s=stamp_s)

    def capsule_velocity(self, i: int) -> FloatArray:
        """Mid-axis velocity of every capsule at sample i, (H, 3) [m/s] (for MuJoCo's mocaps)."""
        v: FloatArray = 0.5 * (self.v0[i] + self.v1[i])
        return v


def _extend(x: FloatArray) -> FloatArray:
    """(N, 18, 3) keypoints (or velocities: the map is linear) → (N, 22, 3) extended points."""
    out = np.zeros((x.shape[0], N_EXTENDED, 3))
    out[:, :18] = x
    for point, a, b in MIDPOINTS:
        out[:, point] = 0.5 * (x[:, a] + x[:, b])
    e = HAND_EXTRAPOLATION
    for point, wrist, elbow in TIPS:
        out[:, point] = x[:, wrist] + e * (x[:, wrist] - x[:, elbow])
    return out


def true_capsules(people: list[PersonMotion], dims: BodyDimensions | None = None
                  ) -> TrueCapsules:
    """Body capsules of every person (hitbox layout, anthropometric radii, no uncertainty)."""
    d = dims if dims is not None else BodyDimensions()
    ia = np.array([a for a, _, _, _ in LAYOUT])
    ib = np.array([b for _, b, _, _ in LAYOUT])
    radii = np.array([getattr(d, name) for _, _, _, name in LAYOUT])
    regions = np.array([int(r) for _, _, r, _ in LAYOUT], dtype=np.int64)
    if not people:
        z = np.zeros((1, 0, 3))
        return TrueCapsules(z, z, z, z, np.zeros(0), np.zeros(0, np.int64))
    parts = []
    for p in people:
        kp, vel = _extend(p.keypoints), _extend(p.velocity)
        parts.append((kp[:, ia], kp[:, ib], vel[:, ia], vel[:, ib]))
    n = min(p.n_samples for p in people)
    return TrueCapsules(
        p0=np.concatenate([q[0][:n] for q in parts], axis=1),
        p1=np.concatenate([q[1][:n] for q in parts], axis=1),
        v0=np.concatenate([q[2][:n] for q in parts], axis=1),
        v1=np.concatenate([q[3][:n] for q in parts], axis=1),
        radius=np.tile(radii, len(people)), region=np.tile(regions, len(people)))


def separation_deficit(link_segments: FloatArray, link_radii: FloatArray,
                       link_speed: FloatArray, link_decel: FloatArray, hb: HitboxArrays,
                       params: SafetyParams, T_r: float,
                       geometry: tuple[FloatArray, FloatArray] | None = None
                       ) -> tuple[FloatArray, FloatArray]:
    """Gap − S_p (n, H) [m] (+inf where the link is at or below the contact speed), and gaps.

    `pairs.required_separation` with one stopping deceleration per link (link_decel (n,));
    geometry: `pairs.pair_geometry` of these links and hitboxes when already computed.
    """
    gap, normal = (pair_geometry(link_segments, link_radii, hb) if geometry is None
                   else geometry)
    v_n, v_cap, a_h, v_c, margin = closing_model(gap, normal, hb, params)
    v = link_speed[:, None]
    sp = protective_separation(np.maximum(v, v_c), v_n=v_n, v_cap=v_cap, a_h=a_h, v_c=v_c,
                               margin=margin, T_r=T_r, a_s=link_decel[:, None])
    deficit: FloatArray = np.where(v > v_c, gap - sp, np.inf)
    return deficit, gap


def directed_separation_deficit(link_segments: FloatArray, link_radii: FloatArray,
                                link_speed: FloatArray, endpoint_velocity: FloatArray,
                                link_decel: FloatArray, hb: HitboxArrays, params: SafetyParams,
                                T_r: float, geometry: tuple[FloatArray, FloatArray] | None = None
                                ) -> FloatArray:
    """Gap − S_p (n, H) [m] with the robot's speed towards each hitbox (+inf at or below v_c).

    `separation_deficit`'s model with the robot travel scaled by ρ = v_dir/v (module
    docstring): v_dir = max over the link's endpoints of (−n·ṗ_e)⁺, endpoint_velocity
    (n, 2, 3) [m/s], n the true normal (hitbox → link); ρ = 1 where n is undefined.
    """
    gap, normal = (pair_geometry(link_segments, link_radii, hb) if geometry is None
                   else geometry)
    v_n, v_cap, a_h, v_c, margin = closing_model(gap, normal, hb, params)
    v = link_speed[:, None]
    toward = np.maximum(-np.einsum("iek,ijk->ije", endpoint_velocity, normal).max(axis=2), 0.0)
    has_n = np.any(normal != 0.0, axis=-1)
    ratio = np.where(has_n, np.minimum(toward / np.where(v > 0.0, v, 1.0), 1.0), 1.0)
    vv = np.maximum(v, v_c)
    a = link_decel[:, None]
    t_close: FloatArray = closing_time(vv, v_c, np.full_like(vv, T_r), a)
    sp = (human_travel(t_close, v_n, v_cap, a_h)
          + ratio * robot_travel(vv, v_c, np.full_like(vv, T_r), a) + margin)
    deficit: FloatArray = np.where(v > v_c, gap - sp, np.inf)
    return deficit


@dataclass
class Oracle:
    """Accumulates violations and the minimum separation over one run."""

    params: SafetyParams
    T_r: float
    violations: list[Violation] = field(default_factory=list)
    min_separation: float = float("inf")
    min_separation_moving: float = float("inf")
    _in_contact: set[tuple[int, int]] = field(default_factory=set)
    _in_deficit: set[tuple[int, int]] = field(default_factory=set)
    _in_directed: set[tuple[int, int]] = field(default_factory=set)

    def check_separation(self, t: float, link_segments: FloatArray, link_radii: FloatArray,
                         link_speed: FloatArray, link_decel: FloatArray, hb: HitboxArrays,
                         geometry: tuple[FloatArray, FloatArray] | None = None,
                         endpoint_velocity: FloatArray | None = None) -> None:
        """Judge the S_p criterion at time t (link_speed: the links' speeds (n,) [m/s]).

        geometry: (gaps, normals) from `pairs.pair_geometry` when already computed;
        endpoint_velocity: (n, 2, 3) [m/s] the links' endpoint velocities
        (`arm_endpoint_velocities`): ``separation-directed`` is judged too.
        """
        if not len(hb):
            self._in_deficit.clear()
            self._in_directed.clear()
            return
        if not arm_moving(link_speed):
            self._in_deficit.clear()
            self._in_directed.clear()
            if geometry is not None:
                self.min_separation = min(self.min_separation, float(geometry[0].min()))
            return
        deficit, gaps = separation_deficit(link_segments, link_radii, link_speed, link_decel,
                                           hb, self.params, self.T_r, geometry)
        self.min_separation = min(self.min_separation, float(gaps.min()))
        self.min_separation_moving = min(self.min_separation_moving, float(gaps.min()))
        bad = np.argwhere(deficit < 0.0)
        now = {(int(i), int(j)) for i, j in bad}
        for i, j in now - self._in_deficit:
            self.violations.append(Violation(
                "separation", t, i, j, BodyRegion(int(hb.region[j])).name,
                float(deficit[i, j])))
        self._in_deficit = now
        if endpoint_velocity is None:
            return
        geo = geometry if geometry is not None else pair_geometry(link_segments, link_radii, hb)
        directed = directed_separation_deficit(link_segments, link_radii, link_speed,
                                               endpoint_velocity, link_decel, hb, self.params,
                                               self.T_r, geo)
        bad_d = {(int(i), int(j)) for i, j in np.argwhere(directed < 0.0)}
        for i, j in bad_d - self._in_directed:
            self.violations.append(Violation(
                "separation-directed", t, i, j, BodyRegion(int(hb.region[j])).name,
                float(directed[i, j])))
        self._in_directed = bad_d

    def check_contacts(self, t: float, contacts: list[tuple[int, int, float, float]],
                       regions: NDArray[np.int64]) -> None:
        """Judge contact onsets: (link, hitbox index, link speed, relative speed) each.

        link speed: that link's `arm_link_speeds` entry [m/s]; relative speed: the contact's
        approach (normal) speed [m/s].
        """
        now: set[tuple[int, int]] = set()
        table = self.params.regions
        for link, hb, arm_speed, rel_speed in contacts:
            key = (link, hb)
            now.add(key)
            if key in self._in_contact or not arm_moving(arm_speed):
                continue
            reg = int(regions[hb])
            name = BodyRegion(reg).name
            if reg in NO_CONTACT_REGIONS:
                self.violations.append(Violation("head-contact", t, link, hb, name, rel_speed))
            elif rel_speed > float(table.contact_speeds[reg]):
                self.violations.append(Violation("contact-speed", t, link, hb, name, rel_speed))
        self._in_contact = now
