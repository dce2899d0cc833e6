"""Safety scenario suite: N seeded scenarios × speed rules, violations, separation, task throughput.

`hri eval safety --suite standard --scenarios N --seed S --controllers hri,ssm-classic,
fixed-zones,unguarded --json FILE [--workers 2]`. Per controller: scenarios with a violation
(MuJoCo contacts and ground-truth S_p, `control.sim.oracle`), minimum separation, task
cycles relative to `unguarded`, time spent stopped. The controller sees people through the
measured perception profile (`perception_profile.DEFAULT_PROFILE`, `--perception-profile FILE`)
or, with `--perception-profile none`, the parametric model whose figures the other perception
options set.
"""

from __future__ import annotations

import argparse
import time
from typing import TYPE_CHECKING, Any

from hri.core.errors import ConfigError

if TYPE_CHECKING:
    from control.safety.profile import PerceptionProfile

DEFAULT_CONTROLLERS = "hri,ssm-classic,fixed-zones,unguarded"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the suite's options to `hri eval safety`."""
    parser.add_argument("--suite", default="standard",
                        help="standard, dangerous, still or missed (perception misses a "
                             "person: never detected, or lost behind an occluder for 2-5 s)")
    parser.add_argument("--depth", action=argparse.BooleanOptionalAction, default=False,
                        help="the cell has stereo depth: its virtual camera rendered in MuJoCo, "
                             "SGBM, unexplained occupancy guarded as a person of unknown speed")
    parser.add_argument("--depth-rate-hz", type=float, default=10.0, help="depth frame rate")
    parser.add_argument("--depth-latency-ms", type=float, default=100.0,
                        help="depth capture → controller latency")
    parser.add_argument("--scenarios", type=int, default=20, help="number of scenarios")
    parser.add_argument("--seed", type=int, default=0, help="suite seed (new seed, new people)")
    parser.add_argument("--controllers", default=DEFAULT_CONTROLLERS,
                        help=f"comma-separated rules (default {DEFAULT_CONTROLLERS})")
    parser.add_argument("--duration", type=float, default=12.0, help="scenario length [s]")
    parser.add_argument("--workers", type=int, default=1, help="worker processes")
    parser.add_argument("--perception-profile", default="default",
                        help="measured perception profile JSON (tools/perception_profile.py); "
                             "'default': the committed one; 'none': the parametric model below")
    parser.add_argument("--keypoint-hold", action=argparse.BooleanOptionalAction, default=True,
                        help="carry keypoints the pipeline lost forward from their last "
                             "measurement (hitboxes.KeypointHold)")
    parser.add_argument("--velocity-model", choices=("profile", "parametric"), default="profile",
                        help="keypoint velocity errors: measured (the profile's, when it has "
                             "them) or the parametric Gaussian (--velocity-sigma-mps)")
    parser.add_argument("--velocity-sigma-mps", type=float, default=0.05,
                        help="parametric velocity error s.d. per axis (bound 2x)")
    parser.add_argument("--rate-hz", type=float, default=30.0,
                        help="perception rate [Hz] (a cell's profile: its rate, e.g. 10 for "
                             "control/safety/profiles/demo-cell.json)")
    parser.add_argument("--latency-ms", type=float, default=60.0, help="perception latency")
    parser.add_argument("--jitter-ms", type=float, default=10.0, help="latency s.d.")
    parser.add_argument("--noise-mm", type=float, default=20.0,
                        help="keypoint noise s.d. per axis (mean 3-D error ≈ 1.6×)")
    parser.add_argument("--miss", type=float, default=0.05, help="missed-frame probability")
    parser.add_argument("--dropout-rate", type=float, default=0.1,
                        help="dropouts per second (each --dropout-ms long)")
    parser.add_argument("--dropout-ms", type=float, default=200.0, help="dropout length")
    parser.add_argument("--decision-period-ms", type=float, default=1000.0 / 30.0,
                        help="how often the rule decides [ms] (default: the perception rate, "
                             "30 Hz; the control period, 4 ms, decides every cycle)")


def named_profile(name: str) -> PerceptionProfile | None:
    """Return the profile --perception-profile names ('none': None; 'default': committed)."""
    from control.safety.profile import DEFAULT_PROFILE, load_profile

    if name == "none":
        return None
    return load_profile(DEFAULT_PROFILE if name == "default" else name)


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the suite and return the JSON-ready summary."""
    from hri.evaluation.scenarios.perception_model import PerceptionParams
    from hri.evaluation.scenarios.suite import RunConfig, aggregate, make_specs, run_suite

    controllers = [c.strip() for c in str(args.controllers).split(",") if c.strip()]
    if not controllers:
        raise ConfigError("--controllers needs at least one rule name")
    if args.workers < 1:
        raise ConfigError(f"--workers must be >= 1, got {args.workers}")
    perception = PerceptionParams(rate_hz=args.rate_hz, latency_s=args.latency_ms / 1e3,
                                  latency_jitter_s=args.jitter_ms / 1e3,
                                  keypoint_sigma=args.noise_mm / 1e3, miss_prob=args.miss,
                                  dropout_rate_hz=args.dropout_rate,
                                  dropout_s=args.dropout_ms / 1e3,
                                  profile=named_profile(args.perception_profile),
                                  keypoint_hold=args.keypoint_hold,
                                  velocity_model=args.velocity_model,
                                  velocity_sigma=args.velocity_sigma_mps,
                                  velocity_bound=2.0 * args.velocity_sigma_mps)
    if not args.decision_period_ms >= 4.0:
        raise ConfigError(f"--decision-period-ms must be >= the control period (4 ms), got "
                          f"{args.decision_period_ms}")
    depth = None
    if args.depth:
        from hri.evaluation.scenarios.depth import SuiteDepth

        depth = SuiteDepth(rate_hz=args.depth_rate_hz, latency_s=args.depth_latency_ms / 1e3)
    config = RunConfig(perception=perception, decision_period_s=args.decision_period_ms / 1e3,
                       depth=depth)
    specs = make_specs(args.suite, args.scenarios, args.seed, args.duration)
    started = time.perf_counter()
    results = run_suite(specs, controllers, config, workers=args.workers)
    wall = time.perf_counter() - started
    return {
        "seed": args.seed,
        "suite": args.suite,
        "scenarios": args.scenarios,
        "duration_s": args.duration,
        "controllers": aggregate(results, controllers),
        "perception": perception.summary(),
        "depth": None if depth is None else {"rate_hz": depth.rate_hz,
                                             "latency_s": depth.latency_s,
                                             "image": [depth.camera.width, depth.camera.height],
                                             "baseline_m": depth.camera.baseline},
        "control_period_s": config.control_period_s,
        "decision_period_s": config.decision_period_s,
        "workers": args.workers,
        "wall_s": wall,
        "wall_s_per_scenario_run": wall * args.workers / max(len(results), 1),
    }
