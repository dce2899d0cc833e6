"""Building perception profiles from measurements, and drawing the suite's samples from them.

`build_profile` turns a `hri eval perception` (or `hri eval cell`) JSON and optionally a
`hri bench e2e` JSON into the profile JSON that `control.safety.profile.load_profile` reads;
`sample_*` draw the scenario suite's errors and latencies. The rules a profile follows are in
`control/safety/profiles/README.md`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control.safety.calibration import calibrated_bounds
from control.safety.profile import (
    SCHEMA,
    UNCERTAINTY_MODES,
    PerceptionProfile,
    UncertaintyMode,
)
from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES, N_KEYPOINTS

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

FACTOR_GRID = np.linspace(0.0, 20.0, 401)
"""Factors tried by ``per-frame-floor`` (bound per unit reported std; 0.05 steps)."""
SOURCE_RATE_HZ = 60.0
"""Frame rate of the recording the eval scores (Pose2Sim Balancing: 60 fps)."""
Z99 = 2.3263478740408408
"""Standard normal 99th percentile (log-normal fit through p50 and p99)."""

_SIDE_SHOULDER = {"r_eye": "r_shoulder", "r_ear": "r_shoulder",
                  "l_eye": "l_shoulder", "l_ear": "l_shoulder"}
_MEAN_OF_SHOULDERS = ("nose", "neck")


def map_to_coco18(frames: list[list[list[float] | None]], joints: list[str]) -> FloatArray:
    """Error vectors of the measured joints → (F, 18, 3) [same unit], NaN where missing.

    frames: per frame, per joint in `joints`, [dx, dy, dz] or None. The unmapped keypoints
    follow the module docstring's rule.
    """
    unknown = [j for j in joints if j not in KEYPOINT_NAMES]
    if unknown:
        raise InputDataError(f"error vectors name unknown joints {unknown}; accepted: COCO-18 "
                             f"names {', '.join(KEYPOINT_NAMES)}")
    for need in ("r_shoulder", "l_shoulder"):
        if need not in joints:
            raise InputDataError(f"error vectors need the joint {need!r} (head keypoints take "
                                 f"the shoulders' errors); got {joints}")
    out = np.full((len(frames), N_KEYPOINTS, 3), np.nan)
    for f, row in enumerate(frames):
        if len(row) != len(joints):
            raise InputDataError(f"error frame {f} has {len(row)} entries, expected "
                                 f"{len(joints)} (one per joint)")
        for j, v in zip(joints, row, strict=True):
            if v is not None:
                if len(v) != 3:
                    raise InputDataError(f"error frame {f} joint {j}: expected [dx, dy, dz], "
                                         f"got {v}")
                out[f, KEYPOINT_NAMES.index(j)] = v
    idx = {n: i for i, n in enumerate(KEYPOINT_NAMES)}
    rs, ls = out[:, idx["r_shoulder"]], out[:, idx["l_shoulder"]]
    for name in _MEAN_OF_SHOULDERS:
        if name not in joints:
            out[:, idx[name]] = 0.5 * (rs + ls)  # NaN if either is missing
    for name, side in _SIDE_SHOULDER.items():
        if name not in joints:
            out[:, idx[name]] = out[:, idx[side]]
    return out


def map_std_to_coco18(frames: list[list[float | None]], joints: list[str]) -> FloatArray:
    """Map reported stds of the measured joints → (F, 18) [same unit], NaN where missing.

    The unmapped keypoints take the std of the joints `map_to_coco18` takes their error from:
    neck and nose the larger of the two shoulders' (NaN if either is missing), each eye and
    ear its side's shoulder.
    """
    rows = [[None if x is None else [float(x), 0.0, 0.0] for x in row] for row in frames]
    as_vec = map_to_coco18(rows, joints)  # validates names and lengths
    out: FloatArray = np.abs(as_vec[:, :, 0])
    idx = {n: i for i, n in enumerate(KEYPOINT_NAMES)}
    rs, ls = out[:, idx["r_shoulder"]], out[:, idx["l_shoulder"]]
    for name in _MEAN_OF_SHOULDERS:
        if name not in joints:
            out[:, idx[name]] = np.maximum(rs, ls)  # NaN if either is missing
    return out


def calibrate(norm: FloatArray, std: FloatArray, mode: UncertaintyMode, coverage: float
              ) -> tuple[float, float]:
    """Return (floor, factor) of one keypoint: bound = floor + factor · std (module rules).

    norm, std: (F,) error norms and reported stds [m] of its frames (NaN: missing); frames
    lacking either are left out of the per-frame fits. A keypoint never measured gets (0, 0).
    """
    e = norm[np.isfinite(norm)]
    if e.size == 0:
        return 0.0, 0.0
    if mode == "coverage":
        return float(np.quantile(e, coverage)), 0.0
    both = np.isfinite(norm) & np.isfinite(std) & (std > 0.0)
    if not both.any():
        return float(np.quantile(e, coverage)), 0.0
    e, s = norm[both], std[both]
    if mode == "per-frame":
        return 0.0, float(np.quantile(e / s, coverage))
    floors = np.maximum(np.quantile(e[None, :] - FACTOR_GRID[:, None] * s[None, :], coverage,
                                    axis=1), 0.0)
    mean_bound = floors + FACTOR_GRID * float(np.mean(s))
    best = int(np.argmin(mean_bound))
    return float(floors[best]), float(FACTOR_GRID[best])


def _calibrate_keypoints(norm: FloatArray, std: FloatArray, mode: UncertaintyMode,
                         coverage: float) -> tuple[FloatArray, FloatArray, FloatArray,
                                                   list[float | None], list[float | None]]:
    """Calibrate every keypoint's bounds from its error norms and reported stds (F, 18).

    Returns the coverage quantile (the bound where a frame reports no std), floor, factor
    (18,) and, per keypoint, the covered fraction and mean bound over its measured frames
    (None if never measured).
    """
    bound = np.array([float(np.nanquantile(norm[:, k], coverage))
                      if np.isfinite(norm[:, k]).any() else 0.0 for k in range(N_KEYPOINTS)])
    fits = [calibrate(norm[:, k], std[:, k], mode, coverage) for k in range(N_KEYPOINTS)]
    floor = np.array([f for f, _ in fits])
    factor = np.array([c for _, c in fits])
    per_frame = calibrated_bounds(std, floor, factor, bound)
    covered: list[float | None] = []
    mean_bound: list[float | None] = []
    for k in range(N_KEYPOINTS):
        seen = np.isfinite(norm[:, k])
        covered.append(float(np.mean(norm[seen, k] <= per_frame[seen, k] + 1e-12))
                       if seen.any() else None)
        mean_bound.append(float(np.mean(per_frame[seen, k])) if seen.any() else None)
    return bound, floor, factor, covered, mean_bound


def _lognormal_sigma(p50: float, p99: float) -> float:
    return max(math.log(max(p99, p50) / p50), 0.0) / Z99


def build_profile(eval_result: Mapping[str, Any], e2e_result: Mapping[str, Any] | None, *,
                  provenance: Mapping[str, Any], coverage: float = 0.95,
                  remove_bias: bool = False, run_s: float = 0.25,
                  dropout_rate_hz: float = 0.1, dropout_s: float = 0.2,
                  uncertainty: UncertaintyMode = "coverage") -> dict[str, Any]:
    """Return the profile JSON from an eval (and optionally an e2e bench) result.

    coverage: quantile of the measured error norms the reported k·σ covers; uncertainty: how
    k·σ is reported (module docstring: ``coverage``, ``per-frame``, ``per-frame-floor``; the
    per-frame modes need the eval's ``error_vectors_mm.std_mm``); remove_bias: subtract each
    joint's mean error (the OpenPose-vs-marker definition offset) before sampling.
    """
    ev = eval_result.get("error_vectors_mm")
    if not isinstance(ev, Mapping) or "joints" not in ev or "frames" not in ev:
        raise InputDataError("the eval JSON has no error_vectors_mm {joints, frames}: write it "
                             "with `hri eval perception --views cam01,cam04 --json FILE`")
    if not 0.5 <= coverage <= 1.0:
        raise InputDataError(f"coverage must lie in [0.5, 1], got {coverage}")
    if uncertainty not in UNCERTAINTY_MODES:
        raise InputDataError(f"unknown uncertainty mode {uncertainty!r}; accepted: "
                             f"{', '.join(UNCERTAINTY_MODES)}")
    err = map_to_coco18(list(ev["frames"]), list(ev["joints"])) * 1e-3
    std_rows = ev.get("std_mm")
    if std_rows is None:
        if uncertainty != "coverage":
            raise InputDataError(f"uncertainty mode {uncertainty!r} needs the eval's per-frame "
                                 f"error_vectors_mm.std_mm (re-run `hri eval perception`); "
                                 f"without it only 'coverage' is accepted")
        std = np.full(err.shape[:2], np.nan)
    else:
        if len(std_rows) != err.shape[0]:
            raise InputDataError(f"error_vectors_mm.std_mm has {len(std_rows)} frames, the "
                                 f"error vectors {err.shape[0]}: expected one per frame")
        std = map_std_to_coco18(list(std_rows), list(ev["joints"])) * 1e-3
    if err.shape[0] < 2:
        raise InputDataError(f"need at least 2 scored frames of error vectors, got "
                             f"{err.shape[0]}")
    if remove_bias:
        with np.errstate(invalid="ignore"):
            err = err - np.nanmean(err, axis=0, keepdims=True)
    norm = np.linalg.norm(err, axis=2)
    bound, floor, factor, covered, mean_bound = _calibrate_keypoints(norm, std, uncertainty,
                                                                     coverage)
    velocity = _velocity_section(eval_result, norm, uncertainty, coverage)
    frames_total = int(eval_result.get("frames", err.shape[0]))
    latency: dict[str, Any]
    if e2e_result is not None:
        stages = e2e_result.get("stages_ms", {})
        try:
            # the age of what the controller sees: camera frame → hitboxes at the controller
            # (stages the bench reports; a sum of p99s is a conservative p99)
            parts = [s for s in ("frame_age", "perception", "safety", "to_controller")
                     if s in stages] if "perception" in stages else ["perception", "safety"]
            p50 = sum(float(stages[s]["p50"]) for s in parts) * 1e-3
            p99 = sum(float(stages[s]["p99"]) for s in parts) * 1e-3
            n_in = (int(e2e_result["frames_in"]) if "frames_in" in e2e_result else
                    int(e2e_result["frames_taken"]) + int(e2e_result["frames_dropped_stale"])
                    + int(e2e_result.get("frames_unreadable", 0)))
            n_out = int(e2e_result["latency_ms"]["n"])
        except (KeyError, TypeError, ValueError) as exc:
            raise InputDataError(f"the e2e JSON lacks stages_ms.perception/safety p50/p99, "
                                 f"frames_taken/frames_dropped_stale (or frames_in) or "
                                 f"latency_ms.n: {exc}") from exc
        miss = max(0.0, 1.0 - n_out / max(n_in, 1))
        latency = {"source": "hri bench e2e: stages " + " + ".join(parts),
                   "rate_hz": float(e2e_result.get("input_hz", 30.0))}
    else:
        rate = float(eval_result.get("rate_hz") or 30.0)
        p50, p99 = 1.0 / rate, 2.0 / rate
        miss = 0.05
        latency = {"source": "hri eval perception rate only (1 and 2 frame times)",
                   "rate_hz": 30.0}
    latency |= {"p50_s": p50, "p99_s": p99, "log_sigma": _lognormal_sigma(p50, p99),
                "min_s": 0.5 * p50, "max_s": 1.0}
    scored_total = int(eval_result.get("scored_frames", frames_total))
    miss = max(miss, 1.0 - int(eval_result.get("subject_found_frames", scored_total))
               / max(scored_total, 1))
    cell = eval_result.get("cell")
    # a cell's eval (`hri eval cell`) samples at the cell's perception rate
    sample_rate = (float(cell["sample_rate_hz"]) if isinstance(cell, Mapping)
                   and "sample_rate_hz" in cell else SOURCE_RATE_HZ)
    return {
        "schema": SCHEMA,
        "provenance": dict(provenance),
        "source_rate_hz": sample_rate,
        "run_s": run_s,
        "coverage": coverage,
        "bias_removed": remove_bias,
        "keypoints": list(KEYPOINT_NAMES),
        "bound_m": [round(float(b), 4) for b in bound],
        # what the suite's perception model reports as k·σ (module docstring): per keypoint
        # bound = floor_m + std_factor · (that frame's reported std, std_frames_mm)
        "uncertainty": {
            "mode": uncertainty, "coverage": coverage,
            "floor_m": [round(float(x), 4) for x in floor],
            "std_factor": [round(float(x), 3) for x in factor],
            "covered_fraction": [None if c is None else round(c, 3) for c in covered],
            "mean_bound_m": [None if b is None else round(b, 4) for b in mean_bound],
            "source": ("each keypoint's coverage quantile of its error norm" if
                       uncertainty == "coverage" else "hri eval perception error_vectors_mm."
                       "std_mm: sqrt of the largest eigenvalue of the subject's reported "
                       "covariance, calibrated to the coverage on the measured frames")},
        "missed_keypoint_rate": [round(float(x), 4) for x in np.isnan(norm).mean(axis=0)],
        "error_mm_median": float(np.nanmedian(norm)) * 1e3,
        "error_mm_p90": float(np.nanquantile(norm, 0.9)) * 1e3,
        "latency": latency,
        "miss_prob": round(float(miss), 4),
        "dropouts": {"rate_hz": dropout_rate_hz, "duration_s": dropout_s,
                     "source": "not measured: the parametric model's figures"},
        # (F, 18, 3) [mm], whole millimetres (the eval rounds to 0.01 mm; 1 mm is far below
        # the errors' spread), null where the keypoint is missing.
        "error_frames_mm": [[None if not np.isfinite(v).all() else [round(float(x) * 1e3)
                                                                     for x in v]
                             for v in fr] for fr in err],
        # (F, 18) [mm] the pipeline's reported std per frame and keypoint, 0.1 mm, null where
        # missing (the per-frame modes' input)
        "std_frames_mm": [[None if not np.isfinite(x) else round(float(x) * 1e3, 1)
                           for x in row] for row in std],
    } | ({"velocity": velocity} if velocity is not None else {})


def _fill_nearest(values: FloatArray, need: NDArray[np.bool_]) -> FloatArray:
    """Fill rows (F, 18, ...) not finite where `need` (F, 18) from the nearest finite frame."""
    out = values.copy()
    finite: NDArray[np.bool_] = np.asarray(
        np.isfinite(values.reshape(values.shape[0], values.shape[1], -1)).all(axis=2), bool)
    for k in range(values.shape[1]):
        have = np.flatnonzero(finite[:, k])
        if have.size == 0:
            continue
        for f in np.flatnonzero(need[:, k] & ~finite[:, k]):
            out[f, k] = values[have[np.argmin(np.abs(have - f))], k]
    return out


def _velocity_section(eval_result: Mapping[str, Any], pos_norm: FloatArray,
                      uncertainty: UncertaintyMode, coverage: float) -> dict[str, Any] | None:
    """Return the profile's ``velocity`` section, or None when the eval has no velocities."""
    ve = eval_result.get("velocity_error_vectors_mps")
    if ve is None:
        return None
    if not isinstance(ve, Mapping) or not {"joints", "frames", "std_mps"} <= set(ve):
        raise InputDataError("the eval JSON's velocity_error_vectors_mps needs joints, frames "
                             "and std_mps (re-run `hri eval perception`)")
    verr = map_to_coco18(list(ve["frames"]), list(ve["joints"]))
    if verr.shape[0] != pos_norm.shape[0] or len(ve["std_mps"]) != verr.shape[0]:
        raise InputDataError(f"velocity_error_vectors_mps has {verr.shape[0]} frames and "
                             f"{len(ve['std_mps'])} std rows, the position errors "
                             f"{pos_norm.shape[0]}: expected one per scored frame")
    vstd = map_std_to_coco18(list(ve["std_mps"]), list(ve["joints"]))
    measured = np.isfinite(pos_norm)
    verr = _fill_nearest(verr, measured)
    vstd = _fill_nearest(vstd[:, :, None], measured)[:, :, 0]
    # a velocity error where the position is missing is never used: keep the two aligned
    verr = np.where(measured[:, :, None], verr, np.nan)
    vstd = np.where(measured, vstd, np.nan)
    vnorm = np.linalg.norm(verr, axis=2)
    bound, floor, factor, covered, mean_bound = _calibrate_keypoints(vnorm, vstd, uncertainty,
                                                                     coverage)
    return {
        "bound_mps": [round(float(b), 4) for b in bound],
        "uncertainty": {
            "mode": uncertainty, "coverage": coverage,
            "floor_mps": [round(float(x), 4) for x in floor],
            "std_factor": [round(float(x), 3) for x in factor],
            "covered_fraction": [None if c is None else round(c, 3) for c in covered],
            "mean_bound_mps": [None if b is None else round(b, 4) for b in mean_bound],
            "source": "hri eval perception velocity_error_vectors_mps.std_mps: sqrt of the "
                      "largest eigenvalue of the subject's reported velocity covariance"},
        "error_mps_median": float(np.nanmedian(vnorm)),
        "error_mps_p90": float(np.nanquantile(vnorm, 0.9)),
        "error_mps_p99": float(np.nanquantile(vnorm, 0.99)),
        # (F, 18, 3) [m/s], 0.001 m/s, null where the keypoint (position) is missing
        "error_frames_mps": [[None if not np.isfinite(v).all() else [round(float(x), 3)
                                                                      for x in v]
                              for v in fr] for fr in verr],
        # (F, 18) [m/s] the pipeline's reported velocity std, null where missing
        "std_frames_mps": [[None if not np.isfinite(x) else round(float(x), 4) for x in row]
                           for row in vstd],
    }


def sample_errors(profile: PerceptionProfile, rng: np.random.Generator, n_frames: int,
                  rate_hz: float) -> FloatArray:
    """Draw (n_frames, 18, 3) keypoint errors [m] (NaN: missed) for frames at rate_hz.

    The measured frames `sample_frames` draws; `PerceptionProfile.bounds` of the same indices
    gives what each frame reports.
    """
    out: FloatArray = profile.errors[sample_frames(profile, rng, n_frames, rate_hz)]
    return out


def sample_frames(profile: PerceptionProfile, rng: np.random.Generator, n_frames: int,
                  rate_hz: float) -> IntArray:
    """Draw which measured frame (n_frames,) each suite frame at rate_hz replays.

    Whole runs of consecutive measured frames, stepped at the suite's frame period (module
    docstring); F measured frames at `source_rate_hz`.
    """
    f_src = profile.errors.shape[0]
    step = profile.source_rate_hz / rate_hz
    run = max(1, int(round(profile.run_s * rate_hz)))
    span = min((run - 1) * step, f_src - 1)  # source frames one run covers
    run = min(run, int(span / step) + 1) if step > 0 else run
    out = np.empty(n_frames, dtype=np.int64)
    k = 0
    while k < n_frames:
        start = rng.uniform(0.0, f_src - 1 - span)
        idx = np.minimum(np.round(start + step * np.arange(run)).astype(np.int64), f_src - 1)
        m = min(run, n_frames - k)
        out[k:k + m] = idx[:m]
        k += m
    return out


def sample_latencies(profile: PerceptionProfile, rng: np.random.Generator, n: int
                     ) -> FloatArray:
    """Draw n perception latencies [s] (log-normal through p50/p99, clipped)."""
    x = profile.latency_median_s * np.exp(profile.latency_log_sigma * rng.standard_normal(n))
    out: FloatArray = np.clip(x, profile.latency_min_s, profile.latency_max_s)
    return out
