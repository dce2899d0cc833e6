"""tools/build_movenet_weights.py: TF.js graph ops become ONNX with TensorFlow's semantics.

A small graph of the ops MoveNet uses (fused convolutions with SAME padding and an odd
stride-2 pixel, depthwise, bilinear upsampling with half-pixel centres, a broadcast constant,
reshape and argmax) is converted and run on ONNX Runtime against NumPy written from TF's
definitions; the npm tarball itself is not needed.
"""

from __future__ import annotations

import base64
import importlib.util
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _tool() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "build_movenet_weights", ROOT / "tools" / "build_movenet_weights.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # its dataclasses look their module up while being built
    spec.loader.exec_module(mod)
    return mod


def _s(text: str) -> dict[str, str]:
    return {"s": base64.b64encode(text.encode()).decode()}


def _conv(name: str, op: str, inputs: list[str], stride: int, fused: list[str]) -> dict[str, Any]:
    return {"name": name, "op": op, "input": inputs, "attr": {
        "strides": {"list": {"i": ["1", str(stride), str(stride), "1"]}},
        "padding": _s("SAME"), "data_format": _s("NHWC"),
        "dilations": {"list": {"i": ["1", "1", "1", "1"]}},
        "fused_ops": {"list": {"s": [_s(f)["s"] for f in fused]}}}}


def _same_pad(x: np.ndarray, k: int, s: int) -> np.ndarray:
    """TF SAME: total padding (out-1)*s + k - n, the odd pixel after (bottom/right)."""
    n = x.shape[1]
    out = -(-n // s)
    total = max((out - 1) * s + k - n, 0)
    lo, hi = total // 2, total - total // 2
    return np.pad(x, ((0, 0), (lo, hi), (lo, hi), (0, 0)))


def _conv_ref(x: np.ndarray, w: np.ndarray, s: int) -> np.ndarray:  # HWIO
    k = w.shape[0]
    xp = _same_pad(x, k, s)
    out = -(-x.shape[1] // s)
    y = np.zeros((1, out, out, w.shape[3]))
    for i in range(out):
        for j in range(out):
            patch = xp[0, i * s:i * s + k, j * s:j * s + k, :]
            y[0, i, j] = np.einsum("hwc,hwco->o", patch, w)
    return y


def _depthwise_ref(x: np.ndarray, w: np.ndarray) -> np.ndarray:  # (k, k, C, 1)
    k = w.shape[0]
    xp = _same_pad(x, k, 1)
    y = np.zeros_like(x)
    for i in range(x.shape[1]):
        for j in range(x.shape[2]):
            y[0, i, j] = np.einsum("hwc,hwc->c", xp[0, i:i + k, j:j + k, :], w[..., 0])
    return y


def _resize_ref(x: np.ndarray, size: int) -> np.ndarray:
    """Bilinear with half-pixel centres (TF half_pixel_centers=True, align_corners=False)."""
    n = x.shape[1]
    src = np.clip((np.arange(size) + 0.5) * n / size - 0.5, 0, n - 1)
    lo = np.floor(src).astype(int)
    hi = np.minimum(lo + 1, n - 1)
    f = src - lo
    rows = x[:, lo] * (1 - f)[None, :, None, None] + x[:, hi] * f[None, :, None, None]
    return rows[:, :, lo] * (1 - f)[None, None, :, None] + rows[:, :, hi] * f[None, None, :, None]


def test_converted_ops_match_tensorflows_definitions() -> None:
    import onnx
    import onnxruntime as ort
    from onnx import helper

    tool = _tool()
    rng = np.random.default_rng(0)
    w1 = rng.normal(0, 0.05, (3, 3, 3, 4)).astype(np.float16)
    b1 = rng.normal(0, 0.5, (4,)).astype(np.float16)
    w2 = rng.normal(0, 0.3, (3, 3, 4, 1)).astype(np.float16)
    b2 = rng.normal(0, 0.5, (4,)).astype(np.float16)
    c = rng.normal(0, 1.0, (1, 1, 1, 4)).astype(np.float16)
    weights = {"w1": w1, "b1": b1, "w2": w2, "b2": b2, "c": c,
               "size": np.array([10, 10], np.int32), "shape": np.array([1, -1, 4], np.int32),
               "axis": np.array(1, np.int32)}
    nodes = [
        {"name": "input", "op": "Placeholder", "attr": {
            "shape": {"shape": {"dim": [{"size": "1"}, {"size": "8"}, {"size": "8"},
                                        {"size": "3"}]}}}},
        {"name": "cast", "op": "Cast", "input": ["input"],
         "attr": {"DstT": {"type": "DT_FLOAT"}}},
        _conv("conv", "_FusedConv2D", ["cast", "w1", "b1"], 2, ["BiasAdd", "Relu6"]),
        _conv("dw", "FusedDepthwiseConv2dNative", ["conv", "w2", "b2"], 1,
              ["BiasAdd", "Relu"]),
        {"name": "add", "op": "AddV2", "input": ["dw", "c"], "attr": {}},
        {"name": "up", "op": "ResizeBilinear", "input": ["add", "size"],
         "attr": {"half_pixel_centers": {"b": True}, "align_corners": {"b": False}}},
        {"name": "sig", "op": "Sigmoid", "input": ["up"], "attr": {}},
        {"name": "flat", "op": "Reshape", "input": ["sig", "shape"], "attr": {}},
        {"name": "best", "op": "ArgMax", "input": ["flat", "axis"],
         "attr": {"output_type": {"type": "DT_INT32"}}},
    ]
    conv = tool.Converter(weights, "fp16")
    for node in nodes:
        conv.convert(node)
    flat, best = conv.nhwc("flat"), conv.nhwc("best")
    graph = helper.make_graph(
        conv.nodes, "t", conv.inputs,
        [helper.make_tensor_value_info(flat.name, onnx.TensorProto.FLOAT, [1, 100, 4]),
         helper.make_tensor_value_info(best.name, onnx.TensorProto.INT32, [1, 4])],
        conv.initializers)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", tool.OPSET)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    session = ort.InferenceSession(model.SerializeToString(), providers=["CPUExecutionProvider"])
    image = rng.integers(0, 256, (1, 8, 8, 3), dtype=np.uint8)
    got_flat, got_best = session.run(None, {"image": image})

    x = image.astype(np.float64)
    y = np.clip(_conv_ref(x, w1.astype(np.float64), 2) + b1, 0, 6)  # 8 -> 4: the odd pixel after
    y = np.maximum(_depthwise_ref(y, w2.astype(np.float64)) + b2, 0)
    y = _resize_ref(y + c, 10)
    want = (1 / (1 + np.exp(-y))).reshape(1, -1, 4)
    np.testing.assert_allclose(got_flat, want, atol=1e-5)
    np.testing.assert_array_equal(got_best, want.argmax(axis=1))


def test_same_padding_and_unsupported_ops_are_reported() -> None:
    tool = _tool()
    assert tool._tf_pads("SAME", (9, 9), (3, 3), (2, 2)) == ([1, 1, 1, 1], (5, 5))
    assert tool._tf_pads("SAME", (256, 256), (3, 3), (2, 2)) == ([0, 0, 1, 1], (128, 128))
    assert tool._tf_pads("VALID", (8, 8), (3, 3), (1, 1)) == ([0, 0, 0, 0], (6, 6))
    conv = tool.Converter({}, "fp32")
    with pytest.raises(SystemExit, match="op Einsum is not supported"):
        conv.convert({"name": "e", "op": "Einsum", "input": [], "attr": {}})
    with pytest.raises(SystemExit, match="used before it is produced"):
        conv.convert({"name": "s", "op": "Sigmoid", "input": ["nothing"], "attr": {}})


def test_weights_are_read_in_manifest_order_with_their_dtypes() -> None:
    tool = _tool()
    a = np.arange(6, dtype="<f2").reshape(2, 3)
    b = np.array([7, -8], dtype="<i4")
    manifest = [{"weights": [
        {"name": "a", "shape": [2, 3], "dtype": "float32",
         "quantization": {"dtype": "float16", "original_dtype": "float32"}},
        {"name": "b", "shape": [2], "dtype": "int32"}]}]
    values = tool.read_weights(manifest, a.tobytes() + b.tobytes())
    np.testing.assert_array_equal(values["a"], a)
    np.testing.assert_array_equal(values["b"], b)
    with pytest.raises(SystemExit, match="covers 20 bytes, the .bin has 24"):
        tool.read_weights(manifest, a.tobytes() + b.tobytes() + b"\0" * 4)
