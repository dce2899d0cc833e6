"""Body-region contact limits (ISO/TS 15066 Annex A terms) that the safety rules read, per region.

The table lives in ``regions.toml`` next to this module (configuration with its sources); this
module validates it and derives each region's allowed relative contact speed
v = F / sqrt(mu·k), mu = (1/m_H + 1/m_R)^-1 (Annex A energy balance solved for v).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, choices
from hri.core.messages import BodyRegion

DEFAULT_TABLE_PATH = Path(__file__).with_name("regions.toml")

_REGION_KEYS: dict[str, type] = {
    "iso_body_region": str,
    "quasi_static_force_N": float,
    "spring_constant_N_per_mm": float,
    "effective_mass_kg": float,
    "contact_allowed": bool,
    "extra_clearance_m": float,
    "human_accel_bound_mps2": float,
    "source": str,
}
_MODEL_KEYS: dict[str, type] = {"robot_effective_mass_kg": float, "transient_factor": float}


def contact_speed(force_N: float, spring_N_per_m: float, human_mass_kg: float,
                  robot_mass_kg: float) -> float:
    """Relative speed [m/s] whose kinetic energy compresses the region to force F.

    v = F / sqrt(mu·k), mu = (1/m_H + 1/m_R)^-1 (ISO/TS 15066 Annex A, eq. A.6 solved for v).
    """
    mu = 1.0 / (1.0 / human_mass_kg + 1.0 / robot_mass_kg)
    return force_N / math.sqrt(mu * spring_N_per_m)


@dataclass(frozen=True)
class RegionLimit:
    """Limits for one body region.

    contact_speed: allowed relative speed at contact [m/s] (0 where contact is not allowed);
    reference_speed: the Annex A speed from the quasi-static force, for reporting [m/s];
    extra_clearance: added to the protective separation distance [m];
    human_accel: acceleration bound [m/s²] of a body point in this region.
    """

    region: BodyRegion
    iso_body_region: str
    contact_allowed: bool
    contact_speed: float
    reference_speed: float
    extra_clearance: float
    human_accel: float
    source: str


@dataclass(frozen=True)
class RegionTable:
    """Limits for every `BodyRegion`, plus array views indexed by the region's integer value."""

    limits: tuple[RegionLimit, ...]
    robot_effective_mass_kg: float

    def __post_init__(self) -> None:
        have = {lim.region for lim in self.limits}
        missing = [r.name for r in BodyRegion if r not in have]
        if missing or len(self.limits) != len(BodyRegion):
            raise ConfigError(
                f"region table must hold each body region exactly once; missing {missing}, "
                f"got {len(self.limits)} entries for {len(BodyRegion)} regions")
        ordered = tuple(sorted(self.limits, key=lambda lim: int(lim.region)))
        object.__setattr__(self, "limits", ordered)

    def __getitem__(self, region: BodyRegion) -> RegionLimit:
        """Return the limits of one region."""
        return self.limits[int(region)]

    @property
    def contact_speeds(self) -> NDArray[np.float64]:
        """Allowed contact speed per region value, shape (n_regions,) [m/s]."""
        return np.array([lim.contact_speed for lim in self.limits])

    @property
    def clearances(self) -> NDArray[np.float64]:
        """Extra clearance per region value, shape (n_regions,) [m]."""
        return np.array([lim.extra_clearance for lim in self.limits])

    @property
    def human_accels(self) -> NDArray[np.float64]:
        """Human acceleration bound per region value, shape (n_regions,) [m/s²]."""
        return np.array([lim.human_accel for lim in self.limits])


def _typed(where: str, table: dict[str, Any], keys: dict[str, type]) -> dict[str, Any]:
    unknown = sorted(set(table) - set(keys))
    if unknown:
        raise ConfigError(f"{where}: unknown keys {unknown}; accepted: {choices(keys)}")
    missing = sorted(set(keys) - set(table))
    if missing:
        raise ConfigError(f"{where}: missing keys {missing}")
    out: dict[str, Any] = {}
    for key, kind in keys.items():
        value = table[key]
        if kind is float:
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ConfigError(f"{where}.{key} must be a number, got {value!r}")
            value = float(value)
            if not math.isfinite(value):
                raise ConfigError(f"{where}.{key} must be finite, got {value}")
        elif not isinstance(value, kind):
            raise ConfigError(f"{where}.{key} must be a {kind.__name__}, got {value!r}")
        out[key] = value
    return out


def parse_table(data: dict[str, Any], where: str = "regions") -> RegionTable:
    """Validate a parsed TOML document (see regions.toml) and derive the contact speeds."""
    unknown = sorted(set(data) - {"model", "regions"})
    if unknown:
        raise ConfigError(f"{where}: unknown sections {unknown}; accepted: 'model', 'regions'")
    if "model" not in data or "regions" not in data:
        raise ConfigError(f"{where}: needs a [model] section and [regions.NAME] sections")
    model = _typed(f"{where}.model", data["model"], _MODEL_KEYS)
    m_robot = model["robot_effective_mass_kg"]
    factor = model["transient_factor"]
    if m_robot <= 0.0:
        raise ConfigError(f"{where}.model.robot_effective_mass_kg must be > 0, got {m_robot}")
    if factor < 1.0:
        raise ConfigError(f"{where}.model.transient_factor must be >= 1, got {factor}")
    names = {r.name: r for r in BodyRegion}
    limits: list[RegionLimit] = []
    for name, raw in data["regions"].items():
        if name not in names:
            raise ConfigError(
                f"{where}: unknown body region {name!r}; accepted: {choices(names)}")
        entry = _typed(f"{where}.regions.{name}", raw, _REGION_KEYS)
        for key in ("quasi_static_force_N", "spring_constant_N_per_mm", "effective_mass_kg"):
            if entry[key] <= 0.0:
                raise ConfigError(f"{where}.regions.{name}.{key} must be > 0, got {entry[key]}")
        for key in ("extra_clearance_m", "human_accel_bound_mps2"):
            if entry[key] < 0.0:
                raise ConfigError(f"{where}.regions.{name}.{key} must be >= 0, "
                                  f"got {entry[key]}")
        k = entry["spring_constant_N_per_mm"] * 1000.0  # N/mm -> N/m, once, at the edge
        f_qs = entry["quasi_static_force_N"]
        m_h = entry["effective_mass_kg"]
        reference = contact_speed(f_qs, k, m_h, m_robot)
        allowed = contact_speed(factor * f_qs, k, m_h, m_robot) if entry["contact_allowed"] \
            else 0.0
        limits.append(RegionLimit(
            region=names[name], iso_body_region=entry["iso_body_region"],
            contact_allowed=entry["contact_allowed"], contact_speed=allowed,
            reference_speed=reference, extra_clearance=entry["extra_clearance_m"],
            human_accel=entry["human_accel_bound_mps2"], source=entry["source"]))
    for head in (BodyRegion.HEAD, BodyRegion.FACE, BodyRegion.EYES, BodyRegion.UNKNOWN):
        if any(lim.region == head and lim.contact_allowed for lim in limits):
            raise ConfigError(f"{where}.regions.{head.name}.contact_allowed must be false: "
                              "no contact with head, face, eyes or unknown occupancy")
    return RegionTable(limits=tuple(limits), robot_effective_mass_kg=m_robot)


def load_regions(path: Path | None = None) -> RegionTable:
    """Load and validate a region table (default: the shipped ``regions.toml``)."""
    file = DEFAULT_TABLE_PATH if path is None else Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(f"cannot read region table {file}: {exc}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"region table {file} is not valid TOML: {exc}") from None
    return parse_table(data, where=str(file.name))
