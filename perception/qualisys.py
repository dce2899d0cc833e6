"""Qualisys `.qca.txt` calibration import (QTM's XML export, as Pose2Sim's demos ship it).

A QCA file gives, per camera: intrinsics in QTM sensor units (1/64 px; the coefficients are
converted the way Pose2Sim converts them, so the result equals Pose2Sim's own TOML of the same
cameras), the video field of view within the sensor (`fov_video`, whose offset moves the
principal point), and the camera's pose in the world (`transform`: the position of its centre
in millimetres and a rotation whose `r_ij`, read row by row, map world axes to QTM's camera
axes). QTM's camera frame looks along −z with y up; the optical frame of
`perception.calibration` looks along +z with y down, a half-turn about x apart.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from hri.core.errors import InputDataError
from perception.calibration import CameraModel, FloatArray, Rig

SENSOR_UNITS_PER_PX = 64.0
"""QTM stores focal lengths, principal point (and Pose2Sim reads the distortion) ×64."""
_QTM_TO_OPTICAL = np.diag([1.0, -1.0, -1.0])  # rotation by π about x


def _number(elem: ET.Element, key: str, where: str) -> float:
    text = elem.get(key)
    if text is None:
        raise InputDataError(f"{where}: <{elem.tag}> has no attribute {key!r}")
    try:
        value = float(text)
    except ValueError:
        raise InputDataError(f"{where}: <{elem.tag} {key}={text!r}> is not a number") from None
    if not math.isfinite(value):
        raise InputDataError(f"{where}: <{elem.tag} {key}={text!r}> is not finite")
    return value


def _child(camera: ET.Element, tag: str, where: str) -> ET.Element:
    elem = camera.find(tag)
    if elem is None:
        raise InputDataError(f"{where}: no <{tag}>; a QCA camera needs <fov_video>, "
                             "<transform> and <intrinsic>")
    return elem


def _video_scale(camera: ET.Element, where: str) -> float:
    """Ratio of the exported video's resolution to the 1080-line sensor mode (1 if unsaid)."""
    res = camera.get("video_resolution")
    if res is None or res in ("N/A", ""):
        return 1.0
    try:
        lines = int(res.rstrip("pP"))
    except ValueError:
        raise InputDataError(f"{where}: video_resolution {res!r}; accepted: e.g. '1080p', "
                             "'720p', '540p' or 'N/A'") from None
    return lines / 1080.0


def qualisys_camera(camera: ET.Element, where: str) -> CameraModel:
    """Convert one <camera> element to a CameraModel (world→camera, metres, OpenCV pixels)."""
    name = camera.get("serial")
    if not name:
        raise InputDataError(f"{where}: a <camera> has no serial (the camera's name)")
    where = f"{where} camera {name!r}"
    fov = _child(camera, "fov_video", where)
    left, top = _number(fov, "left", where), _number(fov, "top", where)
    right, bottom = _number(fov, "right", where), _number(fov, "bottom", where)
    scale = _video_scale(camera, where)
    width, height = (right - left + 1.0) * scale, (bottom - top + 1.0) * scale
    if width != int(width) or height != int(height) or width <= 0 or height <= 0:
        raise InputDataError(f"{where}: video field of view {width}x{height} px; accepted: "
                             "positive whole pixels")
    intr = _child(camera, "intrinsic", where)
    s = SENSOR_UNITS_PER_PX

    def px(key: str) -> float:
        return _number(intr, key, where) / s

    fx, fy = px("focalLengthU") * scale, px("focalLengthV") * scale
    cx = (px("centerPointU") - left) * scale
    cy = (px("centerPointV") - top) * scale
    skew = px("skew") * scale
    K = np.array([[fx, skew, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
    # Pose2Sim divides the distortion coefficients by 64 as well; kept, so that both agree.
    dist = np.array([px("radialDistortion1"), px("radialDistortion2"),
                     px("tangentalDistortion1"), px("tangentalDistortion2")])
    tf = _child(camera, "transform", where)
    R_qtm_world = np.array([[_number(tf, f"r{i}{j}", where) for j in (1, 2, 3)]
                            for i in (1, 2, 3)])
    p_world = np.array([_number(tf, k, where) for k in ("x", "y", "z")]) / 1000.0  # mm → m
    R_optical_world: FloatArray = _QTM_TO_OPTICAL @ R_qtm_world
    t = -R_optical_world @ p_world  # p_camera = R p_world + t is 0 at the centre
    return CameraModel(name=name, K=K, dist=dist, R=R_optical_world, t=t,
                       image_size=(int(width), int(height)))


def load_qualisys_qca(path: str | Path) -> Rig:
    """Load every active camera of a Qualisys QCA calibration (`Calib.qca.txt`)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise InputDataError(f"cannot read Qualisys calibration {path}: {exc}") from exc
    if root.tag != "calibration":
        raise InputDataError(f"{path}: top element <{root.tag}>; a Qualisys QCA file has "
                             "<calibration><cameras><camera ...>")
    cameras = [qualisys_camera(c, str(path)) for c in root.findall("cameras/camera")
               if c.get("active", "1") != "0"]
    if not cameras:
        raise InputDataError(f"{path}: no active <camera> under <cameras>")
    return Rig(tuple(cameras), str(path))
