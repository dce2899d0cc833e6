"""`hri demo`: the whole pipeline on the bundled Pose2Sim recording, the Panda beside the person.

All nodes talk over zenoh on loopback (lock-step replay, `hri.pipeline.replay`); the tracking
stage (`perception.people`: pose network, KCF, Kalman) runs on all four views every 6th frame
(10 Hz); the recording is played forwards and
backwards (bounce) for ``frames`` source frames; the run is written to ``hri-demo.rrd``. The
arm's work is the cell's ``[task]``: by default a planned blocks task (`control.tasks.cycle`).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from hri.pipeline.config import CellConfig, DetectorKind
from hri.pipeline.replay import Scene, run_replay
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


def run_demo(*, frames: int = DEMO_FRAMES, rrd: Path | None = Path("hri-demo.rrd"),
             detector: DetectorKind = "people", cfg: CellConfig | None = None,
             progress: bool = True, realtime: bool = False, spawn: bool = False,
             serve_port: int | None = None) -> Summary:
    """Run the demo and return its summary (the rerun file is closed before returning)."""
    from hri.viz.sink import RerunSink

    sinks: list[RerunSink] = []

    def make(scene: Scene) -> RerunSink:
        sink = RerunSink(scene.robot, scene.source.rig, path=rrd if not (spawn or serve_port)
                         else None, spawn=spawn, serve_port=serve_port,
                         application_id="hri-demo", recording_id="hri-demo")
        sinks.append(sink)
        return sink

    want_sink = rrd is not None or spawn or serve_port is not None
    try:
        return run_replay(demo_config(detector, cfg), max_frames=frames, realtime=realtime,
                          sink=make if want_sink else None, progress=progress)
    finally:
        for s in sinks:
            s.close()
