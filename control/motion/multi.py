"""Multi-joint control: one cycle of sequential or parallel control with relative-motion guards.

Each joint runs its 1-D controller (`control.motion.joint`). What a single joint cannot see is the
*relative* geometry of the arm: two link capsules closing on each other, or a link folding
onto its neighbour. Every such relative coordinate gets the same braking guard
(`control.motion.model.relative_guard`) in gap coordinates:

- Non-adjacent link pair (i, j), i + 2 ≤ j: gap g = capsule surface distance − clearance [m].
  Only joints i+1..j move link j relative to link i. A point of link j lies within R_k of
  joint k's axis (a configuration-independent bound from the DH table; 1 for a prismatic
  joint), so motion changes the pair's distance by at most Σ_k R_k·|Δq_k|. In one cycle joint
  k moves at most |ω_k|T + a_k⁺T²/2, where a_k⁺ is the part of its command that speeds it up
  (0 for a brake), and ends with speed ≤ u_k = |ω_k| + a_k⁺T; braking it from there costs at
  most u_k²/(2B_k). With c = Σ R_k|ω_k|, A_close = Σ R_k a_k⁺ and the effective brake
  B_close = (Σ R_k u_k)² / Σ (R_k u_k²/B_k), the bound on the closing travel of the cycle
  plus braking every joint of the pair afterwards is c·T + A_close·T²/2 +
  (c + A_close·T)²/(2·B_close), which is exactly what `relative_guard(g, c, A_close, B_close,
  T)` checks against g. If it fails, every joint of the pair brakes instead; the previous
  cycle's guard left room for that (braking moves the pair by at most Σ R_k ω_k²/(2B_k)).
- Fold of adjacent revolute links with parallel axes (planar arms, like the seed's 2R): the
  interior angle ψ = π − |θ_j| between links j−1 and j must stay ≥ ψ_min, the angle at which the
  shorter link's capsule touches the other's (sin ψ_min = (r_{j−1} + r_j)/l_min). The seed's
  "no link at more than 180° to the previous one" is ψ > 0; capsules need ψ ≥ ψ_min. Gap
  g = ψ − ψ_min [rad], closing speed c = max(0, sign(θ_j)·ω_j), A_close the closing part of
  joint j's command, B_close = B_j: the plain 1-D model in fold coordinates.

Sequential control moves the first joint (in chain order) that has not arrived, holding the
others; parallel control moves all joints at once. The guards apply in both modes (a single
moving joint also changes relative geometry), but in sequential mode only one joint
contributes, and point-to-point targets are taken inside each joint's range (`wrap_target`),
so a revolute joint turns the way its range allows. Parallel control follows the joint-space
path it is given, including its direction (continuous-path work, seed §III), and refuses one
whose relative coordinates would cross their limits (`check_parallel_path`).

The seed's 2R example (§I, Fig. 1): θ1 = −10°, θ2 = 170° (θ2 is link 2 relative to link 1,
DH), both joints turning anticlockwise. The target the seed implies is the pose after both
turned by +20°: (10°, 190°) as a continuous path, i.e. the configuration (10°, −170°) (the
seed's DH table lists −170°). Parallel control along that path folds link 2 through link 1
at θ2 = 180° − ψ_min: refused. Sequential control turns joint 1 to 10°, then joint 2 from
170° to −170° clockwise through 0 (the way its range [−π, π] goes), never folding.
An honest caveat: for a planar 2R arm in DH coordinates the fold depends on θ2 alone, so what
separates the two modes here is the path each takes (the continuous path's direction versus a
point-to-point move inside the joint range), not simultaneity itself; simultaneity matters
for the non-adjacent pairs of longer arms, where several joints move one pair at once.

Parallel reaches use `synchronised` limits (all joints arrive together, on the straight line
that was checked), and `GapCache` bounds the capsule gaps between exact recomputations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from control.arm.geometry import capsule_gaps, segment_distances_flat
from control.arm.kinematics import chain, link_segments, link_segments_flat
from control.arm.robot import Robot
from control.motion.joint import ControllerKind, JointLimits, brake_accel, joint_accel
from control.motion.model import (
    GUARD_ABSOLUTE_MARGIN,
    GUARD_ROUNDING_MARGIN,
    invariant,
)
from hri.core.errors import ConfigError, HriError, choices

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

Mode = Literal["sequential", "parallel"]
MODES: tuple[Mode, ...] = ("sequential", "parallel")


class MotionRefusedError(HriError):
    """A motion would violate a relative-motion limit (self-collision, fold) and is refused."""


def check_mode(mode: str) -> Mode:
    """Return mode as a Mode or raise naming the accepted values."""
    for m in MODES:
        if mode == m:
            return m
    raise ConfigError(f"mode {mode!r} is not one of {choices(MODES)}")


@dataclass(frozen=True)
class RelativeGuards:
    """The relative coordinates guarded every cycle, as rows (pairs first, then folds).

    pairs: (n_pairs, 2) link indices (i, j); lever: (n_pairs, dof) R_k (0 where joint k does
    not move the pair); contributes: (n_rows, dof) joints that move each row; brake: (dof,) the
    model brake B_k of each joint; fold_joints: (n_folds,) joint j of each fold; fold_limit:
    (n_folds,) largest allowed |θ_j| = π − ψ_min [rad]; radii_a, radii_b: (n_pairs,) capsule
    radii [m]; clearance: [m] kept between capsules; sparse: per pair, the (k, R_k) entries of
    `lever` that are non-zero (the cycle's float path); pair_rows: per pair (6i, 6j,
    r_i + r_j + clearance), where its links start in `link_segments_flat` and what the axis
    distance loses to radii and clearance (the cycle's float path).
    """

    pairs: IntArray
    lever: FloatArray
    contributes: BoolArray
    brake: FloatArray
    fold_joints: IntArray
    fold_limit: FloatArray
    radii_a: FloatArray
    radii_b: FloatArray
    clearance: float
    sparse: tuple[tuple[tuple[int, float], ...], ...] = ()
    pair_rows: tuple[tuple[int, int, float], ...] = ()

    @property
    def n_pairs(self) -> int:
        """Number of guarded link pairs."""
        return int(self.pairs.shape[0])

    @property
    def n_rows(self) -> int:
        """Number of guarded relative coordinates."""
        return int(self.contributes.shape[0])


def build_guards(robot: Robot, limits: tuple[JointLimits, ...], clearance: float = 0.005
                 ) -> RelativeGuards:
    """Derive every relative guard of a robot from its DH table, radii and joint limits.

    A non-adjacent pair is skipped when the links between them are too short to separate the
    two capsules, or when the capsules already touch in the DH zero configuration: the coarse
    capsule model then overlaps by construction near shared joints (like MuJoCo's parent
    filter), and a guard on it could never be satisfied.
    """
    if len(limits) != robot.dof:
        raise ConfigError(f"robot {robot.name!r} has {robot.dof} joints, got {len(limits)} limits")
    n = robot.dof
    c = chain(robot)
    seg_len = np.linalg.norm(c.e_body, axis=1)
    # hop[m]: bound on the distance from body m's origin (on joint m's axis) to body m+1's:
    # link m's segment, plus the axis offset d_{m+1} that modified DH puts between the segment's
    # end and the next body origin, plus a prismatic joint's stroke.
    ext = np.array([
        max(abs(j.q_min), abs(j.q_max)) if j.kind == "prismatic" else 0.0 for j in robot.joints
    ])
    hop = seg_len.copy()
    for m in range(n - 1):
        nxt = robot.joints[m + 1]
        hop[m] += ext[m + 1] + (abs(nxt.d) if robot.convention == "modified" else 0.0)
    radii = robot.radii
    seg_zero = link_segments(robot, np.zeros(n))
    pairs: list[tuple[int, int]] = []
    rows: list[FloatArray] = []
    for i in range(n):
        for j in range(i + 2, n):
            between = float(seg_len[i + 1:j].sum())
            gap_zero = capsule_gaps(seg_zero[i:i + 1], radii[i:i + 1], seg_zero[j:j + 1],
                                    radii[j:j + 1])[0]
            if between <= radii[i] + radii[j] + clearance or gap_zero <= clearance:
                continue
            row = np.zeros(n)
            for k in range(i + 1, j + 1):
                # Points of link j lie within Σ hop[k..j-1] + |segment j| of joint k's axis.
                reach_kj = float(hop[k:j].sum() + seg_len[j])
                row[k] = 1.0 if robot.joints[k].kind == "prismatic" else reach_kj
            pairs.append((i, j))
            rows.append(row)
    folds: list[int] = []
    fold_limit: list[float] = []
    if robot.convention == "standard":
        for j in range(1, n):
            prev, cur = robot.joints[j - 1], robot.joints[j]
            planar = prev.kind == cur.kind == "revolute" and abs(prev.alpha) < 1e-12
            l_min = min(abs(prev.a), abs(cur.a))
            if not planar or l_min <= 0.0:
                continue
            psi_min = math.asin(min(1.0, (radii[j - 1] + radii[j]) / l_min))
            limit = math.pi - psi_min
            if max(-cur.q_min, cur.q_max) <= limit:
                continue  # the joint's own range already prevents folding
            folds.append(j)
            fold_limit.append(limit)
    lever = np.array(rows).reshape(len(rows), n)
    fold_rows = np.zeros((len(folds), n), dtype=bool)
    fold_rows[np.arange(len(folds)), folds] = True
    pair_arr = np.array(pairs, dtype=np.int64).reshape(len(pairs), 2)
    return RelativeGuards(
        pairs=pair_arr,
        lever=lever,
        contributes=np.concatenate([lever > 0.0, fold_rows], axis=0),
        brake=np.array([lim.B for lim in limits]),
        fold_joints=np.array(folds, dtype=np.int64),
        fold_limit=np.array(fold_limit),
        radii_a=radii[pair_arr[:, 0]],
        radii_b=radii[pair_arr[:, 1]],
        clearance=clearance,
        sparse=tuple(tuple((int(k), float(row[k])) for k in np.flatnonzero(row)) for row in rows),
        pair_rows=tuple((6 * i, 6 * j, float(radii[i] + radii[j]) + clearance) for i, j in pairs),
    )


def relative_gaps(robot: Robot, guards: RelativeGuards, q: FloatArray) -> FloatArray:
    """Gap of every guarded row at joint values q (dof,), shape (n_rows,) [m pairs, rad folds]."""
    n_pairs = guards.n_pairs
    gaps = np.empty(guards.n_rows)
    if n_pairs:
        seg = link_segments(robot, q)
        gaps[:n_pairs] = capsule_gaps(seg[guards.pairs[:, 0]], guards.radii_a,
                                      seg[guards.pairs[:, 1]], guards.radii_b) - guards.clearance
    if guards.fold_joints.size:
        gaps[n_pairs:] = guards.fold_limit - np.abs(q[guards.fold_joints])
    return gaps


def relative_terms(guards: RelativeGuards, q: FloatArray, qd: FloatArray, qdd: FloatArray,
                   T: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Return closing speed c, closing acceleration A_close and effective brake B_close per row.

    q, qd, qdd: (dof,) positions, velocities and this cycle's command (module docstring).
    """
    n_pairs = guards.n_pairs
    c = np.empty(guards.n_rows)
    A_c = np.empty(guards.n_rows)
    B_c = np.empty(guards.n_rows)
    if n_pairs:
        speed = np.abs(qd)
        # The part of a command that makes a joint faster (from rest: all of it).
        a_up = np.where(qd == 0.0, np.abs(qdd), np.maximum(0.0, qdd * np.sign(qd)))
        u = speed + a_up * T
        R = guards.lever
        c[:n_pairs] = R @ speed
        A_c[:n_pairs] = R @ a_up
        c_end = R @ u
        stop = R @ (u * u / guards.brake)
        B_c[:n_pairs] = np.where(c_end > 0.0, c_end * c_end / np.where(stop > 0.0, stop, 1.0),
                                 1.0)
    if guards.fold_joints.size:
        j = guards.fold_joints
        sigma = np.sign(q[j])
        closing = sigma * qd[j]
        c[n_pairs:] = np.maximum(0.0, closing)
        A_c[n_pairs:] = np.where(closing >= 0.0, np.maximum(0.0, sigma * qdd[j]), 0.0)
        B_c[n_pairs:] = guards.brake[j]
    return c, A_c, B_c


def relative_invariant_holds(robot: Robot, guards: RelativeGuards, q: FloatArray,
                             qd: FloatArray) -> BoolArray:
    """Per row: braking every joint now stops before the relative limit.

    `control.motion.model.invariant` in gap coordinates, with the effective brake of the current
    speeds (pairs: the gap covers Σ R_k ω_k²/(2B_k)).
    """
    gaps = relative_gaps(robot, guards, q)
    zeros = np.zeros_like(qd)
    c, _, B_c = relative_terms(guards, q, qd, zeros, 0.0)
    ok: BoolArray = np.asarray(invariant(0.0 * gaps, c, gaps, B_c), dtype=bool)
    return ok & (gaps >= 0.0)


@dataclass(frozen=True)
class ControllerParams:
    """Everything one cycle of the arm's controller depends on besides state and target.

    T: control period [s]; limits: per joint; kind: per-joint controller; mode: sequential or
    parallel; guards: relative guards (from `build_guards`); rest_speed: speed [rad/s or m/s]
    below which a joint at its target counts as arrived (sequential hand-over); speed_floor:
    measured speeds below it are read as 0 — rounding noise of the plant (≈1e-20 here) would
    otherwise read as "moving away" and make the controller spend every cycle braking it.
    """

    robot: Robot
    limits: tuple[JointLimits, ...]
    T: float
    kind: ControllerKind
    mode: Mode
    guards: RelativeGuards
    rest_speed: float = 1e-6
    speed_floor: float = 1e-12

    @cached_property
    def brakes(self) -> list[float]:
        """The model brake B of each joint as plain floats (read every cycle)."""
        return [float(lim.B) for lim in self.limits]

    @cached_property
    def tols(self) -> list[float]:
        """The arrival tolerance of each joint as plain floats (read every cycle)."""
        return [float(lim.tol) for lim in self.limits]

    @classmethod
    def for_robot(cls, robot: Robot, T: float, kind: ControllerKind = "max-admissible",
                  mode: Mode = "parallel", brake_fraction: float = 1.0, tol: float = 1e-4,
                  clearance: float = 0.005) -> ControllerParams:
        """Parameters from a robot's table: A = a_max, B = brake_fraction·a_max per joint."""
        if not 0.0 < brake_fraction <= 1.0:
            raise ConfigError(f"brake_fraction must be in (0, 1], got {brake_fraction}")
        limits = tuple(JointLimits.from_dh(j, brake=brake_fraction * j.a_max, tol=tol)
                       for j in robot.joints)
        return cls(robot=robot, limits=limits, T=T, kind=kind, mode=check_mode(mode),
                   guards=build_guards(robot, limits, clearance))


@dataclass(frozen=True)
class GapCache:
    """Exact pair gaps at some configuration, to bound the gaps of later cycles cheaply.

    q_ref: (dof,) where the gaps were computed; pair_gaps: (n_pairs,) [m]. Because a pair's gap
    changes by at most Σ_k R_k·|Δq_k| (the bound the guards already rely on),
    pair_gaps − lever @ |q − q_ref| is a sound lower bound at q. The guard is monotone in the
    gap, so if it holds with the bound it holds with the exact gap; only when it does not are
    the capsules recomputed. A cycle stays pure: the cache travels in and out explicitly.
    """

    q_ref: FloatArray
    pair_gaps: FloatArray


@dataclass(frozen=True)
class ArmCommand:
    """One cycle's decision.

    qdd: (dof,) joint accelerations (a brake never reverses: see `control.motion.joint`);
    moving: joints allowed to move this cycle; guard_braked: joints a relative guard braked;
    arrived: every joint is at its target and at rest; cache: pair gaps for the next cycle
    (None when the robot has no guarded pairs); exact_gaps: whether this cycle recomputed them.
    """

    qdd: FloatArray
    moving: tuple[int, ...]
    guard_braked: tuple[int, ...]
    arrived: bool
    cache: GapCache | None = None
    exact_gaps: bool = False


def _pair_gaps(g: RelativeGuards, flat: list[float]) -> list[float]:
    """Guarded pair gaps [m] from the link segments as floats (`link_segments_flat`)."""
    rows = g.pair_rows or tuple(
        (6 * i, 6 * j, ra + rb + g.clearance) for (i, j), ra, rb in
        zip(g.pairs.tolist(), g.radii_a.tolist(), g.radii_b.tolist(), strict=True))
    dist = segment_distances_flat(flat, ((a, b) for a, b, _ in rows))
    return [d - lost for d, (_, _, lost) in zip(dist, rows, strict=True)]


def _pair_terms(g: RelativeGuards, qs: list[float], speed: list[float], a_up: list[float],
                stop: list[float], T: float, ref: list[float] | None
                ) -> list[tuple[float, float, float, float]]:
    """Per pair row: (c, A_close, B_close, drift), drift = Σ R_k |q_k − ref_k| (0 without ref)."""
    out: list[tuple[float, float, float, float]] = []
    moved = None if ref is None else [abs(a - b) for a, b in zip(qs, ref, strict=True)]
    for entries in g.sparse:
        c = A_c = st = drift = 0.0
        for k, R in entries:
            c += R * speed[k]
            A_c += R * a_up[k]
            st += R * stop[k]
            if moved is not None:
                drift += R * moved[k]
        c_end = c + A_c * T
        out.append((c, A_c, c_end * c_end / st if st > 0.0 else 1.0, drift))
    return out


def _failing(terms: list[tuple[float, float, float, float]], gaps: list[float], T: float,
             use_drift: bool) -> list[int]:
    """Return the pair rows whose guard fails for these gaps (minus drift when bounding).

    The guard is `control.motion.model.relative_guard` decided with a rounding margin
    (`relative_guard_robust`): accepted only if the exact guard holds (tested with rationals).
    """
    out: list[int] = []
    for r, ((c, A_c, B_c, drift), gap) in enumerate(zip(terms, gaps, strict=True)):
        x = gap - drift if use_drift else gap
        if not relative_guard_robust(x, c, A_c, B_c, T):
            out.append(r)
    return out


def relative_guard_robust(gap: float, c: float, A_c: float, B_c: float, T: float) -> bool:
    """`control.motion.model.relative_guard` in floats with the margin of `guard_holds_robustly`.

    relative_guard(x, c, A, B, T) = accel_guard(0, c, x, A, B, T); the margin covers rounding,
    so a state whose exact guard fails is never accepted (written out: it is on the hot path).
    """
    lhs = 2.0 * B_c * gap
    v2 = c * c
    grow = (A_c + B_c) * (A_c * T * T + 2.0 * T * c)
    return lhs - v2 - grow >= (GUARD_ROUNDING_MARGIN * (abs(lhs) + v2 + abs(grow))
                               + GUARD_ABSOLUTE_MARGIN)


def cycle(q: FloatArray, qd: FloatArray, q_target: FloatArray, params: ControllerParams,
          cache: GapCache | None = None, link_segments: FloatArray | None = None
          ) -> ArmCommand:
    """One control cycle: (state, target, params) -> command; pure.

    q, qd, q_target: (dof,) measured positions, velocities and the target; cache: the previous
    command's `cache` (optional; without it the pair gaps are computed exactly);
    link_segments: (dof, 2, 3) the links' capsule axes at q [m], when the caller already has
    them (the human-aware cycle shares them): the gaps are then computed exactly from them
    (the cache is not needed); otherwise from q, when the cache cannot bound them.
    """
    n = len(q)
    floor, rest = params.speed_floor, params.rest_speed
    T, kind, limits = params.T, params.kind, params.limits
    qs = q.tolist()
    ws = [0.0 if abs(w) < floor else w for w in qd.tolist()]
    ts = q_target.tolist()
    done = [abs(t - x) <= tol and abs(w) <= rest
            for t, x, w, tol in zip(ts, qs, ws, params.tols, strict=True)]
    if params.mode == "sequential":
        first = next((i for i in range(n) if not done[i]), -1)
        movers: tuple[int, ...] = () if first < 0 else (first,)
        moving = [i == first for i in range(n)]
    else:
        moving = [not d for d in done]
        movers = tuple(i for i in range(n) if moving[i])
    # float(): limits may hold numpy scalars, whose arithmetic is ~10x slower than floats'.
    acc = [float(joint_accel(x, w, t, lim, T, kind)) if m else float(brake_accel(w, lim))
           for x, w, t, lim, m in zip(qs, ws, ts, limits, moving, strict=True)]
    braked: tuple[int, ...] = ()
    g = params.guards
    new_cache = cache
    exact = False
    if g.n_rows:
        # Plain floats: for a handful of rows this is ~2x faster than the numpy form in
        # `relative_terms`, which it equals (tested).
        brake = params.brakes
        a_up = [abs(a) if w == 0.0 else max(0.0, a if w > 0.0 else -a)
                for a, w in zip(acc, ws, strict=True)]
        speed = [abs(w) for w in ws]
        stop = [(sp + au * T) ** 2 / b for sp, au, b in zip(speed, a_up, brake, strict=True)]
        failed: list[int] = []
        if g.n_pairs:
            # With the segments given, the exact gaps cost less than the cached bound; the
            # decision is the same either way (the bound passing implies the exact gaps pass).
            bound = cache if link_segments is None else None
            terms = _pair_terms(g, qs, speed, a_up, stop, T,
                                None if bound is None else bound.q_ref.tolist())
            if bound is not None:
                failed = _failing(terms, bound.pair_gaps.tolist(), T, use_drift=True)
            if bound is None or failed:
                # The bound does not prove it: compute the gaps exactly and judge again.
                flat = (link_segments_flat(params.robot, q) if link_segments is None
                        else np.asarray(link_segments, dtype=np.float64).reshape(-1).tolist())
                gaps = _pair_gaps(g, flat)
                new_cache = GapCache(q_ref=np.array(qs), pair_gaps=np.array(gaps))
                exact = True
                failed = _failing(terms, gaps, T, use_drift=False)
        for r, j in enumerate(g.fold_joints.tolist()):
            sigma = 1.0 if qs[j] > 0.0 else -1.0 if qs[j] < 0.0 else 0.0
            closing = sigma * ws[j]
            a_close = max(0.0, sigma * acc[j]) if closing >= 0.0 else 0.0
            gap = float(g.fold_limit[r]) - abs(qs[j])
            if not relative_guard_robust(gap, max(0.0, closing), a_close, brake[j], T):
                failed.append(g.n_pairs + r)
        if failed:
            mask = g.contributes[failed].any(axis=0)
            braked = tuple(int(k) for k in np.flatnonzero(mask))
            for k in braked:
                acc[k] = float(brake_accel(ws[k], limits[k]))
    return ArmCommand(qdd=np.array(acc), moving=movers, guard_braked=braked, arrived=all(done),
                      cache=new_cache, exact_gaps=exact)


def synchronised(params: ControllerParams, q_start: FloatArray, q_target: FloatArray
                 ) -> ControllerParams:
    """Parameters under which parallel control moves along the straight joint-space line.

    Each joint's A, B and v_max are scaled in proportion to its distance |Δq_i| by the common
    factor min_j(limit_j/|Δq_j|). The 1-D guard is homogeneous of degree 2 in (distance, speed,
    acceleration, brake), so every joint then takes the same decisions in normalised progress
    and all arrive together; the path stays the line `check_parallel_path` checked. Scaled
    limits never exceed the originals, and the commanded brake stays at its original value
    (≥ the scaled B), so every proof still applies.
    """
    # Plain floats, so the scaled limits are floats too (the cycle's float path stays fast).
    delta = np.maximum(np.abs(np.asarray(q_target) - np.asarray(q_start)), 1e-9).tolist()
    lims = params.limits
    fa = min(lim.A / d for lim, d in zip(lims, delta, strict=True))
    fb = min(lim.B / d for lim, d in zip(lims, delta, strict=True))
    fv = min(lim.v_max / d for lim, d in zip(lims, delta, strict=True))
    new = tuple(JointLimits(A=min(lim.A, fa * d), B=min(lim.B, fb * d),
                            v_max=min(lim.v_max, fv * d), tol=lim.tol, brake_cmd=lim.brake_cmd)
                for lim, d in zip(lims, delta, strict=True))
    return ControllerParams(robot=params.robot, limits=new, T=params.T, kind=params.kind,
                            mode=params.mode,
                            guards=build_guards(params.robot, new, params.guards.clearance),
                            rest_speed=params.rest_speed, speed_floor=params.speed_floor)


def wrap_target(robot: Robot, q_target: FloatArray) -> FloatArray:
    """Equivalent point-to-point target inside the joint ranges (revolute values mod 2π).

    Raises ConfigError naming the joint when no equivalent lies inside its limits.
    """
    out = robot.check_q(q_target).copy()
    for i, j in enumerate(robot.joints):
        if j.kind == "revolute":
            k = math.ceil((j.q_min - out[i]) / (2.0 * math.pi))
            cand = out[i] + 2.0 * math.pi * k
            if cand <= j.q_max:
                out[i] = cand
        if not j.q_min <= out[i] <= j.q_max:
            raise ConfigError(f"joint {j.name!r} target {q_target[i]} is outside its limits "
                              f"[{j.q_min}, {j.q_max}]")
    return out


def check_parallel_path(params: ControllerParams, q_start: FloatArray, q_target: FloatArray,
                        samples: int = 200) -> None:
    """Refuse a parallel joint-space path whose relative coordinates cross their limits.

    The path is the straight line from q_start to q_target in joint space (direction included,
    values not wrapped). Raises MotionRefusedError naming the first violated coordinate.
    """
    g = params.guards
    robot = params.robot
    for s in np.linspace(0.0, 1.0, samples + 1):
        q = q_start + s * (q_target - q_start)
        gaps = relative_gaps(robot, g, q)
        bad = np.flatnonzero(gaps < 0.0)
        if bad.size:
            r = int(bad[0])
            n_pairs = g.n_pairs
            if r < n_pairs:
                i, j = (int(x) for x in g.pairs[r])
                what = f"links {i + 1} and {j + 1} come within the clearance {g.clearance} m"
            else:
                j = int(g.fold_joints[r - n_pairs])
                what = (f"link {j + 1} folds onto link {j}: |θ{j + 1}| would pass "
                        f"{math.degrees(float(g.fold_limit[r - n_pairs])):.1f}°")
            raise MotionRefusedError(
                f"parallel motion refused at {100 * s:.0f}% of the path "
                f"(q = {np.round(q, 4).tolist()}): {what}; use sequential control "
                f"or a path that keeps every relative coordinate inside its limit"
            )
