"""A perception profile: the measured errors and timing of one perception configuration.

The safety node calibrates its keypoint bounds with a profile (`PerceptionProfile.calibration`),
and the scenario suite replays its error samples. Profiles are made by `tools/perception_profile.py`
from `hri eval perception` / `hri eval cell` results; the shipped ones and the rules they follow
are in `control/safety/profiles/` (README.md there).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from control.safety.calibration import UncertaintyCalibration
from hri.core.errors import InputDataError
from hri.core.messages import N_KEYPOINTS

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

UncertaintyMode = Literal["coverage", "per-frame", "per-frame-floor"]
UNCERTAINTY_MODES: tuple[UncertaintyMode, ...] = ("coverage", "per-frame", "per-frame-floor")
SCHEMA = "hri.perception-profile/1"
PROFILES_DIR = Path(__file__).resolve().with_name("profiles")
"""Where the shipped profiles live (package data)."""
DEFAULT_PROFILE = PROFILES_DIR / "fast.json"
"""The profile of the default perception operating point (`fast`)."""


def shipped_profile(name: str) -> Path:
    """Return the path of a shipped profile by name (``fast``, ``demo-cell``)."""
    path = PROFILES_DIR / f"{name}.json"
    if not path.is_file():
        names = sorted(p.stem for p in PROFILES_DIR.glob("*.json"))
        raise InputDataError(f"no shipped perception profile {name!r}; accepted: {names} or a "
                             "path to a profile JSON file")
    return path


@dataclass(frozen=True)
class PerceptionProfile:
    """A loaded profile (SI units); equal and hashed by its content digest only.

    errors: (F, 18, 3) [m] per measured frame, NaN where missing; bound_m: (18,) the coverage
    quantile per keypoint (what ``coverage`` mode reports); uncertainty_mode, floor_m (18,),
    std_factor (18,), std (F, 18) [m]: the reported k·σ is floor + factor · std of the frame
    (`bounds`); source_rate_hz: the samples' rate; run_s: length of a drawn run [s];
    latency_*: log-normal median [s], log s.d., clip [s]; miss_prob; dropout rate [1/s] and
    length [s]; path: where it was read. velocity_errors (F, 18, 3) [m/s], velocity_bound_mps,
    velocity_floor_mps, velocity_factor (18,), velocity_std (F, 18) [m/s]: the same for the
    keypoint velocities (None: the profile has no velocity section).
    """

    digest: str
    errors: FloatArray = field(compare=False, repr=False)
    bound_m: FloatArray = field(compare=False, repr=False)
    source_rate_hz: float = field(compare=False)
    run_s: float = field(compare=False)
    latency_median_s: float = field(compare=False)
    latency_log_sigma: float = field(compare=False)
    latency_min_s: float = field(compare=False)
    latency_max_s: float = field(compare=False)
    miss_prob: float = field(compare=False)
    dropout_rate_hz: float = field(compare=False)
    dropout_s: float = field(compare=False)
    path: str = field(compare=False, default="")
    provenance: Mapping[str, Any] = field(compare=False, default_factory=dict, repr=False)
    uncertainty_mode: UncertaintyMode = field(compare=False, default="coverage")
    floor_m: FloatArray | None = field(compare=False, default=None, repr=False)
    std_factor: FloatArray | None = field(compare=False, default=None, repr=False)
    std: FloatArray | None = field(compare=False, default=None, repr=False)
    velocity_errors: FloatArray | None = field(compare=False, default=None, repr=False)
    velocity_bound_mps: FloatArray | None = field(compare=False, default=None, repr=False)
    velocity_floor_mps: FloatArray | None = field(compare=False, default=None, repr=False)
    velocity_factor: FloatArray | None = field(compare=False, default=None, repr=False)
    velocity_std: FloatArray | None = field(compare=False, default=None, repr=False)

    @property
    def has_velocity(self) -> bool:
        """Whether the profile carries measured velocity errors (else: parametric)."""
        return self.velocity_errors is not None

    def calibration(self, k_sigma: float) -> UncertaintyCalibration:
        """Return the calibration the pipeline's safety node applies to match this profile.

        Without a velocity section the velocity bound is k_sigma · 0 (the caller's velocity
        model then stands: `HitboxModel.velocity_sigma`) — use only with `has_velocity`.
        """
        zero = np.zeros(N_KEYPOINTS)
        per_frame = (self.uncertainty_mode != "coverage" and self.std is not None
                     and self.floor_m is not None and self.std_factor is not None)
        v_per_frame = (self.uncertainty_mode != "coverage" and self.velocity_std is not None
                       and self.velocity_floor_mps is not None
                       and self.velocity_factor is not None)
        v_bound = self.velocity_bound_mps if self.velocity_bound_mps is not None else zero
        return UncertaintyCalibration(
            k_sigma=k_sigma,
            position_floor_m=self.floor_m if per_frame and self.floor_m is not None
            else self.bound_m,
            position_factor=self.std_factor if per_frame and self.std_factor is not None
            else zero,
            position_fallback_m=self.bound_m,
            velocity_floor_mps=self.velocity_floor_mps if v_per_frame
            and self.velocity_floor_mps is not None else v_bound,
            velocity_factor=self.velocity_factor if v_per_frame
            and self.velocity_factor is not None else zero,
            velocity_fallback_mps=v_bound,
            source=f"perception profile {self.path or '<data>'} ({self.uncertainty_mode}, "
                   f"sha256 {self.digest[:12]})")

    def bounds(self, frames: IntArray) -> FloatArray:
        """Return the reported k·σ [m] (n, 18) of the measured frames `frames` (n,)."""
        idx = np.asarray(frames, dtype=np.int64)
        std = (self.std[idx] if self.std is not None
               else np.full((idx.shape[0], N_KEYPOINTS), np.nan))
        return self.calibration(1.0).position_bounds(std)

    def velocity_bounds(self, frames: IntArray) -> FloatArray:
        """Return the reported velocity k·σ [m/s] (n, 18) of the measured frames (n,)."""
        idx = np.asarray(frames, dtype=np.int64)
        std = (self.velocity_std[idx] if self.velocity_std is not None
               else np.full((idx.shape[0], N_KEYPOINTS), np.nan))
        return self.calibration(1.0).velocity_bounds(std)

    def summary(self) -> dict[str, Any]:
        """JSON-ready description (for the suite's result file)."""
        return {"mode": "profile", "uncertainty_mode": self.uncertainty_mode,
                "path": self.path, "sha256": self.digest,
                "frames": int(self.errors.shape[0]), "run_s": self.run_s,
                "latency_median_s": self.latency_median_s,
                "latency_log_sigma": self.latency_log_sigma,
                "latency_clip_s": [self.latency_min_s, self.latency_max_s],
                "miss_prob": self.miss_prob, "dropout_rate_hz": self.dropout_rate_hz,
                "dropout_s": self.dropout_s, "provenance": dict(self.provenance),
                "velocity": "measured" if self.has_velocity else "parametric"}


def profile_from_json(data: Mapping[str, Any], path: str = "", digest: str = ""
                      ) -> PerceptionProfile:
    """Build a `PerceptionProfile` from the profile JSON (as `build_profile` writes it)."""
    if data.get("schema") != SCHEMA:
        raise InputDataError(f"perception profile {path or '<data>'}: schema "
                             f"{data.get('schema')!r}, accepted {SCHEMA!r}")
    try:
        frames = data["error_frames_mm"]
        err = np.array([[v if v is not None else [np.nan] * 3 for v in fr] for fr in frames],
                       dtype=np.float64) * 1e-3
        bound = np.asarray(data["bound_m"], dtype=np.float64)
        lat = data["latency"]
        drop = data["dropouts"]
        unc = data.get("uncertainty", {"mode": "coverage"})  # older profiles: coverage
        mode = unc["mode"]
        if mode not in UNCERTAINTY_MODES:
            raise ValueError(f"uncertainty mode {mode!r} (accepted: {UNCERTAINTY_MODES})")
        std = floor = factor = None
        if mode != "coverage":
            std = np.array([[np.nan if x is None else x for x in row]
                            for row in data["std_frames_mm"]], dtype=np.float64) * 1e-3
            floor = np.asarray(unc["floor_m"], dtype=np.float64)
            factor = np.asarray(unc["std_factor"], dtype=np.float64)
        vel = _velocity_from_json(data.get("velocity"), mode, err.shape[:2])
        prof = PerceptionProfile(
            digest=digest or hashlib.sha256(json.dumps(data, sort_keys=True).encode())
            .hexdigest(), errors=err, bound_m=bound,
            source_rate_hz=float(data["source_rate_hz"]), run_s=float(data["run_s"]),
            latency_median_s=float(lat["p50_s"]), latency_log_sigma=float(lat["log_sigma"]),
            latency_min_s=float(lat["min_s"]), latency_max_s=float(lat["max_s"]),
            miss_prob=float(data["miss_prob"]), dropout_rate_hz=float(drop["rate_hz"]),
            dropout_s=float(drop["duration_s"]), path=path,
            provenance=dict(data.get("provenance", {})), uncertainty_mode=mode,
            floor_m=floor, std_factor=factor, std=std, **vel)
    except (KeyError, TypeError, ValueError) as exc:
        raise InputDataError(f"perception profile {path or '<data>'} is malformed: {exc!r}; "
                             f"regenerate it with tools/perception_profile.py") from exc
    if err.ndim != 3 or err.shape[1:] != (N_KEYPOINTS, 3) or err.shape[0] < 2:
        raise InputDataError(f"perception profile {path or '<data>'}: error_frames_mm must be "
                             f"F ≥ 2 frames of {N_KEYPOINTS} [dx, dy, dz] or null, got shape "
                             f"{err.shape}")
    if bound.shape != (N_KEYPOINTS,) or not np.all(bound >= 0.0):
        raise InputDataError(f"perception profile {path or '<data>'}: bound_m must be "
                             f"{N_KEYPOINTS} values >= 0")
    if prof.uncertainty_mode != "coverage" and not (
            prof.std is not None and prof.std.shape == err.shape[:2]
            and prof.floor_m is not None and prof.floor_m.shape == (N_KEYPOINTS,)
            and prof.std_factor is not None and prof.std_factor.shape == (N_KEYPOINTS,)
            and np.all(prof.floor_m >= 0.0) and np.all(prof.std_factor >= 0.0)):
        raise InputDataError(f"perception profile {path or '<data>'}: mode "
                             f"{prof.uncertainty_mode!r} needs std_frames_mm (one row of "
                             f"{N_KEYPOINTS} per error frame) and {N_KEYPOINTS} floors and "
                             f"factors >= 0")
    if not (prof.source_rate_hz > 0 and prof.run_s > 0 and prof.latency_median_s > 0
            and 0 <= prof.latency_min_s <= prof.latency_max_s and 0 <= prof.miss_prob < 1
            and prof.dropout_rate_hz >= 0 and prof.dropout_s >= 0
            and prof.latency_log_sigma >= 0):
        raise InputDataError(f"perception profile {path or '<data>'}: rates, run length and "
                             f"latency must be > 0, clip ordered, miss_prob in [0, 1)")
    return prof


def _velocity_from_json(section: Any, mode: str, shape: tuple[int, ...]) -> dict[str, Any]:
    """Parse the profile's ``velocity`` section into `PerceptionProfile` fields ({} if none).

    Raises ValueError/KeyError/TypeError on a malformed section (reported by the caller).
    """
    if section is None:
        return {}
    verr = np.array([[v if v is not None else [np.nan] * 3 for v in fr]
                     for fr in section["error_frames_mps"]], dtype=np.float64)
    vstd = np.array([[np.nan if x is None else x for x in row]
                     for row in section["std_frames_mps"]], dtype=np.float64)
    bound = np.asarray(section["bound_mps"], dtype=np.float64)
    unc = section["uncertainty"]
    if unc["mode"] != mode:
        raise ValueError(f"velocity uncertainty mode {unc['mode']!r} differs from the "
                         f"positions' {mode!r}")
    floor = np.asarray(unc["floor_mps"], dtype=np.float64)
    factor = np.asarray(unc["std_factor"], dtype=np.float64)
    if verr.shape != (*shape, 3) or vstd.shape != shape:
        raise ValueError(f"velocity error_frames_mps {verr.shape} / std_frames_mps "
                         f"{vstd.shape} must match the position frames {shape}")
    for name, arr in (("bound_mps", bound), ("floor_mps", floor), ("std_factor", factor)):
        if arr.shape != (N_KEYPOINTS,) or not np.all(arr >= 0.0):
            raise ValueError(f"velocity {name} must be {N_KEYPOINTS} values >= 0")
    return {"velocity_errors": verr, "velocity_bound_mps": bound, "velocity_floor_mps": floor,
            "velocity_factor": factor, "velocity_std": vstd}


def load_profile(path: str | Path = DEFAULT_PROFILE) -> PerceptionProfile:
    """Read a profile JSON file."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputDataError(f"cannot read perception profile {p}: {exc.strerror}; make one "
                             f"with tools/perception_profile.py") from exc
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise InputDataError(f"perception profile {p} is not JSON: {exc}") from exc
    return profile_from_json(data, str(p), hashlib.sha256(raw).hexdigest())


