"""How many people a run's perception tracked: the `people` block of the replay/demo summary.

Counted per perception frame from the published skeleton sets (play time, deterministic).
Where the recording has a reference skeleton, the track nearest to it in each frame is the
subject, and a change of that track's id is an ID switch (as `hri eval perception` counts
them).
"""

from __future__ import annotations

import collections
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.messages import Skeleton3D

FloatArray = NDArray[np.float64]

SUBJECT_MATCH_M = 0.3
"""A track is the reference subject when its median keypoint distance is within this [m]."""


@dataclass
class PeopleTally:
    """Per-frame people counts, frames per track id and the subject's track ids (mutable)."""

    per_frame: list[int] = field(default_factory=list)
    track_frames: collections.Counter[int] = field(default_factory=collections.Counter)
    subject_ids: list[int] = field(default_factory=list)
    reference_frames: int = 0

    def add(self, skeletons: Sequence[Skeleton3D], reference: FloatArray | None = None,
            reference_valid: NDArray[np.bool_] | None = None) -> None:
        """Count one perception frame; reference: the true person's keypoints (18, 3) [m]."""
        self.per_frame.append(len(skeletons))
        self.track_frames.update(s.track_id for s in skeletons)
        if reference is None or reference_valid is None:
            return
        self.reference_frames += 1
        best, best_d = None, SUBJECT_MATCH_M
        for s in skeletons:
            both = s.valid & reference_valid
            if not both.any():
                continue
            d = float(np.median(np.linalg.norm(s.keypoints[both] - reference[both], axis=1)))
            if d <= best_d:
                best, best_d = s.track_id, d
        if best is not None:
            self.subject_ids.append(best)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: tracks_started, max_simultaneous, per_frame_median, track_frames (+ ids)."""
        out: dict[str, Any] = {
            "tracks_started": len(self.track_frames),
            "max_simultaneous": max(self.per_frame, default=0),
            "per_frame_median": float(np.median(self.per_frame)) if self.per_frame else 0.0,
            "track_frames": {str(k): v for k, v in sorted(self.track_frames.items())},
            "frames": len(self.per_frame),
        }
        if self.reference_frames:
            ids = self.subject_ids
            out["id_switches"] = sum(a != b for a, b in zip(ids, ids[1:], strict=False))
            out["subject_found_frames"] = len(ids)
            out["subject_track_ids"] = sorted(set(ids))
        return out

    @staticmethod
    def text(people: dict[str, Any]) -> str:
        """One summary line for a `people` block."""
        frames = people["track_frames"]
        longest = sorted(frames.values(), reverse=True)[:4]
        line = (f"{people['tracks_started']} tracks started, at most "
                f"{people['max_simultaneous']} at once, median {people['per_frame_median']:g} "
                f"per frame; frames per track (longest) "
                f"{', '.join(str(n) for n in longest) or '-'} of {people['frames']}")
        if "id_switches" in people:
            line += (f"; subject found {people['subject_found_frames']}, ID switches "
                     f"{people['id_switches']}")
        return line
