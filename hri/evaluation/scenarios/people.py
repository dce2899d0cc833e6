"""Scenario people: ground-truth COCO-18 keypoint motions around the work cell (the sim's humans).

Three families (issue 5): (a) the real recorded Pose2Sim skeleton, played forwards and backwards
(ping-pong) and carried around the cell; (b) generated walkers and reachers built from the
recorded skeleton's first frame as a rest pose, walking at 0.5–2.0 m/s, reaching a hand into
the workspace, leaning the head in, stepping back and leaving; (c) a person working still beside
the arm. A motion is sampled on the control grid (`PersonMotion`); velocities are exact
derivatives of the smooth profiles (minimum-jerk, Flash & Hogan 1985), so they are ground truth
too. Generated accelerations stay inside the region table's human acceleration bounds (the
assumption the safety model makes; tests check it).

Cell frame (world, metres, z up): the robot base sits at the origin on a table top at
z = TABLE_Z; the table spans x ∈ [0, 0.9], y ∈ [−0.7, 0.7]; people stand on the floor z = 0,
usually on the far side (x > 0.9) facing the arm (−x).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from control.safety.hitboxes import HAND_EXTRAPOLATION
from control.sim.person import PERSON_KINDS, PersonKind, PersonMotion
from control.tasks.pick_place import TABLE_Z
from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import N_KEYPOINTS

FloatArray = NDArray[np.float64]

TABLE_FAR_X = 0.9
RECORDING_FPS = 60.0

# Acceleration budgets [m/s²] used when generating motion: below the region table's bounds
# (torso 3, head 5, hands 10) so the safety model's assumption holds for the ground truth.
WALK_ACCEL = 2.4
HEAD_ACCEL = 4.0
HAND_ACCEL = 8.0
ELBOW_SHARE = 0.55  # the elbow follows a reach by this fraction of the wrist's offset
TIP_GAIN = 1.0 + HAND_EXTRAPOLATION * (1.0 - ELBOW_SHARE)  # hand tip vs wrist displacement
MINJERK_PEAK_ACCEL = 10.0 / math.sqrt(3.0)  # 5.77: peak |x''|·T²/D of a minimum-jerk move
MINJERK_PEAK_SPEED = 1.875                  # peak |x'|·T/D

RECORDED_PLAYBACK_RATE = 0.3
"""The recorded trial is played at 0.3× real time. At full speed its keypoints reach 3 m/s and
20–40 m/s² (balancing plus reconstruction jitter), beyond the acceleration bounds the safety
model assumes (torso 3, hands 10 m/s²): at full speed it would test the assumption, not the
controller. Reported in the issue note."""
SMOOTH_S = 0.2
"""Moving-average window [s] over the interpolated playback (removes 60 fps kinks)."""

# COCO-18 index groups
NOSE, NECK, R_SHO, R_ELB, R_WRI, L_SHO, L_ELB, L_WRI = 0, 1, 2, 3, 4, 5, 6, 7
HEAD_POINTS = np.array([0, 14, 15, 16, 17])


# ---- the recorded skeleton -------------------------------------------------------------------

_TRC_TO_COCO = {
    NOSE: "Nose", NECK: "Neck", R_SHO: "RShoulder", R_ELB: "RElbow", R_WRI: "RWrist",
    L_SHO: "LShoulder", L_ELB: "LElbow", L_WRI: "LWrist", 8: "RHip", 9: "RKnee", 10: "RAnkle",
    11: "LHip", 12: "LKnee", 13: "LAnkle",
}


def coco_from_trc(names: tuple[str, ...], markers: FloatArray) -> FloatArray:
    """COCO-18 keypoints (F, 18, 3) from Pose2Sim TRC markers (F, M, 3) [m, world, z up].

    The TRC has no eyes or ears: they are placed from the Head and Nose markers and the
    shoulder line (eyes 3 cm either side of the nose towards the head, ears 7 cm either side
    of the head marker) — approximate, but they only shape the head/eye hitboxes.
    """
    index = {n: i for i, n in enumerate(names)}
    missing = [n for n in (*_TRC_TO_COCO.values(), "Head") if n not in index]
    if missing:
        raise InputDataError(f"TRC reference lacks markers {missing}; it has {list(names)}")
    f = markers.shape[0]
    out = np.zeros((f, N_KEYPOINTS, 3))
    for k, name in _TRC_TO_COCO.items():
        out[:, k] = markers[:, index[name]]
    head = markers[:, index["Head"]]
    lateral = out[:, L_SHO] - out[:, R_SHO]
    lateral[:, 2] = 0.0
    lateral /= np.maximum(np.linalg.norm(lateral, axis=1, keepdims=True), 1e-9)
    eye_centre = 0.6 * out[:, NOSE] + 0.4 * head
    out[:, 14] = eye_centre - 0.03 * lateral
    out[:, 15] = eye_centre + 0.03 * lateral
    out[:, 16] = head - 0.07 * lateral
    out[:, 17] = head + 0.07 * lateral
    return out


@functools.lru_cache(maxsize=2)
def recorded_sequence(path: str | None = None) -> FloatArray:
    """Return the recorded person canonicalised: (F, 18, 3), mid-hip at x = y = 0, facing +x.

    Canonical frame from the first frame: left = shoulder line (right → left), forward =
    left × z; the feet keep their height above the floor.
    """
    from hri.core.paths import demo_recording
    from perception.recording import open_recording  # the reader pulls in OpenCV

    names, markers = open_recording(path or demo_recording()).reference_world()
    kp = coco_from_trc(names, markers)
    first = kp[0]
    left = first[L_SHO] - first[R_SHO]
    yaw_left = math.atan2(left[1], left[0])
    yaw_forward = yaw_left - math.pi / 2  # forward = left rotated −90° about z
    root = 0.5 * (first[8] + first[11])
    c, s = math.cos(-yaw_forward), math.sin(-yaw_forward)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    shifted = kp - np.array([root[0], root[1], 0.0])
    canon: FloatArray = shifted @ R.T
    canon[..., 2] -= min(0.0, float(canon[..., 2].min()))
    return canon


def _smooth(x: FloatArray, width: int) -> FloatArray:
    """Centred moving average of width samples along axis 0 (edges use a shorter window)."""
    if width <= 1:
        return x
    c = np.cumsum(np.concatenate([np.zeros((1, *x.shape[1:])), x]), axis=0)
    n = x.shape[0]
    i = np.arange(n)
    lo = np.clip(i - width // 2, 0, n)
    hi = np.clip(i + width - width // 2, 0, n)
    out: FloatArray = (c[hi] - c[lo]) / (hi - lo)[:, None, None]
    return out


def rest_pose() -> FloatArray:
    """Return the recorded first frame, canonical (18, 3): the generated people's body."""
    pose: FloatArray = recorded_sequence()[0].copy()
    return pose


# ---- smooth profiles -------------------------------------------------------------------------

def minjerk(t: FloatArray, t0: float, duration: float) -> tuple[FloatArray, FloatArray]:
    """Minimum-jerk progress in [0, 1] and its time derivative [1/s] at times t (N,)."""
    tau = np.clip((t - t0) / duration, 0.0, 1.0)
    pos = tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)
    vel = np.where((tau > 0.0) & (tau < 1.0), 30.0 * tau**2 * (1.0 - tau) ** 2 / duration, 0.0)
    return pos, vel


def move_duration(distance: float, peak_speed: float, accel: float) -> float:
    """Duration [s] of a minimum-jerk move of distance [m] under a peak speed and accel bound."""
    d = abs(distance)
    if d < 1e-9:
        return 0.1
    return max(MINJERK_PEAK_SPEED * d / peak_speed, math.sqrt(MINJERK_PEAK_ACCEL * d / accel))


@dataclass(frozen=True)
class Move:
    """A straight minimum-jerk displacement of some keypoints.

    t0: start [s]; duration [s]; offset (3,) [m], applied with per-keypoint weights (18,)
    (1 moves fully, 0 not at all).
    """

    t0: float
    duration: float
    offset: FloatArray
    weights: FloatArray


def compose(base: FloatArray, moves: list[Move], t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Keypoints and velocities (N, 18, 3) of a pose base (N or 1, 18, 3) plus moves at times t."""
    kp = np.broadcast_to(base, (t.shape[0], N_KEYPOINTS, 3)).copy()
    vel = np.zeros_like(kp)
    for m in moves:
        p, v = minjerk(t, m.t0, m.duration)
        disp = m.offset[None, None, :] * m.weights[None, :, None]
        kp += p[:, None, None] * disp
        vel += v[:, None, None] * disp
    return kp, vel


def _weights(points: list[int] | NDArray[np.int64], value: float = 1.0) -> FloatArray:
    w = np.zeros(N_KEYPOINTS)
    w[np.asarray(points)] = value
    return w


ALL = np.ones(N_KEYPOINTS)


def _placed(pose: FloatArray, p_world: FloatArray, yaw: float) -> FloatArray:
    c, s = math.cos(yaw), math.sin(yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    out: FloatArray = pose @ R.T + np.array([p_world[0], p_world[1], 0.0])
    return out


def _walk(moves: list[Move], t0: float, frm: FloatArray, to: FloatArray, speed: float) -> float:
    """Append a whole-body walk from frm to to (2,) [m]; return its end time."""
    off = np.array([to[0] - frm[0], to[1] - frm[1], 0.0])
    dur = move_duration(float(np.linalg.norm(off)), speed, WALK_ACCEL)
    moves.append(Move(t0, dur, off, ALL))
    return t0 + dur


def _reach(moves: list[Move], t0: float, wrist: FloatArray, target: FloatArray, speed: float,
           right: bool, hold: float) -> float:
    """Append a reach of one arm to target (3,) and back; return the end time."""
    off = target - wrist
    # speed and HAND_ACCEL bound the hand tip, which moves TIP_GAIN times as far as the wrist.
    dur = move_duration(float(np.linalg.norm(off)) * TIP_GAIN, speed, HAND_ACCEL)
    wri, elb = (R_WRI, R_ELB) if right else (L_WRI, L_ELB)
    w = _weights([wri]) + _weights([elb], ELBOW_SHARE)
    moves.append(Move(t0, dur, off, w))
    moves.append(Move(t0 + dur + hold, dur, -off, w))
    return t0 + 2 * dur + hold


def _lean(moves: list[Move], t0: float, forward: FloatArray, depth: float, drop: float,
          hold: float) -> float:
    """Append a head lean towards the table and back (head, eyes, ears, nose; neck half)."""
    off = depth * forward + np.array([0.0, 0.0, -drop])
    dur = move_duration(float(np.linalg.norm(off)), 0.8, HEAD_ACCEL)
    w = _weights(HEAD_POINTS) + _weights([NECK], 0.6) + _weights([R_SHO, L_SHO], 0.3)
    moves.append(Move(t0, dur, off, w))
    moves.append(Move(t0 + dur + hold, dur, -off, w))
    return t0 + 2 * dur + hold


def generate(kind: PersonKind, rng: np.random.Generator, duration: float, dt: float,
             track_id: int = 1, workspace: FloatArray | None = None) -> PersonMotion:
    """Draw one person's motion of a kind over [0, duration] [s] sampled every dt [s].

    workspace: (k, 3) points the arm works at (reach targets), default the pick/place area.
    """
    if kind not in PERSON_KINDS:
        raise ConfigError(f"unknown person kind {kind!r}; accepted: {PERSON_KINDS}")
    t: FloatArray = np.arange(int(round(duration / dt)) + 1, dtype=np.float64) * dt
    ws = (np.array([[0.5, -0.3, TABLE_Z + 0.12], [0.5, 0.3, TABLE_Z + 0.12]])
          if workspace is None else workspace)
    moves: list[Move] = []
    face_table = math.pi  # facing −x, towards the arm
    if kind == "recorded":
        seq = recorded_sequence()
        # Forwards then backwards with a cosine time warp, so playback slows to rest at each
        # turn instead of reversing instantly; slowed by RECORDED_PLAYBACK_RATE (module note).
        last = seq.shape[0] - 1
        sweep = last / (RECORDING_FPS * RECORDED_PLAYBACK_RATE) * math.pi / 2  # one pass [s]
        pad = max(1, int(round(SMOOTH_S / dt)))
        t_ext = np.arange(-pad, t.shape[0] + pad) * dt
        u = (t_ext + rng.uniform(0.0, 2 * sweep)) * (math.pi / sweep)
        idx = last * (1.0 - np.cos(u)) / 2.0
        lo = np.floor(idx).astype(int).clip(0, last - 1)
        frac = (idx - lo)[:, None, None]
        body = (1 - frac) * seq[lo] + frac * seq[lo + 1]
        body = _smooth(body, pad)[pad:-pad]
        start = np.array([rng.uniform(1.4, 2.2), rng.uniform(-1.5, 1.5)])
        base = _placed(body, start, face_table + rng.uniform(-0.3, 0.3))
        # Carried around the cell: to a spot near the table edge and away again.
        near = np.array([rng.uniform(TABLE_FAR_X + 0.15, TABLE_FAR_X + 0.45),
                         rng.uniform(-0.5, 0.5)])
        t1 = _walk(moves, rng.uniform(0.5, 2.0), start, near, rng.uniform(0.5, 1.2))
        _walk(moves, t1 + rng.uniform(1.0, 3.0), near,
              np.array([rng.uniform(1.6, 2.5), rng.uniform(-1.5, 1.5)]), rng.uniform(0.5, 1.2))
        kp, vel = compose(base, moves, t)
        # The recording's own motion (balancing) adds velocity: differentiate the playback.
        vel += np.gradient(base, dt, axis=0)
        return PersonMotion(dt, kp, vel, track_id, kind)
    pose = rest_pose()
    if kind == "walker":
        side = rng.choice([-1.0, 1.0])
        x = rng.uniform(TABLE_FAR_X + 0.05, TABLE_FAR_X + 0.8)
        start = np.array([x, side * rng.uniform(2.5, 3.5)])
        end = np.array([x + rng.uniform(-0.2, 0.2), -side * rng.uniform(2.5, 3.5)])
        base = _placed(pose, start, face_table)[None]
        _walk(moves, rng.uniform(0.0, 2.0), start, end, rng.uniform(0.5, 2.0))
        kp, vel = compose(base, moves, t)
        return PersonMotion(dt, kp, vel, track_id, kind)
    if kind == "worker":
        # Beside the arm, facing the table's long side, hands busy at the table edge.
        side = rng.choice([-1.0, 1.0])
        spot = np.array([rng.uniform(0.1, 0.7), side * rng.uniform(0.85, 1.05)])
        yaw = -side * math.pi / 2  # facing the table (towards y = 0)
        base = _placed(pose, spot, yaw)[None]
        forward = np.array([0.0, -side, 0.0])
        t0 = rng.uniform(0.0, 1.0)
        while t0 < duration:
            right = bool(rng.integers(2))
            wrist = base[0, R_WRI if right else L_WRI]
            target = wrist + forward * rng.uniform(0.1, 0.25) + np.array(
                [rng.uniform(-0.1, 0.1), 0.0, rng.uniform(0.0, 0.1)])
            t0 = _reach(moves, t0, wrist, target, rng.uniform(0.2, 0.5), right,
                        rng.uniform(0.3, 1.5)) + rng.uniform(0.2, 1.0)
        kp, vel = compose(base, moves, t)
        return PersonMotion(dt, kp, vel, track_id, kind)
    # reacher / leaner: walk up to the far table edge, work into the cell, step back, leave.
    start = np.array([rng.uniform(2.2, 3.2), rng.uniform(-1.5, 1.5)])
    stand = np.array([rng.uniform(TABLE_FAR_X + 0.05, TABLE_FAR_X + 0.3), rng.uniform(-0.4, 0.4)])
    base = _placed(pose, start, face_table)[None]
    forward = np.array([-1.0, 0.0, 0.0])
    t_at = _walk(moves, rng.uniform(0.0, 1.0), start, stand, rng.uniform(0.5, 2.0))
    shift = np.array([stand[0] - start[0], stand[1] - start[1], 0.0])
    t_now = t_at + rng.uniform(0.1, 0.6)
    for _ in range(int(rng.integers(1, 3))):
        if kind == "reacher" or rng.random() < 0.3:
            right = bool(rng.integers(2))
            wrist = base[0, R_WRI if right else L_WRI] + shift
            target = ws[rng.integers(ws.shape[0])] + rng.uniform([-0.15, -0.15, -0.02],
                                                                 [0.15, 0.15, 0.25])
            t_now = _reach(moves, t_now, wrist, target, rng.uniform(0.5, 2.0), right,
                           rng.uniform(0.2, 1.2))
        else:
            t_now = _lean(moves, t_now, forward, rng.uniform(0.2, 0.4), rng.uniform(0.1, 0.3),
                          rng.uniform(0.3, 1.5))
        t_now += rng.uniform(0.2, 1.0)
    back = stand + np.array([rng.uniform(0.3, 0.6), 0.0])
    t_now = _walk(moves, t_now, stand, back, rng.uniform(0.5, 1.0))
    _walk(moves, t_now + rng.uniform(0.2, 1.0), back,
          np.array([rng.uniform(2.5, 3.5), rng.uniform(-2.0, 2.0)]), rng.uniform(0.5, 2.0))
    kp, vel = compose(base, moves, t)
    return PersonMotion(dt, kp, vel, track_id, kind)
