"""Soak: the live daemon on the looped recording for a long time, memory and latency sampled.

Not a test (it runs for tens of minutes). It runs the cell as `hri run` does — one process per
node under the `Supervisor` (restarts with backoff), on a loopback hub, the bundled recording
looped (``bounce``) at its recorded speed — and watches it from outside, as a zenoh peer:

- memory: every ``--sample-s`` the resident set (``/proc/PID/status`` VmRSS) of each node
  process;
- latency: each new `SpeedCommand` carries the camera stamp of the perception it was decided
  on; stamp → command received here, on the shared play clock (the arm applies it within
  ``live.ARM_PHASE``·T after that);
- liveliness: node tokens lost, and the supervisor's restarts.

Per window (``--window-s``) it reports RSS per node and latency p50/p99. After the warm-up
windows (imports, network and allocator pools settle) it fits, per node, RSS = a + b·t by least
squares and reports the slope b [MiB/min] with its standard error and the noise (residual std);
growth "beyond noise" means b·duration > 3·noise and b > 3·se. Caches that fill up and then
hold (allocator pools, the network runtime's per-shape kernels, a node's bounded statistics
windows) make the whole-run fit slope upwards, so the verdict is taken on the second half of
the run (``rss_trend_second_half_mib``): a leak keeps its slope to the end. The same fits are
made of the windows' latency p99. ``--analyse FILE`` recomputes these from a saved report.
The JSON is rewritten after every window, so an interrupted soak still leaves its data. It
stops by itself after ``--minutes`` (or on SIGINT/SIGTERM).

    nice -n 10 .venv/bin/python tools/soak.py --minutes 30 --json results/archive/soak-30min.json

``--in-process FRAMES`` instead steps the perception node's own objects (`PerceptionNode` on
the cell's detector, no zenoh, no pacing) over FRAMES frames of the looped recording as fast
as they run, every ``every``-th tick of the bounce, sampling this process's RSS every
``--sample-frames`` frames, and with ``--tracemalloc`` the traced Python heap (numpy
included) and its largest growths; ``--arenas N`` / ``--trim-s S`` apply the node's glibc
settings (`hri.pipeline.memory`; 0 = off, default: what the live node uses), so the
allocator's share of the growth is measured apart from the live heap's:

    nice -n 10 .venv/bin/python tools/soak.py --in-process 4000 --arenas 0 --trim-s 0

``--node controller|simulation`` steps that node's objects instead (FRAMES are then control
periods, 180 000 = 30 min of the daemon), as `live.run_node` builds them: the controller on
the recording's ground-truth hitboxes at the perception rate and a synthetic arm, the
simulation on a repeating full/half/brake command schedule. Each report has second-half
trends (per 1000 frames or periods) of RSS, the traced heap and the count of gc-tracked
objects. Measured (180 000 periods): the controller grew 1.2 MiB until period ~108 000 (its
10 Hz latency window, a ``deque(maxlen=10 000)``, filling: the soak's controller slope) and
is flat after 36 000 with `hri.pipeline.window.SampleWindow`; the simulation is flat after
~54 000 (+0.007 MiB over the second half: two pages).

Live, each sample also records per node its thread count and the resident set's parts
(anonymous, file-backed, shared: ``proc_samples``); ``rss_steps`` lists each RSS step well
above the node's sample-to-sample noise with the change of those parts over it. The one-off
step of 16-32 MiB that the 30-minute soak saw in perception, safety and controller (at 590 s;
not in the simulation) is shared memory, not heap: zenoh 1.x's implicit shared-memory transport
(on by default: ``transport/shared_memory``, pool 16 MiB, mode lazy) creates a publisher's pool
the first time it sends a message of 3072 B or more to a local peer, and every subscriber
maps it. One person's skeleton set (2.5 KiB) and hitbox set (2.6 KiB) stay below that; the
first frame with a second track (4.9 / 5.2 KiB) creates perception's pool (perception +16,
safety +16), then safety's (safety +16, controller +16). Each pool is made once and keeps its
size (``shmem_mib`` in ``proc_samples``): bounded, and the same pages in every process.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import threading
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from hri.pipeline.memory import rss_mib

WARMUP_WINDOWS = 2


def trend(t_min: np.ndarray, y: np.ndarray) -> dict[str, Any]:
    """Least-squares line y = a + b·t: slope b per minute, its standard error, residual noise.

    t_min: (N,) times [min]; y: (N,) values. NaN samples are left out; fewer than 3 give NaNs.
    """
    ok = np.isfinite(y)
    t, v = t_min[ok], y[ok]
    if len(t) < 3 or float(np.ptp(t)) == 0.0:
        return {"n": int(len(t)), "slope_per_min": math.nan, "slope_se": math.nan,
                "noise": math.nan, "growth_over_run": math.nan, "beyond_noise": False}
    A = np.stack([np.ones_like(t), t], axis=1)
    coef, *_ = np.linalg.lstsq(A, v, rcond=None)
    resid = v - A @ coef
    dof = len(t) - 2
    noise = float(np.sqrt(resid @ resid / dof))
    se = noise / float(np.sqrt(np.sum((t - t.mean()) ** 2)))
    slope = float(coef[1])
    growth = slope * float(np.ptp(t))
    return {"n": int(len(t)), "slope_per_min": slope, "slope_se": se, "noise": noise,
            "growth_over_run": growth,
            "beyond_noise": bool(growth > 3.0 * noise and slope > 3.0 * se)}


PROC_FIELDS = {"Threads": "threads", "RssAnon": "anon_mib", "RssFile": "file_mib",
               "RssShmem": "shmem_mib", "VmSize": "vm_mib"}


def proc_status(pid: int | str) -> dict[str, float]:
    """Threads and the resident set's parts [MiB] of a process (``/proc/PID/status``).

    anon: heap, stacks, anonymous maps (what the allocators hold); file: mapped files (code of
    the shared libraries as it is first run); shmem: shared memory. Empty when unknown.
    """
    out: dict[str, float] = {}
    try:
        text = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return out
    for line in text.splitlines():
        key, _, rest = line.partition(":")
        if key in PROC_FIELDS:
            v = float(rest.split()[0])
            out[PROC_FIELDS[key]] = v if key == "Threads" else round(v / 1024.0, 2)
    return out


def steps(report: dict[str, Any], min_mib: float = 2.0) -> dict[str, list[dict[str, Any]]]:
    """Per node, the RSS jumps between two samples well above its sample-to-sample noise.

    A step: at least ``min_mib`` and 6 times the node's median absolute change (a trimmed
    heap's sawtooth is noise, not steps).

    Each: time [s], RSS jump and the change of threads and of the anonymous and file-backed
    resident memory over the same interval (from ``proc_samples`` where the report has them).
    """
    rss, procs = report["rss_samples"], report.get("proc_samples", [])
    by_t = {p["t_s"]: p for p in procs}
    out: dict[str, list[dict[str, Any]]] = {}
    for n in report["nodes"]:
        found = []
        pairs = [(a, b) for a, b in zip(rss, rss[1:], strict=False)
                 if a["t_s"] >= report["window_s"]]  # start-up is not a step
        changes = [abs(b[n] - a[n]) for a, b in pairs]
        floor = max(min_mib, 6.0 * float(np.nanmedian(changes))) if changes else min_mib
        for a, b in pairs:
            jump = b[n] - a[n]
            if not jump >= floor:
                continue  # start-up is not a step
            item: dict[str, Any] = {"t_s": b["t_s"], "rss_mib": round(jump, 2)}
            pa, pb = by_t.get(a["t_s"], {}).get(n, {}), by_t.get(b["t_s"], {}).get(n, {})
            for k in ("threads", "anon_mib", "file_mib", "shmem_mib", "vm_mib"):
                if k in pa and k in pb:
                    item[k] = round(pb[k] - pa[k], 2)
            found.append(item)
        out[n] = found
    return out


def _pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else math.nan


def main() -> int:
    """Run the soak and write/print its JSON report."""
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--window-s", type=float, default=60.0, help="report window [s]")
    parser.add_argument("--sample-s", type=float, default=5.0, help="RSS sampling period [s]")
    parser.add_argument("--config", type=Path, default=None, metavar="CELL.toml",
                        help="cell configuration (default: built-in defaults)")
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--analyse", type=Path, default=None, metavar="REPORT.json",
                        help="only recompute the trends of a saved report (rewritten in place)")
    parser.add_argument("--in-process", type=int, default=0, metavar="FRAMES",
                        help="step the perception node in this process for FRAMES frames")
    parser.add_argument("--node", choices=("perception", "controller", "simulation"),
                        default="perception",
                        help="in-process: the node stepped (controller, simulation: FRAMES "
                             "are control periods)")
    parser.add_argument("--sample-frames", type=int, default=250)
    parser.add_argument("--trace-depth", type=int, default=4,
                        help="frames kept per traced allocation (--tracemalloc)")
    parser.add_argument("--arenas", type=int, default=None,
                        help="glibc malloc arenas (in-process; 0 = glibc default)")
    parser.add_argument("--trim-s", type=float, default=None,
                        help="heap trim period [s] (in-process; 0 = never)")
    parser.add_argument("--sample-trimmed", action="store_true",
                        help="also sample RSS right after a heap trim (in-process): the "
                             "memory in use, without the free memory glibc holds")
    parser.add_argument("--tracemalloc", action="store_true",
                        help="trace the Python heap (in-process; slows it ~3x)")
    args = parser.parse_args()
    if args.in_process > 0:
        return in_process(args) if args.node == "perception" else in_process_arm(args)
    if args.analyse is not None:
        saved: dict[str, Any] = json.loads(args.analyse.read_text())
        _finish(saved, None, None)
        args.analyse.write_text(json.dumps(saved, indent=1) + "\n")
        print(json.dumps({k: v for k, v in saved.items()
                          if k not in ("windows", "rss_samples", "proc_samples")}, indent=1))
        return 0
    os.environ.setdefault("RERUN_ANALYTICS", "0")
    from hri.core.messages import SpeedCommand
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.live import PlayClock, cell_keys
    from hri.pipeline.supervisor import Supervisor, install_stop_handlers
    from hri.transport.config import free_port, loopback_hub, loopback_peer
    from hri.transport.health import HealthWatcher
    from hri.transport.keys import Topic
    from hri.transport.session import Node
    from perception.recording import open_recording

    cfg = load_cell_config(args.config) if args.config is not None else CellConfig()
    port = free_port()
    hub = loopback_hub(port, cfg.transport.cell)
    cfg = replace(cfg, transport=replace(cfg.transport, listen=hub.listen, connect=()))
    start_s = open_recording(cfg.source.path).info.start_s
    stop = threading.Event()
    install_stop_handlers(stop)
    sup = Supervisor(cfg, args.config.resolve() if args.config is not None else None)
    sup.open_hub(hub)
    clock = PlayClock(sup.origin, start_s)
    lock = threading.Lock()
    window_lat: list[float] = []
    last_stamp = [-math.inf]
    commands = [0]

    def on_command(cmd: SpeedCommand) -> None:
        now = clock.now()
        with lock:
            commands[0] += 1
            # A new stamp is a new perception result in use (before the first one the
            # controller stamps its brake commands with the time: warm-up windows only).
            if cmd.stamp_s > last_stamp[0]:
                window_lat.append(now - cmd.stamp_s)
                last_stamp[0] = cmd.stamp_s

    report: dict[str, Any] = {
        "minutes": args.minutes, "window_s": args.window_s, "sample_s": args.sample_s,
        "nodes": list(sup.children), "detector": cfg.perception.detector,
        "views": list(cfg.perception.views) or "all", "perception_every": cfg.perception.every,
        "source_loop": cfg.source.loop, "cpu_count": os.cpu_count(),
        "python": platform.python_version(), "niceness": os.nice(0),
        "latency_note": "camera stamp -> SpeedCommand received by this observer (play clock); "
                        "the arm applies it within 0.4 T after",
        "windows": [], "rss_samples": [], "proc_samples": [],
    }
    t0 = time.monotonic()
    end = t0 + 60.0 * args.minutes
    # The observer checks what it receives with the cell's keys, as every node does.
    with Node(loopback_peer(port, cfg.transport.cell), "recorder",
              keys=cell_keys(cfg)) as watcher_node:
        sub = watcher_node.subscriber(Topic.COMMAND, callback=on_command)
        health = HealthWatcher(watcher_node)
        lost: dict[str, int] = {}
        seen_alive: set[str] = set()
        sup.start()
        next_sample = t0
        next_window = t0 + args.window_s
        rss_window: dict[str, list[float]] = {n: [] for n in sup.children}
        try:
            while not stop.is_set() and sup.failed is None and time.monotonic() < end:
                sup.poll()
                now = time.monotonic()
                alive = health.alive()
                for n in sup.children:
                    if n in alive:
                        seen_alive.add(n)
                    elif n in seen_alive:
                        seen_alive.discard(n)
                        lost[n] = lost.get(n, 0) + 1
                if now >= next_sample:
                    sample = {"t_s": round(now - t0, 1)}
                    procs: dict[str, Any] = {"t_s": sample["t_s"]}
                    for n, child in sup.children.items():
                        pid = child.pid
                        mib = rss_mib(pid) if pid is not None else math.nan
                        sample[n] = round(mib, 2)
                        rss_window[n].append(mib)
                        procs[n] = proc_status(pid) if pid is not None else {}
                    report["rss_samples"].append(sample)
                    report["proc_samples"].append(procs)
                    next_sample += args.sample_s
                if now >= next_window:
                    with lock:
                        lat, window_lat[:] = list(window_lat), []
                        n_cmd, commands[0] = commands[0], 0
                    report["windows"].append({
                        "t_end_s": round(now - t0, 1),
                        "rss_mib": {n: round(float(np.nanmean(v)), 2) if v else math.nan
                                    for n, v in rss_window.items()},
                        "latency_ms": {"p50": round(1e3 * _pct(lat, 50), 2),
                                       "p99": round(1e3 * _pct(lat, 99), 2),
                                       "n": len(lat)},
                        "commands": n_cmd,
                        "restarts": {n: c.exits for n, c in sup.children.items()},
                        "liveliness_lost": dict(lost),
                        "load_average_1min": round(os.getloadavg()[0], 2),
                    })
                    rss_window = {n: [] for n in sup.children}
                    print(json.dumps(report["windows"][-1]), flush=True)
                    _finish(report, sup, sub)
                    if args.json is not None:
                        args.json.write_text(json.dumps(report, indent=1) + "\n")
                    next_window += args.window_s
                stop.wait(0.05)
        finally:
            health.close()
            sup.shutdown()
    report["stopped_by"] = ("signal" if stop.is_set() else "failure: " + sup.failed
                            if sup.failed is not None else "duration")
    report["elapsed_min"] = round((time.monotonic() - t0) / 60.0, 2)
    _finish(report, sup, None)
    text = json.dumps(report, indent=1)
    if args.json is not None:
        args.json.write_text(text + "\n")
    print(json.dumps({k: v for k, v in report.items()
                      if k not in ("windows", "rss_samples", "proc_samples")},
                     indent=1))
    return 0 if sup.failed is None else 1


def in_process(args: argparse.Namespace) -> int:
    """Step the perception node over the looped recording in this process; RSS per sample."""
    from hri.pipeline import live
    from hri.pipeline.memory import HeapTrimmer, limit_arenas, trim_heap

    arenas = live.PERCEPTION_ARENAS if args.arenas is None else args.arenas
    trim_s = live.TRIM_S if args.trim_s is None else args.trim_s
    if arenas > 0:  # first, before any thread exists
        limit_arenas(arenas)
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.nodes.perception import PerceptionNode, make_detector
    from hri.pipeline.nodes.source import SourceItem
    from hri.pipeline.replay import build_scene
    from perception.recording import RigFrame

    cfg = load_cell_config(args.config) if args.config is not None else CellConfig()
    scene = build_scene(cfg, None)
    src, tl = scene.source, scene.timeline
    cache = {it.frame.frame_index: dict(it.frame.views) for it in live.replace_loop(src)}
    det = make_detector(cfg.perception, src.recording, cfg.source.image_scale, src.rig,
                        src.fps)
    node = PerceptionNode(cfg.perception, src.rig, det, None)
    trim_ms: list[float] = []

    def timed_trim() -> bool:
        t = time.perf_counter()
        done = trim_heap()
        trim_ms.append(1e3 * (time.perf_counter() - t))
        return done

    trimmer = HeapTrimmer(trim_s, timed_trim) if trim_s > 0 else None
    report: dict[str, Any] = {
        "mode": "in-process", "node": "perception", "frames": args.in_process,
        "arenas": arenas, "trim_s": trim_s, "detector": cfg.perception.detector,
        "every": cfg.perception.every, "rss_start_mib": round(rss_mib(), 2), "samples": []}

    def step(i: int) -> None:
        tick = i * cfg.perception.every
        index, direction = tl.position(tick)
        node.step(SourceItem(RigFrame(views=cache[index], stamp_s=tl.start_s + tick / tl.fps,
                                      frame_index=index), tick, direction))

    _drive(step, args, report,
           None if trimmer is None else lambda: trimmer.maybe_trim(time.monotonic()))
    report["trims"] = 0 if trimmer is None else trimmer.trims
    report["trim_ms"] = {"p50": _pct(trim_ms, 50), "max": max(trim_ms, default=math.nan)}
    text = json.dumps(report, indent=1)
    if args.json is not None:
        args.json.write_text(text + "\n")
    print(json.dumps({k: v for k, v in report.items() if k != "samples"}, indent=1))
    return 0


def in_process_arm(args: argparse.Namespace) -> int:
    """Step the controller or the simulation node alone, in this process, for N periods.

    As the daemon builds it (`live.run_node`: ``history=live.HISTORY``, ``keep_series=False``),
    without zenoh and without pacing, on the play clock's grid k·T. The controller gets the
    recording's ground-truth hitboxes at the perception rate (every ``every``-th source frame)
    and an arm moving along the task's waypoints; the simulation gets a repeating command
    schedule (full speed, half speed, brake) and the ground-truth people. So each node's own
    growth is measured apart from the other's.
    """
    from control.safety.limits import SpeedDecision
    from control.tasks.cycle import WaypointCycle
    from hri.core.messages import ArmState
    from hri.pipeline import live
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.nodes.controller import ControllerNode, task_path
    from hri.pipeline.nodes.safety import safety_params
    from hri.pipeline.nodes.simulation import SimulationNode
    from hri.pipeline.replay import build_scene

    cfg = load_cell_config(args.config) if args.config is not None else CellConfig()
    scene = build_scene(cfg, None)
    T = cfg.controller.period_s
    tl = scene.timeline
    task = WaypointCycle.for_task(scene.robot, cfg.task)
    w = np.asarray(task.waypoints)
    segment_s = 2.0  # synthetic arm (controller run): this long per waypoint segment
    perception_s = cfg.perception.every / tl.fps
    step: Any
    if args.node == "controller":
        ctl = ControllerNode(scene.robot, cfg.safety, safety_params(cfg.safety, cfg.controller),
                             None, path=task_path(scene.robot, task.waypoints, cfg.controller),
                             history=live.HISTORY)
        next_hb = [tl.start_s]

        def step(k: int) -> None:
            now = tl.start_s + k * T
            if now >= next_hb[0]:
                truth = scene.truth(now)
                if truth is not None:
                    ctl.offer_hitboxes(truth.to_message(seq=k))
                next_hb[0] += perception_s
            u, i = math.modf((k * T) / segment_s)
            a, b = w[int(i) % len(w)], w[(int(i) + 1) % len(w)]
            ctl.offer_arm_state(ArmState(stamp_s=now, q=a + u * (b - a), qd=(b - a) / segment_s))
            ctl.step(now)
    else:
        sim = SimulationNode(scene.robot, cfg.controller, task, None, truth=scene.truth,
                             keep_series=False)
        n = scene.robot.dof
        schedule = ((1.5, SpeedDecision(1.0, np.full(n, 100.0), False, "ok")),
                    (1.0, SpeedDecision(0.5, np.full(n, 1.0), False, "limited")),
                    (0.5, SpeedDecision(0.0, np.zeros(n), True, "stopped")))
        cycle_s = sum(d for d, _ in schedule)

        def step(k: int) -> None:
            now = tl.start_s + k * T
            phase = (k * T) % cycle_s
            dec = schedule[-1][1]
            for dur, d in schedule:
                if phase < dur:
                    dec = d
                    break
                phase -= dur
            sim.offer_command(dec.to_command(stamp_s=now), now)
            sim.step(now + live.ARM_PHASE * T)

    report: dict[str, Any] = {
        "mode": "in-process", "node": args.node, "periods": args.in_process, "period_s": T,
        "history": live.HISTORY, "rss_start_mib": round(rss_mib(), 2), "samples": []}
    _drive(step, args, report)
    if args.node == "controller":
        c = ctl.counters
        report["series_len"] = {"latency_s": len(c.latency_s), "gaps_m": len(c.gaps_m),
                                "events": len(c.events), "closest": len(c.closest)}
    else:
        report["stats"] = {"cycles": sim.stats.cycles, "oracle": sim.stats.oracle}
        sim.close()
    text = json.dumps(report, indent=1)
    if args.json is not None:
        args.json.write_text(text + "\n")
    print(json.dumps({k: v for k, v in report.items() if k != "samples"}, indent=1))
    return 0


def _drive(step: Any, args: argparse.Namespace, report: dict[str, Any],
           after: Any = None) -> None:
    """Call ``step(i)`` for i < ``--in-process``; RSS (and the traced heap) every sample."""
    import gc
    import tracemalloc

    n, every = args.in_process, args.sample_frames
    if args.tracemalloc:
        tracemalloc.start(args.trace_depth)
    base: tracemalloc.Snapshot | None = None
    t0 = time.monotonic()
    for i in range(n):
        step(i)
        if after is not None:
            after()
        if i % every == 0 or i == n - 1:
            sample: dict[str, Any] = {"frame": i, "t_s": round(time.monotonic() - t0, 1),
                                      "rss_mib": round(rss_mib(), 3)}
            if args.sample_trimmed:
                from hri.pipeline.memory import trim_heap

                trim_heap()
                sample["rss_trimmed_mib"] = round(rss_mib(), 3)
            if args.tracemalloc:
                sample["traced_mib"] = round(tracemalloc.get_traced_memory()[0] / 2**20, 4)
                if base is None and i >= 2 * every:
                    base = tracemalloc.take_snapshot()
            sample["gc_objects"] = len(gc.get_objects())
            report["samples"].append(sample)
            print(json.dumps(sample), flush=True)
    if base is not None:
        top = tracemalloc.take_snapshot().compare_to(base, "traceback")[:8]
        report["traced_growth"] = [{"kib": round(st.size_diff / 1024, 1),
                                    "count": st.count_diff,
                                    "where": st.traceback.format()[-2 * args.trace_depth:]}
                                   for st in top]
    # least squares over the second half (a trimmed heap is a sawtooth: no end-to-end diff);
    # "slope_per_min" of `trend` here is per 1000 frames (periods)
    s = [x for x in report["samples"] if x["frame"] >= report["samples"][-1]["frame"] / 2]
    x = np.array([v["frame"] / 1000 for v in s], dtype=float)
    for key in ("rss_mib", "rss_trimmed_mib", "traced_mib", "gc_objects"):
        if key in s[0]:
            report[f"{key}_trend_second_half_per_1000"] = trend(
                x, np.array([v[key] for v in s], dtype=float))


def _finish(report: dict[str, Any], sup: Any, sub: Any) -> None:
    """Fill the summary: per-node RSS trend and latency trend after the warm-up windows."""
    windows = report["windows"]
    if not windows:
        return
    nodes = list(report["nodes"])
    t_skip = windows[min(WARMUP_WINDOWS, len(windows) - 1)]["t_end_s"] - report["window_s"]
    samples = [s for s in report["rss_samples"] if s["t_s"] >= t_skip]
    t = np.array([s["t_s"] / 60.0 for s in samples])
    half = t >= 0.5 * (t[0] + t[-1]) if len(t) else t.astype(bool)
    rss = {n: np.array([s[n] for s in samples], dtype=float) for n in nodes}
    report["rss_trend_mib"] = {n: trend(t, rss[n]) for n in nodes}
    report["rss_trend_second_half_mib"] = {n: trend(t[half], rss[n][half]) for n in nodes}
    report["rss_growing"] = [n for n in nodes
                             if report["rss_trend_second_half_mib"][n]["beyond_noise"]]
    report["rss_steps"] = steps(report)
    procs = report.get("proc_samples", [])
    if procs:
        first, last = procs[0], procs[-1]
        report["proc_first_last"] = {n: {"first": first.get(n, {}), "last": last.get(n, {})}
                                     for n in nodes}
    steady = windows[WARMUP_WINDOWS:] or windows
    tw = np.array([w["t_end_s"] / 60.0 for w in steady])
    p99 = np.array([w["latency_ms"]["p99"] for w in steady], dtype=float)
    report["latency_p99_trend_ms"] = trend(tw, p99)
    wh = tw >= 0.5 * (tw[0] + tw[-1])
    report["latency_p99_trend_second_half_ms"] = trend(tw[wh], p99[wh])
    report["latency_ms_over_windows"] = {
        "p50_median": float(np.nanmedian([w["latency_ms"]["p50"] for w in steady])),
        "p99_median": float(np.nanmedian([w["latency_ms"]["p99"] for w in steady])),
        "p99_max": float(np.nanmax([w["latency_ms"]["p99"] for w in steady])),
    }
    if sup is not None:
        report["restarts"] = {n: c.exits for n, c in sup.children.items()}
    if sub is not None:
        st = sub.stats()
        report["command_frames"] = {"received": st.received, "accepted": st.accepted,
                                    "rejected": st.rejected, "overflowed": st.overflowed}


if __name__ == "__main__":
    raise SystemExit(main())
