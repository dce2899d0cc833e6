"""Per-pair safety maths shared by the speed rules and the heat-map: gaps, normals, allowed speed.

One robot point or link against one hitbox: the surface gap, the direction from the hitbox to
the robot, the person's closing-speed bound along it, and the largest robot speed that keeps
the protective separation (`separation.max_link_speed`) under that hitbox's body-region limits.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control.arm.geometry import segment_closest_params
from control.safety.hitboxes import HitboxArrays
from control.safety.regions import RegionTable, load_regions
from control.safety.separation import (
    ISO13855_FAR_SPEED,
    ISO13855_NEAR_DISTANCE,
    ISO13855_NEAR_SPEED,
    ROOT_SHAVE,
    contact_link_speed,
    iso13855_speed,
    max_link_speed,
    protective_separation,
)
from hri.core.errors import ConfigError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SafetyParams:
    """Parameters shared by the rules (SI units).

    control_period_s: controller period T [s]; brake_delay_s: time from a command to the
    brakes acting [s]; max_perception_age_s: older perception means brake [s];
    stop_decel: the deceleration [m/s²] every link point is guaranteed when the trajectory is
    braked (from the joint braking guard); intrusion_c: C [m]; sensing_z_d: Z_d beyond the
    hitbox inflation [m]; robot_z_r: Z_r [m]; regions: body-region table.
    """

    control_period_s: float = 0.004
    brake_delay_s: float = 0.0
    max_perception_age_s: float = 0.3
    stop_decel: float = 3.0
    intrusion_c: float = 0.0
    sensing_z_d: float = 0.0
    robot_z_r: float = 0.01
    regions: RegionTable = field(default_factory=load_regions)

    def __post_init__(self) -> None:
        for name in ("control_period_s", "max_perception_age_s", "stop_decel"):
            if not getattr(self, name) > 0.0:
                raise ConfigError(f"safety parameter {name} must be > 0, got "
                                  f"{getattr(self, name)}")
        for name in ("brake_delay_s", "intrusion_c", "sensing_z_d", "robot_z_r"):
            if not getattr(self, name) >= 0.0:
                raise ConfigError(f"safety parameter {name} must be >= 0, got "
                                  f"{getattr(self, name)}")

    @property
    def margin(self) -> float:
        """C + Z_d + Z_r [m] (region clearance comes on top)."""
        return self.intrusion_c + self.sensing_z_d + self.robot_z_r

    def reaction_time(self, age_s: float) -> float:
        """T_r [s] for perception of age age_s: age + control period + brake delay."""
        return max(age_s, 0.0) + self.control_period_s + self.brake_delay_s


def pair_geometry(link_segments: FloatArray, link_radii: FloatArray, hb: HitboxArrays
                  ) -> tuple[FloatArray, FloatArray]:
    """Gaps (n, H) [m] between link and hitbox surfaces and unit normals (n, H, 3).

    The normal points from the hitbox's closest point to the link's (zero where the axes meet).
    """
    n, h = link_segments.shape[0], len(hb)
    a = np.repeat(link_segments[:, 0], h, axis=0)
    b = np.repeat(link_segments[:, 1], h, axis=0)
    c = np.tile(hb.p0, (n, 1))
    d = np.tile(hb.p1, (n, 1))
    s, t = segment_closest_params(a, b, c, d)
    diff = (a + s[:, None] * (b - a)) - (c + t[:, None] * (d - c))
    dist = np.sqrt(np.einsum("ij,ij->i", diff, diff))
    normal = diff / np.where(dist > 1e-12, dist, np.inf)[:, None]
    gap = dist.reshape(n, h) - link_radii[:, None] - hb.radius[None, :]
    return gap, normal.reshape(n, h, 3)


def closing_speed(v_meas: FloatArray, lower: FloatArray, measured: NDArray[np.bool_],
                  iso: FloatArray) -> FloatArray:
    """Return the closing-speed bound v_n of each pair (broadcast shapes).

    v_meas: the measured bound n·v + k·sigma [m/s]; lower: the hitbox's fastest end speed
    minus k·sigma, a lower bound on how fast it moves [m/s]; measured: False → the ISO
    speed; iso: the ISO 13855 speed at the pair's gap [m/s].

    The rules take a person no faster than the ISO 13855 speed wherever they cannot measure
    it (an unmeasured hitbox; `ssm-classic` everywhere). A measurement refines that, it does
    not undo it: a measured bound above the ISO speed counts only when the measurement shows
    the person moving faster than it (lower > iso); otherwise the measurement is too uncertain
    to tell, and the ISO speed — what the same person would get with the keypoint missing —
    bounds it. So a measured hitbox is never treated worse than an unmeasured one.
    """
    out: FloatArray = np.where(measured, np.where(lower > iso, v_meas, np.minimum(v_meas, iso)),
                               iso)
    return out


def closing_model(gap: FloatArray, normal: FloatArray, hb: HitboxArrays, params: SafetyParams,
                  T_r: float | None = None, a_s: FloatArray | float | None = None
                  ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per-pair inputs of `max_link_speed`: (v_n, v_cap, a_h, v_c, margin), each (P, H).

    Closing speed of hitbox j towards the point: max over its endpoints of n·v + k·sigma
    (where n is undefined, the full endpoint speed), but never above the ISO 13855 speed
    unless the measurement shows the person faster than it (fastest end speed − k·sigma >
    ISO: `closing_speed`); measured hitboxes use their region's acceleration bound and the
    ISO 13855 speed as cap, unmeasured ones the ISO speed itself.
    Contact-allowed regions let the link arrive at `separation.contact_link_speed`: the
    region's contact speed minus the person's closing speed after accelerating over the
    reaction time T_r [s] and the link's braking stretch v_c/a_s (a_s: stopping deceleration
    [m/s²], a float or one per point (P,); None: params.stop_decel); margin = C + Z_d + Z_r +
    region clearance. T_r None: the person's speed at the stamp only, V − min(v_cap, v_n⁺)
    (for ground-truth hitboxes at the instant judged, e.g. a violation oracle; never for a
    rule acting on perceived hitboxes).
    """
    regions = params.regions
    reg = hb.region
    has_n = np.any(normal != 0.0, axis=-1)
    s0 = np.linalg.norm(hb.v0, axis=1)
    s1 = np.linalg.norm(hb.v1, axis=1)
    n_v0 = np.where(has_n, np.einsum("phk,hk->ph", normal, hb.v0), s0[None, :])
    n_v1 = np.where(has_n, np.einsum("phk,hk->ph", normal, hb.v1), s1[None, :])
    iso = iso13855_speed(gap)
    v_n = closing_speed(np.maximum(n_v0, n_v1) + hb.speed_sigma[None, :],
                        (np.maximum(s0, s1) - hb.speed_sigma)[None, :], hb.measured[None, :],
                        iso)
    v_cap = np.maximum(iso, v_n)
    a_h = np.where(hb.measured[None, :], regions.human_accels[reg][None, :], 0.0)
    contact = regions.contact_speeds[reg][None, :]
    if T_r is None:
        v_c = np.maximum(0.0, contact - np.minimum(v_cap, np.maximum(v_n, 0.0)))
    else:
        decel = np.asarray(params.stop_decel if a_s is None else a_s, dtype=np.float64)
        if decel.ndim == 1:
            decel = decel[:, None]
        v_c = contact_link_speed(contact, v_n, v_cap, a_h, T_r, decel)
    margin = params.margin + regions.clearances[reg][None, :]
    return v_n, v_cap, a_h, v_c, margin


def hitbox_limits(gap: FloatArray, normal: FloatArray, hb: HitboxArrays, params: SafetyParams,
                  T_r: float, a_s: FloatArray | float | None = None) -> FloatArray:
    """Return the allowed robot-point speed (P, H) [m/s] at gaps (P, H) with normals (P, H, 3).

    The reference implementation (`closing_model` then `max_link_speed`);
    `fast_link_limits` is the fused hot path of the same mathematics. a_s: the stopping
    deceleration [m/s²], a float or one per point (P,); None: params.stop_decel.
    """
    v_n, v_cap, a_h, v_c, margin = closing_model(gap, normal, hb, params, T_r, a_s)
    decel = params.stop_decel if a_s is None else np.asarray(a_s, dtype=np.float64)
    if isinstance(decel, np.ndarray) and decel.ndim == 1:
        decel = decel[:, None]
    return max_link_speed(gap, v_n=v_n, v_cap=v_cap, a_h=a_h, v_c=v_c, margin=margin, T_r=T_r,
                          a_s=decel)


# 0-d array constants: numpy operations take them ~30% faster than Python floats at this size.
_0, _1, _M1, _M2 = (np.array(x) for x in (0.0, 1.0, -1.0, -2.0))
_TINY, _TINIER = np.array(1e-18), np.array(1e-200)

NORMAL_MIN_DISTANCE = 1e-6
"""Axis distance [m] below which `fast_link_limits` takes a pair's direction as undefined (the
reference `pair_geometry` uses 1e-12 with exact vectors): the pair then overlaps deeply and the
person's full speed is used, which is never less strict."""
_NORMAL_MIN = np.array(NORMAL_MIN_DISTANCE)
_ISO_NEAR_DISTANCE, _ISO_NEAR_SPEED, _ISO_FAR_SPEED = (
    np.array(x) for x in (ISO13855_NEAR_DISTANCE, ISO13855_NEAR_SPEED, ISO13855_FAR_SPEED))
_KEEP, _SHAVE = np.array(1.0 - ROOT_SHAVE), np.array(ROOT_SHAVE)


@dataclass(frozen=True, eq=False)
class PreparedHitboxes:
    """Per-hitbox constants of `hitbox_limits`, computed once per perception frame.

    The control cycle runs many times per perception frame (1 kHz against 30 Hz); everything
    here depends only on the hitboxes and the parameters. H hitboxes:
    source: the hitboxes; a_s: the stopping deceleration [m/s²] the constants were made for;
    p0, d2: (H, 3) axis start and direction; HT: (3, 4H) [p0ᵀ d2ᵀ v0ᵀ v1ᵀ] (one product
    with the links gives every dot product of the closest-point problem and of the closing
    speeds); p0_d2: (H,) p0·d2; ee: (H,) |d2|² (1 for a point); inv_ee: (H,) 1/ee; p0_v,
    d2_v: (2, H) p0·v and d2·v for the end velocities v0, v1; s01: (H,) fastest end speed;
    sigma_or_inf: (H,) sigma, +inf where unmeasured; cap_near, cap_far: (H,) the closing-speed
    cap at near and far gaps (`closing_speed`: the ISO speed, +inf where shown faster);
    radius, contact, margin: (H,); accel: (H,) a_h [m/s²] (0 where unmeasured: the ISO
    speed is the cap then); measured: (H,) bool;
    for the three pieces of S_h stacked (cap, zero, accel), (3, 1, H): beta (0, 0, a_h/2 — 0
    where unmeasured), and c2 = 1/(2a_s) + β/a_s², four_c2 = 4·c2, inv_2c2 = 1/(2·c2),
    two_beta_over_as = 2β/a_s.
    n_links: when > 0, the arrays that meet per-pair arrays are stored broadcast to n_links
    rows ((n, H), (n, H, 3), (3, n, H)): same-shape numpy operations cost about half as much
    as broadcasting ones at this size; 0: stored per hitbox only (any link count).
    """

    source: HitboxArrays
    a_s: float
    p0: FloatArray
    d2: FloatArray
    HT: FloatArray
    p0_d2: FloatArray
    ee: FloatArray
    inv_ee: FloatArray
    p0_v: FloatArray
    d2_v: FloatArray
    s01: FloatArray
    sigma_or_inf: FloatArray
    cap_near: FloatArray
    cap_far: FloatArray
    radius: FloatArray
    measured: NDArray[np.bool_]
    contact: FloatArray
    margin: FloatArray
    accel: FloatArray
    beta: FloatArray
    c2: FloatArray
    four_c2: FloatArray
    inv_2c2: FloatArray
    two_beta_over_as: FloatArray
    n_links: int = 0


def prepare(hb: HitboxArrays, params: SafetyParams, n_links: int = 0) -> PreparedHitboxes:
    """Precompute the per-hitbox constants for `fast_link_limits` (see `PreparedHitboxes`).

    n_links: the number of links the constants will meet (0: any).
    """
    if n_links < 0:
        raise ConfigError(f"n_links must be >= 0, got {n_links}")
    reg = hb.region
    regions = params.regions
    a_s = float(params.stop_decel)
    d2 = hb.p1 - hb.p0
    ee = np.einsum("hk,hk->h", d2, d2)
    ee_safe = np.where(ee > 1e-18, ee, 1.0)
    measured = np.asarray(hb.measured, dtype=bool)
    s01 = np.maximum(np.linalg.norm(hb.v0, axis=1), np.linalg.norm(hb.v1, axis=1))
    lower = s01 - hb.speed_sigma  # how fast the hitbox is shown to move at least
    beta = np.zeros((3, 1, len(hb)))
    beta[2, 0] = np.where(measured, 0.5 * regions.human_accels[reg], 0.0)
    c2 = beta / (a_s * a_s) + 0.5 / a_s
    rows = max(n_links, 1)

    def wide(x: NDArray[Any], pieces: bool = False) -> NDArray[Any]:
        shape = ((3, rows, x.shape[-1]) if pieces else
                 (rows, *x.shape) if n_links else x.shape)
        return np.ascontiguousarray(np.broadcast_to(x, shape))

    return PreparedHitboxes(
        source=hb, a_s=a_s, p0=wide(hb.p0), d2=wide(d2),
        HT=np.ascontiguousarray(np.concatenate([hb.p0, d2, hb.v0, hb.v1], axis=0).T),
        p0_d2=wide(np.einsum("hk,hk->h", hb.p0, d2)), ee=wide(ee_safe),
        inv_ee=wide(1.0 / ee_safe),
        p0_v=wide(np.stack([np.einsum("hk,hk->h", hb.p0, v) for v in (hb.v0, hb.v1)])),
        d2_v=wide(np.stack([np.einsum("hk,hk->h", d2, v) for v in (hb.v0, hb.v1)])),
        s01=wide(s01), sigma_or_inf=wide(np.where(measured, hb.speed_sigma, np.inf)),
        cap_near=wide(np.where(measured & (lower > ISO13855_NEAR_SPEED), np.inf,
                               ISO13855_NEAR_SPEED)),
        cap_far=wide(np.where(measured & (lower > ISO13855_FAR_SPEED), np.inf,
                              ISO13855_FAR_SPEED)),
        radius=np.asarray(hb.radius, dtype=np.float64),
        measured=wide(measured), contact=wide(regions.contact_speeds[reg]),
        margin=wide(params.margin + regions.clearances[reg]), accel=wide(2.0 * beta[2, 0]),
        beta=beta, c2=c2, four_c2=wide(4.0 * c2, pieces=True), inv_2c2=wide(0.5 / c2, pieces=True),
        two_beta_over_as=2.0 * beta / a_s, n_links=n_links)


def fast_link_limits(link_segments: FloatArray, link_radii: FloatArray, prep: PreparedHitboxes,
                     T_r: float, a_s: float | FloatArray) -> FloatArray:
    """Return the allowed speed (n, H) [m/s] per link × hitbox (pair geometry + limits fused).

    The mathematics of `pair_geometry` then `hitbox_limits` in few numpy operations (the
    control cycle's hot path; tests check it against those reference functions):

    - the closest-point dot products come from one product of the links' [a; d1] with the
      hitboxes' [p0 d2]; the closest-point steps are `geometry._params`';
    - each piece of S_h (cap, zero, accel: α·T + β·T²) is solved in u = v − v_c ≥ 0, where
      T = T_r + u/a_s and S_p(v) ≤ gap reads C2·u² + C1·u + C0 ≤ 0 with C2 = 1/(2a_s) + β/a_s²,
      C1 = T_r + (v_c + α + 2βT_r)/a_s, C0 = (v_c + α)·T_r + β·T_r² + margin − gap; feasible
      iff C0 ≤ 0, and then the larger root is ≥ 0; the three pieces are solved stacked;
    - max(r_cap, min(r_0, r_1), v_c) with −1 for an infeasible piece equals
      `separation.max_link_speed`'s combination (feasible roots are ≥ −1e-9 > −1, and
      max(·, v_c) distributes over the min);
    - v_c as `closing_model` with T_r and a_s (`separation.contact_link_speed`).

    a_s: the stopping deceleration [m/s²]: the float the hitboxes were prepared for, or one per
    link (n,) (its constants are then computed here, each cycle).
    """
    n, H = link_segments.shape[0], prep.HT.shape[1] // 4
    if prep.n_links not in (0, n):
        raise ConfigError(f"fast_link_limits: {n} links but the hitboxes were prepared for "
                          f"{prep.n_links} (prepare them with n_links={n} or 0)")
    if isinstance(a_s, np.ndarray):
        if a_s.shape != (n,) or not np.all(a_s > 0.0):
            raise ConfigError(f"fast_link_limits: per-link a_s must have shape ({n},) and be "
                              f"> 0 m/s², got shape {a_s.shape}")
        inv_as: FloatArray | float = (1.0 / a_s)[:, None]
        c2 = prep.beta * (inv_as * inv_as) + 0.5 * inv_as
        four_c2, inv_2c2, two_beta_over_as = 4.0 * c2, 0.5 / c2, 2.0 * prep.beta * inv_as
    else:
        if a_s != prep.a_s:
            raise ConfigError(f"fast_link_limits: a_s = {a_s} m/s² but the hitboxes were "
                              f"prepared for {prep.a_s} m/s² (prepare them with the same "
                              f"SafetyParams, or pass one a_s per link)")
        inv_as = 1.0 / a_s
        four_c2, inv_2c2, two_beta_over_as = prep.four_c2, prep.inv_2c2, prep.two_beta_over_as
    M = np.empty((2, n, 3))  # link starts a, directions d1
    M[0] = link_segments[:, 0]
    np.subtract(link_segments[:, 1], M[0], out=M[1])
    A, D1 = M
    G = M.reshape(2 * n, 3) @ prep.HT  # (2n, 4H): rows a, d1 · columns p0, d2, v0, v1
    ad, aa = np.einsum("knc,nc->kn", M, D1)[:, :, None]  # a·d1, d1·d1: (n, 1)
    bb = G[n:, H:2 * H]
    cc = ad - G[n:, :H]  # (a − p0)·d1
    ff = G[:n, H:2 * H] - prep.p0_d2  # (a − p0)·d2
    ee = prep.ee
    aa_ok = aa > 1e-18
    inv_aa = aa_ok / np.where(aa_ok, aa, 1.0)  # 0 for a point link: its s is 0
    s = np.minimum(np.maximum((bb * ff - cc * ee) / np.maximum(aa * ee - bb * bb, _TINY), _0),
                   _1)
    t = np.minimum(np.maximum((bb * s + ff) * prep.inv_ee, _0), _1)
    s = np.minimum(np.maximum((bb * t - cc) * inv_aa, _0), _1)
    t = np.minimum(np.maximum((bb * s + ff) * prep.inv_ee, _0), _1)
    # The closest-point difference as a vector: |diff| from the dot products would lose
    # precision where axes nearly meet.
    diff = (A[:, None] - prep.p0) + s[..., None] * D1[:, None] - t[..., None] * prep.d2
    dist = np.sqrt(np.einsum("nhk,nhk->nh", diff, diff))
    has_n = dist > _NORMAL_MIN
    # Closing speed towards the link, the larger of the two ends: n·v = diff·v / |diff|
    # (|diff| > 0 scales both alike), with diff·v = (a − p0)·v + s·d1·v − t·d2·v from the dot
    # products. Their rounding (~1e-15 m²/s) divided by |diff| stays below 1e-9 m/s above
    # NORMAL_MIN_DISTANCE; below it the axes (nearly) meet, there is no direction, and the full
    # end speed is taken, as the reference does where |diff| is 0.
    nv = ((G[:n, 2 * H:].reshape(n, 2, H) - prep.p0_v) + s[:, None] * G[n:, 2 * H:].reshape(
        n, 2, H) - t[:, None] * prep.d2_v).max(axis=1)
    # + k·sigma, or +inf for an unmeasured hitbox (its cap below is then the ISO speed)
    v_meas = np.where(has_n, nv / np.maximum(dist, _NORMAL_MIN), prep.s01) + prep.sigma_or_inf
    gap = dist - (link_radii[:, None] + prep.radius)
    near = gap <= _ISO_NEAR_DISTANCE
    iso = np.where(near, _ISO_NEAR_SPEED, _ISO_FAR_SPEED)
    # `closing_speed` in one step: min(v_meas, cap), cap = the ISO speed unless the hitbox is
    # measured and shown faster than it (fastest end speed − k·sigma > ISO), then +inf
    v_n = np.minimum(v_meas, np.where(near, prep.cap_near, prep.cap_far))
    v_cap = np.maximum(iso, v_n)
    # The person may accelerate for T_r and the braking stretch: `contact_link_speed`.
    v_c = np.maximum(np.maximum(prep.contact - v_cap,
                                (prep.contact - np.maximum(v_n, _0) - prep.accel * T_r)
                                / (_1 + prep.accel * inv_as)), _0)
    va = np.empty((3, n, H))  # v_c + α for the pieces (cap: v_cap; 0; v_n)
    np.add(v_c, v_cap, out=va[0])
    va[1] = v_c
    np.add(v_c, v_n, out=va[2])
    c1 = va * inv_as + (two_beta_over_as * T_r + T_r)
    c0 = va * T_r + ((prep.margin - gap) + prep.beta * (T_r * T_r))
    sq = np.sqrt(np.maximum(c1 * c1 - four_c2 * c0, _0))
    # The larger root in its cancellation-free form for each sign of C1 (|C1| + sq has no
    # cancellation; it is 0 only where C1 = C0 = 0, and then the root is 0).
    hi = np.abs(c1) + sq
    u = np.where(c1 >= _0, c0 * _M2 / np.maximum(hi, _TINIER), hi * inv_2c2)
    # v = v_c + u ≥ 0, stepped a hair inside (v − shave·(1 + v)) so that rounding never puts
    # S_p(v) above the gap.
    v = (u + v_c) * _KEEP - _SHAVE
    r = np.where(c0 <= _0, v, _M1)
    result: FloatArray = np.maximum(np.maximum(r[0], np.minimum(r[1], r[2])), v_c)
    return result


def required_separation(link_segments: FloatArray, link_radii: FloatArray,
                        link_speed: FloatArray, hb: HitboxArrays, params: SafetyParams,
                        T_r: float) -> tuple[FloatArray, FloatArray]:
    """S_p (n, H) [m] at the links' current speeds, and the gaps (n, H) [m] it is compared to.

    The same model as the rules (regions, direction, contact speed), for checks from the
    outside, e.g. a violation oracle fed with ground-truth hitboxes: a pair violates when the
    link moves faster than its contact speed v_c and gap < S_p. Where v ≤ v_c, S_p is reported
    as −inf (any gap is acceptable at that speed).
    """
    gap, normal = pair_geometry(link_segments, link_radii, hb)
    v_n, v_cap, a_h, v_c, margin = closing_model(gap, normal, hb, params, T_r)
    v = np.asarray(link_speed, dtype=np.float64)[:, None]
    sp = protective_separation(np.maximum(v, v_c), v_n=v_n, v_cap=v_cap, a_h=a_h, v_c=v_c,
                               margin=margin, T_r=T_r, a_s=params.stop_decel)
    result: FloatArray = np.where(v > v_c, sp, -np.inf)
    return result, gap
