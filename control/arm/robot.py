"""A robot as data: its Denavit–Hartenberg table, joint limits and link collision radii.

Everything else (forward kinematics, the MJCF model, the controller's limits) is derived from
this one description, so kinematics and simulator agree by construction and test each other.

Conventions (fixed here, used everywhere):
- ``standard`` DH (Denavit–Hartenberg 1955, as in Spong): frame i sits at the far end of link i,
  ``T_{i-1,i} = Rz(theta_i) · Tz(d_i) · Tx(a_i) · Rx(alpha_i)``.
- ``modified`` DH (Craig 1986, as in Franka's documentation): frame i sits on joint axis i,
  ``T_{i-1,i} = Rx(alpha_{i-1}) · Tx(a_{i-1}) · Rz(theta_i) · Tz(d_i)``; row i stores
  ``a_{i-1}, alpha_{i-1}`` in its ``a``/``alpha`` fields.
- A revolute joint's variable q adds to ``theta``; a prismatic joint's adds to ``d``.
- SI units: metres, radians, seconds. Angles in tables are radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, choices

JointKind = Literal["revolute", "prismatic"]
DHConvention = Literal["standard", "modified"]
JOINT_KINDS: tuple[JointKind, ...] = ("revolute", "prismatic")
DH_CONVENTIONS: tuple[DHConvention, ...] = ("standard", "modified")

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DHJoint:
    """One row of a DH table plus that joint's limits and the collision radius of its link.

    a: link length [m]; alpha: link twist [rad]; d: link offset [m];
    theta: joint angle offset [rad] (for a prismatic joint, the fixed angle);
    q_min, q_max: position limits [rad or m]; v_max: speed limit [rad/s or m/s];
    a_max: acceleration limit [rad/s² or m/s²]; radius: collision capsule radius of the link
    that this joint moves [m].
    """

    a: float
    alpha: float
    d: float
    theta: float
    kind: JointKind
    q_min: float
    q_max: float
    v_max: float
    a_max: float
    radius: float
    name: str = ""

    def __post_init__(self) -> None:
        if self.kind not in JOINT_KINDS:
            raise ConfigError(
                f"joint {self.name!r}: kind {self.kind!r} is not one of {choices(JOINT_KINDS)}"
            )
        for label in ("a", "alpha", "d", "theta", "q_min", "q_max", "v_max", "a_max", "radius"):
            value = getattr(self, label)
            if not math.isfinite(value):
                raise ConfigError(f"joint {self.name!r}: {label} must be finite, got {value}")
        if not self.q_min < self.q_max:
            raise ConfigError(
                f"joint {self.name!r}: q_min ({self.q_min}) must be below q_max ({self.q_max})"
            )
        for label in ("v_max", "a_max"):
            if getattr(self, label) <= 0.0:
                raise ConfigError(f"joint {self.name!r}: {label} must be positive")
        if self.radius < 0.0:
            raise ConfigError(f"joint {self.name!r}: radius must be non-negative")


@dataclass(frozen=True)
class Robot:
    """A serial robot: DH table, convention, base placement and provenance.

    T_world_base: (4, 4) pose of the DH base frame in the world.
    T_last_tool: (4, 4) pose of the tool point (flange/TCP) in the last DH frame.
    source: where the table and limits come from (cited in the built-in library).
    """

    name: str
    joints: tuple[DHJoint, ...]
    convention: DHConvention = "standard"
    T_world_base: FloatArray = field(default_factory=lambda: np.eye(4))
    T_last_tool: FloatArray = field(default_factory=lambda: np.eye(4))
    source: str = ""

    def __post_init__(self) -> None:
        if self.convention not in DH_CONVENTIONS:
            raise ConfigError(
                f"robot {self.name!r}: convention {self.convention!r} is not one of "
                f"{choices(DH_CONVENTIONS)}"
            )
        if not self.joints:
            raise ConfigError(f"robot {self.name!r} has no joints")
        for label in ("T_world_base", "T_last_tool"):
            T = np.asarray(getattr(self, label), dtype=np.float64)
            if T.shape != (4, 4) or not np.all(np.isfinite(T)):
                raise ConfigError(f"robot {self.name!r}: {label} must be a finite 4x4 matrix")
            R = T[:3, :3]
            if not np.allclose(R @ R.T, np.eye(3), atol=1e-9) or not np.allclose(
                T[3], [0.0, 0.0, 0.0, 1.0]
            ):
                raise ConfigError(f"robot {self.name!r}: {label} is not a rigid transform")
            object.__setattr__(self, label, T)

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joints)

    @property
    def q_min(self) -> FloatArray:
        """Lower position limits, shape (dof,)."""
        return np.array([j.q_min for j in self.joints])

    @property
    def q_max(self) -> FloatArray:
        """Upper position limits, shape (dof,)."""
        return np.array([j.q_max for j in self.joints])

    @property
    def v_max(self) -> FloatArray:
        """Speed limits, shape (dof,)."""
        return np.array([j.v_max for j in self.joints])

    @property
    def a_max(self) -> FloatArray:
        """Acceleration limits, shape (dof,)."""
        return np.array([j.a_max for j in self.joints])

    @property
    def radii(self) -> FloatArray:
        """Link collision radii, shape (dof,)."""
        return np.array([j.radius for j in self.joints])

    def check_q(self, q: FloatArray) -> FloatArray:
        """Return q as a float array of shape (dof,), or raise naming what is wrong."""
        arr = np.asarray(q, dtype=np.float64)
        if arr.shape != (self.dof,):
            raise ConfigError(
                f"robot {self.name!r} takes {self.dof} joint values, got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise ConfigError(f"robot {self.name!r}: joint values must be finite, got {arr}")
        return arr

    def within_limits(self, q: FloatArray, tol: float = 0.0) -> bool:
        """Whether every joint value lies inside its limits (widened by tol)."""
        arr = self.check_q(q)
        return bool(np.all(arr >= self.q_min - tol) and np.all(arr <= self.q_max + tol))

    def random_q(self, rng: np.random.Generator) -> FloatArray:
        """Draw a configuration uniformly inside the joint limits."""
        return rng.uniform(self.q_min, self.q_max)
