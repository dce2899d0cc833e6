"""Accuracy of the 3D people pipeline against a recording's reference skeleton (hri eval).

MPJPE [mm] of the subject's Kalman-filtered keypoints against the recording's reference TRC on
the joints both skeletons define (shoulders, elbows, wrists, hips, knees, ankles). Checked facts
of the Pose2Sim "Balancing" data: the TRC is in metres, 60 Hz like the videos, row i is the
shipped OpenPose keypoints' frame i (triangulating them fits best at offset 0: median 23 mm,
against 27 mm at ±1 frame) but video frame i + 1 (`RecordingInfo.reference_frame_offset`,
measured in 2D, see datasets/build.py), and `recording.json` gives its axis permutation to the
calibration's world frame. OpenPose's hips are not the reference's hip joint centres, so a
systematic per-joint offset is expected and reported per joint.
"""

from __future__ import annotations

import argparse
import time
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES, Skeleton3D
from perception.builder import RunOptions, config_json, make_estimators, make_top_down
from perception.motion import MotionParams, flow_velocity
from perception.people import PROFILES, SCHEDULES, STAGES, PeoplePipeline
from perception.pose.backend import BACKENDS, PRECISIONS
from perception.pose.movenet import CROP_PRECISIONS
from perception.recording import TRC_TO_COCO18, Recording, RigFrame, open_recording

EVAL_JOINTS: tuple[str, ...] = (
    "r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist", "l_wrist",
    "r_hip", "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle",
)
WRONG_PERSON_M = 0.3  # a "subject" this far (median joint error) from the reference is not it


@dataclass(frozen=True)
class PlayedFrame:
    """One frame handed to the pipeline and how it is scored.

    frame: the images and play stamp; row: the reference row it shows (its recorded index +
    the recording's `reference_frame_offset`); direction: +1 played forwards, −1 backwards (a
    bounce loop: the person's true velocity is the reference's, negated); scored: False for
    frames that are stepped but not scored (e.g. just after a loop reverses the recorded
    motion).
    """

    frame: RigFrame
    row: int
    direction: int = 1
    scored: bool = True


SubjectPolicy = Literal["pipeline", "nearest"]


def _nearest(skeletons: Sequence[Skeleton3D], ref_joints: np.ndarray, kp_idx: list[int]
             ) -> Skeleton3D | None:
    """Return the skeleton whose valid eval joints lie closest (median) to the reference, if any."""
    best, best_d = None, np.inf
    for s in skeletons:
        ok = np.asarray(s.valid)[kp_idx] & np.all(np.isfinite(ref_joints), axis=1)
        if not ok.any():
            continue
        d = float(np.median(np.linalg.norm(np.asarray(s.keypoints)[kp_idx][ok]
                                           - ref_joints[ok], axis=1)))
        if d < best_d:
            best, best_d = s, d
    return best


def recorded_frames(rec: Recording, start: int = 0, stop: int | None = None
                    ) -> Iterator[PlayedFrame]:
    """Yield the recording's frames [start, stop) once, forwards, every one scored."""
    for frame in rec.frames(start=start, stop=stop):
        yield PlayedFrame(frame, frame.frame_index + rec.info.reference_frame_offset)


def check_reference(rec: Recording) -> None:
    """Refuse a recording whose reference skeleton lacks a joint the eval scores."""
    names, _ = rec.reference_world()
    missing = [t for t, c in TRC_TO_COCO18.items() if c in EVAL_JOINTS and t not in names]
    if missing:
        raise InputDataError(f"reference skeleton lacks marker(s) {missing}; it has {names}")


def evaluate(recording: str | Path, views: tuple[str, ...] | None, options: RunOptions, *,
             start: int = 0, stop: int | None = None,
             clock: Callable[[], float] = time.perf_counter,
             progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Run the pipeline over frames [start, stop) and score the subject (JSON-ready dict)."""
    rec = open_recording(recording, views=views)
    check_reference(rec)
    with PeoplePipeline(rec.rig, make_estimators(options), options.config, clock=clock,
                        top_down=make_top_down(options)) as pipe:
        return score(rec, pipe, options, recorded_frames(rec, start, stop), clock, progress)


def score(rec: Recording, pipe: PeoplePipeline, options: RunOptions,
          played: Iterable[PlayedFrame], clock: Callable[[], float] = time.perf_counter,
          progress: Callable[[int], None] | None = None,
          subject: SubjectPolicy = "pipeline") -> dict[str, Any]:
    """Step the pipeline over the played frames and score its subject against the reference.

    subject: which skeleton is scored — ``pipeline``: the pipeline's own subject track
    (`PeopleResult.subject_id`); ``nearest``: the published skeleton closest to the reference
    (median joint distance), whatever its track: what a safety rule sees of the person, since
    it treats every skeleton alike. The reference velocity of a frame is the recording's
    central difference at its row times the frame's direction. ``frames`` counts every frame
    stepped; ``scored_frames`` those eligible for scoring.
    """
    names, ref = rec.reference_world()
    coco_to_trc = {c: t for t, c in TRC_TO_COCO18.items()}
    kp_idx = [KEYPOINT_NAMES.index(j) for j in EVAL_JOINTS]
    ref_idx = [names.index(coco_to_trc[j]) for j in EVAL_JOINTS]

    errors: list[np.ndarray] = []  # (12,) per found frame, NaN for joints not valid
    deltas: list[np.ndarray] = []  # (12, 3) estimate − reference [m]
    stds: list[np.ndarray] = []  # (12,) reported position std (largest axis) [m], NaN if none
    vdeltas: list[np.ndarray] = []  # (12, 3) velocity estimate − reference velocity [m/s]
    # the flow alone (least squares over the views' displacements): − central / backward
    # difference of the reference (NaN where fewer than two views measured it)
    fdeltas: list[np.ndarray] = []
    fbdeltas: list[np.ndarray] = []
    vstds: list[np.ndarray] = []  # (12,) reported velocity std (largest axis) [m/s], NaN if none
    ref_vel = reference_velocity(ref, rec.info.fps)
    subject_ids: list[int] = []
    wrong_person = 0
    frames = 0
    skipped: list[str] = []
    max_people = 0
    stage_samples: dict[str, list[float]] = {s: [] for s in STAGES}
    step_s: list[float] = []
    eligible = 0
    for played_frame in played:
        frame = played_frame.frame
        t0 = clock()
        res = pipe.step(frame)
        step_s.append(clock() - t0)
        frames += 1
        if progress is not None:
            progress(frame.frame_index)
        for s, ms in res.stages_ms.items():
            stage_samples[s].append(ms)
        if res.skipped:
            skipped.append(f"frame {frame.frame_index}: {res.skipped}")
            continue
        max_people = max(max_people, len(res.skeletons.skeletons))
        row = played_frame.row
        if not played_frame.scored or not 0 <= row < len(ref):
            continue
        eligible += 1
        subj: Skeleton3D | None = (
            _nearest(res.skeletons.skeletons, ref[row, ref_idx], kp_idx) if subject == "nearest"
            else next((s for s in res.skeletons.skeletons if s.track_id == res.subject_id),
                      None))
        if subj is None:
            continue
        valid = subj.valid[kp_idx]
        if not valid.any():
            continue
        delta = subj.keypoints[kp_idx] - ref[row, ref_idx]
        scored = valid & np.all(np.isfinite(ref[row, ref_idx]), axis=1)
        delta = np.where(scored[:, None], delta, np.nan)
        err = np.linalg.norm(delta, axis=1)
        if np.nanmedian(err) > WRONG_PERSON_M:
            wrong_person += 1
            continue
        errors.append(err)
        deltas.append(delta)
        # The pipeline's own uncertainty of each scored joint in this frame: sqrt of the
        # largest eigenvalue of its reported covariance (what the hitboxes inflate by).
        stds.append(np.where(scored, _largest_std(subj.covariance, kp_idx), np.nan))
        vref = played_frame.direction * ref_vel[row, ref_idx]
        vscored = valid & np.all(np.isfinite(vref), axis=1)
        vdeltas.append(np.where(vscored[:, None], subj.velocity[kp_idx] - vref, np.nan))
        vstds.append(np.where(vscored, _largest_std(subj.velocity_covariance, kp_idx), np.nan))
        subject_ids.append(subj.track_id)
        fv, fok = flow_velocity(list(res.displacements.get(subj.track_id, {}).values()))
        fscored = (fok[kp_idx] & vscored)[:, None]
        fdeltas.append(np.where(fscored, fv[kp_idx] - vref, np.nan))
        if row >= 1:
            vback = played_frame.direction * (ref[row, ref_idx] - ref[row - 1, ref_idx]) \
                * rec.info.fps
            fbdeltas.append(np.where(fscored, fv[kp_idx] - vback, np.nan))

    all_err = np.array(errors).reshape(-1, len(EVAL_JOINTS)) * 1e3
    flat = all_err[np.isfinite(all_err)]
    per_joint = {j: (float(np.nanmedian(all_err[:, i])) if np.isfinite(all_err[:, i]).any()
                     else None) for i, j in enumerate(EVAL_JOINTS)}
    # The joint definitions differ (OpenPose COCO vs the reference's markers): the mean
    # offset per joint is that systematic part; what is left is the pipeline's own noise.
    d = np.array(deltas).reshape(-1, len(EVAL_JOINTS), 3) * 1e3
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        bias = np.nanmean(d, axis=0)  # (12, 3)
        debiased = np.linalg.norm(d - bias, axis=2)
    debiased = debiased[np.isfinite(debiased)]
    switches = int(sum(a != b for a, b in zip(subject_ids, subject_ids[1:], strict=False)))
    total_s = float(np.sum(step_s))
    counters = rec.counters
    return {
        "recording": str(rec.info.path),
        "views": list(rec.views),
        "frames": frames,
        "scored_frames": eligible,
        "subject_found_frames": len(errors),
        "wrong_person_frames": wrong_person,
        "id_switches": switches,
        "subject_track_ids": sorted(set(subject_ids)),
        "max_people_in_frame": max_people,
        "mpjpe_mm": {
            "median": float(np.median(flat)) if flat.size else None,
            "p90": float(np.percentile(flat, 90)) if flat.size else None,
            "mean": float(np.mean(flat)) if flat.size else None,
            "per_joint": per_joint,
            "per_joint_bias": {j: (float(np.linalg.norm(bias[i])) if np.isfinite(bias[i]).all()
                                   else None) for i, j in enumerate(EVAL_JOINTS)},
            "median_bias_removed": float(np.median(debiased)) if debiased.size else None,
            "joints_scored": int(flat.size),
        },
        # per scored frame, per EVAL_JOINTS joint: estimate − reference [mm] in the world
        # frame, null where the joint was not valid (samples for perception error models)
        "error_vectors_mm": {
            "joints": list(EVAL_JOINTS),
            "frames": [[None if not np.isfinite(v).all() else [round(float(x), 2) for x in v]
                        for v in frame_d] for frame_d in d],
            # per scored frame and joint: the pipeline's reported position std [mm] (sqrt of
            # the largest eigenvalue of Skeleton3D.covariance), null where not scored
            "std_mm": [[None if not np.isfinite(x) else round(float(x) * 1e3, 3)
                        for x in row] for row in stds],
        },
        "velocity_error_mps": _velocity_summary(vdeltas),
        # what the flow measures alone, on the joint-frames where two views or more have it
        "flow_only_velocity_error_mps": _velocity_summary(fdeltas),
        "flow_only_velocity_error_backward_mps": _velocity_summary(fbdeltas),
        # per scored frame and joint: Kalman velocity − reference velocity (central difference
        # of the reference at the recording's rate) [m/s] in the world frame, and the
        # pipeline's reported velocity std [m/s] (sqrt of the largest eigenvalue of
        # Skeleton3D.velocity_covariance); null where not scored (same frames as above)
        "velocity_error_vectors_mps": {
            "joints": list(EVAL_JOINTS),
            "frames": [[None if not np.isfinite(v).all() else [round(float(x), 4) for x in v]
                        for v in frame_d] for frame_d in vdeltas],
            "std_mps": [[None if not np.isfinite(x) else round(float(x), 4) for x in row]
                        for row in vstds],
        },
        "rate_hz": frames / total_s if total_s > 0 else None,
        "stages_ms": {s: float(np.median(v)) if v else 0.0 for s, v in stage_samples.items()},
        "counters": dict(pipe.counters),
        "skipped_frames": skipped,
        "reader": {"delivered": counters.delivered, "skipped": counters.skipped,
                   "truncated_at": counters.truncated_at, "notes": list(counters.notes)},
        "config": config_json(options),
        "reference_frame_offset": rec.info.reference_frame_offset,
    }


def reference_velocity(ref: np.ndarray, fps: float) -> np.ndarray:
    """Return reference velocities (F, J, 3) [m/s]: central differences at fps, NaN at the ends."""
    if not fps > 0:
        raise InputDataError(f"recording fps is {fps}; accepted: > 0")
    vel = np.full_like(ref, np.nan, dtype=np.float64)
    if len(ref) >= 3:
        vel[1:-1] = (ref[2:] - ref[:-2]) * (fps / 2.0)
    return vel


def _largest_std(cov: np.ndarray | None, idx: list[int]) -> np.ndarray:
    """Return the sqrt of the largest eigenvalue of each (3, 3) cov[idx] (NaN if cov is None)."""
    if cov is None:
        return np.full(len(idx), np.nan)
    c = np.asarray(cov)[idx]
    eig = np.linalg.eigvalsh(0.5 * (c + np.swapaxes(c, 1, 2)))[:, -1]
    out: np.ndarray = np.sqrt(np.maximum(eig, 0.0))
    return out


def _velocity_summary(vdeltas: list[np.ndarray]) -> dict[str, Any]:
    """Median / p90 of the velocity error norm, per-axis std, per joint median [m/s]."""
    d = np.array(vdeltas).reshape(-1, len(EVAL_JOINTS), 3)
    norms = np.linalg.norm(d, axis=2)
    flat = norms[np.isfinite(norms)]
    axes = d.reshape(-1, 3)
    axes = axes[np.isfinite(axes).all(axis=1)]
    if not flat.size:
        return {"median": None, "p90": None, "p99": None, "axis_std": None, "per_joint": {},
                "samples": 0}
    return {
        "median": float(np.median(flat)), "p90": float(np.percentile(flat, 90)),
        "p99": float(np.percentile(flat, 99)),
        "axis_std": float(np.sqrt(np.mean(axes ** 2))),
        "per_joint": {j: (float(np.nanmedian(norms[:, i])) if np.isfinite(norms[:, i]).any()
                          else None) for i, j in enumerate(EVAL_JOINTS)},
        "samples": int(flat.size),
    }


# ---------------------------------------------------------------- shared CLI options


def add_pipeline_arguments(parser: argparse.ArgumentParser) -> None:
    """Options that build the pipeline (shared by `hri eval perception` and the benchmark).

    `--profile` picks a measured operating point (`perception.people.PROFILES`); the other
    options, when given, override its fields.
    """
    r = RunOptions()
    parser.add_argument("--profile", choices=tuple(PROFILES), default="fast",
                        help="operating point: fast (MoveNet crops), openpose (the "
                             "OpenPose-style network's own keypoints) or accurate (that "
                             "network at 288x512 with flip, 4x its cost)")
    parser.add_argument("--backend", choices=BACKENDS, default=r.backend)
    parser.add_argument("--precision", choices=PRECISIONS, default=r.precision,
                        help="OpenVINO inference precision (bf16 where the CPU has it)")
    parser.add_argument("--crop-precision", choices=CROP_PRECISIONS, default=None,
                        help="the MoveNet crop network's precision when it differs from "
                             "--precision (int8: the INT8 model, OpenVINO only)")
    parser.add_argument("--threads", type=int, default=r.threads,
                        help="network threads per worker (default 1)")
    parser.add_argument("--workers", type=int, default=2,
                        help="worker threads running views' network passes in parallel")
    parser.add_argument("--image-height", type=int, default=None,
                        help="working image height [px] (0 native; default from the profile)")
    parser.add_argument("--input-size", type=int, nargs=2, default=None, metavar=("W", "H"),
                        help="largest network input [px], multiples of 8")
    parser.add_argument("--flip", action=argparse.BooleanOptionalAction, default=None,
                        help="average the network over the input and its mirror (2x cost)")
    parser.add_argument("--schedule", choices=SCHEDULES, default=None,
                        help="network on every view each frame, or one view per frame")
    parser.add_argument("--network-every", type=int, default=None,
                        help="run the network on every n-th frame only; the flow and the "
                             "Kalman carry the frames between (default 1)")
    parser.add_argument("--motion", action=argparse.BooleanOptionalAction, default=None,
                        help="the image-motion stage (flow-carried keypoints, displacements "
                             "fused by the Kalman); --no-motion: the Kalman alone")
    parser.add_argument("--full-every", type=int, default=None,
                        help="frames between full-image network passes per view")


def options_from_args(args: argparse.Namespace) -> RunOptions:
    """RunOptions from the parsed options of `add_pipeline_arguments`."""
    base = PROFILES[args.profile]
    changes: dict[str, Any] = {}
    if args.image_height is not None:
        changes["image_height"] = args.image_height
    if args.input_size is not None:
        changes["input_width"], changes["input_height"] = args.input_size
    for name in ("flip", "schedule", "full_every", "network_every"):
        if getattr(args, name) is not None:
            changes[name] = getattr(args, name)
    if args.motion is False:
        changes["motion"] = None
    elif args.motion and base.motion is None:
        changes["motion"] = MotionParams()
    return RunOptions(backend=args.backend, precision=args.precision, threads=args.threads,
                      workers=args.workers, config=replace(base, **changes),
                      crop_precision=args.crop_precision)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri eval perception`."""
    parser.add_argument("--recording", type=Path,
                        default=Path("datasets/pose2sim_balancing"), help="recording folder")
    parser.add_argument("--views", default=None,
                        help="comma-separated views, e.g. cam01,cam04 (default: all)")
    parser.add_argument("--start", type=int, default=0, help="first frame")
    parser.add_argument("--frames", type=int, default=None, help="number of frames")
    add_pipeline_arguments(parser)


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run `hri eval perception` and return its JSON result."""
    views = tuple(v.strip() for v in args.views.split(",")) if args.views else None
    stop = None if args.frames is None else args.start + args.frames
    result = evaluate(args.recording, views, options_from_args(args), start=args.start,
                      stop=stop)
    m = result["mpjpe_mm"]["median"]
    # issue 14's targets: two views 35 mm, four views 33 mm (more views must not be worse)
    target = 35.0 if len(result["views"]) == 2 else 33.0 if len(result["views"]) >= 4 else None
    result["targets"] = {
        "mpjpe_median_mm": target,
        "mpjpe_met": None if target is None or m is None else bool(m <= target),
        "subject_every_frame": result["subject_found_frames"] == result["scored_frames"],
        "zero_id_switches": result["id_switches"] == 0,
        "bystander_never_subject": result["wrong_person_frames"] == 0,
    }
    return result
