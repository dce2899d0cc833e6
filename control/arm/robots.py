"""The built-in robot library: DH tables, limits and link radii of the arms the pipeline drives.

Every robot here is plain data (:class:`control.arm.robot.Robot`); kinematics, the MuJoCo model and
the controller's limits are all derived from it. Sources are cited per robot. No internet was
available when these tables were written: the values are those published in the cited documents
as remembered by the author, and every value that is not from a datasheet (accelerations where the
vendor publishes none, collision radii) is marked *approximate*. Treat the arms as faithful
kinematic models, not as certified replicas.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Literal, get_args

import numpy as np

from control.arm.robot import DHJoint, JointKind, Robot
from hri.core.errors import ConfigError, choices

RobotName = Literal["planar2r", "cartesian3p", "arm4", "panda", "ur5e", "iiwa14"]
ROBOT_NAMES: tuple[RobotName, ...] = get_args(RobotName)

PI = math.pi
DEG = PI / 180.0


def _translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def _joints(
    a: Sequence[float],
    alpha: Sequence[float],
    d: Sequence[float],
    theta: Sequence[float],
    kind: Sequence[JointKind],
    q_min: Sequence[float],
    q_max: Sequence[float],
    v_max: Sequence[float],
    a_max: Sequence[float],
    radius: Sequence[float],
) -> tuple[DHJoint, ...]:
    columns = (a, alpha, d, theta, kind, q_min, q_max, v_max, a_max, radius)
    n = len(a)
    if any(len(c) != n for c in columns):
        raise ConfigError("DH table columns have different lengths")
    return tuple(
        DHJoint(
            a=float(a[i]),
            alpha=float(alpha[i]),
            d=float(d[i]),
            theta=float(theta[i]),
            kind=kind[i],
            q_min=float(q_min[i]),
            q_max=float(q_max[i]),
            v_max=float(v_max[i]),
            a_max=float(a_max[i]),
            radius=float(radius[i]),
            name=f"joint{i + 1}",
        )
        for i in range(n)
    )


def planar2r() -> Robot:
    """Build the seed paper's 2R planar arm (§III, Fig. 2), l1 = l2 = 0.5 m, standard DH.

    Both axes are vertical, so the arm moves in a horizontal plane 0.5 m above the floor (a
    table-top mount); q = (θ1, θ2) are the seed's angles. Limits are representative (approximate),
    chosen so the seed's folding example θ2 = 170° is inside the range.
    """
    return Robot(
        name="planar2r",
        joints=_joints(
            a=(0.5, 0.5),
            alpha=(0.0, 0.0),
            d=(0.0, 0.0),
            theta=(0.0, 0.0),
            kind=("revolute", "revolute"),
            q_min=(-PI, -PI),
            q_max=(PI, PI),
            v_max=(2.0, 2.0),
            a_max=(10.0, 10.0),
            radius=(0.04, 0.04),
        ),
        convention="standard",
        T_world_base=_translation(0.0, 0.0, 0.5),
        source="seed paper 'Safe and Efficient Robot Control', 2R example (l1 = l2 = 0.5 m); "
        "limits approximate",
    )


def cartesian3p() -> Robot:
    """Build a 3-prismatic gantry (x, y, z slides) like the seed's Yamaha robot, standard DH.

    The base frame hangs 1 m above the floor with its z axis along world x, so q1 slides along
    world x, q2 along world y and q3 lowers the vertical quill (world −z); each slide is 0.8 m
    (z: 0.5 m) long. The 0.1 m DH offsets are the carriages, the 0.4 m one the quill. Speeds and
    accelerations are representative of small Cartesian robots (approximate, not a datasheet).
    """
    R_world_base = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    T_world_base = _translation(-0.5, -0.5, 1.0)
    T_world_base[:3, :3] = R_world_base
    return Robot(
        name="cartesian3p",
        joints=_joints(
            a=(0.0, 0.0, 0.0),
            alpha=(-PI / 2, PI / 2, 0.0),
            d=(0.1, 0.1, 0.4),
            theta=(0.0, PI / 2, 0.0),
            kind=("prismatic", "prismatic", "prismatic"),
            q_min=(0.0, 0.0, 0.0),
            q_max=(0.8, 0.8, 0.5),
            v_max=(1.0, 1.0, 0.5),
            a_max=(5.0, 5.0, 5.0),
            radius=(0.05, 0.05, 0.03),
        ),
        convention="standard",
        T_world_base=T_world_base,
        source="seed paper §IV (Yamaha Cartesian robot as the sequential-control example); "
        "geometry and limits representative (approximate)",
    )


def arm4() -> Robot:
    """Build a 4-DOF SCARA-like arm (RRPR), standard DH as in Spong's SCARA example.

    A 0.5 m column, 0.4 m and 0.3 m horizontal links, a vertical quill (prismatic, pointing down,
    0.25 m stroke) and a wrist roll with a 0.05 m flange. Dimensions and limits are representative
    of small SCARA robots (approximate, not a datasheet).
    """
    return Robot(
        name="arm4",
        joints=_joints(
            a=(0.4, 0.3, 0.0, 0.0),
            alpha=(0.0, PI, 0.0, 0.0),
            d=(0.5, 0.0, 0.1, 0.05),
            theta=(0.0, 0.0, 0.0, 0.0),
            kind=("revolute", "revolute", "prismatic", "revolute"),
            q_min=(-2.5, -2.5, 0.0, -PI),
            q_max=(2.5, 2.5, 0.25, PI),
            v_max=(3.0, 3.0, 1.0, 6.0),
            a_max=(15.0, 15.0, 5.0, 30.0),
            radius=(0.06, 0.05, 0.025, 0.03),
        ),
        convention="standard",
        source="SCARA RRPR standard DH structure (Spong, Hutchinson, Vidyasagar, 'Robot Modeling "
        "and Control', SCARA example); dimensions and limits approximate",
    )


def panda() -> Robot:
    """Build the Franka Emika Panda, 7 DOF, modified (Craig) DH, flange at d = 0.107 m.

    Table and limits from Franka Emika's documentation "Robot and interface specifications"
    (FCI docs: "Denavit–Hartenberg parameters" and "Limits for Panda"): joint position, velocity
    and acceleration limits are the per-joint datasheet values. Collision radii are approximate.
    """
    return Robot(
        name="panda",
        joints=_joints(
            # Modified DH: a/alpha of row i are a_{i-1}/alpha_{i-1}.
            a=(0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088),
            alpha=(0.0, -PI / 2, PI / 2, PI / 2, -PI / 2, PI / 2, PI / 2),
            d=(0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0),
            theta=(0.0,) * 7,
            kind=("revolute",) * 7,
            q_min=(-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973),
            q_max=(2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973),
            v_max=(2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100),
            a_max=(15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0),
            radius=(0.07, 0.07, 0.065, 0.065, 0.06, 0.06, 0.05),
        ),
        convention="modified",
        T_last_tool=_translation(0.0, 0.0, 0.107),
        source="Franka Emika, 'Robot and interface specifications' (Franka Control Interface "
        "documentation): modified DH table, flange d = 0.107 m, joint position/velocity/"
        "acceleration limits; collision radii approximate",
    )


def ur5e() -> Robot:
    """Build the Universal Robots UR5e, 6 DOF, standard DH.

    Table from Universal Robots' article "DH parameters for calculations of kinematics and
    dynamics" (UR5e row: d1 = 0.1625, a2 = −0.425, a3 = −0.3922, d4 = 0.1333, d5 = 0.0997,
    d6 = 0.0996 m). Limits from the UR5e technical specifications: ±360° on every joint and
    180°/s on every joint. UR publishes no joint acceleration limit; 15 rad/s² is an
    approximate, conservative value. Collision radii are approximate.
    """
    return Robot(
        name="ur5e",
        joints=_joints(
            a=(0.0, -0.425, -0.3922, 0.0, 0.0, 0.0),
            alpha=(PI / 2, 0.0, 0.0, PI / 2, -PI / 2, 0.0),
            d=(0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996),
            theta=(0.0,) * 6,
            kind=("revolute",) * 6,
            q_min=(-2 * PI,) * 6,
            q_max=(2 * PI,) * 6,
            v_max=(PI,) * 6,
            a_max=(15.0,) * 6,
            radius=(0.075, 0.065, 0.055, 0.045, 0.045, 0.04),
        ),
        convention="standard",
        source="Universal Robots, 'DH parameters for calculations of kinematics and dynamics' "
        "(UR5e); limits from the UR5e technical specifications; acceleration limit and "
        "collision radii approximate",
    )


def iiwa14() -> Robot:
    """Build the KUKA LBR iiwa 14 R820, 7 DOF, standard DH (d = 0.36, 0.42, 0.4, 0.126 m pattern).

    KUKA publishes dimensions, not a DH table: the offsets 0.36/0.42/0.40 m between the
    shoulder, elbow and wrist axes and 0.126 m from the wrist to the flange are from the
    "LBR iiwa 7 R800, LBR iiwa 14 R820 Specification" drawings, in the standard DH table used
    throughout the literature (alternating ±90° twists, zero link lengths). Position limits
    (±170°, ±120°, ±170°, ±120°, ±170°, ±120°, ±175°) and speed limits (85, 85, 100, 75, 130,
    135, 135 °/s) are from the same specification. KUKA publishes no acceleration limits; the
    values here are approximate. Collision radii are approximate.
    """
    return Robot(
        name="iiwa14",
        joints=_joints(
            a=(0.0,) * 7,
            alpha=(-PI / 2, PI / 2, PI / 2, -PI / 2, -PI / 2, PI / 2, 0.0),
            d=(0.36, 0.0, 0.42, 0.0, 0.4, 0.0, 0.126),
            theta=(0.0,) * 7,
            kind=("revolute",) * 7,
            q_min=tuple(-v * DEG for v in (170, 120, 170, 120, 170, 120, 175)),
            q_max=tuple(v * DEG for v in (170, 120, 170, 120, 170, 120, 175)),
            v_max=tuple(v * DEG for v in (85, 85, 100, 75, 130, 135, 135)),
            a_max=(10.0, 10.0, 10.0, 10.0, 15.0, 15.0, 15.0),
            radius=(0.08, 0.08, 0.07, 0.07, 0.065, 0.06, 0.05),
        ),
        convention="standard",
        source="KUKA, 'LBR iiwa 7 R800, LBR iiwa 14 R820 Specification': dimensions, position "
        "and speed limits; standard DH table from those dimensions; acceleration limits and "
        "collision radii approximate",
    )


_FACTORIES: dict[str, Callable[[], Robot]] = {
    "planar2r": planar2r,
    "cartesian3p": cartesian3p,
    "arm4": arm4,
    "panda": panda,
    "ur5e": ur5e,
    "iiwa14": iiwa14,
}


def get_robot(name: str) -> Robot:
    """Return a fresh copy of the built-in robot called ``name`` (one of :data:`ROBOT_NAMES`)."""
    factory = _FACTORIES.get(name)
    if factory is None:
        raise ConfigError(f"unknown robot {name!r}; valid robots: {choices(ROBOT_NAMES)}")
    return factory()
