"""The obligation type: a claim over the reals, proved when Z3 finds its negation unsatisfiable.

An `Obligation` names real variables, builds labelled hypotheses and a conclusion as Z3 terms
(from `control.motion.model` functions), and knows how to replay a counterexample numerically with
an independent exact simulation. `discharge` runs Z3 and returns an `ObligationResult`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any, Literal

import z3

from hri.core.errors import ConfigError, HriError

Verdict = Literal["proved", "counterexample", "unknown"]
# "nlsat": Z3's complete procedure for nonlinear real arithmetic (the default);
# "smt": simplify + solve-eqs + the SMT core, far faster when the reasoning is linear in
# high-degree polynomial atoms (the FK check), where the default portfolio stalls ~50 s.
SolverKind = Literal["nlsat", "smt"]
VERDICTS: tuple[Verdict, ...] = ("proved", "counterexample", "unknown")

Vars = Mapping[str, Any]  # variable name -> z3.ArithRef
TermTransform = Callable[[Any, Vars], Any]  # (z3 term, variables) -> z3 term


class ProofError(HriError):
    """An obligation is malformed (unknown variable, missing hypothesis label, bad mutation)."""


@dataclass(frozen=True)
class Claim:
    """∀ variables: (∧ hypotheses) → conclusion, as Z3 terms.

    hypotheses: (label, z3 BoolRef) pairs; labels let tests mutate one assumption by name.
    """

    hypotheses: tuple[tuple[str, Any], ...]
    conclusion: Any

    def hypothesis(self, label: str) -> Any:
        """Return the hypothesis with this label."""
        for name, term in self.hypotheses:
            if name == label:
                return term
        raise ProofError(
            f"no hypothesis labelled {label!r}; labels are "
            f"{', '.join(repr(n) for n, _ in self.hypotheses)}"
        )

    def formula(self) -> Any:
        """Return the implication whose validity is the claim."""
        return z3.Implies(z3.And(*[t for _, t in self.hypotheses]), self.conclusion)


@dataclass(frozen=True)
class Replay:
    """Outcome of simulating a counterexample with exact arithmetic, independent of Z3.

    violated: the simulated system really breaks the property the obligation claims.
    detail: what was simulated and what was found, for the report.
    """

    violated: bool
    detail: str


Builder = Callable[[Vars], Claim]
Replayer = Callable[[Mapping[str, Fraction], "Obligation"], Replay]


@dataclass(frozen=True)
class Obligation:
    """A named safety claim.

    name: unique key (``hri prove --only NAME``); statement: the claim in readable mathematics;
    variables: names of the real variables the claim quantifies over; build: variables ->
    `Claim` (Z3 terms built from `control.motion.model`); replay: exact numerical re-simulation of a
    counterexample, given the values and the (possibly mutated) obligation (None when the
    claim is pure arithmetic with nothing to simulate);
    meaning: one sentence on what a proof of it buys; mutations: term transforms applied
    after building (label, or ``"conclusion"``), used by the mutation tests; solver: which
    Z3 strategy decides it.
    """

    name: str
    statement: str
    variables: tuple[str, ...]
    build: Builder
    replay: Replayer | None = None
    meaning: str = ""
    mutations: tuple[tuple[str, TermTransform], ...] = field(default=())
    solver: SolverKind = "nlsat"

    def __post_init__(self) -> None:
        if not self.name or any(c.isspace() for c in self.name):
            raise ConfigError(f"obligation name {self.name!r} must be non-empty, no spaces")
        if len(set(self.variables)) != len(self.variables):
            raise ConfigError(f"obligation {self.name!r}: variables repeat: {self.variables}")

    def z3_vars(self) -> dict[str, Any]:
        """Fresh Z3 real constants, one per variable name."""
        return {name: z3.Real(name) for name in self.variables}

    def claim(self, v: Vars | None = None) -> Claim:
        """Build the claim (with any mutations applied) over `v` (fresh variables if None)."""
        v = self.z3_vars() if v is None else v
        claim = self.build(v)
        for label, transform in self.mutations:
            if label == "conclusion":
                claim = Claim(claim.hypotheses, transform(claim.conclusion, v))
                continue
            claim.hypothesis(label)  # raises with the valid labels when absent
            claim = Claim(
                tuple((n, transform(t, v) if n == label else t) for n, t in claim.hypotheses),
                claim.conclusion,
            )
        return claim

    def mutated(self, label: str, transform: TermTransform, suffix: str = "mutant") -> Obligation:
        """Return a copy with hypothesis `label` (or ``"conclusion"``) put through `transform`."""
        return replace(self, name=f"{self.name}~{suffix}",
                       mutations=(*self.mutations, (label, transform)))

    def holds_at(self, values: Mapping[str, Fraction]) -> tuple[bool, bool]:
        """(all hypotheses true, conclusion true) at exact values, by Z3 substitution."""
        v = self.z3_vars()
        claim = self.claim(v)
        subs = [(v[n], z3.RealVal(str(values[n]))) for n in self.variables]
        hyp = z3.simplify(z3.substitute(z3.And(*[t for _, t in claim.hypotheses]), *subs))
        con = z3.simplify(z3.substitute(claim.conclusion, *subs))
        return z3.is_true(hyp), z3.is_true(con)


@dataclass(frozen=True)
class ObligationResult:
    """What Z3 said about one obligation.

    counterexample: variable -> exact value (decimal string) when Z3 found one;
    exact: False when a value is an irrational algebraic number shown rounded;
    replay: the numerical re-simulation of the counterexample; values: the same
    counterexample as exact Fractions (not in the JSON).
    """

    name: str
    statement: str
    result: Verdict
    seconds: float
    counterexample: dict[str, str] | None = None
    exact: bool = True
    replay: Replay | None = None
    reason: str = ""
    values: dict[str, Fraction] | None = None
    meaning: str = ""

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict (the `hri prove --json` schema)."""
        out: dict[str, Any] = {"name": self.name, "statement": self.statement,
                               "result": self.result, "seconds": self.seconds}
        if self.meaning:
            out["meaning"] = self.meaning
        if self.counterexample is not None:
            out["counterexample"] = self.counterexample
            out["counterexample_exact"] = self.exact
        if self.replay is not None:
            out["replay"] = {"violated": self.replay.violated, "detail": self.replay.detail}
        if self.reason:
            out["reason"] = self.reason
        return out


def model_value(value: Any) -> tuple[Fraction, bool]:
    """Convert a Z3 model value to a Fraction; also say if exact (algebraic ones are rounded)."""
    if z3.is_rational_value(value):
        return Fraction(value.numerator_as_long(), value.denominator_as_long()), True
    if z3.is_algebraic_value(value):
        approx = value.approx(40)
        return Fraction(approx.numerator_as_long(), approx.denominator_as_long()), False
    raise ProofError(f"Z3 returned a non-numeric model value {value!r}")


def counterexample_values(obligation: Obligation, model: Any,
                          v: Vars) -> tuple[dict[str, Fraction], bool]:
    """Exact values of every variable in a Z3 model (unconstrained ones completed)."""
    values: dict[str, Fraction] = {}
    exact = True
    for name in obligation.variables:
        val, ok = model_value(model.eval(v[name], model_completion=True))
        values[name] = val
        exact = exact and ok
    return values, exact


def format_fraction(x: Fraction) -> str:
    """Exact rationals as 'p/q' plus a decimal, for reading."""
    if x.denominator == 1:
        return str(x.numerator)
    return f"{x.numerator}/{x.denominator} (≈{float(x):.6g})"


def check_limits(timeout_ms: int | None, rlimit: int | None) -> None:
    """Refuse limits that are not positive, or no limit at all (a proof may never return)."""
    if timeout_ms is None and rlimit is None:
        raise ConfigError("give timeout_ms, rlimit or both: without a limit Z3 may never "
                          "return")
    if timeout_ms is not None and timeout_ms <= 0:
        raise ConfigError(f"timeout_ms must be positive, got {timeout_ms}")
    if rlimit is not None and rlimit <= 0:
        raise ConfigError(f"rlimit must be positive, got {rlimit}")


def make_solver(kind: SolverKind, timeout_ms: int | None, rlimit: int | None = None) -> Any:
    """Build a Z3 solver of the given kind with a timeout [ms] and/or a resource limit.

    rlimit counts Z3's own steps, so a verdict under it is the same at any machine load; a
    timeout's is not (None: no such limit).
    """
    if kind == "nlsat":
        # Quantifier-free nonlinear real arithmetic: nlsat decides it, alone. Z3's QF_NRA
        # strategy (SolverFor) moves on to other tactics after wall-clock budgets of seconds,
        # so its path, time and verdict depended on the machine's load; simplifying first
        # makes the steps nlsat takes the same from one check to the next.
        solver = z3.Then("simplify", "propagate-values", "qfnra-nlsat").solver()
    elif kind == "smt":
        solver = z3.Then("simplify", "solve-eqs", "smt").solver()
    else:
        raise ConfigError(f"solver kind {kind!r} is not one of 'nlsat', 'smt'")
    if timeout_ms is not None:
        solver.set("timeout", timeout_ms)
    if rlimit is not None:
        solver.set("rlimit", rlimit)
    return solver


def discharge(obligation: Obligation, timeout_ms: int | None = 20_000, *,
              rlimit: int | None = None) -> ObligationResult:
    """Prove `obligation` by asking Z3 for a model of its negation.

    unsat -> "proved"; sat -> "counterexample" with exact values and a replay; anything else
    (a limit reached, incompleteness) -> "unknown" with Z3's reason. timeout_ms: wall-clock
    limit [ms]; rlimit: Z3's resource limit (see `make_solver`); None: no such limit.
    """
    check_limits(timeout_ms, rlimit)
    started = time.perf_counter()
    v = obligation.z3_vars()
    claim = obligation.claim(v)
    solver = make_solver(obligation.solver, timeout_ms, rlimit)
    solver.add(z3.Not(claim.formula()))
    answer = solver.check()
    if answer == z3.unsat:
        return ObligationResult(obligation.name, obligation.statement, "proved",
                                time.perf_counter() - started, meaning=obligation.meaning)
    if answer == z3.sat:
        values, exact = counterexample_values(obligation, solver.model(), v)
        seconds = time.perf_counter() - started
        replay = (obligation.replay(values, obligation) if obligation.replay is not None
                  else None)
        return ObligationResult(
            obligation.name, obligation.statement, "counterexample", seconds,
            counterexample={k: format_fraction(x) for k, x in values.items()},
            exact=exact, replay=replay, values=values, meaning=obligation.meaning,
        )
    return ObligationResult(obligation.name, obligation.statement, "unknown",
                            time.perf_counter() - started, reason=solver.reason_unknown())


def solve_counterexample(obligation: Obligation, timeout_ms: int | None = 20_000, *,
                         rlimit: int | None = None) -> tuple[dict[str, Fraction], bool] | None:
    """Exact counterexample values (and exactness) if Z3 finds one, else None."""
    check_limits(timeout_ms, rlimit)
    v = obligation.z3_vars()
    solver = make_solver(obligation.solver, timeout_ms, rlimit)
    solver.add(z3.Not(obligation.claim(v).formula()))
    if solver.check() != z3.sat:
        return None
    return counterexample_values(obligation, solver.model(), v)
