"""Cross-view association: which 2D person in each view is the same person, before triangulation.

Two costs, both in pixels and both solved as assignment problems (Hungarian, scipy):

- against existing 3D tracks: the reprojection distance between a track's predicted keypoints
  and a detection (keeps identities stable from frame to frame);
- between views, for detections no track explains: the symmetric epipolar distance of the
  keypoints both poses found, averaged over the members of a growing cross-view group, so
  that with three or more views one person is never paired with another.

Gates make "no match" a value: a pair above the gate is never assigned.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from hri.core.errors import InputDataError
from perception.calibration import CameraModel

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
_BIG = 1e9


@dataclass(frozen=True)
class AssociationParams:
    """Gates [px, at the images' own resolution] and the keypoints a cost needs.

    max_epipolar_px: mean symmetric epipolar distance above which two poses are not the same
    person; max_reproj_px: median distance between a track's reprojected keypoints and a
    detection; min_common: keypoints both sides must have for a cost to count.
    """

    max_epipolar_px: float = 12.0
    max_reproj_px: float = 40.0
    min_common: int = 4


@dataclass(frozen=True)
class Observation:
    """One person in one view: keypoints_px (K, 2) distorted pixels (NaN = missing), conf (K,)."""

    keypoints_px: FloatArray
    confidence: FloatArray


@dataclass
class Group:
    """Observations of one person: view index → observation index; track_id when known."""

    members: dict[int, int] = field(default_factory=dict)
    track_id: int | None = None


@dataclass(frozen=True)
class TrackPrediction:
    """A 3D track's predicted keypoints (K, 3) [m, world] and which are valid (K,)."""

    track_id: int
    points: FloatArray
    valid: BoolArray


def _skew(t: FloatArray) -> FloatArray:
    return np.array([[0.0, -t[2], t[1]], [t[2], 0.0, -t[0]], [-t[1], t[0], 0.0]])


def essential(cam_i: CameraModel, cam_j: CameraModel) -> FloatArray:
    """Essential matrix E (3, 3) with x_jᵀ E x_i = 0 for normalised points of views i, j."""
    R = cam_j.R @ cam_i.R.T  # camera i → camera j
    t = cam_j.t - R @ cam_i.t
    return _skew(t) @ R


def epipolar_cost(cam_i: CameraModel, xy_i: FloatArray, c_i: FloatArray,
                  cam_j: CameraModel, xy_j: FloatArray, c_j: FloatArray,
                  min_common: int) -> float:
    """Mean symmetric epipolar distance [px] over keypoints both views found (inf if too few).

    xy_*: undistorted normalised points (K, 2) (NaN = missing); c_*: confidences (K,).
    """
    both = np.all(np.isfinite(xy_i), 1) & np.all(np.isfinite(xy_j), 1) & (c_i > 0) & (c_j > 0)
    if int(both.sum()) < min_common:
        return float("inf")
    E = essential(cam_i, cam_j)
    hi = np.column_stack([xy_i[both], np.ones(int(both.sum()))])
    hj = np.column_stack([xy_j[both], np.ones(int(both.sum()))])
    line_j = hi @ E.T  # epipolar lines in view j
    line_i = hj @ E  # in view i
    alg = np.abs(np.sum(hj * line_j, axis=1))
    d_j = alg / np.hypot(line_j[:, 0], line_j[:, 1]) * cam_j.K[0, 0]
    d_i = alg / np.hypot(line_i[:, 0], line_i[:, 1]) * cam_i.K[0, 0]
    return float(np.mean(0.5 * (d_i + d_j)))


def reprojection_cost(cam: CameraModel, pred: TrackPrediction, obs: Observation,
                      min_common: int) -> float:
    """Median pixel distance between a track's projected keypoints and an observation."""
    uv = cam.project(pred.points)
    ok = pred.valid & np.all(np.isfinite(uv), 1) & np.all(np.isfinite(obs.keypoints_px), 1) \
        & (obs.confidence > 0)
    if int(ok.sum()) < min_common:
        return float("inf")
    return float(np.median(np.linalg.norm(uv[ok] - obs.keypoints_px[ok], axis=1)))


# COCO-18 left/right partners by limb: the network's most common mistake in side and back
# views is to swap a whole limb's labels (legs crossing, arms in front of the body).
LEFT_RIGHT_LIMBS: tuple[tuple[tuple[int, int], ...], ...] = (
    ((2, 5), (3, 6), (4, 7)),  # shoulders, elbows, wrists
    ((8, 11), (9, 12), (10, 13)),  # hips, knees, ankles
    ((14, 15), (16, 17)),  # eyes, ears
)


def fix_left_right(cam: CameraModel, pred: TrackPrediction, obs: Observation,
                   ratio: float = 0.5) -> Observation:
    """Swap a limb's left/right labels in obs where the swap fits the track much better.

    For each limb (arms, legs, face), the summed pixel distance between the observation and
    the track's projected keypoints is compared with the labels as detected and swapped; the
    swap is taken when it costs less than ratio × the original.
    """
    uv = cam.project(pred.points)
    uv[~pred.valid] = np.nan
    kp = obs.keypoints_px.copy()
    conf = obs.confidence.copy()
    for limb in LEFT_RIGHT_LIMBS:
        a = [i for i, _ in limb]
        b = [j for _, j in limb]
        same = np.concatenate([np.linalg.norm(kp[a] - uv[a], axis=1),
                               np.linalg.norm(kp[b] - uv[b], axis=1)])
        swap = np.concatenate([np.linalg.norm(kp[b] - uv[a], axis=1),
                               np.linalg.norm(kp[a] - uv[b], axis=1)])
        ok = np.isfinite(same) & np.isfinite(swap)
        if int(ok.sum()) >= 2 and swap[ok].sum() < ratio * same[ok].sum():
            kp[a + b] = kp[b + a]
            conf[a + b] = conf[b + a]
    return Observation(kp, conf)


def merge_fragments(cam: CameraModel, pred: TrackPrediction, obs: Observation,
                    others: Sequence[Observation], gate_px: float) -> Observation:
    """Fill the parts obs lacks from other detections of the same view that fit the track.

    The network sometimes splits one person into two partial "people" (upper body and legs
    apart); each fragment alone has too few keypoints to triangulate. A part missing from obs
    is taken from another detection when that part lies within gate_px [px] of the track's
    predicted part (projected into cam); the first fitting detection wins.
    """
    uv = cam.project(pred.points)
    uv[~pred.valid] = np.nan
    kp = obs.keypoints_px.copy()
    conf = obs.confidence.copy()
    for other in others:
        have = np.all(np.isfinite(kp), axis=1) & (conf > 0)
        d = np.linalg.norm(other.keypoints_px - uv, axis=1)
        take = ~have & (other.confidence > 0) & np.isfinite(d) & (d <= gate_px)
        kp[take] = other.keypoints_px[take]
        conf[take] = other.confidence[take]
    return Observation(kp, conf)


def _assign(cost: FloatArray, gate: float) -> list[tuple[int, int]]:
    if cost.size == 0:
        return []
    c = np.where(np.isfinite(cost) & (cost <= gate), cost, _BIG)
    rows, cols = linear_sum_assignment(c)
    return [(int(r), int(k)) for r, k in zip(rows, cols, strict=True) if c[r, k] < _BIG]


def associate(cameras: Sequence[CameraModel], observations: Sequence[Sequence[Observation]],
              predictions: Sequence[TrackPrediction] = (),
              params: AssociationParams | None = None) -> list[Group]:
    """Group the observations of every view into people.

    observations[v]: the people detected in view v (cameras[v]); predictions: the 3D tracks
    expected in this frame. Returns groups; a group holds at most one observation per view.
    Groups of tracks come first (in prediction order), then new groups.
    """
    prm = params if params is not None else AssociationParams()
    if len(observations) != len(cameras):
        raise InputDataError(f"{len(observations)} views of observations for {len(cameras)} "
                             "cameras; accepted: one list per camera")
    taken = [np.zeros(len(obs), dtype=bool) for obs in observations]
    groups: list[Group] = [Group(track_id=p.track_id) for p in predictions]
    for v, (cam, obs) in enumerate(zip(cameras, observations, strict=True)):
        if not predictions or not obs:
            continue
        cost = np.array([[reprojection_cost(cam, p, o, prm.min_common) for o in obs]
                         for p in predictions])
        for r, k in _assign(cost, prm.max_reproj_px):
            groups[r].members[v] = k
            taken[v][k] = True

    xy = [[cam.undistort_points(o.keypoints_px) for o in obs]
          for cam, obs in zip(cameras, observations, strict=True)]
    new: list[Group] = []
    for v, obs in enumerate(observations):
        free = [k for k in range(len(obs)) if not taken[v][k]]
        if not free:
            continue
        if new:
            cost = np.full((len(new), len(free)), np.inf)
            for g, grp in enumerate(new):
                for c, k in enumerate(free):
                    costs = [epipolar_cost(cameras[u], xy[u][m], observations[u][m].confidence,
                                           cameras[v], xy[v][k], obs[k].confidence,
                                           prm.min_common) for u, m in grp.members.items()]
                    cost[g, c] = float(np.mean(costs))
            pairs = _assign(cost, prm.max_epipolar_px)
        else:
            pairs = []
        matched = set()
        for g, c in pairs:
            new[g].members[v] = free[c]
            matched.add(c)
        new.extend(Group(members={v: free[c]}) for c in range(len(free)) if c not in matched)
    return [g for g in groups if g.members or g.track_id is not None] + new
