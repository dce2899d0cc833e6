"""Obligation using the polynomial FK: the certified box check for a 2R arm is sound.

The runtime check (`certified_in_box`) accepts a configuration when the polynomial FK,
inflated by its proven bound, lies inside an axis-aligned box. Z3 proves, with polynomial
arithmetic only (no sin/cos), that whenever that check passes the real end effector is inside:
for each link the unknowns C, S stand for cos φ, sin φ and are only known to lie within the
proven Taylor remainder of the quadrant-rotated polynomials at the reduced angle r
(φ = kπ/2 + r, any quadrant k mod 4). The real cos φ, sin φ satisfy those hypotheses.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import z3
from numpy.typing import NDArray

from control.proofs.obligation import Claim, Obligation, Replay, Vars
from control.proofs.planar_fk import PlanarArm, fk_polynomial
from control.proofs.taylor import TaylorPolynomial, TrigApproximation, trig_approximation
from hri.core.errors import ConfigError


def _q(x: Fraction) -> Any:
    return z3.Q(x.numerator, x.denominator)


@dataclass(frozen=True)
class Box:
    """Axis-aligned box in the arm's base frame [m]."""

    x_min: Fraction
    x_max: Fraction
    y_min: Fraction
    y_max: Fraction

    def __post_init__(self) -> None:
        if not (self.x_min < self.x_max and self.y_min < self.y_max):
            raise ConfigError(f"box needs x_min < x_max and y_min < y_max, got {self}")

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether (x ± margin, y ± margin) lies inside."""
        return (float(self.x_min) <= x - margin and x + margin <= float(self.x_max)
                and float(self.y_min) <= y - margin and y + margin <= float(self.y_max))


def certified_in_box(arm: PlanarArm, q: NDArray[np.float64], box: Box,
                     trig: TrigApproximation | None = None) -> bool:
    """Runtime check: the polynomial FK inflated by its proven bound lies inside the box."""
    p = fk_polynomial(arm, q, trig)
    return box.contains(p.x, p.y, p.error)


def rotated(k: int, r: Any, trig: TrigApproximation) -> tuple[Any, Any, Fraction, Fraction]:
    """(cos(kπ/2 + r), sin(kπ/2 + r)) as polynomials in r, with their remainders."""
    sin_r = trig.sin_poly.horner(r, _q)
    cos_r = trig.cos_poly.horner(r, _q)
    es, ec = trig.sin_poly.remainder, trig.cos_poly.remainder
    table: dict[int, tuple[Any, Any, Fraction, Fraction]] = {
        0: (cos_r, sin_r, ec, es), 1: (-sin_r, cos_r, es, ec),
        2: (-cos_r, -sin_r, ec, es), 3: (sin_r, -cos_r, es, ec),
    }
    return table[k % 4]


def _within(value: Any, centre: Any, err: Fraction) -> Any:
    return z3.And(value - centre <= _q(err), centre - value <= _q(err))


def box_check_obligation(name: str, lengths: tuple[Fraction, Fraction], box: Box,
                         degree: int = 7) -> Obligation:
    """Soundness of `certified_in_box` for a 2R arm, over every angle (all quadrants)."""
    trig = trig_approximation(degree)
    l1, l2 = (_q(v) for v in lengths)
    radius: TaylorPolynomial = trig.sin_poly
    arm = PlanarArm.from_lengths([float(lengths[0]), float(lengths[1])])

    def build(v: Vars) -> Claim:
        r1, r12 = v["r1"], v["r12"]
        cases = []
        for k1 in range(4):
            for k12 in range(4):
                cos1, sin1, ec1, es1 = rotated(k1, r1, trig)
                cos12, sin12, ec12, es12 = rotated(k12, r12, trig)
                mx = l1 * _q(ec1) + l2 * _q(ec12)
                my = l1 * _q(es1) + l2 * _q(es12)
                xp, yp = l1 * cos1 + l2 * cos12, l1 * sin1 + l2 * sin12
                cases.append(z3.And(
                    _within(v["c1"], cos1, ec1), _within(v["s1"], sin1, es1),
                    _within(v["c12"], cos12, ec12), _within(v["s12"], sin12, es12),
                    # The check: polynomial FK inflated by the remainders inside the box.
                    z3.And(xp + mx <= _q(box.x_max), xp - mx >= _q(box.x_min),
                           yp + my <= _q(box.y_max), yp - my >= _q(box.y_min)),
                ))
        rr = _q(radius.radius)
        x = l1 * v["c1"] + l2 * v["c12"]
        y = l1 * v["s1"] + l2 * v["s12"]
        return Claim(
            (("reduced", z3.And(r1 <= rr, r1 >= -rr, r12 <= rr, r12 >= -rr)),
             ("check", z3.Or(*cases))),
            z3.And(x <= _q(box.x_max), x >= _q(box.x_min), y <= _q(box.y_max),
                   y >= _q(box.y_min)),
        )

    def replay(values: Mapping[str, Fraction], obligation: Obligation) -> Replay:
        # Put the REAL cos/sin of every quadrant's angle in place of C, S: a real violation
        # is a configuration that passes the (possibly mutated) check with its exact FK
        # outside the box.
        for k1 in range(4):
            for k12 in range(4):
                phi1 = k1 * math.pi / 2 + float(values["r1"])
                phi12 = k12 * math.pi / 2 + float(values["r12"])
                real = {"r1": values["r1"], "r12": values["r12"],
                        "c1": Fraction(math.cos(phi1)), "s1": Fraction(math.sin(phi1)),
                        "c12": Fraction(math.cos(phi12)), "s12": Fraction(math.sin(phi12))}
                hypotheses, conclusion = obligation.holds_at(real)
                if hypotheses and not conclusion:
                    x, y = arm.fk_exact(np.array([phi1, phi12 - phi1]))
                    return Replay(True, f"q=({phi1:.6g}, {phi12 - phi1:.6g}) rad passes the "
                                        f"check, exact FK ({x:.6g}, {y:.6g}) m is outside")
        return Replay(False, "with the real cos/sin no quadrant passes the check outside the "
                             "box (the counterexample used an enclosure point only)")

    return Obligation(
        name=name,
        statement=(f"∀ q: |FKpoly(q) ± R| ⊂ box ⟹ FK(q) ∈ box, FK = (l1·cos q1 + l2·cos(q1+q2), "
                   f"l1·sin q1 + l2·sin(q1+q2)), l=({float(lengths[0]):g}, "
                   f"{float(lengths[1]):g}) m, box=[{float(box.x_min):g},{float(box.x_max):g}]×"
                   f"[{float(box.y_min):g},{float(box.y_max):g}], degree-{degree} Taylor, "
                   f"R ≤ {float(trig.cos_poly.remainder):.1e}·Σl, all quadrants"),
        variables=("r1", "r12", "c1", "s1", "c12", "s12"),
        build=build, replay=replay, solver="smt",
        meaning="a configuration the polynomial box check accepts really has its end "
                "effector in the box (polynomial arithmetic only)",
    )


EXAMPLE_LENGTHS = (Fraction(1, 2), Fraction(2, 5))
EXAMPLE_BOX = Box(Fraction(-4, 100), Fraction(91, 100), Fraction(-37, 100), Fraction(83, 100))


def obligations() -> list[Obligation]:
    """Return the FK obligations."""
    return [box_check_obligation("fk-2r-box-check", EXAMPLE_LENGTHS, EXAMPLE_BOX)]
