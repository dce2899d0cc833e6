"""2D pose estimation: the OpenPose-style network (backends, PAF grouping) and MoveNet crops."""

from __future__ import annotations

from perception.pose.backend import OnnxBackend, PoseBackend, TorchBackend, make_backend
from perception.pose.decode import DecodeParams, decode
from perception.pose.estimator import InputSize, PoseEstimator
from perception.pose.movenet import CropParams, KeypointNet, TopDownEstimator, make_keypoint_net
from perception.pose.skeleton import LIMBS, CocoPart
from perception.pose.types import Detections2D, Pose2D, PoseTiming

__all__ = [
    "LIMBS",
    "CocoPart",
    "CropParams",
    "DecodeParams",
    "Detections2D",
    "InputSize",
    "KeypointNet",
    "OnnxBackend",
    "Pose2D",
    "PoseBackend",
    "PoseEstimator",
    "PoseTiming",
    "TopDownEstimator",
    "TorchBackend",
    "decode",
    "make_backend",
    "make_keypoint_net",
]
