"""The run's summary: what the replay/demo prints and writes as JSON.

Everything at the top level is measured in play time (the recording's timestamps) and so is
deterministic: the same recording and configuration give the same numbers, bit for bit.
Wall-clock figures (elapsed time, processing latency per stage) live under ``wallclock`` only;
they describe this machine and change from run to run.

latency_ms: camera-frame stamp to the first control period that applied a command built from
it, in play time (the modelled pipeline latency plus the wait for the next period).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hri.core.stats import summarize


def percentiles_ms(samples_s: list[float] | np.ndarray) -> dict[str, float]:
    """p50 and p99 [ms] of samples in seconds (NaN when empty), rounded to the microsecond."""
    arr = np.asarray(samples_s, dtype=np.float64)
    if arr.size == 0:
        return {"p50": math.nan, "p99": math.nan}
    return {"p50": round(float(np.percentile(arr, 50)) * 1e3, 3),
            "p99": round(float(np.percentile(arr, 99)) * 1e3, 3)}


@dataclass
class Summary:
    """One run (see module docstring for what is deterministic)."""

    frames: int
    skeleton_rate_hz: float
    latency_ms: dict[str, float]
    violations: int | None
    """Contacts judged by the ground-truth oracle; None without a reference (nothing judged)."""
    min_separation_m: float
    task_cycles: int
    slowed_s: float
    stopped_s: float
    play_s: float
    control_cycles: int
    source_frames: int
    watchdog: dict[str, int]
    faults: dict[str, Any]
    decisions: dict[str, Any] = field(default_factory=dict)
    """Why the arm was slowed: time scale, perceived gap, hitbox speed bounds, closest region."""
    people: dict[str, Any] = field(default_factory=dict)
    """Tracked people (`hri.pipeline.people_tally`): tracks_started, max_simultaneous, ..."""
    robot_base: dict[str, Any] = field(default_factory=dict)
    """Where the arm stood: placement ("reference", "perceived", "fixed") and xyz [m]."""
    wallclock: dict[str, Any] = field(default_factory=dict)

    def deterministic(self) -> dict[str, Any]:
        """Everything except ``wallclock``."""
        out = asdict(self)
        out.pop("wallclock")
        return out

    def to_json(self) -> str:
        """Return the summary as JSON text (NaN/inf written as null)."""
        return json.dumps(_clean(asdict(self)), indent=2, sort_keys=True)

    def write(self, path: str | Path) -> None:
        """Write the JSON file."""
        Path(path).write_text(self.to_json() + "\n", encoding="utf-8")

    def text(self) -> str:
        """Return a few human lines for the terminal."""
        from hri.pipeline.people_tally import PeopleTally

        lat = self.latency_ms
        wall = self.wallclock.get("e2e_latency_ms", {})
        judged = self.violations is not None
        oracle = self.faults.get("oracle_violations")
        return "\n".join([
            f"frames (perception)   {self.frames}  of {self.source_frames} source frames, "
            f"{self.play_s:.2f} s played",
            f"skeleton rate         {self.skeleton_rate_hz:.1f} Hz",
            f"latency (play time)   p50 {lat['p50']:.1f} ms  p99 {lat['p99']:.1f} ms",
            f"latency (wall clock)  p50 {wall.get('p50', math.nan):.1f} ms  "
            f"p99 {wall.get('p99', math.nan):.1f} ms (processing + zenoh)",
            f"min separation        {self.min_separation_m:.3f} m" if judged else
            "min separation        not measured (no reference skeleton)",
            f"violations            {self.violations} by contact{_oracle_text(oracle)}"
            if judged else
            "violations            not judged: the recording has no reference skeleton, so "
            "there is no ground truth",
            *([f"people                {PeopleTally.text(self.people)}"] if self.people
              else []),
            *([f"robot base            {self.robot_base['placement']} at "
               + ", ".join(f"{v:.2f}" for v in self.robot_base["xyz"]) + " m"]
              if self.robot_base else []),
            f"task cycles           {self.task_cycles}",
            f"slowed / stopped      {self.slowed_s:.2f} s / {self.stopped_s:.2f} s",
            "watchdog              " + ", ".join(f"{k} {v}" for k, v in self.watchdog.items()
                                                  if v),
            *_decision_lines(self.decisions),
        ])


def _decision_lines(d: dict[str, Any]) -> list[str]:
    if not d:
        return []
    ts, gap, vb = d["time_scale"], d["perceived_gap_m"], d["hitbox_speed_bound_m_s"]
    closest = d["closest_when_slowed"]
    total = sum(closest.values()) or 1
    top = ", ".join(f"{k} {100 * v / total:.0f}%" for k, v in list(closest.items())[:3])
    return [
        f"time scale            p10 {ts['p10']:.2f}  p50 {ts['p50']:.2f}  p90 {ts['p90']:.2f}",
        f"perceived gap         p1 {gap['p1']:.3f} m  p50 {gap['p50']:.3f} m",
        f"hitbox speed bound    p50 {vb['p50']:.2f} m/s  p99 {vb['p99']:.2f} m/s (measured); "
        f"unmeasured hitboxes {100 * d['unmeasured_share']:.1f}%",
        f"closest when slowed   {top or '-'}",
    ]


def quantiles(samples: list[float] | np.ndarray, qs: tuple[int, ...]) -> dict[str, float]:
    """Percentiles ``p<q>`` of the finite samples, rounded to 6 digits (NaN when none)."""
    arr = np.asarray(samples, dtype=np.float64)
    arr = arr[np.isfinite(arr)]
    return {f"p{q}": round(float(np.percentile(arr, q)), 6) if arr.size else math.nan
            for q in qs}


def _clean(value: Any) -> Any:
    if isinstance(value, float):
        return None if not math.isfinite(value) else value
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    return value


def stage_stats_ms(samples_s: list[float]) -> dict[str, float]:
    """Median and p99 [ms] of a stage's wall-clock durations."""
    s = summarize(np.asarray(samples_s) * 1e3)
    return {"p50": s["p50"], "p99": s["p99"], "n": s["n"]}


def _oracle_text(oracle: object) -> str:
    """Return the per-region oracle's episodes by kind (separation, contact-speed, ...)."""
    if not isinstance(oracle, dict):
        return ""
    kinds = ", ".join(f"{k} {n}" for k, n in sorted(oracle.items()))
    return f", {sum(oracle.values())} by the per-region oracle" + (f" ({kinds})" if kinds else "")
