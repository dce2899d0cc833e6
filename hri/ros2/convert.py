"""hri's messages as ROS 2 messages and back: the bridge's pure translation, one function each.

Out: the speed override (``std_msgs/msg/Float64``, 0–1: the command's time scale, 0 when it
brakes or none is fresh), the per-link speed limits (``std_msgs/msg/Float64MultiArray`` [m/s],
one per link, labelled ``links``), the hitboxes (``visualization_msgs/msg/MarkerArray``: a
cylinder and two end spheres per capsule, one sphere where the capsule has no length, coloured
by body region, after a DELETEALL so markers of a previous frame never linger), and a person's
keypoints (``geometry_msgs/msg/PoseArray``: the valid ones of the 18, in `KEYPOINT_NAMES` order,
identity orientation). A keypoint that is not valid is left out rather than sent as NaN: a ROS
consumer computing distances must never meet a NaN (it compares as "far"), and RViz refuses a
PoseArray holding one; the hitboxes still cover that part of the person.

In: ``sensor_msgs/msg/JointState`` becomes an `ArmState` through `JointMap`, which picks the
cell's joints by name; a message that lacks one of them, or its velocity, is refused.

Stamps: hri's are play time [s]; ROS stamps are wall-clock time. `RosClock` turns one into the
other at the moment of conversion (wall now − age in play time), so no clock is read here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import (
    ArmState,
    BodyRegion,
    HitboxSet,
    Skeleton3D,
    SpeedCommand,
)
from hri.viz.shapes import REGION_COLOURS, capsule_pose

FloatArray = NDArray[np.float64]
Value = dict[str, Any]

MARKER_SPHERE = 2
MARKER_CYLINDER = 3
MARKER_ADD = 0
MARKER_DELETEALL = 3
"""``visualization_msgs/msg/Marker`` type and action constants used here."""
MIN_LENGTH_M = 1e-6
"""A capsule shorter than this is drawn as one sphere."""


JointStateFault = Literal["length_mismatch", "no_velocity", "missing_joint", "not_finite"]


class JointStateError(InputDataError):
    """A JointState cannot be the cell's arm state; ``reason`` names the kind of fault."""

    def __init__(self, text: str, reason: JointStateFault) -> None:
        super().__init__(text)
        self.reason: JointStateFault = reason


@dataclass(frozen=True)
class RosClock:
    """Play time ↔ ROS time at one instant: the wall clock read ``wall_ns`` at ``play_s`` [s].

    wall_ns: nanoseconds since the UNIX epoch (integer: a float in seconds has only ~0.2 µs
    resolution today).
    """

    play_s: float
    wall_ns: int

    def stamp(self, t_play_s: float) -> Value:
        """Return the ``builtin_interfaces/msg/Time`` of play time ``t_play_s``."""
        return ros_time(self.wall_ns - round((self.play_s - t_play_s) * 1e9))


def ros_time(t_ns: int) -> Value:
    """Return the ``builtin_interfaces/msg/Time`` of ``t_ns`` nanoseconds since the epoch."""
    if t_ns < 0:
        raise ConfigError(f"time {t_ns} ns is before the epoch; ROS time stamps are >= 0")
    return {"sec": t_ns // 1_000_000_000, "nanosec": t_ns % 1_000_000_000}


def header(stamp: Value, frame_id: str) -> Value:
    """``std_msgs/msg/Header``."""
    return {"stamp": stamp, "frame_id": frame_id}


def speed_override(cmd: SpeedCommand | None) -> Value:
    """Float64 in [0, 1]: the time scale, 0 when braking or without a fresh command."""
    scale = 0.0 if cmd is None or cmd.brake else float(cmd.time_scale)
    return {"data": scale}


def link_limits(cmd: SpeedCommand | None, n_links: int) -> Value:
    """Float64MultiArray of the per-link allowed speeds [m/s]; zeros without a fresh command."""
    speed = (np.zeros(n_links) if cmd is None or cmd.brake
             else np.asarray(cmd.link_speed, dtype=np.float64))
    n = len(speed)
    return {"layout": {"dim": [{"label": "links", "size": n, "stride": n}], "data_offset": 0},
            "data": speed}


def _point(p: FloatArray) -> Value:
    return {"x": float(p[0]), "y": float(p[1]), "z": float(p[2])}


def _marker(hdr: Value, ns: str, marker_id: int, kind: int, position: FloatArray,
            quat: FloatArray, scale: tuple[float, float, float], rgba: Value,
            lifetime: Value) -> Value:
    return {
        "header": hdr, "ns": ns, "id": marker_id, "type": kind, "action": MARKER_ADD,
        "pose": {"position": _point(position),
                 "orientation": {"x": float(quat[0]), "y": float(quat[1]),
                                 "z": float(quat[2]), "w": float(quat[3])}},
        "scale": {"x": scale[0], "y": scale[1], "z": scale[2]}, "color": rgba,
        "lifetime": lifetime, "frame_locked": False, "points": [], "colors": [],
        "texture_resource": "",
        "texture": {"header": header({"sec": 0, "nanosec": 0}, ""), "format": "", "data": []},
        "uv_coordinates": [], "text": "", "mesh_resource": "",
        "mesh_file": {"filename": "", "data": []}, "mesh_use_embedded_materials": False,
    }


def _rgba(region: BodyRegion, alpha: float) -> Value:
    r, g, b = REGION_COLOURS[region]
    return {"r": r / 255.0, "g": g / 255.0, "b": b / 255.0, "a": alpha}


def hitbox_markers(hb: HitboxSet, clock: RosClock, lifetime_s: float,
                   alpha: float = 0.6) -> Value:
    """MarkerArray of ``hb``: DELETEALL, then per capsule a cylinder and two end spheres.

    Marker namespaces are the region names (``head``, ``hand``…), so a viewer can hide
    regions; markers expire after ``lifetime_s`` [s] should the bridge stop.
    """
    hdr = header(clock.stamp(hb.stamp_s), hb.frame_id)
    sec = math.floor(lifetime_s)
    lifetime = {"sec": sec, "nanosec": min(round((lifetime_s - sec) * 1e9), 999_999_999)}
    identity = np.array([0.0, 0.0, 0.0, 1.0])
    clear = _marker(hdr, "", 0, MARKER_SPHERE, np.zeros(3), identity, (1.0, 1.0, 1.0),
                    {"r": 0.0, "g": 0.0, "b": 0.0, "a": 0.0}, lifetime)
    clear["action"] = MARKER_DELETEALL
    markers = [clear]
    if hb.hitboxes:
        p0 = np.stack([h.p0 for h in hb.hitboxes])
        p1 = np.stack([h.p1 for h in hb.hitboxes])
        length, quat = capsule_pose(p0, p1)
    next_id = 0
    for i, h in enumerate(hb.hitboxes):
        ns = h.region.name.lower()
        rgba = _rgba(h.region, alpha)
        d = 2.0 * h.radius
        ends = (h.p0, h.p1) if length[i] >= MIN_LENGTH_M else (h.p0,)
        if length[i] >= MIN_LENGTH_M:
            markers.append(_marker(hdr, ns, next_id, MARKER_CYLINDER, 0.5 * (h.p0 + h.p1),
                                   quat[i], (d, d, float(length[i])), rgba, lifetime))
            next_id += 1
        for p in ends:
            markers.append(_marker(hdr, ns, next_id, MARKER_SPHERE, p, identity, (d, d, d),
                                   rgba, lifetime))
            next_id += 1
    return {"markers": markers}


def person_poses(person: Skeleton3D, clock: RosClock) -> Value:
    """PoseArray of one person: the valid keypoints, in COCO-18 (`KEYPOINT_NAMES`) order."""
    poses = [{"position": _point(p), "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}
             for p in person.keypoints[person.valid]]
    return {"header": header(clock.stamp(person.stamp_s), person.frame_id), "poses": poses}


@dataclass(frozen=True)
class JointMap:
    """The cell's joints (hri's order) by their ROS names: picks them out of a JointState."""

    names: tuple[str, ...]

    def __post_init__(self) -> None:
        if not self.names or len(set(self.names)) != len(self.names) or not all(
                isinstance(n, str) and n for n in self.names):
            raise ConfigError(f"joint names {list(self.names)} must be distinct non-empty "
                              "strings, one per joint of the robot in its order")

    def arm_state(self, msg: Mapping[str, Any], stamp_s: float) -> ArmState:
        """ArmState (q, qd of the cell's joints) stamped ``stamp_s`` [s, play time].

        The JointState may list more joints, in any order; each of ours must be there with a
        finite position and velocity (the controller needs both).
        """
        names = list(msg["name"])
        pos = np.asarray(msg["position"], dtype=np.float64)
        vel = np.asarray(msg["velocity"], dtype=np.float64)
        if len(pos) != len(names):
            raise JointStateError(f"JointState has {len(names)} names but {len(pos)} positions",
                                  "length_mismatch")
        if len(vel) != len(names):
            raise JointStateError(f"JointState has {len(names)} names but {len(vel)} "
                                  "velocities; the arm state needs every joint's velocity",
                                  "no_velocity")
        index = {n: i for i, n in enumerate(names)}
        missing = [n for n in self.names if n not in index]
        if missing:
            raise JointStateError(f"JointState lacks joints {missing}; it has {names}",
                                  "missing_joint")
        pick = [index[n] for n in self.names]
        q, qd = pos[pick], vel[pick]
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            raise JointStateError("JointState has a NaN or infinite position or velocity for "
                                  f"one of {list(self.names)}", "not_finite")
        return ArmState(stamp_s=max(stamp_s, 0.0), q=q, qd=qd)


__all__ = ["JointMap", "JointStateError", "RosClock", "header", "hitbox_markers",
           "link_limits", "person_poses", "ros_time", "speed_override"]
