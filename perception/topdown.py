"""The top-down keypoint stage's bookkeeping: which box tracks get a crop, and on which worker.

Per view, the OpenPose-style network finds people (full-image passes) and KCF carries their
boxes between passes (`perception.tracking`); a person that cross-view association tied to a
3D track (or to another view) in the previous frame gets a square crop of its box through the
top-down network (`perception.pose.movenet`) in every view, and the crop's keypoints become
that view's observation of the person. Boxes seen in one view only are left to the finder
and KCF: they cannot be triangulated, so a crop would buy nothing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from perception.association import Group
from perception.tracking import Box, BoxTrack

JobKind = Literal["pose", "crop"]
# Relative cost of a job, for balancing the workers: a full-image pass of the finder at
# 208x368 costs about twice a 256x256 crop (`hri bench pose`).
JOB_COST: Mapping[JobKind, float] = {"pose": 2.0, "crop": 1.0}


@dataclass(frozen=True)
class CropJob:
    """One crop: view, box track id, and the box [px] its keypoints span (x0, y0, x1, y1)."""

    view: str
    track_id: int
    box: Box


def keypoint_extent(track: BoxTrack) -> Box | None:
    """Return the box (x0, y0, x1, y1) [px] of a track's found keypoints (None if < 2)."""
    ok = (track.confidence > 0) & np.all(np.isfinite(track.keypoints_px), axis=1)
    if int(ok.sum()) < 2:
        return None
    pts = track.keypoints_px[ok]
    return (float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()),
            float(pts[:, 1].max()))


def crop_jobs(views: Sequence[str], tracks: Mapping[str, Sequence[BoxTrack]],
              targets: Mapping[str, set[int]]) -> list[CropJob]:
    """List this frame's crops: every target box track still alive with a keypoint box."""
    jobs = []
    for view in views:
        for track in tracks[view]:
            box = keypoint_extent(track) if track.track_id in targets.get(view, set()) else None
            if box is not None:
                jobs.append(CropJob(view, track.track_id, box))
    return jobs


def crop_targets(views: Sequence[str], groups: Sequence[Group],
                 observed_ids: Sequence[Sequence[int]]) -> dict[str, set[int]]:
    """Box tracks to crop next frame: members of groups with a 3D track or two views.

    observed_ids[v][j]: the box track id behind observation j of view v.
    """
    targets: dict[str, set[int]] = {v: set() for v in views}
    for group in groups:
        if group.track_id is None and len(group.members) < 2:
            continue
        for v, j in group.members.items():
            targets[views[v]].add(observed_ids[v][j])
    return targets


def balance(costs: Sequence[float], workers: int) -> list[list[int]]:
    """Job indices per worker, longest first onto the least loaded one (LPT scheduling)."""
    shares: list[list[int]] = [[] for _ in range(max(1, workers))]
    load = [0.0] * len(shares)
    for i in sorted(range(len(costs)), key=lambda i: -costs[i]):
        k = int(np.argmin(load))
        shares[k].append(i)
        load[k] += costs[i]
    return [sorted(s) for s in shares]
