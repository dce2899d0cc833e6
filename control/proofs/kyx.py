"""KeYmaera X export: the hybrid programs of the proofs as `.kyx` archive entries.

Formulas are not typed here: each is a `control.motion.model` function evaluated on Z3 variables
and printed in KeYmaera X syntax by walking the Z3 term (`to_kyx`), so the guard in the
controller, in the Z3 obligations and in the `.kyx` files is one expression.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import z3

from control.motion import model
from hri.core.errors import ConfigError

# Binding strength; higher binds tighter.
_PREC = {"<->": 0, "->": 1, "|": 2, "&": 3, "!": 4, "cmp": 5, "+": 6, "*": 7, "neg": 8,
         "^": 9, "atom": 10}
_CMP = {z3.Z3_OP_LE: "<=", z3.Z3_OP_GE: ">=", z3.Z3_OP_LT: "<", z3.Z3_OP_GT: ">",
        z3.Z3_OP_EQ: "="}


def _num(term: Any) -> tuple[str, int]:
    num, den = term.numerator_as_long(), term.denominator_as_long()
    text = str(abs(num)) if den == 1 else f"{abs(num)}/{den}"
    if num < 0:
        return f"-{text}", _PREC["neg"]
    return text, _PREC["atom"] if den == 1 else _PREC["*"]


def _render(term: Any, names: Mapping[str, str]) -> tuple[str, int]:
    """(text, precedence) of a Z3 term in KeYmaera X syntax."""
    if z3.is_rational_value(term):
        return _num(term)
    if z3.is_true(term):
        return "true", _PREC["atom"]
    if z3.is_false(term):
        return "false", _PREC["atom"]
    if z3.is_const(term) and term.decl().kind() == z3.Z3_OP_UNINTERPRETED:
        name = term.decl().name()
        return names.get(name, name), _PREC["atom"]
    kind = term.decl().kind()
    args = [term.arg(i) for i in range(term.num_args())]

    def wrap(child: Any, min_prec: int) -> str:
        text, prec = _render(child, names)
        return text if prec >= min_prec else f"({text})"

    if kind == z3.Z3_OP_TO_REAL:
        return _render(args[0], names)
    if kind in _CMP:
        p = _PREC["cmp"]
        return f"{wrap(args[0], p + 1)}{_CMP[kind]}{wrap(args[1], p + 1)}", p
    if kind in (z3.Z3_OP_AND, z3.Z3_OP_OR):
        op = "&" if kind == z3.Z3_OP_AND else "|"
        p = _PREC[op]
        return op.join(wrap(a, p + 1) for a in args), p
    if kind == z3.Z3_OP_NOT:
        return f"!{wrap(args[0], _PREC['!'])}", _PREC["!"]
    if kind == z3.Z3_OP_IMPLIES:
        p = _PREC["->"]
        return f"{wrap(args[0], p + 1)}->{wrap(args[1], p)}", p
    if kind == z3.Z3_OP_ADD:
        p = _PREC["+"]
        return "+".join(wrap(a, p) for a in args), p
    if kind == z3.Z3_OP_SUB:
        p = _PREC["+"]
        return wrap(args[0], p) + "".join(f"-{wrap(a, p + 1)}" for a in args[1:]), p
    if kind == z3.Z3_OP_MUL:
        p = _PREC["*"]
        return "*".join(wrap(a, p) for a in args), p
    if kind == z3.Z3_OP_DIV:
        p = _PREC["*"]
        return f"{wrap(args[0], p)}/{wrap(args[1], p + 1)}", p
    if kind == z3.Z3_OP_UMINUS:
        return f"-{wrap(args[0], _PREC['neg'] + 1)}", _PREC["neg"]
    if kind == z3.Z3_OP_POWER:
        p = _PREC["^"]
        return f"{wrap(args[0], p + 1)}^{wrap(args[1], p)}", p
    raise ConfigError(f"cannot print Z3 operator {term.decl()} in KeYmaera X syntax")


def to_kyx(term: Any, names: Mapping[str, str] | None = None) -> str:
    """KeYmaera X text of a Z3 term; names renames variables (KeYmaera X reserves '_')."""
    return _render(term, names or {})[0]


@dataclass(frozen=True)
class KyxModel:
    """One archive entry: constants, program variables and the problem text."""

    name: str
    description: str
    constants: tuple[str, ...]
    variables: tuple[str, ...]
    problem: str

    def text(self) -> str:
        """Render the `.kyx` archive entry."""
        lines = [f'ArchiveEntry "hri/{self.name}"', "", f'Description "{self.description}".',
                 "", "Definitions"]
        lines += [f"  Real {c};" for c in self.constants]
        lines += ["End.", "", "ProgramVariables"]
        lines += [f"  Real {v};" for v in self.variables]
        lines += ["End.", "", "Problem", f"  {self.problem}", "End.", "", "End.", ""]
        return "\n".join(lines)


R = z3.Real
NAMES = {"theta_f": "thetaf", "q_f": "qf", "A_close": "Ac", "B_close": "Bc", "v_max": "vmax"}


def _k(term: Any) -> str:
    return to_kyx(term, NAMES)


def _ode(pos: str, vel: str, acc: str, domain: str) -> str:
    return f"{{{pos}'={vel}, {vel}'={acc}, t'=1 & {domain}t<=T}}"


def seed_model() -> KyxModel:
    """Build the seed's 1-D controller: accelerate with A under Q_A, else brake with −B."""
    th, om, thf, A, B, T = R("theta"), R("omega"), R("theta_f"), R("A"), R("B"), R("T")
    inv = _k(model.invariant(th, om, thf, B))
    guard = _k(model.seed_guard(th, om, thf, A, B, T))
    problem = (f"A>0 & B>0 & T>0 & omega>=0 & {inv}\n  -> [{{ {{ ?({guard}); a:=A; ++ a:=-B; }}\n"
               f"       t:=0; {_ode('theta', 'omega', 'a', 'omega>=0 & ')}\n"
               f"     }}*@invariant({inv})] theta<=thetaf")
    return KyxModel("seed-1d", "Seed controller, one joint (seed eq 8-10, corrected)",
                    ("A", "B", "T", "thetaf"), ("theta", "omega", "a", "t"), problem)


def max_admissible_model() -> KyxModel:
    """Build the maximal-admissible controller: any a in [0, A] under the guard, else −B."""
    th, om, thf, a, B, T = R("theta"), R("omega"), R("theta_f"), R("a"), R("B"), R("T")
    inv = _k(model.invariant(th, om, thf, B))
    guard = _k(model.accel_guard(th, om, thf, a, B, T))
    problem = (f"A>0 & B>0 & T>0 & omega>=0 & {inv}\n"
               f"  -> [{{ {{ a:=*; ?(0<=a & a<=A & {guard}); ++ a:=-B; }}\n"
               f"       t:=0; {_ode('theta', 'omega', 'a', 'omega>=0 & ')}\n"
               f"     }}*@invariant({inv})] theta<=thetaf")
    return KyxModel("max-admissible-1d", "Maximal admissible acceleration, one joint",
                    ("A", "B", "T", "thetaf"), ("theta", "omega", "a", "t"), problem)


def both_directions_model() -> KyxModel:
    """Build the world-frame joint (revolute or prismatic) moving either way: s = sign(q_f − q)."""
    q, v, qf, s, a, B, T = R("q"), R("v"), R("q_f"), R("s"), R("a"), R("B"), R("T")
    inv = _k(model.invariant(s * q, s * v, s * qf, B))
    guard = _k(model.accel_guard(s * q, s * v, s * qf, a, B, T))
    problem = (f"A>0 & B>0 & T>0 & (s=1 | s=-1) & s*v>=0 & {inv}\n"
               f"  -> [{{ {{ a:=*; ?(0<=a & a<=A & {guard}); ++ a:=-B; }}\n"
               f"       u:=s*a; t:=0; {_ode('q', 'v', 'u', 's*v>=0 & ')}\n"
               f"     }}*@invariant({inv})] s*(qf-q)>=0")
    return KyxModel("both-directions", "One joint in world coordinates, either direction",
                    ("A", "B", "T", "qf", "s"), ("q", "v", "a", "u", "t"), problem)


def relative_model() -> KyxModel:
    """Build parallel control on a link-pair gap: closing acceleration anywhere in [−Bc, Ac]."""
    x, c, g, Ac, Bc, T = R("x"), R("c"), R("g"), R("A_close"), R("B_close"), R("T")
    inv = _k(model.invariant(x, c, g, Bc))
    guard = _k(model.relative_guard(g - x, c, Ac, Bc, T))
    problem = (f"Ac>0 & Bc>0 & T>0 & c>=0 & x=0 & {inv}\n"
               f"  -> [{{ {{ ?({guard}); alpha:=*; ?(-Bc<=alpha & alpha<=Ac); ++ alpha:=-Bc; }}\n"
               f"       t:=0; {_ode('x', 'c', 'alpha', 'c>=0 & ')}\n"
               f"     }}*@invariant({inv})] x<=g")
    return KyxModel("relative-guard", "Relative guard for parallel control (gap coordinates)",
                    ("Ac", "Bc", "T", "g"), ("x", "c", "alpha", "t"), problem)


def lever_model() -> KyxModel:
    """Build parallel control of two joints moving one link pair, in joint space (lever arms).

    x_k: joint k's travel towards closing the pair since the start, v_k ≥ 0 its speed; the
    pair's Cartesian approach is at most R1·x1 + R2·x2 (lever-arm lemma, `lever.py`). The
    controller computes the closing terms of `lever.pair_terms` and checks `relative_guard`
    on the remaining gap; otherwise both joints brake (a hold at rest).
    """
    from control.proofs.lever import pair_terms

    x1, x2, v1, v2, a1, a2 = (R(n) for n in ("x1", "x2", "v1", "v2", "a1", "a2"))
    u1, u2, B1, B2, R1, R2 = (R(n) for n in ("au1", "au2", "B1", "B2", "R1", "R2"))
    g, T, Bc = R("g"), R("T"), R("B_close")
    c, Ac, ce, st = pair_terms([R1, R2], [v1, v2], [u1, u2], [B1, B2], T)
    gap_left = g - (R1 * x1 + R2 * x2)
    inv = _k(gap_left >= R1 * (v1 * v1 / (2 * B1)) + R2 * (v2 * v2 / (2 * B2)))
    guard = _k(model.relative_guard(gap_left, R("c"), R("A_close"), Bc, T))
    brake = "{?v1>0; a1:=-B1; ++ ?v1=0; a1:=0;} {?v2>0; a2:=-B2; ++ ?v2=0; a2:=0;}"
    choose = ("a1:=*; a2:=*; ?(a1>=-B1 & a2>=-B2); "
              "{?a1>=0; au1:=a1; ++ ?a1<0; au1:=0;} {?a2>=0; au2:=a2; ++ ?a2<0; au2:=0;}")
    terms = (f"c:={_k(c)}; Ac:={_k(Ac)}; ce:={_k(ce)}; st:={_k(st)}; "
             "{?ce>0; Bc:=ce^2/st; ++ ?ce=0; Bc:=1;}")
    ode = ("{x1'=v1, v1'=a1, x2'=v2, v2'=a2, t'=1 & v1>=0 & v2>=0 & t<=T}")
    problem = (f"T>0 & B1>0 & B2>0 & R1>=0 & R2>=0 & v1>=0 & v2>=0 & x1=0 & x2=0 & {inv}\n"
               f"  -> [{{ {{ {{ {choose} {terms} ?({guard}); }} ++ {brake} }}\n"
               f"       t:=0; {ode}\n"
               f"     }}*@invariant({inv})] R1*x1+R2*x2<=g")
    return KyxModel("lever-arm-2j", "Two joints closing one link pair: relative guard from "
                    "joint-space terms and lever arms", ("B1", "B2", "R1", "R2", "T", "g"),
                    ("x1", "x2", "v1", "v2", "a1", "a2", "au1", "au2", "c", "Ac", "ce", "st",
                     "Bc", "t"), problem)


def ranking_model() -> KyxModel:
    """Build one cycle of the maximal-admissible joint with its ranking postcondition (liveness).

    A box property over one cycle with a ghost θ0 of the start: at the cycle's end (t = T, or
    at rest after a brake) the joint is within tol of θf or advanced by ε. The float margins
    of the brake condition are written as their rationals (`liveness.ROUNDING_MARGIN`, …).
    """
    from control.proofs import liveness

    th, om, thf, a, w, B, T = (R(n) for n in ("theta", "omega", "theta_f", "a", "w", "B", "T"))
    inv = _k(model.invariant(th, om, thf, B))
    guard_a = _k(model.accel_guard(th, om, thf, a, B, T))
    guard_w = _k(model.accel_guard(th, om, thf, w, B, T))
    not_zero = f"!({_k(liveness.robust_zero_guard(thf - th, om, B, T))})"
    pre = ("A>0 & B>0 & T>0 & vmax>0 & tol>0 & b>=B & "
           "w>0 & w<=A & w<=B & 2*T*w<=vmax & 4*T^2*w<=tol & "
           "e1>0 & 8*e1<=tol & e1<=8*B*T^2 & 2*e1<=vmax*T & "
           "v0>0 & 4*T*v0<=tol & v0<=B*T & "
           "eps>0 & eps<=e1 & 4*eps<=w*T^2 & 2*eps<=b*T^2 & 2*b*eps<=v0^2 & "
           f"omega>=0 & omega<=vmax & {inv} & thetaf-theta>tol")
    ctrl = (f"{{ a:=*; ?(a>=0 & a<=A & a*T<=vmax-omega & {guard_a} & "
            f"(w*T<=vmax-omega & {guard_w} -> 2*a>=w)); ++ ?{not_zero}; a:=-b; }}")
    problem = (f"{pre}\n  -> [theta0:=theta; {ctrl}\n"
               f"      t:=0; {_ode('theta', 'omega', 'a', 'omega>=0 & ')}]\n"
               f"     ((t=T | omega=0 & a<0) -> (thetaf-theta<=tol | theta-theta0>=eps))")
    return KyxModel("max-admissible-ranking", "One cycle of the maximal-admissible joint: "
                    "arrive within tol or advance by eps (liveness ranking)",
                    ("A", "B", "b", "T", "vmax", "tol", "thetaf", "w", "e1", "v0", "eps"),
                    ("theta", "theta0", "omega", "a", "t"), problem)


def all_models() -> list[KyxModel]:
    """Return every exported model."""
    return [seed_model(), max_admissible_model(), both_directions_model(), relative_model(),
            lever_model(), ranking_model()]


def write_models(directory: Path) -> list[Path]:
    """Write one `<name>.kyx` per model into directory (created if missing)."""
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for m in all_models():
        path = directory / f"{m.name}.kyx"
        path.write_text(m.text())
        paths.append(path)
    return paths
