"""The voxel safety heat-map (allowed robot speed per voxel) and unknown occupancy from depth.

`build_safety_map` evaluates, for every voxel, the strictest per-hitbox limit of
`pairs.hitbox_limits` for a robot point of radius ``point_radius`` anywhere inside that voxel
(the gap is shrunk by the voxel's half diagonal), so a lookup is conservative for every point.
`occupancy_hitboxes` turns depth points that no hitbox (and no robot link) explains into
UNKNOWN-region capsules: voxel down-sampling, floor removal (RANSAC plane or a height
threshold), DBSCAN clustering (open3d), one principal-axis capsule per cluster. Those
capsules are unmeasured, so the rules give them the ISO 13855 worst-case speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from control.safety.hitboxes import HitboxArrays
from control.safety.pairs import SafetyParams, hitbox_limits
from hri.core.errors import ConfigError, choices
from hri.core.messages import BodyRegion, SafetyMap

FloatArray = NDArray[np.float64]
FloorMethod = Literal["ransac", "z", "none"]
FLOOR_METHODS: tuple[FloorMethod, ...] = ("ransac", "z", "none")
MAP_FREE_SPEED = 100.0
"""Value [m/s] of voxels no hitbox limits (the message needs finite values)."""
_CHUNK = 16384
GAP_TABLE_STEP = 0.002
"""Gap resolution [m] of the heat-map's per-hitbox limit tables (values round down)."""
GAP_TABLE_SIZE = 2501
"""Table length: the infimum, then gaps 0 … 5 m."""


def voxel_centres(origin: FloatArray, shape: tuple[int, int, int],
                  voxel_size: float) -> FloatArray:
    """Return the centres (nx·ny·nz, 3) [m] of the grid's voxels in C order."""
    axes = [origin[i] + voxel_size * (np.arange(shape[i]) + 0.5) for i in range(3)]
    gx, gy, gz = np.meshgrid(*axes, indexing="ij")
    return np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)


def point_limits(points: FloatArray, hb: HitboxArrays, params: SafetyParams, T_r: float,
                 point_radius: float = 0.0, *, isotropic: bool = False) -> FloatArray:
    """Return the allowed speed (P,) [m/s] of a robot point (sphere of point_radius) at points.

    The direct computation the heat-map approximates; MAP_FREE_SPEED without hitboxes.
    isotropic: ignore the direction (closing speed = full endpoint speed), so the value holds
    for every point near this one, not just this one (the heat-map needs that).
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    out = np.full(pts.shape[0], MAP_FREE_SPEED)
    if not len(hb):
        return out
    ab = hb.p1 - hb.p0  # (H, 3)
    den = np.einsum("hk,hk->h", ab, ab)
    den_safe = np.where(den > 1e-18, den, 1.0)
    for lo in range(0, pts.shape[0], _CHUNK):
        p = pts[lo:lo + _CHUNK, None, :]  # (P, 1, 3)
        t = np.clip(np.einsum("phk,hk->ph", p - hb.p0[None], ab) / den_safe, 0.0, 1.0)
        t = np.where(den > 1e-18, t, 0.0)
        diff = p - (hb.p0[None] + t[..., None] * ab[None])
        dist = np.sqrt(np.einsum("phk,phk->ph", diff, diff))
        normal = (np.zeros_like(diff) if isotropic
                  else diff / np.where(dist > 1e-12, dist, np.inf)[..., None])
        gap = dist - hb.radius[None, :] - point_radius
        lim = hitbox_limits(gap, normal, hb, params, T_r)
        out[lo:lo + _CHUNK] = np.minimum(lim.min(axis=1), MAP_FREE_SPEED)
    return out


def build_safety_map(hb: HitboxArrays, params: SafetyParams, *, origin: FloatArray,
                     shape: tuple[int, int, int], voxel_size: float, point_radius: float = 0.0,
                     seq: int = 0) -> SafetyMap:
    """Build the heat-map over a grid (origin (3,) [m], shape voxels, voxel_size [m]).

    Each voxel holds the allowed speed of a robot point of radius point_radius anywhere in it,
    for perception as old as ``params.max_perception_age_s`` (the map is reused until then).
    Stored as float32 rounded down, so a lookup never exceeds the exact value.
    """
    if not voxel_size > 0.0:
        raise ConfigError(f"voxel_size must be > 0 m, got {voxel_size}")
    if len(shape) != 3 or any(int(n) < 1 for n in shape):
        raise ConfigError(f"grid shape must be three positive counts, got {shape}")
    o = np.asarray(origin, dtype=np.float64)
    centres = voxel_centres(o, shape, voxel_size)
    half_diag = voxel_size * math.sqrt(3.0) / 2.0
    T_r = params.reaction_time(params.max_perception_age_s)
    # Isotropic: the direction from a hitbox varies inside a voxel, the speed bound must not.
    values = _tabled_point_limits(centres, hb, params, T_r, point_radius + half_diag)
    f32 = values.astype(np.float32)
    f32 = np.where(f32.astype(np.float64) > values, np.nextafter(f32, np.float32(0.0)), f32)
    return SafetyMap(stamp_s=hb.stamp_s, origin=o, voxel_size=voxel_size,
                     allowed_speed=f32.reshape(shape), seq=seq)


def _tabled_point_limits(points: FloatArray, hb: HitboxArrays, params: SafetyParams,
                         T_r: float, point_radius: float) -> FloatArray:
    """`point_limits(..., isotropic=True)` rounded down through a per-hitbox gap table.

    Isotropic, a hitbox's limit depends on the gap alone and never decreases with it, so the
    value at the table gap just below the true one is a lower bound (at most GAP_TABLE_STEP
    of gap lost); gaps below 0 take the limit's infimum (the contact speed or 0), gaps past
    the table its last entry.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    out = np.full(pts.shape[0], MAP_FREE_SPEED)
    if not len(hb):
        return out
    table_gaps = np.concatenate([[-1e3], np.arange(GAP_TABLE_SIZE - 1) * GAP_TABLE_STEP])
    zero_normal = np.zeros((GAP_TABLE_SIZE, len(hb), 3))
    table = hitbox_limits(np.repeat(table_gaps[:, None], len(hb), axis=1), zero_normal, hb,
                          params, T_r).T  # (H, K)
    table = np.minimum(table, MAP_FREE_SPEED)
    rows = np.arange(len(hb))[None, :]
    ab = hb.p1 - hb.p0
    den = np.einsum("hk,hk->h", ab, ab)
    den_safe = np.where(den > 1e-18, den, 1.0)
    for lo in range(0, pts.shape[0], _CHUNK):
        p = pts[lo:lo + _CHUNK, None, :]
        t = np.minimum(np.maximum(np.einsum("phk,hk->ph", p - hb.p0[None], ab) / den_safe,
                                  0.0), 1.0) * (den > 1e-18)
        diff = p - (hb.p0[None] + t[..., None] * ab[None])
        gap = np.sqrt(np.einsum("phk,phk->ph", diff, diff)) - hb.radius[None, :] - point_radius
        idx = np.floor(gap * (1.0 / GAP_TABLE_STEP)).astype(np.int64) + 1
        idx = np.minimum(np.maximum(idx, 0), GAP_TABLE_SIZE - 1)
        out[lo:lo + _CHUNK] = table[rows, idx].min(axis=1)
    return out


def lookup(safety_map: SafetyMap, points: FloatArray, outside: float = 0.0) -> FloatArray:
    """Look up the allowed speed (P,) [m/s] at points (P, 3); outside the grid: ``outside``.

    The default 0 is fail-safe: size the grid to cover everything the arm can reach.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    grid = safety_map.allowed_speed
    shape = np.array(grid.shape)
    idx = np.floor((pts - safety_map.origin) * (1.0 / safety_map.voxel_size)).astype(np.int64)
    # Negative indices wrap to huge unsigned values, so one comparison checks both ends.
    inside = np.all(idx.astype(np.uint64) < shape.astype(np.uint64), axis=1)
    flat = idx @ np.array([grid.shape[1] * grid.shape[2], grid.shape[2], 1])
    values = grid.reshape(-1)[np.where(inside, flat, 0)].astype(np.float64)
    result: FloatArray = np.where(inside, values, outside)
    return result


@dataclass(frozen=True)
class OccupancyParams:
    """Depth-cloud occupancy settings (metres).

    voxel_size: down-sampling voxel; floor: "ransac" (largest plane within max_floor_tilt_deg of
    horizontal, and below floor_z_max), "z" (drop points below floor_z_max) or "none" (a
    background model removes the floor, `control.safety.occupancy`);
    floor_distance: RANSAC inlier distance, also the band above the plane that is dropped;
    explained_margin: points within a hitbox's or an excluded capsule's radius plus this are
    explained; dbscan_eps / dbscan_min_points: DBSCAN; min_cluster_points: smaller clusters
    are noise; min_radius: smallest capsule radius (a depth camera sees only the front
    surface of a body); seed: RANSAC seed (open3d's own generator).
    """

    voxel_size: float = 0.03
    floor: FloorMethod = "ransac"
    floor_z_max: float = 0.05
    floor_distance: float = 0.02
    ransac_iterations: int = 200
    max_floor_tilt_deg: float = 10.0
    explained_margin: float = 0.05
    dbscan_eps: float = 0.08
    dbscan_min_points: int = 8
    min_cluster_points: int = 15
    min_radius: float = 0.1
    seed: int = 0

    def __post_init__(self) -> None:
        if self.floor not in FLOOR_METHODS:
            raise ConfigError(f"floor method {self.floor!r} is not one of "
                              f"{choices(FLOOR_METHODS)}")
        for name in ("voxel_size", "floor_distance", "dbscan_eps"):
            if not getattr(self, name) > 0.0:
                raise ConfigError(f"occupancy {name} must be > 0 m, got {getattr(self, name)}")


def near_capsules(pts: FloatArray, p0: FloatArray, p1: FloatArray, radius: FloatArray
                   ) -> NDArray[np.bool_]:
    """Return which points lie within some capsule (radius already includes any margin)."""
    near = np.zeros(pts.shape[0], dtype=bool)
    for a, b, r in zip(p0, p1, radius, strict=True):
        ab = b - a
        den = float(ab @ ab)
        t = np.clip((pts - a) @ ab / den, 0.0, 1.0) if den > 1e-18 else np.zeros(len(pts))
        d = np.linalg.norm(pts - (a + t[:, None] * ab), axis=1)
        near |= d <= r
    return near


def remove_floor(points: FloatArray, params: OccupancyParams) -> FloatArray:
    """Return the points (M, 3) [m] left after dropping the floor (see `OccupancyParams.floor`)."""
    import open3d as o3d  # heavy; only the occupancy path needs it

    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if params.floor == "none":
        return pts
    keep = pts[:, 2] > params.floor_z_max
    if params.floor == "ransac" and pts.shape[0] >= 3:
        low = pts[pts[:, 2] <= params.floor_z_max + params.floor_distance]
        if low.shape[0] >= 3:
            o3d.utility.random.seed(params.seed)
            cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(low))
            plane, _ = cloud.segment_plane(params.floor_distance, 3, params.ransac_iterations)
            normal = np.asarray(plane[:3], dtype=np.float64)
            norm = float(np.linalg.norm(normal))
            tilt = math.degrees(math.acos(min(1.0, abs(normal[2]) / norm))) if norm else 90.0
            if tilt <= params.max_floor_tilt_deg:
                sign = 1.0 if normal[2] > 0 else -1.0
                height = sign * (pts @ normal + float(plane[3])) / norm  # signed, up positive
                keep = height > params.floor_distance
    result: FloatArray = pts[keep]
    return result


def occupancy_hitboxes(points_world: FloatArray, people: HitboxArrays, params: OccupancyParams,
                       *, stamp_s: float, exclude_p0: FloatArray | None = None,
                       exclude_p1: FloatArray | None = None,
                       exclude_radius: FloatArray | None = None) -> HitboxArrays:
    """Return UNKNOWN-region capsules for depth points (N, 3) [m, world] nothing else explains.

    people: the skeleton hitboxes; exclude_*: other known capsules (robot links, fixtures),
    (m, 3), (m, 3), (m,). One capsule per DBSCAN cluster (`cluster_capsules`).
    """
    import open3d as o3d  # heavy; only the occupancy path needs it

    pts = np.asarray(points_world, dtype=np.float64).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if pts.shape[0] == 0:
        return HitboxArrays.empty(stamp_s)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    pts = np.asarray(cloud.voxel_down_sample(params.voxel_size).points, dtype=np.float64)
    pts = remove_floor(pts, params)
    m = params.explained_margin
    if len(people) and pts.shape[0]:
        pts = pts[~near_capsules(pts, people.p0, people.p1, people.radius + m)]
    if exclude_p0 is not None and exclude_p1 is not None and exclude_radius is not None \
            and pts.shape[0]:
        pts = pts[~near_capsules(pts, np.asarray(exclude_p0), np.asarray(exclude_p1),
                                  np.asarray(exclude_radius) + m)]
    return cluster_capsules(pts, params, stamp_s=stamp_s)


def cluster_capsules(points: FloatArray, params: OccupancyParams, *, stamp_s: float,
                     extra: FloatArray | None = None) -> HitboxArrays:
    """Return one UNKNOWN capsule per DBSCAN cluster of points (N, 3) [m, world].

    Axis along the cluster's principal direction over its extent, radius the largest distance
    of a point from that axis plus half a voxel (at least min_radius); clusters smaller than
    min_cluster_points are noise. extra: (N, k, 3) further points per input point that the
    capsule of its cluster must also cover (e.g. the unseen stretch behind a depth point).
    """
    import open3d as o3d  # heavy; only the occupancy path needs it

    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if pts.shape[0] < params.min_cluster_points:
        return HitboxArrays.empty(stamp_s)
    rest = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    labels = np.asarray(rest.cluster_dbscan(params.dbscan_eps, params.dbscan_min_points,
                                            print_progress=False))
    p0s, p1s, radii = [], [], []
    for label in range(int(labels.max()) + 1 if labels.size else 0):
        members = labels == label
        if int(members.sum()) < params.min_cluster_points:
            continue
        cluster = pts[members] if extra is None else np.concatenate(
            [pts[members], np.asarray(extra)[members].reshape(-1, 3)])
        centre = cluster.mean(axis=0)
        _, _, vt = np.linalg.svd(cluster - centre, full_matrices=False)
        axis = vt[0]
        along = (cluster - centre) @ axis
        a, b = centre + along.min() * axis, centre + along.max() * axis
        perp = (cluster - centre) - along[:, None] * axis
        radius = max(float(np.linalg.norm(perp, axis=1).max()) + params.voxel_size / 2,
                     params.min_radius)
        p0s.append(a)
        p1s.append(b)
        radii.append(radius)
    if not radii:
        return HitboxArrays.empty(stamp_s)
    n = len(radii)
    z3 = np.zeros((n, 3))
    return HitboxArrays(p0=np.array(p0s), p1=np.array(p1s), radius=np.array(radii),
                        region=np.full(n, int(BodyRegion.UNKNOWN), dtype=np.int64), v0=z3,
                        v1=z3.copy(), speed_sigma=np.zeros(n), measured=np.zeros(n, bool),
                        track_id=np.full(n, -1, dtype=np.int64), stamp_s=stamp_s)
