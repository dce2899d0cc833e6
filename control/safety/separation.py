"""Protective separation distance S_p (ISO/TS 15066 terms) and its inverse, the allowed link speed.

In the 1-D closing-distance abstraction of one robot link and one body part:

    S_p(v) = S_h + S_r + S_s + C + Z_d + Z_r
    S_r = v·T_r,   S_s = (v² − v_c²)/(2·a_s),   T_s = (v − v_c)/a_s,
    S_h = human closing travel over T = T_r + T_s,

with v the link speed [m/s], T_r the reaction time (pipeline latency + control period) [s],
a_s the link's guaranteed stopping deceleration [m/s²] and v_c the speed the link may still
have at contact (0 where contact is not allowed: it must stop first). The robot may be at any
speed ≤ v_c at contact, so only braking from v down to v_c needs room.

Human closing travel (per hitbox, all bounds on the component towards the link):
- measured: initial closing speed v_n (estimate + k·sigma, negative when moving away),
  acceleration bound a_h, speed cap v_cap:
  S_h(T) = min(v_cap·T, max(0, v_n·T + a_h·T²/2)) — the worst case over every t ≤ T, so a
  person walking away who turns and comes back within T is covered;
- unmeasured (ISO 13855): S_h = K·T, K = 2.0 m/s within 0.5 m, 1.6 m/s beyond.

Contact speed (regions where contact is allowed, limit V on the relative speed): the person
may keep accelerating not only over the reaction time but over the braking stretch that
follows it — a link at v ≤ v_c whose next command is "slower" (or "stop") needs up to
T_s = v_c/a_s more to get there, and until then only this decision's bound holds. So the
closing speed at contact is bounded by u ≤ min(v_cap, v_n⁺ + a_h·(T_r + T_s)) with
T_s = v_c/a_s, and v_c + u ≤ V solves to (`contact_link_speed`)

    v_c = max(0, V − v_cap, (V − v_n⁺ − a_h·T_r) / (1 + a_h/a_s)).

Human acceleration bound a_h: per body region (regions.toml: hands 10 m/s² from minimum-jerk
reaching, Flash & Hogan 1985; torso 3 m/s²; head, neck, legs 5 m/s²).

Each piece is quadratic in v, so the inverse (the largest v with gap ≥ S_p(v)) is closed form.
The operator-only functions below take floats or Z3 terms (proofs.py uses them).
"""

from __future__ import annotations

from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
N = TypeVar("N", bound=Any)

ISO13855_NEAR_SPEED = 2.0
"""Human approach speed [m/s] for separations up to 0.5 m (ISO 13855, K = 2000 mm/s)."""
ISO13855_FAR_SPEED = 1.6
"""Human approach speed [m/s] beyond 0.5 m (ISO 13855, K = 1600 mm/s)."""
ISO13855_NEAR_DISTANCE = 0.5
"""Separation [m] up to which the near speed applies."""
ROOT_SHAVE = 1e-9


# ---- operator-only building blocks (floats and Z3 terms) ----------------------------------

def closing_time(v: N, v_c: N, T_r: N, a_s: N) -> N:
    """Time [s] from the perception stamp until the link is down to v_c: T_r + (v − v_c)/a_s."""
    result: N = T_r + (v - v_c) / a_s
    return result


def robot_travel(v: N, v_c: N, T_r: N, a_s: N) -> N:
    """Link travel [m] during the reaction time plus braking from v to v_c: S_r + S_s."""
    result: N = v * T_r + (v * v - v_c * v_c) / (2 * a_s)
    return result


def human_travel_const(v_h: N, T: N) -> N:
    """Human closing travel [m] at a constant speed bound v_h over time T."""
    result: N = v_h * T
    return result


def human_travel_accel(v_n: N, a_h: N, T: N) -> N:
    """Human closing travel [m] from closing speed v_n with acceleration bound a_h over T."""
    result: N = v_n * T + a_h * T * T / 2
    return result


def separation_const_speed(v: N, v_c: N, v_h: N, T_r: N, a_s: N, margin: N) -> N:
    """S_p [m] for a human closing at no more than v_h (the textbook / ISO 13855 form).

    margin: C + Z_d + Z_r + region clearance [m].
    """
    T = closing_time(v, v_c, T_r, a_s)
    result: N = human_travel_const(v_h, T) + robot_travel(v, v_c, T_r, a_s) + margin
    return result


# ---- vectorised numerics --------------------------------------------------------------------

def iso13855_speed(gap: ArrayLike) -> FloatArray:
    """Unmeasured human speed [m/s] for a separation gap [m]: 2.0 within 0.5 m, else 1.6."""
    g = np.asarray(gap, dtype=np.float64)
    return np.where(g <= ISO13855_NEAR_DISTANCE, ISO13855_NEAR_SPEED, ISO13855_FAR_SPEED)


def human_travel(T: ArrayLike, v_n: ArrayLike, v_cap: ArrayLike, a_h: ArrayLike) -> FloatArray:
    """Worst-case human closing travel [m] within time T: min(v_cap·T, max(0, v_n·T + a_h·T²/2))."""
    T_ = np.asarray(T, dtype=np.float64)
    accel = np.maximum(0.0, human_travel_accel(np.asarray(v_n, dtype=np.float64),
                                               np.asarray(a_h, dtype=np.float64), T_))
    result: FloatArray = np.minimum(np.asarray(v_cap, dtype=np.float64) * T_, accel)
    return result


def protective_separation(v: ArrayLike, *, v_n: ArrayLike, v_cap: ArrayLike, a_h: ArrayLike,
                          v_c: ArrayLike, margin: ArrayLike, T_r: ArrayLike,
                          a_s: ArrayLike) -> FloatArray:
    """S_p(v) [m] for link speed v ≥ v_c (arrays broadcast; see the module docstring)."""
    v_ = np.asarray(v, dtype=np.float64)
    vc = np.asarray(v_c, dtype=np.float64)
    T = closing_time(v_, vc, np.asarray(T_r, dtype=np.float64), np.asarray(a_s, dtype=np.float64))
    result: FloatArray = (human_travel(T, v_n, v_cap, a_h)
                          + robot_travel(v_, vc, np.asarray(T_r, dtype=np.float64),
                                         np.asarray(a_s, dtype=np.float64))
                          + np.asarray(margin, dtype=np.float64))
    return result


def _largest_root(alpha: FloatArray, beta: FloatArray, gap: FloatArray, v_c: FloatArray,
                  margin: FloatArray, T_r: FloatArray, a_s: FloatArray) -> FloatArray:
    """Largest v ≥ v_c with (human α·T + β·T²) + robot travel + margin ≤ gap; −1 if none.

    With T = τ0 + v/a_s, τ0 = T_r − v_c/a_s, the left side is c2·v² + c1·v + c0 + gap.
    """
    tau0 = T_r - v_c / a_s
    c2 = beta / (a_s * a_s) + 0.5 / a_s
    c1 = alpha / a_s + 2.0 * beta * tau0 / a_s + T_r
    c0 = alpha * tau0 + beta * tau0 * tau0 - v_c * v_c / (2.0 * a_s) + margin - gap
    at_vc = (c2 * v_c + c1) * v_c + c0
    sq = np.sqrt(np.maximum(c1 * c1 - 4.0 * c2 * c0, 0.0))
    # Pick the cancellation-free form of the larger root for each sign of c1.
    den = np.where(c1 + sq > 0.0, c1 + sq, 1.0)
    root = np.where(c1 >= 0.0, -2.0 * c0 / den, (-c1 + sq) / (2.0 * c2))
    # Step a hair inside so rounding never puts S_p(v) above the gap.
    root = root - ROOT_SHAVE * (1.0 + np.abs(root))
    return np.where(at_vc <= 0.0, np.maximum(root, v_c), -1.0)


def contact_link_speed(V: ArrayLike, v_n: ArrayLike, v_cap: ArrayLike, a_h: ArrayLike,
                       T_r: ArrayLike, a_s: ArrayLike) -> FloatArray:
    """Largest link speed v_c [m/s] at which contact stays within the region's V [m/s].

    max(0, V − v_cap, (V − max(v_n, 0) − a_h·T_r)/(1 + a_h/a_s)): the person closes at no more
    than min(v_cap, max(v_n, 0) + a_h·(T_r + v_c/a_s)) until the link can have braked from v_c
    to rest (module docstring; `proofs.SP_CONTACT`). Arrays broadcast; a_s > 0.
    """
    vv = np.asarray(V, dtype=np.float64)
    ah = np.asarray(a_h, dtype=np.float64)
    rising = ((vv - np.maximum(np.asarray(v_n, dtype=np.float64), 0.0)
               - ah * np.asarray(T_r, dtype=np.float64))
              / (1.0 + ah / np.asarray(a_s, dtype=np.float64)))
    result: FloatArray = np.maximum(0.0, np.maximum(vv - np.asarray(v_cap, dtype=np.float64),
                                                     rising))
    return result


def max_link_speed(gap: ArrayLike, *, v_n: ArrayLike, v_cap: ArrayLike, a_h: ArrayLike,
                   v_c: ArrayLike, margin: ArrayLike, T_r: ArrayLike,
                   a_s: ArrayLike) -> FloatArray:
    """Largest link speed v [m/s] with gap ≥ S_p(v) (or v ≤ v_c, contact at allowed speed).

    gap: surface-to-surface separation [m]; v_n: human closing speed bound now [m/s] (may be
    negative); v_cap ≥ max(v_n, 0): human closing speed cap [m/s]; a_h ≥ 0: human acceleration
    bound [m/s²]; v_c ≥ 0: allowed link speed at contact [m/s]; margin: C + Z_d + Z_r +
    clearance [m]; T_r > 0: reaction time [s]; a_s > 0: link stopping deceleration [m/s²].
    All broadcast; the result has their broadcast shape and is ≥ v_c.
    """
    g = np.asarray(gap, dtype=np.float64)
    vn = np.asarray(v_n, dtype=np.float64)
    cap = np.maximum(np.asarray(v_cap, dtype=np.float64), np.maximum(vn, 0.0))
    ah = np.asarray(a_h, dtype=np.float64)
    vc = np.asarray(v_c, dtype=np.float64)
    m = np.asarray(margin, dtype=np.float64)
    tr = np.asarray(T_r, dtype=np.float64)
    a = np.asarray(a_s, dtype=np.float64)
    zero = np.zeros_like(vn)
    r_cap = _largest_root(cap, zero, g, vc, m, tr, a)
    r_0 = _largest_root(zero, zero, g, vc, m, tr, a)
    r_1 = _largest_root(vn, 0.5 * ah, g, vc, m, tr, a)
    # S_h = min(cap piece, max(0-piece, accel piece)); infeasible pieces are -1.
    both = np.where((r_0 >= 0.0) & (r_1 >= 0.0), np.minimum(r_0, r_1), -1.0)
    best = np.maximum(r_cap, both)
    return np.maximum(best, vc)


def max_link_speed_unmeasured(gap: ArrayLike, *, v_c: ArrayLike, margin: ArrayLike,
                              T_r: ArrayLike, a_s: ArrayLike) -> FloatArray:
    """`max_link_speed` for a human whose speed is not measured (ISO 13855 K by separation)."""
    k = iso13855_speed(gap)
    return max_link_speed(gap, v_n=k, v_cap=k, a_h=0.0, v_c=v_c, margin=margin, T_r=T_r,
                          a_s=a_s)
