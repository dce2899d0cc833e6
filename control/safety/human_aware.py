"""The human-aware controller: safety rule → one time scaling of the task path → braking guard.

The task is a sequence of straight joint-space segments q(σ) = q_a + σ·Δq, σ ∈ [0, 1]. Along a
segment every joint moves in proportion, so the arm is one 1-D system in σ with the limits
A_σ = min_j A_j/|Δq_j|, B_σ = min_j B_j/|Δq_j|, v_σ = min_j v_max,j/|Δq_j| (`control.motion.multi.
synchronised` argues the same homogeneity): the seed's time-triggered controller
(`control.motion.joint.joint_accel`, max-admissible guard, DESIGN.md §2) runs on σ every control
cycle, so every joint can still stop within its cycle, and the path is kept whatever the timing.

Time scaling: a speed rule (`control.safety.decider`) sees the link capsules, their speeds at
nominal timing (cruise σ̇ = v_σ) and the perceived hitboxes, and returns s ∈ [0, 1]; the
controller's speed cap becomes s·v_σ (a faster arm brakes at B_σ, a slower one may accelerate
under the guard). Stale or invalid perception gives s = 0: brake. Between decisions the cap
holds, so the rules get T_r = perception age + decision hold + control period
(`decider.decision_params`).

Stopping performance per link: braking σ at B_σ moves link i's fastest point by at most
k_max,i·σ̇²/(2B_σ) in time σ̇/B_σ, where k_i = |∂p_i/∂σ| (m per unit σ, largest over the stopping
stretch). With k_eff = max(k_now, k_react, k_max/2), k_react the largest k over the reaction
stretch (the hold and a cycle before braking), the link's nominal speed k_eff·σ̇ bounds its
travel while the rule has not yet braked it, and the deceleration a_i = B_σ·k_eff²/k_max makes
the rules' S_s = v²/(2a_i) equal the braking distance and their stopping time v/a_i ≥ σ̇/B_σ
(k_eff ≤ k_max): conservative for every link (`stop_decels`). `control.safety.decider`
turns these into the speed decision, for the scenario suite and the deployed controller alike.

Directed rates (the ``hri`` rule): the profile also keeps each link endpoint's ∂p_e/∂σ, so a
link can be charged only its speed towards each hitbox of a region where contact is allowed,
k_d·σ̇ with k_d the box support of those vectors over the stopping stretch along the pair's
normal (`directed_rates`, `pairs.DirectedRates`, `control.proofs.directed`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.arm.robot import Robot
from control.compiled import compiled
from control.motion.joint import JointLimits, brake_accel, joint_accel
from control.safety.limits import link_speeds
from control.safety.pairs import DirectedRates

FloatArray = NDArray[np.float64]

MIN_DECEL = 1e-3
"""Floor [m/s²] for a link that hardly moves along the segment (its speed is ~0 anyway)."""


@dataclass(frozen=True)
class PathLimits:
    """The 1-D limits of one segment: A_σ, B_σ [1/s²], cruise v_σ [1/s] (see module docstring)."""

    A: float
    B: float
    v: float

    @staticmethod
    def for_segment(robot: Robot, q_a: FloatArray, q_b: FloatArray, brake_fraction: float,
                    accel_fraction: float = 1.0) -> PathLimits:
        """Limits of the segment q_a → q_b from the joints' a_max, brake fraction and v_max."""
        delta = np.maximum(np.abs(q_b - q_a), 1e-9)
        a_max = robot.a_max
        return PathLimits(A=float(np.min(accel_fraction * a_max / delta)),
                          B=float(np.min(brake_fraction * a_max / delta)),
                          v=float(np.min(robot.v_max / delta)))


@dataclass(frozen=True)
class PathState:
    """Progress on a segment: sigma ∈ [0, 1] and its rate sigma_dot ≥ 0 [1/s]."""

    sigma: float = 0.0
    sigma_dot: float = 0.0


def path_accel(state: PathState, limits: PathLimits, scale: float, T: float) -> float:
    """Return this cycle's σ̈ [1/s²]: the max-admissible guarded controller, cap scale·v_σ.

    A cap of zero (or below the current speed) brakes at B_σ; the brake that reaches rest
    inside the cycle is shortened to land on zero speed at its end (the plant then holds).
    """
    cap = scale * limits.v
    jl = JointLimits(A=limits.A, B=limits.B, v_max=max(cap, 1e-9), tol=1e-6)
    if cap <= 1e-9:
        a = brake_accel(state.sigma_dot, jl)
    else:
        a = joint_accel(state.sigma, state.sigma_dot, 1.0, jl, T)
    if a < 0.0 and state.sigma_dot + a * T < 0.0:
        a = -state.sigma_dot / T
    return a


def advance(state: PathState, a: float, T: float) -> PathState:
    """State after one cycle at constant σ̈ = a (never reverses: see `path_accel`)."""
    sd = max(state.sigma_dot + a * T, 0.0)
    return PathState(sigma=state.sigma + state.sigma_dot * T + 0.5 * a * T * T, sigma_dot=sd)


def link_rates(robot: Robot, q: FloatArray, dq: FloatArray, eps: float = 1e-6) -> FloatArray:
    """k_i = speed of link i's fastest axis point per unit σ̇ along direction dq, (dof,) [m]."""
    result: FloatArray = link_speeds(link_segments(robot, q), link_segments(robot, q + dq * eps),
                                     eps)
    return result


@dataclass(frozen=True, eq=False)
class SegmentProfile:
    """k_i(σ) of one segment sampled on a grid: k (G + 1, dof) [m] at sigma (G + 1,).

    Between grid points k is bounded by the larger neighbour times `PROFILE_SLACK` (k is
    smooth along a segment; 200 cells over ≤ 1.2 rad of joint motion). jac: (G + 1, dof, 2, 3)
    [m] ∂p_e/∂σ of each link's two axis endpoints (k is the larger endpoint's norm);
    cell_change: (G, dof) [m] max over the two endpoints of |jac[g + 1] − jac[g]|: between
    grid points a smooth jac stays within that of the nearer grid value (half of it where it
    is linear over the cell), the directed rule's pad (`directed_rates`).
    """

    sigma: FloatArray
    k: FloatArray
    jac: FloatArray
    cell_change: FloatArray

    @staticmethod
    def build(robot: Robot, q_a: FloatArray, q_b: FloatArray, cells: int = 200,
              eps: float = 1e-6) -> SegmentProfile:
        """Sample k and the endpoint derivatives along the segment q_a → q_b."""
        sig = np.linspace(0.0, 1.0, cells + 1)
        dq = q_b - q_a
        ks, jacs = [], []
        for s in sig:
            at = link_segments(robot, q_a + s * dq)
            nxt = link_segments(robot, q_a + s * dq + dq * eps)
            ks.append(link_speeds(at, nxt, eps))  # `link_rates`
            jacs.append((nxt - at) / eps)
        jac = np.ascontiguousarray(np.array(jacs))
        change = np.linalg.norm(np.diff(jac, axis=0), axis=3).max(axis=2)
        return SegmentProfile(sigma=sig, k=np.array(ks), jac=jac, cell_change=change)

    def at(self, sigma: float) -> FloatArray:
        """K at σ (linear interpolation), (dof,)."""
        g = self.sigma.shape[0] - 1
        x = min(max(sigma, 0.0), 1.0) * g
        i = min(int(x), g - 1)
        f = x - i
        out: FloatArray = (1.0 - f) * self.k[i] + f * self.k[i + 1]
        return out

    def max_over(self, lo: float, hi: float) -> FloatArray:
        """Return an upper bound of k on [lo, hi], (dof,)."""
        g = self.sigma.shape[0] - 1
        i = min(max(int(lo * g), 0), g - 1)
        j = min(max(int(np.ceil(hi * g)), i + 1), g)
        out: FloatArray = self.k[i:j + 1].max(axis=0) * PROFILE_SLACK
        return out


PROFILE_SLACK = 1.02


def stop_decels(profile: SegmentProfile, state: PathState, limits: PathLimits, T: float,
                hold_s: float) -> tuple[FloatArray, FloatArray]:
    """Per-link (k_eff, a_i): speed per unit σ̇ [m] and guaranteed deceleration [m/s²], (dof,).

    k_max is taken over the worst stopping stretch from σ (the decision's hold hold_s [s],
    during which its cap stands, and a cycle at the larger of σ̇ and the cruise speed, then
    braking), k_react over its part before braking; see the module docstring. The same
    arithmetic as `SegmentProfile.at` and `max_over`, compiled: it runs every decision.
    """
    dof = profile.k.shape[1]
    k_eff, decel = np.empty(dof), np.empty(dof)
    _stop_decels(profile.k, float(state.sigma), float(state.sigma_dot), float(limits.v),
                 float(limits.B), float(T) + max(float(hold_s), 0.0), k_eff, decel)
    return k_eff, decel


@compiled
def _stop_decels(k: FloatArray, sigma: float, sigma_dot: float, v: float, B: float, T: float,
                 k_eff: FloatArray, decel: FloatArray) -> None:
    """`stop_decels` into k_eff, decel (dof,) from the profile's k (G + 1, dof).

    T: the stretch's time before braking (the hold and a control cycle) [s].
    """
    g = k.shape[0] - 1
    sd = max(sigma_dot, v)
    react = min(1.0, sigma + sd * T)
    reach = min(1.0, react + sd * sd / (2.0 * B))
    x = min(max(sigma, 0.0), 1.0) * g  # `SegmentProfile.at(sigma)`
    i = min(int(x), g - 1)
    f = x - i
    lo = min(max(int(sigma * g), 0), g - 1)  # `SegmentProfile.max_over(sigma, ...)`
    mid = min(max(int(math.ceil(react * g)), lo + 1), g)
    hi = min(max(int(math.ceil(reach * g)), lo + 1), g)
    for d in range(k.shape[1]):
        k_now = (1.0 - f) * k[i, d] + f * k[i + 1, d]
        top = k[lo, d]
        for r in range(lo + 1, mid + 1):
            top = max(top, k[r, d])
        k_react = top * PROFILE_SLACK
        for r in range(mid + 1, hi + 1):
            top = max(top, k[r, d])
        k_max = max(top * PROFILE_SLACK, k_now) + 1e-9
        ke = max(k_now, k_react, 0.5 * k_max)
        k_eff[d] = ke
        decel[d] = max(B * ke * ke / k_max, MIN_DECEL)


def directed_rates(profile: SegmentProfile, state: PathState, limits: PathLimits, T: float,
                   hold_s: float, k_full: FloatArray) -> DirectedRates:
    """Return the links' endpoint derivatives over the stopping stretch (the directed rule).

    The stretch runs from σ over the decision's hold and a control cycle at the larger of σ̇
    and the cruise speed, then braking at B_σ (`stop_decels`' stretch plus the hold, during
    which the cap stands): the box of the endpoint derivatives at every grid point whose cell
    meets it; pad: the largest `SegmentProfile.cell_change` over those cells (see
    `pairs.DirectedRates`). k_full: (dof,) the links' full rates (`stop_decels`' k_eff).
    """
    g = profile.sigma.shape[0] - 1
    sd = max(state.sigma_dot, limits.v)
    sigma = min(max(state.sigma, 0.0), 1.0)
    reach = min(1.0, sigma + sd * (T + max(hold_s, 0.0)) + sd * sd / (2.0 * limits.B))
    first = min(max(int(sigma * g), 0), g - 1)
    last = min(max(int(math.ceil(reach * g)), first + 1), g)
    dof = profile.k.shape[1]
    lo, hi, pad = np.empty((dof, 2, 3)), np.empty((dof, 2, 3)), np.empty(dof)
    _stretch_box(profile.jac, profile.cell_change, first, last, lo, hi, pad)
    return DirectedRates(lo=lo, hi=hi, pad=pad, k=np.asarray(k_full, dtype=np.float64),
                         path_decel=float(limits.B))


@compiled
def _stretch_box(jac: FloatArray, change: FloatArray, first: int, last: int, lo: FloatArray,
                 hi: FloatArray, pad: FloatArray) -> None:
    """Box of jac[first..last] (both included) into lo, hi (dof, 2, 3); max change into pad."""
    dof = jac.shape[1]
    for d in range(dof):
        for e in range(2):
            for a in range(3):
                x = jac[first, d, e, a]
                lo[d, e, a] = x
                hi[d, e, a] = x
        pad[d] = 0.0
    for g in range(first + 1, last + 1):
        for d in range(dof):
            for e in range(2):
                for a in range(3):
                    x = jac[g, d, e, a]
                    lo[d, e, a] = min(lo[d, e, a], x)
                    hi[d, e, a] = max(hi[d, e, a], x)
            pad[d] = max(pad[d], change[g - 1, d])
