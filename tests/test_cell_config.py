"""cell.toml validation: the sample ships valid; every wrong field is refused with its name."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from hri.core.errors import ConfigError
from hri.pipeline.config import CellConfig, from_mapping, load_cell_config

REPO = Path(__file__).resolve().parents[1]


def test_sample_cell_toml_is_valid_and_matches_the_demo_defaults() -> None:
    cfg = load_cell_config(REPO / "configs" / "cell.toml")
    assert cfg.source.path.resolve() == (REPO / "datasets" / "pose2sim_balancing").resolve()
    assert cfg.transport.listen == ("tcp/127.0.0.1:7447",)
    assert not cfg.transport.multicast_scouting
    d = CellConfig()
    # the defaults are the demo cell's but for the crop precision (unset: the network's)
    assert cfg.perception.crop_precision == "int8"
    assert replace(cfg.perception, crop_precision=None) == d.perception
    assert cfg.safety == d.safety
    assert cfg.controller == d.controller
    assert cfg.task == d.task
    assert cfg.supervisor == d.supervisor
    assert cfg.clock == d.clock


def test_the_crop_precision_reaches_the_perception_stage() -> None:
    from typing import get_args

    from hri.pipeline.config import CropPrecision
    from hri.pipeline.nodes.perception import run_options
    from perception.pose.movenet import CROP_PRECISIONS

    assert set(get_args(CropPrecision)) == set(CROP_PRECISIONS)
    unset = from_mapping({}).perception
    assert unset.crop_precision is None
    assert run_options(unset).keypoint_precision == run_options(unset).precision
    int8 = from_mapping({"perception": {"crop_precision": "int8"}}).perception
    assert int8.crop_precision == "int8"
    assert run_options(int8).keypoint_precision == "int8"
    assert run_options(int8).precision == run_options(unset).precision


def test_the_safe_limits_themselves_are_accepted() -> None:
    from hri.pipeline import config as c

    cfg = from_mapping({
        "controller": {"command_timeout_s": c.MAX_COMMAND_TIMEOUT_S, "period_s": 0.05,
                       "physics_step_s": 0.001, "brake_fraction": c.MIN_BRAKE_FRACTION},
        "safety": {"max_perception_age_s": c.MAX_PERCEPTION_AGE_S,
                   "stop_decel": c.MAX_STOP_DECEL},
        "supervisor": {"stop_timeout_s": c.MAX_STOP_TIMEOUT_S},
        "transport": {"lease_s": c.MAX_LEASE_S},
        "clock": {"max_offset_s": c.MAX_CLOCK_OFFSET_S}})
    assert cfg.controller.command_timeout_s == c.MAX_COMMAND_TIMEOUT_S
    assert cfg.clock.max_offset_s == c.MAX_CLOCK_OFFSET_S


@pytest.mark.parametrize(("raw", "message"), [
    ({"sourc": {}}, "cell.toml has unknown keys ['sourc']"),
    ({"source": {"loop": "forever"}}, "[source].loop is 'forever'; accepted: 'none', 'restart', "
                                      "'bounce'"),
    ({"source": {"kind": "cameras"}}, "[source].devices is empty"),
    ({"source": {"kind": "cameras", "devices": ["0", "1"], "views": ["a"]}},
     "[source].views has 1 names but devices has 2"),
    ({"source": {"image_scale": 0}}, "[source].image_scale is 0.0; it must be > 0.0"),
    ({"perception": {"detector": "yolo"}}, "[perception].detector is 'yolo'; accepted: "
                                           "'people', 'network', 'keypoints2d'"),
    ({"perception": {"input_width": 100}}, "[perception].input_width is 100; it must be a "
                                           "multiple of 8 px"),
    ({"perception": {"every": 0}}, "[perception].every is 0; accepted range is [1, 1000]"),
    ({"perception": {"views": ["cam01"]}}, "triangulation needs at least min_views = 2"),
    ({"perception": {"crop_precision": "int4"}}, "[perception].crop_precision is 'int4'; "
                                                 "accepted: 'f32', 'bf16', 'int8'"),
    ({"perception": {"kalman_accel_std": 0}}, "[perception].kalman_accel_std is 0.0; it must "
                                              "be > 0.0"),
    ({"perception": {"kalman_max_age_gaps": 0.5}}, "[perception].kalman_max_age_gaps is 0.5; "
                                                   "it must be >= 1.0"),
    ({"task": {"kind": "dance"}}, "[task].kind is 'dance'; accepted: 'blocks', 'waypoints'"),
    ({"task": {"blocks": 1}}, "[task].blocks is 1; accepted range is [2, 8]"),
    ({"task": {"kind": "waypoints"}}, "[task].kind is 'waypoints' but [task].waypoints is "
                                      "missing"),
    ({"safety": {"rule": "fast"}}, "[safety].rule is 'fast'; accepted: 'hri'"),
    ({"safety": {"max_perception_age_s": -1}}, "[safety].max_perception_age_s is -1.0; it "
                                               "must be > 0.0"),
    ({"safety": {"speed": 1}}, "[safety] has unknown keys ['speed']"),
    ({"safety": {"velocity_sigma": -0.1}}, "[safety].velocity_sigma is -0.1; it must be >= 0.0"),
    ({"safety": {"uncertainty": "guess"}}, "[safety].uncertainty is 'guess'; accepted: "
                                           "'profile'"),
    ({"controller": {"period_s": 0.0105}}, "[controller].period_s 0.0105 is not k x 2 x "
                                           "physics_step_s"),
    ({"controller": {"period_s": "fast"}}, "[controller].period_s is 'fast'; a finite number "
                                           "is required"),
    ({"controller": {"command_timeout_s": 0.001}}, "[controller].command_timeout_s is 0.001; "
                                                   "it must be >= 0.01"),
    ({"robot": {"name": "r2d2"}}, "[robot].name is 'r2d2'; accepted: 'planar2r'"),
    ({"robot": {"offset_m": [1, 2]}}, "[robot].offset_m is [1, 2]; a list of 3 finite numbers"),
    ({"task": {"waypoints": [[0.0] * 7]}}, "[task].waypoints must be a list of at least 2"),
    ({"task": {"waypoints": [[0.0] * 7, [0.0] * 6]}}, "[task].waypoints[1].w is"),
    ({"supervisor": {"nodes": ["perception", "camera"]}}, "[supervisor].nodes has 'camera'"),
    ({"supervisor": {"restart": "sometimes"}}, "[supervisor].restart is 'sometimes'"),
    ({"supervisor": {"backoff_initial_s": 2.0, "backoff_max_s": 1.0}},
     "[supervisor].backoff_max_s is 1.0; it must be >= 2.0"),
    ({"transport": {"mode": "mesh"}}, "mode 'mesh' is unknown"),
    ({"transport": {"listen": ["127.0.0.1:7447"]}}, "endpoint '127.0.0.1:7447' is invalid"),
    ({"replay": {"latency_s": 9}}, "[replay].latency_s is 9.0; it must be <= 5.0"),
    # values that would switch a protection off (issue 16)
    ({"controller": {"command_timeout_s": 1e9}}, "[controller].command_timeout_s is "
     "1000000000.0; it must be <= 0.1 (the arm's watchdog: it brakes when commands stop)"),
    ({"controller": {"period_s": 1.0}}, "[controller].period_s is 1.0; it must be <= 0.05"),
    ({"controller": {"brake_fraction": 0.01}}, "[controller].brake_fraction is 0.01; it must "
     "be >= 0.5 (the arm must brake as hard as the speed rule counts on)"),
    ({"safety": {"max_perception_age_s": 10}}, "[safety].max_perception_age_s is 10.0; it "
     "must be <= 1.0 (older perception would still count as the scene)"),
    ({"safety": {"stop_decel": 1e6}}, "[safety].stop_decel is 1000000.0; it must be <= 10.0"),
    ({"safety": {"rule": "unguarded"}}, "[safety].rule is 'unguarded', which ignores people; "
     "accepted: 'hri', 'ssm-classic', 'fixed-zones'"),
    ({"source": {"stall_s": 3600}}, "[source].stall_s is 3600.0; it must be <= 5.0"),
    ({"transport": {"lease_s": 3600}}, "[transport].lease_s is 3600.0; it must be <= 10.0"),
    ({"supervisor": {"stop_timeout_s": 1e9}}, "[supervisor].stop_timeout_s is 1000000000.0; "
     "it must be <= 30.0 (SIGINT must stop the daemon)"),
    ({"supervisor": {"backoff_max_s": 1e9}}, "[supervisor].backoff_max_s is 1000000000.0; it "
     "must be <= 60.0"),
    ({"supervisor": {"max_restarts": 10**6}}, "[supervisor].max_restarts is 1000000; "
     "accepted range is [0, 1000]"),
    ({"clock": {"max_offset_s": 1.0}}, "[clock].max_offset_s is 1.0; it must be <= 0.05"),
    ({"clock": {"skew": 1.0}}, "[clock] has unknown keys ['skew']"),
])
def test_wrong_fields_are_refused_with_a_message(raw: dict[str, object], message: str) -> None:
    with pytest.raises(ConfigError) as err:
        from_mapping(raw)
    assert message in str(err.value)


def test_bad_toml_and_missing_file(tmp_path: Path) -> None:
    bad = tmp_path / "cell.toml"
    bad.write_text("[source\nkind = 1\n")
    with pytest.raises(ConfigError, match="is not valid TOML"):
        load_cell_config(bad)
    with pytest.raises(ConfigError, match="does not exist"):
        load_cell_config(tmp_path / "nope.toml")


def test_relative_paths_are_taken_from_the_file(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    f = tmp_path / "sub" / "cell.toml"
    f.write_text('[source]\npath = "../rec"\n')
    assert load_cell_config(f).source.path.resolve() == (tmp_path / "rec").resolve()


def test_velocity_sigma_reaches_the_hitboxes_speed_bound() -> None:
    import numpy as np

    from control.arm.robots import get_robot
    from hri.core.messages import Skeleton3D
    from hri.pipeline.nodes.safety import SafetyNode, safety_params

    cfg = from_mapping({"safety": {"velocity_sigma": 0.45}})
    node = SafetyNode(cfg.safety, safety_params(cfg.safety, cfg.controller), get_robot("panda"))
    person = Skeleton3D(track_id=1, stamp_s=0.0, frame_index=0,
                        keypoints=np.tile([2.0, 0.0, 1.0], (18, 1)),
                        covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                        velocity=np.zeros((18, 3)), confidence=np.ones(18),
                        valid=np.ones(18, dtype=bool))
    hb = node.model.from_skeleton(person)
    assert np.allclose(hb.speed_sigma, node.model.k_sigma * 0.45)
