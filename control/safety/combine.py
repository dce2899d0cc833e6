"""One cycle's decision from several perception sources, each judged at its own age.

The skeletons' hitboxes and the depth stage's unknown occupancy reach the controller by
different paths and rates, so each has its own perception age and reaction time. Judging them
as one scene would give the people's hitboxes the older age of the two (a longer T_r, a slower
arm for nothing); instead each source is decided alone (`limits.decide`: its fail-safe,
stale or invalid, brakes) and the strictest per-link limits make the one time scaling
(`decide_with_occupancy`: through the one decider, `control.safety.decider`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.safety.decider import Decided, Decider
from control.safety.hitboxes import HitboxArrays
from control.safety.limits import DecisionReason, SpeedDecision, time_scale
from hri.core.errors import ConfigError

FloatArray = NDArray[np.float64]


def strictest(decisions: Sequence[SpeedDecision], link_speed_nominal: FloatArray
              ) -> SpeedDecision:
    """Return the decision that keeps every part's limits (the first brake, if any brakes).

    decisions: one per source, for the same arm state; link_speed_nominal: (n,) [m/s] the
    link speeds at time scale 1 they were decided for.
    """
    if not decisions:
        raise ConfigError("strictest needs at least one decision")
    for d in decisions:
        if d.brake:
            return d
    limits = np.minimum.reduce([np.asarray(d.link_speed, dtype=np.float64) for d in decisions])
    s = time_scale(limits, np.asarray(link_speed_nominal, dtype=np.float64))
    reason: DecisionReason = "ok" if s >= 1.0 else ("stopped" if s <= 0.0 else "limited")
    return SpeedDecision(s, limits, False, reason)


def decide_with_occupancy(people: Decider, unknown: Decider, q: FloatArray, qd: FloatArray,
                          hitboxes: HitboxArrays, occupancy: HitboxArrays, now_s: float, *,
                          occupancy_valid: bool = True) -> Decided:
    """Decide for the people and a depth frame's unknown occupancy with the one decider.

    people, unknown: two `Decider`s of one rule, task and parameters (each keeps its own
    per-frame cache); hitboxes: the perceived people (stamped with their perception);
    occupancy: the UNKNOWN capsules (stamped with their depth frame; an invalid or missing
    frame: occupancy_valid False or a stamp too old, and the decision brakes). For each place
    on the task the arm's state fits (`TaskPath.locate`) both are decided and the strictest
    kept (`strictest`), then the strictest over places, as `Decider.decide` does.
    """
    robot = people.path.robot
    q_ = robot.check_q(q)
    qd_ = np.asarray(qd, dtype=np.float64)
    seg = link_segments(robot, q_)
    best: Decided | None = None
    for point in people.path.locate(q_, qd_):
        a = people.decide_at(point, q_, qd_, hitboxes, now_s, link_segments=seg)
        b = unknown.decide_at(point, q_, qd_, occupancy, now_s,
                              perception_valid=occupancy_valid, link_segments=seg)
        d = strictest([a.decision, b.decision], a.scene.link_speed_nominal)
        if best is None or (d.brake, -d.time_scale) > (best.decision.brake,
                                                        -best.decision.time_scale):
            best = Decided(a.q, a.qd, a.point, a.scene, d)
        if d.brake:
            break
    assert best is not None  # locate returns at least one place
    return best
