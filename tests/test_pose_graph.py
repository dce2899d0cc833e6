"""GraphDef reading and the torch module against TF's definitions, on a small synthetic graph.

The reference below follows TF's documented semantics directly (NHWC, HWIO kernels, "SAME":
out = ceil(n / s), the odd padding pixel after), with plain loops, so layout and padding
mistakes of the converter show up as numbers.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from tensorboard.compat.proto import graph_pb2

from hri.core.errors import InputDataError
from perception.pose.graph import (
    HEATMAP_OUTPUT,
    PAF_OUTPUT,
    ConvLayer,
    load_graph,
    parse_graphdef,
    save_graph,
)
from perception.pose.torch_net import PoseNet, same_padding


def tf_same_pad(n: int, k: int, s: int) -> tuple[int, int]:
    out = -(-n // s)
    total = max((out - 1) * s + k - n, 0)
    return total // 2, total - total // 2


def ref_conv(x: np.ndarray, w: np.ndarray, s: int, depthwise: bool) -> np.ndarray:
    """x (H, W, C), w (kh, kw, C, O) or depthwise (kh, kw, C, 1)."""
    kh, kw = w.shape[:2]
    (t, b), (left, r) = tf_same_pad(x.shape[0], kh, s), tf_same_pad(x.shape[1], kw, s)
    xp = np.pad(x, ((t, b), (left, r), (0, 0)))
    oh, ow = -(-x.shape[0] // s), -(-x.shape[1] // s)
    out = np.zeros((oh, ow, x.shape[2] if depthwise else w.shape[3]))
    for i in range(oh):
        for j in range(ow):
            patch = xp[i * s:i * s + kh, j * s:j * s + kw, :]
            if depthwise:
                out[i, j] = np.einsum("hwc,hwc->c", patch, w[:, :, :, 0])
            else:
                out[i, j] = np.einsum("hwc,hwco->o", patch, w)
    return out


def ref_maxpool(x: np.ndarray, k: int, s: int) -> np.ndarray:
    (t, b), (left, r) = tf_same_pad(x.shape[0], k, s), tf_same_pad(x.shape[1], k, s)
    xp = np.pad(x, ((t, b), (left, r), (0, 0)), constant_values=-np.inf)
    oh, ow = -(-x.shape[0] // s), -(-x.shape[1] // s)
    return np.array([[xp[i * s:i * s + k, j * s:j * s + k].max(axis=(0, 1)) for j in range(ow)]
                     for i in range(oh)])


class GraphBuilder:
    def __init__(self) -> None:
        self.graph = graph_pb2.GraphDef()
        node = self.graph.node.add(name="image", op="Placeholder")
        node.attr["dtype"].type = 1

    def const(self, name: str, value: np.ndarray) -> str:
        node = self.graph.node.add(name=name, op="Const")
        tensor = node.attr["value"].tensor
        tensor.dtype = 3 if value.dtype == np.int32 else 1
        for d in value.shape:
            tensor.tensor_shape.dim.add(size=d)
        tensor.tensor_content = value.tobytes()
        return name

    def op(self, name: str, op: str, inputs: list[str], stride: int | None = None,
           ksize: int | None = None) -> str:
        node = self.graph.node.add(name=name, op=op)
        node.input.extend(inputs)
        if stride is not None:
            node.attr["strides"].list.i.extend([1, stride, stride, 1])
            node.attr["padding"].s = b"SAME"
            node.attr["data_format"].s = b"NHWC"
        if ksize is not None:
            node.attr["ksize"].list.i.extend([1, ksize, ksize, 1])
        return name


def build(rng: np.random.Generator) -> tuple[bytes, dict[str, np.ndarray]]:
    g = GraphBuilder()
    w: dict[str, np.ndarray] = {
        "w0": rng.normal(size=(3, 3, 3, 4)).astype(np.float32),
        "b0": rng.normal(size=4).astype(np.float32),
        "w1": rng.normal(size=(3, 3, 4, 1)).astype(np.float32),
        "b1": rng.normal(size=4).astype(np.float32),
        "w2": rng.normal(size=(1, 1, 8, 5)).astype(np.float32),
        "b2": rng.normal(size=5).astype(np.float32),
        "w3": rng.normal(size=(3, 3, 8, 2)).astype(np.float32),
        "b3": rng.normal(size=2).astype(np.float32),
    }
    c0 = g.op("c0", "Conv2D", ["image", g.const("w0", w["w0"])], stride=2)
    r0 = g.op("r0", "Relu", [g.op("c0b", "BiasAdd", [c0, g.const("b0", w["b0"])])])
    d1 = g.op("d1", "DepthwiseConv2dNative", [r0, g.const("w1", w["w1"])], stride=2)
    r1 = g.op("r1", "Relu", [g.op("d1b", "BiasAdd", [d1, g.const("b1", w["b1"])])])
    pool = g.op("pool", "MaxPool", [r0], stride=2, ksize=2)
    cat = g.op("cat", "ConcatV2", [r1, pool, g.const("axis", np.array(3, dtype=np.int32))])
    c2 = g.op("c2", "Conv2D", [cat, g.const("w2", w["w2"])], stride=1)
    g.op(HEATMAP_OUTPUT, "BiasAdd", [c2, g.const("b2", w["b2"])])
    c3 = g.op("c3", "Conv2D", [cat, g.const("w3", w["w3"])], stride=1)
    g.op(PAF_OUTPUT, "BiasAdd", [c3, g.const("b3", w["b3"])])
    return g.graph.SerializeToString(), w


def reference_forward(x: np.ndarray, w: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    r0 = np.maximum(ref_conv(x, w["w0"], 2, False) + w["b0"], 0)
    r1 = np.maximum(ref_conv(r0, w["w1"], 2, True) + w["b1"], 0)
    cat = np.concatenate([r1, ref_maxpool(r0, 2, 2)], axis=2)
    return ref_conv(cat, w["w2"], 1, False) + w["b2"], ref_conv(cat, w["w3"], 1, False) + w["b3"]


@pytest.mark.parametrize(("h", "w"), [(16, 24), (13, 11), (15, 18), (9, 7)])
def test_module_matches_tf_semantics_even_and_odd_sizes(h: int, w: int, tmp_path: Path) -> None:
    rng = np.random.default_rng(h * 100 + w)
    data, weights = build(rng)
    graph = parse_graphdef(data)
    assert [type(layer).__name__ for layer in graph.layers] == [
        "ConvLayer", "ConvLayer", "PoolLayer", "ConcatLayer", "ConvLayer", "ConvLayer"]
    assert isinstance(graph.layers[0], ConvLayer) and graph.layers[0].relu
    save_graph(graph, tmp_path / "g.npz")
    net = PoseNet(load_graph(tmp_path / "g.npz")).eval()
    x = rng.uniform(0, 255, size=(h, w, 3)).astype(np.float32)
    with torch.no_grad():
        heat, paf = net(torch.from_numpy(x)[None])
    ref_heat, ref_paf = reference_forward(x.astype(np.float64), weights)
    np.testing.assert_allclose(heat[0].numpy().transpose(1, 2, 0), ref_heat, rtol=1e-4,
                               atol=1e-2)
    np.testing.assert_allclose(paf[0].numpy().transpose(1, 2, 0), ref_paf, rtol=1e-4, atol=1e-2)


@pytest.mark.parametrize(("n", "k", "s", "expected"),
                         [(8, 3, 2, (0, 1)), (7, 3, 2, (1, 1)), (9, 3, 1, (1, 1)),
                          (8, 2, 2, (0, 0)), (5, 1, 1, (0, 0)), (3, 5, 2, (2, 2))])
def test_same_padding_puts_the_odd_pixel_after(n: int, k: int, s: int,
                                                expected: tuple[int, int]) -> None:
    assert same_padding(n, k, s) == expected


def test_unsupported_ops_and_missing_files_are_reported(tmp_path: Path) -> None:
    g = GraphBuilder()
    g.op("sig", "Sigmoid", ["image"])
    with pytest.raises(InputDataError, match="node 'sig' has op 'Sigmoid'; supported ops:"):
        parse_graphdef(g.graph.SerializeToString())
    with pytest.raises(InputDataError, match="does not exist"):
        load_graph(tmp_path / "missing.npz")
    np.savez(tmp_path / "other.npz", a=np.zeros(3))
    with pytest.raises(InputDataError, match="not a pose graph file"):
        load_graph(tmp_path / "other.npz")


def test_shipped_weights_hold_the_mobilenet_thin_graph() -> None:
    from perception.pose.backend import NPZ_PATH

    graph = load_graph(NPZ_PATH)
    convs = [layer for layer in graph.layers if isinstance(layer, ConvLayer)]
    assert len(convs) == 143  # 72 Conv2D + 71 depthwise in graph_opt.pb
    assert sum(layer.depthwise for layer in convs) == 71
    assert sum(v.size for v in graph.weights.values()) == 1947834
    assert graph.weights[f"{graph.heatmap_output}/b"].shape == (19,)
    assert graph.weights[f"{graph.paf_output}/b"].shape == (38,)
