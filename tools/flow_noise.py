"""Measure the flow's displacement model: gain, noise per keypoint and speed regime (tooling).

    .venv/bin/python tools/flow_noise.py                      # all four views, write the default
    .venv/bin/python tools/flow_noise.py --views cam02,cam03 --out F.json --summary S.json

Runs the people pipeline over a recording with a reference skeleton, the flow measured but not
fused (`hri.evaluation.motion.collect`), fits `FlowNoise` (`fit_noise`) and writes it with its
provenance. The default output is the model `perception.motion.MotionParams` loads.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hri.evaluation.motion import collect, fit_noise, speed_ratio  # noqa: E402
from perception.builder import RunOptions  # noqa: E402
from perception.motion import DEFAULT_FLOW_NOISE, MotionParams  # noqa: E402
from perception.people import PROFILES  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    """Measure and write the model; returns the exit status."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--recording", type=Path, default=ROOT / "datasets/pose2sim_balancing")
    p.add_argument("--views", default="cam01,cam02,cam03,cam04",
                   help="views whose flow is measured (more views: more samples)")
    p.add_argument("--profile", choices=tuple(PROFILES), default="fast")
    p.add_argument("--edges", type=float, nargs="*", default=[1.0, 3.0],
                   help="displacement magnitudes [px per frame pair] splitting the regimes")
    p.add_argument("--out", type=Path, default=DEFAULT_FLOW_NOISE)
    p.add_argument("--summary", type=Path, default=None, help="also write the fit's summary")
    args = p.parse_args(argv)
    views = tuple(v.strip() for v in args.views.split(","))
    config = PROFILES[args.profile]
    motion = config.motion if config.motion is not None else MotionParams()
    # measure with the model the flow is fused with not mattering: fuse=False inside collect
    options = RunOptions(config=replace(config, motion=motion))
    samples = collect(args.recording, views, options)
    cmd = (f"tools/flow_noise.py --views {args.views} --profile {args.profile} --edges "
           + " ".join(f"{e:g}" for e in args.edges))
    source = (f"{cmd} on {args.recording.name} ({datetime.date.today().isoformat()}, "
              f"{len(samples.keypoint)} keypoint-view pairs)")
    model, summary = fit_noise(samples, args.edges, source=source)
    summary["speed_ratio_measured_over_reference"] = speed_ratio(samples)
    args.out.write_text(json.dumps(model.to_json(), indent=1) + "\n")
    print(f"wrote {args.out}: pooled gain {summary['pooled_gain']:.3f}, rejected "
          f"{summary['rejected_fraction']:.1%} of {summary['samples_offered']} keypoint-views")
    if args.summary is not None:
        args.summary.write_text(json.dumps(summary, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
