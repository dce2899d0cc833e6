"""The rerun viewer layout of a run, in code: camera views, the 3D cell, time series.

The first view a user sees shows the arm, the perceived skeletons and their hitboxes at
measured size, and the ground truth (faded). The layers that fill the cell without saying
much at a glance are logged but hidden: the uncertainty-inflated envelopes the controller
uses, the heat-map and the separation line (tick them on in the blueprint panel).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import rerun.blueprint as rrb
from numpy.typing import NDArray

SERIES = ("time_scale", "separation_m", "latency_ms", "watchdog_brake")
"""Time-series entities under ``series/``."""
HIDDEN_LAYERS = ("world/people/envelopes", "world/heatmap", "world/separation")
"""Entities of the 3D cell that are logged but not shown until ticked on."""


def cell_eye(T_world_base: NDArray[np.float64], reach_m: float = 1.5
             ) -> tuple[list[float], list[float]]:
    """Eye position and look target [m, world] that see the arm and the space it faces.

    The arm's x axis faces the people (`hri.pipeline.scene.place_robot`); the eye stands to
    the side of that line, a little behind the base and above it.
    """
    base = T_world_base[:3, 3]
    forward = T_world_base[:3, 0]
    side = np.cross([0.0, 0.0, 1.0], forward)
    target = base + 0.5 * reach_m * forward + np.array([0.0, 0.0, 0.7])
    eye = target + 2.2 * reach_m * side - 0.6 * reach_m * forward + np.array([0.0, 0.0, 1.3])
    return [float(v) for v in eye], [float(v) for v in target]


def blueprint(views: Sequence[str], T_world_base: NDArray[np.float64] | None = None
              ) -> rrb.Blueprint:
    """Cameras on the left (one 2D view each), the 3D cell in the middle, series on the right.

    T_world_base: the arm's base pose (4, 4), to aim the 3D view at the cell.
    """
    cams = [rrb.Spatial2DView(origin=f"cameras/{v}", name=v) for v in views]
    series = [rrb.TimeSeriesView(origin=f"series/{s}", name=s) for s in SERIES]
    eye = None
    if T_world_base is not None:
        position, target = cell_eye(np.asarray(T_world_base, dtype=np.float64))
        eye = rrb.EyeControls3D(position=position, look_target=target, eye_up=[0.0, 0.0, 1.0])
    cell = rrb.Spatial3DView(
        origin="world", name="cell", eye_controls=eye,
        overrides={path: rrb.EntityBehavior(visible=False) for path in HIDDEN_LAYERS})
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(*cams) if cams else rrb.TextLogView(origin="log", name="log"),
            cell,
            rrb.Vertical(*series),
            column_shares=[1, 2, 1],
        ),
        rrb.TimePanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        collapse_panels=False,
    )
