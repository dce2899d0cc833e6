"""Bottom-up decoding of the network output: heatmap peaks, PAF limb scores, people.

Peaks are found at network resolution with 3x3 non-maximum suppression and a quadratic
sub-cell refinement; each limb's candidate pairs are scored at once (line integral of the PAF
along the segment, bilinear samples) and matched greedily; people are assembled along the
limb tree as in OpenPose. Coordinates here are in network output cells (x right, y down, cell
centres at integers); the estimator maps them to image pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hri.core.errors import InputDataError
from perception.pose.skeleton import (
    LIMB_PAF_CHANNELS,
    LIMBS,
    N_PAF_CHANNELS,
    N_PARTS,
    N_TREE_LIMBS,
)


@dataclass(frozen=True)
class DecodeParams:
    """Thresholds of peak finding and grouping (OpenPose's defaults where they exist).

    peak_threshold: minimum heatmap value of a part. paf_threshold: minimum PAF projection of a
    sample for it to count. paf_samples: samples along a limb. min_sample_fraction: fraction of
    samples above paf_threshold for a limb to be kept. min_parts, min_mean_score: a person
    needs that many parts and that mean score per part.
    """

    peak_threshold: float = 0.1
    paf_threshold: float = 0.05
    paf_samples: int = 10
    min_sample_fraction: float = 0.8
    min_parts: int = 4
    min_mean_score: float = 0.4

    def __post_init__(self) -> None:
        if not 0.0 < self.peak_threshold < 1.0:
            raise InputDataError(f"peak_threshold {self.peak_threshold} must be in (0, 1)")
        if self.paf_samples < 2:
            raise InputDataError(f"paf_samples {self.paf_samples} must be >= 2")
        if not 0.0 < self.min_sample_fraction <= 1.0:
            raise InputDataError(
                f"min_sample_fraction {self.min_sample_fraction} must be in (0, 1]")
        if self.min_parts < 1:
            raise InputDataError(f"min_parts {self.min_parts} must be >= 1")


@dataclass(frozen=True)
class Peaks:
    """All part candidates of one image: part (n,) int, xy (n, 2) cells, score (n,)."""

    part: np.ndarray
    xy: np.ndarray
    score: np.ndarray


@dataclass(frozen=True)
class PersonParts:
    """One grouped person in cell coordinates: xy (18, 2) NaN if missing, score (18,) 0."""

    xy: np.ndarray
    part_score: np.ndarray
    score: float


def check_maps(heatmaps: np.ndarray, pafs: np.ndarray) -> None:
    """Raise InputDataError unless heatmaps (>=18, h, w) and pafs (38, h, w) are finite."""
    for name, arr, channels in (("heatmaps", heatmaps, N_PARTS), ("pafs", pafs, N_PAF_CHANNELS)):
        if not isinstance(arr, np.ndarray) or arr.ndim != 3 or arr.shape[0] < channels:
            shape = getattr(arr, "shape", None)
            raise InputDataError(
                f"{name} has shape {shape}; expected ({channels}{'+' if name == 'heatmaps' else ''}"
                ", h, w)")
        if not np.all(np.isfinite(arr)):
            raise InputDataError(f"{name} contains NaN or infinite values")
    if heatmaps.shape[1:] != pafs.shape[1:]:
        raise InputDataError(
            f"heatmaps are {heatmaps.shape[1:]} cells but pafs {pafs.shape[1:]}; must match")


def find_peaks(heatmaps: np.ndarray, threshold: float) -> Peaks:
    """Local maxima (3x3) above threshold of the 18 part channels, refined to sub-cell.

    heatmaps: (>=18, h, w); only the first 18 channels (parts) are used.
    """
    hm = np.asarray(heatmaps[:N_PARTS], dtype=np.float32)
    h, w = hm.shape[1:]
    low = np.full((N_PARTS, h + 2, w + 2), -np.inf, dtype=np.float32)
    low[:, 1:-1, 1:-1] = hm
    is_peak = hm > threshold
    # >= all 8 neighbours; a plateau keeps only its first cell in raster order, so a peak is
    # strictly above its left, upper-left, upper and upper-right neighbours.
    for oy, ox in _NEIGHBOURS:
        neighbour = low[:, 1 + oy:1 + oy + h, 1 + ox:1 + ox + w]
        is_peak &= (hm > neighbour) if (oy, ox) in _BEFORE else (hm >= neighbour)
    part, yi, xi = np.nonzero(is_peak)
    score = hm[part, yi, xi].astype(np.float64)
    # Quadratic fit through the neighbours along x and y; a border peak stays on its cell.
    c = low[part, yi + 1, xi + 1]
    dx = _parabola_offset(low[part, yi + 1, xi], c, low[part, yi + 1, xi + 2])
    dy = _parabola_offset(low[part, yi, xi + 1], c, low[part, yi + 2, xi + 1])
    xy = np.stack([xi + dx, yi + dy], axis=1).astype(np.float64)
    return Peaks(part=part.astype(np.int64), xy=xy, score=score)


_NEIGHBOURS = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))
_BEFORE = frozenset({(0, -1), (-1, -1), (-1, 0), (-1, 1)})


def _parabola_offset(left: np.ndarray, centre: np.ndarray, right: np.ndarray) -> np.ndarray:
    # A missing neighbour (-inf, outside the map) means no refinement along that axis.
    ok = np.isfinite(left) & np.isfinite(right)
    left = np.where(ok, left, centre)
    right = np.where(ok, right, centre)
    denom = left - 2.0 * centre + right
    with np.errstate(divide="ignore", invalid="ignore"):
        off = np.where(denom < 0.0, 0.5 * (left - right) / denom, 0.0)
    return np.clip(off, -0.5, 0.5).astype(np.float64)


def bilinear(field: np.ndarray, x: np.ndarray, y: np.ndarray,
             channel: np.ndarray | None = None) -> np.ndarray:
    """Sample field at float cell coordinates x, y (equal shapes), clamped inside.

    field: (h, w), or (C, h, w) with `channel` an int array broadcastable to x's shape.
    """
    h, w = field.shape[-2:]
    x = np.clip(x, 0.0, w - 1.0)
    y = np.clip(y, 0.0, h - 1.0)
    x0 = np.minimum(x.astype(np.int64), max(w - 2, 0))
    y0 = np.minimum(y.astype(np.int64), max(h - 2, 0))
    x1 = np.minimum(x0 + 1, w - 1)
    y1 = np.minimum(y0 + 1, h - 1)
    fx = x - x0
    fy = y - y0
    if channel is None:
        f = field[np.newaxis]
        c = np.zeros_like(x0)
    else:
        f = field
        c = np.broadcast_to(channel, x0.shape)
    top = f[c, y0, x0] * (1.0 - fx) + f[c, y0, x1] * fx
    bottom = f[c, y1, x0] * (1.0 - fx) + f[c, y1, x1] * fx
    return np.asarray(top * (1.0 - fy) + bottom * fy)


@dataclass(frozen=True)
class LimbCandidates:
    """Every candidate limb of one image, flat over all limb types.

    a, b: (m,) peak indices of the limb's two parts; limb: (m,) index into LIMBS; score: (m,)
    PAF score; valid: (m,) passes the sample-fraction and positive-score criteria.
    """

    a: np.ndarray
    b: np.ndarray
    limb: np.ndarray
    score: np.ndarray
    valid: np.ndarray


_PAF_CHANNELS = np.asarray(LIMB_PAF_CHANNELS, dtype=np.int64)  # (19, 2)


def score_limbs(peaks: Peaks, pafs: np.ndarray, params: DecodeParams) -> LimbCandidates:
    """PAF line integral of every (part A, part B) candidate pair of every limb at once.

    The score is the mean projection of the field on the unit segment, minus a penalty for
    limbs longer than half the map height (OpenPose's criterion).
    """
    by_part = [np.nonzero(peaks.part == p)[0] for p in range(N_PARTS)]
    a_list, b_list, limb_list = [], [], []
    for li, (part_a, part_b) in enumerate(LIMBS):
        ca, cb = by_part[part_a], by_part[part_b]
        if ca.size and cb.size:
            a_list.append(np.repeat(ca, cb.size))
            b_list.append(np.tile(cb, ca.size))
            limb_list.append(np.full(ca.size * cb.size, li, dtype=np.int64))
    if not a_list:
        empty = np.zeros(0, dtype=np.int64)
        return LimbCandidates(empty, empty, empty, np.zeros(0), np.zeros(0, dtype=bool))
    a = np.concatenate(a_list)
    b = np.concatenate(b_list)
    limb = np.concatenate(limb_list)
    a_xy = peaks.xy[a]
    vec = peaks.xy[b] - a_xy  # (m, 2)
    length = np.linalg.norm(vec, axis=1)
    safe = np.maximum(length, 1e-9)
    unit = vec / safe[:, None]
    t = np.linspace(0.0, 1.0, params.paf_samples)
    px = a_xy[:, 0:1] + t * vec[:, 0:1]  # (m, n)
    py = a_xy[:, 1:2] + t * vec[:, 1:2]
    channels = _PAF_CHANNELS[limb]
    proj = (bilinear(pafs, px, py, channels[:, 0:1]) * unit[:, 0:1]
            + bilinear(pafs, px, py, channels[:, 1:2]) * unit[:, 1:2])
    map_h = pafs.shape[1]
    score = proj.mean(axis=1) + np.minimum(0.5 * map_h / safe - 1.0, 0.0)
    frac = (proj > params.paf_threshold).mean(axis=1)
    valid = (frac >= params.min_sample_fraction) & (score > 0.0) & (length > 1e-9)
    return LimbCandidates(a=a, b=b, limb=limb, score=score, valid=valid)


def match_limbs(cands: LimbCandidates) -> list[tuple[int, int, int, float]]:
    """Greedy disjoint matching per limb type: (limb, peak a, peak b, score) tuples.

    In limb order, best score first within a limb; a peak joins at most one limb of a type.
    """
    idx = np.nonzero(cands.valid)[0]
    order = idx[np.lexsort((-cands.score[idx], cands.limb[idx]))]
    out: list[tuple[int, int, int, float]] = []
    used: set[tuple[int, int]] = set()  # (limb, peak) already connected by that limb
    for k in order.tolist():  # candidate limbs: tens, not pixels
        li, a, b = int(cands.limb[k]), int(cands.a[k]), int(cands.b[k])
        if (li, a) in used or (li, b) in used:
            continue
        used.add((li, a))
        used.add((li, b))
        out.append((li, a, b, float(cands.score[k])))
    return out


def group_people(peaks: Peaks, pafs: np.ndarray, params: DecodeParams) -> list[PersonParts]:
    """Assemble people from part candidates and PAFs (38, h, w), best score first."""
    # people[k]: (18,) global peak index or -1; totals[k]: summed score.
    people: list[np.ndarray] = []
    totals: list[float] = []
    owner = np.full(len(peaks.part), -1, dtype=np.int64)  # peak -> person index
    for limb_idx, ga, gb, s in match_limbs(score_limbs(peaks, pafs, params)):
        part_a, part_b = LIMBS[limb_idx]
        pa, pb = int(owner[ga]), int(owner[gb])
        if pa >= 0 and pb >= 0:
            if pa != pb and not np.any((people[pa] >= 0) & (people[pb] >= 0)):
                # Two partial people joined by this limb: merge pb into pa.
                people[pa] = np.where(people[pa] >= 0, people[pa], people[pb])
                totals[pa] += totals[pb] + s
                owner[owner == pb] = pa
                people[pb] = np.full(N_PARTS, -1, dtype=np.int64)
                totals[pb] = -np.inf
            continue
        if pa >= 0 or pb >= 0:
            k = pa if pa >= 0 else pb
            missing = int(part_b) if pa >= 0 else int(part_a)
            new_peak = gb if pa >= 0 else ga
            if people[k][missing] < 0:
                people[k][missing] = new_peak
                owner[new_peak] = k
                totals[k] += float(peaks.score[new_peak]) + s
            continue
        if limb_idx >= N_TREE_LIMBS:
            continue  # redundant links only complete existing people
        person = np.full(N_PARTS, -1, dtype=np.int64)
        person[part_a], person[part_b] = ga, gb
        owner[ga] = owner[gb] = len(people)
        people.append(person)
        totals.append(float(peaks.score[ga] + peaks.score[gb]) + s)
    result: list[PersonParts] = []
    for person, total in zip(people, totals, strict=True):
        found = person >= 0
        n = int(found.sum())
        if n < params.min_parts or total / n < params.min_mean_score:
            continue
        xy = np.full((N_PARTS, 2), np.nan)
        part_score = np.zeros(N_PARTS)
        xy[found] = peaks.xy[person[found]]
        part_score[found] = peaks.score[person[found]]
        result.append(PersonParts(xy=xy, part_score=part_score, score=float(total)))
    result.sort(key=lambda p: -p.score)
    return result


def decode(heatmaps: np.ndarray, pafs: np.ndarray,
           params: DecodeParams | None = None) -> list[PersonParts]:
    """Heatmaps (19, h, w) and PAFs (38, h, w) -> people in cell coordinates."""
    check_maps(heatmaps, pafs)
    p = params if params is not None else DecodeParams()
    return group_people(find_peaks(heatmaps, p.peak_threshold), pafs, p)
