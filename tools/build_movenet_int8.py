"""Build perception/weights/movenet_thunder_int8.{xml,bin}: Thunder quantised to INT8 by NNCF.

Post-training quantisation (NNCF 3.4 on OpenVINO) of the committed `movenet_thunder.onnx`,
without a download:

- calibration data: square crops of the people the OpenPose-style finder (float32 on ONNX
  Runtime, so not the CPU's bf16 support) sees in `datasets/pose2sim_multiperson` (two
  people, 4 views x 100 frames; built by `datasets/build.py`), cut as the top-down stage
  cuts them, every third one. Not the Balancing recording: that is what `hri eval perception`
  scores. Their sha256 is printed and checked;
- the graph's constants are folded first (the fp16 storage's Cast, the depthwise kernels'
  Reshape): without that OpenVINO does not see the depthwise convolutions' weights as
  quantised and runs them in bf16;
- MoveNet's own decoding (every op after the last convolutions: sigmoid, centre weighting,
  argmax, gathers, offsets) stays float: quantised, the offsets and the decoded coordinates
  land on a 256-level grid and whole keypoints move;
- the rest uses NNCF's defaults (symmetric int8 per-channel weights, per-tensor activations,
  fast bias correction).

    .venv/bin/python tools/build_movenet_int8.py [--recording datasets/pose2sim_multiperson]
        [--every 3] [--out perception/weights]

NNCF is in the `quantize` extra (`pip install -e .[quantize]`); the runtime needs only
OpenVINO. The build is deterministic for a given set of crops and versions (NNCF 3.4.0,
OpenVINO 2026.5); a warning says when the crops or the output differ from the committed ones.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tools.build_movenet_weights import OUTPUT_SHA256  # noqa: E402

SOURCE = ROOT / "perception" / "weights" / "movenet_thunder.onnx"
RECORDING = ROOT / "datasets" / "pose2sim_multiperson"
EVERY = 3
MIN_PARTS = 6  # the `fast` profile's CropParams.min_parts
INPUT_PX = 256  # Thunder's input
NAME = "movenet_thunder_int8"
# the committed calibration crops and files (NNCF 3.4.0, OpenVINO 2026.5)
CROPS_SHA256 = "817bfd49a6c2da8a5a8500ef378623a4b902ac0620b45cee4ceeab754a3a1733"
OUTPUT_FILES_SHA256: dict[str, str] = {
    f"{NAME}.xml": "1a66054dda25813d68162a8f99fac3a9c0bf6e768cf8a493880cc0f4631b34bd",
    f"{NAME}.bin": "718b5758b8d3d85e88cf9a0a7924634eadc81139adb5d22e8b2e1fa8a3e24020",
}
CONV_OPS = ("Convolution", "GroupConvolution")


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def calibration_crops(recording: Path, every: int) -> np.ndarray:
    """(N, 256, 256, 3) uint8 RGB: every n-th crop of a person the finder sees there.

    Each frame of each view, at the pipeline's working height, goes through the OpenPose-style
    finder (float32, ONNX Runtime) at the `fast` profile's input size; each person with at
    least `MIN_PARTS` keypoints gets the square crop the top-down stage would cut around that
    keypoint box. Only the finder and the crop geometry decide the crops, not the tracking
    stage (which changes from session to session).
    """
    import cv2

    from perception.people import PeopleConfig
    from perception.pose.backend import OnnxBackend
    from perception.pose.estimator import InputSize, PoseEstimator
    from perception.pose.movenet import SquareCrop
    from perception.recording import open_recording

    config = PeopleConfig()
    finder = PoseEstimator(OnnxBackend("fp32", intra_op_num_threads=2),
                           InputSize(config.input_width, config.input_height,
                                     step=config.input_step))
    crops = []
    for frame in open_recording(recording).frames():
        for _, image in sorted(frame.views.items()):
            height = config.image_height
            width = round(image.shape[1] * height / image.shape[0])
            small = cv2.resize(image, (width, height), interpolation=cv2.INTER_AREA)
            for pose in finder.estimate(small).poses:
                if int(pose.found.sum()) < MIN_PARTS:
                    continue
                pts = pose.keypoints_px[pose.found]
                square = SquareCrop.around((*pts.min(axis=0), *pts.max(axis=0)),
                                           config.crop.scale)
                crops.append(cv2.cvtColor(square.cut(small, INPUT_PX), cv2.COLOR_BGR2RGB))
    if not crops:
        raise SystemExit(f"no person was found in {recording}")
    return np.stack(crops[::every])


def decoding_ops(model: Any) -> list[str]:
    """Names of the ops after the last convolutions (MoveNet's decoding), kept float."""
    ops = model.get_ordered_ops()
    feeds_conv: set[str] = set()  # ops from which a convolution is reachable
    for op in reversed(ops):
        users = [t.get_node() for out in op.outputs() for t in out.get_target_inputs()]
        if any(u.get_type_name() in CONV_OPS or u.get_friendly_name() in feeds_conv
               for u in users):
            feeds_conv.add(op.get_friendly_name())
    return [op.get_friendly_name() for op in ops
            if op.get_friendly_name() not in feeds_conv
            and op.get_type_name() not in (*CONV_OPS, "Constant", "Parameter", "Result")]


def quantize(source: Path, crops: np.ndarray) -> Any:
    """The INT8 OpenVINO model: constants folded, decoding float, NNCF PTQ on the crops."""
    import nncf
    import openvino as ov
    from openvino import passes

    model = ov.Core().read_model(str(source))
    manager = passes.Manager()
    manager.register_pass(passes.ConstantFolding())
    manager.run_passes(model)
    dataset = nncf.Dataset(list(crops), lambda crop: {0: crop[None]})
    return nncf.quantize(model, dataset, subset_size=len(crops),
                         ignored_scope=nncf.IgnoredScope(names=decoding_ops(model)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--recording", type=Path, default=RECORDING,
                        help="the recording whose MoveNet crops calibrate (not the eval's)")
    parser.add_argument("--every", type=int, default=EVERY, help="keep every n-th crop")
    parser.add_argument("--out", type=Path, default=ROOT / "perception" / "weights")
    args = parser.parse_args()
    import openvino as ov

    digest = sha256(SOURCE.read_bytes())
    if digest != OUTPUT_SHA256["thunder"]:
        raise SystemExit(f"{SOURCE}: sha256 {digest}, expected {OUTPUT_SHA256['thunder']} "
                         "(rebuild it with tools/build_movenet_weights.py)")
    crops = calibration_crops(args.recording, args.every)
    crops_digest = sha256(crops.tobytes())
    print(f"calibration: {len(crops)} crops from {args.recording} (every {args.every}), "
          f"sha256 {crops_digest}")
    if crops_digest != CROPS_SHA256:
        print(f"WARNING: the calibration crops differ from the committed build's "
              f"({CROPS_SHA256}); see PROVENANCE.md", file=sys.stderr)
    model = quantize(SOURCE, crops)
    args.out.mkdir(parents=True, exist_ok=True)
    xml = args.out / f"{NAME}.xml"
    ov.save_model(model, str(xml), compress_to_fp16=False)
    for path in (xml, xml.with_suffix(".bin")):
        data = path.read_bytes()
        shown = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        print(f"wrote   {shown}  {len(data)} bytes  sha256 {sha256(data)}")
        expected = OUTPUT_FILES_SHA256.get(path.name, sha256(data))
        if expected != sha256(data):
            print(f"WARNING: {path.name} differs from the committed one ({expected}); "
                  "see PROVENANCE.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
