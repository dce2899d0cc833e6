"""The shared scene of a run: where the arm stands and the recorded person as ground-truth capsules.

The person the simulator holds is the recording's *reference* skeleton (Pose2Sim's own 4-view
reconstruction), turned into the same body-region capsules the safety model uses but without
perception's uncertainty. The controller never sees these: it sees only perception's output,
so MuJoCo's contacts with them are an independent oracle for violations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxArrays, HitboxModel
from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES, Skeleton3D
from hri.pipeline.config import RobotConfig
from perception.recording import TRC_TO_COCO18, Recording

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ReferencePerson:
    """The recorded person in COCO-18 order: keypoints (F, 18, 3) [m, world], valid (18,)."""

    keypoints: FloatArray
    valid: NDArray[np.bool_]
    fps: float
    frame_offset: int = 0
    """Video frame i shows row i + this (`RecordingInfo.reference_frame_offset`)."""

    @property
    def n_frames(self) -> int:
        """Number of recorded frames."""
        return int(self.keypoints.shape[0])

    def skeleton(self, frame_index: int, stamp_s: float, velocity_sign: float = 1.0
                 ) -> Skeleton3D:
        """Return the person video frame ``frame_index`` shows, as a certain skeleton.

        The covariance is tiny; the row is ``frame_index + frame_offset``. velocity_sign: −1
        when the source plays the recording backwards (bounce loop).
        """
        i = int(np.clip(frame_index + self.frame_offset, 0, self.n_frames - 1))
        j = min(i + 1, self.n_frames - 1)
        k = max(j - 1, 0)
        vel = (self.keypoints[j] - self.keypoints[k]) * self.fps * velocity_sign
        vel = np.where(self.valid[:, None], vel, 0.0)
        kp = np.where(self.valid[:, None], self.keypoints[i], 0.0)
        return Skeleton3D(track_id=0, stamp_s=stamp_s, frame_index=i, keypoints=kp,
                          covariance=np.tile(np.eye(3) * 1e-8, (18, 1, 1)), velocity=vel,
                          confidence=self.valid.astype(np.float64), valid=self.valid)

    def mean_hip(self) -> FloatArray:
        """Mean position (3,) of the hips over the recording [m, world]."""
        hips = self.keypoints[:, [KEYPOINT_NAMES.index("r_hip"), KEYPOINT_NAMES.index("l_hip")]]
        return np.asarray(hips.reshape(-1, 3).mean(axis=0))


def reference_person(recording: Recording) -> ReferencePerson:
    """Read the recording's reference skeleton into COCO-18 order (InputDataError if none)."""
    names, positions = recording.reference_world()
    kp = np.zeros((positions.shape[0], 18, 3))
    valid = np.zeros(18, dtype=bool)
    for trc_name, coco in TRC_TO_COCO18.items():
        if trc_name in names:
            j = KEYPOINT_NAMES.index(coco)
            kp[:, j] = positions[:, names.index(trc_name)]
            valid[j] = True
    if not valid.any() or not np.all(np.isfinite(kp)):
        raise InputDataError(f"recording {recording.info.name!r}: the reference skeleton has no "
                             "finite COCO-18 markers")
    return ReferencePerson(keypoints=kp, valid=valid, fps=recording.info.fps,
                           frame_offset=recording.info.reference_frame_offset)


# Ground-truth capsules: body sizes only, no perception uncertainty to cover.
_TRUTH_MODEL = HitboxModel(k_sigma=1e-3, velocity_sigma=0.0)


def truth_capsules(person: ReferencePerson, frame_index: int, stamp_s: float,
                   velocity_sign: float = 1.0) -> HitboxArrays:
    """Return the person's body-region capsules at one recorded frame (20 capsules)."""
    return _TRUTH_MODEL.from_skeleton(person.skeleton(frame_index, stamp_s, velocity_sign))


def T_yaw(x: float, y: float, z: float, yaw: float) -> FloatArray:
    """Pose (4, 4) turned yaw [rad] about z and placed at (x, y, z) [m]."""
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:3, 3] = (x, y, z)
    return T


def place_robot(cfg: RobotConfig, person: ReferencePerson | None) -> Robot:
    """Return the configured robot with its base placed in the world (``RobotConfig.placement``).

    ``beside-person``: base on the floor (z = 0) at the mean hip position plus ``offset_m``
    (world axes), its x axis facing the person.
    """
    robot = get_robot(cfg.name)
    if cfg.placement == "fixed" or person is None:
        x, y, z = cfg.base_xyz
        return replace(robot, T_world_base=T_yaw(x, y, z, math.radians(cfg.base_yaw_deg)))
    hip = person.mean_hip()
    base = np.array([hip[0] + cfg.offset_m[0], hip[1] + cfg.offset_m[1], cfg.offset_m[2]])
    yaw = math.atan2(hip[1] - base[1], hip[0] - base[0])
    return replace(robot, T_world_base=T_yaw(float(base[0]), float(base[1]), float(base[2]),
                                             yaw))
