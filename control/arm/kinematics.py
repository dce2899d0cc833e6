"""Kinematics of a DH robot: frames, link capsules, Jacobians and IK used by the controller.

Conventions are those of :mod:`control.arm.robot`. Each joint i (1-based) is factored as
``T_{i-1,i} = P_i · J_i(q_i) · S_i`` with static ``P_i``, ``S_i`` and ``J_i = Rz(q)`` (revolute) or
``Tz(q)`` (prismatic):

- standard DH: ``P_i = Rz(theta_i)``, ``S_i = Tz(d_i) · Tx(a_i) · Rx(alpha_i)``;
- modified DH: ``P_i = Rx(alpha_{i-1}) · Tx(a_{i-1}) · Rz(theta_i)``, ``S_i = Tz(d_i)``.

``B_i = F_{i-1} · P_i · J_i`` is the frame of the rigid *body* of link i (origin on joint axis i,
z along it); the MuJoCo model (:mod:`control.sim.mjcf`) puts one body at each ``B_i``, so both
sides are built from the same factors.

Link capsules: link i's axis segment runs from the origin of ``B_i`` (on joint axis i) to a
point on joint axis i+1 that is fixed in body i — the origin of ``F_i`` for standard DH, the
origin of ``F_{i+1}`` for modified DH (the foot of axis i+1 when joint i+1 is prismatic) — and
the last link ends at the tool point. Together the segments cover the chain base → tool.
"""

from __future__ import annotations

import math
import re
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import cast

import numpy as np

from control.arm.robot import FloatArray, Robot
from hri.core.errors import ConfigError, InputDataError, UnreachableError


def rot_x(angle: float) -> FloatArray:
    """Homogeneous rotation about x by ``angle`` [rad], shape (4, 4)."""
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[1, 1], T[1, 2], T[2, 1], T[2, 2] = c, -s, s, c
    return T


def rot_z(angle: float) -> FloatArray:
    """Homogeneous rotation about z by ``angle`` [rad], shape (4, 4)."""
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[0, 0], T[0, 1], T[1, 0], T[1, 1] = c, -s, s, c
    return T


def trans(x: float, y: float, z: float) -> FloatArray:
    """Homogeneous translation, shape (4, 4)."""
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


@dataclass(frozen=True)
class Chain:
    """The static factors of a robot's kinematic chain, precomputed once per robot.

    P, S: (dof, 4, 4) static factors (see module docstring); revolute: (dof,) 1.0 / 0.0 per joint;
    e_body: (dof, 3) end point of each link segment in its body frame B_i (the start is the
    body origin); T_world_base, T_last_tool: (4, 4).
    L_cos, L_sin, L_const, L_slide: (dof, 4, 4) with
    ``T_{i-1,i} = cos q·L_cos + sin q·L_sin + L_const + q·L_slide`` (q enters only through
    cos/sin for a revolute joint and linearly for a prismatic one), which turns the per-joint
    transforms into four broadcast operations; S_inv: (dof, 4, 4) inverses of S;
    seg_frame: (dof, 3, 2) segment start and end of link i in DH frame i+1.
    frames_fn, segments_fn: the chain unrolled into float code (`_generate`), q as a list →
    flat lists: DH frames 0..dof then body frames 1..dof (12 floats each, the rows of the top
    3×4 block), and the link segments (6 floats per link: start, end).
    radii: (dof,) link capsule radii [m]; base_origin: (3,) the base frame's origin in the
    world [m]; both read-only (shared by every caller).
    """

    P: FloatArray
    S: FloatArray
    revolute: FloatArray
    e_body: FloatArray
    T_world_base: FloatArray
    T_last_tool: FloatArray
    L_cos: FloatArray
    L_sin: FloatArray
    L_const: FloatArray
    L_slide: FloatArray
    S_inv: FloatArray
    seg_frame: FloatArray
    radii: FloatArray = field(default_factory=lambda: np.zeros(0))
    base_origin: FloatArray = field(default_factory=lambda: np.zeros(3))
    frames_fn: Callable[[list[float]], list[float]] = field(repr=False, compare=False,
                                                           default=lambda q: [])
    segments_fn: Callable[[list[float]], list[float]] = field(repr=False, compare=False,
                                                             default=lambda q: [])

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.P.shape[0])


def _build_chain(robot: Robot) -> Chain:
    n = robot.dof
    P = np.empty((n, 4, 4))
    S = np.empty((n, 4, 4))
    for i, j in enumerate(robot.joints):
        if robot.convention == "standard":
            P[i] = rot_z(j.theta)
            S[i] = trans(0.0, 0.0, j.d) @ trans(j.a, 0.0, 0.0) @ rot_x(j.alpha)
        else:
            P[i] = rot_x(j.alpha) @ trans(j.a, 0.0, 0.0) @ rot_z(j.theta)
            S[i] = trans(0.0, 0.0, j.d)
    # 1.0 for revolute, 0.0 for prismatic: used both as a mask and as a multiplier.
    revolute = np.array([1.0 if j.kind == "revolute" else 0.0 for j in robot.joints])
    e_body = np.empty((n, 3))
    for i in range(n):
        if i == n - 1:
            T_body_end = S[i] @ robot.T_last_tool
        elif robot.convention == "standard":
            T_body_end = S[i]
        else:
            nxt = robot.joints[i + 1]
            # Joint i+1's origin lies on its own axis, so it is fixed in body i unless that
            # joint slides along the axis; then take the axis foot instead.
            along = nxt.d if nxt.kind == "revolute" else 0.0
            T_body_end = S[i] @ P[i + 1] @ trans(0.0, 0.0, along)
        e_body[i] = T_body_end[:3, 3]
    # Rz(q) = cos q·A_cos + sin q·A_sin + A_one; Tz(q) = I + q·A_slide.
    A_cos = np.diag([1.0, 1.0, 0.0, 0.0])
    A_sin = np.zeros((4, 4))
    A_sin[0, 1], A_sin[1, 0] = -1.0, 1.0
    A_one = np.diag([0.0, 0.0, 1.0, 1.0])
    A_slide = np.zeros((4, 4))
    A_slide[2, 3] = 1.0
    rev = revolute[:, None, None]
    L_cos = rev * (P @ A_cos @ S)
    L_sin = rev * (P @ A_sin @ S)
    L_const = rev * (P @ A_one @ S) + (1.0 - rev) * (P @ S)
    L_slide = (1.0 - rev) * (P @ A_slide @ S)
    S_inv: FloatArray = np.asarray(np.linalg.inv(S), dtype=np.float64)
    seg_frame = np.empty((n, 3, 2))
    seg_frame[:, :, 0] = S_inv[:, :3, 3]
    seg_frame[:, :, 1] = (S_inv[:, :3, :3] @ e_body[:, :, None])[:, :, 0] + S_inv[:, :3, 3]
    base = Chain(
        P=P,
        S=S,
        revolute=revolute,
        e_body=e_body,
        T_world_base=robot.T_world_base.copy(),
        T_last_tool=robot.T_last_tool.copy(),
        L_cos=L_cos,
        L_sin=L_sin,
        L_const=L_const,
        L_slide=L_slide,
        S_inv=S_inv,
        seg_frame=seg_frame,
    )
    radii = robot.radii
    origin = robot.T_world_base[:3, 3].copy()
    radii.setflags(write=False)
    origin.setflags(write=False)
    return replace(base, radii=radii, base_origin=origin, frames_fn=_compile(base, "frames"),
                   segments_fn=_compile(base, "segments"))


# ---- the specialised chain product (control-rate path) ------------------------------------
# At 1 kHz the generic product above spends most of its time in numpy's per-call overhead on
# 4x4 matrices. For each robot, the chain is instead unrolled once into straight-line Python
# float code: the static factors are folded into constants, terms with a zero factor are
# dropped and ±1 factors become signs, so a Panda joint costs a handful of multiplications
# (the DH twists are 0 or ±π/2). Entries of a static factor below _SNAP in magnitude are the
# rounding residue of cos(±π/2) and are treated as 0 (this moves points by < 1e-15 m; tests
# check the generated code against `_dh_frames` to 1e-12).

_SNAP = 1e-15

# An atom is coef·name (name None: the constant coef); a term is coef·Π names.
_Atom = tuple[float, str | None]
_Term = tuple[float, tuple[str, ...]]
_Mat = list[list[_Atom]]  # 3 rows × 4 columns of a rigid transform; the last row is 0 0 0 1


class _Emitter:
    """Collects the straight-line code of one generated function."""

    def __init__(self) -> None:
        self.lines: list[tuple[str, str]] = []  # (name, expression)
        self.seen: dict[str, str] = {}  # expression -> name (common subexpressions)
        self.count = 0

    def atom(self, terms: list[_Term]) -> _Atom:
        """Return the atom equal to the sum of terms, emitting a variable when needed."""
        const = 0.0
        var: list[_Term] = []
        for coef, names in terms:
            if coef == 0.0:
                continue
            if names:
                var.append((coef, names))
            else:
                const += coef
        if not var:
            return (const, None)
        if const == 0.0 and len(var) == 1 and len(var[0][1]) == 1:
            return (var[0][0], var[0][1][0])
        parts = [_monomial(coef, names) for coef, names in var]
        if const != 0.0:
            parts.append(repr(const))
        expr = " + ".join(parts)
        name = self.seen.get(expr)
        if name is None:
            name = f"v{self.count}"
            self.count += 1
            self.seen[expr] = name
            self.lines.append((name, expr))
        return (1.0, name)

    def live_lines(self, result: str) -> list[str]:
        """Return the assignments the result needs, in order (unused entries are dropped)."""
        needed = set(re.findall(r"v\d+", result))
        keep: list[str] = []
        for name, expr in reversed(self.lines):
            if name in needed:
                needed.update(re.findall(r"v\d+", expr))
                keep.append(f"    {name} = {expr}")
        return keep[::-1]

    def matmul(self, A: _Mat, B: _Mat) -> _Mat:
        """Emit the product of two rigid transforms."""
        out: _Mat = []
        for r in range(3):
            row: list[_Atom] = []
            for col in range(4):
                terms = [_times(A[r][k], B[k][col]) for k in range(3)]
                if col == 3:
                    terms.append(_times(A[r][3], (1.0, None)))
                row.append(self.atom(terms))
            out.append(row)
        return out

    def point(self, A: _Mat, p: FloatArray) -> list[_Atom]:
        """Emit A applied to the constant point p (3,)."""
        return [self.atom([_times(A[r][k], _const(float(p[k]))) for k in range(3)]
                          + [_times(A[r][3], (1.0, None))]) for r in range(3)]


def _monomial(coef: float, names: tuple[str, ...]) -> str:
    prod = "*".join(names)
    if coef == 1.0:
        return prod
    if coef == -1.0:
        return f"-{prod}"
    return f"{coef!r}*{prod}"


def _times(a: _Atom, b: _Atom) -> _Term:
    names = tuple(n for n in (a[1], b[1]) if n is not None)
    return (a[0] * b[0], names)


def _const(x: float) -> _Atom:
    return (x if abs(x) >= _SNAP else 0.0, None)


def _const_mat(T: FloatArray) -> _Mat:
    return [[_const(float(T[r, col])) for col in range(4)] for r in range(3)]


def _joint_mat(i: int, revolute: bool) -> _Mat:
    one, zero = (1.0, None), (0.0, None)
    if revolute:
        c, s = f"c{i}", f"s{i}"
        return [[(1.0, c), (-1.0, s), zero, zero], [(1.0, s), (1.0, c), zero, zero],
                [zero, zero, one, zero]]
    return [[one, zero, zero, zero], [zero, one, zero, zero], [zero, zero, one, (1.0, f"q{i}")]]


def _render(a: _Atom) -> str:
    coef, name = a
    if name is None:
        return repr(coef)
    return _monomial(coef, (name,))


def _snap(T: FloatArray) -> FloatArray:
    out: FloatArray = np.where(np.abs(T) < _SNAP, 0.0, T)
    return out


def _generate(c: Chain, what: str) -> str:
    """Return the source of ``def fn(q)`` for the chain's frames or segments.

    "frames": DH frames 0..dof then body frames 1..dof, each 12 floats (rows of the top 3×4
    block); "segments": per link its axis start and end (6 floats).
    """
    n = c.dof
    em = _Emitter()
    head = ["def fn(q):", "    " + ", ".join(f"q{i}" for i in range(n)) + (", = q" if n == 1
                                                                             else " = q")]
    for i in range(n):
        if c.revolute[i] == 1.0:
            head.append(f"    c{i} = cos(q{i}); s{i} = sin(q{i})")
    out: list[_Atom] = []
    if what == "frames":
        F = _const_mat(c.T_world_base)
        frames = [F]
        bodies: list[_Mat] = []
        for i in range(n):
            B = em.matmul(em.matmul(F, _const_mat(c.P[i])), _joint_mat(i, c.revolute[i] == 1.0))
            F = em.matmul(B, _const_mat(c.S[i]))
            bodies.append(B)
            frames.append(F)
        for M in frames + bodies:
            out.extend(a for row in M for a in row)
    else:
        pre = _snap(c.T_world_base @ c.P[0])
        B = em.matmul(_const_mat(pre), _joint_mat(0, c.revolute[0] == 1.0))
        for i in range(n):
            out.extend(row[3] for row in B)
            out.extend(em.point(B, c.e_body[i]))
            if i + 1 < n:
                G = _snap(c.S[i] @ c.P[i + 1])  # body i to the next joint's pre-rotation frame
                B = em.matmul(em.matmul(B, _const_mat(G)), _joint_mat(i + 1,
                                                                    c.revolute[i + 1] == 1.0))
    result = "    return [" + ", ".join(_render(a) for a in out) + "]"
    return "\n".join(head + em.live_lines(result) + [result]) + "\n"


def _compile(c: Chain, what: str) -> Callable[[list[float]], list[float]]:
    # The source holds only float literals and fixed names (nothing from outside the chain).
    namespace: dict[str, object] = {"cos": math.cos, "sin": math.sin}
    exec(compile(_generate(c, what), f"<{what} of a {c.dof}-joint chain>", "exec"), namespace)
    return cast(Callable[[list[float]], list[float]], namespace["fn"])


# Memo of compiled chains keyed by robot identity: Robot holds arrays, so it is not hashable.
# Entries are dropped when their robot is garbage collected.
_CHAINS: dict[int, tuple[weakref.ref[Robot], Chain]] = {}


def chain(robot: Robot) -> Chain:
    """Return the precomputed static chain of ``robot`` (cached per robot object)."""
    key = id(robot)
    hit = _CHAINS.get(key)
    if hit is not None and hit[0]() is robot:
        return hit[1]
    built = _build_chain(robot)

    def forget(_ref: weakref.ref[Robot], k: int = key) -> None:
        _CHAINS.pop(k, None)

    _CHAINS[key] = (weakref.ref(robot, forget), built)
    return built


def _dh_frames(c: Chain, q: FloatArray) -> FloatArray:
    """Return the DH frames ``T_world_frame_i``, i = 0..dof, shape (dof+1, 4, 4).

    The generic numpy chain product: the reference the generated code is tested against.
    """
    q_rev = q * c.revolute
    L = (
        np.cos(q_rev)[:, None, None] * c.L_cos
        + np.sin(q_rev)[:, None, None] * c.L_sin
        + (q - q_rev)[:, None, None] * c.L_slide
        + c.L_const
    )  # (dof, 4, 4): T_{i-1,i}
    n = c.dof
    F = np.empty((n + 1, 4, 4))
    F[0] = c.T_world_base
    for i in range(n):
        np.matmul(F[i], L[i], out=F[i + 1])
    return F


def _blocks(flat: list[float], count: int) -> FloatArray:
    """Homogeneous (count, 4, 4) transforms from their top 3×4 blocks (12 floats each)."""
    T = np.empty((count, 4, 4))
    T[:, :3, :] = np.array(flat).reshape(count, 3, 4)
    T[:, 3, :] = (0.0, 0.0, 0.0, 1.0)
    return T


def body_and_dh_frames(robot: Robot, q: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Return body frames ``T_world_body_i`` (dof, 4, 4) and DH frames (dof+1, 4, 4)."""
    c = chain(robot)
    flat = c.frames_fn(robot.check_q(q).tolist())
    split = 12 * (c.dof + 1)
    return _blocks(flat[split:], c.dof), _blocks(flat[:split], c.dof + 1)


def forward_kinematics(robot: Robot, q: FloatArray) -> FloatArray:
    """DH frames in the world, ``T_world_frame_i`` for i = 0 (base) .. dof, shape (dof+1, 4, 4)."""
    c = chain(robot)
    flat = c.frames_fn(robot.check_q(q).tolist())
    return _blocks(flat[:12 * (c.dof + 1)], c.dof + 1)


def tool_pose(robot: Robot, q: FloatArray) -> FloatArray:
    """Pose of the tool point in the world, ``T_world_tool``, shape (4, 4)."""
    T_world_tool: FloatArray = forward_kinematics(robot, q)[-1] @ chain(robot).T_last_tool
    return T_world_tool


def joint_positions(robot: Robot, q: FloatArray) -> FloatArray:
    """Origins of the DH frames 0..dof in the world, shape (dof+1, 3)."""
    return forward_kinematics(robot, q)[:, :3, 3]


def link_segments_flat(robot: Robot, q: FloatArray) -> list[float]:
    """`link_segments` as plain floats, length 6·dof: per link start (x, y, z), end (x, y, z).

    The control cycle's form: its float guards read it without any numpy round trip.
    """
    return chain(robot).segments_fn(robot.check_q(q).tolist())


def link_segments(robot: Robot, q: FloatArray) -> FloatArray:
    """Capsule axis segment (start, end) of every link in the world, shape (dof, 2, 3).

    Segment i is link i's collision capsule with radius ``robot.radii[i]`` (module docstring).
    """
    seg: FloatArray = np.array(link_segments_flat(robot, q)).reshape(robot.dof, 2, 3)
    return seg


def jacobian(
    robot: Robot,
    q: FloatArray,
    frame: int | None = None,
    p_frame: FloatArray | None = None,
) -> FloatArray:
    """Geometric Jacobian (linear; angular) of a point in the world frame, shape (6, dof).

    frame: DH frame index 0..dof the point is attached to; None means the tool frame.
    p_frame: (3,) the point in that frame [m]; default its origin.
    ``[v_world; w_world] = J @ qd``. Columns of joints that do not move the frame are zero.
    """
    c = chain(robot)
    n = robot.dof
    flat = c.frames_fn(robot.check_q(q).tolist())
    if frame is not None and not 0 <= frame <= n:
        raise ConfigError(f"frame must be in 0..{n} for robot {robot.name!r}, got {frame}")
    p_local = np.zeros(3) if p_frame is None else np.asarray(p_frame, dtype=np.float64)
    if p_local.shape != (3,):
        raise ConfigError(f"p_frame must have shape (3,), got {p_local.shape}")
    if frame is None:
        # The point in DH frame n: through the tool transform first.
        p_local = c.T_last_tool[:3, :3] @ p_local + c.T_last_tool[:3, 3]
        frame = n
    x, y, z = p_local.tolist()
    M = flat[12 * frame:12 * frame + 12]
    px = M[0] * x + M[1] * y + M[2] * z + M[3]
    py = M[4] * x + M[5] * y + M[6] * z + M[7]
    pz = M[8] * x + M[9] * y + M[10] * z + M[11]
    J = np.zeros((6, n))
    cols: list[list[float]] = []
    base = 12 * (n + 1)
    for k in range(frame):
        # Body frame k+1: its z column is joint k's axis, its origin lies on that axis.
        b = base + 12 * k
        zx, zy, zz = flat[b + 2], flat[b + 6], flat[b + 10]
        if c.revolute[k] == 1.0:
            rx, ry, rz = px - flat[b + 3], py - flat[b + 7], pz - flat[b + 11]
            cols.append([zy * rz - zz * ry, zz * rx - zx * rz, zx * ry - zy * rx, zx, zy, zz])
        else:
            cols.append([zx, zy, zz, 0.0, 0.0, 0.0])
    if cols:
        J[:, :frame] = np.array(cols).T
    return J


def rotation_error(R_world_target: FloatArray, R_world_current: FloatArray) -> FloatArray:
    """Rotation vector ``log(R_target · R_currentᵀ)`` in the world frame [rad], shape (3,)."""
    R = R_world_target @ R_world_current.T
    cos_angle = float(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    angle = math.acos(cos_angle)
    axis_sin = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if angle < 1e-9:
        return axis_sin
    if angle > math.pi - 1e-6:
        # sin(angle) ~ 0: recover the axis from the symmetric part, R = 2 a aᵀ − I at angle π.
        k = int(np.argmax(np.diag(R)))
        axis = (R[:, k] + np.eye(3)[:, k]) / math.sqrt(max(2.0 * (1.0 + R[k, k]), 1e-300))
        if float(axis @ axis_sin) < 0.0:
            axis = -axis
        return axis * angle
    return axis_sin * (angle / math.sin(angle))


def reach(robot: Robot) -> float:
    """Upper bound of the distance from the base origin to the tool point over all q [m]."""
    total = 0.0
    for j, (lo, hi) in zip(robot.joints, zip(robot.q_min, robot.q_max, strict=True), strict=True):
        if j.kind == "revolute":
            total += math.hypot(j.a, j.d)
        else:
            total += max(math.hypot(j.a, j.d + lo), math.hypot(j.a, j.d + hi))
    return total + float(np.linalg.norm(robot.T_last_tool[:3, 3]))


def solve_ik(
    robot: Robot,
    p_world_target: FloatArray,
    R_world_target: FloatArray | None = None,
    q0: FloatArray | None = None,
    rng: np.random.Generator | None = None,
    *,
    tol_pos: float = 1e-6,
    tol_rot: float = 1e-6,
    max_iters: int = 150,
    restarts: int = 12,
) -> FloatArray:
    """Joint values inside the limits that put the tool at a target, shape (dof,).

    Damped least squares with Levenberg–Marquardt damping control, joint values clipped to the
    limits after every step, from ``q0`` (default: the middle of the limits) and then from up to
    ``restarts`` random starts drawn with ``rng``.
    p_world_target: (3,) [m]; R_world_target: optional (3, 3) orientation of the tool;
    tol_pos [m], tol_rot [rad]: required residuals.
    Raises UnreachableError naming the target, the best residual and the arm's reach.
    """
    p_t = np.asarray(p_world_target, dtype=np.float64)
    if p_t.shape != (3,) or not np.all(np.isfinite(p_t)):
        raise ConfigError(f"p_world_target must be a finite (3,) vector, got {p_t!r}")
    R_t: FloatArray | None = None
    if R_world_target is not None:
        R_t = np.asarray(R_world_target, dtype=np.float64)
        if R_t.shape != (3, 3) or not np.allclose(R_t @ R_t.T, np.eye(3), atol=1e-6):
            raise ConfigError("R_world_target must be a (3, 3) rotation matrix")
    gen = rng if rng is not None else np.random.default_rng(0)
    starts = [robot.check_q(q0) if q0 is not None else 0.5 * (robot.q_min + robot.q_max)]
    q_lo, q_hi = robot.q_min, robot.q_max

    def residual(q: FloatArray) -> tuple[FloatArray, FloatArray]:
        T = tool_pose(robot, q)
        e_p = p_t - T[:3, 3]
        e_r = rotation_error(R_t, T[:3, :3]) if R_t is not None else np.zeros(3)
        return e_p, e_r

    best_q = starts[0]
    best_pos, best_rot = math.inf, math.inf
    rows = slice(0, 6) if R_t is not None else slice(0, 3)
    for attempt in range(restarts + 1):
        q = np.clip(starts[0] if attempt == 0 else robot.random_q(gen), q_lo, q_hi)
        e_p, e_r = residual(q)
        err = float(e_p @ e_p + e_r @ e_r)
        lam = 1e-2
        for _ in range(max_iters):
            pos, rot = float(np.linalg.norm(e_p)), float(np.linalg.norm(e_r))
            if pos < best_pos or (pos == best_pos and rot < best_rot):
                best_q, best_pos, best_rot = q, pos, rot
            if pos <= tol_pos and rot <= tol_rot:
                return q
            J = jacobian(robot, q)[rows]
            e = np.concatenate([e_p, e_r])[rows]
            dq = J.T @ np.linalg.solve(J @ J.T + lam * np.eye(J.shape[0]), e)
            q_new = np.clip(q + dq, q_lo, q_hi)
            e_p_new, e_r_new = residual(q_new)
            err_new = float(e_p_new @ e_p_new + e_r_new @ e_r_new)
            if err_new < err:
                q, e_p, e_r, err = q_new, e_p_new, e_r_new, err_new
                lam = max(lam * 0.3, 1e-9)
            else:
                lam *= 5.0
                if lam > 1e6:
                    break
    if best_pos <= tol_pos and best_rot <= tol_rot:
        return best_q
    dist = float(np.linalg.norm(p_t - robot.T_world_base[:3, 3]))
    orient = " with the requested orientation" if R_t is not None else ""
    raise UnreachableError(
        f"robot {robot.name!r} cannot reach p_world={np.array2string(p_t, precision=4)}{orient} "
        f"within its joint limits: best position residual {best_pos:.3g} m, orientation "
        f"residual {best_rot:.3g} rad after {restarts + 1} starts (accepted: {tol_pos:g} m, "
        f"{tol_rot:g} rad); the target is {dist:.3f} m from the base, the arm's reach is at "
        f"most {reach(robot):.3f} m"
    )


def ik_2r(l1: float, l2: float, x: float, y: float) -> tuple[FloatArray, FloatArray]:
    """Both elbow branches (θ1, θ2) of the planar 2R arm reaching (x, y) [m] (DESIGN.md §2).

    cos θ2 = (x² + y² − l1² − l2²)/(2 l1 l2); θ1 = atan2(y, x) − atan2(l2 sin θ2, l1 + l2 cos θ2).
    Returns (branch with θ2 ≥ 0, branch with θ2 ≤ 0), each shape (2,) [rad].
    Raises UnreachableError when |cos θ2| > 1 (target outside the annulus |l1 − l2| .. l1 + l2).
    """
    if not (l1 > 0.0 and l2 > 0.0):
        raise ConfigError(f"link lengths must be positive, got l1={l1}, l2={l2}")
    cos2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    if abs(cos2) > 1.0 + 1e-12:
        r = math.hypot(x, y)
        raise UnreachableError(
            f"2R arm (l1={l1} m, l2={l2} m) cannot reach (x, y)=({x}, {y}): distance {r:.4g} m "
            f"is outside the reachable annulus {abs(l1 - l2):.4g} .. {l1 + l2:.4g} m "
            f"(cos θ2 = {cos2:.4g}, |cos θ2| must be ≤ 1)"
        )
    cos2 = min(1.0, max(-1.0, cos2))
    branches = []
    for sign in (1.0, -1.0):
        t2 = sign * math.acos(cos2)
        t1 = math.atan2(y, x) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
        branches.append(np.array([t1, t2]))
    return branches[0], branches[1]


@dataclass(frozen=True)
class LinkLengthViolation:
    """Consecutive joint origins i-1, i are not the DH distance apart.

    link: index i (1..dof); expected, observed: distances [m].
    """

    link: int
    expected: float
    observed: float


def link_lengths(robot: Robot, q: FloatArray) -> FloatArray:
    """DH distance between consecutive frame origins, |o_i − o_{i−1}|, shape (dof,) [m].

    For both conventions this is √(a_i² + d_i²), with d_i + q_i for a prismatic joint (seed
    eq (2), generalised): independent of the revolute joint values.
    """
    qv = robot.check_q(q)
    a = np.array([j.a for j in robot.joints])
    d = np.array([j.d for j in robot.joints])
    prismatic = chain(robot).revolute == 0.0
    lengths: FloatArray = np.hypot(a, d + np.where(prismatic, qv, 0.0))
    return lengths


def check_link_lengths(
    robot: Robot, q: FloatArray, p_joints_observed: FloatArray, tol: float
) -> tuple[LinkLengthViolation, ...]:
    """Check seed eq (2): consecutive observed joint origins keep their DH distance.

    p_joints_observed: (dof+1, 3) frame origins 0..dof in one frame [m] (from FK, the simulator
    or a sensor); tol: allowed |observed − expected| [m]. Returns the violations (empty: holds).
    """
    p = np.asarray(p_joints_observed, dtype=np.float64)
    if p.shape != (robot.dof + 1, 3):
        raise InputDataError(
            f"robot {robot.name!r} has {robot.dof + 1} frame origins, got an array of shape "
            f"{p.shape} (accepted: ({robot.dof + 1}, 3))"
        )
    if not np.all(np.isfinite(p)):
        raise InputDataError("observed joint positions contain non-finite values")
    if not tol >= 0.0:
        raise ConfigError(f"tol must be non-negative, got {tol}")
    expected = link_lengths(robot, q)
    observed = np.linalg.norm(np.diff(p, axis=0), axis=1)
    bad = np.flatnonzero(np.abs(observed - expected) > tol)
    return tuple(
        LinkLengthViolation(
            link=int(i) + 1, expected=float(expected[i]), observed=float(observed[i])
        )
        for i in bad
    )
