from __future__ import annotations

from control.safety.limits import HriRule, decide
from hri.evaluation.bench.human_aware_cycle import cycle_scene, human_aware_cycle


def test_bench_function_reports_the_cycle_and_scene_sizes() -> None:
    result = human_aware_cycle(iterations=20, warmup=2)
    stats = result["human_aware_cycle_us"]
    assert stats["n"] == 20 and stats["median"] > 0.0 and stats["p99"] >= stats["median"]
    assert result["links"] == 7 and result["hitboxes"] == 20 and result["heatmap_points"] == 35
    # The benchmark scene is a real decision, not a stopped or unconstrained arm.
    scene, params = cycle_scene(0)
    d = decide(HriRule(), scene, params)
    assert 0.0 < d.time_scale < 1.0 and not d.brake
