"""Simulation node: the arm in MuJoCo executing its task under the controller's speed commands.

Each period T it takes the newest `SpeedCommand` (braking on its own when none came for
``command_timeout_s``: the arm's watchdog), runs the verified joint controller
(`control.motion.multi.cycle`) towards the current waypoint with every joint's speed limit scaled by
the command's time scale, steps MuJoCo and publishes the measured `ArmState`. The recorded
person stands in the scene as kinematic capsules (`scene.truth_capsules`); their MuJoCo contacts
and the true separation are the oracle the summary reports.

A violation is a control period in which an arm link touches a person capsule while moving
into it faster than ``contact_speed_tol`` m/s (a person walking into a resting arm is not one).

The arm is prescribed (`control.sim.Simulation` ``arm_motion="prescribed"``): it moves exactly as
the controller's joint model says, and the kinematic (infinitely heavy) person capsules cannot
shove it. Under computed torque they did: a braked arm standing still was knocked to over
1 rad/s by a leg or the torso pressing into it, and that motion — which no controller commanded
and the real Panda, holding its stopped pose, would not make — was then judged as the arm
moving inside S_p (all 112 separation-oracle onsets of the fail-safe close cell, each with the
arm at rest, commanded time scale 0, at the period's start).
"""

from __future__ import annotations

import collections
import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.motion.joint import JointLimits, brake_accel, integrate
from control.motion.multi import ControllerParams, GapCache, cycle, synchronised
from control.safety.hitboxes import HitboxArrays
from control.safety.pairs import pair_geometry
from control.sim import Simulation
from control.sim.oracle import ARM_MOTION, Oracle, arm_endpoint_velocities, arm_link_speeds
from control.tasks.cycle import WaypointCycle
from hri.core.messages import ArmState, SpeedCommand
from hri.pipeline.config import ControllerConfig
from hri.pipeline.nodes.arm_watchdog import ArmWatchdog
from hri.pipeline.nodes.lockstep import pull
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, TypedSubscriber

FloatArray = NDArray[np.float64]
TruthFn = Callable[[float], HitboxArrays | None]
"""Ground-truth people at a play time [s] (None: no ground truth, e.g. live cameras)."""

MIN_SCALE = 1e-3


@dataclass
class ArmStats:
    """What happened to the arm (all in play time, so deterministic in replay)."""

    cycles: int = 0
    slowed_s: float = 0.0
    stopped_s: float = 0.0
    braked_cycles: int = 0
    watchdog_brakes: int = 0
    stale_commands: int = 0
    """Periods a command was refused as built on too old perception (delayed, replayed)."""
    violations: int = 0
    contact_cycles: int = 0
    min_separation_m: float = math.inf
    oracle: dict[str, int] = field(default_factory=dict)
    """Violations by kind from `control.sim.oracle.Oracle` (separation, contact-speed,
    head-contact), counted at onset; empty without an oracle."""
    time_scale: list[float] = field(default_factory=list)
    separation_m: list[float] = field(default_factory=list)


class SimulationNode:
    """MuJoCo arm + people; step(now_s) advances one control period."""

    def __init__(self, robot: Robot, cfg: ControllerConfig, task: WaypointCycle,
                 node: Node | None = None, *, truth: TruthFn | None = None,
                 people_capsules: int = 20, contact_speed_tol: float = 0.02,
                 keep_series: bool = True, oracle: Oracle | None = None) -> None:
        self.robot = robot
        self.cfg = cfg
        self.task = task
        self.truth = truth
        self.contact_speed_tol = contact_speed_tol
        self.keep_series = keep_series
        self.oracle = oracle
        """The per-region oracle (separation S_p at the true speeds, contact speed per region),
        judged each period next to the contact oracle above; None: not judged."""
        self._prev_links: FloatArray | None = None
        self.sub_period = 2.0 * cfg.physics_step_s
        self.n_sub = round(cfg.period_s / self.sub_period)
        self.sim = Simulation(robot, people_capsules=people_capsules,
                              timestep=cfg.physics_step_s, control_period=self.sub_period,
                              arm_motion=ARM_MOTION)  # module doc: people cannot shove it
        self.sim.reset(q=task.start)
        self.params = ControllerParams.for_robot(robot, cfg.period_s, mode="parallel",
                                                 brake_fraction=cfg.brake_fraction)
        self._segment: tuple[int, ControllerParams] | None = None
        self._cache: GapCache | None = None
        self.stats = ArmStats()
        self.on_apply: Callable[[float, float], None] | None = None
        """Called (perception stamp, now) the first period a command built on it is applied."""
        self._applied_stamp = -math.inf
        self.force_brake = False
        """Brake regardless of commands (the daemon stopping: the arm stops first)."""
        self.last_truth: HitboxArrays | None = None
        self._cmd: SpeedCommand | None = None
        self._cmd_at = -math.inf
        self._watchdog = ArmWatchdog.of(cfg)
        self._sub: TypedSubscriber[SpeedCommand] | None = None
        self._pub: TypedPublisher[ArmState] | None = None
        if node is not None:
            self._sub = node.subscriber(Topic.COMMAND, queue_size=64)
            self._pub = node.publisher(Topic.ARM_STATE)

    def offer_command(self, cmd: SpeedCommand, now_s: float) -> None:
        """Hand a command in directly (in-process use)."""
        self._cmd, self._cmd_at = cmd, now_s

    def sync(self, commands_sent: int, now_s: float, timeout_s: float) -> bool:
        """Lock-step: wait until that many commands reached the subscriber."""
        if self._sub is None:
            return True
        return pull(self._sub, commands_sent, timeout_s,
                    lambda m: self.offer_command(m, now_s))

    def _scaled_params(self, q: FloatArray, s: float) -> ControllerParams:
        # Parallel motion along the straight joint-space line of the current segment
        # (`synchronised`), then every speed limit scaled by the command's time scale.
        if self._segment is None or self._segment[0] != self.task.index:
            self._segment = (self.task.index, synchronised(self.params, q, self.task.target))
        base = self._segment[1]
        lims = tuple(JointLimits(A=lim.A, B=lim.B, v_max=lim.v_max * s, tol=lim.tol,
                                 brake_cmd=lim.brake_cmd) for lim in base.limits)
        return replace(base, limits=lims)

    def arm_state(self) -> ArmState:
        """Return the measured state now."""
        return ArmState(stamp_s=max(self._now, 0.0), q=self.sim.q, qd=self.sim.qd)

    _now = 0.0

    def step(self, now_s: float) -> ArmState:
        """One control period from ``now_s``: apply the command, step, check the oracle."""
        self._now = now_s
        if self._sub is not None:
            for m in self._sub.drain():
                self.offer_command(m, now_s)
        T = self.cfg.period_s
        cmd = self._cmd
        q, qd = self.sim.q, self.sim.qd
        st = self.stats
        refused = self._watchdog.check(cmd, self._cmd_at, now_s)
        timed_out = refused != "none"
        st.stale_commands += refused == "stale_perception"
        s = 0.0 if (timed_out or cmd is None or cmd.brake or self.force_brake) else \
            float(cmd.time_scale)
        if (self.on_apply is not None and cmd is not None and not timed_out
                and cmd.stamp_s > self._applied_stamp):
            self._applied_stamp = cmd.stamp_s
            self.on_apply(cmd.stamp_s, now_s)
        qd = np.where(np.abs(qd) < self.params.speed_floor, 0.0, qd)
        if s < MIN_SCALE:
            qdd = np.array([brake_accel(float(w), lim)
                            for w, lim in zip(qd, self.params.limits, strict=True)])
            st.braked_cycles += 1
            st.watchdog_brakes += int(timed_out)
            st.stopped_s += T
        else:
            out = cycle(q, qd, self.task.target, self._scaled_params(q, s), self._cache)
            self._cache = out.cache
            qdd = out.qdd
            if out.arrived:
                self.task.arrived()
                self._segment = None
            if s < 1.0:
                st.slowed_s += T
        truth = self.truth(now_s) if self.truth is not None else None
        placed = self.last_truth
        if (truth is not None and len(truth)
                and (placed is None or placed.p0 is not truth.p0 or placed.p1 is not truth.p1)):
            # mocap capsules stay where they were put: place them when they change
            self.sim.set_person_capsules(np.stack([truth.p0, truth.p1], axis=1), truth.radius,
                                         0.5 * (truth.v0 + truth.v1))
        self.last_truth = truth
        # Play the period as sub-periods that follow the model exactly: a brake that reaches
        # rest holds there instead of reversing (`control.motion.joint.integrate`).
        tau = self.sub_period
        for j in range(1, self.n_sub + 1):
            target_qd = np.array([integrate(float(q[i]), float(qd[i]), float(qdd[i]),
                                            j * tau)[1] for i in range(len(q))])
            self.sim.step((target_qd - self.sim.qd) / tau)
        st.cycles += 1
        if truth is not None and len(truth):
            links = self.sim.link_capsules()
            geometry = pair_geometry(links, self.robot.radii, truth)
            gap = float(geometry[0].min())
            st.min_separation_m = min(st.min_separation_m, gap)
            if self.oracle is not None:
                # The oracle's one "moving" rule: the plant's actual link speeds.
                speed = arm_link_speeds(self.robot, self.sim.q, self.sim.qd)
                # and each link's speed towards each person capsule (`separation-directed`)
                self.oracle.check_separation(
                    now_s + T, links, self.robot.radii, speed,
                    np.full(len(speed), self.oracle.params.stop_decel), truth, geometry,
                    arm_endpoint_velocities(self.robot, self.sim.q, self.sim.qd))
                st.oracle = dict(collections.Counter(v.kind for v in self.oracle.violations))
            self._prev_links = links
            hits = [c for c in self.sim.contacts() if c.other == "person"]
            if self.oracle is not None:
                self.oracle.check_contacts(
                    now_s + T, [(c.link, c.other_index, float(speed[c.link]),
                                 max(c.approach_speed, 0.0)) for c in hits], truth.region)
                st.oracle = dict(collections.Counter(v.kind for v in self.oracle.violations))
            if hits:
                st.contact_cycles += 1
                # The arm's own speed into the person: v_arm·n = v_rel·n + v_person·n.
                v_person = 0.5 * (truth.v0 + truth.v1)
                if any(c.approach_speed + float(v_person[c.other_index] @ c.normal_world)
                       > self.contact_speed_tol for c in hits):
                    st.violations += 1
        else:
            gap = math.nan
        if self.keep_series:
            st.time_scale.append(s)
            st.separation_m.append(gap)
        state = ArmState(stamp_s=max(now_s + T, 0.0), q=self.sim.q, qd=self.sim.qd)
        if self._pub is not None:
            self._pub.publish(state)
        return state

    @property
    def sent(self) -> int:
        """Arm states published so far."""
        return 0 if self._pub is None else self._pub.sent

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait until the arm-state publisher has a subscriber."""
        return self._pub is None or self._pub.wait_matched(timeout_s)

    def publish_state(self, now_s: float) -> ArmState:
        """Publish the current state stamped ``now_s`` (before the first period)."""
        state = ArmState(stamp_s=max(now_s, 0.0), q=self.sim.q, qd=self.sim.qd)
        if self._pub is not None:
            self._pub.publish(state)
        return state

    def close(self) -> None:
        """Release MuJoCo."""
        self.sim.close()
