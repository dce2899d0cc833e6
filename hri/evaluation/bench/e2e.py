"""End-to-end latency: camera-frame stamp to the speed command applied by the arm (30 Hz, 2 views).

Every node runs as the daemon runs it (`hri.pipeline.live.run_node`), each in its own process
with its own zenoh session on a loopback hub, on the shared live clock (``--mode threads``
puts them in threads of one process instead: they then share one interpreter lock). The
recording is replayed at 30 Hz from two views, the controller and the arm run their
time-triggered loops on one grid of play time (the arm ``live.ARM_PHASE``·T after the
controller). Perception always takes the newest frame: frames it had no time
for are dropped and counted (``frames_dropped_stale``), never queued. For each frame whose
command reached the arm: total = applied − stamp, broken down into

- frame_age: stamp to perception taking the frame (the newest frame is up to one input
  period old when a slower perception asks for the next);
- perception: taking the frame to its skeletons published (network, tracking, triangulation);
- safety: zenoh hop + hitboxes published;
- to_controller: zenoh hop + wait for the next control period (up to T);
- to_arm: decision + zenoh hop + wait for the arm's period.

With ``--depth`` a command carries the older of its hitboxes' and its occupancy's stamps, so a
frame's latency is measured on the depth frames (every ``[depth].every``-th) and runs through
the depth path; ``depth.stages_ms`` breaks it down from the frame's skeletons published:
depth_wait (until its cloud is published), depth_hop (zenoh hop + until the safety node takes
the cloud), occupancy (its hitboxes + the occupancy stage), to_controller (hop + until the
controller takes the occupancy into use), to_arm (decision + hop + the arm's period);
``depth_stage_ms`` and ``occupancy_stage_ms`` are the two stages' own wall times;
``perception_ms`` the perception stage on the depth frames (the depth stage runs beside it)
and on the others.

Memory settings are the daemon's too: the perception process limits glibc's malloc arenas and
trims its heap every ``live.TRIM_S`` (`hri.pipeline.memory`; done by `run_node` in the process
mode, and here for the one process of ``--mode threads``, where the arena limit then holds for
every node's threads).

The perception stage is the cell's (``[perception]`` defaults: the ``people`` tracking stage on
`hri.evaluation.perception.RunOptions()` defaults, so the backend `hri bench perception` measures).
Target on these 2-core machines: p99 ≤ 100 ms.
"""

from __future__ import annotations

import argparse
import os
import queue
import threading
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from hri.core.stats import summarize

DEPTH_CELL = Path(__file__).resolve().parents[3] / "configs" / "depth-cell.toml"
"""The depth cell ``--depth`` runs (its recording: ``tools/render_stereo_cell.py``)."""
DEPTH_RATE_HZ = 10.0
"""``--depth`` runs the depth stage at this rate (the suite's depth rate)."""
STAGES = ("frame_age", "perception", "safety", "to_controller", "to_arm")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri bench e2e`."""
    parser.add_argument("--seconds", type=float, default=10.0, help="measured run time")
    parser.add_argument("--config", default=None,
                        help="a cell configuration TOML to measure (its source, perception, "
                             "safety and controller); the options below override it where "
                             "given (default: the built-in cell at 30 Hz, cam01 + cam03)")
    parser.add_argument("--views", default=None,
                        help="two (or more) views (default: the cell's; cam01,cam03)")
    parser.add_argument("--detector", choices=("people", "network", "keypoints2d"),
                        default=None, help="perception detector (default: the cell's, "
                        "people)")
    parser.add_argument("--rate-hz", type=float, default=None,
                        help="input frame rate (default: the cell's; 30)")
    parser.add_argument("--threads", type=int, default=None,
                        help="network threads per worker (default: the cell's)")
    parser.add_argument("--schedule", choices=("alternate", "all"), default=None,
                        help="the tracking stage's network schedule (default: the cell's; "
                             "alternate, one network pass per frame for two views; the demo "
                             "cell runs 'all', the networks at 10 Hz)")
    parser.add_argument("--keypoints", choices=("movenet", "openpose"), default=None,
                        help="the tracking stage's keypoint source (default: the cell's)")
    parser.add_argument("--network-every", type=int, default=None,
                        help="the network on every n-th perceived frame, the image motion "
                             "carrying the others (default: the cell's; 1)")
    parser.add_argument("--crop-precision", choices=("f32", "bf16", "int8"), default=None,
                        help="the MoveNet crop network's precision (default: the cell's)")
    parser.add_argument("--warmup-s", type=float, default=2.0,
                        help="run time before measuring (network and caches warm up)")
    parser.add_argument("--depth", action="store_true",
                        help="the depth cell (configs/depth-cell.toml: the rendered stereo pair "
                             "beside the views; tools/render_stereo_cell.py builds it): the "
                             "depth stage in perception, occupancy in safety, the controller's "
                             "commands then stamped with the older of hitboxes and occupancy")
    parser.add_argument("--mode", choices=("processes", "threads"), default="processes",
                        help="one process per node as the daemon runs them (default), or "
                        "threads of one process")


MARKS = ("taken", "perceived", "safety", "released", "applied")
DEPTH_MARKS = ("depth_sent", "depth_taken", "occupied", "depth_released")
"""With --depth: the frame's cloud published by perception, taken off its subscriber by the
safety node, its occupancy published, that occupancy taken into use by the controller."""
DEPTH_STAGES = ("depth_wait", "depth_hop", "occupancy", "to_controller", "to_arm")
COSTS = ("depth_stage", "occupancy_stage")
"""With --depth, per depth frame: the depth stage's and the occupancy stage's own wall time [s]
(the perception node's worker thread; the safety node's judging of the cloud)."""
Marks = dict[str, dict[float, float]]


def bench_config(args: argparse.Namespace) -> Any:
    """Return the cell configuration measured and its input rate [Hz].

    ``--config`` (or ``--depth``: the depth cell) gives the cell; otherwise the built-in cell
    with cam01 + cam03 at 30 Hz. Options given on the command line override it.
    """
    from hri.core.errors import ConfigError
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.depth import pose_views
    from perception.recording import read_recording_info

    path = getattr(args, "config", None)
    if path is not None and getattr(args, "depth", False):
        raise ConfigError("--config and --depth: the depth cell is a configuration too; "
                          f"accepted: --config {DEPTH_CELL} or --depth alone")
    if path is not None:
        cfg = load_cell_config(Path(path))
    elif getattr(args, "depth", False):
        cfg = load_cell_config(DEPTH_CELL)
    else:
        cfg = CellConfig()
        cfg = replace(cfg, perception=replace(cfg.perception, views=("cam01", "cam03")))
    if cfg.source.kind != "recording":
        raise ConfigError(f"hri bench e2e replays a recording; the cell's [source].kind is "
                          f"{cfg.source.kind!r} (accepted: recording)")
    info = read_recording_info(cfg.source.path)
    fps = info.fps
    perc = cfg.perception
    if not perc.views:  # the pose stage's views (`pipeline.depth.pose_views`), named
        perc = replace(perc, views=pose_views(cfg, info.views))
    if path is None:
        perc = replace(perc, every=max(1, round(fps / 30.0)), schedule="alternate",
                       network_every=1, detector="people")
    if args.rate_hz is not None:
        perc = replace(perc, every=max(1, round(fps / args.rate_hz)))
    given = {"views": None if args.views is None else
             tuple(v for v in args.views.split(",") if v),
             "detector": args.detector, "schedule": args.schedule,
             "network_every": args.network_every, "threads": args.threads,
             "keypoints": args.keypoints,
             "crop_precision": getattr(args, "crop_precision", None)}
    perc = replace(perc, **{k: v for k, v in given.items() if v is not None})
    input_hz = fps / perc.every
    if cfg.depth.enabled:  # depth at DEPTH_RATE_HZ whatever the pose stage's rate
        cfg = replace(cfg, depth=replace(cfg.depth, every=max(
            1, round(input_hz / DEPTH_RATE_HZ))))
    return replace(cfg, perception=perc), input_hz


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the pipeline and return latency percentiles and the stage budget."""
    os.environ.setdefault("RERUN_ANALYTICS", "0")
    if args.depth and args.mode != "processes":
        from hri.core.errors import ConfigError

        raise ConfigError("--depth runs the nodes as the daemon does; accepted with it: "
                          "--mode processes")
    if args.mode == "processes":
        return _run_processes(args)
    return _run_threads(args)


def _attach(built: Any, marks: Marks, measuring: Any) -> None:
    """Put the stage probes on a node `run_node` built (see the module docstring)."""
    clock = built.clock

    def mark(kind: str) -> Any:
        def record(stamp: float, *_rest: Any) -> None:
            if measuring.is_set():
                marks[kind][stamp] = clock.now()
        return record

    def timed(kind: str, call: Any) -> Any:
        def run(cloud: Any) -> Any:
            t0 = time.perf_counter()
            try:
                return call(cloud)
            finally:
                if measuring.is_set():
                    marks[kind][cloud.stamp_s] = time.perf_counter() - t0
        return run

    node = built.node
    if built.name == "perception":
        node.on_taken = mark("taken")
        node.on_published = mark("perceived")
        node.on_depth_published = mark("depth_sent")

        def depth_cost(item: Any, result: Any) -> None:
            if measuring.is_set() and result.depth is not None:
                marks["depth_stage"][item.frame.stamp_s] = (result.depth.sgbm_s
                                                            + result.depth.points_s)
        node.observers.append(depth_cost)
    elif built.name == "safety":
        node.on_processed = mark("safety")
        if node.occupancy is not None:
            occupied = mark("occupied")
            node.on_occupancy = lambda res: occupied(res.hitboxes.stamp_s)
            node.on_depth_taken = mark("depth_taken")
            node.process_depth = timed("occupancy_stage", node.process_depth)
    elif built.name == "controller":
        node.on_release = mark("released")
        node.on_depth_release = mark("depth_released")
    elif built.name == "simulation":
        node.on_apply = mark("applied")


def _node_process(name: str, cfg: Any, origin: float, port: int, keys: Any, ready: Any,
                  measuring: Any, done: Any, out: Any) -> None:
    """One node of the benchmark in its own process; sends its marks to ``out`` at the end."""
    import threading

    from hri.pipeline.live import run_node
    from hri.pipeline.memory import rss_mib
    from hri.transport.config import loopback_peer

    marks: Marks = {k: {} for k in (*MARKS, *DEPTH_MARKS, *COSTS)}
    stop = threading.Event()
    pace: list[Any] = []
    cpu: list[float] = []

    def built(b: Any) -> None:
        _attach(b, marks, measuring)
        if b.pace is not None:
            pace.append(b.pace)
        # started here, not before run_node: the process's first threads are the daemon's
        # (run_node sets the allocator up before any thread starts)
        threading.Thread(target=watch, daemon=True).start()
        b.node.wait_ready(20.0)
        ready.put(name)

    def watch() -> None:
        measuring.wait()
        cpu.append(time.process_time())
        p0 = replace(pace[0]) if pace else None
        done.wait()
        cpu.append(time.process_time())
        p1 = replace(pace[0]) if pace else None
        stop.set()
        out.put((name, marks, cpu[1] - cpu[0], p0, p1, rss_mib()))

    run_node(name, cfg, stop, origin=origin, transport=loopback_peer(port, cfg.transport.cell),
             on_built=built, keys=keys)


NODE_START_S = 120.0
"""How long the bench waits for every node process to come up (compiling, loading networks)."""


def _run_processes(args: argparse.Namespace) -> dict[str, Any]:
    import multiprocessing as mp

    from hri.pipeline.live import ARM_PHASE, PERCEPTION_ARENAS, TRIM_S
    from hri.transport.auth import CellKeys
    from hri.transport.config import free_port, loopback_hub
    from hri.transport.session import Node

    cfg, input_hz = bench_config(args)
    ctx = mp.get_context("spawn")
    ready, out = ctx.Queue(), ctx.Queue()
    measuring, done = ctx.Event(), ctx.Event()
    port = free_port()
    names = ("simulation", "controller", "safety", "perception")
    procs = []
    keys = CellKeys.generate(cfg.transport.cell)  # in memory, handed to each node process
    with Node(loopback_hub(port, cfg.transport.cell), "supervisor", keys=keys):
        origin = time.monotonic()
        for name in names:
            proc = ctx.Process(target=_node_process, name=f"e2e-{name}", daemon=True,
                               args=(name, cfg, origin, port, keys, ready, measuring, done,
                                     out))
            proc.start()
            procs.append(proc)
        try:
            up, deadline = 0, time.monotonic() + NODE_START_S
            while up < len(names):
                try:
                    ready.get(timeout=0.5)
                    up += 1
                    continue
                except queue.Empty:
                    pass
                dead = {p.name: p.exitcode for p in procs if not p.is_alive()}
                if dead or time.monotonic() > deadline:
                    why = (f"node(s) {sorted(dead)} exited before coming up (its log above)"
                           if dead else f"a node did not come up within {NODE_START_S:.0f} s")
                    return {"ok": False, "error": why, "exited": dead}
            time.sleep(args.warmup_s)
            t0 = time.perf_counter()
            measuring.set()
            time.sleep(args.seconds)
            measuring.clear()
            wall_s = time.perf_counter() - t0
            done.set()
            try:
                got = [out.get(timeout=60.0) for _ in names]
            except queue.Empty:
                dead = {p.name: p.exitcode for p in procs if not p.is_alive()}
                return {"ok": False, "error": "a node sent no results (died?)", "exited": dead}
        finally:
            done.set()
            for proc in procs:
                proc.join(15.0)
                if proc.is_alive():
                    proc.kill()
    marks: Marks = {k: {} for k in (*MARKS, *DEPTH_MARKS, *COSTS)}
    cpu: dict[str, float] = {}
    rss: dict[str, float] = {}
    p0 = p1 = None
    for name, m, cpu_s, a, b, rss_end in got:
        for k, v in m.items():
            marks[k].update(v)
        cpu[name] = cpu_s / wall_s
        rss[name] = round(rss_end, 1)
        if a is not None:
            p0, p1 = a, b
    assert p0 is not None and p1 is not None
    report = _report(args, marks, p1.delivered - p0.delivered,
                     p1.dropped_stale - p0.dropped_stale, p1.unreadable - p0.unreadable,
                     wall_s, cpu, input_hz, cfg, ARM_PHASE)
    # set by run_node in the perception process, as in the daemon
    report["memory"] = {"malloc_arenas": PERCEPTION_ARENAS, "trim_s": TRIM_S,
                        "rss_end_mib": rss}
    return report


def _run_threads(args: argparse.Namespace) -> dict[str, Any]:
    from control.tasks.cycle import WaypointCycle
    from hri.pipeline.live import (
        ARM_PHASE,
        HISTORY,
        PERCEPTION_ARENAS,
        TRIM_S,
        PaceStats,
        PlayClock,
        paced_recording,
        run_periodic,
    )
    from hri.pipeline.memory import HeapTrimmer, limit_arenas
    from hri.pipeline.nodes.controller import ControllerNode, task_path
    from hri.pipeline.nodes.perception import PerceptionNode, make_detector
    from hri.pipeline.nodes.safety import SafetyNode, safety_params
    from hri.pipeline.nodes.simulation import SimulationNode
    from hri.pipeline.replay import Cell, build_scene

    # as run_node does for the perception process, before any thread of this one allocates
    arenas_limited = limit_arenas(PERCEPTION_ARENAS)
    cfg, input_hz = bench_config(args)
    scene = build_scene(cfg, None)
    every = cfg.perception.every
    T = cfg.controller.period_s
    params = safety_params(cfg.safety, cfg.controller)
    task = WaypointCycle.for_robot(scene.robot, cfg.task.waypoints)
    marks: Marks = {k: {} for k in MARKS}
    pace = PaceStats()
    stop = threading.Event()
    measuring = threading.Event()
    with Cell.loopback("bench-e2e", names=("perception", "safety", "controller",
                                           "simulation")) as cell:
        n = cell.nodes
        clock = PlayClock(time.monotonic(), scene.timeline.start_s)
        det = make_detector(cfg.perception, scene.source.recording, cfg.source.image_scale,
                            scene.source.rig, scene.source.fps)
        perception = PerceptionNode(cfg.perception, scene.source.rig, det, n["perception"])
        safety = SafetyNode(cfg.safety, params, scene.robot, n["safety"], history=HISTORY)
        ctl = ControllerNode(scene.robot, cfg.safety, params, n["controller"],
                             path=task_path(scene.robot, task.waypoints, cfg.controller),
                             history=HISTORY)
        sim = SimulationNode(scene.robot, cfg.controller, task, n["simulation"],
                             truth=scene.truth, keep_series=False)

        def mark(kind: str, stamp: float) -> None:
            if measuring.is_set():
                marks[kind][stamp] = clock.now()

        perception.on_published = lambda s: mark("perceived", s)
        safety.on_processed = lambda s: mark("safety", s)
        ctl.on_release = lambda s, _now: mark("released", s)
        sim.on_apply = lambda s, _now: mark("applied", s)
        for ready in (perception.wait_ready, safety.wait_ready, ctl.wait_ready, sim.wait_ready):
            ready(10.0)

        trimmer = HeapTrimmer(TRIM_S)

        def perceive() -> None:
            clock.origin = time.monotonic()  # play time 0 = now: frames are "captured" now
            for item in paced_recording(scene, clock, every, stop, pace):
                mark("taken", item.frame.stamp_s)
                perception.step(item)
                trimmer.maybe_trim(clock.now())  # the live perception loop's trim

        def protect() -> None:
            while not stop.is_set():
                safety.step(0.05)

        threads = [threading.Thread(target=f, daemon=True) for f in (
            lambda: run_periodic(clock, T, ARM_PHASE * T, sim.step, stop),
            lambda: run_periodic(clock, T, 0.0, ctl.step, stop), protect, perceive)]
        for t in threads:
            t.start()
        time.sleep(args.warmup_s)
        pace0 = replace(pace)
        cpu0, wall0 = time.process_time(), time.perf_counter()
        measuring.set()
        time.sleep(args.seconds)
        measuring.clear()
        cpu_s, wall_s = time.process_time() - cpu0, time.perf_counter() - wall0
        pace1 = replace(pace)
        stop.set()
        for t in threads:
            t.join(10.0)
        ctl.close()
        sim.close()
    report = _report(args, marks, pace1.delivered - pace0.delivered,
                     pace1.dropped_stale - pace0.dropped_stale,
                     pace1.unreadable - pace0.unreadable, wall_s, {"all": cpu_s / wall_s},
                     input_hz, cfg, ARM_PHASE)
    report["memory"] = {"malloc_arenas": PERCEPTION_ARENAS, "accepted": arenas_limited,
                        "trim_s": TRIM_S, "trims": trimmer.trims}
    return report


def _depth_stages(marks: Marks) -> dict[str, dict[str, float]]:
    """Return the depth path (`DEPTH_STAGES`) of the depth frames whose command reached the arm."""
    keys = ("perceived", *DEPTH_MARKS, "applied")
    stages: dict[str, list[float]] = {k: [] for k in DEPTH_STAGES}
    for s in sorted(marks["applied"]):
        got = [marks[k].get(s) for k in keys]
        if any(g is None for g in got):
            continue
        t = [float(g) for g in got if g is not None]
        for name, a, b in zip(DEPTH_STAGES, t[:-1], t[1:], strict=True):
            stages[name].append(b - a)
    return {k: {"p50": summarize(np.asarray(v) * 1e3)["p50"],
                "p99": summarize(np.asarray(v) * 1e3)["p99"]} for k, v in stages.items()}


def _report(args: argparse.Namespace, marks: Marks, delivered: int, dropped: int,
            unreadable: int, wall_s: float, cores: dict[str, float], input_hz: float, cfg: Any,
            arm_phase: float) -> dict[str, Any]:
    stages: dict[str, list[float]] = {k: [] for k in STAGES}
    total = []
    for s in sorted(marks["applied"]):
        got = [marks[k].get(s) for k in MARKS]
        if any(g is None for g in got):
            continue
        tk, p, f, r, a = (float(g) for g in got if g is not None)
        total.append(a - s)
        for name, value in zip(STAGES, (tk - s, p - tk, f - p, r - f, a - r), strict=True):
            stages[name].append(value)
    lat = summarize(np.asarray(total) * 1e3)
    T = cfg.controller.period_s
    depth = None
    if cfg.depth.enabled:
        occ = [marks["occupied"][s] - s for s in marks["applied"] if s in marks["occupied"]]
        o = summarize(np.asarray(occ) * 1e3)
        pose: dict[str, list[float]] = {"depth_frames": [], "other_frames": []}
        for s, t in marks["taken"].items():
            if s in marks["perceived"]:
                pose["depth_frames" if s in marks["depth_sent"] else "other_frames"].append(
                    marks["perceived"][s] - t)
        depth = {"stamp_to_occupancy_ms": {"p50": o["p50"], "p99": o["p99"], "n": o["n"]},
                 "stages_ms": _depth_stages(marks),
                 # the pose stage beside the depth stage (its frames) and alone (the others)
                 "perception_ms": {k: {q: summarize(np.asarray(v) * 1e3)[q]
                                       for q in ("p50", "p99", "n")} for k, v in pose.items()},
                 **{f"{k}_ms": {q: summarize(np.asarray(list(marks[k].values())) * 1e3)[q]
                                for q in ("p50", "p99", "n")} for k in COSTS},
                 "pair": list(cfg.depth.views), "scale": cfg.depth.scale,
                 "rate_hz": input_hz / cfg.depth.every}
    return {
        "latency_ms": {"p50": lat["p50"], "p99": lat["p99"], "max": lat["max"],
                       "n": lat["n"]},
        "depth": depth,
        "stages_ms": {k: {"p50": summarize(np.asarray(v) * 1e3)["p50"],
                          "p99": summarize(np.asarray(v) * 1e3)["p99"]}
                      for k, v in stages.items()},
        "frames_taken": delivered,
        "frames_dropped_stale": dropped,
        "frames_unreadable": unreadable,
        "perception_rate_hz": delivered / wall_s if wall_s > 0 else 0.0,
        "skeletons_published": len(marks["perceived"]),
        "cpu_cores_used": cores,
        # CPU time per frame hardly depends on the other processes of a shared machine (wall
        # time does): the figure to set beside `hri bench perception`'s cpu_ms_per_frame
        "perception_cpu_ms_per_frame": 1e3 * cores["perception"] * wall_s / delivered
        if "perception" in cores and delivered else None,
        "load_average_1min": os.getloadavg()[0], "cpu_count": os.cpu_count(),
        "mode": args.mode, "input_hz": input_hz, "views": list(cfg.perception.views),
        "detector": cfg.perception.detector, "config": getattr(args, "config", None),
        "threads_per_worker": cfg.perception.threads,
        "keypoints": cfg.perception.keypoints, "crop_precision": cfg.perception.crop_precision,
        "control_period_ms": T * 1e3, "arm_phase": arm_phase, "target_p99_ms": 100.0,
        "met": bool(lat["p99"] <= 100.0),
    }
