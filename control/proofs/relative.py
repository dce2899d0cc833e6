"""Obligation for parallel control: the relative guard on a link-pair gap (`model.relative_guard`).

Gap coordinates: the gap g to the closest allowed value, closing speed c ≥ 0, closing
acceleration α anywhere in [−B_close, A_close] (what several joints together may produce).
"""

from __future__ import annotations

from collections.abc import Mapping
from fractions import Fraction

import z3

from control.motion import model
from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.proofs.simulate import State1D, flow, stop_position

RELATIVE_VARS: tuple[str, ...] = ("gap", "c", "A_close", "B_close", "T", "alpha", "t")


def _relative(v: Vars) -> Claim:
    g, c, A, B, T, al, t = (v["gap"], v["c"], v["A_close"], v["B_close"], v["T"], v["alpha"],
                            v["t"])
    zero = 0 * g
    return Claim(
        (
            ("params", z3.And(A > 0, B > 0, T > 0)),
            ("approaching", c >= 0),
            ("invariant", model.invariant(zero, c, g, B)),
            ("guard", model.relative_guard(g, c, A, B, T)),
            ("choice", z3.And(al >= -B, al <= A)),
            ("time", z3.And(t >= 0, t <= T)),
        ),
        model.invariant(model.position_after(zero, c, al, t), model.speed_after(c, al, t), g, B),
    )


def replay_relative(values: Mapping[str, Fraction], _obligation: Obligation) -> Replay:
    """Simulate the closing motion exactly, then brake; violated if the gap closes."""
    end = flow(State1D(Fraction(0), values["c"]), values["alpha"], values["t"])
    stop = stop_position(end, values["B_close"])
    return Replay(
        violated=stop > values["gap"],
        detail=f"closing {float(end.position):.6g} in the cycle at speed {float(end.speed):.6g};"
               f" braking closes {float(stop):.9g} of gap {float(values['gap']):.9g}",
    )


RELATIVE_GUARD = Obligation(
    name="relative-guard",
    statement="A,B,T>0, c≥0, c²≤2B·g, 2B·g ≥ c²+(A+B)(AT²+2Tc), α∈[−B,A], 0≤t≤T "
              "⟹ c(t)² ≤ 2B(g − x(t))   [gap coordinates, no speed domain]",
    variables=RELATIVE_VARS, build=_relative, replay=replay_relative,
    meaning="any closing acceleration in [−B_close, A_close] for one cycle keeps the link pair "
            "able to stop before contact (convexity in α; holds even as the gap opens)",
)


def obligations() -> list[Obligation]:
    """Parallel-control obligations."""
    return [RELATIVE_GUARD]
