"""Obligations for both directions of motion and for prismatic joints, in world coordinates.

A joint at q [rad, or m when prismatic] with speed v and target q_f is controlled in the
reflected frame θ = s·q, ω = s·v, θf = s·q_f with s = sign(q_f − q) ∈ {−1, +1}, and the
world acceleration is u = s·a. The ODE and every formula are unit-free, so one claim covers
revolute and prismatic joints; `REFLECTION_IS_MODEL` shows the mirrored world ODE *is* the
model's ODE, and `BOTH_DIRECTIONS` proves the world-frame controller safe directly.
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import z3

from control.motion import model
from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.proofs.simulate import State1D, flow

WORLD_VARS: tuple[str, ...] = ("q", "v", "q_f", "s", "A", "B", "T", "a", "u", "t")


def _reflected_choice(v: Vars) -> Any:
    s = v["s"]
    th, om, thf = s * v["q"], s * v["v"], s * v["q_f"]
    a, B, T = v["a"], v["B"], v["T"]
    return z3.Or(a == -B, z3.And(a >= 0, a <= v["A"], model.accel_guard(th, om, thf, a, B, T)))


def _both_directions(v: Vars) -> Claim:
    q, vel, qf, s, B, u, t = v["q"], v["v"], v["q_f"], v["s"], v["B"], v["u"], v["t"]
    q_t = model.position_after(q, vel, u, t)
    v_t = model.speed_after(vel, u, t)
    return Claim(
        (
            ("params", z3.And(v["A"] > 0, B > 0, v["T"] > 0)),
            ("direction", z3.Or(s == 1, s == -1)),
            ("towards", s * vel >= 0),
            ("invariant", model.invariant(s * q, s * vel, s * qf, B)),
            ("choice", _reflected_choice(v)),
            ("actuation", u == s * v["a"]),
            ("time", z3.And(t >= 0, t <= v["T"])),
            ("domain", s * v_t >= 0),
        ),
        z3.And(model.invariant(s * q_t, s * v_t, s * qf, B), s * (qf - q_t) >= 0),
    )


def _reflection_is_model(v: Vars) -> Claim:
    q, vel, s, a, t = v["q"], v["v"], v["s"], v["a"], v["t"]
    return Claim(
        (("direction", z3.Or(s == 1, s == -1)),),
        z3.And(s * model.position_after(q, vel, s * a, t) == model.position_after(s * q, s * vel,
                                                                                  a, t),
               s * model.speed_after(vel, s * a, t) == model.speed_after(s * vel, a, t)),
    )


def replay_world(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Simulate the world-frame joint for the cycle, then brake; violated on overshoot."""
    q_f, s, B = values["q_f"], values["s"], values["B"]
    end = flow(State1D(values["q"], values["v"]), values["u"], values["t"])
    # Braking in the world frame decelerates along the direction of motion towards q_f.
    closing = s * end.speed
    stopped = flow(end, -s * B, closing / B) if closing > 0 else end
    overshoot = s * (stopped.position - q_f)
    return Replay(
        violated=overshoot > 0,
        detail=f"s={s}: after the cycle q={float(end.position):.6g}, v={float(end.speed):.6g}; "
               f"braking stops at {float(stopped.position):.9g} vs q_f={float(q_f):.9g}",
    )


BOTH_DIRECTIONS = Obligation(
    name="both-directions-safe",
    statement="s∈{−1,1}, s·v≥0, (s·v)²≤2B·s(q_f−q), a∈choice(s·q, s·v, s·q_f), u=s·a, 0≤t≤T, "
              "s·v(t)≥0 ⟹ (s·v(t))² ≤ 2B·s(q_f−q(t)) ∧ s(q_f−q(t)) ≥ 0  [revolute: rad, "
              "prismatic: m]",
    variables=WORLD_VARS, build=_both_directions, replay=replay_world,
    meaning="a joint moving up or down, revolute or prismatic, never passes its target",
)
REFLECTION_IS_MODEL = Obligation(
    name="reflection-is-model",
    statement="s∈{−1,1} ⟹ s·q(t; q,v,s·a) = θ(t; s·q, s·v, a) ∧ s·v(t; v,s·a) = ω(t; s·v, a)",
    variables=("q", "v", "s", "a", "t"), build=_reflection_is_model,
    meaning="the mirrored world ODE is exactly the model's ODE, so every one-joint proof "
            "applies in both directions",
)


def obligations() -> list[Obligation]:
    """Direction and joint-kind obligations."""
    return [REFLECTION_IS_MODEL, BOTH_DIRECTIONS]
