"""The rerun recorder: receives the nodes' messages and writes one recording (file or live viewer).

Fed by zenoh subscriptions (hitboxes, heat-map, speed commands, arm state — exactly what the
nodes publish) and, in-process, by the perception node's frames (images and 2D keypoints never
travel over zenoh) and the simulation's ground truth. Domain code never calls rerun.
Entity tree: ``world/arm``, ``world/people/skeleton``, ``world/people/hitboxes`` (body-region
capsules of the perceived people at their measured size), ``world/people/envelopes`` (the
uncertainty-inflated hitboxes the safety node publishes and the controller uses),
``world/people/truth``, ``world/heatmap``, ``world/separation``, ``world/cameras/<view>``
(static calibration), ``cameras/<view>/image``, ``/keypoints`` and ``/limbs``,
``series/<name>``; a cell with depth adds ``world/depth/cloud`` (the stereo pair's voxels, as
the perception node publishes them),
``world/depth/unexplained`` (the voxels no skeleton, background or link explains) and
``world/depth/unknown`` (the UNKNOWN capsules the controller guards), all three from zenoh.
One timeline: ``play`` [s]. What is shown first is the blueprint's choice
(`hri.viz.blueprint`).
"""

from __future__ import annotations

import contextlib
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.arm.robot import Robot
from control.safety.hitboxes import HitboxArrays, HitboxModel
from control.safety.pairs import pair_geometry
from hri.core.errors import ConfigError
from hri.core.messages import (
    ArmState,
    BodyRegion,
    DepthCloud,
    HitboxSet,
    Occupancy,
    SafetyMap,
)
from hri.core.skeleton import TREE_LIMBS
from hri.pipeline.nodes.controller import ControlOutcome
from hri.pipeline.nodes.perception import PerceptionResult
from hri.pipeline.nodes.source import SourceItem
from hri.transport.keys import Topic
from hri.transport.session import Node
from hri.viz.blueprint import blueprint
from hri.viz.shapes import REGION_COLOURS, capsule_pose
from perception.calibration import Rig

FloatArray = NDArray[np.float64]
TIMELINE = "play"

# People drawn at their measured size: body dimensions only, no uncertainty inflation.
_MEASURED = HitboxModel(k_sigma=1e-3, velocity_sigma=0.0)
# One colour per person in the camera overlays (RGB).
PERSON_COLOURS: tuple[tuple[int, int, int], ...] = (
    (255, 220, 0), (0, 220, 255), (255, 80, 200), (120, 255, 80), (255, 140, 0))
ENVELOPE_ALPHA = 50
"""Opacity (of 255) of the inflated envelopes, so the measured people show through."""

UNKNOWN_COLOUR = (230, 0, 230)
"""Depth occupancy no skeleton explains: the colour of the unknown voxels and capsules."""



def _speed_colours(speed: FloatArray, full: float = 1.0) -> NDArray[np.uint8]:
    """Red (0 m/s) to green (``full`` m/s and above)."""
    x = np.clip(speed / full, 0.0, 1.0)
    return np.stack([255 * (1 - x), 255 * x, 40 * np.ones_like(x)], axis=1).astype(np.uint8)


class RerunSink:
    """Writes what the pipeline does to rerun (implements `hri.pipeline.replay.RunSink`).

    mode: ``file`` (``path``), ``spawn`` (a local viewer) or ``serve`` (a gRPC server bound to
    127.0.0.1 at ``port``, for a viewer to connect to). Analytics are disabled.
    """

    def __init__(self, robot: Robot, rig: Rig | None, *, path: Path | None = None,
                 spawn: bool = False, serve_port: int | None = None,
                 application_id: str = "hri", recording_id: str = "run",
                 image_every: int = 1) -> None:
        os.environ.setdefault("RERUN_ANALYTICS", "0")
        import rerun as rr

        self.rr = rr
        self.robot = robot
        self.image_every = image_every
        self.views: tuple[str, ...] = rig.names if rig is not None else ()
        self.rec = rr.RecordingStream(application_id, recording_id=recording_id)
        bp = blueprint(self.views, robot.T_world_base)
        self._server: subprocess.Popen[bytes] | None = None
        if path is not None:
            self.rec.save(path, default_blueprint=bp)
        elif spawn:
            self.rec.spawn(default_blueprint=bp)
        elif serve_port is not None:
            self._server = _serve_local(serve_port)
            self.rec.connect_grpc(f"rerun+http://127.0.0.1:{serve_port}/proxy",
                                  default_blueprint=bp)
        else:
            raise ConfigError("RerunSink needs a path, spawn=True or serve_port")
        self._subs: list[Any] = []
        self._frames = 0
        self._log_static(rig)

    # -- static -------------------------------------------------------------------------------
    def _log_static(self, rig: Rig | None) -> None:
        rr = self.rr
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        base = self.robot.T_world_base[:3, 3]
        self.rec.log("world/base", rr.Points3D([base], radii=[0.05], colors=[(90, 90, 90)]),
                     static=True)
        if rig is None:
            return
        for cam in rig:
            w, h = cam.image_size
            path = f"world/cameras/{cam.name}"
            self.rec.log(path, rr.Transform3D(translation=cam.centre_world,
                                              mat3x3=np.asarray(cam.R).T), static=True)
            self.rec.log(path, rr.Pinhole(image_from_camera=cam.K, width=w, height=h,
                                          camera_xyz=rr.ViewCoordinates.RDF,
                                          image_plane_distance=0.3), static=True)

    # -- zenoh-fed ----------------------------------------------------------------------------
    def subscribe(self, node: Node) -> None:
        """Receive the cell's messages through ``node`` (hitboxes, heat-map, arm state, depth).

        Speed scaling and the watchdog come per control period through `on_control`, stamped
        with play time (a command's own stamp is the perception stamp it used).
        """
        self._subs = [
            node.subscriber(Topic.HITBOXES, callback=self.on_hitboxes),
            node.subscriber(Topic.SAFETY_MAP, callback=self.on_map),
            node.subscriber(Topic.ARM_STATE, callback=self.on_arm_state),
            node.subscriber(Topic.OCCUPANCY, callback=self.on_occupancy),
            node.subscriber(Topic.DEPTH, callback=self.on_depth_cloud),
        ]

    def wait_received(self, sent: Sequence[int], timeout_s: float) -> bool:
        """Wait until each subscription has received as many frames as ``sent`` (same order)."""
        deadline = time.monotonic() + timeout_s
        for sub, n in zip(self._subs, sent, strict=False):
            while sub.handled < n:  # handled: the callback has logged it
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return False
                sub.wait_handled(n, remaining)
        return True

    def _at(self, t_s: float) -> None:
        self.rec.set_time(TIMELINE, duration=max(t_s, 0.0))

    def on_hitboxes(self, msg: HitboxSet) -> None:
        """Log the published (uncertainty-inflated) hitboxes, faded, coloured by body region."""
        self._at(msg.stamp_s)
        self.rec.log("world/people/envelopes",
                     self._capsules(HitboxArrays.from_message(msg), alpha=ENVELOPE_ALPHA))

    def on_map(self, msg: SafetyMap) -> None:
        """Log the heat-map: voxels where the allowed speed is below 1 m/s, red (0) to green."""
        self._at(msg.stamp_s)
        speed = msg.allowed_speed.astype(np.float64)
        idx = np.argwhere(speed < 1.0)
        centres = msg.origin + (idx + 0.5) * msg.voxel_size
        self.rec.log("world/heatmap", self.rr.Points3D(
            centres, radii=np.full(len(idx), msg.voxel_size * 0.3),
            colors=_speed_colours(speed[tuple(idx.T)])))

    def on_occupancy(self, msg: Occupancy) -> None:
        """Log a depth frame's unexplained voxels and UNKNOWN capsules, as published.

        Magenta: guarded like a person.
        """
        self._at(msg.stamp_s)
        v = msg.points
        self.rec.log("world/depth/unexplained", self.rr.Boxes3D(
            centers=v, half_sizes=np.full((len(v), 3), 0.02), colors=[UNKNOWN_COLOUR] * len(v)))
        if not msg.hitboxes:
            self.rec.log("world/depth/unknown", self.rr.Clear(recursive=False))
            return
        hb = HitboxArrays.from_message(HitboxSet(stamp_s=msg.stamp_s, hitboxes=msg.hitboxes))
        length, quat = capsule_pose(hb.p0, hb.p1)
        self.rec.log("world/depth/unknown", self.rr.Capsules3D(
            lengths=length, radii=hb.radius, translations=hb.p0, quaternions=quat,
            colors=[UNKNOWN_COLOUR] * len(hb), labels=["unknown"] * len(hb)))

    def on_depth_cloud(self, msg: DepthCloud) -> None:
        """Log a depth frame's occupied voxels as the perception node published them."""
        self._at(msg.stamp_s)
        self.rec.log("world/depth/cloud", self.rr.Points3D(
            msg.points, radii=msg.voxel_size * 0.25, colors=[(120, 170, 220)] * len(msg.points)))

    def on_arm_state(self, msg: ArmState) -> None:
        """Log the arm's link capsules from its measured joints."""
        self._at(msg.stamp_s)
        seg = link_segments(self.robot, np.asarray(msg.q))
        length, quat = capsule_pose(seg[:, 0], seg[:, 1])
        self.rec.log("world/arm", self.rr.Capsules3D(
            lengths=length, radii=self.robot.radii, translations=seg[:, 0], quaternions=quat,
            colors=[(235, 235, 245)] * len(length)))

    # -- in-process hooks (RunSink) ----------------------------------------------------------
    def on_frame(self, item: SourceItem, result: PerceptionResult) -> None:
        """Each camera image (every ``image_every``-th frame) with its people's 2D keypoints.

        Keypoints and limbs are drawn per person in the person's colour, sized to the image;
        the perceived people also go to the 3D cell (skeleton lines and measured hitboxes).
        """
        rr = self.rr
        self._at(item.frame.stamp_s)
        self._frames += 1
        for name, image in item.frame.views.items():
            if (self._frames - 1) % self.image_every == 0:
                rgb = np.ascontiguousarray(image[..., ::-1])
                self.rec.log(f"cameras/{name}/image", rr.Image(rgb).compress(jpeg_quality=70))
            kp = result.keypoints.get(name)
            if kp is None or not kp.n_people:
                self.rec.log(f"cameras/{name}/keypoints", rr.Clear(recursive=False))
                self.rec.log(f"cameras/{name}/limbs", rr.Clear(recursive=False))
                continue
            size = max(image.shape[:2])
            pts, colours, strips, strip_colours = _overlay(kp.keypoints_px)
            self.rec.log(f"cameras/{name}/keypoints", rr.Points2D(
                pts, radii=max(2.0, size / 250), colors=colours))
            self.rec.log(f"cameras/{name}/limbs", rr.LineStrips2D(
                strips, radii=max(1.0, size / 500), colors=strip_colours))
        people = result.skeletons.skeletons
        strips3 = [sk.keypoints[[a, b]] for sk in people for a, b in TREE_LIMBS
                   if sk.valid[a] and sk.valid[b]]
        if not strips3:
            self.rec.log("world/people/skeleton", rr.Clear(recursive=False))
            self.rec.log("world/people/hitboxes", rr.Clear(recursive=False))
            return
        self.rec.log("world/people/skeleton", rr.LineStrips3D(
            strips3, radii=0.012, colors=[(255, 255, 255)] * len(strips3)))
        # Only the body parts perception measured: a missing keypoint's hitbox spans every
        # place it could be (the envelope layer shows those).
        self.rec.log("world/people/hitboxes",
                     self._capsules(_measured_only(_MEASURED.from_skeletons(people,
                                                                            item.frame.stamp_s))))

    def on_control(self, now_s: float, outcome: ControlOutcome) -> None:
        """Speed scaling, latency and watchdog state of one control period."""
        rr = self.rr
        self._at(now_s)
        self.rec.log("series/time_scale", rr.Scalars(outcome.command.time_scale))
        self.rec.log("series/watchdog_brake", rr.Scalars(float(outcome.command.brake)))
        if math.isfinite(outcome.age_s):
            self.rec.log("series/latency_ms", rr.Scalars(outcome.age_s * 1e3))
        if outcome.watchdog not in ("ok", "limited", "stopped"):
            self.rec.log("log", rr.TextLog(f"watchdog: {outcome.watchdog}", level="WARN"))

    def on_arm(self, now_s: float, state: ArmState, truth: HitboxArrays | None,
               separation_m: float) -> None:
        """Ground-truth people and the separation line from the arm to the nearest capsule."""
        rr = self.rr
        self._at(now_s)
        if truth is None or not len(truth):
            return
        self.rec.log("world/people/truth", self._capsules(truth, grey=True, alpha=90))
        if math.isfinite(separation_m):
            self.rec.log("series/separation_m", rr.Scalars(separation_m))
            seg = link_segments(self.robot, np.asarray(state.q))
            gap, _ = pair_geometry(seg, self.robot.radii, truth)
            i, j = np.unravel_index(int(np.argmin(gap)), gap.shape)
            a = seg[i].mean(axis=0)
            b = 0.5 * (truth.p0[j] + truth.p1[j])
            self.rec.log("world/separation", rr.LineStrips3D([[a, b]], radii=0.005,
                                                             colors=[(255, 0, 0)]))

    def _capsules(self, hb: HitboxArrays, grey: bool = False, alpha: int = 255,
                  labels: bool = False) -> Any:
        length, quat = capsule_pose(hb.p0, hb.p1)
        colours = ([(150, 150, 150, alpha)] * len(hb) if grey else
                   [(*REGION_COLOURS[BodyRegion(int(r))], alpha) for r in hb.region])
        return self.rr.Capsules3D(
            lengths=length, radii=hb.radius, translations=hb.p0, quaternions=quat,
            colors=colours, show_labels=labels,
            labels=[BodyRegion(int(r)).name.lower() for r in hb.region])

    def close(self) -> None:
        """Flush and close the recording (and stop a local server it started)."""
        for s in self._subs:
            with contextlib.suppress(Exception):  # already gone with the node's session
                s.close()
        self.rec.flush()
        self.rec.disconnect()
        if self._server is not None:
            _stop_group(self._server)


def _measured_only(hb: HitboxArrays) -> HitboxArrays:
    """Return the hitboxes whose keypoints were measured (``measured``), in order."""
    m = np.asarray(hb.measured, dtype=bool)
    return HitboxArrays(hb.p0[m], hb.p1[m], hb.radius[m], hb.region[m], hb.v0[m], hb.v1[m],
                        hb.speed_sigma[m], hb.measured[m], hb.track_id[m], hb.stamp_s)


def _overlay(keypoints_px: FloatArray) -> tuple[FloatArray, list[tuple[int, int, int]],
                                                list[FloatArray], list[tuple[int, int, int]]]:
    """Found keypoints and limb segments of each person (P, 18, 2) [px], in person colours."""
    pts: list[FloatArray] = []
    colours: list[tuple[int, int, int]] = []
    strips: list[FloatArray] = []
    strip_colours: list[tuple[int, int, int]] = []
    for p, person in enumerate(keypoints_px):
        colour = PERSON_COLOURS[p % len(PERSON_COLOURS)]
        found = np.all(np.isfinite(person), axis=1)
        pts.append(person[found])
        colours += [colour] * int(found.sum())
        for a, b in TREE_LIMBS:
            if found[a] and found[b]:
                strips.append(person[[a, b]])
                strip_colours.append(colour)
    return (np.concatenate(pts) if pts else np.zeros((0, 2)), colours, strips, strip_colours)


def _stop_group(proc: subprocess.Popen[bytes]) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGTERM)
    try:
        proc.wait(5.0)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(5.0)


def _serve_local(port: int) -> subprocess.Popen[bytes]:
    """Start rerun's gRPC server bound to 127.0.0.1 (``rr.serve_grpc`` binds every interface)."""
    beside = Path(sys.executable).with_name("rerun")  # the venv's, even when not on PATH
    exe = str(beside) if beside.is_file() else shutil.which("rerun")
    if exe is None:
        raise ConfigError("the 'rerun' executable (rerun-sdk) is not on PATH; use --rerun FILE")
    env = dict(os.environ, RERUN_ANALYTICS="0")
    # Its own process group: the `rerun` entry point is a wrapper around the real binary, and
    # stopping the group stops both.
    proc = subprocess.Popen([exe, "--serve-grpc", "--bind", "127.0.0.1", "--port", str(port),
                             "--hide-welcome-screen"], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 15.0
    while time.monotonic() < deadline:
        with socket.socket() as s, contextlib.suppress(OSError):
            s.connect(("127.0.0.1", port))
            return proc
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    _stop_group(proc)
    raise ConfigError(f"rerun's gRPC server did not come up on 127.0.0.1:{port}; is the port "
                      "free?")


def entity_rows(path: str | Path) -> dict[str, int]:
    """Rows per entity path of a saved recording (``rerun.chunk.RrdReader``; for tests/tools)."""
    import rerun.chunk as rc

    store = rc.RrdReader(str(path)).stream().collect()
    rows: dict[str, int] = {}
    for chunk in store.stream().to_chunks():
        rows[str(chunk.entity_path)] = rows.get(str(chunk.entity_path), 0) + int(chunk.num_rows)
    return rows


__all__ = ["PERSON_COLOURS", "RerunSink", "entity_rows"]
