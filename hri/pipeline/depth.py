"""A cell's stereo depth: which source views are pose views and which the pair, and its stages.

``[depth]`` (`config.DepthConfig`) names two of the source's views as a rectified stereo pair;
the perception node runs the depth stage on them (`perception.depth.stage`) and the pose
stage on the others, the safety node the unexplained-occupancy stage
(`control.safety.occupancy`) with the background the cell declares.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from control.safety.heatmap import OccupancyParams
from control.safety.occupancy import Background, UnexplainedOccupancy, UnexplainedParams
from hri.core.errors import ConfigError, choices
from hri.pipeline.config import CellConfig, DepthConfig
from perception.calibration import Rig
from perception.depth.stage import DepthParams, DepthStage
from perception.stereo import SgbmParams


def pose_views(cfg: CellConfig, available: Sequence[str]) -> tuple[str, ...]:
    """Return the pose stage's views, never the stereo pair.

    ``[perception].views``, else ``[source].views``, else every view of the source.
    """
    pair = set(cfg.depth.views)
    chosen = cfg.perception.views or cfg.source.views or tuple(available)
    return tuple(v for v in chosen if v not in pair)


def source_views(cfg: CellConfig, available: Sequence[str]) -> tuple[str, ...]:
    """Return the views the source delivers: the pose views, then the stereo pair."""
    pair = cfg.depth.views
    missing = [v for v in pair if v not in available]
    if missing:
        raise ConfigError(f"[depth] views {choices(missing)} are not views of the source; it "
                          f"has {choices(available)}")
    return pose_views(cfg, available) + pair


def depth_params(d: DepthConfig) -> DepthParams:
    """Return the depth stage settings of ``[depth]``."""
    return DepthParams(scale=d.scale, sgbm=SgbmParams(num_disparities=d.num_disparities,
                                                      block_size=d.block_size),
                       max_depth=d.max_depth_m, voxel_size=d.voxel_m)


def occupancy_params(d: DepthConfig) -> UnexplainedParams:
    """Return the unexplained-occupancy settings of ``[depth]``."""
    roi_min = (d.roi_min[0], d.roi_min[1], d.roi_min[2]) if d.roi_min else None
    roi_max = (d.roi_max[0], d.roi_max[1], d.roi_max[2]) if d.roi_max else None
    return UnexplainedParams(
        self_margin=d.self_margin_m, explained_margin=d.explained_margin_m, shadow=d.shadow_m,
        min_valid_fraction=d.min_valid_fraction,
        clusters=OccupancyParams(voxel_size=d.voxel_m, floor="none",
                                 dbscan_eps=1.8 * d.voxel_m, dbscan_min_points=4,
                                 min_cluster_points=d.min_cluster_voxels),
        roi_min=roi_min, roi_max=roi_max)


def make_depth_stage(d: DepthConfig, rig: Rig) -> DepthStage:
    """Return the depth stage on the source's pair (rig: the delivered views' cameras)."""
    return DepthStage(rig.select(d.views), depth_params(d))


def background_from_recording(d: DepthConfig, pair: Rig) -> Background:
    """Return the empty cell's background from a recording of it (its stereo views).

    Its frames are taken whole: the arm must be out of view there (no arm state to filter
    it), or its voxels would hide whoever later stands where it was.
    """
    from perception.recording import open_recording

    rec = open_recording(Path(d.background), views=list(d.views))
    sizes = [rec.sizes[v] for v in d.views]
    expected = [pair[v].image_size for v in d.views]
    if sizes != expected:
        raise ConfigError(f"[depth].background {d.background}: its stereo images are "
                          f"{sizes}, the cell's pair is {expected}; accepted: the same camera")
    stage = DepthStage(pair, depth_params(d))
    params = occupancy_params(d)
    clouds = [(stage(f.views[d.left], f.views[d.right], stamp_s=f.stamp_s,
                     frame_index=f.frame_index).cloud, None)
              for f in rec.frames(stop=d.background_frames)]
    if not clouds:
        raise ConfigError(f"[depth].background {d.background} has no readable frame")
    return UnexplainedOccupancy.background_of(clouds, params)


def make_occupancy(d: DepthConfig, pair: Rig) -> UnexplainedOccupancy:
    """Return the safety node's occupancy stage with the background ``[depth]`` declares."""
    params = occupancy_params(d)
    if d.background == "start":
        return UnexplainedOccupancy(params, capture_frames=d.background_frames)
    return UnexplainedOccupancy(params, background_from_recording(d, pair.select(d.views)))


def pose_rig(cfg: CellConfig, rig: Rig) -> Rig:
    """Return the source rig without the stereo pair (the pose stage's cameras)."""
    pair = set(cfg.depth.views)
    return rig.select([n for n in rig.names if n not in pair])


def recording_views(cfg: CellConfig) -> tuple[str, ...]:
    """Return the views a recording source delivers (every view without depth: as before)."""
    if not cfg.depth.enabled:
        return cfg.perception.views or cfg.source.views
    from perception.recording import read_recording_info

    return source_views(cfg, read_recording_info(cfg.source.path).views)
