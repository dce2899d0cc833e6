"""Regenerate the safety suite's measured perception profile in one command (tooling).

    .venv/bin/python tools/perception_profile.py                 # run eval + e2e bench, write
    .venv/bin/python tools/perception_profile.py --eval E.json [--e2e B.json] [--out FILE]

Without --eval it runs `hri eval perception --views cam01,cam04 --json …` and (unless
--no-e2e) `hri bench e2e --json …` itself, then writes the profile
(`control.safety.profile.build_profile`) with its provenance: the commands, the
date, the eval's pipeline config. The default output is the committed profile the suite loads.
"""

from __future__ import annotations

import argparse
import datetime
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from control.safety.profile import DEFAULT_PROFILE, UNCERTAINTY_MODES  # noqa: E402
from hri.evaluation.profile import build_profile  # noqa: E402

HRI = [sys.executable, "-m", "hri.cli.main"]


def _run(cmd: list[str]) -> None:
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, cwd=ROOT)


def _read(path: str) -> dict[str, Any]:
    data: dict[str, Any] = json.loads(Path(path).read_text())
    return data


def main(argv: list[str] | None = None) -> int:
    """Build the profile; returns the exit status."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--eval", help="hri eval perception JSON (default: run it)")
    p.add_argument("--e2e", help="hri bench e2e JSON (default: run it unless --no-e2e)")
    p.add_argument("--no-e2e", action="store_true", help="no latency from the e2e bench")
    p.add_argument("--views", default="cam01,cam04", help="views for the eval run")
    p.add_argument("--coverage", type=float, default=0.95,
                   help="error-norm quantile reported as each keypoint's k·sigma")
    p.add_argument("--uncertainty", choices=UNCERTAINTY_MODES, default="per-frame-floor",
                   help="reported k·sigma: one coverage quantile per keypoint (coverage), the "
                        "frame's pipeline std times a calibrated factor (per-frame), or a "
                        "calibrated floor plus factor times std (per-frame-floor)")
    p.add_argument("--remove-bias", action="store_true",
                   help="subtract each joint's mean error (definition offset) first")
    p.add_argument("--out", default=str(DEFAULT_PROFILE), help="profile file to write")
    args = p.parse_args(argv)
    commands: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        eval_path = args.eval
        if eval_path is None:
            eval_path = str(Path(tmp) / "eval.json")
            cmd = ["eval", "perception", "--views", args.views, "--json", eval_path]
            _run([*HRI, *cmd])
            commands.append("hri " + " ".join(cmd[:-1]) + " FILE")
        else:
            commands.append(f"hri eval perception JSON {eval_path}")
        e2e_path = args.e2e
        if e2e_path is None and not args.no_e2e:
            e2e_path = str(Path(tmp) / "e2e.json")
            _run([*HRI, "bench", "e2e", "--json", e2e_path])
            commands.append("hri bench e2e --json FILE")
        elif e2e_path is not None:
            commands.append(f"hri bench e2e JSON {e2e_path}")
        ev = _read(eval_path)
        e2e = _read(e2e_path) if e2e_path is not None else None
        provenance = {
            "tool": "tools/perception_profile.py " + " ".join(
                a for a in (argv if argv is not None else sys.argv[1:])),
            "measurements": commands,
            "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "eval_config": ev.get("config"), "eval_views": ev.get("views"),
            "eval_frames": ev.get("frames"), "eval_mpjpe_mm": {
                k: ev.get("mpjpe_mm", {}).get(k) for k in ("median", "p90", "mean")},
            "e2e_views": e2e.get("views") if e2e else None,
            "e2e_detector": e2e.get("detector") if e2e else None,
        }
        profile = build_profile(ev, e2e, provenance=provenance, coverage=args.coverage,
                                remove_bias=args.remove_bias, uncertainty=args.uncertainty)
    out = Path(args.out)
    out.write_text(json.dumps(profile, separators=(",", ":")) + "\n")
    print(f"wrote {out}: {len(profile['error_frames_mm'])} frames, median error "
          f"{profile['error_mm_median']:.0f} mm, latency p50 "
          f"{profile['latency']['p50_s'] * 1e3:.0f} ms p99 {profile['latency']['p99_s'] * 1e3:.0f}"
          f" ms, miss {profile['miss_prob']:.3f}, uncertainty {args.uncertainty}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
