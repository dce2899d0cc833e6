"""Skeleton3D → body-region capsules (hitboxes) with uncertainty, velocity and swept prediction.

A person becomes 20 capsules (a sphere is a capsule with equal endpoints), each tagged with a
`BodyRegion`. Radii are anthropometric (configuration, `BodyDimensions`), inflated by
k·sqrt(largest eigenvalue of the keypoint covariance).

Missing keypoints are handled conservatively, never dropped: a missing keypoint is known to lie
within the summed maximum bone lengths of the nearest valid keypoint along the body's kinematic
graph, so its hitbox endpoint is put on that keypoint and the radius grows by that path length
(the true segment then lies inside the capsule: every point of it is within
max(inflation_a, inflation_b) of the capsule's axis, by convexity). Such hitboxes count as
*unmeasured*: the safety rules give them the ISO 13855 worst-case human speed.

A keypoint the pipeline loses for a moment need not fall back to that at once: `KeypointHold`
carries its last measurement forward under the same human-motion bounds the rules assume
(module `KeypointHold` docstring), and `HitboxModel.from_skeleton` takes the held keypoints'
extra speed uncertainty and which of them are held by position only.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError
from hri.core.messages import (
    N_KEYPOINTS,
    SPEED_BOUND_RTOL,
    BodyRegion,
    Hitbox,
    HitboxSet,
    Skeleton3D,
    SkeletonSet,
    implied_speed_bound,
)
from hri.core.skeleton import (
    L_HAND_TIP,
    MID_EAR,
    MID_HIP,
    MIDPOINTS,
    N_EXTENDED,
    R_HAND_TIP,
    TIPS,
    VIRTUAL_PARENTS,
)
from hri.core.skeleton import CocoPart as P

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

HAND_EXTRAPOLATION = 0.75
"""Hand tip = wrist + 0.75·(wrist − elbow): hand length ≈ 0.7–0.75 of forearm length."""
UNMEASURED_SPEED_BOUND = 2.0
"""Speed bound [m/s] written to messages for unmeasured hitboxes (ISO 13855 near speed)."""


@dataclass(frozen=True)
class BodyDimensions:
    """Anthropometric sizes [m] of one adult (configuration).

    Radii are rounded up from approximately 95th-percentile adult male body dimensions as
    tabulated in DIN 33402-2 and NASA-STD-3000 Vol. I §3 (circumference / 2π for limbs, half
    breadth or depth for head and trunk). Bone lengths are upper bounds (95th percentile plus
    margin) used only to bound where a missing keypoint can be.
    """

    head: float = 0.13        # ear-to-ear capsule: breadth ~0.165, length ~0.205, ear→vertex ~0.13
    face: float = 0.08        # sphere at the nose reaching the chin
    eyes: float = 0.035
    neck: float = 0.07        # neck circumference ~0.42
    trunk_core: float = 0.15  # chest depth ~0.28 (neck → mid-hip axis)
    trunk_side: float = 0.11  # shoulder → hip lines
    shoulders: float = 0.09
    upper_arm: float = 0.06   # upper-arm circumference ~0.35
    forearm: float = 0.05     # forearm circumference ~0.30
    hand: float = 0.055       # hand breadth ~0.097 around the wrist → tip axis
    thigh: float = 0.10       # thigh circumference ~0.64
    lower_leg: float = 0.07   # calf circumference ~0.41
    foot: float = 0.22        # sphere at the ankle: toes up to ~0.22 ahead of it
    bones: tuple[tuple[int, int, float], ...] = field(default=(
        (P.NOSE, P.NECK, 0.30), (P.NOSE, P.R_EYE, 0.06), (P.NOSE, P.L_EYE, 0.06),
        (P.R_EYE, P.L_EYE, 0.09), (P.R_EYE, P.R_EAR, 0.12), (P.L_EYE, P.L_EAR, 0.12),
        (P.R_EAR, P.L_EAR, 0.18), (P.NOSE, P.R_EAR, 0.15), (P.NOSE, P.L_EAR, 0.15),
        (P.NECK, P.R_EAR, 0.25), (P.NECK, P.L_EAR, 0.25), (P.NECK, P.R_SHOULDER, 0.26),
        (P.NECK, P.L_SHOULDER, 0.26), (P.R_SHOULDER, P.L_SHOULDER, 0.48),
        (P.R_SHOULDER, P.R_ELBOW, 0.40), (P.R_ELBOW, P.R_WRIST, 0.33),
        (P.L_SHOULDER, P.L_ELBOW, 0.40), (P.L_ELBOW, P.L_WRIST, 0.33),
        (P.NECK, P.R_HIP, 0.65), (P.NECK, P.L_HIP, 0.65), (P.R_SHOULDER, P.R_HIP, 0.65),
        (P.L_SHOULDER, P.L_HIP, 0.65), (P.R_HIP, P.L_HIP, 0.32), (P.R_HIP, P.R_KNEE, 0.55),
        (P.R_KNEE, P.R_ANKLE, 0.53), (P.L_HIP, P.L_KNEE, 0.55), (P.L_KNEE, P.L_ANKLE, 0.53),
        (MID_HIP, P.R_HIP, 0.16), (MID_HIP, P.L_HIP, 0.16), (MID_EAR, P.R_EAR, 0.09),
        (MID_EAR, P.L_EAR, 0.09), (R_HAND_TIP, P.R_WRIST, 0.25), (L_HAND_TIP, P.L_WRIST, 0.25),
    ))

    def __post_init__(self) -> None:
        for name in ("head", "face", "eyes", "neck", "trunk_core", "trunk_side", "shoulders",
                     "upper_arm", "forearm", "hand", "thigh", "lower_leg", "foot"):
            value = getattr(self, name)
            if not value > 0.0:
                raise ConfigError(f"body dimension {name!r} must be > 0 m, got {value}")
        for a, b, length in self.bones:
            if not (0 <= a < N_EXTENDED and 0 <= b < N_EXTENDED and length > 0.0):
                raise ConfigError(f"bone ({a}, {b}, {length}) needs keypoint indices in "
                                  f"[0, {N_EXTENDED}) and a positive length")


# (endpoint a, endpoint b, region, BodyDimensions attribute for the radius); 20 hitboxes.
LAYOUT: tuple[tuple[int, int, BodyRegion, str], ...] = (
    (P.R_EAR, P.L_EAR, BodyRegion.HEAD, "head"),
    (P.NOSE, P.NOSE, BodyRegion.FACE, "face"),
    (P.R_EYE, P.L_EYE, BodyRegion.EYES, "eyes"),
    (P.NECK, MID_EAR, BodyRegion.NECK, "neck"),
    (P.NECK, MID_HIP, BodyRegion.TORSO, "trunk_core"),
    (P.R_SHOULDER, P.R_HIP, BodyRegion.TORSO, "trunk_side"),
    (P.L_SHOULDER, P.L_HIP, BodyRegion.TORSO, "trunk_side"),
    (P.R_SHOULDER, P.L_SHOULDER, BodyRegion.TORSO, "shoulders"),
    (P.R_SHOULDER, P.R_ELBOW, BodyRegion.UPPER_ARM, "upper_arm"),
    (P.L_SHOULDER, P.L_ELBOW, BodyRegion.UPPER_ARM, "upper_arm"),
    (P.R_ELBOW, P.R_WRIST, BodyRegion.FOREARM, "forearm"),
    (P.L_ELBOW, P.L_WRIST, BodyRegion.FOREARM, "forearm"),
    (P.R_WRIST, R_HAND_TIP, BodyRegion.HAND, "hand"),
    (P.L_WRIST, L_HAND_TIP, BodyRegion.HAND, "hand"),
    (P.R_HIP, P.R_KNEE, BodyRegion.THIGH, "thigh"),
    (P.L_HIP, P.L_KNEE, BodyRegion.THIGH, "thigh"),
    (P.R_KNEE, P.R_ANKLE, BodyRegion.LOWER_LEG, "lower_leg"),
    (P.L_KNEE, P.L_ANKLE, BodyRegion.LOWER_LEG, "lower_leg"),
    (P.R_ANKLE, P.R_ANKLE, BodyRegion.FOOT, "foot"),
    (P.L_ANKLE, P.L_ANKLE, BodyRegion.FOOT, "foot"),
)


def graph_distances(bones: tuple[tuple[int, int, float], ...]) -> FloatArray:
    """All-pairs shortest path lengths (N_EXTENDED, N_EXTENDED) [m] over the bone graph."""
    dist = np.full((N_EXTENDED, N_EXTENDED), np.inf)
    np.fill_diagonal(dist, 0.0)
    for a, b, length in bones:
        dist[a, b] = dist[b, a] = min(dist[a, b], length)
    for k in range(N_EXTENDED):  # Floyd–Warshall
        dist = np.minimum(dist, dist[:, k:k + 1] + dist[k:k + 1, :])
    return dist


@dataclass(frozen=True, eq=False)
class HitboxArrays:
    """Hitboxes as arrays for vectorised safety maths (the in-process form of `HitboxSet`).

    p0, p1: capsule axis endpoints (H, 3) [m, world]; radius (H,) [m] (body + uncertainty);
    region (H,) `BodyRegion` values; v0, v1: endpoint velocities (H, 3) [m/s];
    speed_sigma (H,): k·sigma bound on the velocity error, added to any closing speed [m/s];
    measured (H,): False → the ISO 13855 worst-case speed applies; track_id (H,);
    stamp_s: perception stamp [s] of the data they come from.
    """

    p0: FloatArray
    p1: FloatArray
    radius: FloatArray
    region: IntArray
    v0: FloatArray
    v1: FloatArray
    speed_sigma: FloatArray
    measured: BoolArray
    track_id: IntArray
    stamp_s: float

    def __post_init__(self) -> None:
        n = np.asarray(self.radius).shape[0] if np.ndim(self.radius) == 1 else -1
        for name, shape in (("p0", (n, 3)), ("p1", (n, 3)), ("radius", (n,)), ("region", (n,)),
                            ("v0", (n, 3)), ("v1", (n, 3)), ("speed_sigma", (n,)),
                            ("measured", (n,)), ("track_id", (n,))):
            if np.shape(getattr(self, name)) != shape:
                raise ConfigError(f"hitbox array {name} has shape {np.shape(getattr(self, name))}"
                                  f", expected {shape}")

    def __len__(self) -> int:
        return int(self.radius.shape[0])

    @staticmethod
    def empty(stamp_s: float = 0.0) -> HitboxArrays:
        """No hitboxes."""
        z3 = np.zeros((0, 3))
        z = np.zeros(0)
        return HitboxArrays(p0=z3, p1=z3, radius=z, region=np.zeros(0, np.int64), v0=z3, v1=z3,
                            speed_sigma=z, measured=np.zeros(0, bool),
                            track_id=np.zeros(0, np.int64), stamp_s=stamp_s)

    @staticmethod
    def concat(parts: list[HitboxArrays], stamp_s: float | None = None) -> HitboxArrays:
        """Join hitbox sets; the stamp is the oldest of the parts unless given."""
        if not parts:
            return HitboxArrays.empty(0.0 if stamp_s is None else stamp_s)
        stamp = min(p.stamp_s for p in parts) if stamp_s is None else stamp_s
        return HitboxArrays(
            p0=np.concatenate([p.p0 for p in parts]), p1=np.concatenate([p.p1 for p in parts]),
            radius=np.concatenate([p.radius for p in parts]),
            region=np.concatenate([p.region for p in parts]),
            v0=np.concatenate([p.v0 for p in parts]), v1=np.concatenate([p.v1 for p in parts]),
            speed_sigma=np.concatenate([p.speed_sigma for p in parts]),
            measured=np.concatenate([p.measured for p in parts]),
            track_id=np.concatenate([p.track_id for p in parts]), stamp_s=stamp)

    def speed_bound(self) -> FloatArray:
        """Largest speed [m/s] of any capsule point now (measured) or the ISO bound, (H,)."""
        measured = np.maximum(np.linalg.norm(self.v0, axis=1),
                              np.linalg.norm(self.v1, axis=1)) + self.speed_sigma
        bound: FloatArray = np.where(self.measured, measured,
                                     np.maximum(measured, UNMEASURED_SPEED_BOUND))
        return bound

    def to_message(self, seq: int = 0, frame_id: str = "world") -> HitboxSet:
        """Return the wire form, direction included (v0, v1, speed_sigma, measured).

        speed_bound carries `speed_bound()` for receivers that use no direction;
        `from_message` of the result gives the same arrays, hence the same speed decisions.
        """
        bound = self.speed_bound()
        boxes = tuple(
            Hitbox(p0=self.p0[i], p1=self.p1[i], radius=float(self.radius[i]),
                   region=BodyRegion(int(self.region[i])), speed_bound=float(bound[i]),
                   track_id=int(self.track_id[i]), v0=self.v0[i], v1=self.v1[i],
                   speed_sigma=float(self.speed_sigma[i]), measured=bool(self.measured[i]))
            for i in range(len(self)))
        return HitboxSet(stamp_s=self.stamp_s, hitboxes=boxes, seq=seq, frame_id=frame_id)

    @staticmethod
    def from_message(msg: HitboxSet) -> HitboxArrays:
        """Arrays from the wire form, direction-aware where the message carries direction.

        A hitbox whose speed_bound exceeds what its direction fields imply (max(|v0|, |v1|) +
        speed_sigma, at least the ISO speed when unmeasured) comes from a sender that bounds
        speed without direction: it is read conservatively as zero velocity with
        speed_sigma = speed_bound, measured (an isotropic closing-speed bound).
        """
        h = msg.hitboxes
        if not h:
            return HitboxArrays.empty(msg.stamp_s)
        v0 = np.array([b.v0 for b in h])
        v1 = np.array([b.v1 for b in h])
        sigma = np.array([b.speed_sigma for b in h])
        measured = np.array([b.measured for b in h], dtype=bool)
        bound = np.array([b.speed_bound for b in h])
        implied = implied_speed_bound(v0, v1, sigma)
        implied = np.where(measured, implied, np.maximum(implied, UNMEASURED_SPEED_BOUND))
        iso = bound > implied * (1.0 + SPEED_BOUND_RTOL) + SPEED_BOUND_RTOL
        return HitboxArrays(
            p0=np.array([b.p0 for b in h]), p1=np.array([b.p1 for b in h]),
            radius=np.array([b.radius for b in h]),
            region=np.array([int(b.region) for b in h], dtype=np.int64),
            v0=np.where(iso[:, None], 0.0, v0), v1=np.where(iso[:, None], 0.0, v1),
            speed_sigma=np.where(iso, bound, sigma), measured=measured | iso,
            track_id=np.array([b.track_id for b in h], dtype=np.int64), stamp_s=msg.stamp_s)

    def swept(self, horizon_s: float, accel: FloatArray | float) -> HitboxArrays:
        """Capsules covering every position within horizon_s [s] (direction-aware sweep).

        An endpoint at p with velocity v, error bound sigma and acceleration bound a stays
        within |v|·h/2 + sigma·h + a·h²/2 of p + v·h/2 for every t in [0, h]; the capsule moves
        its endpoints there and grows by the larger endpoint bound. Unmeasured hitboxes grow
        by the ISO speed times h. accel: (H,) or scalar [m/s²].
        """
        h = float(horizon_s)
        if h < 0.0:
            raise ConfigError(f"sweep horizon must be >= 0 s, got {h}")
        a = np.broadcast_to(np.asarray(accel, dtype=np.float64), self.radius.shape)
        s0 = np.linalg.norm(self.v0, axis=1)
        s1 = np.linalg.norm(self.v1, axis=1)
        grow = np.maximum(s0, s1) * h / 2 + self.speed_sigma * h + a * h * h / 2
        grow = np.where(self.measured, grow,
                        np.maximum(grow, UNMEASURED_SPEED_BOUND * h + self.speed_sigma * h))
        shift = self.measured[:, None] * h / 2
        return HitboxArrays(p0=self.p0 + self.v0 * shift, p1=self.p1 + self.v1 * shift,
                            radius=self.radius + grow, region=self.region.copy(),
                            v0=self.v0.copy(), v1=self.v1.copy(),
                            speed_sigma=self.speed_sigma.copy(), measured=self.measured.copy(),
                            track_id=self.track_id.copy(), stamp_s=self.stamp_s)


@dataclass(frozen=True)
class HitboxModel:
    """How skeletons become hitboxes.

    dims: body sizes; k_sigma: how many standard deviations the radius and speed bounds
    cover; velocity_sigma: standard deviation [m/s] of every keypoint's velocity estimate when
    the skeleton carries no ``velocity_covariance``. With one, each keypoint's own std (sqrt of
    the largest eigenvalue) is used and carried to the virtual points as their velocities are
    formed (mid points: the larger; hand tips: (1 + e)·wrist + e·elbow).
    """

    dims: BodyDimensions = field(default_factory=BodyDimensions)
    k_sigma: float = 3.0
    velocity_sigma: float = 0.1
    _dist: FloatArray = field(init=False, repr=False, compare=False)
    _ia: IntArray = field(init=False, repr=False, compare=False)
    _ib: IntArray = field(init=False, repr=False, compare=False)
    _regions: IntArray = field(init=False, repr=False, compare=False)
    _radii: FloatArray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not self.k_sigma > 0.0:
            raise ConfigError(f"k_sigma must be > 0, got {self.k_sigma}")
        if not self.velocity_sigma >= 0.0:
            raise ConfigError(f"velocity_sigma must be >= 0 m/s, got {self.velocity_sigma}")
        dist = graph_distances(self.dims.bones)
        if not np.all(np.isfinite(dist)):
            raise ConfigError("the bone graph must connect every keypoint")
        object.__setattr__(self, "_dist", dist)
        ia = np.array([a for a, _, _, _ in LAYOUT])
        ib = np.array([b for _, b, _, _ in LAYOUT])
        object.__setattr__(self, "_ia", ia)
        object.__setattr__(self, "_ib", ib)
        object.__setattr__(self, "_regions",
                           np.array([int(r) for _, _, r, _ in LAYOUT], dtype=np.int64))
        object.__setattr__(self, "_radii",
                           np.array([getattr(self.dims, name) for _, _, _, name in LAYOUT]))

    def from_skeleton(self, skeleton: Skeleton3D, held_speed_sigma: FloatArray | None = None,
                      position_only: BoolArray | None = None) -> HitboxArrays:
        """Return the 20 hitboxes of one person, or none when no keypoint is valid.

        held_speed_sigma: (18,) extra bound [m/s] on each keypoint's velocity error (a held
        keypoint's, `KeypointHold`; 0 for measured ones), added to its hitboxes' speed_sigma;
        position_only: (18,) keypoints whose position is bounded but whose velocity is not:
        their hitboxes are unmeasured (ISO speed), like a missing keypoint's, but anchored on
        the keypoint itself where its bound is tighter than the bone-path one.
        """
        p, v, sig, valid, vsig = _extended(skeleton, self.k_sigma, self.velocity_sigma)
        if not valid.any():
            return HitboxArrays.empty(skeleton.stamp_s)
        extra = np.zeros(N_EXTENDED)
        speed_known = valid.copy()
        if held_speed_sigma is not None or position_only is not None:
            e18 = (np.zeros(N_KEYPOINTS) if held_speed_sigma is None
                   else np.asarray(held_speed_sigma, dtype=np.float64))
            pos18 = (np.zeros(N_KEYPOINTS, bool) if position_only is None
                     else np.asarray(position_only, dtype=bool))
            if e18.shape != (N_KEYPOINTS,) or pos18.shape != (N_KEYPOINTS,) or np.any(e18 < 0):
                raise ConfigError(f"held_speed_sigma and position_only must be ({N_KEYPOINTS},)"
                                  f" with speed bounds >= 0 m/s, got {e18.shape} and "
                                  f"{pos18.shape}")
            extra, pos = _extend_held(e18, pos18)
            speed_known = valid & ~pos
        dist = self._dist
        # Each point's anchor: itself if valid, else the valid point minimising path + error.
        cost = np.where(valid[None, :], dist + sig[None, :], np.inf)
        anchor = np.argmin(cost, axis=1)
        grow = cost[np.arange(N_EXTENDED), anchor]
        ia, ib, radii, regions = self._ia, self._ib, self._radii, self._regions
        aa, ab = anchor[ia], anchor[ib]
        n = len(LAYOUT)
        return HitboxArrays(
            p0=p[aa], p1=p[ab], radius=radii + np.maximum(grow[ia], grow[ib]),
            region=regions.copy(), v0=v[aa], v1=v[ab],
            speed_sigma=self.k_sigma * np.maximum(vsig[aa], vsig[ab])
            + np.maximum(extra[aa], extra[ab]),
            measured=speed_known[ia] & speed_known[ib],
            track_id=np.full(n, skeleton.track_id, dtype=np.int64), stamp_s=skeleton.stamp_s)

    def from_skeletons(self, skeletons: tuple[Skeleton3D, ...] | list[Skeleton3D],
                       stamp_s: float) -> HitboxArrays:
        """Return all people's hitboxes; the stamp is the oldest skeleton's (or stamp_s)."""
        parts = [self.from_skeleton(s) for s in skeletons]
        stamps = [s.stamp_s for s in skeletons]
        return HitboxArrays.concat(parts, min([stamp_s, *stamps]))

    def from_skeleton_set(self, msg: SkeletonSet) -> HitboxArrays:
        """Return the hitboxes of every person in one perception message."""
        return self.from_skeletons(msg.skeletons, msg.stamp_s)


def _extended(skeleton: Skeleton3D, k_sigma: float, velocity_sigma: float
              ) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray, FloatArray]:
    """Keypoints, velocities, k·sigma radii, validity, velocity stds, with the virtual points.

    Without a velocity covariance every point's velocity std is velocity_sigma.
    """
    kp = np.asarray(skeleton.keypoints)
    vel = np.asarray(skeleton.velocity)
    valid18 = np.asarray(skeleton.valid)
    # Largest standard deviation of each keypoint's position (symmetrised, clipped at 0).
    cov = np.asarray(skeleton.covariance)
    eig = np.linalg.eigvalsh(0.5 * (cov + np.swapaxes(cov, 1, 2)))
    sig18 = k_sigma * np.sqrt(np.maximum(eig[:, -1], 0.0))
    p = np.zeros((N_EXTENDED, 3))
    v = np.zeros((N_EXTENDED, 3))
    sig = np.zeros(N_EXTENDED)
    valid = np.zeros(N_EXTENDED, dtype=bool)
    p[:N_KEYPOINTS], v[:N_KEYPOINTS] = kp, vel
    sig[:N_KEYPOINTS], valid[:N_KEYPOINTS] = sig18, valid18
    for out, a, b in MIDPOINTS:
        p[out], v[out] = (kp[a] + kp[b]) / 2, (vel[a] + vel[b]) / 2
        sig[out] = max(sig18[a], sig18[b])
        valid[out] = valid18[a] and valid18[b]
    e = HAND_EXTRAPOLATION
    for out, wrist, elbow in TIPS:
        p[out] = kp[wrist] + e * (kp[wrist] - kp[elbow])
        v[out] = vel[wrist] + e * (vel[wrist] - vel[elbow])
        sig[out] = (1 + e) * sig18[wrist] + e * sig18[elbow]
        valid[out] = valid18[wrist] and valid18[elbow]
    vsig = np.full(N_EXTENDED, velocity_sigma)
    if skeleton.velocity_covariance is not None:
        vcov = np.asarray(skeleton.velocity_covariance)
        veig = np.linalg.eigvalsh(0.5 * (vcov + np.swapaxes(vcov, 1, 2)))
        vs18 = np.sqrt(np.maximum(veig[:, -1], 0.0))
        vsig[:N_KEYPOINTS] = vs18
        for out, a, b in MIDPOINTS:
            vsig[out] = max(vs18[a], vs18[b])
        for out, wrist, elbow in TIPS:
            vsig[out] = (1 + e) * vs18[wrist] + e * vs18[elbow]
    return p, v, sig, valid, vsig


def _extend_held(extra18: FloatArray, pos18: BoolArray) -> tuple[FloatArray, BoolArray]:
    """Held speed bounds and position-only flags of the extended points (as `_extended`)."""
    extra = np.zeros(N_EXTENDED)
    pos = np.zeros(N_EXTENDED, dtype=bool)
    extra[:N_KEYPOINTS], pos[:N_KEYPOINTS] = extra18, pos18
    for out, a, b in MIDPOINTS:
        extra[out] = max(extra18[a], extra18[b])
        pos[out] = pos18[a] or pos18[b]
    e = HAND_EXTRAPOLATION
    for out, wrist, elbow in TIPS:
        extra[out] = (1 + e) * extra18[wrist] + e * extra18[elbow]
        pos[out] = pos18[wrist] or pos18[elbow]
    return extra, pos


def keypoint_accels(region_accels: FloatArray) -> FloatArray:
    """Per COCO keypoint (18,) the largest acceleration bound [m/s²] of the regions it bounds.

    region_accels: indexed by `BodyRegion` value (`RegionTable.human_accels`); a keypoint
    counts for every hitbox of `LAYOUT` it is an endpoint of, directly or through a virtual
    point (mid-hip, mid-ear, hand tips).
    """
    parents: dict[int, tuple[int, ...]] = dict(VIRTUAL_PARENTS)
    out = np.zeros(N_KEYPOINTS)
    for a, b, region, _ in LAYOUT:
        for point in (a, b):
            for j in parents.get(point, (point,)):
                out[j] = max(out[j], float(region_accels[int(region)]))
    return out


HOLD_ACCEL_BOUND = 10.0
"""Acceleration bound [m/s²] of a held keypoint: the largest of the region table's
``human_accel_bound_mps2`` (hands, forearms), the bound the rules already assume."""
HOLD_SPEED_BOUND = 2.5
"""Speed bound [m/s] of any body point for a position-only hold: ISO 13855's 2.0 m/s hand
approach speed with 25% margin (the suite's people move at most 2 m/s)."""


@dataclass
class KeypointHold:
    """Carries a keypoint the pipeline lost forward from its last measurement (per track).

    A keypoint measured at stamp t' at p' with bound b' (k·σ) and velocity v' (error ≤ s_v)
    and missing at t = t' + τ is, for a body point accelerating at most `accel` (per keypoint:
    `keypoint_accels` of the region table, the bound the rules assume),
    - within b' + s_v·τ + accel·τ²/2 of p' + v'·τ, moving at v' within s_v + accel·τ
      (a *measured hold*, while τ ≤ measured_hold_s and |v'| + s_v + accel·τ ≤ the ISO speed
      an unmeasured hitbox gets, `UNMEASURED_SPEED_BOUND`: the rules let a measured person
      accelerate only up to max(ISO speed, measured speed), so the hold is then never looser
      than falling back to unmeasured), else
    - within b' + speed_bound·τ of p' (a *position-only hold*, while τ ≤ position_hold_s:
      the hitbox is unmeasured, ISO speed, but not inflated by the whole bone path when the
      hold is tighter; `HitboxModel.from_skeleton` takes the smaller of the two bounds).
    Feed every frame the controller receives, in stamp order (`apply`; one hold may serve all
    tracks of a stream); a frame older than the last one fed is refused; tracks unseen for
    longer than position_hold_s are forgotten. velocity_bound: s_v, the bound on a measured
    keypoint's velocity error [m/s] (`HitboxModel.k_sigma · velocity_sigma`) for skeletons
    without a ``velocity_covariance``; with one, each keypoint's s_v is k · its velocity std at
    its last measurement (and the held keypoint keeps that velocity covariance).
    """

    velocity_bound: float
    k_sigma: float
    accel: float | FloatArray = HOLD_ACCEL_BOUND
    speed_bound: float = HOLD_SPEED_BOUND
    measured_hold_s: float = 0.2
    position_hold_s: float = 0.5
    _seen: dict[int, tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]] = field(
        default_factory=dict, repr=False)
    _stamp: float = field(default=-np.inf, repr=False)
    _accel: FloatArray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        acc = np.broadcast_to(np.asarray(self.accel, dtype=np.float64), (N_KEYPOINTS,))
        if not np.all(acc >= 0.0):
            raise ConfigError(f"keypoint hold accel must be >= 0 m/s² (one or {N_KEYPOINTS}), "
                              f"got {self.accel}")
        self._accel = acc.copy()
        for name in ("velocity_bound", "speed_bound", "measured_hold_s", "position_hold_s"):
            if not getattr(self, name) >= 0.0:
                raise ConfigError(f"keypoint hold {name} must be >= 0, got "
                                  f"{getattr(self, name)}")
        if not self.k_sigma > 0.0:
            raise ConfigError(f"keypoint hold k_sigma must be > 0, got {self.k_sigma}")

    @property
    def tracks(self) -> tuple[int, ...]:
        """Track ids the hold remembers."""
        return tuple(self._seen)

    def apply(self, skeleton: Skeleton3D) -> tuple[Skeleton3D, FloatArray, BoolArray]:
        """Return the skeleton with held keypoints filled in, their extra speed σ, position-only.

        Arrays (18,) [m/s] and bool, the `HitboxModel.from_skeleton` arguments; held keypoints
        become valid with covariance (bound/k)²·I, their velocity v' (measured hold) or 0.
        """
        t = float(skeleton.stamp_s)
        if t < self._stamp:
            raise ConfigError(f"keypoint hold fed stamp {t} s after {self._stamp} s: frames "
                              f"must come in stamp order")
        self._stamp = t
        kp = np.asarray(skeleton.keypoints, dtype=np.float64)
        vel = np.asarray(skeleton.velocity, dtype=np.float64)
        valid = np.asarray(skeleton.valid, dtype=bool)
        cov = np.asarray(skeleton.covariance, dtype=np.float64)
        eig = np.linalg.eigvalsh(0.5 * (cov + np.swapaxes(cov, 1, 2)))[:, -1]
        bound = self.k_sigma * np.sqrt(np.maximum(eig, 0.0))
        vcov = skeleton.velocity_covariance
        if vcov is None:
            s_v = np.full(N_KEYPOINTS, self.velocity_bound)
        else:
            veig = np.linalg.eigvalsh(0.5 * (vcov + np.swapaxes(vcov, 1, 2)))[:, -1]
            s_v = self.k_sigma * np.sqrt(np.maximum(veig, 0.0))
        prev = self._seen.get(skeleton.track_id)
        if prev is None:
            prev = (np.full(N_KEYPOINTS, -np.inf), np.zeros((N_KEYPOINTS, 3)),
                    np.zeros((N_KEYPOINTS, 3)), np.zeros(N_KEYPOINTS), np.zeros(N_KEYPOINTS))
        stamp0, p0, v0, b0, sv0 = (x.copy() for x in prev)
        stamp0[valid], p0[valid], v0[valid], b0[valid] = t, kp[valid], vel[valid], bound[valid]
        sv0[valid] = s_v[valid]
        self._seen[skeleton.track_id] = (stamp0, p0, v0, b0, sv0)
        # Tracks unseen for longer than any hold are never used again: forget them (a
        # long-running pipeline sees many track ids).
        for track in [k for k, v in self._seen.items() if v[0].max() < t - self.position_hold_s]:
            del self._seen[track]
        tau = t - stamp0
        acc = self._accel
        meas = ~valid & (tau <= self.measured_hold_s) & (
            np.linalg.norm(v0, axis=1) + sv0 + acc * tau <= UNMEASURED_SPEED_BOUND)
        pos = ~valid & ~meas & (tau <= self.position_hold_s)
        extra = np.zeros(N_KEYPOINTS)
        if not (meas.any() or pos.any()):
            return skeleton, extra, pos
        tm, tp = tau[meas][:, None], tau[pos]
        kp, vel, bound = kp.copy(), vel.copy(), bound.copy()
        kp[meas] = p0[meas] + v0[meas] * tm
        vel[meas] = v0[meas]
        bound[meas] = (b0[meas] + sv0[meas] * tm[:, 0]
                       + 0.5 * acc[meas] * tm[:, 0] ** 2)
        extra[meas] = acc[meas] * tm[:, 0]
        kp[pos], vel[pos] = p0[pos], 0.0
        bound[pos] = b0[pos] + self.speed_bound * tp
        held = meas | pos
        new_cov = cov.copy()
        new_cov[held] = np.eye(3)[None] * ((bound[held] / self.k_sigma) ** 2)[:, None, None]
        new_vcov = None
        if vcov is not None:
            new_vcov = np.array(vcov, dtype=np.float64)
            new_vcov[held] = np.eye(3)[None] * ((sv0[held] / self.k_sigma) ** 2)[:, None, None]
        filled = dataclasses.replace(skeleton, keypoints=kp, velocity=vel, covariance=new_cov,
                                     velocity_covariance=new_vcov, valid=valid | held)
        return filled, extra, pos
