"""The safety suite end to end: dangerous enough for `unguarded`, safe under `hri`, no stalls."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from control.safety.decider import Decided
from control.safety.human_aware import PathState
from control.sim.oracle import VIOLATION_KINDS
from hri.cli.main import main
from hri.core.errors import ConfigError
from hri.evaluation.scenarios.suite import RunResult, aggregate, make_specs, run_scenario

# A leaner: walks up, leans the head in over the table twice, steps back and leaves at ~8 s.
DANGEROUS = make_specs("dangerous", 1, 3, duration_s=12.0)[0]
PROGRESS: dict[str, list[float]] = {"hri": [], "unguarded": []}


@pytest.fixture(scope="module")
def dangerous_runs() -> dict[str, RunResult]:
    out = {}
    for c, log in PROGRESS.items():
        log.clear()

        def record(i: int, t: float, state: PathState, scale: float,
                   log: list[float] = log) -> None:
            log.append(state.sigma)

        out[c] = run_scenario(DANGEROUS, c, on_cycle=record)
    return out


def test_a_person_reaching_in_is_hit_by_the_unguarded_arm_and_not_by_hri(
        dangerous_runs: dict[str, RunResult]) -> None:
    assert dangerous_runs["unguarded"].violations, "the scenario must be dangerous"
    assert dangerous_runs["hri"].violations == ()
    assert dangerous_runs["hri"].min_separation_m > dangerous_runs["unguarded"].min_separation_m
    assert dangerous_runs["hri"].cycles > 0.3  # it works, it is not frozen


def test_aggregate_reports_the_issue_keys(dangerous_runs: dict[str, RunResult]) -> None:
    out = aggregate(list(dangerous_runs.values()), ["hri", "unguarded"])
    for name in ("hri", "unguarded"):
        for key in ("violations", "min_separation_m", "cycles_rel_unguarded",
                    "stopped_fraction"):
            assert key in out[name]
    assert out["unguarded"]["cycles_rel_unguarded"] == 1.0
    assert out["unguarded"]["violations"] == 1 and out["hri"]["violations"] == 0
    assert 0.0 < out["hri"]["cycles_rel_unguarded"] < 1.0
    # Every kind is reported for every controller, the directed judgement beside the full one.
    for name in ("hri", "unguarded"):
        assert set(out[name]["violations_by_kind"]) == set(VIOLATION_KINDS)
    assert out["hri"]["violations_by_kind"]["separation-directed"] == 0
    unguarded = out["unguarded"]["violations_by_kind"]
    assert 0 < unguarded["separation-directed"] <= unguarded["separation"]


def test_the_task_goes_on_at_full_rate_once_people_leave(
        dangerous_runs: dict[str, RunResult]) -> None:
    t_left = dangerous_runs["hri"].people_left_s
    assert t_left < 9.0, "the scenario's person must leave before its end"

    def arrivals_after(sig: list[float], start: int) -> int:
        s = np.array(sig[start:])
        return int(np.sum(np.diff(s) < -0.5))  # σ drops back to 0 at each waypoint

    start = int(t_left / 0.004) + 250  # a second to get back up to speed
    ours = arrivals_after(PROGRESS["hri"], start)
    free = arrivals_after(PROGRESS["unguarded"], start)
    assert ours >= 2 and ours >= free - 1


def test_cli_writes_the_json(tmp_path: Path) -> None:
    out = tmp_path / "safety.json"
    rc = main(["eval", "safety", "--scenarios", "1", "--seed", "5", "--duration", "2",
               "--controllers", "hri,unguarded", "--json", str(out)])
    assert rc == 0
    data = json.loads(out.read_text())
    assert data["seed"] == 5 and data["scenarios"] == 1
    assert set(data["controllers"]) == {"hri", "unguarded"}
    assert data["perception"]["keypoint_hold"] is True
    assert data["perception"]["uncertainty_mode"] in ("coverage", "per-frame", "per-frame-floor")
    rc = main(["eval", "safety", "--scenarios", "1", "--seed", "5", "--duration", "2",
               "--controllers", "unguarded", "--no-keypoint-hold", "--json", str(out)])
    assert rc == 0 and json.loads(out.read_text())["perception"]["keypoint_hold"] is False


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(ConfigError, match="unknown controller 'fast'"):
        run_scenario(DANGEROUS, "fast")
    assert main(["eval", "safety", "--scenarios", "0"]) == 2
    assert main(["eval", "safety", "--scenarios", "1", "--decision-period-ms", "1"]) == 2


def test_the_decision_period_option_reaches_the_suite(tmp_path: Path) -> None:
    out = tmp_path / "s.json"
    rc = main(["eval", "safety", "--scenarios", "1", "--seed", "5", "--duration", "2",
               "--controllers", "unguarded", "--decision-period-ms", "8", "--json", str(out)])
    assert rc == 0 and json.loads(out.read_text())["decision_period_s"] == pytest.approx(0.008)
    assert main(["eval", "safety", "--scenarios", "1", "--rate-hz", "0"]) == 2
    rc = main(["eval", "safety", "--scenarios", "1", "--seed", "5", "--duration", "2",
               "--controllers", "unguarded", "--rate-hz", "10", "--json", str(out)])
    assert rc == 0 and json.loads(out.read_text())["perception"]["rate_hz"] == 10.0


def test_on_decision_sees_every_rule_decision_and_the_stops_it_causes() -> None:
    """`run_scenario(on_decision=...)` (tools/suite_stop_causes.py): one call per decision at
    the decision rate, and the decisions it reports are the ones that stopped the arm."""
    from hri.evaluation.scenarios.suite import RunConfig

    seen: list[tuple[float, float, bool]] = []

    def observe(decided: Decided) -> None:
        scene, decision = decided.scene, decided.decision
        assert scene.link_decel is not None and scene.link_decel.shape == (scene.n_links,)
        assert np.all(scene.link_decel > 0.0)
        seen.append((scene.now_s, decision.time_scale, decision.brake))

    cfg = RunConfig()
    r = run_scenario(DANGEROUS, "ssm-classic", cfg, on_decision=observe)
    assert len(seen) == int(np.ceil(DANGEROUS.duration_s / cfg.decision_period_s - 1e-9))
    times = np.array([t for t, _, _ in seen])
    assert np.allclose(np.diff(times), cfg.decision_period_s, atol=cfg.control_period_s)
    stopped = sum(1 for _, s, b in seen if b or s <= 0.0) / len(seen)
    assert stopped > 0.0  # the leaner stops the arm at times
    assert r.stopped_fraction <= stopped + 0.2  # stopped cycles follow the stop decisions


def test_the_stop_cause_tool_names_binding_regions(tmp_path: Path) -> None:
    import runpy
    import sys

    out = tmp_path / "causes.json"
    argv = sys.argv
    sys.argv = ["suite_stop_causes.py", "--suite", "dangerous", "--scenarios", "1", "--seed",
                "3", "--duration", "4", "--json", str(out)]
    try:
        with pytest.raises(SystemExit) as done:
            runpy.run_path(str(Path(__file__).resolve().parents[1] / "tools"
                               / "suite_stop_causes.py"), run_name="__main__")
    finally:
        sys.argv = argv
    assert done.value.code == 0
    data = json.loads(out.read_text())
    (entry,) = data["kinds"].values()
    assert set(entry["cycles"]) == {"hri", "ssm-classic"}
    assert sum(entry["ssm-classic"].values()) == pytest.approx(1.0, abs=1e-3)
    # the leaner slows hri; each such decision names a body region and measured or not
    named = [k for k in entry["hri"] if k.startswith(("limited:", "stopped:"))]
    assert named and all(k.split(":")[2] in ("measured", "unmeasured") for k in named)
