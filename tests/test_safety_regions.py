from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

import pytest

from control.safety.regions import DEFAULT_TABLE_PATH, contact_speed, load_regions, parse_table
from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion


def _raw() -> dict[str, Any]:
    return tomllib.loads(DEFAULT_TABLE_PATH.read_text(encoding="utf-8"))


def test_shipped_table_reproduces_the_design_figures() -> None:
    table = load_regions()
    # DESIGN.md §3: face ≈ 0.14, skull ≈ 0.19 (quasi-static force, reference only),
    # chest ≈ 0.6, hand ≈ 1.4 m/s (transient contact) for a 10 kg effective robot mass.
    assert table[BodyRegion.FACE].reference_speed == pytest.approx(0.14, abs=0.01)
    assert table[BodyRegion.HEAD].reference_speed == pytest.approx(0.19, abs=0.01)
    assert table[BodyRegion.TORSO].contact_speed == pytest.approx(0.6, abs=0.05)
    assert table[BodyRegion.HAND].contact_speed == pytest.approx(1.4, abs=0.05)
    assert table.robot_effective_mass_kg == 10.0
    assert all(lim.source for lim in table.limits)


def test_head_face_eyes_and_unknown_never_allow_contact() -> None:
    table = load_regions()
    for region in (BodyRegion.HEAD, BodyRegion.FACE, BodyRegion.EYES, BodyRegion.UNKNOWN):
        assert not table[region].contact_allowed
        assert table[region].contact_speed == 0.0
        assert table[region].extra_clearance > 0.0
    assert table.contact_speeds.shape == (len(BodyRegion),)


def test_contact_speed_formula() -> None:
    # v = F / sqrt(mu k), mu = (1/m_H + 1/m_R)^-1: doubling the robot mass of a very heavy
    # body region divides the speed by about sqrt(2).
    light = contact_speed(100.0, 1e4, 1e6, 5.0)
    heavy = contact_speed(100.0, 1e4, 1e6, 10.0)
    assert light / heavy == pytest.approx(2**0.5, rel=1e-5)


def test_heavier_robot_lowers_every_allowed_speed() -> None:
    raw = _raw()
    raw["model"]["robot_effective_mass_kg"] = 20.0
    heavy = parse_table(raw)
    base = load_regions()
    for region in BodyRegion:
        assert heavy[region].contact_speed <= base[region].contact_speed


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["regions"].pop("HAND"), "missing \\['HAND'\\]"),
    (lambda d: d["regions"].__setitem__("ELBOW", dict(d["regions"]["HAND"])),
     "unknown body region 'ELBOW'; accepted: 'HEAD'"),
    (lambda d: d["regions"]["FACE"].__setitem__("contact_allowed", True),
     "regions.FACE.contact_allowed must be false"),
    (lambda d: d["regions"]["HAND"].__setitem__("quasi_static_force_N", -1.0),
     "regions.HAND.quasi_static_force_N must be > 0"),
    (lambda d: d["regions"]["HAND"].__setitem__("colour", "red"),
     "unknown keys \\['colour'\\]"),
    (lambda d: d["regions"]["HAND"].__setitem__("extra_clearance_m", "wide"),
     "extra_clearance_m must be a number"),
    (lambda d: d["model"].__setitem__("transient_factor", 0.5), "transient_factor must be >= 1"),
])
def test_loader_rejects_bad_tables_with_clear_messages(edit: Any, message: str) -> None:
    raw = _raw()
    edit(raw)
    with pytest.raises(ConfigError, match=message):
        parse_table(raw)


def test_unreadable_or_invalid_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read region table"):
        load_regions(tmp_path / "absent.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[model\n")
    with pytest.raises(ConfigError, match="is not valid TOML"):
        load_regions(bad)
