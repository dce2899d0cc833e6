"""What the controller sees of the scenario people: delayed, noisy, sometimes missing hitboxes.

Modelled on dm_control's observables (a sensor with a rate, a delay and a corruption): each
camera frame is captured at k/rate, its skeletons carry that capture stamp, and it reaches the
controller latency ± jitter later — or never (a missed detection, or inside a dropout). Noise is
added to every keypoint and velocity; single keypoints go missing. The controller only ever gets
`Observation`s built here from samples at the capture time, never the ground truth of "now".

Defaults (named, overridable from `hri eval safety`): latency 60 ms ± 10 ms (s.d., clipped to
[30, 150] ms); keypoint noise σ = 20 mm per axis — mean 3-D error 1.6σ ≈ 32 mm, the measured
MPJPE of ~30–40 mm — truncated at 3.5σ in norm and reported as that covariance, so the hitbox
inflation k·σ with k = 3.5 covers it; velocity noise σ = 0.05 m/s (a Kalman-smoothed estimate)
truncated at 0.1 m/s; 5% missed frames; dropouts of 200 ms at 0.1 per second; 2% of single
keypoints invalid. Helper J's `hri bench perception` measures the real figures.

With a measured `PerceptionProfile` (`perception_profile`, the suite's default) the keypoint
errors, missed keypoints, latency, missed frames and dropouts come from the profile instead:
whole runs of the real pipeline's error vectors per person, its missed joints, log-normal
latency through its p50/p99; each keypoint reports as k·σ the bound of the measured frame its
error comes from (`PerceptionProfile.bounds`: one number per keypoint in ``coverage`` mode, the
frame's calibrated pipeline std in the per-frame modes).
Keypoint velocity errors come from the profile too when it has them (`PerceptionProfile.
has_velocity`: the eval's Kalman velocity − reference velocity of the same measured frame as
the position error, reported as that frame's calibrated velocity bound, carried in the
skeleton's ``velocity_covariance`` as (bound / k)² — what `UncertaintyCalibration.apply` gives
the pipeline's safety node); ``velocity_model="parametric"`` keeps the Gaussian velocity error
(σ velocity_sigma, truncated at velocity_bound) for comparison. The parametric draws are made
either way, so the other random streams stay the same.

The hitboxes of each delivered frame carry a keypoint the pipeline lost forward from its last
delivered measurement (`hitboxes.KeypointHold`, on unless `keypoint_hold` is False).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from control.safety.hitboxes import HitboxArrays, HitboxModel, KeypointHold, keypoint_accels
from control.safety.profile import PerceptionProfile
from control.safety.regions import load_regions
from control.sim.person import PersonMotion
from hri.core.errors import ConfigError
from hri.core.messages import N_KEYPOINTS, Skeleton3D
from hri.evaluation.profile import sample_frames, sample_latencies

FloatArray = NDArray[np.float64]
VelocityModel = Literal["profile", "parametric"]
VELOCITY_MODELS: tuple[VelocityModel, ...] = ("profile", "parametric")


@dataclass(frozen=True)
class PerceptionParams:
    """The perception stage's timing and error model (SI units; module docstring for sources)."""

    rate_hz: float = 30.0
    latency_s: float = 0.060
    latency_jitter_s: float = 0.010
    latency_min_s: float = 0.030
    latency_max_s: float = 0.150
    keypoint_sigma: float = 0.020
    velocity_sigma: float = 0.05
    velocity_bound: float = 0.10
    noise_bound_sigmas: float = 3.5
    miss_prob: float = 0.05
    keypoint_miss_prob: float = 0.02
    dropout_rate_hz: float = 0.1
    dropout_s: float = 0.2
    profile: PerceptionProfile | None = None
    keypoint_hold: bool = True
    velocity_model: VelocityModel = "profile"

    def __post_init__(self) -> None:
        for name in ("rate_hz", "latency_max_s", "noise_bound_sigmas"):
            if not getattr(self, name) > 0.0:
                raise ConfigError(f"perception {name} must be > 0, got {getattr(self, name)}")
        for name in ("latency_s", "latency_jitter_s", "latency_min_s", "keypoint_sigma",
                     "velocity_sigma", "velocity_bound", "dropout_rate_hz", "dropout_s"):
            if not getattr(self, name) >= 0.0:
                raise ConfigError(f"perception {name} must be >= 0, got {getattr(self, name)}")
        for name in ("miss_prob", "keypoint_miss_prob"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise ConfigError(f"perception {name} must lie in [0, 1), got "
                                  f"{getattr(self, name)}")
        if self.velocity_model not in VELOCITY_MODELS:
            raise ConfigError(f"velocity_model {self.velocity_model!r}; accepted: "
                              f"{', '.join(VELOCITY_MODELS)}")
        if not self.latency_min_s <= self.latency_max_s:
            raise ConfigError(f"latency_min_s {self.latency_min_s} exceeds latency_max_s "
                              f"{self.latency_max_s}")

    def summary(self) -> dict[str, object]:
        """JSON-ready description of the model in use (the suite's result file)."""
        if self.profile is not None:
            if self.measured_velocity:
                vel: dict[str, object] = {"velocity": "measured (profile)"}
            else:
                vel = {"velocity": "parametric", "velocity_sigma_mps": self.velocity_sigma,
                       "velocity_bound_mps": self.velocity_bound}
            return self.profile.summary() | vel | {"k_sigma": self.noise_bound_sigmas,
                                                   "keypoint_hold": self.keypoint_hold,
                                                   "rate_hz": self.rate_hz}
        return {"mode": "parametric", "keypoint_hold": self.keypoint_hold,
                "rate_hz": self.rate_hz,
                "latency_s": self.latency_s,
                "latency_jitter_s": self.latency_jitter_s,
                "keypoint_sigma_m": self.keypoint_sigma, "miss_prob": self.miss_prob,
                "keypoint_miss_prob": self.keypoint_miss_prob,
                "dropout_rate_hz": self.dropout_rate_hz, "dropout_s": self.dropout_s}

    @property
    def measured_velocity(self) -> bool:
        """Whether velocity errors and bounds come from the profile's measurements."""
        return (self.velocity_model == "profile" and self.profile is not None
                and self.profile.has_velocity)

    def hitbox_model(self) -> HitboxModel:
        """Return the hitbox model matched to this noise.

        k = the noise truncation; velocity σ so that k·σ_v covers the velocity bound
        amplified 2.5× by the hand-tip extrapolation (1.75 wrist + 0.75 elbow).
        """
        k = self.noise_bound_sigmas
        return HitboxModel(k_sigma=k, velocity_sigma=max(2.5 * self.velocity_bound / k, 1e-6))


@dataclass(frozen=True, eq=False)
class Observation:
    """One delivered perception frame: when it arrives, its capture stamp, the hitboxes."""

    deliver_s: float
    stamp_s: float
    frame_index: int
    hitboxes: HitboxArrays
    skeletons: tuple[Skeleton3D, ...]


def _bounded_noise(rng: np.random.Generator, shape: tuple[int, ...], sigma: float,
                   bound: float) -> FloatArray:
    """Gaussian 3-vectors (…, 3) with s.d. sigma per axis, rescaled to norm ≤ bound."""
    n = rng.normal(0.0, sigma, shape)
    norm = np.linalg.norm(n, axis=-1, keepdims=True)
    out: FloatArray = n * np.minimum(1.0, bound / np.maximum(norm, 1e-12))
    return out


def observe(people: list[PersonMotion], params: PerceptionParams, rng: np.random.Generator,
            duration_s: float, hidden: Mapping[int, tuple[float, float]] | None = None
            ) -> tuple[Observation, ...]:
    """All frames the controller will receive over [0, duration_s], sorted by delivery time.

    hidden: track id → [start, end) [s] during which perception misses that person (never
    detected, or lost behind an occluder): their skeleton is left out of the frames captured
    then, which are delivered as usual with everyone else (the random draws stay the same).
    """
    gone = dict(hidden) if hidden is not None else {}
    model = params.hitbox_model()
    prof = params.profile
    frame_dt = 1.0 / params.rate_hz
    n_frames = int(duration_s * params.rate_hz) + 1
    drop_rate = prof.dropout_rate_hz if prof is not None else params.dropout_rate_hz
    drop_len = prof.dropout_s if prof is not None else params.dropout_s
    miss_prob = prof.miss_prob if prof is not None else params.miss_prob
    # Dropouts: a Poisson process of starts, each blanking drop_len.
    n_drop = rng.poisson(drop_rate * duration_s)
    drop_starts = rng.uniform(0.0, duration_s, n_drop)
    if prof is None:
        cov = np.tile(np.eye(3) * params.keypoint_sigma ** 2, (N_KEYPOINTS, 1, 1))
        latencies = np.clip(rng.normal(params.latency_s, params.latency_jitter_s, n_frames),
                            params.latency_min_s, params.latency_max_s)
        errors: list[FloatArray] = []
    else:
        latencies = sample_latencies(prof, rng, n_frames)
        replay = [sample_frames(prof, rng, n_frames, params.rate_hz) for _ in people]
        errors = [prof.errors[idx] for idx in replay]
        sigmas = [prof.bounds(idx) / params.noise_bound_sigmas for idx in replay]
        if params.measured_velocity:
            assert prof.velocity_errors is not None  # measured_velocity checks it
            v_errors = [prof.velocity_errors[idx] for idx in replay]
            v_sigmas = [prof.velocity_bounds(idx) / params.noise_bound_sigmas for idx in replay]
    missed_frames = rng.random(n_frames) < miss_prob
    # The hold sees exactly the frames the controller receives, in stamp order (the loop's).
    accels = keypoint_accels(load_regions().human_accels) if params.keypoint_hold else None
    holds = {person.track_id: KeypointHold(model.k_sigma * model.velocity_sigma, model.k_sigma,
                                           accel=accels)
             for person in people} if accels is not None else {}
    out: list[Observation] = []
    for f in range(n_frames):
        stamp = f * frame_dt
        latency = float(latencies[f])
        in_drop = bool(np.any((stamp >= drop_starts) & (stamp < drop_starts + drop_len)))
        skeletons: list[Skeleton3D] = []
        for p, person in enumerate(people):
            i = person.index(stamp)
            if prof is None:
                kp = person.keypoints[i] + _bounded_noise(
                    rng, (N_KEYPOINTS, 3), params.keypoint_sigma,
                    params.noise_bound_sigmas * params.keypoint_sigma)
                valid = rng.random(N_KEYPOINTS) >= params.keypoint_miss_prob
            else:
                e = errors[p][f]
                valid = np.isfinite(e).all(axis=1)
                kp = person.keypoints[i] + np.where(valid[:, None], e, 0.0)
                sig = sigmas[p][f]
                cov = np.eye(3)[None] * (sig * sig)[:, None, None]
            noise_v = _bounded_noise(rng, (N_KEYPOINTS, 3), params.velocity_sigma,
                                     params.velocity_bound)
            vcov = None
            if params.measured_velocity:
                ev = v_errors[p][f]
                vel = person.velocity[i] + np.where(np.isfinite(ev), ev, 0.0)
                vs = v_sigmas[p][f]
                vcov = np.eye(3)[None] * (vs * vs)[:, None, None]
            else:
                vel = person.velocity[i] + noise_v
            kp = np.where(valid[:, None], kp, 0.0)
            skeletons.append(Skeleton3D(track_id=person.track_id, stamp_s=stamp, frame_index=f,
                                        keypoints=kp, covariance=cov.copy(), velocity=vel,
                                        confidence=valid.astype(np.float64), valid=valid,
                                        velocity_covariance=vcov))
        if missed_frames[f] or in_drop:
            continue
        skeletons = [sk for sk in skeletons if not (
            sk.track_id in gone and gone[sk.track_id][0] <= stamp < gone[sk.track_id][1])]
        if holds:
            parts = [model.from_skeleton(*holds[sk.track_id].apply(sk)) for sk in skeletons]
            hitboxes = HitboxArrays.concat(parts, stamp)
        else:
            hitboxes = model.from_skeletons(skeletons, stamp)
        out.append(Observation(deliver_s=stamp + latency, stamp_s=stamp, frame_index=f,
                               hitboxes=hitboxes, skeletons=tuple(skeletons)))
    out.sort(key=lambda o: o.deliver_s)
    return tuple(out)


class ObservationFeed:
    """Hands the controller, at each time, the newest frame delivered so far (by stamp)."""

    def __init__(self, observations: tuple[Observation, ...]) -> None:
        self._obs = observations
        self._next = 0
        self._latest: Observation | None = None

    def latest(self, now_s: float) -> Observation | None:
        """Return the delivered frame with the largest stamp at now_s [s] (None before any)."""
        while self._next < len(self._obs) and self._obs[self._next].deliver_s <= now_s:
            o = self._obs[self._next]
            if self._latest is None or o.stamp_s > self._latest.stamp_s:
                self._latest = o
            self._next += 1
        return self._latest
