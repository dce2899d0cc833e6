"""Peak finding and PAF grouping on synthetic heatmaps/PAFs drawn by the test itself."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.pose.decode import DecodeParams, bilinear, decode, find_peaks
from perception.pose.skeleton import (
    LIMB_PAF_CHANNELS,
    LIMBS,
    N_HEATMAPS,
    N_PAF_CHANNELS,
    N_PARTS,
    CocoPart,
)

# A standing person in cell units around the origin (x right, y down); ~22 cells tall.
P = CocoPart
TEMPLATE = {
    P.NOSE: (0.0, -9.0), P.NECK: (0.0, -6.5), P.R_SHOULDER: (-2.5, -6.3),
    P.R_ELBOW: (-3.2, -3.3), P.R_WRIST: (-3.6, -0.4), P.L_SHOULDER: (2.5, -6.3),
    P.L_ELBOW: (3.2, -3.3), P.L_WRIST: (3.6, -0.4), P.R_HIP: (-1.5, 0.5),
    P.R_KNEE: (-1.7, 5.5), P.R_ANKLE: (-1.8, 10.5), P.L_HIP: (1.5, 0.5),
    P.L_KNEE: (1.7, 5.5), P.L_ANKLE: (1.8, 10.5), P.R_EYE: (-0.6, -9.6),
    P.L_EYE: (0.6, -9.6), P.R_EAR: (-1.3, -9.3), P.L_EAR: (1.3, -9.3),
}


def person_at(cx: float, cy: float, scale: float = 1.0) -> np.ndarray:
    """(18, 2) cell coordinates of the template person."""
    xy = np.array([TEMPLATE[CocoPart(k)] for k in range(N_PARTS)])
    return np.asarray(xy * scale + np.array([cx, cy]))


def render(people: list[np.ndarray], h: int, w: int, sigma: float = 0.8,
           limb_width: float = 0.7) -> tuple[np.ndarray, np.ndarray]:
    """Ground-truth-style maps: Gaussian per part, unit vectors along each limb (averaged)."""
    yy, xx = np.mgrid[0:h, 0:w].astype(float)
    heat = np.zeros((N_HEATMAPS, h, w))
    paf = np.zeros((N_PAF_CHANNELS, h, w))
    count = np.zeros((len(LIMBS), h, w))
    for xy in people:
        for k in range(N_PARTS):
            g = np.exp(-((xx - xy[k, 0]) ** 2 + (yy - xy[k, 1]) ** 2) / (2 * sigma**2))
            heat[k] = np.maximum(heat[k], g)
        for li, ((a, b), (cx, cy)) in enumerate(zip(LIMBS, LIMB_PAF_CHANNELS, strict=True)):
            d = xy[b] - xy[a]
            length = np.linalg.norm(d)
            u = d / length
            rx, ry = xx - xy[a, 0], yy - xy[a, 1]
            along = rx * u[0] + ry * u[1]
            across = np.abs(-rx * u[1] + ry * u[0])
            mask = (along >= -0.5) & (along <= length + 0.5) & (across <= limb_width)
            paf[cx][mask] += u[0]
            paf[cy][mask] += u[1]
            count[li][mask] += 1
    for li, (cx, cy) in enumerate(LIMB_PAF_CHANNELS):
        nz = count[li] > 0
        paf[cx][nz] /= count[li][nz]
        paf[cy][nz] /= count[li][nz]
    heat[N_PARTS] = np.clip(1 - heat[:N_PARTS].max(axis=0), 0, 1)
    return heat.astype(np.float32), paf.astype(np.float32)


def match(found: list[np.ndarray], truth: list[np.ndarray]) -> list[float]:
    """For each true person, the max keypoint error of the closest found person (cells)."""
    errors = []
    for t in truth:
        errors.append(min(float(np.nanmax(np.linalg.norm(f - t, axis=1))) for f in found))
    return errors


def test_two_people_with_crossing_forearms_are_separated() -> None:
    a = person_at(14.0, 16.0)
    b = person_at(21.5, 16.5)
    # A's left wrist reaches past B's right wrist: the forearms cross.
    a[P.L_WRIST] = (20.0, 13.0)
    b[P.R_WRIST] = (15.5, 13.5)
    heat, paf = render([a, b], h=30, w=36)
    people = decode(heat, paf)
    assert len(people) == 2
    found = [p.xy for p in people]
    assert all(p.xy.shape == (N_PARTS, 2) for p in people)
    assert all(int(np.isfinite(p.xy[:, 0]).sum()) == N_PARTS for p in people)
    errors = match(found, [a, b])
    assert max(errors) < 0.35, errors
    # Each found person is one true person, not a mix: its wrists belong to the same truth.
    for f in found:
        owner = np.argmin([np.nanmean(np.linalg.norm(f - t, axis=1)) for t in (a, b)])
        truth = (a, b)[owner]
        assert np.linalg.norm(f[P.L_WRIST] - truth[P.L_WRIST]) < 0.35
        assert np.linalg.norm(f[P.R_WRIST] - truth[P.R_WRIST]) < 0.35


@settings(max_examples=25, deadline=None)
@given(cx=st.floats(8.0, 20.0), cy=st.floats(12.5, 16.0), scale=st.floats(0.8, 1.2))
def test_single_person_is_recovered_anywhere(cx: float, cy: float, scale: float) -> None:
    truth = person_at(cx, cy, scale)  # at least 1.5 cells from every border
    heat, paf = render([truth], h=32, w=28)
    people = decode(heat, paf)
    assert len(people) == 1
    assert max(match([people[0].xy], [truth])) < 0.35
    assert np.all(people[0].part_score > 0.5)


@settings(max_examples=30, deadline=None)
@given(x=st.floats(2.0, 13.0), y=st.floats(2.0, 9.0), sigma=st.floats(0.7, 1.5))
def test_peak_refinement_is_sub_cell(x: float, y: float, sigma: float) -> None:
    yy, xx = np.mgrid[0:12, 0:16].astype(float)
    heat = np.zeros((N_HEATMAPS, 12, 16), dtype=np.float32)
    heat[3] = np.exp(-((xx - x) ** 2 + (yy - y) ** 2) / (2 * sigma**2))
    peaks = find_peaks(heat, 0.1)
    assert peaks.part.tolist() == [3]
    assert np.linalg.norm(peaks.xy[0] - (x, y)) < 0.2
    assert 0.6 < peaks.score[0] <= 1.0


@settings(max_examples=30, deadline=None)
@given(ax=st.floats(-1, 1), ay=st.floats(-1, 1), c=st.floats(-5, 5),
       x=st.floats(0, 9), y=st.floats(0, 6))
def test_bilinear_is_exact_on_affine_fields(ax: float, ay: float, c: float, x: float,
                                            y: float) -> None:
    yy, xx = np.mgrid[0:7, 0:10].astype(float)
    field = ax * xx + ay * yy + c
    got = bilinear(field, np.array([x]), np.array([y]))
    assert got[0] == pytest.approx(ax * x + ay * y + c, abs=1e-9)


def test_no_person_in_empty_maps() -> None:
    heat = np.zeros((N_HEATMAPS, 20, 20), dtype=np.float32)
    paf = np.zeros((N_PAF_CHANNELS, 20, 20), dtype=np.float32)
    assert decode(heat, paf) == []


def test_limb_without_paf_support_is_not_joined() -> None:
    truth = person_at(14.0, 14.0)
    heat, paf = render([truth], h=28, w=28)
    # Parts without any affinity field between them are never joined into a person.
    paf[:] = 0.0
    people = decode(heat, paf)
    assert people == []


def test_bad_maps_are_rejected_with_a_clear_message() -> None:
    heat = np.zeros((N_HEATMAPS, 10, 10), dtype=np.float32)
    paf = np.zeros((N_PAF_CHANNELS, 10, 10), dtype=np.float32)
    heat[2, 3, 3] = np.nan
    with pytest.raises(InputDataError, match="heatmaps contains NaN"):
        decode(heat, paf)
    with pytest.raises(InputDataError, match=r"pafs has shape \(38, 10\); expected \(38, h, w\)"):
        decode(np.zeros_like(paf[:19]), paf[:, 0])
    with pytest.raises(InputDataError, match="must match"):
        decode(np.zeros((19, 10, 12), np.float32), paf)
    with pytest.raises(InputDataError, match="peak_threshold"):
        DecodeParams(peak_threshold=0.0)


def test_mirrored_parts_swap_left_and_right_only() -> None:
    from perception.pose.skeleton import MIRRORED

    mirrored = np.asarray(MIRRORED)
    assert np.array_equal(mirrored[mirrored], np.arange(N_PARTS))  # an involution
    for part in CocoPart:
        other = CocoPart(MIRRORED[part])
        if part.name.startswith(("L_", "R_")):
            assert other.name[2:] == part.name[2:] and other.name[0] != part.name[0]
        else:
            assert other == part
