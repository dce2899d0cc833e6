"""Pose networks: OpenVINO (f32, bf16) vs ONNX Runtime vs torch per size, grouping, MoveNet.

Runs on the real Pose2Sim frames in tests/data/pose2sim (BSD-3). Network times are per call
with the chosen intra-op threads; grouping is timed on the network output of the same frames.
MoveNet Thunder (the top-down keypoint network) is timed per 256x256 crop of each person
OpenPose found there (ONNX Runtime; OpenVINO f32, bf16 and the INT8 model, each with its
agreement with f32), alone and with its crop and mapping (`TopDownEstimator`).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from hri.core.stats import summarize

FRAMES_DIR = Path(__file__).resolve().parents[3] / "tests" / "data" / "pose2sim"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri bench pose`."""
    parser.add_argument("--sizes", default="320x240,432x368,656x368",
                        help="network input sizes WxH, comma separated (multiples of 8)")
    parser.add_argument("--threads", type=int, default=2, help="ONNX Runtime intra-op threads")
    parser.add_argument("--repeats", type=int, default=20, help="timed calls per size")
    parser.add_argument("--no-torch", action="store_true", help="skip the torch reference")
    parser.add_argument("--no-openvino", action="store_true", help="skip the OpenVINO backend")
    parser.add_argument("--opt-levels", action="store_true",
                        help="also time each ONNX Runtime graph optimisation level")
    parser.add_argument("--int8", action="store_true",
                        help="also build a static int8 (QDQ) model and report speed and error")
    parser.add_argument("--no-movenet", action="store_true",
                        help="skip the MoveNet top-down keypoint network")


def _frames() -> list[np.ndarray]:
    import cv2

    frames = [cv2.imread(str(p)) for p in sorted(FRAMES_DIR.glob("*.jpg"))]
    return [f for f in frames if f is not None]


def _time_calls(fn: Any, x: np.ndarray, repeats: int,
                cpu: list[float] | None = None) -> list[float]:
    """Wall time per call [s]; also appends process CPU time per call [s] to `cpu`.

    CPU time (all threads) is the contention-robust cost on a shared machine: with n busy
    threads and no spinning, an unloaded call takes about cpu / n of wall time.
    """
    fn(x)  # warm-up (allocations, ORT arena)
    samples = []
    for _ in range(repeats):
        c0 = time.process_time()
        t0 = time.perf_counter()
        fn(x)
        samples.append(time.perf_counter() - t0)
        if cpu is not None:
            cpu.append(time.process_time() - c0)
    return samples


def _load_average() -> float:
    # Timings on a shared machine mean little without it.
    try:
        return float(Path("/proc/loadavg").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return float("nan")


def _sized(frame: np.ndarray, w: int, h: int) -> np.ndarray:
    """Letterbox the frame (aspect kept, black padding) into exactly w x h."""
    from perception.pose.estimator import InputSize, letterbox

    scale, net_w, net_h = InputSize(w, h, shrink=False).fit(frame.shape[1], frame.shape[0])
    return letterbox(frame, scale, net_w, net_h)[0]


def _int8_model(src: Path, out: Path, calib: list[np.ndarray]) -> None:
    from onnxruntime.quantization import (
        CalibrationDataReader,
        QuantFormat,
        QuantType,
        quantize_static,
    )
    from onnxruntime.quantization.shape_inference import quant_pre_process

    class Reader(CalibrationDataReader):  # type: ignore[misc]
        def __init__(self) -> None:
            self._it = iter(calib)

        def get_next(self) -> dict[str, np.ndarray] | None:
            x = next(self._it, None)
            return None if x is None else {"image": x.astype(np.float32)[None]}

    pre = out.with_name("pre.onnx")
    quant_pre_process(str(src), str(pre))
    quantize_static(str(pre), str(out), Reader(), quant_format=QuantFormat.QDQ,
                    per_channel=True, activation_type=QuantType.QUInt8,
                    weight_type=QuantType.QInt8)


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Time the backends and grouping; JSON-ready result."""
    from perception.pose.backend import ONNX_PATHS, OnnxBackend, OpenVinoBackend, TorchBackend
    from perception.pose.decode import DecodeParams, decode
    from perception.pose.estimator import InputSize, PoseEstimator

    frames = _frames()
    if not frames:
        return {"ok": False, "error": f"no frames in {FRAMES_DIR}"}
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    onnx = OnnxBackend("fp32", intra_op_num_threads=args.threads)
    torch_backend = None if args.no_torch else TorchBackend()
    openvino = {} if args.no_openvino else {
        p: OpenVinoBackend("fp32", num_threads=args.threads, precision=p)
        for p in ("f32", "bf16")}
    result: dict[str, Any] = {"threads": args.threads, "frames": len(frames), "sizes": {},
                              "load_average_1min": _load_average()}
    for w, h in sizes:
        x = _sized(frames[0], w, h)
        cpu: list[float] = []
        entry: dict[str, Any] = {
            "onnx_ms": summarize(_time_calls(onnx.infer, x, args.repeats, cpu), 1e3),
            "onnx_cpu_ms": summarize(cpu, 1e3)}
        for precision, backend in openvino.items():
            ov_cpu: list[float] = []
            entry[f"openvino_{precision}_ms"] = summarize(
                _time_calls(backend.infer, x, args.repeats, ov_cpu), 1e3)
            entry[f"openvino_{precision}_cpu_ms"] = summarize(ov_cpu, 1e3)
            entry[f"onnx_over_openvino_{precision}_cpu"] = (
                entry["onnx_cpu_ms"]["median"] / entry[f"openvino_{precision}_cpu_ms"]["median"])
            entry[f"openvino_{precision}_used"] = backend.precision_used
        if torch_backend is not None:
            torch_cpu: list[float] = []
            entry["torch_ms"] = summarize(
                _time_calls(torch_backend.infer, x, max(3, args.repeats // 4), torch_cpu), 1e3)
            entry["torch_cpu_ms"] = summarize(torch_cpu, 1e3)
            entry["torch_over_onnx_cpu"] = (entry["torch_cpu_ms"]["median"]
                                            / entry["onnx_cpu_ms"]["median"])
        # Grouping on every frame at this size (people count shows the maps are real).
        grouping, people = [], []
        for frame in frames:
            heat, paf = onnx.infer(_sized(frame, w, h))
            t0 = time.perf_counter()
            found = decode(heat, paf, DecodeParams())
            grouping.append(time.perf_counter() - t0)
            people.append(len(found))
        entry["grouping_ms"] = summarize(grouping, 1e3)
        entry["people_per_frame"] = people
        result["sizes"][f"{w}x{h}"] = entry

    # The estimator end to end (letterbox to the portrait frames' aspect: 208x368).
    estimator = PoseEstimator(onnx, InputSize(432, 368))
    stages: dict[str, list[float]] = {"preprocess": [], "network": [], "grouping": []}
    for _ in range(max(1, args.repeats // len(frames))):
        for frame in frames:
            t = estimator.estimate(frame).timing
            stages["preprocess"].append(t.preprocess_ms)
            stages["network"].append(t.network_ms)
            stages["grouping"].append(t.grouping_ms)
    result["estimator_432x368_box_ms"] = {k: summarize(v) for k, v in stages.items()}

    if args.opt_levels:
        w, h = sizes[0]
        x = _sized(frames[0], w, h)
        result["opt_levels_ms"] = {
            level: summarize(_time_calls(
                OnnxBackend("fp32", intra_op_num_threads=args.threads,
                            graph_optimization=level).infer, x, args.repeats), 1e3)
            for level in ("disable", "basic", "extended", "all")
        }
    if args.int8:
        result["int8"] = _int8_report(onnx, ONNX_PATHS["fp32"], frames, sizes, args)
    if not args.no_movenet:
        result["movenet"] = _movenet_report(args)
    return result


def _movenet_report(args: argparse.Namespace) -> dict[str, Any]:
    """MoveNet Thunder per crop: each backend and precision, then crop + network + mapping."""
    import json

    import cv2

    from perception.pose.movenet import (
        MoveNetOnnx,
        MoveNetOpenVino,
        SquareCrop,
        TopDownEstimator,
    )

    boxes: list[tuple[np.ndarray, tuple[float, float, float, float]]] = []
    for name, persons in json.loads((FRAMES_DIR / "reference.json").read_text()).items():
        image = cv2.imread(str(FRAMES_DIR / f"{name}.jpg"))
        for person in persons:
            pts = np.array(list(person.values()), dtype=np.float64)
            if image is not None and len(pts) >= 10:
                boxes.append((image, (*pts.min(axis=0), *pts.max(axis=0))))
    nets: dict[str, Any] = {"onnx": MoveNetOnnx("thunder", threads=args.threads)}
    if not args.no_openvino:
        nets.update({f"openvino_{p}": MoveNetOpenVino("thunder", threads=args.threads,
                                                      precision=p)
                     for p in ("f32", "bf16", "int8")})
    size = nets["onnx"].input_size
    crops = [cv2.cvtColor(SquareCrop.around(b).cut(img, size), cv2.COLOR_BGR2RGB)
             for img, b in boxes]
    report: dict[str, Any] = {"model": "thunder", "input_px": size, "crops": len(crops),
                              "threads": args.threads}
    # agreement with ONNX Runtime f32 on the same crops: the largest keypoint shift [px of
    # the crop] among keypoints f32 scores >= 0.3 (the pipeline's threshold), the largest
    # score difference
    ref = [nets["onnx"].infer(c) for c in crops]
    for key, net in nets.items():
        if key != "onnx":
            out = [net.infer(c) for c in crops]
            shift = [float(np.hypot(*((o[:, :2] - r[:, :2]) * size).T)[r[:, 2] >= 0.3].max(
                initial=0.0)) for o, r in zip(out, ref, strict=True)]
            report[f"{key}_vs_f32"] = {
                "max_shift_px": max(shift),
                "max_score_diff": max(float(np.abs(o[:, 2] - r[:, 2]).max())
                                      for o, r in zip(out, ref, strict=True))}
    # the nets take turns crop by crop, so a load that comes and goes hits them alike
    wall: dict[str, list[float]] = {key: [] for key in nets}
    cpu: dict[str, list[float]] = {key: [] for key in nets}
    for _ in range(max(1, args.repeats // len(crops))):
        for crop in crops:
            for key, net in nets.items():
                c0 = time.process_time()
                t0 = time.perf_counter()
                net.infer(crop)
                wall[key].append(time.perf_counter() - t0)
                cpu[key].append(time.process_time() - c0)
    for key, net in nets.items():
        report[f"{key}_ms"] = summarize(wall[key], 1e3)
        report[f"{key}_cpu_ms"] = summarize(cpu[key], 1e3)
        report[f"{key}_used"] = net.precision_used
    best = nets.get("openvino_bf16", nets["onnx"])
    estimator = TopDownEstimator(best)
    total: list[float] = []
    for _ in range(max(1, args.repeats // len(boxes))):
        for image, b in boxes:
            t0 = time.perf_counter()
            estimator.estimate(image, b)
            total.append(time.perf_counter() - t0)
    report["top_down_estimate_ms"] = summarize(total, 1e3)
    report["top_down_precision_used"] = best.precision_used
    return report


def _int8_report(onnx: Any, src: Path, frames: list[np.ndarray],
                 sizes: list[tuple[int, ...]], args: argparse.Namespace) -> dict[str, Any]:
    from perception.pose.backend import OnnxBackend
    from perception.pose.decode import decode

    report: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        q_path = Path(tmp) / "int8.onnx"
        _int8_model(src, q_path, [_sized(f, 208, 368) for f in frames])
        q = OnnxBackend(q_path, intra_op_num_threads=args.threads)
        for w, h in sizes:
            x = _sized(frames[0], w, h)
            heat_f, paf_f = onnx.infer(x)
            heat_q, paf_q = q.infer(x)
            report[f"{w}x{h}"] = {
                "int8_ms": summarize(_time_calls(q.infer, x, args.repeats), 1e3),
                "heatmap_abs_err": {"max": float(np.abs(heat_q - heat_f)[:18].max()),
                                    "mean": float(np.abs(heat_q - heat_f)[:18].mean())},
                "paf_abs_err_max": float(np.abs(paf_q - paf_f).max()),
                "people_fp32_vs_int8": [len(decode(heat_f, paf_f)), len(decode(heat_q, paf_q))],
            }
    return report
