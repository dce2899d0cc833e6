"""Top-down 2D keypoint refiner: BlazePose's landmark network on one person's box, in COCO-18.

A second opinion next to the bottom-up MobileNet-thin network: given a person's box (or the
region its previous landmarks predict), MediaPipe's BlazePose landmark model (Apache-2.0, the
`.tflite` files of the npm package `@mediapipe/pose`) returns 33 body landmarks; they are
mapped to COCO-18 pixels of the original image. OpenVINO reads the TFLite file directly: no
TensorFlow, no MediaPipe runtime. Measured on the Pose2Sim "Balancing" views (Z3 notes): alone
it has a higher median error than our network against OpenPose but 2-4x fewer gross errors, so
`fuse_keypoints` keeps our joints and takes BlazePose's where ours are missing or far off
(offline: 2D gross errors 28 -> 14-18 %). A prototype: not wired into the pipeline, where a
first try (every detection refined and fused) lowered the MPJPE but lost the subject in some
frames (Z3 notes).

Facts of the model (read from the file and MediaPipe's graph configs): input `input_1`
(1, 256, 256, 3) RGB float in [0, 1], a square crop of the person (MediaPipe: side = 1.25 x
the ROI, rotated so the body is upright); outputs `Identity` (1, 195) = 39 x (x, y, z,
visibility logit, presence logit) with x, y in input pixels (0 at the crop's top-left edge),
`Identity_1` (1, 1) person presence in [0, 1], `Identity_3` (1, 64, 64, 39) heatmap logits.
Landmarks 33 and 34 are the auxiliary ROI points of MediaPipe's tracking: the next crop is
centred on 33 with side 2|34 - 33| x 1.25, rotated so 33 -> 34 points up.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Final, Literal

import cv2
import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices
from perception.pose.backend import WEIGHTS_DIR, Precision, check_image, compile_cpu_model
from perception.pose.skeleton import N_PARTS, CocoPart
from perception.pose.types import check_box

FloatArray = NDArray[np.float64]

LandmarkVariant = Literal["full", "heavy"]
LANDMARK_PATHS: dict[LandmarkVariant, Path] = {
    "full": WEIGHTS_DIR / "pose_landmark_full.tflite",
    "heavy": WEIGHTS_DIR / "pose_landmark_heavy.tflite",
}
NET_SIZE: Final = 256  # input side [px]
N_LANDMARKS: Final = 33  # body landmarks (39 rows with the 6 auxiliary ones)
ROI_SCALE: Final = 1.25  # MediaPipe's crop enlargement of a person's region
# COCO-18 part -> BlazePose landmark (the neck, absent in BlazePose, is the shoulders' mean).
BLAZEPOSE_OF_COCO: Final[dict[CocoPart, int]] = {
    CocoPart.NOSE: 0, CocoPart.R_SHOULDER: 12, CocoPart.R_ELBOW: 14, CocoPart.R_WRIST: 16,
    CocoPart.L_SHOULDER: 11, CocoPart.L_ELBOW: 13, CocoPart.L_WRIST: 15, CocoPart.R_HIP: 24,
    CocoPart.R_KNEE: 26, CocoPart.R_ANKLE: 28, CocoPart.L_HIP: 23, CocoPart.L_KNEE: 25,
    CocoPart.L_ANKLE: 27, CocoPart.R_EYE: 5, CocoPart.L_EYE: 2, CocoPart.R_EAR: 8,
    CocoPart.L_EAR: 7,
}
_AUX_CENTRE, _AUX_SCALE = 33, 34
# Fitted on the Balancing views (frames 0-49 vs 50-99, both ways: 0.09-0.11 and 0.05-0.20):
# BlazePose's hips sit lower and closer together than OpenPose's.
HIP_RAISE: Final = 0.10  # of the hip-mid -> shoulder-mid vector
HIP_WIDEN: Final = 0.10  # of the hip-mid -> hip vector


@dataclass(frozen=True)
class LandmarkRoi:
    """A square crop of the image for the landmark network.

    centre_px: (x, y) of the crop centre in image pixels (pixel centres at integers);
    side_px: crop side [px]; rotation_rad: rotation of the crop's axes in the image (y down,
    positive turns the crop's up direction towards +x), 0 for an upright person.
    """

    centre_px: tuple[float, float]
    side_px: float
    rotation_rad: float = 0.0

    def __post_init__(self) -> None:
        values = (*self.centre_px, self.side_px, self.rotation_rad)
        if len(self.centre_px) != 2 or not all(np.isfinite(v) for v in values):
            raise InputDataError(f"LandmarkRoi {self!r}: centre (x, y), side and rotation must "
                                 "be finite numbers")
        if self.side_px <= 1.0:
            raise InputDataError(f"LandmarkRoi side {self.side_px} px; accepted: > 1 px")

    @classmethod
    def from_box(cls, box_xyxy: tuple[float, float, float, float],
                 scale: float = ROI_SCALE) -> LandmarkRoi:
        """Upright square around a person's (x0, y0, x1, y1) keypoint box, scale x its long side."""
        x0, y0, x1, y1 = check_box(box_xyxy)
        if max(x1 - x0, y1 - y0) <= 0:
            raise InputDataError(f"box {box_xyxy!r} is empty; expected a positive width or "
                                 "height")
        if not scale > 0:
            raise InputDataError(f"ROI scale {scale}; accepted: > 0")
        return cls(((x0 + x1) / 2, (y0 + y1) / 2), scale * max(x1 - x0, y1 - y0, 1.0))

    def image_to_net(self) -> FloatArray:
        """(2, 3) affine map from image pixels to network-input pixels (centre -> 127.5)."""
        k = NET_SIZE / self.side_px
        c, s = np.cos(self.rotation_rad), np.sin(self.rotation_rad)
        linear = k * np.array([[c, s], [-s, c]])
        centre = np.asarray(self.centre_px, dtype=np.float64)
        offset = np.full(2, (NET_SIZE - 1) / 2.0) - linear @ centre
        return np.hstack([linear, offset[:, None]])


@dataclass(frozen=True)
class Landmarks:
    """The refiner's result for one person in one image.

    keypoints_px: (18, 2) COCO-18 in original-image pixels, NaN where missing (outside the
    image or no person); confidence: (18,) BlazePose visibility in (0, 1], 0 where missing;
    presence: the network's person-presence probability; next_roi: the crop its auxiliary
    landmarks predict for the next frame (MediaPipe's tracking), None when no person.
    """

    keypoints_px: FloatArray
    confidence: FloatArray
    presence: float
    next_roi: LandmarkRoi | None


class LandmarkModel:
    """BlazePose landmark network on OpenVINO's CPU plugin.

    path: a `.tflite` file or a shipped variant name ("full" ≈ 10-13 ms, "heavy" ≈ 21-24 ms per
    call with 1 thread in bf16 here); threads: inference threads; precision: OpenVINO's
    inference precision ("bf16" falls back to f32 on CPUs without it; `precision_used` says);
    min_presence: below this presence probability the ROI holds no person.
    """

    def __init__(self, path: Path | LandmarkVariant = "full", threads: int = 1,
                 precision: Precision = "bf16", *, min_presence: float = 0.5,
                 min_visibility: float = 0.5) -> None:
        model_path = _model_path(path)
        for name, value in (("min_presence", min_presence), ("min_visibility", min_visibility)):
            if not 0.0 <= value < 1.0:
                raise InputDataError(f"{name} {value}; accepted: [0, 1)")
        compiled = compile_cpu_model(model_path, threads, precision)
        self.model_path = model_path
        self.min_presence = min_presence
        self.min_visibility = min_visibility
        self.precision_used = str(compiled.get_property("INFERENCE_PRECISION_HINT").to_string())
        self._outputs = (compiled.output("Identity"), compiled.output("Identity_1"),
                         compiled.output("Identity_3"))
        self._request = compiled.create_infer_request()
        # First use before any worker thread touches it (see OpenVinoBackend).
        self._request.infer({0: np.zeros((1, NET_SIZE, NET_SIZE, 3), dtype=np.float32)})

    def refine(self, image_bgr: np.ndarray, box_xyxy: tuple[float, float, float, float], *,
               passes: Literal[1, 2] = 2) -> tuple[FloatArray, FloatArray]:
        """COCO-18 keypoints (18, 2) [px] (NaN = missing) and confidence (18,) of the person in box.

        box_xyxy: the person's keypoint box in image pixels (e.g. `Pose2D.bbox_px()`); the first
        crop is an upright square of 1.25 x its long side. passes=2 runs the network again on
        the crop its first landmarks predict (hip-centred, rotated upright), as MediaPipe's
        tracking does from frame to frame: with the boxes of our network's detections the
        2D median went 5.2 -> 4.4 px and gross errors 38 -> 25 % (full model; Z3 notes).
        A caller that keeps `Landmarks.next_roi` per track gets the same with one pass.
        """
        if passes not in (1, 2):
            raise InputDataError(f"passes {passes!r}; accepted: 1, 2")
        result = self.refine_roi(image_bgr, LandmarkRoi.from_box(box_xyxy))
        if passes == 2 and result.next_roi is not None:
            second = self.refine_roi(image_bgr, result.next_roi)
            if second.next_roi is not None:  # still a person there
                result = second
        return result.keypoints_px, result.confidence

    def refine_roi(self, image_bgr: np.ndarray, roi: LandmarkRoi) -> Landmarks:
        """Run the network on one (possibly rotated) crop; see `Landmarks`."""
        image = check_image(image_bgr)
        affine = roi.image_to_net()
        crop = cv2.warpAffine(image, affine, (NET_SIZE, NET_SIZE), flags=cv2.INTER_LINEAR,
                              borderMode=cv2.BORDER_CONSTANT)
        net_in = cv2.cvtColor(crop, cv2.COLOR_BGR2RGB).astype(np.float32)[None] / 255.0
        out = self._request.infer({0: net_in})
        raw = np.array(out[self._outputs[0]], dtype=np.float64).reshape(-1, 5)
        presence = float(np.clip(np.asarray(out[self._outputs[1]]).ravel()[0], 0.0, 1.0))
        heatmaps = np.array(out[self._outputs[2]][0], dtype=np.float64)
        if presence < self.min_presence:
            return Landmarks(np.full((N_PARTS, 2), np.nan), np.zeros(N_PARTS), presence, None)
        # Output x, y are measured from the crop's edge; pixel centres sit 0.5 px inside it.
        net_xy = raw[:, :2].copy()
        net_xy[:N_LANDMARKS] = refine_with_heatmaps(net_xy[:N_LANDMARKS], heatmaps)
        image_xy = _net_to_image(affine, net_xy - 0.5)
        visibility = 1.0 / (1.0 + np.exp(-raw[:N_LANDMARKS, 3]))
        keypoints, confidence = to_coco18(image_xy[:N_LANDMARKS], visibility,
                                          (image.shape[1], image.shape[0]), self.min_visibility)
        return Landmarks(keypoints, confidence, presence, tracking_roi(image_xy))


def _model_path(path: Path | LandmarkVariant) -> Path:
    if isinstance(path, Path):
        model_path = path
    elif path in LANDMARK_PATHS:
        model_path = LANDMARK_PATHS[path]
    else:
        raise InputDataError(f"unknown landmark model {path!r}; accepted: "
                             f"{choices(LANDMARK_PATHS)} or a Path to a .tflite file")
    if not model_path.is_file():
        raise InputDataError(f"landmark model {str(model_path)!r} does not exist; rebuild with "
                             "tools/build_landmark_weights.py")
    return model_path


def _net_to_image(affine: FloatArray, net_xy: FloatArray) -> FloatArray:
    """Invert `LandmarkRoi.image_to_net` for (N, 2) network-input points."""
    linear, offset = affine[:, :2], affine[:, 2]
    return np.asarray(np.linalg.solve(linear, (net_xy - offset).T).T, dtype=np.float64)


def refine_with_heatmaps(net_xy: FloatArray, heatmaps: FloatArray, *, search_cells: int = 7,
                         kernel: int = 5) -> FloatArray:
    """Move each regressed landmark onto its heatmap peak.

    net_xy: (L, 2) landmarks in network-input pixels measured from the crop edge; heatmaps:
    (h, w, >= L) logits. The peak is looked for within ±search_cells of the regressed point
    and replaced by the sigmoid-weighted mean of the kernel x kernel cells around it (measured
    2D median 5.6 -> 4.5 px with the heavy model; MediaPipe's own refinement, a 7x7 mean
    around the regressed point, gave 4.7 px). A landmark whose cell lies off the map is kept.
    """
    h, w = heatmaps.shape[:2]
    out = np.array(net_xy, dtype=np.float64, copy=True)
    half = kernel // 2
    for i in range(len(out)):
        col = int(np.floor(out[i, 0] / NET_SIZE * w))
        row = int(np.floor(out[i, 1] / NET_SIZE * h))
        if not (0 <= col < w and 0 <= row < h):
            continue
        r0, r1 = max(0, row - search_cells), min(h, row + search_cells + 1)
        c0, c1 = max(0, col - search_cells), min(w, col + search_cells + 1)
        window = heatmaps[r0:r1, c0:c1, i]
        peak = np.unravel_index(int(np.argmax(window)), window.shape)
        pr, pc = int(peak[0]) + r0, int(peak[1]) + c0
        a0, a1 = max(0, pr - half), min(h, pr + half + 1)
        b0, b1 = max(0, pc - half), min(w, pc + half + 1)
        weight = 1.0 / (1.0 + np.exp(-heatmaps[a0:a1, b0:b1, i]))
        rows, cols = np.mgrid[a0:a1, b0:b1]
        total = weight.sum()
        # cell centre (c + 0.5) in map units -> input pixels
        out[i, 0] = ((cols * weight).sum() / total + 0.5) * NET_SIZE / w
        out[i, 1] = ((rows * weight).sum() / total + 0.5) * NET_SIZE / h
    return out


def tracking_roi(image_xy: FloatArray) -> LandmarkRoi | None:
    """MediaPipe's next crop from the auxiliary landmarks 33 (centre) and 34 (scale, up)."""
    if len(image_xy) <= _AUX_SCALE:
        return None
    centre, scale_point = image_xy[_AUX_CENTRE], image_xy[_AUX_SCALE]
    radius = float(np.linalg.norm(scale_point - centre))
    if not np.isfinite(radius) or 2.0 * ROI_SCALE * radius <= 1.0:
        return None
    # rotation that turns centre -> scale_point to the crop's up direction (y down)
    rotation = np.pi / 2 - np.arctan2(-(scale_point[1] - centre[1]), scale_point[0] - centre[0])
    rotation = float((rotation + np.pi) % (2 * np.pi) - np.pi)
    return LandmarkRoi((float(centre[0]), float(centre[1])), 2.0 * ROI_SCALE * radius, rotation)


def to_coco18(landmarks_px: FloatArray, visibility: FloatArray, image_size_px: tuple[int, int],
              min_visibility: float = 0.0) -> tuple[FloatArray, FloatArray]:
    """COCO-18 keypoints (18, 2) and confidence (18,) from 33 BlazePose landmarks (33, 2), (33,).

    A keypoint outside the (width, height) image or less visible than min_visibility is
    missing (NaN, confidence 0): BlazePose places every landmark, also the hidden ones of a
    person cut by the image edge. The neck is the shoulders' midpoint with the smaller of
    their confidences.
    """
    lm = np.asarray(landmarks_px, dtype=np.float64)
    vis = np.asarray(visibility, dtype=np.float64)
    if lm.shape != (N_LANDMARKS, 2) or vis.shape != (N_LANDMARKS,):
        raise InputDataError(f"landmarks {lm.shape} and visibility {vis.shape}; expected "
                             f"({N_LANDMARKS}, 2) and ({N_LANDMARKS},)")
    keypoints = np.full((N_PARTS, 2), np.nan)
    confidence = np.zeros(N_PARTS)
    for part, index in BLAZEPOSE_OF_COCO.items():
        keypoints[part], confidence[part] = lm[index], vis[index]
    r_sh, l_sh = BLAZEPOSE_OF_COCO[CocoPart.R_SHOULDER], BLAZEPOSE_OF_COCO[CocoPart.L_SHOULDER]
    keypoints[CocoPart.NECK] = (lm[r_sh] + lm[l_sh]) / 2.0
    confidence[CocoPart.NECK] = min(vis[r_sh], vis[l_sh])
    width, height = image_size_px
    with np.errstate(invalid="ignore"):
        inside = ((keypoints[:, 0] >= -0.5) & (keypoints[:, 0] <= width - 0.5)
                  & (keypoints[:, 1] >= -0.5) & (keypoints[:, 1] <= height - 0.5)
                  & (confidence > 0) & (confidence >= min_visibility))
    keypoints[~inside] = np.nan
    confidence[~inside] = 0.0
    return keypoints, confidence


def openpose_hips(keypoints_px: FloatArray, raise_fraction: float = HIP_RAISE,
                  widen_fraction: float = HIP_WIDEN) -> FloatArray:
    """Move BlazePose's hips to where OpenPose puts them (a convention, not a correction of noise).

    hip' = hip_mid + (1 + widen) (hip - hip_mid) + raise (shoulder_mid - hip_mid), for COCO-18
    keypoints (18, 2); unchanged when a hip or shoulder is missing.
    """
    kp = np.array(keypoints_px, dtype=np.float64, copy=True)
    hips = (CocoPart.R_HIP, CocoPart.L_HIP)
    needed = kp[[CocoPart.R_HIP, CocoPart.L_HIP, CocoPart.R_SHOULDER, CocoPart.L_SHOULDER]]
    if not np.all(np.isfinite(needed)):
        return kp
    hip_mid = (kp[CocoPart.R_HIP] + kp[CocoPart.L_HIP]) / 2.0
    shoulder_mid = (kp[CocoPart.R_SHOULDER] + kp[CocoPart.L_SHOULDER]) / 2.0
    for part in hips:
        kp[part] = (hip_mid + (1.0 + widen_fraction) * (kp[part] - hip_mid)
                    + raise_fraction * (shoulder_mid - hip_mid))
    return kp


def fuse_keypoints(primary_px: FloatArray, primary_conf: FloatArray, refined_px: FloatArray,
                   refined_conf: FloatArray, gate_px: float = 8.0
                   ) -> tuple[FloatArray, FloatArray]:
    """Keep the primary network's keypoint unless it is missing or the refiner disagrees.

    All arrays (18, 2) / (18,); a keypoint is the refiner's where the primary one is missing
    or more than gate_px away from it (8 px at a 480 px high image, the gross-error bar; on
    the Balancing crops: 2D median 3.51 -> 3.48 px, gross errors 28 -> 14 % with the heavy
    model, 3.60 px / 18 % with full, both with 2 passes on our network's boxes).
    """
    if not gate_px > 0:
        raise InputDataError(f"gate_px {gate_px}; accepted: > 0")
    p, r = np.asarray(primary_px, dtype=np.float64), np.asarray(refined_px, dtype=np.float64)
    pc, rc = np.asarray(primary_conf, dtype=np.float64), np.asarray(refined_conf, dtype=np.float64)
    if p.shape != (N_PARTS, 2) or r.shape != (N_PARTS, 2) or pc.shape != (N_PARTS,) \
            or rc.shape != (N_PARTS,):
        raise InputDataError(f"fuse_keypoints needs ({N_PARTS}, 2) keypoints and ({N_PARTS},) "
                             f"confidences; got {p.shape}, {pc.shape}, {r.shape}, {rc.shape}")
    p_found = (pc > 0) & np.all(np.isfinite(p), axis=1)
    r_found = (rc > 0) & np.all(np.isfinite(r), axis=1)
    with np.errstate(invalid="ignore"):
        far = np.linalg.norm(p - r, axis=1) > gate_px
    take_refined = r_found & (~p_found | far)
    keypoints = np.where(take_refined[:, None], r, np.where(p_found[:, None], p, np.nan))
    confidence = np.where(take_refined, rc, np.where(p_found, pc, 0.0))
    return keypoints, confidence
