"""Constant-velocity Kalman filters for the keypoints of one tracked person (after triangulation).

One 6-state filter (position, velocity in the world frame) per keypoint, vectorised in numpy
over the 18 keypoints; it is the same filter as filterpy's `KalmanFilter(dim_x=6, dim_z=3)`
with F = [[I, dt·I], [0, I]], H = [I 0] and the continuous white-noise-acceleration Q, which
the tests check step by step. Measurements carry their own covariance (from triangulation);
a Mahalanobis gate drops outliers, and a keypoint that keeps failing the gate is restarted.

Re-acquisition: a keypoint that was gated, or not measured for longer than max_age_s, starts
afresh at its next measurement (position from the data, velocity unknown) instead of being
fused — a fusion across a gap, with the covariance grown by then, would pass almost anything
and turn the jump into a velocity that the prediction then follows. Optionally a keypoint that
starts after the track's first update is reported only once `confirm_updates` updates support
it, and a contested one (its measurement gated) is withheld (`hide_contested`). Both cut the
error tails (worst joint p95 563 → 338 mm on the Balancing eval) but withhold keypoints (993 →
912 of 1200 reported); the safety suite measured fewer task cycles with them (30 scenarios,
hri/ssm-classic 1.26 against 1.32 without), since an unmeasured keypoint costs the controller
more than a wrong one's bound, so they are off by default.

Displacements: besides positions the filter fuses image displacements of a keypoint between the
previous frame and this one (`perception.motion`), which relate two states, not one. Each
predict keeps a clone of the positions it advanced from (stochastic cloning: the state is
[p, v, p_prev] with their joint covariance), so a displacement is the exact linear measurement
H·(p − p_prev) rather than a velocity of the interval's middle: under acceleration the filter
puts part of an unexpected displacement into the velocity change over the interval, which
leaves about half the lag of reading displacement / dt as the current velocity.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

CHI2_3DOF_999 = 16.266  # 99.9 % quantile of χ²(3): the gate of one keypoint update
CHI2_2DOF_999 = 13.816  # 99.9 % quantile of χ²(2): the gate of one view's displacement


@dataclass(frozen=True)
class KalmanParams:
    """Noise model.

    accel_std: std of the white acceleration noise [m/s²] (spectral density accel_std² · s);
    init_vel_std: initial velocity std [m/s]; gate: Mahalanobis² threshold of an update;
    restart_after: consecutive gated updates after which a keypoint restarts from the data;
    max_age_s: a keypoint not updated for this long [s] is reported invalid;
    confirm_updates: updates in a row a keypoint (re)started after the first update needs
    before it is reported (1 = at once);
    hide_contested: a keypoint whose measurement failed the gate is not reported until a
    measurement agrees with it again (the data and the prediction disagree: either may be
    the wrong one);
    speed_rel_std: the reported velocity covariance adds (speed_rel_std · |v|)² · I to the
    filter's own: a fast estimated speed is often a noise spike or a limb accelerating, both
    of which a constant-velocity filter's covariance does not see. Only what is reported
    changes; the filter itself does not use it.

    The defaults are the people pipeline's (`perception.people.PeopleConfig.kalman`).
    """

    accel_std: float = 4.0
    init_vel_std: float = 1.0
    gate: float = CHI2_3DOF_999
    restart_after: int = 3
    max_age_s: float = 0.1
    confirm_updates: int = 1
    hide_contested: bool = False
    speed_rel_std: float = 0.75

    def __post_init__(self) -> None:
        for name in ("accel_std", "init_vel_std", "gate", "max_age_s"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputDataError(f"KalmanParams.{name} is {v}; accepted: > 0")
        if not (np.isfinite(self.speed_rel_std) and self.speed_rel_std >= 0):
            raise InputDataError(
                f"KalmanParams.speed_rel_std is {self.speed_rel_std}; accepted: >= 0")
        if self.restart_after < 1:
            raise InputDataError(
                f"KalmanParams.restart_after is {self.restart_after}; accepted: >= 1")
        if self.confirm_updates < 1:
            raise InputDataError(
                f"KalmanParams.confirm_updates is {self.confirm_updates}; accepted: >= 1")


@dataclass(frozen=True)
class KeypointState:
    """Filter output at one time.

    position (K, 3) [m], velocity (K, 3) [m/s], covariance of the position (K, 3, 3) [m²],
    velocity covariance (K, 3, 3) [m²/s²], valid (K,), stamp_s [s].
    """

    position: FloatArray
    velocity: FloatArray
    covariance: FloatArray
    velocity_covariance: FloatArray
    valid: BoolArray
    stamp_s: float


def transition(dt: float) -> FloatArray:
    """State transition F (6, 6) of the constant-velocity model over dt [s]."""
    F = np.eye(6)
    F[:3, 3:] = np.eye(3) * dt
    return F


def process_noise(dt: float, accel_std: float) -> FloatArray:
    """Process noise Q (6, 6) of continuous white acceleration with std accel_std over dt."""
    q = accel_std**2
    I3 = np.eye(3)
    return np.block([[q * dt**3 / 3 * I3, q * dt**2 / 2 * I3],
                     [q * dt**2 / 2 * I3, q * dt * I3]])


def _augment(dt: float) -> FloatArray:
    """Return A (9, 6): [p, v] → [p', v', p] over dt [s] (the step plus the clone)."""
    A = np.zeros((9, 6))
    A[:6] = transition(dt)
    A[6:, :3] = np.eye(3)
    return A


def _joseph(P: FloatArray, K: FloatArray, H: FloatArray, R: FloatArray) -> FloatArray:
    """(I − KH) P (I − KH)ᵀ + K R Kᵀ per keypoint: P (n, m, m), K (n, m, d), H (n, d, m)."""
    IKH = np.eye(P.shape[1])[None] - K @ H
    out: FloatArray = IKH @ P @ IKH.transpose(0, 2, 1) + K @ R @ K.transpose(0, 2, 1)
    return out


class KeypointKalman:
    """Kalman filters of n keypoints, advanced to measurement times given by the caller.

    x (n, 6) and P (n, 6, 6) are the current [position, velocity] estimate; the clone of the
    positions at the previous predict (`clone_stamp_s`) lives beside them in the augmented
    state, where `clone_ok` says it is still that keypoint's (a restart breaks the link).
    """

    def __init__(self, n: int = 18, params: KalmanParams | None = None) -> None:
        self.params = params if params is not None else KalmanParams()
        self.n = n
        self._xa = np.zeros((n, 9))
        self._Pa = np.tile(np.eye(9), (n, 1, 1))
        self.initialised = np.zeros(n, dtype=bool)
        self.clone_ok = np.zeros(n, dtype=bool)
        self.clone_stamp_s: float | None = None
        self.last_update_s = np.full(n, -np.inf)
        self.misses = np.zeros(n, dtype=np.int64)
        self.support = np.zeros(n, dtype=np.int64)  # updates in a row since the last start
        self.updates = 0  # update calls so far
        self.stamp_s: float | None = None
        self.gated = 0  # total updates dropped by the gate
        self.displacements_gated = 0  # view displacements dropped by their gate

    @property
    def x(self) -> FloatArray:
        """State (n, 6): position [m], velocity [m/s]."""
        return self._xa[:, :6]

    @property
    def P(self) -> FloatArray:
        """State covariance (n, 6, 6)."""
        return self._Pa[:, :6, :6]

    @property
    def clone(self) -> FloatArray:
        """Positions (n, 3) [m] at clone_stamp_s, as now estimated (valid where clone_ok)."""
        return self._xa[:, 6:]

    def predict(self, stamp_s: float) -> None:
        """Advance every keypoint to stamp_s [s], cloning the positions it leaves.

        The first call only sets the time.
        """
        if self.stamp_s is None:
            self.stamp_s = stamp_s
            return
        dt = stamp_s - self.stamp_s
        if dt < 0:
            raise InputDataError(
                f"Kalman predict to {stamp_s} s is before the filter time {self.stamp_s} s; "
                "accepted: non-decreasing stamps")
        A = _augment(dt)
        self._xa = self._xa[:, :6] @ A.T
        Pa = A @ self._Pa[:, :6, :6] @ A.T
        Pa[:, :6, :6] += process_noise(dt, self.params.accel_std)
        self._Pa = Pa
        self.clone_ok = self.initialised.copy()
        self.clone_stamp_s = self.stamp_s
        self.stamp_s = stamp_s

    def update(self, z: FloatArray, R: FloatArray, valid: BoolArray) -> BoolArray:
        """Fuse measurements z (n, 3) [m] with covariance R (n, 3, 3) where valid (n,).

        Uninitialised keypoints start at the measurement. Returns which keypoints were fused.
        """
        z = np.asarray(z, dtype=np.float64)
        R = np.asarray(R, dtype=np.float64)
        ok = np.asarray(valid, dtype=bool) & np.all(np.isfinite(z), axis=1) \
            & np.all(np.isfinite(R.reshape(self.n, -1)), axis=1)
        if self.stamp_s is None:
            raise InputDataError("Kalman update before the first predict(stamp_s)")
        start = ok & ~self.initialised
        first = self.updates == 0
        self.updates += 1
        stale = (self.stamp_s - self.last_update_s) > self.params.max_age_s
        innov = z - self._xa[:, :3]
        S = self._Pa[:, :3, :3] + R
        S_inv = np.linalg.inv(S)
        d2 = np.einsum("ki,kij,kj->k", innov, S_inv, innov)
        pass_gate = ok & self.initialised & (d2 <= self.params.gate)
        failed = ok & self.initialised & ~pass_gate
        self.misses = np.where(failed, self.misses + 1, np.where(pass_gate, 0, self.misses))
        restart = failed & (self.misses >= self.params.restart_after)
        self.gated += int((failed & ~restart).sum())
        # back after a gap or after gated measurements: start afresh rather than fuse
        reacquire = pass_gate & ((self.misses > 0) | stale)
        fuse = pass_gate & ~reacquire
        if fuse.any():
            K = self._Pa[:, :, :3] @ S_inv  # (n, 9, 3)
            H = np.zeros((self.n, 3, 9))
            H[:, :, :3] = np.eye(3)
            # Joseph form: stays symmetric positive definite (matches filterpy's update)
            self._fuse(fuse, self._xa + np.einsum("kij,kj->ki", K, innov),
                       _joseph(self._Pa, K, H, R))
        fresh = start | restart | reacquire
        if fresh.any():
            x0 = self._xa.copy()
            x0[:, :3], x0[:, 3:6] = z, 0.0
            P0 = np.zeros((self.n, 9, 9))
            P0[:, :3, :3] = R
            P0[:, 3:6, 3:6] = self.params.init_vel_std**2 * np.eye(3)
            P0[:, 6:, 6:] = self._Pa[:, 6:, 6:]  # the clone no longer relates to the state
            self._fuse(fresh, x0, P0)
            self.misses[fresh] = 0
            self.initialised |= fresh
            self.clone_ok &= ~fresh
        used = fuse | fresh
        # support: a fusion adds one; a start counts as one, or as confirmed in the first update
        confirmed = self.params.confirm_updates
        self.support = np.where(fuse, self.support + 1, self.support)
        self.support = np.where(fresh, confirmed if first else 1, self.support)
        if self.params.hide_contested:
            self.support = np.where(failed & ~restart, 0, self.support)
        self.last_update_s = np.where(used, self.stamp_s, self.last_update_s)
        return np.asarray(used)

    def update_displacement(self, H_px: FloatArray, dz: FloatArray, R: FloatArray,
                            valid: BoolArray, gate: float = CHI2_2DOF_999) -> BoolArray:
        """Fuse one view's image displacements since the clone: dz = H_px·(p − p_prev) + noise.

        H_px (n, 2, 3): the view's projection Jacobian at the keypoint [px/m] (times the
        measured flow gain); dz (n, 2): measured displacement [px] (undistorted); R (n, 2, 2)
        [px²]; valid (n,). A displacement whose Mahalanobis² exceeds gate is dropped (counted
        in `displacements_gated`). Returns which keypoints were fused.
        """
        H_px = np.asarray(H_px, dtype=np.float64)
        dz = np.asarray(dz, dtype=np.float64)
        R = np.asarray(R, dtype=np.float64)
        ok = np.asarray(valid, dtype=bool) & self.initialised & self.clone_ok \
            & np.all(np.isfinite(dz), axis=1) \
            & np.all(np.isfinite(H_px.reshape(self.n, -1)), axis=1) \
            & np.all(np.isfinite(R.reshape(self.n, -1)), axis=1)
        if not ok.any():
            return np.asarray(ok)
        H = np.zeros((self.n, 2, 9))
        H[:, :, :3] = H_px
        H[:, :, 6:] = -H_px
        innov = dz - np.einsum("kij,kj->ki", H, self._xa)
        PHt = self._Pa @ H.transpose(0, 2, 1)  # (n, 9, 2)
        S = H @ PHt + R
        S_inv = np.linalg.inv(np.where(ok[:, None, None], S, np.eye(2)))
        d2 = np.einsum("ki,kij,kj->k", innov, S_inv, innov)
        fuse = ok & (d2 <= gate)
        self.displacements_gated += int((ok & ~fuse).sum())
        if fuse.any():
            K = PHt @ S_inv
            self._fuse(fuse, self._xa + np.einsum("kij,kj->ki", K, innov),
                       _joseph(self._Pa, K, H, R))
        return np.asarray(fuse)

    def _fuse(self, mask: BoolArray, x: FloatArray, P: FloatArray) -> None:
        self._xa = np.where(mask[:, None], x, self._xa)
        self._Pa = np.where(mask[:, None, None], P, self._Pa)

    def state(self) -> KeypointState:
        """Return the current estimate (at the time of the last predict)."""
        return self._state(self.x, self.P, 0.0)

    def predict_to(self, stamp_s: float) -> KeypointState:
        """Estimate at a future time stamp_s [s] without changing the filter (reaction time)."""
        if self.stamp_s is None:
            raise InputDataError("predict_to before the filter has any data")
        dt = stamp_s - self.stamp_s
        if dt < 0:
            raise InputDataError(
                f"predict_to {stamp_s} s is before the filter time {self.stamp_s} s")
        F = transition(dt)
        x = self.x @ F.T
        P = F @ self.P @ F.T + process_noise(dt, self.params.accel_std)
        return self._state(x, P, dt)

    def _state(self, x: FloatArray, P: FloatArray, dt: float) -> KeypointState:
        t = self.stamp_s if self.stamp_s is not None else 0.0
        age = t - self.last_update_s
        valid = self.initialised & (age <= self.params.max_age_s) \
            & (self.support >= self.params.confirm_updates)
        vel_cov = P[:, 3:, 3:]
        if self.params.speed_rel_std > 0:
            speed = np.linalg.norm(x[:, 3:], axis=1)
            vel_cov = vel_cov + ((self.params.speed_rel_std * speed) ** 2)[:, None, None] \
                * np.eye(3)
        return KeypointState(position=np.where(valid[:, None], x[:, :3], 0.0),
                             velocity=np.where(valid[:, None], x[:, 3:], 0.0),
                             covariance=np.where(valid[:, None, None], P[:, :3, :3], np.eye(3)),
                             velocity_covariance=np.where(valid[:, None, None], vel_cov,
                                                          np.eye(3)),
                             valid=np.asarray(valid), stamp_s=t + dt)
