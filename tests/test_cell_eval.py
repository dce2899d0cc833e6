"""`hri eval cell` and `[safety].profile`: a cell's safety node calibrates with its own errors."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from control.safety.profile import DEFAULT_PROFILE, load_profile
from hri.core.errors import ConfigError
from hri.evaluation.cell import evaluate_cell, played_frames
from hri.pipeline.config import DEFAULT_CELL_PROFILE, CellConfig, from_mapping, load_cell_config
from hri.pipeline.nodes.safety import profile_mismatch, safety_calibration
from hri.pipeline.nodes.source import SourceItem
from perception.recording import RigFrame

REPO = Path(__file__).resolve().parents[1]
CELL = REPO / "configs" / "cell.toml"


def _bounce(n_frames: int, ticks: int, fps: float = 60.0) -> list[SourceItem]:
    """Source items of a bounce loop over n_frames recorded frames (as `RecordingSource`)."""
    order = list(range(n_frames))
    seq: list[tuple[int, int]] = [(i, 1) for i in order]
    forward = True
    while len(seq) < ticks:
        forward = not forward
        part = order[::-1][1:] if not forward else order[1:]
        seq += [(i, 1 if forward else -1) for i in part]
    return [SourceItem(RigFrame(views={}, stamp_s=t / fps, frame_index=i), t, d)
            for t, (i, d) in enumerate(seq[:ticks])]


def test_played_frames_take_every_nth_tick_and_skip_the_settling_after_a_reversal() -> None:
    items = _bounce(10, 40)
    out = list(played_frames(iter(items), every=3, ticks=40, settle_s=4 / 60.0))
    assert [p.frame.frame_index for p in out] == [items[t].frame.frame_index
                                                  for t in range(0, 40, 3)]
    # backwards frames carry direction -1: their reference velocity is negated
    assert [p.direction for p in out] == [items[t].direction for t in range(0, 40, 3)]
    # the play direction reverses at ticks 10 (index 8 backwards), 19 (index 1 forwards), 28
    # and 37: frames within 4 ticks after each are stepped but not scored
    unscored = {t for t in range(0, 40, 3) if any(r <= t <= r + 4 for r in (10, 19, 28, 37))}
    assert [not p.scored for p in out] == [t in unscored for t in range(0, 40, 3)]
    assert all(p.row == p.frame.frame_index for p in out)


def test_played_frames_stop_at_the_tick_budget() -> None:
    out = list(played_frames(iter(_bounce(10, 40)), every=1, ticks=7, settle_s=0.0))
    assert len(out) == 7


def test_the_demo_cell_profile_was_measured_for_the_demo_cells_perception() -> None:
    cfg = load_cell_config(CELL)
    assert cfg.safety.profile == DEFAULT_CELL_PROFILE.resolve()
    # Fails when [perception] (or the tracking defaults) change without a new cell profile:
    # hri eval cell --config configs/cell.toml --json results/profile-sources/eval-cell-demo.json
    # tools/perception_profile.py --eval ... --e2e results/profile-sources/bench-e2e-loaded.json
    #     --uncertainty per-frame-floor --out control/safety/profiles/demo-cell.json
    assert profile_mismatch(cfg) is None
    # skeletons at 30 Hz, the networks on every 3rd frame (10 Hz), the flow carrying between
    assert load_profile(cfg.safety.profile).source_rate_hz == pytest.approx(60.0 / 2)
    assert cfg.perception.every == 2 and cfg.perception.network_every == 3
    assert cfg.perception.crop_precision == "int8"


def test_a_profile_measured_for_other_perception_settings_is_reported() -> None:
    base = CellConfig()
    other = dataclasses.replace(base, perception=dataclasses.replace(
        base.perception, input_width=208, input_height=368))
    msg = profile_mismatch(other)
    assert msg is not None and "people_config_sha256" in msg and "hri eval cell" in msg
    fewer = dataclasses.replace(base, perception=dataclasses.replace(
        base.perception, views=("cam01", "cam04")))
    msg = profile_mismatch(fewer)
    assert msg is not None and "views" in msg
    # the eval profile of the `fast` operating point is not the demo cell's either
    fast = dataclasses.replace(base, safety=dataclasses.replace(base.safety,
                                                                profile=DEFAULT_PROFILE))
    assert profile_mismatch(fast) is not None
    # the demo cell runs the INT8 crop network: a bf16 one is another stage than the profile's
    bf16 = dataclasses.replace(base, perception=dataclasses.replace(
        base.perception, crop_precision="bf16"))
    msg = profile_mismatch(bf16)
    assert msg is not None and "int8" in msg and "bf16" in msg and "crop_precision" in msg


def test_the_safety_node_calibrates_with_the_cells_profile(tmp_path: Path) -> None:
    k = 3.5
    cell = safety_calibration(CellConfig().safety, k)
    want = load_profile(DEFAULT_CELL_PROFILE).calibration(k)
    assert np.array_equal(cell.position_floor_m, want.position_floor_m)
    fast = load_profile(DEFAULT_PROFILE).calibration(k)
    assert not np.array_equal(cell.position_floor_m, fast.position_floor_m)
    missing = dataclasses.replace(CellConfig().safety, profile=tmp_path / "none.json")
    with pytest.raises(ConfigError, match=r"\[safety\]\.profile: cannot read perception profile"):
        safety_calibration(missing, k)


def test_a_relative_profile_path_is_read_from_the_cell_folder(tmp_path: Path) -> None:
    cfg = from_mapping({"safety": {"profile": "sub/p.json"}}, base_dir=tmp_path)
    assert cfg.safety.profile == (tmp_path / "sub" / "p.json").resolve()
    with pytest.raises(ConfigError, match=r"\[safety\]\.profile"):
        from_mapping({"safety": {"profile": 3}}, base_dir=tmp_path)


def test_eval_cell_refuses_a_cell_without_a_recording(tmp_path: Path) -> None:
    bad = tmp_path / "cell.toml"
    bad.write_text('[source]\nkind = "cameras"\ndevices = ["0"]\nviews = ["cam01"]\n')
    with pytest.raises(ConfigError, match="needs a recording"):
        evaluate_cell(bad, ticks=6)


@pytest.mark.slow
def test_eval_cell_runs_the_cells_stage_over_a_bounce_loop() -> None:
    # 240 ticks of the 100-frame recording at every = 2: 120 frames; the loop reverses at
    # ticks 100 and 199, and frames up to 0.5 s after each (ticks 100..130 and 200..228:
    # 16 and 15 frames) are not scored, nor the two showing video frame 0 (ticks 0 and 198),
    # which has no reference row (the videos are one frame behind the TRC).
    result = evaluate_cell(CELL, ticks=240, settle_s=0.5)
    assert result["frames"] == 120
    assert result["scored_frames"] == 87
    assert result["cell"]["sample_rate_hz"] == pytest.approx(30.0)
    # the networks on every 3rd frame: at most one crop per view and person on 40 of them
    assert 0 < result["counters"]["crops"] <= 4 * 40
    assert result["cell"]["loops_played"] >= 1
    assert 0 < result["subject_found_frames"] <= result["scored_frames"]
    v = result["velocity_error_vectors_mps"]
    assert len(v["frames"]) == result["subject_found_frames"]
    assert result["config"]["input_size"] == [136, 240]
