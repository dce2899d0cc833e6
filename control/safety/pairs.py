"""Per-pair safety maths shared by the speed rules and the heat-map: gaps, normals, allowed speed.

One robot point or link against one hitbox: the surface gap, the direction from the hitbox to
the robot, the person's closing-speed bound along it, and the largest robot speed that keeps
the protective separation (`separation.max_link_speed`) under that hitbox's body-region limits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from control.arm.geometry import segment_closest_params
from control.compiled import compiled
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


DIRECTED_FLOOR = 1e-3
"""Floor of a pair's directed rate k_d as a fraction of the link's full rate k: nothing divides
by zero, and a link moving (nearly) parallel to the separating plane is still charged a
little."""


@dataclass(frozen=True, eq=False)
class DirectedRates:
    """What the ``hri`` rule needs to charge a link only its speed towards each hitbox.

    ISO/TS 15066 §5.5.4 takes the robot's speed in the direction of the operator. Along a
    joint-space segment q(σ) every link endpoint e moves at ṗ_e = J_e(σ)·σ̇ with J_e = ∂p_e/∂σ
    [m]. lo, hi: (n, 2, 3) the componentwise least and largest J_e of every link's two axis
    endpoints over the profile grid points of the stopping stretch (a box holding them all);
    pad: (n,) [m] how far J_e may stray from a grid value between grid points
    (`SegmentProfile.cell_change`); k: (n,) the link's full rate [m], its nominal speed over
    v_σ (`stop_decels`' k_eff); path_decel: B_σ [1/s²], the braking of σ. With the pair's
    separating normal n (hitbox → link) the link approaches the hitbox at most at k_d·σ̇,
    k_d = max over endpoints of the box's support Σ_axes max(−n_a·lo_a, −n_a·hi_a), plus pad,
    floored at `DIRECTED_FLOOR`·k (`directed_rate`).
    """

    lo: FloatArray
    hi: FloatArray
    pad: FloatArray
    k: FloatArray
    path_decel: float

    def __post_init__(self) -> None:
        n = self.k.shape[0] if self.k.ndim == 1 else -1
        if (self.lo.shape != (n, 2, 3) or self.hi.shape != (n, 2, 3)
                or self.pad.shape != (n,) or not self.path_decel > 0.0
                or not np.all(self.lo <= self.hi)):
            raise ConfigError(f"DirectedRates needs lo <= hi (n, 2, 3), pad (n,), k (n,) and "
                              f"path_decel > 0; got {self.lo.shape}, {self.hi.shape}, "
                              f"{self.pad.shape}, {self.k.shape}, {self.path_decel}")


def directed_rate(normal: FloatArray, directed: DirectedRates) -> FloatArray:
    """k_d (n, H) [m]: the bound on link i's approach to hitbox j per unit σ̇ (reference form).

    normal: (n, H, 3) unit normals (`pair_geometry`; zero where undefined → NaN: the rule then
    charges the full rate). The projection argument (`control.proofs.directed`): n separates
    the two convex capsules at the decision, so for any later pose their distance is at least
    min over the link of n·x minus max over the hitbox of n·y; a rigid link's points move
    affinely along its axis, so the link's part of that shrinks by at most max over its
    endpoints of ∫ −n·ṗ_e dt ≤ k_d·Δσ.
    """
    m = -normal[:, :, None, :]  # (n, H, 1, 3)
    support = np.maximum(m * directed.lo[:, None], m * directed.hi[:, None]).sum(axis=3)
    kd = support.max(axis=2) + directed.pad[:, None]
    kd = np.maximum(kd, DIRECTED_FLOOR * directed.k[:, None])
    has_n = np.any(normal != 0.0, axis=-1)
    out: FloatArray = np.where(has_n & (directed.k[:, None] > 0.0), kd, np.nan)
    return out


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
                  T_r: float, a_s: FloatArray | float | None = None,
                  directed: DirectedRates | None = None) -> FloatArray:
    """Return the allowed robot-point speed (P, H) [m/s] at gaps (P, H) with normals (P, H, 3).

    The reference implementation (`closing_model` then `max_link_speed`);
    `fast_link_limits` is the fused hot path of the same mathematics. a_s: the stopping
    deceleration [m/s²], a float or one per point (P,); None: params.stop_decel.
    directed: the links' directed rates (P = n links): each pair with a body region where
    contact is allowed may also move as fast as S_p with the link's speed towards the hitbox
    allows (`directed_rate`; the larger of the two limits, each sufficient on its own), as a
    full link speed (the time scale divides it by the full nominal k·v_σ). The contact escape
    (v ≤ v_c) stays in the full speed. Head, face, eyes and unknown occupancy (no contact
    allowed) keep the full speed: S_p with the link's full speed, as the oracle judges it.
    """
    v_n, v_cap, a_h, v_c, margin = closing_model(gap, normal, hb, params, T_r, a_s)
    decel = params.stop_decel if a_s is None else np.asarray(a_s, dtype=np.float64)
    if isinstance(decel, np.ndarray) and decel.ndim == 1:
        decel = decel[:, None]
    full: FloatArray = max_link_speed(gap, v_n=v_n, v_cap=v_cap, a_h=a_h, v_c=v_c,
                                      margin=margin, T_r=T_r, a_s=decel)
    if directed is None:
        return full
    kd = directed_rate(normal, directed)
    k = directed.k[:, None]
    ok = np.isfinite(kd) & (params.regions.contact_speeds[hb.region] > 0.0)[None, :]
    kd_safe = np.where(ok, kd, 1.0)
    ratio = np.where(ok, kd_safe / np.where(k > 0.0, k, 1.0), 1.0)
    # In σ terms: travel k_d·(σ̇·T_r + (σ̇² − σ̇_c²)/(2B)), stopping time (σ̇ − σ̇_c)/B, with
    # σ̇_c = v_c/k the speed the full link may keep into contact: S_p in the directed speed
    # u = k_d·σ̇ with v_c' = v_c·k_d/k and a_s = B·k_d; back in full speed u·k/k_d.
    u = max_link_speed(gap, v_n=v_n, v_cap=v_cap, a_h=a_h, v_c=v_c * ratio, margin=margin,
                       T_r=T_r, a_s=directed.path_decel * kd_safe)
    out: FloatArray = np.where(ok, np.maximum(full, u / ratio), full)
    return out


NORMAL_MIN_DISTANCE = 1e-6
"""Axis distance [m] below which `fast_link_limits` takes a pair's direction as undefined (the
reference `pair_geometry` uses 1e-12 with exact vectors): the pair then overlaps deeply and the
person's full speed is used, which is never less strict."""

# Columns of `PreparedHitboxes.table` (one row per hitbox).
_P0, _D2, _V0, _V1 = 0, 3, 6, 9
(_EE, _INV_EE, _P0_D2, _P0_V0, _P0_V1, _D2_V0, _D2_V1, _S01, _SIGMA, _CAP_NEAR, _CAP_FAR,
 _RADIUS, _CONTACT, _MARGIN, _ACCEL) = range(12, 27)
_COLUMNS = 27


@dataclass(frozen=True, eq=False)
class PreparedHitboxes:
    """Per-hitbox constants of `fast_link_limits`, computed once per perception frame.

    The control cycle runs many times per perception frame (100 Hz–1 kHz against 10–30 Hz);
    these depend only on the hitboxes and the parameters' regions and margin. source: the
    hitboxes; table: (H, 27), one row per hitbox: p0 (3), d2 = p1 − p0 (3), v0 (3), v1 (3),
    then ee = |d2|² (1 for a point), 1/ee, p0·d2, p0·v0, p0·v1, d2·v0, d2·v1, the fastest
    end speed, sigma (+inf where unmeasured), the closing-speed cap at near and far gaps
    (`closing_speed`: the ISO speed, +inf where shown faster), radius, contact speed, margin
    (C + Z_d + Z_r + region clearance), a_h (0 where unmeasured: the ISO speed caps it then).
    """

    source: HitboxArrays
    table: FloatArray


def prepare(hb: HitboxArrays, params: SafetyParams) -> PreparedHitboxes:
    """Precompute the per-hitbox constants for `fast_link_limits` (see `PreparedHitboxes`)."""
    reg = hb.region
    regions = params.regions
    d2 = hb.p1 - hb.p0
    ee = np.einsum("hk,hk->h", d2, d2)
    ee_safe = np.where(ee > 1e-18, ee, 1.0)
    measured = np.asarray(hb.measured, dtype=bool)
    s01 = np.maximum(np.linalg.norm(hb.v0, axis=1), np.linalg.norm(hb.v1, axis=1))
    lower = s01 - hb.speed_sigma  # how fast the hitbox is shown to move at least
    table = np.empty((len(hb), _COLUMNS))
    table[:, _P0:_P0 + 3] = hb.p0
    table[:, _D2:_D2 + 3] = d2
    table[:, _V0:_V0 + 3] = hb.v0
    table[:, _V1:_V1 + 3] = hb.v1
    table[:, _EE] = ee_safe
    table[:, _INV_EE] = 1.0 / ee_safe
    for col, (x, y) in ((_P0_D2, (hb.p0, d2)), (_P0_V0, (hb.p0, hb.v0)),
                        (_P0_V1, (hb.p0, hb.v1)), (_D2_V0, (d2, hb.v0)), (_D2_V1, (d2, hb.v1))):
        table[:, col] = np.einsum("hk,hk->h", x, y)
    table[:, _S01] = s01
    table[:, _SIGMA] = np.where(measured, hb.speed_sigma, np.inf)
    table[:, _CAP_NEAR] = np.where(measured & (lower > ISO13855_NEAR_SPEED), np.inf,
                                   ISO13855_NEAR_SPEED)
    table[:, _CAP_FAR] = np.where(measured & (lower > ISO13855_FAR_SPEED), np.inf,
                                  ISO13855_FAR_SPEED)
    table[:, _RADIUS] = hb.radius
    table[:, _CONTACT] = regions.contact_speeds[reg]
    table[:, _MARGIN] = params.margin + regions.clearances[reg]
    table[:, _ACCEL] = np.where(measured, regions.human_accels[reg], 0.0)
    return PreparedHitboxes(source=hb, table=table)


@compiled
def _link_limits_kernel(seg: FloatArray, radii: FloatArray, tab: FloatArray, T_r: float,
                        a_s: FloatArray, use_directed: bool, box_lo: FloatArray,
                        box_hi: FloatArray,
                        pad: FloatArray, k_full: FloatArray, path_decel: float,
                        out: FloatArray) -> None:
    """`fast_link_limits` into out (n, H): seg (n, 2, 3), radii (n,), tab (H, 27), a_s (n,).

    box_lo, box_hi (n, 2, 3), pad (n,), k_full (n,), path_decel: `DirectedRates`' lo, hi, pad,
    k, path_decel (if use_directed).
    """
    n, h = seg.shape[0], tab.shape[0]
    near_d, near_v, far_v, shave = (ISO13855_NEAR_DISTANCE, ISO13855_NEAR_SPEED,
                                    ISO13855_FAR_SPEED, ROOT_SHAVE)
    for i in range(n):
        ax, ay, az = seg[i, 0, 0], seg[i, 0, 1], seg[i, 0, 2]
        dx, dy, dz = seg[i, 1, 0] - ax, seg[i, 1, 1] - ay, seg[i, 1, 2] - az
        aa = dx * dx + dy * dy + dz * dz
        ad = ax * dx + ay * dy + az * dz
        inv_aa = 1.0 / aa if aa > 1e-18 else 0.0  # 0 for a point link: its s is 0
        inv_as = 1.0 / a_s[i]
        for j in range(h):
            px, py, pz = tab[j, _P0], tab[j, _P0 + 1], tab[j, _P0 + 2]
            ex, ey, ez = tab[j, _D2], tab[j, _D2 + 1], tab[j, _D2 + 2]
            ee, inv_ee = tab[j, _EE], tab[j, _INV_EE]
            bb = dx * ex + dy * ey + dz * ez
            cc = ad - (dx * px + dy * py + dz * pz)  # (a − p0)·d1
            ff = (ax * ex + ay * ey + az * ez) - tab[j, _P0_D2]  # (a − p0)·d2
            # The closest points (`geometry.segment_closest_params`' steps).
            s = min(max((bb * ff - cc * ee) / max(aa * ee - bb * bb, 1e-18), 0.0), 1.0)
            t = min(max((bb * s + ff) * inv_ee, 0.0), 1.0)
            s = min(max((bb * t - cc) * inv_aa, 0.0), 1.0)
            t = min(max((bb * s + ff) * inv_ee, 0.0), 1.0)
            # The difference as a vector: |diff| from the dot products would lose precision
            # where the axes nearly meet.
            qx = (ax - px) + s * dx - t * ex
            qy = (ay - py) + s * dy - t * ey
            qz = (az - pz) + s * dz - t * ez
            dist = math.sqrt(qx * qx + qy * qy + qz * qz)
            if dist > NORMAL_MIN_DISTANCE:
                # The closing speed of the faster end: n·v = diff·v / |diff| with diff·v =
                # (a − p0)·v + s·d1·v − t·d2·v. Its rounding (~1e-15 m²/s) over |diff| stays
                # below 1e-9 m/s above NORMAL_MIN_DISTANCE; below it the axes (nearly) meet,
                # there is no direction, and the full end speed is taken.
                vx, vy, vz = tab[j, _V0], tab[j, _V0 + 1], tab[j, _V0 + 2]
                n0 = ((ax * vx + ay * vy + az * vz) - tab[j, _P0_V0]
                      + s * (dx * vx + dy * vy + dz * vz) - t * tab[j, _D2_V0])
                vx, vy, vz = tab[j, _V1], tab[j, _V1 + 1], tab[j, _V1 + 2]
                n1 = ((ax * vx + ay * vy + az * vz) - tab[j, _P0_V1]
                      + s * (dx * vx + dy * vy + dz * vz) - t * tab[j, _D2_V1])
                v_meas = max(n0, n1) / dist
            else:
                v_meas = tab[j, _S01]
            v_meas += tab[j, _SIGMA]  # + k·sigma; +inf unmeasured: the ISO cap below applies
            gap = dist - (radii[i] + tab[j, _RADIUS])
            near = gap <= near_d
            iso = near_v if near else far_v
            # `closing_speed`: min(v_meas, cap), the cap the ISO speed unless the hitbox is
            # measured and shown faster than it (then +inf).
            v_n = min(v_meas, tab[j, _CAP_NEAR] if near else tab[j, _CAP_FAR])
            v_cap = max(iso, v_n)
            # The person may accelerate over T_r and the braking stretch: `contact_link_speed`.
            contact, a_h = tab[j, _CONTACT], tab[j, _ACCEL]
            v_c = max(contact - v_cap,
                      (contact - max(v_n, 0.0) - a_h * T_r) / (1.0 + a_h * inv_as), 0.0)
            slack = (tab[j, _MARGIN] - gap)
            # Mode 0: the link's full speed, deceleration a_s. Mode 1 (directed rates given, n
            # defined, a region where contact is allowed): its speed towards the hitbox
            # u = k_d·σ̇, deceleration B·k_d, contact speed v_c·k_d/k, the result back in full
            # speed (`hitbox_limits`).
            modes = 2 if (use_directed and dist > NORMAL_MIN_DISTANCE and k_full[i] > 0.0
                          and tab[j, _CONTACT] > 0.0) else 1
            ratio, vc_m, inv_m = 1.0, v_c, inv_as
            best = -1.0
            for mode in range(modes):
                if mode == 1:
                    nx, ny, nz = -qx / dist, -qy / dist, -qz / dist  # −n
                    kd = -np.inf
                    for e in range(2):
                        kd = max(kd, max(nx * box_lo[i, e, 0], nx * box_hi[i, e, 0])
                                 + max(ny * box_lo[i, e, 1], ny * box_hi[i, e, 1])
                                 + max(nz * box_lo[i, e, 2], nz * box_hi[i, e, 2]))
                    kd = max(kd + pad[i], DIRECTED_FLOOR * k_full[i])
                    ratio = kd / k_full[i]
                    vc_m = v_c * ratio
                    inv_m = 1.0 / (path_decel * kd)
                # The three pieces of S_h (cap: α = v_cap; zero; accel: α = v_n, β = a_h/2),
                # each C2·u² + C1·u + C0 ≤ 0 in u = v − v_c ≥ 0 (see `fast_link_limits`); −1
                # where infeasible (C0 > 0).
                r_cap = r_zero = r_acc = -1.0
                for piece in range(3):
                    beta = 0.5 * a_h if piece == 2 else 0.0
                    va = vc_m + (v_cap if piece == 0 else (v_n if piece == 2 else 0.0))
                    c0 = va * T_r + (slack + beta * (T_r * T_r))
                    if c0 > 0.0:
                        continue
                    c2 = beta * (inv_m * inv_m) + 0.5 * inv_m
                    c1 = va * inv_m + (2.0 * beta * inv_m * T_r + T_r)
                    sq = math.sqrt(max(c1 * c1 - 4.0 * c2 * c0, 0.0))
                    # The larger root, cancellation-free for each sign of C1 (|C1| + sq is 0
                    # only where C1 = C0 = 0, and then the root is 0).
                    hi = abs(c1) + sq
                    u = c0 * -2.0 / max(hi, 1e-200) if c1 >= 0.0 else hi * (0.5 / c2)
                    # v = v_c + u, a hair inside (v − shave·(1 + v)): rounding never puts
                    # S_p(v) above the gap.
                    v = (u + vc_m) * (1.0 - shave) - shave
                    if piece == 0:
                        r_cap = v
                    elif piece == 1:
                        r_zero = v
                    else:
                        r_acc = v
                best = max(best, max(max(r_cap, min(r_zero, r_acc)), vc_m) / ratio)
            out[i, j] = best


def fast_link_limits(link_segments: FloatArray, link_radii: FloatArray, prep: PreparedHitboxes,
                     T_r: float, a_s: float | FloatArray,
                     directed: DirectedRates | None = None) -> FloatArray:
    """Return the allowed speed (n, H) [m/s] per link × hitbox (pair geometry + limits fused).

    The mathematics of `pair_geometry` then `hitbox_limits`, pair by pair in one compiled loop
    (the control cycle's hot path; tests check it against those reference functions):

    - the closest-point steps are `geometry.segment_closest_params`';
    - each piece of S_h (cap, zero, accel: α·T + β·T²) is solved in u = v − v_c ≥ 0, where
      T = T_r + u/a_s and S_p(v) ≤ gap reads C2·u² + C1·u + C0 ≤ 0 with C2 = 1/(2a_s) + β/a_s²,
      C1 = T_r + (v_c + α + 2βT_r)/a_s, C0 = (v_c + α)·T_r + β·T_r² + margin − gap; feasible
      iff C0 ≤ 0, and then the larger root is ≥ 0;
    - max(r_cap, min(r_0, r_1), v_c) with −1 for an infeasible piece equals
      `separation.max_link_speed`'s combination (feasible roots are ≥ −1e-9 > −1, and
      max(·, v_c) distributes over the min);
    - v_c as `closing_model` with T_r and a_s (`separation.contact_link_speed`).

    a_s: the stopping deceleration [m/s²], one for every link or one per link (n,).
    directed: the links' directed rates (`hitbox_limits`), or None: full speed only.
    """
    n = link_segments.shape[0]
    if link_segments.shape != (n, 2, 3) or link_radii.shape != (n,):
        raise ConfigError(f"fast_link_limits: link_segments must have shape (n, 2, 3) and "
                          f"link_radii (n,), got {link_segments.shape} and {link_radii.shape}")
    decel = np.full(n, float(a_s)) if np.ndim(a_s) == 0 else np.asarray(a_s, dtype=np.float64)
    if decel.shape != (n,) or not (n == 0 or decel.min() > 0.0):
        raise ConfigError(f"fast_link_limits: a_s must be one value or one per link ({n},), "
                          f"all > 0 m/s², got {np.asarray(a_s).tolist()}")
    out = np.empty((n, prep.table.shape[0]))
    if directed is None:
        none = np.zeros((n, 2, 3))
        _link_limits_kernel(link_segments, link_radii, prep.table, float(T_r), decel, False,
                            none, none, np.zeros(n), np.zeros(n), 1.0, out)
    else:
        if directed.k.shape != (n,):
            raise ConfigError(f"fast_link_limits: directed rates for {directed.k.shape[0]} "
                              f"links, got {n} links")
        _link_limits_kernel(link_segments, link_radii, prep.table, float(T_r), decel, True,
                            directed.lo, directed.hi, directed.pad, directed.k,
                            float(directed.path_decel), out)
    return out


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
