"""MJCF scene generation: the MuJoCo arm built from the same DH table as the kinematics.

The model mirrors :mod:`control.arm.kinematics` factor by factor: body i sits at ``S_{i-1} · P_i``
relative to body i−1 (the world for i = 1: ``T_world_base · P_1``) and carries joint i on its local
z axis (hinge or slide), so MuJoCo's body frame is the kinematics' ``B_i``. Names in the model:

- bodies ``link0 .. link{n-1}``; joints ``joint1 .. joint{n}``;
- geoms ``link0 .. link{n-1}``: capsule of link i from the body origin to its segment end
  (a sphere when the segment is shorter than 1 µm), radius ``robot.radii[i]``;
- sites ``frame_0 .. frame_{n}`` at the DH frames and ``tool`` at the tool point;
- motors ``motor1 .. motor{n}``, gear 1, unlimited: the simulator realises commanded joint
  accelerations by inverse dynamics (see :class:`control.sim.Simulation`);
- mocap bodies and capsule geoms ``person0 .. person{k-1}``: kinematic stand-ins for people;
- geom ``floor`` (a plane at z = 0) when requested;
- whatever a :class:`SceneExtras` adds (a cell's table, free bodies, weld equalities), after the
  arm and the people so the arm's joints stay at qpos/qvel 0..n-1.

Collision filtering (contype/conaffinity bits): the arm collides with people and the floor but
not with itself (self-collision is the controller's business: its distance guard between
non-adjacent links); people collide only with the arm. The first link is excluded from the floor
because it stands on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from control.arm.kinematics import chain
from control.arm.robot import FloatArray, Robot
from hri.core.errors import ConfigError

ARM_BIT = 1
PERSON_BIT = 2
FLOOR_BIT = 4

# Where unused people capsules wait: far below the floor, out of everybody's way.
PARKED_Z = -100.0
MIN_SEGMENT = 1e-6


@dataclass(frozen=True)
class SceneExtras:
    """MJCF elements appended to the generated scene, one element per string.

    worldbody: children of ``<worldbody>`` (geoms, bodies — a free body needs its own
    ``<freejoint>``); equality: children of ``<equality>`` (e.g. inactive welds a cell switches
    on and off through :meth:`control.sim.Simulation.set_weld`); top_level: elements placed
    before ``<worldbody>`` (``<asset>``, ``<visual>``: textures and materials of a rendered
    cell); materials: a ``top_level`` material for the generated geoms, keyed ``"floor"``,
    ``"link"`` (every link) or ``"person"`` (every person capsule). Names must not clash with
    the generated ones (module docstring).
    """

    worldbody: tuple[str, ...] = ()
    equality: tuple[str, ...] = ()
    top_level: tuple[str, ...] = ()
    materials: tuple[tuple[str, str], ...] = ()


def _num(x: float) -> str:
    # repr keeps all 17 significant digits, so the compiled model matches FK to rounding error.
    return repr(float(x))


def _vec(v: FloatArray) -> str:
    return " ".join(_num(x) for x in v)


def _pose_attrs(T: FloatArray) -> str:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(T[:3, :3]).reshape(9))
    return f'pos="{_vec(T[:3, 3])}" quat="{_vec(quat)}"'


def build_mjcf(
    robot: Robot,
    *,
    people_capsules: int = 0,
    floor: bool = True,
    timestep: float = 2.5e-4,
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81),
    density: float = 1000.0,
    extras: SceneExtras | None = None,
) -> str:
    """Return the MJCF text of a scene with ``robot`` and ``people_capsules`` mocap capsules.

    timestep: physics step [s]; gravity: [m/s²] in the world; density: of the link capsules
    [kg/m³], from which MuJoCo derives link masses and inertias. Names: module docstring.
    Integrator: semi-implicit Euler (the Simulation's acceleration schedule relies on it).
    extras: further MJCF elements for the world body and the equality section.
    """
    if people_capsules < 0:
        raise ConfigError(f"people_capsules must be >= 0, got {people_capsules}")
    if not (timestep > 0.0 and math.isfinite(timestep)):
        raise ConfigError(f"timestep must be a positive number of seconds, got {timestep}")
    if not density > 0.0:
        raise ConfigError(f"density must be positive, got {density}")
    for j in robot.joints:
        if j.radius <= 0.0:
            raise ConfigError(
                f"robot {robot.name!r}: joint {j.name!r} has link radius {j.radius}; the MuJoCo "
                "model needs a positive radius for every link"
            )
    c = chain(robot)
    n = robot.dof
    mats = dict(extras.materials) if extras is not None else {}
    unknown = sorted(set(mats) - {"floor", "link", "person"})
    if unknown:
        raise ConfigError(f"scene materials for {unknown}; accepted keys: 'floor', 'link', "
                          "'person'")
    # A material replaces the colour (its texture is then not tinted, a person not see-through).
    mat = {k: f' material="{v}"' for k, v in mats.items()}
    rgba = {k: "" if k in mat else f' rgba="{v}"' for k, v in (
        ("floor", "0.8 0.8 0.8 1"), ("link", "0.9 0.5 0.1 1"), ("person", "0.2 0.4 0.9 0.6"))}
    lines: list[str] = [
        f'<mujoco model="{robot.name}">',
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{_num(timestep)}" gravity="{_vec(np.array(gravity))}" '
        'integrator="Euler"/>',
        *("  " + e for e in (extras.top_level if extras is not None else ())),
        "  <worldbody>",
        '    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>',
    ]
    if floor:
        lines.append(
            f'    <geom name="floor" type="plane" size="5 5 0.1" contype="{FLOOR_BIT}" '
            f'conaffinity="{ARM_BIT}"{rgba["floor"]}{mat.get("floor", "")}/>'
        )
    lines.append(f'    <site name="frame_0" {_pose_attrs(c.T_world_base)} size="0.01"/>')
    indent = "    "
    for i, j in enumerate(robot.joints):
        T_parent_body = (c.T_world_base if i == 0 else c.S[i - 1]) @ c.P[i]
        lines.append(f'{indent}<body name="link{i}" {_pose_attrs(T_parent_body)}>')
        inner = indent + "  "
        jtype = "hinge" if j.kind == "revolute" else "slide"
        lines.append(
            f'{inner}<joint name="joint{i + 1}" type="{jtype}" axis="0 0 1" pos="0 0 0" '
            f'limited="false" range="{_num(j.q_min)} {_num(j.q_max)}"/>'
        )
        end = c.e_body[i]
        collide = f'contype="{ARM_BIT}" conaffinity="{PERSON_BIT | FLOOR_BIT}"'
        if float(np.linalg.norm(end)) < MIN_SEGMENT:
            lines.append(
                f'{inner}<geom name="link{i}" type="sphere" size="{_num(j.radius)}" '
                f'density="{_num(density)}" {collide}{rgba["link"]}{mat.get("link", "")}/>'
            )
        else:
            lines.append(
                f'{inner}<geom name="link{i}" type="capsule" fromto="0 0 0 {_vec(end)}" '
                f'size="{_num(j.radius)}" density="{_num(density)}" {collide} '
                f'{rgba["link"]}{mat.get("link", "")}/>'
            )
        lines.append(f'{inner}<site name="frame_{i + 1}" {_pose_attrs(c.S[i])} size="0.01"/>')
        if i == n - 1:
            lines.append(
                f'{inner}<site name="tool" {_pose_attrs(c.S[i] @ c.T_last_tool)} size="0.012"/>'
            )
        indent = inner
    for i in reversed(range(n)):
        lines.append("    " + "  " * i + "</body>")
    for k in range(people_capsules):
        lines.append(
            f'    <body name="person{k}" mocap="true" pos="0 0 {_num(PARKED_Z - k)}">'
            f'<geom name="person{k}" type="capsule" size="0.1 0.1" contype="{PERSON_BIT}" '
            f'conaffinity="{ARM_BIT}"{rgba["person"]}{mat.get("person", "")}/></body>'
        )
    if extras is not None:
        lines.extend("    " + e for e in extras.worldbody)
    lines.append("  </worldbody>")
    if floor:
        lines.append('  <contact><exclude body1="world" body2="link0"/></contact>')
    if extras is not None and extras.equality:
        lines.append("  <equality>")
        lines.extend("    " + e for e in extras.equality)
        lines.append("  </equality>")
    lines.append("  <actuator>")
    for i in range(n):
        lines.append(f'    <motor name="motor{i + 1}" joint="joint{i + 1}" gear="1"/>')
    lines.append("  </actuator>")
    lines.append("</mujoco>")
    return "\n".join(lines) + "\n"
