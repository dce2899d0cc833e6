"""Checks a cell before its daemon starts: what a node would otherwise find only at run time.

`hri run` (and `hri run --check`) builds the parts each node builds from ``cell.toml`` without
starting them: the recording and its views, the arm's task against its joint limits, the safety
node's calibration from ``[safety].profile``, a depth cell's stereo pair and background, the
cell's key folder (read, never created here). A problem found here stops the daemon before it
starts; found by a node, it would restart that node until the supervisor gives up.
"""

from __future__ import annotations

from dataclasses import dataclass

from hri.core.errors import ConfigError, HriError
from hri.pipeline.config import CellConfig


@dataclass(frozen=True)
class Preflight:
    """What the checks found: problems stop the daemon, warnings are printed and logged."""

    problems: tuple[str, ...]
    warnings: tuple[str, ...]

    def raise_problems(self, where: str) -> None:
        """Raise one `ConfigError` listing every problem (none: return)."""
        if len(self.problems) == 1:
            raise ConfigError(f"{where}: {self.problems[0]}")
        if self.problems:
            raise ConfigError(f"{where} has {len(self.problems)} problems:\n  - "
                              + "\n  - ".join(self.problems))


def preflight(cfg: CellConfig) -> Preflight:
    """Build what the nodes build from ``cfg`` and collect what fails (see module doc)."""
    from control.tasks.cycle import WaypointCycle
    from hri.pipeline.nodes.safety import SafetyNode, profile_mismatch, safety_params
    from hri.pipeline.replay import build_scene
    from hri.transport import keyfiles

    problems: list[str] = []
    warnings: list[str] = []
    try:
        keyfiles.check(cfg.transport.cell, keyfiles.key_dir(cfg.transport))
    except ConfigError as exc:
        problems.append(str(exc))
    try:
        scene = build_scene(cfg, None)  # the recording, its views, the arm's placement
    except HriError as exc:
        key = ("[perception].views" if cfg.perception.views else "[source].views"
               if cfg.source.views else "[source].path")
        return Preflight((*problems, f"{key}: {exc}"), ())
    if cfg.source.kind == "cameras":
        from perception.recording import read_recording_info

        calibrated = read_recording_info(cfg.source.path).views
        named = cfg.source.views or scene.source.views
        uncalibrated = [v for v in named if v not in calibrated]
        if uncalibrated:
            problems.append(f"[source].views has {uncalibrated}, which the cameras' "
                            f"calibration ({cfg.source.path}) does not have; accepted: "
                            f"{list(calibrated)}")
        unnamed = [v for v in cfg.perception.views if v not in named]
        if unnamed:
            problems.append(f"[perception].views has {unnamed}, which [source].views does not "
                            f"name; accepted: {list(named)}")
    if cfg.perception.detector == "keypoints2d" and not scene.source.recording.info.keypoints2d:
        problems.append(f"[perception].detector 'keypoints2d' needs a recording with 2D "
                        f"keypoints; {cfg.source.path} has none (accepted: 'people', 'network')")
    if cfg.depth.enabled:  # the pair is rectified, the background readable
        from hri.pipeline.depth import make_depth_stage, make_occupancy

        try:
            make_depth_stage(cfg.depth, scene.source.rig)
            make_occupancy(cfg.depth, scene.source.rig)
        except HriError as exc:
            problems.append(f"[depth]: {exc}")
    try:
        WaypointCycle.for_task(scene.robot, cfg.task)
    except HriError as exc:
        problems.append(f"[task]: {exc}")
    try:
        SafetyNode(cfg.safety, safety_params(cfg.safety, cfg.controller), scene.robot)
    except HriError as exc:
        problems.append(str(exc))
    else:
        mismatch = profile_mismatch(cfg)
        if mismatch is not None:
            warnings.append(mismatch)
    return Preflight(tuple(problems), tuple(warnings))


__all__ = ["Preflight", "preflight"]
