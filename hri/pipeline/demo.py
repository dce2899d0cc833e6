"""`hri demo`: the whole pipeline on the bundled Pose2Sim recording, the Panda beside the person.

All nodes talk over zenoh on loopback (lock-step replay, `hri.pipeline.replay`); the tracking
stage (`perception.people`: pose network, KCF, flow, Kalman) publishes skeletons of all four
views at 30 Hz (every 2nd camera frame), the networks running on every 3rd of those (10 Hz)
and the image motion carrying the frames between; the recording is played forwards and
backwards (bounce) for ``frames`` source frames; the run is written to ``hri-demo.rrd``. The
arm's work is the cell's ``[task]``: by default a planned blocks task (`control.tasks.cycle`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from hri.pipeline.config import CellConfig, DetectorKind
from hri.pipeline.replay import RunSink, Scene, run_replay
from hri.pipeline.summary import Summary

DEMO_FRAMES = 3600
"""Source frames of the default demo: 60 s of play time at 60 fps.

One planned cycle takes 6.7 s at full speed (acceleration-bound moves); beside the person, with
the measured perception uncertainty, the arm is slowed most of the time and stopped about 30%
of it, so 60 s holds about three cycles."""


def demo_config(detector: DetectorKind = "people", cfg: CellConfig | None = None) -> CellConfig:
    """Return the demo's cell: defaults with the chosen detector."""
    base = cfg if cfg is not None else CellConfig()
    return replace(base, perception=replace(base.perception, detector=detector))


def run_demo(*, frames: int = DEMO_FRAMES, sink: Callable[[Scene], RunSink] | None = None,
             detector: DetectorKind = "people", cfg: CellConfig | None = None,
             progress: bool = True, realtime: bool = False) -> Summary:
    """Run the demo and return its summary.

    ``sink(scene)`` builds the run's recorder (the command layer builds it and closes it).
    """
    return run_replay(demo_config(detector, cfg), max_frames=frames, realtime=realtime,
                      sink=sink, progress=progress)
