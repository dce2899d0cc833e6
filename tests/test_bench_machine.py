"""The machine facts every `hri bench` JSON carries: CPU model and its bf16 instruction sets."""

from __future__ import annotations

from hri.evaluation.bench.machine import cpu_facts, machine_facts, precision_used

AMD = """processor\t: 0
model name\t: AMD EPYC 9R14 96-Core Processor
flags\t\t: fpu avx512f avx512_bf16 avx512_vnni
processor\t: 1
model name\t: AMD EPYC 9R14 96-Core Processor
flags\t\t: fpu avx512f avx512_bf16 avx512_vnni
"""
XEON = """model name\t: Intel(R) Xeon(R) Platinum 8488C
flags\t\t: fpu avx512f avx512_bf16 amx_bf16 amx_tile amx_int8
"""


def test_cpu_model_and_bf16_flags_are_read_from_cpuinfo() -> None:
    amd = cpu_facts(AMD)
    assert amd["cpu_model"] == "AMD EPYC 9R14 96-Core Processor"
    assert amd["avx512_bf16"] is True and amd["amx"] is False
    xeon = cpu_facts(XEON)
    assert xeon["cpu_model"].startswith("Intel(R) Xeon(R)")
    assert xeon["amx"] is True and xeon["avx512_bf16"] is True
    bare = cpu_facts("flags\t: fpu sse2\n")
    assert bare["amx"] is False and bare["avx512_bf16"] is False


def test_machine_block_names_cpu_precision_and_load() -> None:
    facts = machine_facts()
    for key in ("cpu_model", "amx", "avx512_bf16", "openvino_bf16", "network_precision",
                "load_average_1min", "python"):
        assert key in facts
    # OpenVINO runs bf16 exactly where the CPU has one of the bf16 instruction sets
    if facts["openvino_bf16"] is not None:
        assert facts["openvino_bf16"] == (facts["amx"] or facts["avx512_bf16"])
        assert facts["network_precision"] == ("bf16" if facts["openvino_bf16"] else "f32")


def test_precision_used_defaults_to_f32() -> None:
    class Reports:
        precision_used = "bf16"

    assert precision_used(Reports()) == "bf16"
    assert precision_used(object()) == "f32"
