"""Measuring the flow stage against a recording's reference skeleton (evaluation, not runtime).

`collect` steps the people pipeline with the flow measured but not fused and pairs each
subject keypoint's displacement in each view with the reference's: the reference keypoint at
the two frames projected through the same (working-size) camera, in undistorted pixels.
`fit_noise` turns the pairs into the `FlowNoise` the Kalman fuses with: per keypoint the gain
(total least squares of measured on reference displacement, refitted without the samples
beyond the 99.9 % gate of what is left) and per keypoint and speed regime the per-axis RMS of
what is left over every sample — the errors' tails are heavy (|residual| p99 2.5× a Gaussian's
of the same median) and the filter's gate, on the innovation's larger covariance, lets most of
them in — plus their lag-1 correlation. Keypoints the reference lacks (eyes, ears) take the
nose's figures.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES, N_KEYPOINTS
from perception.builder import RunOptions, make_estimators, make_top_down
from perception.motion import FlowNoise, MotionParams
from perception.people import PeoplePipeline
from perception.recording import TRC_TO_COCO18, open_recording

FloatArray = NDArray[np.float64]
CHI2_2DOF_999 = 13.816
# keypoints the reference has no marker for → the one whose figures they take
_STAND_IN = {"r_eye": "nose", "l_eye": "nose", "r_ear": "nose", "l_ear": "nose"}


@dataclass(frozen=True)
class FlowSamples:
    """Paired displacements of the subject's keypoints, one row per (frame, view, keypoint).

    frame: (N,) frame index the displacement ends at; keypoint: (N,) COCO-18 index; view: (N,)
    view names; measured_px / reference_px: (N, 2) undistorted displacement [px] (measured
    NaN where the flow was lost or rejected); image_height_px: working height.
    """

    frame: NDArray[np.int64]
    keypoint: NDArray[np.int64]
    view: tuple[str, ...]
    measured_px: FloatArray
    reference_px: FloatArray
    image_height_px: int


def collect(recording: Path, views: Sequence[str] | None, options: RunOptions,
            start: int = 0, stop: int | None = None) -> FlowSamples:
    """Run the pipeline (flow measured, not fused) and pair its displacements with the reference."""
    cfg = options.config
    motion = cfg.motion if cfg.motion is not None else MotionParams()
    options = replace(options, config=replace(cfg, motion=replace(motion, fuse=False)))
    rec = open_recording(recording, views=views)
    names, ref = rec.reference_world()
    ref_of = {c: names.index(t) for t, c in TRC_TO_COCO18.items() if t in names}
    kp = np.array([KEYPOINT_NAMES.index(c) for c in ref_of])
    cols = list(ref_of.values())
    rows_f: list[NDArray[np.int64]] = []
    rows_k: list[NDArray[np.int64]] = []
    rows_v: list[str] = []
    meas: list[FloatArray] = []
    refd: list[FloatArray] = []
    period = 1.0 / rec.info.fps
    with PeoplePipeline(rec.rig, make_estimators(options), options.config,
                        top_down=make_top_down(options)) as pipe:
        cams = {c.name: c for c in pipe.cameras}
        height = pipe.cameras[0].image_size[1]
        for frame in rec.frames(start=start, stop=stop):
            res = pipe.step(frame)
            if res.subject_id is None or res.subject_id not in res.displacements:
                continue
            t1 = frame.frame_index + rec.info.reference_frame_offset
            for name, d in res.displacements[res.subject_id].items():
                t0 = t1 - int(round((d.t1_s - d.t0_s) / period))
                if not (t0 >= 0 and t1 < len(ref)):
                    continue
                P = cams[name].P
                pts = np.stack([ref[t0, cols], ref[t1, cols]])  # (2, J, 3)
                h = np.concatenate([pts, np.ones((2, len(cols), 1))], axis=2) @ P.T
                uv = h[..., :2] / h[..., 2:]
                ok = d.valid[kp]
                rows_f.append(np.full(len(kp), frame.frame_index))
                rows_k.append(kp)
                rows_v.extend([name] * len(kp))
                meas.append(np.where(ok[:, None], d.dz_px[kp], np.nan))
                refd.append(uv[1] - uv[0])
    if not rows_k:
        raise InputDataError(f"recording {recording}: the subject never had a flow "
                             "measurement; nothing to fit")
    return FlowSamples(np.concatenate(rows_f), np.concatenate(rows_k), tuple(rows_v),
                       np.concatenate(meas), np.concatenate(refd), height)


def _slope(du: FloatArray, ref: FloatArray) -> float:
    """Slope of du on ref by total least squares: both are noisy.

    Ordinary least squares of du on ref is pulled towards 0 by the reference's own noise
    (errors in variables); that alone reads as a flow that under-measures.
    """
    x, y = ref.ravel(), du.ravel()
    sxx, syy, sxy = float(x @ x), float(y @ y), float(x @ y)
    if sxy <= 0:
        return 1.0
    return (syy - sxx + float(np.hypot(syy - sxx, 2 * sxy))) / (2 * sxy)


def _gated_fit(du: FloatArray, ref: FloatArray, iterations: int = 4
               ) -> tuple[float, FloatArray]:
    """Gain and the mask of samples within the 99.9 % gate of the per-axis residual std."""
    keep = np.ones(len(du), dtype=bool)
    gain = 1.0
    for _ in range(iterations):
        gain = _slope(du[keep], ref[keep]) if keep.any() else 1.0
        r = du - gain * ref
        sigma = _rms(r[keep]) if keep.any() else _robust(r)
        keep = np.sum(r**2, axis=1) <= CHI2_2DOF_999 * sigma**2
    return min(max(gain, 0.05), 2.0), keep


def _rms(r: FloatArray) -> float:
    return float(np.sqrt(np.mean(r**2))) if len(r) else float("nan")


def _robust(r: FloatArray) -> float:
    return float(1.4826 * np.median(np.abs(r - np.median(r, axis=0)))) if len(r) else 1.0


def fit_noise(samples: FlowSamples, speed_edges_px: Sequence[float] = (1.0, 3.0),
              min_samples: int = 30, source: str = "") -> tuple[FlowNoise, dict[str, Any]]:
    """Fit the gain per keypoint and the noise std per keypoint and speed regime.

    A regime is set by the measured displacement's magnitude (what the filter knows); a cell
    with fewer than min_samples accepted samples takes the pooled figure of its regime.
    Returns the model and a summary (samples, rejection rate, gain, std per keypoint).
    """
    edges = np.asarray(speed_edges_px, dtype=np.float64)
    offered = np.isfinite(samples.reference_px).all(axis=1)
    have = offered & np.isfinite(samples.measured_px).all(axis=1)
    du, ref, k = samples.measured_px[have], samples.reference_px[have], samples.keypoint[have]
    regime = np.searchsorted(edges, np.linalg.norm(du, axis=1))
    n_reg = len(edges) + 1
    pooled_gain, pooled_keep = _gated_fit(du, ref)
    pooled_r = du - pooled_gain * ref
    pooled_sigma = [_rms(pooled_r[regime == j]) for j in range(n_reg)]
    if not all(np.isfinite(pooled_sigma)):
        raise InputDataError(f"flow noise: a speed regime of {list(edges)} px has no samples; "
                             "accepted: edges that every regime's samples reach")
    gain = np.full(N_KEYPOINTS, pooled_gain)
    sigma = np.tile(np.asarray(pooled_sigma), (N_KEYPOINTS, 1))
    per: dict[str, Any] = {}
    for name in KEYPOINT_NAMES:
        if name in _STAND_IN:
            continue
        i = KEYPOINT_NAMES.index(name)
        m = k == i
        asked = int((offered & (samples.keypoint == i)).sum())
        if int(m.sum()) >= min_samples:
            g, _ = _gated_fit(du[m], ref[m])
            gain[i] = g
            r = du[m] - g * ref[m]
            for j in range(n_reg):
                cell = regime[m] == j
                if int(cell.sum()) >= min_samples:
                    sigma[i, j] = _rms(r[cell])
        per[name] = {"offered": asked, "measured": int(m.sum()),
                     "rejected_fraction": 1.0 - int(m.sum()) / asked if asked else None,
                     "gain": float(gain[i]), "sigma_px": [float(x) for x in sigma[i]]}
    rho = _lag1_correlation(samples, np.asarray(have, dtype=bool), gain)
    for name, like in _STAND_IN.items():
        gain[KEYPOINT_NAMES.index(name)] = gain[KEYPOINT_NAMES.index(like)]
        sigma[KEYPOINT_NAMES.index(name)] = sigma[KEYPOINT_NAMES.index(like)]
    model = FlowNoise(image_height_px=samples.image_height_px,
                      gain=tuple(float(g) for g in gain),
                      speed_edges_px=tuple(float(e) for e in edges),
                      sigma_px=tuple(tuple(float(s) for s in row) for row in sigma),
                      correlation=rho, source=source)
    summary = {"samples_offered": int(offered.sum()), "samples_measured": int(have.sum()),
               "rejected_fraction": 1.0 - int(have.sum()) / max(1, int(offered.sum())),
               "pooled_gain": pooled_gain, "lag1_correlation": rho, "pooled_sigma_px": pooled_sigma,
               "gated_fraction": 1.0 - float(pooled_keep.mean()) if len(pooled_keep) else None,
               "per_keypoint": per}
    return model, summary


def _lag1_correlation(samples: FlowSamples, have: NDArray[np.bool_], gain: FloatArray
                      ) -> float:
    """Correlation of one keypoint-view's residual with the next frame's (pooled, >= 0)."""
    r = samples.measured_px - gain[samples.keypoint][:, None] * samples.reference_px
    at = {(v, int(k), int(f)): i for i, (v, k, f) in
          enumerate(zip(samples.view, samples.keypoint, samples.frame, strict=True)) if have[i]}
    pairs = [(i, at[(v, k, f + 1)]) for (v, k, f), i in at.items() if (v, k, f + 1) in at]
    if len(pairs) < 30:
        return 0.0
    a = np.concatenate([r[i] for i, _ in pairs])
    b = np.concatenate([r[j] for _, j in pairs])
    return float(min(max(np.corrcoef(a, b)[0, 1], 0.0), 0.95))


def speed_ratio(samples: FlowSamples, keypoints: Iterable[int] | None = None) -> float:
    """Measured / reference displacement magnitude (medians' ratio) over the measured samples."""
    ok = np.isfinite(samples.measured_px).all(axis=1) & np.isfinite(samples.reference_px).all(1)
    if keypoints is not None:
        ok &= np.isin(samples.keypoint, list(keypoints))
    m = np.linalg.norm(samples.measured_px[ok], axis=1)
    r = np.linalg.norm(samples.reference_px[ok], axis=1)
    return float(np.sum(m) / np.sum(r)) if r.size and np.sum(r) > 0 else float("nan")
