"""Pose network backends: one base class; torch (reference), ONNX Runtime, OpenVINO (fastest).

A backend maps a network-sized BGR image to heatmaps and PAFs; resizing, cropping and
decoding live in `perception.pose.estimator`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from pathlib import Path
from typing import Any, ClassVar, Literal

import numpy as np

from hri.core.errors import InputDataError, choices
from perception.pose.skeleton import N_HEATMAPS, N_PAF_CHANNELS, NET_STRIDE

WEIGHTS_DIR = Path(__file__).resolve().parents[1] / "weights"
NPZ_PATH = WEIGHTS_DIR / "mobilenet_thin.npz"
# Only fp32 ships: static int8 (QDQ) runs ~2.5x faster here but loses the people (see
# `hri bench pose --int8` and PROVENANCE.md); dynamic int8 is slower than fp32.
OnnxModel = Literal["fp32"]
ONNX_PATHS: dict[OnnxModel, Path] = {
    "fp32": WEIGHTS_DIR / "mobilenet_thin.onnx",
}
GraphOptimization = Literal["disable", "basic", "extended", "all"]


def check_image(image: object, what: str = "image") -> np.ndarray:
    """Return image as (H, W, 3) uint8 BGR or raise InputDataError saying what is accepted."""
    if not isinstance(image, np.ndarray):
        raise InputDataError(
            f"{what} is a {type(image).__name__}; expected a numpy uint8 array (H, W, 3) BGR")
    if image.dtype != np.uint8:
        nan = " (it contains NaN)" if image.dtype.kind == "f" and np.isnan(image).any() else ""
        raise InputDataError(
            f"{what} has dtype {image.dtype}{nan}; expected uint8 BGR (H, W, 3)")
    if image.ndim != 3 or image.shape[2] != 3:
        raise InputDataError(f"{what} has shape {image.shape}; expected (H, W, 3) BGR")
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise InputDataError(f"{what} is empty (shape {image.shape}); expected H, W > 0")
    return image


class PoseBackend(ABC):
    """Runs the pose network on one network-sized image.

    `infer(image)` takes (H, W, 3) uint8 BGR with H and W positive multiples of 8 and returns
    heatmaps (19, H/8, W/8) and PAFs (38, H/8, W/8), float32.
    """

    name: ClassVar[str]

    def infer(self, image_bgr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Validate, run the network, check the output shapes."""
        image = check_image(image_bgr)
        h, w = image.shape[:2]
        if h % NET_STRIDE or w % NET_STRIDE:
            raise InputDataError(
                f"network input is {w}x{h}; width and height must be multiples of {NET_STRIDE}")
        # The network takes BGR 0-255 as float without normalisation.
        heatmaps, pafs = self._run(image.astype(np.float32)[None])
        expected = (h // NET_STRIDE, w // NET_STRIDE)
        if heatmaps.shape != (N_HEATMAPS, *expected) or pafs.shape != (N_PAF_CHANNELS, *expected):
            raise InputDataError(
                f"backend {self.name!r} returned {heatmaps.shape} and {pafs.shape}; expected "
                f"({N_HEATMAPS}, {expected[0]}, {expected[1]}) and ({N_PAF_CHANNELS}, ...)")
        return heatmaps, pafs

    @abstractmethod
    def _run(self, image_nhwc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(1, H, W, 3) float32 -> heatmaps (19, h, w), pafs (38, h, w) float32."""


class TorchBackend(PoseBackend):
    """Reference backend: the torch module built from the shipped `.npz` weights."""

    name: ClassVar[str] = "torch"

    def __init__(self, weights: Path = NPZ_PATH) -> None:
        import torch  # heavy and optional (the `reference` extra)

        from perception.pose.graph import load_graph
        from perception.pose.torch_net import PoseNet

        self._torch = torch
        self._net = PoseNet(load_graph(weights)).eval()

    def _run(self, image_nhwc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with self._torch.inference_mode():
            heatmaps, pafs = self._net(self._torch.from_numpy(image_nhwc))
        return heatmaps[0].numpy(), pafs[0].numpy()


class OnnxBackend(PoseBackend):
    """Fast path: the exported ONNX model on ONNX Runtime's CPU provider.

    intra_op_num_threads: threads of one inference. Spinning is off: when ORT alternates with
    OpenCV work, spinning threads make both about twice as slow (DESIGN.md).
    """

    name: ClassVar[str] = "onnx"

    def __init__(self, model: OnnxModel | Path = "fp32", intra_op_num_threads: int = 2,
                 graph_optimization: GraphOptimization = "all") -> None:
        path = _onnx_path(model)
        self._session = cpu_session(path, intra_op_num_threads, graph_optimization)
        self.model_path = path

    def _run(self, image_nhwc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        heatmaps, pafs = self._session.run(["heatmaps", "pafs"], {"image": image_nhwc})
        return np.asarray(heatmaps[0]), np.asarray(pafs[0])


def cpu_session(path: Path, threads: int, graph_optimization: GraphOptimization = "all") -> Any:
    """Open an ONNX Runtime CPU session: `threads` intra-op threads, one inter-op, no spinning.

    Spinning is off: when ORT alternates with OpenCV work, spinning threads make both about
    twice as slow (DESIGN.md).
    """
    import onnxruntime as ort  # optional (the `perception` extra)

    if threads < 1:
        raise InputDataError(f"intra_op_num_threads is {threads}; must be >= 1")
    levels = {
        "disable": ort.GraphOptimizationLevel.ORT_DISABLE_ALL,
        "basic": ort.GraphOptimizationLevel.ORT_ENABLE_BASIC,
        "extended": ort.GraphOptimizationLevel.ORT_ENABLE_EXTENDED,
        "all": ort.GraphOptimizationLevel.ORT_ENABLE_ALL,
    }
    if graph_optimization not in levels:
        raise InputDataError(f"unknown graph_optimization {graph_optimization!r}; "
                             f"accepted: {choices(levels)}")
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.graph_optimization_level = levels[graph_optimization]
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")
    return ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])


Precision = Literal["f32", "bf16"]
RUNTIME_CACHE_SHAPES = 160  # >= every shape a 288x512 box makes in steps of 32 px
PRECISIONS: tuple[Precision, ...] = ("f32", "bf16")


class OpenVinoBackend(PoseBackend):
    """The same ONNX model on OpenVINO's CPU plugin (measured 1.7x ORT's speed in f32 here).

    precision: the inference precision asked for. "bf16" runs the convolutions in bfloat16
    on CPUs that have it (AMX/AVX-512 BF16; ~4x ORT's speed here) with float32 accumulation
    and outputs; on CPUs without it OpenVINO runs f32 and `precision_used` says so. One
    dynamic-shape model serves every ROI size; threads are not pinned to cores, because
    the pipeline shares two cores with the controller and the other nodes.
    """

    name: ClassVar[str] = "openvino"

    def __init__(self, model: OnnxModel | Path = "fp32", num_threads: int = 1,
                 precision: Precision = "bf16") -> None:
        path = _onnx_path(model)
        if num_threads < 1:
            raise InputDataError(f"num_threads is {num_threads}; must be >= 1")
        # The plugin keeps compiled kernels per input shape; ROI crops give many shapes, and
        # unbounded that grew to ~800 MB over 400 shapes (measured): bound it.
        compiled = compile_cpu_model(path, num_threads, precision,
                                     {"CPU_RUNTIME_CACHE_CAPACITY": RUNTIME_CACHE_SHAPES})
        self.precision_used = str(compiled.get_property("INFERENCE_PRECISION_HINT").to_string())
        self._outputs = (compiled.output("heatmaps"), compiled.output("pafs"))
        self._request = compiled.create_infer_request()
        self.model_path = path
        # One inference now: two threads touching a fresh request's tensors for the first time
        # at once can deadlock in OpenVINO's Python binding (seen with two workers' first
        # frames); after a first use they run side by side.
        self._run(np.zeros((1, 2 * NET_STRIDE, 2 * NET_STRIDE, 3), dtype=np.float32))

    def _run(self, image_nhwc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        result = self._request.infer({0: image_nhwc})
        # copies: the request reuses its output buffers on the next call
        return (np.array(result[self._outputs[0]][0]), np.array(result[self._outputs[1]][0]))


def compile_cpu_model(path: Path, threads: int, precision: Precision,
                      extra: dict[str, Any] | None = None) -> Any:
    """Compile a model file (ONNX, TFLite) for OpenVINO's CPU plugin, one stream, low latency.

    threads: inference threads (≥ 1); precision: "bf16" or "f32" (bf16 falls back to f32 on
    CPUs without it); threads are not pinned (the pipeline shares the cores); extra: more
    plugin properties. Returns the compiled model.
    """
    import openvino as ov  # optional (the `perception` extra)

    if threads < 1:
        raise InputDataError(f"threads is {threads}; must be >= 1")
    if precision not in PRECISIONS:
        raise InputDataError(f"unknown precision {precision!r}; accepted: {choices(PRECISIONS)}")
    core = ov.Core()
    return core.compile_model(core.read_model(str(path)), "CPU", {
        "INFERENCE_NUM_THREADS": threads,
        "INFERENCE_PRECISION_HINT": precision,
        "PERFORMANCE_HINT": "LATENCY",
        "NUM_STREAMS": 1,
        "ENABLE_CPU_PINNING": False,
        **(extra or {}),
    })


def _onnx_path(model: OnnxModel | Path) -> Path:
    if isinstance(model, Path):
        path = model
    elif model in ONNX_PATHS:
        path = ONNX_PATHS[model]
    else:
        raise InputDataError(f"unknown ONNX model {model!r}; accepted: {choices(ONNX_PATHS)}")
    if not path.is_file():
        raise InputDataError(
            f"ONNX model {str(path)!r} does not exist; rebuild with tools/build_pose_weights.py")
    return path


BackendName = Literal["openvino", "onnx", "torch"]
BACKENDS: tuple[BackendName, ...] = ("openvino", "onnx", "torch")


def make_backend(name: BackendName = "openvino", *, intra_op_num_threads: int = 2,
                 model: OnnxModel = "fp32", precision: Precision = "bf16") -> PoseBackend:
    """Build a backend by name; raise InputDataError listing the names accepted.

    intra_op_num_threads: threads of one inference (ONNX Runtime and OpenVINO); precision:
    OpenVINO's inference precision (the other backends run float32).
    """
    if name == "openvino":
        return OpenVinoBackend(model, num_threads=intra_op_num_threads, precision=precision)
    if name == "onnx":
        return OnnxBackend(model, intra_op_num_threads=intra_op_num_threads)
    if name == "torch":
        return TorchBackend()
    raise InputDataError(f"unknown pose backend {name!r}; accepted: {choices(BACKENDS)}")
