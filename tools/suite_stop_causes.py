"""What slows and stops the arm in the safety suite, per rule and person kind (diagnostic).

    .venv/bin/python tools/suite_stop_causes.py --scenarios 30 --seed 0 \\
        [--perception-profile default|none|FILE] [--controllers hri,ssm-classic] [--json F]

Runs the scenarios like `hri eval safety` (one process) and counts each rule decision by its
outcome: ``ok`` (full speed), ``limited``, ``stopped``, ``brake:stale`` / ``brake:invalid``
(the fail-safe). For the ``hri`` rule a limited or stopped decision also names the binding
pair's body region and whether that hitbox was measured (``HAND:unmeasured``: a lost
keypoint, held or not, at the ISO speed): the pair with the smallest allowed-to-nominal
speed ratio. Task cycles per person kind come with it, so one sees where hri gains on
ssm-classic and where it does not.
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from control.safety.decider import Decided, decision_params  # noqa: E402
from control.safety.limits import HriRule, SafetyScene, make_rule  # noqa: E402
from control.safety.pairs import SafetyParams, fast_link_limits  # noqa: E402
from hri.core.messages import BodyRegion  # noqa: E402
from hri.evaluation.scenarios.evaluate import named_profile  # noqa: E402
from hri.evaluation.scenarios.perception_model import PerceptionParams  # noqa: E402
from hri.evaluation.scenarios.suite import RunConfig, make_specs, run_scenario  # noqa: E402

FloatArray = np.ndarray


def binding_pair(scene: SafetyScene, rule: HriRule, params: SafetyParams) -> str:
    """Region and measured flag of the hitbox whose pair limits the time scale most."""
    assert scene.link_decel is not None  # the decider's scenes carry the links' decelerations
    lim = fast_link_limits(scene.link_segments, scene.link_radii,
                           rule.prepared(scene.hitboxes, params),
                           params.reaction_time(scene.age_s), scene.link_decel,
                           scene.directed)
    ratio = lim / np.maximum(scene.link_speed_nominal[:, None], 1e-12)
    _, j = np.unravel_index(int(np.argmin(ratio)), ratio.shape)
    region = BodyRegion(int(scene.hitboxes.region[j])).name
    return f"{region}:{'measured' if scene.hitboxes.measured[j] else 'unmeasured'}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenarios", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--suite", default="standard")
    parser.add_argument("--duration", type=float, default=12.0, help="scenario length [s]")
    parser.add_argument("--controllers", default="hri,ssm-classic")
    parser.add_argument("--perception-profile", default="default")
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args(argv)
    cfg = RunConfig(perception=PerceptionParams(profile=named_profile(args.perception_profile)))
    controllers = [c for c in args.controllers.split(",") if c]
    counts: dict[str, dict[str, collections.Counter[str]]] = collections.defaultdict(
        lambda: collections.defaultdict(collections.Counter))
    cycles: dict[str, dict[str, float]] = collections.defaultdict(
        lambda: collections.defaultdict(float))
    # The suite's parameters (`suite.run_scenario`) and a rule to recompute the pair limits.
    params = decision_params(cfg.control_period_s, cfg.decision_period_s)
    rule = make_rule("hri")
    assert isinstance(rule, HriRule)
    for spec in make_specs(args.suite, args.scenarios, args.seed, args.duration):
        kind = "+".join(spec.kinds)
        for c in controllers:
            tally = counts[c][kind]

            def observe(decided: Decided, tally: collections.Counter[str] = tally,
                        hri: bool = c == "hri") -> None:
                d, scene = decided.decision, decided.scene
                if d.brake:
                    tally[f"brake:{d.reason}"] += 1
                elif d.time_scale >= 1.0:
                    tally["ok"] += 1
                elif hri and len(scene.hitboxes):
                    tally[f"{d.reason}:{binding_pair(scene, rule, params)}"] += 1
                else:
                    tally[d.reason] += 1

            r = run_scenario(spec, c, cfg, on_decision=observe)
            cycles[kind][c] += r.cycles
    out: dict[str, Any] = {"scenarios": args.scenarios, "seed": args.seed,
                           "perception": cfg.perception.summary(), "kinds": {}}
    for kind in sorted(cycles):
        entry: dict[str, Any] = {"cycles": dict(cycles[kind])}
        for c in controllers:
            tally = counts[c][kind]
            total = sum(tally.values())
            entry[c] = {k: round(v / total, 4) for k, v in tally.most_common()}
        out["kinds"][kind] = entry
        ratio = (cycles[kind].get("hri", 0.0) / cycles[kind]["ssm-classic"]
                 if cycles[kind].get("ssm-classic") else None)
        print(kind, {c: round(v, 2) for c, v in cycles[kind].items()},
              "" if ratio is None else f"hri/ssm {ratio:.3f}")
        for c in controllers:
            print("   ", c, list(entry[c].items())[:6])
    if args.json is not None:
        args.json.write_text(json.dumps(out, indent=1, default=str))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
