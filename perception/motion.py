"""Image motion of keypoints: pyramidal Lucas–Kanade flow per view, for the Kalman's displacements.

Between the 2D keypoint source (the pose network, KCF-carried boxes) and the 3D Kalman: each
view's grey working image is made once per frame and kept for the next one; every box track's
keypoints of the previous frame are followed to this frame and back (forward–backward round
trip, `cv2.calcOpticalFlowPyrLK`, all of a view's keypoints in one call), so a keypoint whose
window lost its texture (clothing, the trunk) or straddles an occluding edge is rejected rather
than measured. A surviving keypoint gives (i) its position in this frame, which carries the
keypoints of a view the network skipped, and (ii) its displacement in undistorted pixels,
which `displacements` turns into a linear measurement of the 3D keypoint's motion through the
camera's 2×3 projection Jacobian, with the measured gain and noise of `FlowNoise`.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from hri.core.messages import N_KEYPOINTS
from perception.calibration import CameraModel

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]
Image = NDArray[np.uint8]

DEFAULT_FLOW_NOISE = Path(__file__).resolve().with_name("flow_noise.json")


@dataclass(frozen=True)
class FlowNoise:
    """Measured model of one view's keypoint displacement: du = gain · du_true + noise.

    image_height_px: working image height the figures were measured at (pixels scale with the
    height); gain: (18,) measured flow displacement / reference displacement per keypoint (flow
    under-measures: windows straddle limb edges, cloth slides over the joint); speed_edges_px:
    ascending displacement magnitudes [px per frame pair] splitting the speed regimes;
    sigma_px: (18, regimes) per-axis noise std [px] in each regime; correlation: lag-1
    correlation of a keypoint's displacement errors from one frame to the next (cloth and
    texture move with the limb for several frames) — the filter, which takes each
    measurement's error as new, fuses them with variance σ²·(1 + ρ)/(1 − ρ), what a run of
    such errors leaves of a mean; source: provenance.
    """

    image_height_px: int = 480
    gain: tuple[float, ...] = (1.0,) * N_KEYPOINTS
    speed_edges_px: tuple[float, ...] = ()
    sigma_px: tuple[tuple[float, ...], ...] = ((1.0,),) * N_KEYPOINTS
    correlation: float = 0.0
    source: str = "unmeasured"

    def __post_init__(self) -> None:
        if self.image_height_px <= 0:
            raise InputDataError(f"FlowNoise.image_height_px is {self.image_height_px}; "
                                 "accepted: > 0")
        if len(self.gain) != N_KEYPOINTS or not all(0.0 < g <= 2.0 for g in self.gain):
            raise InputDataError(f"FlowNoise.gain must be {N_KEYPOINTS} values in (0, 2], "
                                 f"got {self.gain!r}")
        edges = self.speed_edges_px
        if any(not b > a for a, b in zip(edges, edges[1:], strict=False)) \
                or any(e <= 0 for e in edges):
            raise InputDataError(f"FlowNoise.speed_edges_px must ascend and be > 0, got {edges}")
        if len(self.sigma_px) != N_KEYPOINTS or any(
                len(row) != len(edges) + 1 or not all(s > 0 for s in row)
                for row in self.sigma_px):
            raise InputDataError(f"FlowNoise.sigma_px must be {N_KEYPOINTS} rows of "
                                 f"{len(edges) + 1} values > 0 (one per speed regime)")
        if not 0.0 <= self.correlation < 1.0:
            raise InputDataError(f"FlowNoise.correlation is {self.correlation}; accepted: "
                                 "[0, 1)")

    def sigma(self, magnitude_px: FloatArray, image_height_px: int) -> FloatArray:
        """Per-axis noise std [px] (18,) of displacements of magnitude (18,) [px] at a height."""
        s = image_height_px / self.image_height_px
        regime = np.searchsorted(np.asarray(self.speed_edges_px) * s,
                                 np.nan_to_num(magnitude_px, nan=0.0))
        rho = self.correlation
        out: FloatArray = np.asarray(self.sigma_px)[np.arange(N_KEYPOINTS), regime] * s \
            * np.sqrt((1.0 + rho) / (1.0 - rho))
        return out

    def to_json(self) -> dict[str, Any]:
        """Return the JSON form `flow_noise_from_json` reads."""
        return {"image_height_px": self.image_height_px, "gain": list(self.gain),
                "speed_edges_px": list(self.speed_edges_px),
                "sigma_px": [list(r) for r in self.sigma_px],
                "correlation": self.correlation, "source": self.source}


def flow_noise_from_json(data: Mapping[str, Any], where: str = "<data>") -> FlowNoise:
    """Build a `FlowNoise` from its JSON form; a malformed one is refused by name."""
    try:
        return FlowNoise(image_height_px=int(data["image_height_px"]),
                         gain=tuple(float(g) for g in data["gain"]),
                         speed_edges_px=tuple(float(e) for e in data["speed_edges_px"]),
                         sigma_px=tuple(tuple(float(s) for s in row)
                                        for row in data["sigma_px"]),
                         correlation=float(data.get("correlation", 0.0)),
                         source=str(data.get("source", where)))
    except (KeyError, TypeError, ValueError) as exc:
        raise InputDataError(f"flow noise model {where} is malformed ({exc!r}); accepted: "
                             "image_height_px, gain (18), speed_edges_px, sigma_px (18 rows), "
                             "correlation") from exc


@lru_cache(maxsize=8)
def load_flow_noise(path: str | Path = DEFAULT_FLOW_NOISE) -> FlowNoise:
    """Read a measured flow noise model (`tools/flow_noise.py` writes it)."""
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise InputDataError(f"flow noise model {p} cannot be read: {exc}") from exc
    return flow_noise_from_json(data, str(p))


@dataclass(frozen=True)
class MotionParams:
    """Flow settings.

    window_px: LK window side [px of the working image]; levels: pyramid levels above the
    base; fb_max_px: largest forward–backward round-trip error [px]; margin: the flow works
    on the region around the keypoints, grown by this fraction of the image height (the
    motion it can follow); min_eig: LK's smallest eigenvalue of the window's gradient matrix
    (per pixel, OpenCV's minEigThreshold), below which a window has too little texture;
    start_gate_px: a flow that starts farther than this from where its 3D keypoint was [px]
    measures something else (another limb, a left/right swap) and is dropped; gate:
    Mahalanobis² gate of one view's displacement in the Kalman; fuse: fuse displacements into
    the Kalman (False: measure them only, as the noise model's tool does); noise: the
    measured displacement model.
    """

    window_px: int = 9
    levels: int = 3
    fb_max_px: float = 0.5
    margin: float = 0.05
    min_eig: float = 1e-3
    start_gate_px: float = 12.0
    gate: float = 13.816
    fuse: bool = True
    noise: FlowNoise = field(default_factory=lambda: load_flow_noise())

    def __post_init__(self) -> None:
        if not 0.0 <= self.margin <= 1.0:
            raise InputDataError(f"MotionParams.margin is {self.margin}; accepted: [0, 1]")
        if self.window_px < 3 or self.window_px % 2 == 0:
            raise InputDataError(f"MotionParams.window_px is {self.window_px}; accepted: odd "
                                 ">= 3")
        if not 0 <= self.levels <= 6:
            raise InputDataError(f"MotionParams.levels is {self.levels}; accepted: 0..6")
        for name in ("fb_max_px", "min_eig", "start_gate_px", "gate"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputDataError(f"MotionParams.{name} is {v}; accepted: > 0")


@dataclass(frozen=True)
class KeypointFlow:
    """One box track's keypoints followed from the previous frame (t0_s) to this one (t1_s).

    start_px / end_px: (K, 2) distorted pixels of the working image (NaN where not followed);
    ok: (K,) passed LK and the round trip; du_px: (K, 2) displacement in undistorted pixels.
    """

    start_px: FloatArray
    end_px: FloatArray
    ok: BoolArray
    du_px: FloatArray
    t0_s: float
    t1_s: float


@dataclass
class _ViewState:
    grey: Image
    stamp_s: float


def grey_image(image: Image) -> Image:
    """Return the grey image the flow works on (made once per frame, used by two flows).

    OpenCV's Python binding takes no prebuilt pyramid for sparse LK (its InputArray is one
    image), so each call rebuilds the pyramids of its crops; the crops keep that small.
    """
    grey = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    return np.asarray(grey, dtype=np.uint8)


def follow(prev: Image, nxt: Image, points_px: FloatArray,
           params: MotionParams) -> tuple[FloatArray, BoolArray]:
    """Follow points (N, 2) [px of these images] from grey image prev to nxt, and back.

    Only the region around the points (grown by the margin and the pyramid's reach) is
    searched. Returns their positions in nxt (N, 2) (NaN where lost) and which passed LK both
    ways with a round-trip error of at most fb_max_px.
    """
    pts = np.asarray(points_px, dtype=np.float64).reshape(-1, 2)
    n = len(pts)
    end = np.full((n, 2), np.nan)
    ok = np.all(np.isfinite(pts), axis=1)
    if not ok.any():
        return end, np.zeros(n, dtype=bool)
    h, w = prev.shape[:2]
    grow = params.margin * h + params.window_px * 2**params.levels
    lo = np.maximum(np.floor(pts[ok].min(axis=0) - grow), 0).astype(int)
    hi = np.minimum(np.ceil(pts[ok].max(axis=0) + grow), [w, h]).astype(int)
    if np.any(hi - lo < params.window_px):
        return end, np.zeros(n, dtype=bool)
    crop = (slice(lo[1], hi[1]), slice(lo[0], hi[0]))
    a, b = np.ascontiguousarray(prev[crop]), np.ascontiguousarray(nxt[crop])
    p0 = (pts[ok] - lo).astype(np.float32).reshape(-1, 1, 2)
    win = (params.window_px, params.window_px)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 0.01)
    kw: dict[str, Any] = {"winSize": win, "maxLevel": params.levels, "criteria": criteria,
                          "minEigThreshold": params.min_eig}
    p1, st1, _ = cv2.calcOpticalFlowPyrLK(a, b, p0, None, **kw)
    p0b, st0, _ = cv2.calcOpticalFlowPyrLK(b, a, p1, None, **kw)
    fb = np.linalg.norm((p0b - p0).reshape(-1, 2), axis=1)
    good = (st1.reshape(-1) == 1) & (st0.reshape(-1) == 1) & (fb <= params.fb_max_px)
    idx = np.flatnonzero(ok)
    end[idx[good]] = p1.reshape(-1, 2)[good].astype(np.float64) + lo
    ok[idx[~good]] = False
    return end, ok


class MotionStage:
    """Keeps each view's previous grey image; follows box tracks' keypoints frame to frame.

    cameras: the working-size cameras (undistortion of the displacements).
    """

    def __init__(self, cameras: Sequence[CameraModel], params: MotionParams | None = None
                 ) -> None:
        self.params = params if params is not None else MotionParams()
        self.cameras = {c.name: c for c in cameras}
        self._views: dict[str, _ViewState] = {}
        self.counters: dict[str, int] = {"followed": 0, "lost": 0}

    def step(self, images: Mapping[str, Image], stamp_s: float,
             points: Mapping[str, Mapping[int, FloatArray]]) -> dict[str, dict[int, KeypointFlow]]:
        """Follow each view's points from the previous frame to this one.

        images: view → working image; points: view → box track id → keypoints (K, 2) [px] of
        the previous frame (NaN: none). Returns view → box track id → its flow (views without
        a previous frame of the same size give none).
        """
        out: dict[str, dict[int, KeypointFlow]] = {}
        for name, cam in self.cameras.items():
            image = images.get(name)
            if image is None:
                continue
            grey = grey_image(image)
            prev = self._views.get(name)
            self._views[name] = _ViewState(grey, stamp_s)
            tracks = points.get(name, {})
            if prev is None or not tracks or prev.grey.shape != grey.shape \
                    or not stamp_s > prev.stamp_s:
                continue
            ids = list(tracks)
            starts = [np.asarray(tracks[i], dtype=np.float64).reshape(-1, 2) for i in ids]
            end, ok = follow(prev.grey, grey, np.concatenate(starts), self.params)
            du = cam.undistort_points(end, output="pixel") - cam.undistort_points(
                np.concatenate(starts), output="pixel")
            self.counters["followed"] += int(ok.sum())
            self.counters["lost"] += int(sum(np.isfinite(s).all(axis=1).sum() for s in starts)
                                         - ok.sum())
            view_out: dict[int, KeypointFlow] = {}
            at = 0
            for i, st in zip(ids, starts, strict=True):
                sl = slice(at, at + len(st))
                at += len(st)
                view_out[i] = KeypointFlow(st, end[sl], ok[sl], np.where(ok[sl, None], du[sl],
                                                                         np.nan),
                                           prev.stamp_s, stamp_s)
            out[name] = view_out
        return out

    def forget(self) -> None:
        """Drop the kept images (the next frame measures no motion)."""
        self._views.clear()


class _KeypointTrack(Protocol):
    track_id: int
    keypoints_px: FloatArray


class _CarriedTrack(_KeypointTrack, Protocol):
    box: tuple[float, float, float, float]
    kcf_xy: tuple[float, float]


def carry_tracks(tracks: Sequence[_CarriedTrack], flows: Mapping[int, KeypointFlow],
                 min_points: int = 3, *, rigid: bool = False) -> set[int]:
    """Move the box tracks the flow followed well, in place of a KCF update.

    A track with at least min_points followed keypoints: those go where the flow put them
    (rigid: they too move by the median, the pose kept as it was last measured), the others,
    the box and KCF's reference corner (so a later KCF update counts only its own motion) by
    their median displacement. Returns the ids of the tracks moved; the others are left for
    KCF (then `carry_keypoints`).
    """
    moved: set[int] = set()
    for t in tracks:
        flow = flows.get(t.track_id)
        if flow is None or int(flow.ok.sum()) < min_points:
            continue
        d = np.median(flow.end_px[flow.ok] - flow.start_px[flow.ok], axis=0)
        dx, dy = float(d[0]), float(d[1])
        t.keypoints_px = t.keypoints_px + d if rigid \
            else np.where(flow.ok[:, None], flow.end_px, t.keypoints_px + d)
        x0, y0, x1, y1 = t.box
        t.box = (x0 + dx, y0 + dy, x1 + dx, y1 + dy)
        t.kcf_xy = (t.kcf_xy[0] + dx, t.kcf_xy[1] + dy)
        moved.add(t.track_id)
    return moved


def carry_keypoints(tracks: Sequence[_KeypointTrack], flows: Mapping[int, KeypointFlow]
                    ) -> None:
    """Put the followed keypoints of box tracks where the flow took them (after KCF's shift)."""
    for t in tracks:
        flow = flows.get(t.track_id)
        if flow is not None and flow.ok.any():
            t.keypoints_px = np.where(flow.ok[:, None], flow.end_px, t.keypoints_px)


def projection_jacobian(cam: CameraModel, p_world: FloatArray) -> FloatArray:
    """d(undistorted pixel)/d(world point) (N, 2, 3) [px/m] at points (N, 3) [m].

    u = K₂ₓ₂ (x/z, y/z) + c with (x, y, z) = R p + t; NaN behind the camera.
    """
    p_cam = cam.to_camera(np.asarray(p_world, dtype=np.float64).reshape(-1, 3))
    x, y, z = p_cam[:, 0], p_cam[:, 1], p_cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(z > 0, 1.0 / z, np.nan)
    d = np.zeros((len(p_cam), 2, 3))
    d[:, 0, 0] = inv
    d[:, 0, 2] = -x * inv**2
    d[:, 1, 1] = inv
    d[:, 1, 2] = -y * inv**2
    out: FloatArray = cam.K[:2, :2] @ d @ cam.R
    return out


@dataclass(frozen=True)
class Displacement:
    """One view's displacement measurements of a 3D track's keypoints (`update_displacement`).

    H_px: (K, 2, 3) gain · projection Jacobian [px/m]; dz_px: (K, 2) [px]; R_px2: (K, 2, 2)
    [px²]; valid: (K,); t0_s / t1_s: the frames the displacement spans [s].
    """

    H_px: FloatArray
    dz_px: FloatArray
    R_px2: FloatArray
    valid: BoolArray
    t0_s: float
    t1_s: float


def displacements(cam: CameraModel, flow: KeypointFlow, position: FloatArray,
                  previous: FloatArray, known: BoolArray, params: MotionParams) -> Displacement:
    """Turn a box track's flow in one view into measurements of its 3D track's motion.

    position: the track's predicted keypoints (K, 3) [m] (where the Jacobian is taken);
    previous: the keypoints at the flow's start (K, 3) [m], the Kalman's clone; known: (K,)
    where both are the track's. A flow that starts farther than start_gate_px from the
    previous keypoint's projection is another body part's motion and is not used.
    """
    noise = params.noise
    H = projection_jacobian(cam, position) * np.asarray(noise.gain)[:, None, None]
    start_err = np.linalg.norm(cam.project(previous) - flow.start_px, axis=1)
    with np.errstate(invalid="ignore"):
        valid = flow.ok & known & (start_err <= params.start_gate_px) \
            & np.all(np.isfinite(H.reshape(len(H), -1)), axis=1)
    sigma = noise.sigma(np.linalg.norm(flow.du_px, axis=1), cam.image_size[1])
    R = (sigma**2)[:, None, None] * np.eye(2)
    return Displacement(H, np.where(valid[:, None], flow.du_px, 0.0), R, np.asarray(valid),
                        flow.t0_s, flow.t1_s)


def flow_velocity(measurements: Sequence[Displacement]) -> tuple[FloatArray, BoolArray]:
    """Velocity (K, 3) [m/s] by weighted least squares over the views' displacements / dt.

    Valid (K,) where the views' Jacobians determine all three axes (two views or more): the
    flow alone, without the Kalman (for the evaluation of what each part contributes).
    """
    k = len(measurements[0].valid) if measurements else N_KEYPOINTS
    dt = measurements[0].t1_s - measurements[0].t0_s if measurements else 0.0
    if not dt > 0 or any(m.t1_s - m.t0_s != dt for m in measurements):
        return np.zeros((k, 3)), np.zeros(k, dtype=bool)
    A = np.zeros((k, 3, 3))
    b = np.zeros((k, 3))
    views = np.zeros(k, dtype=np.int64)
    for m in measurements:
        w = np.where(m.valid[:, None, None], np.linalg.inv(m.R_px2), 0.0)
        Ht = np.nan_to_num(m.H_px).transpose(0, 2, 1)
        A += Ht @ w @ np.nan_to_num(m.H_px)
        b += np.einsum("kij,kjl,kl->ki", Ht, w, m.dz_px)
        views += m.valid
    ok = views >= 2
    v = np.zeros((k, 3))
    if ok.any():
        v[ok] = np.linalg.solve(A[ok], b[ok][:, :, None])[:, :, 0] / dt
    return v, ok
