"""The simulated plant: sole owner of MuJoCo's model and data, stepped one control period at a time.

The controller commands joint accelerations once per control period T; :meth:`Simulation.step`
realises them by computed torque. In each physics step of length h, after MuJoCo has computed
the state-dependent terms (``mj_step1``), the motors get ``tau = M(q)·a + c(q, qd) − passive``
(gravity and Coriolis in ``c``), so in free motion the arm does exactly what the controller's
model assumes. Why not a PD or velocity servo: their tracking lag would make the plant differ
from the controller's exact-integration model, and the safety argument is made on that model.
Why not inverse dynamics including contact forces (``mj_inverse``): a real arm's motors do not
know the contact force either — a person capsule pushes the arm back (and the immovable mocap
capsule would otherwise demand unbounded torques).

Why a ramp rather than a constant acceleration inside the period: MuJoCo's semi-implicit Euler
integrates positions with the already-updated velocity, so a constant acceleration a over N
physics steps overshoots the exact ``q + qd·T + a·T²/2`` by ``a·T·h/2``. Scaling the acceleration
of physics step j (0-based, weight w = N − j on the final position) by
``1 − 6 (w − (N+1)/2)/(N² − 1)`` keeps the sum (velocity) and moves the weighted sum (position)
to the exact value, so at every control-period boundary q and qd equal the exact
constant-acceleration solution (to rounding error, when nothing is in contact). That needs N ≥ 2.

A cell with more than the arm (the blocks world's table, free-jointed blocks and suction welds)
passes its MJCF additions as :class:`control.sim.mjcf.SceneExtras` and reads and switches them
through the generic accessors here (:meth:`Simulation.body_pose`,
:meth:`Simulation.free_body_velocity`, :meth:`Simulation.set_weld`), so this class stays the
only owner of ``MjModel``/``MjData``. Such a cell may choose ``arm_motion="prescribed"``: every
physics step the arm's joints are then set to the exact constant-acceleration solution of the
commanded ``qdd`` (computed torque is still applied, so the constraint solve that moves welded
bodies sees a consistent arm), which realises the controller's model whatever a carried body
weighs; one physics step per control period is then enough.

People are kinematic mocap capsules: they are placed, not simulated, and contacts between them
and the arm are reported by :meth:`Simulation.contacts` with the relative speed at the contact
point — the independent oracle for a safety violation. No controller logic lives here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import TracebackType
from typing import Literal

import mujoco
import numpy as np
from numpy.typing import NDArray

from control.arm.robot import FloatArray, Robot
from control.sim.mjcf import PARKED_Z, SceneExtras, build_mjcf
from hri.core.errors import ConfigError, InputDataError, SimulationError

ContactOther = Literal["person", "floor"]
ArmMotion = Literal["computed_torque", "prescribed"]
ARM_MOTIONS: tuple[ArmMotion, ...] = ("computed_torque", "prescribed")

_WARNING_NAMES = {
    int(getattr(mujoco.mjtWarning, name)): name
    for name in dir(mujoco.mjtWarning)
    if name.startswith("mjWARN_")
}


@dataclass(frozen=True)
class Contact:
    """One contact between an arm link and a person capsule or the floor.

    link: arm link index 0..dof-1 (as in ``link_segments``); other: what it touches;
    other_index: the person capsule index (0 for the floor); p_world: (3,) contact point [m];
    normal_world: (3,) unit normal pointing from the arm to the other geom; distance: signed
    distance [m], negative when penetrating; v_rel_world: (3,) velocity of the arm point minus
    that of the other [m/s]; relative_speed: |v_rel| [m/s]; approach_speed: v_rel · normal
    [m/s], positive when the arm moves into the other.
    """

    link: int
    other: ContactOther
    other_index: int
    p_world: FloatArray
    normal_world: FloatArray
    distance: float
    v_rel_world: FloatArray
    relative_speed: float
    approach_speed: float


def substeps_per_period(control_period: float, timestep: float, *, min_substeps: int = 2) -> int:
    """Return how many physics steps make one control period; refuse a fractional ratio.

    min_substeps: the fewest physics steps per period accepted (2 for the computed-torque
    schedule, 1 for a prescribed arm).
    """
    if not (timestep > 0.0 and math.isfinite(timestep)):
        raise ConfigError(f"physics timestep must be a positive number of seconds, got {timestep}")
    if not (control_period > 0.0 and math.isfinite(control_period)):
        raise ConfigError(
            f"control period must be a positive number of seconds, got {control_period}"
        )
    n = round(control_period / timestep)
    if n < 1 or abs(n * timestep - control_period) > 1e-9 * control_period:
        raise ConfigError(
            f"control period {control_period} s is not a whole multiple of the physics timestep "
            f"{timestep} s (ratio {control_period / timestep:.6g}); choose a period that is "
            f"k times the timestep for an integer k >= {min_substeps}"
        )
    if n < min_substeps:
        raise ConfigError(
            f"control period {control_period} s equals the physics timestep {timestep} s; "
            "exact acceleration realisation needs k >= 2 physics steps per period"
        )
    return n


def acceleration_schedule(n_substeps: int) -> FloatArray:
    """Return the per-physics-step scale of the commanded acceleration, shape (n_substeps,).

    The weights sum to N and their position-weighted sum Σ (N−j)·w_j equals N²/2, which makes
    semi-implicit Euler land on the exact constant-acceleration state (module docstring).
    """
    if n_substeps < 2:
        raise ConfigError(f"the schedule needs at least 2 physics steps, got {n_substeps}")
    n = n_substeps
    w_pos = n - np.arange(n, dtype=np.float64)
    scale: FloatArray = 1.0 - 6.0 * (w_pos - (n + 1) / 2.0) / (n * n - 1.0)
    return scale


class Simulation:
    """A MuJoCo arm (plus mocap people capsules) stepped one control period at a time.

    robot: the arm; people_capsules: how many person capsules the scene holds; timestep: physics
    step h [s]; control_period: T [s], a whole multiple (≥ 2) of h; floor: add the floor plane.
    extras: further MJCF bodies and equalities (a cell's table, free bodies, welds);
    arm_motion: ``"computed_torque"`` (default) or ``"prescribed"`` (module docstring; then
    T may equal h). Use as a context manager or call :meth:`close`; the state starts at
    q = 0, qd = 0 and every extra body where its MJCF puts it.
    """

    def __init__(
        self,
        robot: Robot,
        *,
        people_capsules: int = 0,
        timestep: float = 2.5e-4,
        control_period: float = 1e-3,
        floor: bool = True,
        extras: SceneExtras | None = None,
        arm_motion: ArmMotion = "computed_torque",
    ) -> None:
        if arm_motion not in ARM_MOTIONS:
            raise ConfigError(
                f"arm_motion must be one of {', '.join(ARM_MOTIONS)}, got {arm_motion!r}"
            )
        self.robot = robot
        self.arm_motion: ArmMotion = arm_motion
        self.timestep = float(timestep)
        self.control_period = float(control_period)
        self.n_substeps = substeps_per_period(
            self.control_period,
            self.timestep,
            min_substeps=2 if arm_motion == "computed_torque" else 1,
        )
        self._schedule = (
            acceleration_schedule(self.n_substeps)
            if arm_motion == "computed_torque"
            else np.ones(self.n_substeps)
        )
        self.people_capacity = int(people_capsules)
        self.xml = build_mjcf(
            robot,
            people_capsules=self.people_capacity,
            floor=floor,
            timestep=self.timestep,
            extras=extras,
        )
        try:
            model = mujoco.MjModel.from_xml_string(self.xml)
        except ValueError as e:
            raise ConfigError(f"the scene (with its extras) does not compile: {e}") from e
        self._model: mujoco.MjModel | None = model
        self._data: mujoco.MjData | None = mujoco.MjData(model)
        m = model
        n = robot.dof
        arm_dofs = [
            int(m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"joint{i + 1}")])
            for i in range(n)
        ]
        if m.nu != n or arm_dofs != list(range(n)) or (extras is None and m.nv != n):
            raise SimulationError(
                f"generated model has nv={m.nv}, nu={m.nu}, arm dofs at {arm_dofs}; expected "
                f"{n} motors on dofs 0..{n - 1}"
            )

        def oid(kind: mujoco.mjtObj, name: str) -> int:
            return int(mujoco.mj_name2id(m, kind, name))

        self._frame_sites = np.array(
            [oid(mujoco.mjtObj.mjOBJ_SITE, f"frame_{i}") for i in range(n + 1)]
        )
        self._tool_site = oid(mujoco.mjtObj.mjOBJ_SITE, "tool")
        link_geoms = [oid(mujoco.mjtObj.mjOBJ_GEOM, f"link{i}") for i in range(n)]
        self._link_geoms = np.array(link_geoms)
        self._link_body = [int(m.geom_bodyid[g]) for g in link_geoms]
        self._geom_role: dict[int, tuple[ContactOther | Literal["link"], int]] = {
            g: ("link", i) for i, g in enumerate(link_geoms)
        }
        self._person_geoms = [
            oid(mujoco.mjtObj.mjOBJ_GEOM, f"person{k}") for k in range(self.people_capacity)
        ]
        self._person_mocap = [
            int(m.body_mocapid[oid(mujoco.mjtObj.mjOBJ_BODY, f"person{k}")])
            for k in range(self.people_capacity)
        ]
        for k, g in enumerate(self._person_geoms):
            self._geom_role[g] = ("person", k)
        if floor:
            self._geom_role[oid(mujoco.mjtObj.mjOBJ_GEOM, "floor")] = ("floor", 0)
        self._person_vel = np.zeros((self.people_capacity, 3))
        self._tau = np.zeros(m.nv)
        self._acc = np.zeros(m.nv)
        self._warnings_seen = 0
        self._synced = False
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}
        self.reset()

    # -- lifecycle -------------------------------------------------------------------------------
    def __enter__(self) -> Simulation:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def close(self) -> None:
        """Release MuJoCo's model and data; the object is unusable afterwards."""
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
        self._model = None
        self._data = None

    def _md(self) -> tuple[mujoco.MjModel, mujoco.MjData]:
        if self._model is None or self._data is None:
            raise SimulationError("the simulation was closed")
        return self._model, self._data

    # -- state -----------------------------------------------------------------------------------
    def reset(self, q: FloatArray | None = None, qd: FloatArray | None = None) -> None:
        """Reset time to 0 and the arm to joint values q and speeds qd (default zeros), (dof,)."""
        m, d = self._md()
        mujoco.mj_resetData(m, d)
        self._warnings_seen = 0
        n = self.robot.dof
        # mj_resetData put every extra body at its MJCF pose and every weld at its MJCF state.
        d.qpos[:n] = 0.0 if q is None else self.robot.check_q(q)
        d.qvel[:n] = 0.0 if qd is None else self.robot.check_q(qd)
        self._synced = False
        self._sync()

    def _check_warnings(self, d: mujoco.MjData) -> None:
        # Counters are cumulative since the last reset, so no warning between checks is missed.
        numbers = d.warning.number
        total = int(numbers.sum())
        if total == self._warnings_seen:
            return
        self._warnings_seen = total
        raised = [
            f"{_WARNING_NAMES.get(i, str(i))} (x{int(count)})"
            for i, count in enumerate(numbers)
            if int(count) > 0
        ]
        raise SimulationError(
            f"MuJoCo warned at t={d.time:.6f} s: {', '.join(raised)}; the simulation is unstable "
            "or out of memory — reduce accelerations or the timestep, then reset()"
        )

    def _sync(self) -> None:
        """Recompute positions, sites and contacts for the current state (after mj_step)."""
        if self._synced:
            return
        m, d = self._md()
        mujoco.mj_forward(m, d)
        self._check_warnings(d)
        self._synced = True

    def step(self, qdd_command: FloatArray) -> None:
        """Advance one control period with the commanded joint accelerations, shape (dof,).

        Units: rad/s² for revolute joints, m/s² for prismatic ones. Raises SimulationError when
        MuJoCo reports a warning (instability, bad values, full contact buffer).
        """
        m, d = self._md()
        n = self.robot.dof
        a = self.robot.check_q(qdd_command)
        tau, acc = self._tau, self._acc
        prescribed = self.arm_motion == "prescribed"
        if prescribed:
            q0, qd0 = np.array(d.qpos[:n]), np.array(d.qvel[:n])
        for j, scale in enumerate(self._schedule, start=1):
            mujoco.mj_step1(m, d)
            acc[:n] = a * scale
            mujoco.mj_mulM(m, d, tau, acc)
            d.ctrl[:] = tau[:n] + d.qfrc_bias[:n] - d.qfrc_passive[:n]
            mujoco.mj_step2(m, d)
            if prescribed:
                t = j * self.timestep
                d.qpos[:n] = q0 + qd0 * t + 0.5 * a * t * t
                d.qvel[:n] = qd0 + a * t
            self._check_warnings(d)
        self._synced = False

    @property
    def q(self) -> FloatArray:
        """Joint values [rad or m], shape (dof,) (a copy)."""
        return np.array(self._md()[1].qpos[: self.robot.dof])

    @property
    def qd(self) -> FloatArray:
        """Joint speeds [rad/s or m/s], shape (dof,) (a copy)."""
        return np.array(self._md()[1].qvel[: self.robot.dof])

    @property
    def time(self) -> float:
        """Simulated time since the last reset [s]."""
        return float(self._md()[1].time)

    @property
    def applied_torques(self) -> FloatArray:
        """Generalised forces of the motors in the last physics step [N·m or N], shape (dof,)."""
        return np.array(self._md()[1].ctrl)

    def frame_positions(self) -> FloatArray:
        """Origins of the DH frames 0..dof from MuJoCo's sites, shape (dof+1, 3) [m]."""
        self._sync()
        return np.array(self._md()[1].site_xpos[self._frame_sites])

    def frame_poses(self) -> FloatArray:
        """Poses ``T_world_frame_i`` of the DH frames from MuJoCo's sites, shape (dof+1, 4, 4)."""
        self._sync()
        d = self._md()[1]
        T = np.zeros((len(self._frame_sites), 4, 4))
        T[:, :3, :3] = d.site_xmat[self._frame_sites].reshape(-1, 3, 3)
        T[:, :3, 3] = d.site_xpos[self._frame_sites]
        T[:, 3, 3] = 1.0
        return T

    def tool_pose(self) -> FloatArray:
        """Pose ``T_world_tool`` of the tool site, shape (4, 4)."""
        self._sync()
        d = self._md()[1]
        T = np.eye(4)
        T[:3, :3] = d.site_xmat[self._tool_site].reshape(3, 3)
        T[:3, 3] = d.site_xpos[self._tool_site]
        return T

    def link_capsules(self) -> FloatArray:
        """Axis segments (start, end) of the arm's link geoms from MuJoCo, shape (dof, 2, 3) [m].

        The simulator's view of ``control.arm.kinematics.link_segments`` (a sphere gives its centre
        twice).
        """
        self._sync()
        m, d = self._md()
        g = self._link_geoms
        centre = d.geom_xpos[g]
        z = d.geom_xmat[g].reshape(-1, 3, 3)[:, :, 2]
        half = np.where(m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE, m.geom_size[g, 1], 0.0)
        # MJCF's fromto puts the geom's +z axis from the "to" point towards the "from" point.
        return np.stack([centre + half[:, None] * z, centre - half[:, None] * z], axis=1)

    # -- extra bodies and welds -----------------------------------------------------------------
    def _id(self, kind: mujoco.mjtObj, what: str, name: str) -> int:
        m = self._md()[0]
        i = int(mujoco.mj_name2id(m, kind, name))
        if i < 0:
            count = {"body": m.nbody, "weld": m.neq, "camera": m.ncam}[what]
            known = [mujoco.mj_id2name(m, kind, k) for k in range(count)]
            raise InputDataError(
                f"the scene has no {what} named {name!r}; it has {[k for k in known if k]}"
            )
        return i

    def body_pose(self, name: str) -> FloatArray:
        """Pose ``T_world_body`` of the named body (its frame origin), shape (4, 4)."""
        b = self._id(mujoco.mjtObj.mjOBJ_BODY, "body", name)
        self._sync()
        d = self._md()[1]
        T = np.eye(4)
        T[:3, :3] = np.array(d.xmat[b]).reshape(3, 3)
        T[:3, 3] = d.xpos[b]
        return T

    def free_body_velocity(self, name: str) -> FloatArray:
        """Linear velocity of a free-jointed body's origin in the world, shape (3,) [m/s]."""
        b = self._id(mujoco.mjtObj.mjOBJ_BODY, "body", name)
        m, d = self._md()
        jnt = int(m.body_jntadr[b])
        if int(m.body_jntnum[b]) != 1 or int(m.jnt_type[jnt]) != mujoco.mjtJoint.mjJNT_FREE:
            raise InputDataError(f"body {name!r} has no free joint; it is not a free body")
        adr = int(m.jnt_dofadr[jnt])
        # A free joint's first three dofs are the linear velocity in world coordinates.
        return np.array(d.qvel[adr : adr + 3])

    def set_weld(self, name: str, active: bool) -> None:
        """Switch the named weld equality on or off.

        On: body2 is held at its current pose relative to body1 (the weld's relative pose is
        overwritten with it).
        """
        w = self._id(mujoco.mjtObj.mjOBJ_EQUALITY, "weld", name)
        m, d = self._md()
        if int(m.eq_type[w]) != mujoco.mjtEq.mjEQ_WELD:
            raise InputDataError(f"equality {name!r} is not a weld")
        if active:
            self._sync()
            b1, b2 = int(m.eq_obj1id[w]), int(m.eq_obj2id[w])
            R_world_1 = np.array(d.xmat[b1]).reshape(3, 3)
            R_world_2 = np.array(d.xmat[b2]).reshape(3, 3)
            R_1_2 = R_world_1.T @ R_world_2
            p_1_2 = R_world_1.T @ (d.xpos[b2] - d.xpos[b1])
            quat = np.empty(4)
            mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R_1_2).reshape(9))
            # Weld data: anchor (3), relative pose of body2 in body1 (3 + 4), torque scale.
            m.eq_data[w, 0:3] = 0.0
            m.eq_data[w, 3:6] = p_1_2
            m.eq_data[w, 6:10] = quat
        d.eq_active[w] = bool(active)
        self._synced = False

    def weld_active(self, name: str) -> bool:
        """Whether the named weld equality is switched on."""
        w = self._id(mujoco.mjtObj.mjOBJ_EQUALITY, "weld", name)
        return bool(self._md()[1].eq_active[w])

    # -- cameras ---------------------------------------------------------------------------------
    def render(self, camera: str, width: int, height: int) -> NDArray[np.uint8]:
        """RGB image (height, width, 3) of the named MJCF camera in the current state.

        Needs an OpenGL context (headless: ``MUJOCO_GL=egl``); the model's offscreen buffer
        must be at least width x height (``<visual><global offwidth offheight>``).
        """
        m, d = self._md()
        cam = self._id(mujoco.mjtObj.mjOBJ_CAMERA, "camera", camera)
        self._sync()
        renderer = self._renderers.get((width, height))
        if renderer is None:
            try:
                renderer = mujoco.Renderer(m, height, width)
            except ValueError as e:
                raise ConfigError(f"cannot render {width}x{height}: {e}") from e
            self._renderers[(width, height)] = renderer
        renderer.update_scene(d, cam)
        return np.asarray(renderer.render(), dtype=np.uint8)

    # -- people ----------------------------------------------------------------------------------
    def set_person_capsules(
        self,
        segments: FloatArray,
        radii: FloatArray,
        velocities: FloatArray | None = None,
    ) -> None:
        """Place the first k person capsules; the remaining ones are parked out of the scene.

        segments: (k, 2, 3) capsule axis end points in the world [m]; radii: (k,) [m], > 0;
        velocities: (k, 3) linear velocity of each capsule [m/s] (default zero), used only for the
        relative speed of contacts — mocap bodies are placed, not simulated.
        """
        m, d = self._md()
        seg = np.asarray(segments, dtype=np.float64)
        rad = np.asarray(radii, dtype=np.float64)
        if seg.ndim != 3 or seg.shape[1:] != (2, 3):
            raise InputDataError(f"segments must have shape (k, 2, 3), got {seg.shape}")
        k = seg.shape[0]
        if k > self.people_capacity:
            raise InputDataError(
                f"{k} person capsules given but the scene holds {self.people_capacity} "
                "(set people_capsules when constructing the Simulation)"
            )
        if rad.shape != (k,):
            raise InputDataError(f"radii must have shape ({k},), got {rad.shape}")
        vel = np.zeros((k, 3)) if velocities is None else np.asarray(velocities, dtype=np.float64)
        if vel.shape != (k, 3):
            raise InputDataError(f"velocities must have shape ({k}, 3), got {vel.shape}")
        if not (np.all(np.isfinite(seg)) and np.all(np.isfinite(rad)) and np.all(np.isfinite(vel))):
            raise InputDataError("person capsules must be finite")
        if np.any(rad <= 0.0):
            raise InputDataError(f"person capsule radii must be positive, got {rad}")
        for idx in range(self.people_capacity):
            g, mid = self._person_geoms[idx], self._person_mocap[idx]
            if idx < k:
                p0, p1 = seg[idx]
                axis = p1 - p0
                length = float(np.linalg.norm(axis))
                r, half = float(rad[idx]), 0.5 * length
                quat = np.array([1.0, 0.0, 0.0, 0.0])
                if length > 1e-12:
                    mujoco.mju_quatZ2Vec(quat, axis / length)
                d.mocap_pos[mid] = 0.5 * (p0 + p1)
                d.mocap_quat[mid] = quat
                self._person_vel[idx] = vel[idx]
            else:
                r, half = 0.1, 0.1
                d.mocap_pos[mid] = (0.0, 0.0, PARKED_Z - idx)
                d.mocap_quat[mid] = (1.0, 0.0, 0.0, 0.0)
                self._person_vel[idx] = 0.0
            m.geom_size[g] = (r, half, 0.0)
            m.geom_rbound[g] = r + half
            m.geom_aabb[g] = (0.0, 0.0, 0.0, r, r, r + half)
        self._synced = False

    def contacts(self) -> tuple[Contact, ...]:
        """Return the arm's current contacts with people and the floor."""
        self._sync()
        m, d = self._md()
        out: list[Contact] = []
        jacp = np.zeros((3, m.nv))
        for ci in range(d.ncon):
            con = d.contact[ci]
            role1 = self._geom_role.get(int(con.geom1))
            role2 = self._geom_role.get(int(con.geom2))
            if role1 is None or role2 is None:
                continue
            normal = np.array(con.frame[:3])
            if role1[0] == "link" and role2[0] != "link":
                link, other, flip = role1[1], role2, 1.0
            elif role2[0] == "link" and role1[0] != "link":
                link, other, flip = role2[1], role1, -1.0
            else:
                continue
            p = np.array(con.pos)
            mujoco.mj_jac(m, d, jacp, None, p, self._link_body[link])
            v_arm = jacp @ d.qvel
            v_other = self._person_vel[other[1]] if other[0] == "person" else np.zeros(3)
            v_rel = v_arm - v_other
            n_arm = normal * flip
            kind: ContactOther = "person" if other[0] == "person" else "floor"
            out.append(
                Contact(
                    link=link,
                    other=kind,
                    other_index=other[1],
                    p_world=p,
                    normal_world=n_arm,
                    distance=float(con.dist),
                    v_rel_world=v_rel,
                    relative_speed=float(np.linalg.norm(v_rel)),
                    approach_speed=float(v_rel @ n_arm),
                )
            )
        return tuple(out)
