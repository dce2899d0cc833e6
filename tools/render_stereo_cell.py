"""Render the demo cell's virtual stereo pair beside the Pose2Sim recording: a depth cell.

Writes a recording folder (datasets/README.md format) whose pose views are the Pose2Sim
videos (referenced, not copied) and whose two more views, ``stereo_left`` and
``stereo_right``, are a rectified pair rendered by MuJoCo (`control.sim.stereo_camera`):
the recorded person's body capsules (their reference skeleton, frame by frame) in a
textured room, seen from behind and above where ``configs/cell.toml`` places the arm. The
arm is not in the images (it moves live; rendered out of view). Beside it, ``background/``
holds a few frames of the empty room: the ``[depth].background`` of ``configs/depth-cell.toml``.

    MUJOCO_GL=egl .venv/bin/python tools/render_stereo_cell.py \\
        --out datasets/pose2sim_balancing_stereo [--frames 100]

Takes ~1 min on 2 cores (100 frames at 640x480); the PNG pairs are ~0.6 MB each.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "egl")

CAMERA = dict(position=(-1.05, 2.4, 2.1), target=(-1.05, 0.0, 0.9), baseline=0.2, width=640,
              height=480, fovy_deg=70.0)
"""Behind and above the arm's base ((-1.05, 1.43, 0) beside the person), looking at them."""
WALLS = (((-1.0, 5.0, 1.5), (6.0, 0.05, 1.5)), ((-1.0, -5.0, 1.5), (6.0, 0.05, 1.5)),
         ((5.0, 0.0, 1.5), (0.05, 5.0, 1.5)), ((-7.0, 0.0, 1.5), (0.05, 5.0, 1.5)))


def render(source: Path, out: Path, frames: int, background_frames: int = 3) -> dict[str, object]:
    """Render the pair for the first ``frames`` frames of ``source`` into ``out``."""
    import cv2

    from control.arm.robots import get_robot
    from control.sim.stereo_camera import CellDecor, StereoCameraSpec, StereoRenderer
    from hri.pipeline.scene import reference_person, truth_capsules
    from perception.calibration import Rig, save_pose2sim_toml
    from perception.recording import open_recording

    rec = open_recording(source)
    person = reference_person(rec)
    n = min(frames, rec.info.frame_count, person.keypoints.shape[0])
    spec = StereoCameraSpec(**CAMERA)  # type: ignore[arg-type]
    parked = np.eye(4)
    parked[2, 3] = -50.0  # the arm is not part of a recording
    robot = dataclasses.replace(get_robot("panda"), T_world_base=parked)
    out.mkdir(parents=True, exist_ok=True)
    pair = spec.rig()
    rel = os.path.relpath(source.resolve(), out.resolve())
    meta = json.loads((source / "recording.json").read_text())
    with StereoRenderer(robot, spec, people_capsules=20, decor=CellDecor(boxes=WALLS)) as r:
        def write(folder: Path, count: int, with_person: bool) -> None:
            for name in pair.names:
                (folder / "videos" / name).mkdir(parents=True, exist_ok=True)
            for k in range(count):
                if with_person:
                    hb = truth_capsules(person, k, k / rec.info.fps)
                    seg, rad = np.stack([hb.p0, hb.p1], axis=1), hb.radius
                else:
                    seg, rad = np.zeros((0, 2, 3)), np.zeros(0)
                for name, img in zip(pair.names, r.render(np.zeros(robot.dof), seg, rad),
                                     strict=True):
                    cv2.imwrite(str(folder / "videos" / name / f"{k:04d}.png"), img)

        write(out, n, True)
        bg = out / "background"
        write(bg, background_frames, False)
    views = [*meta["views"], *pair.names]
    rig = Rig((*rec.rig.cameras, *pair.cameras))
    save_pose2sim_toml(out / "calibration.toml", rig)
    save_pose2sim_toml(bg / "calibration.toml", pair)
    videos = {v: f"{rel}/{p}" for v, p in meta["videos"].items()}
    videos.update({name: f"videos/{name}/%04d.png" for name in pair.names})
    kp = dict(meta["keypoints2d"])
    kp["dirs"] = {v: f"{rel}/{d}" for v, d in kp["dirs"].items()}
    ref = dict(meta["reference"])
    ref["skeleton_trc"] = f"{rel}/{ref['skeleton_trc']}"
    provenance = (f"pose views: {meta['name']}; {' and '.join(pair.names)}: rendered by "
                  "tools/render_stereo_cell.py (MuJoCo, the reference skeleton's body "
                  "capsules)")
    out_meta = {"name": f"{meta['name']}_stereo", "fps": meta["fps"], "frame_count": n,
                "views": views, "layout": "one-video-per-view", "calibration": "calibration.toml",
                "videos": videos, "reference": ref, "keypoints2d": kp,
                "licence": meta["licence"], "source": provenance}
    (out / "recording.json").write_text(json.dumps(out_meta, indent=2) + "\n")
    bg_meta = {"name": f"{meta['name']}_stereo_background", "fps": meta["fps"],
               "frame_count": background_frames, "views": list(pair.names),
               "layout": "one-video-per-view", "calibration": "calibration.toml",
               "videos": {name: f"videos/{name}/%04d.png" for name in pair.names},
               "licence": "generated (no third-party content)",
               "source": "tools/render_stereo_cell.py: the empty room"}
    (bg / "recording.json").write_text(json.dumps(bg_meta, indent=2) + "\n")
    return {"out": str(out), "frames": n, "background_frames": background_frames}


def main(argv: list[str] | None = None) -> int:
    """Command line (module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", type=Path, default=ROOT / "datasets" / "pose2sim_balancing")
    parser.add_argument("--out", type=Path,
                        default=ROOT / "datasets" / "pose2sim_balancing_stereo")
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--background-frames", type=int, default=3)
    args = parser.parse_args(argv)
    print(json.dumps(render(args.source, args.out, args.frames, args.background_frames)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
