"""MuJoCo simulation of the arm and of people stand-ins: MJCF generation and the plant wrapper."""

from __future__ import annotations

import os

# MuJoCo picks its OpenGL platform when it is first imported (here, for the whole project):
# headless EGL unless the caller chose one (rendering only: `Simulation.render`).
os.environ.setdefault("MUJOCO_GL", "egl")

from control.sim.mjcf import SceneExtras, build_mjcf
from control.sim.simulation import ArmMotion, Contact, ContactOther, Simulation

__all__ = ["ArmMotion", "Contact", "ContactOther", "SceneExtras", "Simulation", "build_mjcf"]
