"""MoveNet Thunder on real Pose2Sim crops: backends and the INT8 model agree, keypoints match
OpenPose's, borders."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from hri.core.errors import InputDataError
from hri.core.skeleton import CocoPart
from perception.pose.movenet import (
    COCO18_OF_MOVENET,
    MOVENET_INT8_PATHS,
    CropParams,
    KeypointNet,
    MoveNetOnnx,
    MoveNetOpenVino,
    SquareCrop,
    TopDownEstimator,
    make_keypoint_net,
    movenet_path,
    to_coco18,
)

DATA = Path(__file__).parent / "data" / "pose2sim"
FRAMES = ("cam01_f000", "cam02_f050", "cam04_f080")
P = CocoPart


def load(name: str) -> np.ndarray:
    image = cv2.imread(str(DATA / f"{name}.jpg"))
    assert image is not None
    return image


def people(name: str) -> list[dict[int, np.ndarray]]:
    """OpenPose's keypoints of each person in the frame (COCO-18 index -> (x, y) px)."""
    raw = json.loads((DATA / "reference.json").read_text())[name]
    return [{int(k): np.asarray(v, dtype=float) for k, v in person.items()} for person in raw]


def box(person: dict[int, np.ndarray]) -> tuple[float, float, float, float]:
    pts = np.array(list(person.values()))
    return (float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()),
            float(pts[:, 1].max()))


def crops() -> list[tuple[str, int]]:
    """(frame, person) pairs whose OpenPose skeleton has at least 10 parts."""
    return [(name, i) for name in FRAMES for i, p in enumerate(people(name)) if len(p) >= 10]


def rgb_crop(name: str, person: int, size: int) -> np.ndarray:
    crop = SquareCrop.around(box(people(name)[person]))
    return cv2.cvtColor(crop.cut(load(name), size), cv2.COLOR_BGR2RGB)


@pytest.fixture(scope="module")
def onnx_net() -> MoveNetOnnx:
    return MoveNetOnnx("thunder", threads=2)


@pytest.fixture(scope="module")
def ov_f32() -> MoveNetOpenVino:
    return MoveNetOpenVino("thunder", threads=2, precision="f32")


@pytest.fixture(scope="module")
def ov_bf16() -> MoveNetOpenVino:
    return MoveNetOpenVino("thunder", threads=2, precision="bf16")


@pytest.fixture(scope="module")
def ov_int8() -> MoveNetOpenVino:
    return MoveNetOpenVino("thunder", threads=2, precision="int8")


def test_there_are_people_to_test_on() -> None:
    assert len(crops()) >= 4


@pytest.mark.parametrize(("name", "person"), crops())
def test_backends_agree_on_real_crops(name: str, person: int, onnx_net: MoveNetOnnx,
                                      ov_f32: MoveNetOpenVino, ov_bf16: MoveNetOpenVino) -> None:
    x = rgb_crop(name, person, onnx_net.input_size)
    ref = onnx_net.infer(x)
    assert ref.shape == (17, 3) and ref[:, 2].max() > 0.5
    # f32 on both runtimes: the same arithmetic up to summation order
    np.testing.assert_allclose(ov_f32.infer(x), ref, atol=1e-4, rtol=0)
    # bfloat16 (8-bit mantissa) where the CPU has it: measured on these crops at most 6 px of
    # the 256 px crop on a keypoint and 0.27 on a score; the tolerance is 8 px and 0.35
    bf16 = ov_bf16.infer(x)
    moved_px = np.hypot(*(bf16[:, :2] - ref[:, :2]).T) * onnx_net.input_size
    assert moved_px.max() <= 8.0, (name, person, moved_px.round(1))
    assert np.abs(bf16[:, 2] - ref[:, 2]).max() <= 0.35


@pytest.mark.parametrize(("name", "person"), crops())
def test_int8_model_agrees_with_f32_on_real_crops(name: str, person: int, onnx_net: MoveNetOnnx,
                                                  ov_int8: MoveNetOpenVino) -> None:
    x = rgb_crop(name, person, onnx_net.input_size)
    ref = onnx_net.infer(x)
    out = ov_int8.infer(x)
    moved_px = np.hypot(*(out[:, :2] - ref[:, :2]).T) * onnx_net.input_size
    # measured on these crops: at most 5.2 px of the 256 px crop, median 1.1-1.5 px, scores
    # at most 0.29 apart (bf16: 5.6 px, 0.4-0.6 px, 0.20)
    assert moved_px.max() <= 8.0, (name, person, moved_px.round(1))
    assert np.median(moved_px) <= 2.0, (name, person, moved_px.round(1))
    assert np.abs(out[:, 2] - ref[:, 2]).max() <= 0.35


def test_int8_keypoints_match_openposes_as_f32_does(onnx_net: MoveNetOnnx,
                                                    ov_int8: MoveNetOpenVino) -> None:
    medians = {}
    for label, net in (("f32", onnx_net), ("int8", ov_int8)):
        errors = []
        for name, person in crops():
            ref = people(name)[person]
            pose = TopDownEstimator(net).estimate(load(name), box(ref))
            assert pose is not None
            errors += [float(np.linalg.norm(pose.keypoints_px[k] - xy))
                       for k, xy in ref.items() if pose.found[k]]
        medians[label] = float(np.median(errors))
    assert medians["int8"] <= medians["f32"] + 1.0, medians


def test_int8_model_quantises_every_convolution_and_none_of_the_decoding() -> None:
    import openvino as ov

    ops = ov.Core().read_model(str(MOVENET_INT8_PATHS["thunder"])).get_ordered_ops()
    convs = [op for op in ops if op.get_type_name() in ("Convolution", "GroupConvolution")]
    conv_names = {conv.get_friendly_name() for conv in convs}
    assert len(convs) == 74
    for conv in convs:  # weights: int8 constant -> Convert -> Multiply (the scales)
        scale = conv.input_value(1).get_node()
        const = scale.input_value(0).get_node().input_value(0).get_node()
        assert scale.get_type_name() == "Multiply", conv.get_friendly_name()
        assert const.get_output_element_type(0) == ov.Type.i8, conv.get_friendly_name()
    reaches_conv: set[str] = set()
    for op in reversed(ops):
        users = [t.get_node() for out in op.outputs() for t in out.get_target_inputs()]
        if any(u.get_friendly_name() in conv_names | reaches_conv for u in users):
            reaches_conv.add(op.get_friendly_name())
    quantizers = [op for op in ops if op.get_type_name() == "FakeQuantize"]
    assert quantizers and all(q.get_friendly_name() in reaches_conv for q in quantizers)


def test_int8_runs_on_openvino_only(ov_int8: MoveNetOpenVino) -> None:
    assert ov_int8.precision_used == "int8"
    assert ov_int8.model_path == MOVENET_INT8_PATHS["thunder"]
    with pytest.raises(InputDataError, match="'int8' runs on the 'openvino' backend only"):
        make_keypoint_net("onnx", precision="int8")
    with pytest.raises(InputDataError, match="accepted: 'f32', 'bf16', 'int8'"):
        make_keypoint_net("openvino", precision="int4")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="build_movenet_int8.py"):
        MoveNetOpenVino(Path("/nonexistent/movenet_int8.xml"), precision="int8")


def test_bf16_is_used_where_the_cpu_has_it(ov_bf16: MoveNetOpenVino) -> None:
    import openvino as ov

    has_bf16 = "BF16" in ov.Core().get_property("CPU", "OPTIMIZATION_CAPABILITIES")
    assert ov_bf16.precision_used == ("bf16" if has_bf16 else "f32")


@pytest.mark.parametrize(("name", "person"), crops())
def test_keypoints_match_openposes_in_image_pixels(name: str, person: int,
                                                   onnx_net: MoveNetOnnx) -> None:
    ref = people(name)[person]
    pose = TopDownEstimator(onnx_net).estimate(load(name), box(ref))
    assert pose is not None
    errors = {k: float(np.linalg.norm(pose.keypoints_px[k] - xy)) for k, xy in ref.items()
              if pose.found[k]}
    assert len(errors) >= 0.8 * len(ref)
    # the people are ~250 px tall here; measured medians 3.5-4.2 px, worst 14 px
    assert np.median(list(errors.values())) <= 6.0, errors
    assert max(errors.values()) <= 25.0, errors


def test_left_and_right_follow_the_person_not_the_image(onnx_net: MoveNetOnnx) -> None:
    name, person = crops()[0]
    ref = people(name)[person]
    image = load(name)
    mirrored = np.ascontiguousarray(image[:, ::-1])
    width = image.shape[1]
    x0, y0, x1, y1 = box(ref)
    pose = TopDownEstimator(onnx_net).estimate(mirrored, (width - 1 - x1, y0, width - 1 - x0, y1))
    assert pose is not None
    # in the mirror image the person's right wrist is where the mirrored left wrist would be
    for part, other in ((P.R_WRIST, P.L_WRIST), (P.R_ANKLE, P.L_ANKLE)):
        if part in ref and other in ref and pose.found[other]:
            mirrored_ref = np.array([width - 1 - ref[part][0], ref[part][1]])
            assert np.linalg.norm(pose.keypoints_px[other] - mirrored_ref) < 12.0


def test_a_person_cut_by_the_image_border_keeps_the_visible_keypoints(
        onnx_net: MoveNetOnnx) -> None:
    name, person = crops()[0]
    ref = people(name)[person]
    image = load(name)
    # cut the image just below the hips: the knees and ankles are outside it
    cut_y = int(max(ref[P.R_HIP][1], ref[P.L_HIP][1]) + 25)
    top = np.ascontiguousarray(image[:cut_y])
    x0, y0, x1, y1 = box(ref)
    pose = TopDownEstimator(onnx_net).estimate(top, (x0, y0, x1, min(y1, cut_y - 1.0)))
    assert pose is not None
    assert not pose.found[[P.R_ANKLE, P.L_ANKLE]].any()
    assert np.all(pose.keypoints_px[pose.found][:, 1] <= cut_y - 0.5)
    for part in (P.R_SHOULDER, P.L_SHOULDER, P.R_ELBOW, P.L_ELBOW):
        assert pose.found[part]
        assert np.linalg.norm(pose.keypoints_px[part] - ref[part]) <= 10.0


def test_square_crop_pads_outside_the_image_and_maps_back() -> None:
    image = np.zeros((40, 60, 3), np.uint8)
    image[10, 20] = 255
    crop = SquareCrop.around((-30.0, -30.0, 10.0, 10.0), scale=1.0)
    assert (crop.x0_px, crop.y0_px, crop.side_px) == (-30, -30, 40)
    patch = crop.cut(image, 40)
    assert patch.shape == (40, 40, 3) and patch[:30].max() == 0 and patch[:, :30].max() == 0
    # a pixel centre in the crop maps back onto the same image pixel
    ys, xs = np.nonzero(patch[:, :, 0])
    assert list(zip(ys, xs, strict=True)) == []  # (20, 10) is outside this crop
    image[5, 5] = 255
    patch = crop.cut(image, 40)
    ys, xs = np.nonzero(patch[:, :, 0])
    xy_unit = (np.array([[xs[0], ys[0]]]) + 0.5) / 40
    np.testing.assert_allclose(crop.to_image(xy_unit), [[5.0, 5.0]])


def test_box_outside_the_image_and_bad_inputs_are_refused(onnx_net: MoveNetOnnx) -> None:
    image = load(FRAMES[0])
    estimator = TopDownEstimator(onnx_net)
    with pytest.raises(InputDataError, match="lies outside the 360x640 image"):
        estimator.estimate(image, (1000.0, 10.0, 1100.0, 200.0))
    with pytest.raises(InputDataError, match="must be 4 finite numbers"):
        estimator.estimate(image, (float("nan"), 0.0, 10.0, 10.0))
    with pytest.raises(InputDataError, match="expected uint8"):
        estimator.estimate(image.astype(np.float32), (0.0, 0.0, 10.0, 10.0))
    with pytest.raises(InputDataError, match="takes 256x256"):
        onnx_net.infer(np.zeros((192, 192, 3), np.uint8))
    with pytest.raises(InputDataError, match="accepted: 'openvino', 'onnx'"):
        make_keypoint_net("torch")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="accepted: 'thunder'"):
        movenet_path("heavy")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="does not exist"):
        MoveNetOnnx(Path("/nonexistent/movenet.onnx"))
    with pytest.raises(InputDataError, match="min_score"):
        CropParams(min_score=1.5)


def test_empty_crop_gives_no_person(onnx_net: MoveNetOnnx) -> None:
    # a black image: MoveNet scores nothing above the threshold, so no keypoint set
    estimator = TopDownEstimator(onnx_net, CropParams(min_score=0.3))
    assert estimator.estimate(np.zeros((300, 200, 3), np.uint8), (50.0, 50.0, 150.0, 250.0)) \
        is None


def test_coco18_mapping_and_the_neck() -> None:
    crop = SquareCrop(0, 0, 100)
    raw = np.zeros((17, 3), np.float32)
    raw[:, 0] = np.linspace(0.1, 0.9, 17)  # y
    raw[:, 1] = 0.5  # x
    raw[:, 2] = 0.9
    kp, conf = to_coco18(raw, crop, (100, 100), min_score=0.3)
    for i, part in enumerate(COCO18_OF_MOVENET):
        np.testing.assert_allclose(kp[part], [49.5, raw[i, 0] * 100 - 0.5], atol=1e-4)
    np.testing.assert_allclose(kp[P.NECK], (kp[P.R_SHOULDER] + kp[P.L_SHOULDER]) / 2)
    assert conf[P.NECK] == pytest.approx(0.9)
    raw[6, 2] = 0.1  # the right shoulder (MoveNet index 6) below the threshold: no neck
    kp, conf = to_coco18(raw, crop, (100, 100), min_score=0.3)
    assert conf[P.R_SHOULDER] == 0 and conf[P.NECK] == 0 and np.isnan(kp[P.NECK]).all()
    # keypoints in the padding (outside a 100 x 40 image) are missing
    kp, conf = to_coco18(raw, crop, (100, 40), min_score=0.3)
    assert np.all(np.isnan(kp[conf == 0])) and np.all(kp[conf > 0][:, 1] <= 39.5)
    with pytest.raises(InputDataError, match=r"expected finite \(17, 3\)"):
        to_coco18(np.zeros((18, 3)), crop, (100, 100), 0.3)


def test_subclasses_share_the_checks() -> None:
    class Broken(KeypointNet):
        name = "broken"
        input_size = 8

        def _run(self, crop_nhwc: np.ndarray) -> np.ndarray:
            return np.zeros((1, 1, 5, 3), np.float32)

    with pytest.raises(InputDataError, match="backend 'broken' returned shape"):
        Broken().infer(np.zeros((8, 8, 3), np.uint8))


@pytest.mark.parametrize("path", [movenet_path("thunder"), movenet_path("thunder", int8=True),
                                  movenet_path("thunder", int8=True).with_suffix(".bin")],
                         ids=lambda p: p.name)
def test_shipped_model_is_the_one_provenance_records(path: Path) -> None:
    import hashlib

    row = next(line for line in (path.parent / "PROVENANCE.md").read_text().splitlines()
               if line.startswith(f"| `{path.name}`"))
    assert hashlib.sha256(path.read_bytes()).hexdigest() in row
