"""How well each view measures each keypoint, learnt from triangulation residuals, as weights.

With three or more views agreeing on a keypoint, the reprojection residual of each view says
how far that view's 2D keypoint sits from the others' consensus. A view that keeps sitting
far (a camera that sees the person edge-on, a keypoint convention that shifts with the
viewing angle) is down-weighted in the next triangulations (its confidence scaled), so a
third and fourth view add information instead of bias. Two views alone cannot tell which of
them is off: their residuals are equal, so their weights stay as they are.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from perception.triangulation import Triangulated

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ViewQualityParams:
    """How residuals become weights.

    halflife_updates: residuals this many updates old count half [updates]; prior_px: the
    residual each (view, keypoint) starts from [px]; floor: the smallest weight; min_views:
    inlier views a keypoint needs before its residuals are learnt from.
    """

    halflife_updates: float = 30.0
    prior_px: float = 3.0
    floor: float = 0.25
    min_views: int = 3

    def __post_init__(self) -> None:
        if not (self.halflife_updates > 0 and self.prior_px > 0 and 0 < self.floor <= 1
                and self.min_views >= 3):
            raise InputDataError(f"ViewQualityParams {self}: halflife_updates > 0, prior_px > 0,"
                                 " 0 < floor <= 1 and min_views >= 3 are required")


class ViewQuality:
    """Running mean squared residual [px²] per (view, keypoint) and the weights it gives.

    weight = (median over the views of the keypoint's rms / this view's rms)², clipped to
    [floor, 1]: inverse-variance weighting relative to a typical view.
    """

    def __init__(self, n_views: int, n_keypoints: int,
                 params: ViewQualityParams | None = None) -> None:
        self.params = prm = params if params is not None else ViewQualityParams()
        self.mean_sq_px2 = np.full((n_views, n_keypoints), prm.prior_px ** 2)
        self._alpha = 1.0 - 0.5 ** (1.0 / prm.halflife_updates)

    def weights(self, views: Sequence[int]) -> FloatArray:
        """(len(views), K) weights of those views (indices into the rig)."""
        typical = np.median(self.mean_sq_px2, axis=0)
        w = typical[None, :] / self.mean_sq_px2[list(views)]
        return np.asarray(np.clip(w, self.params.floor, 1.0))

    def update(self, views: Sequence[int], tri: Triangulated) -> None:
        """Learn from one triangulation of those views (its inlier residuals)."""
        informative = tri.valid & (tri.inliers.sum(axis=0) >= self.params.min_views)
        use = tri.inliers & informative[None, :] & np.isfinite(tri.reproj_px)
        rows = np.asarray(views)
        current = self.mean_sq_px2[rows]
        err2 = np.where(use, np.nan_to_num(tri.reproj_px) ** 2, current)
        self.mean_sq_px2[rows] = current + self._alpha * (err2 - current)
