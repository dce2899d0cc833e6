"""The shipped pose network on real Pose2Sim frames: backends agree, people are found."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from hri.core.errors import InputDataError
from perception.pose.backend import (
    OnnxBackend,
    OpenVinoBackend,
    PoseBackend,
    TorchBackend,
    make_backend,
)
from perception.pose.decode import find_peaks
from perception.pose.estimator import InputSize, PoseEstimator, mirrored_maps
from perception.pose.skeleton import LIMB_PAF_CHANNELS, LIMBS, MIRRORED, CocoPart
from perception.pose.types import Pose2D

DATA = Path(__file__).parent / "data" / "pose2sim"
FRAMES = ("cam01_f000", "cam02_f050", "cam04_f080")
SIZE = InputSize(432, 368)
P = CocoPart


def load(name: str) -> np.ndarray:
    image = cv2.imread(str(DATA / f"{name}.jpg"))
    assert image is not None
    return image


def reference(name: str) -> list[dict[int, np.ndarray]]:
    """OpenPose keypoints of each person Pose2Sim ships for the frame (COCO indices)."""
    raw = json.loads((DATA / "reference.json").read_text())[name]
    return [{int(k): np.asarray(v, dtype=float) for k, v in person.items()} for person in raw]


def median_error(pose: Pose2D, ref: dict[int, np.ndarray]) -> float:
    errs = [np.linalg.norm(pose.keypoints_px[k] - xy) for k, xy in ref.items()
            if pose.found[k]]
    return float(np.median(errs)) if len(errs) >= 6 else float("inf")


@pytest.fixture(scope="module")
def onnx_backend() -> OnnxBackend:
    return OnnxBackend("fp32", intra_op_num_threads=2)


@pytest.fixture(scope="module")
def torch_backend() -> TorchBackend:
    return TorchBackend()


@pytest.mark.parametrize("name", FRAMES)
def test_torch_and_onnx_agree_on_real_frames(name: str, onnx_backend: OnnxBackend,
                                             torch_backend: TorchBackend) -> None:
    image = cv2.resize(load(name), (208, 368), interpolation=cv2.INTER_AREA)
    heat_t, paf_t = torch_backend.infer(image)
    heat_o, paf_o = onnx_backend.infer(image)
    assert heat_t.shape == heat_o.shape == (19, 46, 26)
    assert paf_t.shape == paf_o.shape == (38, 46, 26)
    # The frame really contains a person: agreement is not between two empty maps.
    assert heat_o[:18].max() > 0.5
    assert np.abs(paf_o).max() > 0.3
    np.testing.assert_allclose(heat_o, heat_t, atol=1e-3, rtol=0)
    np.testing.assert_allclose(paf_o, paf_t, atol=1e-3, rtol=0)


@pytest.mark.parametrize("name", FRAMES)
def test_every_person_openpose_saw_is_found(name: str, onnx_backend: OnnxBackend) -> None:
    image = load(name)
    detections = PoseEstimator(onnx_backend, SIZE).estimate(image, frame_id=7, stamp_s=1.5)
    assert detections.image_size_px == (image.shape[1], image.shape[0])
    assert detections.input_size_px[1] == 368 and detections.input_size_px[0] % 8 == 0
    assert (detections.frame_id, detections.stamp_s) == (7, 1.5)
    refs = [r for r in reference(name) if len(r) >= 10]
    assert refs, "the reference has at least one well-seen person"
    assert len(detections.poses) >= len(refs)
    height = image.shape[0]
    for ref in refs:
        errors = [median_error(p, ref) for p in detections.poses]
        best = detections.poses[int(np.argmin(errors))]
        # Two different networks; measured medians are 4-8 px in these 640 px tall frames.
        assert min(errors) < 0.02 * height, (name, errors)
        kp = best.keypoints_px
        for upper, lower in ((P.NECK, P.R_HIP), (P.NECK, P.L_HIP), (P.R_HIP, P.R_KNEE),
                             (P.L_HIP, P.L_KNEE)):
            if best.found[upper] and best.found[lower]:
                assert kp[upper, 1] < kp[lower, 1]
        x0, y0, x1, y1 = best.bbox_px()
        assert 0 <= x0 < x1 <= image.shape[1] and 0 <= y0 < y1 <= image.shape[0]


def test_roi_maps_keypoints_back_to_the_original_image(onnx_backend: OnnxBackend) -> None:
    name = "cam01_f000"
    image = load(name)
    estimator = PoseEstimator(onnx_backend, InputSize(256, 256))
    subject = max(reference(name), key=len)
    pts = np.array(list(subject.values()))
    x0, y0 = pts.min(axis=0) - 30
    x1, y1 = pts.max(axis=0) + 30
    detections = estimator.estimate(image, roi=(x0, y0, x1, y1))
    assert detections.roi_px == (int(np.floor(x0)), int(np.floor(y0)), int(np.ceil(x1)),
                                 int(np.ceil(y1)))
    errors = [median_error(p, subject) for p in detections.poses]
    assert detections.poses and min(errors) < 0.02 * image.shape[0]
    for pose in detections.poses:
        bx0, by0, bx1, by1 = pose.bbox_px()
        assert x0 - 4 <= bx0 and bx1 <= x1 + 4 and y0 - 4 <= by0 and by1 <= y1 + 4


def test_make_backend_names_the_choices() -> None:
    with pytest.raises(InputDataError,
                       match="unknown pose backend 'tf'; accepted: 'openvino', 'onnx', 'torch'"):
        make_backend("tf")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="unknown ONNX model 'fp16'; accepted: 'fp32'"):
        OnnxBackend("fp16")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="intra_op_num_threads is 0"):
        OnnxBackend(intra_op_num_threads=0)


@pytest.mark.parametrize(
    ("image", "message"),
    [
        (np.zeros((0, 10, 3), np.uint8), r"image is empty \(shape \(0, 10, 3\)\)"),
        (np.zeros((16, 16, 3), np.float32), "image has dtype float32; expected uint8"),
        (np.full((16, 16, 3), np.nan), r"dtype float64 \(it contains NaN\)"),
        (np.zeros((16, 16), np.uint8), r"image has shape \(16, 16\); expected \(H, W, 3\)"),
        (np.zeros((16, 16, 4), np.uint8), r"shape \(16, 16, 4\); expected \(H, W, 3\) BGR"),
        ([[0, 0, 0]], "image is a list; expected a numpy uint8 array"),
    ],
)
def test_bad_images_are_rejected(image: object, message: str,
                                 onnx_backend: OnnxBackend) -> None:
    estimator = PoseEstimator(onnx_backend, SIZE)
    with pytest.raises(InputDataError, match=message):
        estimator.estimate(image)  # type: ignore[arg-type]
    backend: PoseBackend = onnx_backend
    with pytest.raises(InputDataError, match=message):
        backend.infer(image)  # type: ignore[arg-type]


def test_network_size_and_roi_are_checked(onnx_backend: OnnxBackend) -> None:
    with pytest.raises(InputDataError, match="network input is 20x16; width and height must be "
                                             "multiples of 8"):
        onnx_backend.infer(np.zeros((16, 20, 3), np.uint8))
    with pytest.raises(InputDataError, match="input width 100 px must be a positive multiple"):
        InputSize(100, 96)
    estimator = PoseEstimator(onnx_backend, SIZE)
    image = np.zeros((64, 64, 3), np.uint8)
    with pytest.raises(InputDataError, match=r"leaves no pixels inside the 64x64 image"):
        estimator.estimate(image, roi=(70, 0, 90, 20))
    with pytest.raises(InputDataError, match="must be 4 finite numbers"):
        estimator.estimate(image, roi=(0, 0, float("nan"), 20))


@pytest.fixture(scope="module")
def openvino_f32() -> OpenVinoBackend:
    return OpenVinoBackend("fp32", num_threads=2, precision="f32")


@pytest.fixture(scope="module")
def openvino_bf16() -> OpenVinoBackend:
    return OpenVinoBackend("fp32", num_threads=2, precision="bf16")


@pytest.mark.parametrize("name", FRAMES)
def test_openvino_agrees_with_torch(name: str, torch_backend: TorchBackend,
                                    openvino_f32: OpenVinoBackend,
                                    openvino_bf16: OpenVinoBackend) -> None:
    # two input shapes through the one dynamic-shape model
    for size in ((208, 368), (184, 336)):
        image = cv2.resize(load(name), size, interpolation=cv2.INTER_AREA)
        heat_t, paf_t = torch_backend.infer(image)
        heat_v, paf_v = openvino_f32.infer(image)
        assert heat_t[:18].max() > 0.5
        np.testing.assert_allclose(heat_v, heat_t, atol=1e-3, rtol=0)
        np.testing.assert_allclose(paf_v, paf_t, atol=1e-3, rtol=0)
        # bfloat16 convolutions (8-bit mantissa): measured max |diff| ~0.1 on these maps; every
        # clear peak (> 0.5), what decoding uses, has a bf16 peak within a cell of it
        heat_b, paf_b = openvino_bf16.infer(image)
        assert np.abs(heat_b - heat_t).max() < 0.25 and np.abs(paf_b - paf_t).max() < 0.35
        peaks_t, peaks_b = find_peaks(heat_t, 0.5), find_peaks(heat_b, 0.3)
        assert len(peaks_t.part) >= 3
        for part, xy in zip(peaks_t.part, peaks_t.xy, strict=True):
            same = peaks_b.xy[peaks_b.part == part]
            assert len(same), (name, int(part))
            assert np.abs(same - xy).max(axis=1).min() <= 1.0, (name, int(part), xy)


def test_openvino_options_are_checked() -> None:
    with pytest.raises(InputDataError, match="unknown precision 'f16'; accepted: 'f32', 'bf16'"):
        OpenVinoBackend(precision="f16")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="num_threads is 0"):
        OpenVinoBackend(num_threads=0)


def _corr(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.corrcoef(a.reshape(-1), b.reshape(-1))[0, 1])


def test_mirrored_maps_match_the_network_on_the_mirrored_frame(
        onnx_backend: OnnxBackend) -> None:
    """The network is nearly mirror-equivariant: the maps of the mirrored frame, brought back
    with the left/right channel swap and negated PAF x, match the frame's own maps; without
    the swap (or without negating x) they match much worse, so the tables are right."""
    image = cv2.resize(load("cam04_f080"), (208, 368), interpolation=cv2.INTER_AREA)
    heat, paf = onnx_backend.infer(image)
    heat_m, paf_m = onnx_backend.infer(np.ascontiguousarray(image[:, ::-1]))
    back_heat, back_paf = mirrored_maps(heat_m, paf_m)
    lr = [k for k in range(18) if MIRRORED[k] != k]
    assert _corr(back_heat[lr], heat[lr]) > 0.8
    no_swap = heat_m[:, :, ::-1]
    assert _corr(back_heat[lr], heat[lr]) > _corr(no_swap[lr], heat[lr]) + 0.2
    limb = [c for (a, b), pair in zip(LIMBS, LIMB_PAF_CHANNELS, strict=True)
            if MIRRORED[a] != a or MIRRORED[b] != b for c in pair]
    assert _corr(back_paf[limb], paf[limb]) > 0.7
    x_not_negated = back_paf.copy()
    x_not_negated[[p[0] for p in LIMB_PAF_CHANNELS]] *= -1
    assert _corr(back_paf, paf) > _corr(x_not_negated, paf) + 0.3


def test_flip_averaging_still_finds_the_people(onnx_backend: OnnxBackend) -> None:
    name = "cam02_f050"
    image = load(name)
    plain = PoseEstimator(onnx_backend, SIZE).estimate(image)
    flipped = PoseEstimator(onnx_backend, SIZE, flip=True).estimate(image)
    for ref in (r for r in reference(name) if len(r) >= 10):
        e_plain = min(median_error(p, ref) for p in plain.poses)
        e_flip = min(median_error(p, ref) for p in flipped.poses)
        assert e_flip < 0.02 * image.shape[0], (e_plain, e_flip)


def test_two_openvino_backends_run_side_by_side_from_their_first_call() -> None:
    """Two worker threads, fresh backends, varying ROI shapes: every call returns (a deadlock
    in the binding on first use was seen without the warm-up inference)."""
    import threading

    backends = [OpenVinoBackend(num_threads=1) for _ in range(2)]
    done = [0, 0]

    def work(k: int) -> None:
        rng = np.random.default_rng(k)
        for _ in range(10):
            h, w = 8 * int(rng.integers(8, 40)), 8 * int(rng.integers(8, 26))
            heat, _ = backends[k].infer((rng.random((h, w, 3)) * 255).astype(np.uint8))
            assert heat.shape == (19, h // 8, w // 8)
            done[k] += 1

    threads = [threading.Thread(target=work, args=(k,), daemon=True) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert done == [10, 10]


def test_the_mirrored_pass_on_a_second_backend_gives_the_same_poses(
        openvino_f32: OpenVinoBackend) -> None:
    """With flip and an idle second estimator, the mirrored pass runs on its backend in
    parallel: the result is the sequential flip's, and the mirror really ran there."""
    from concurrent.futures import ThreadPoolExecutor

    class Counting:
        def __init__(self, inner: OpenVinoBackend) -> None:
            self.inner, self.calls = inner, 0

        def infer(self, image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            self.calls += 1
            return self.inner.infer(image)

    image = load("cam02_f050")
    sequential = PoseEstimator(openvino_f32, SIZE, flip=True).estimate(image)
    helper = Counting(OpenVinoBackend("fp32", num_threads=2, precision="f32"))
    with ThreadPoolExecutor(1) as pool:
        parallel = PoseEstimator(openvino_f32, SIZE, flip=True).estimate(
            image, mirror=(helper, pool))  # type: ignore[arg-type]
    assert helper.calls == 1
    assert len(parallel.poses) == len(sequential.poses) >= 1
    for a, b in zip(parallel.poses, sequential.poses, strict=True):
        np.testing.assert_allclose(a.keypoints_px, b.keypoints_px, atol=1e-3, equal_nan=True)
