"""The KeYmaera X export: generated, well-formed, and printing the same model expressions."""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from control.motion import model
from control.proofs.kyx import NAMES, all_models, to_kyx, write_models

KEYWORDS = {"true", "false"}


def kyx_to_python(text: str) -> str:
    """Translate a KeYmaera X formula/term into Python (for numerical evaluation)."""
    text = re.sub(r"(?<![<>!=])=(?!=)", "==", text)
    return (text.replace("^", "**").replace("&", " and ").replace("|", " or ")
            .replace("!", " not "))


def evaluate(text: str, values: dict[str, Fraction]) -> Any:
    return eval(kyx_to_python(text), {"__builtins__": {}}, dict(values))  # noqa: S307


def test_models_are_written_and_well_formed(tmp_path: Path) -> None:
    paths = write_models(tmp_path)
    assert len(paths) == len(all_models()) == 6
    for path, m in zip(paths, all_models(), strict=True):
        text = path.read_text()
        assert text.startswith(f'ArchiveEntry "hri/{m.name}"')
        for section in ("Definitions", "ProgramVariables", "Problem"):
            assert text.count(f"\n{section}\n") == 1
        assert text.count("End.") == 4  # three sections and the entry
        for open_, close in ("()", "{}", "[]"):
            depth = 0
            for ch in m.problem:
                depth += (ch == open_) - (ch == close)
                assert depth >= 0, f"{m.name}: unbalanced {open_}{close}"
            assert depth == 0, f"{m.name}: unbalanced {open_}{close}"
        declared = set(m.constants) | set(m.variables)
        body = m.problem.replace("@invariant(", "(")
        used = set(re.findall(r"[A-Za-z][A-Za-z0-9]*", body)) - KEYWORDS
        assert used <= declared, f"{m.name}: undeclared {used - declared}"
        assert not set(m.constants) & set(m.variables)
        assert "_" not in m.problem  # KeYmaera X reserves '_' in names


def test_guards_in_files_are_the_model_expressions() -> None:
    th, om, thf, a, A, B, T = (z3.Real(n) for n in ("theta", "omega", "theta_f", "a", "A", "B",
                                                     "T"))
    models = {m.name: m for m in all_models()}
    seed_guard = to_kyx(model.seed_guard(th, om, thf, A, B, T), NAMES)
    assert f"?({seed_guard});" in models["seed-1d"].problem
    guard = to_kyx(model.accel_guard(th, om, thf, a, B, T), NAMES)
    assert guard in models["max-admissible-1d"].problem
    inv = to_kyx(model.invariant(th, om, thf, B), NAMES)
    assert f"@invariant({inv})" in models["seed-1d"].problem


def test_printed_guard_evaluates_like_the_float_guard() -> None:
    # Independent check of the printer: evaluate the KeYmaera X text with Python and compare
    # with the model function on the same exact inputs.
    th, om, thf, a, B, T = (z3.Real(n) for n in ("theta", "omega", "theta_f", "a", "B", "T"))
    text = to_kyx(model.accel_guard(th, om, thf, a, B, T), NAMES)
    rng = np.random.default_rng(3)
    agree = {True: 0, False: 0}
    for _ in range(400):
        vals = [Fraction(float(x)) for x in rng.uniform(-2.0, 2.0, 6)]
        vals[1], vals[4], vals[5] = abs(vals[1]), abs(vals[4]) + 1, abs(vals[5]) / 4
        names = dict(zip(("theta", "omega", "thetaf", "a", "B", "T"), vals, strict=True))
        expected = model.accel_guard(*vals)
        assert evaluate(text, names) == expected
        agree[bool(expected)] += 1
    assert agree[True] > 20 and agree[False] > 20


leaf = st.sampled_from(["x", "y", "z"]).map(z3.Real) | st.integers(-3, 3).map(z3.RealVal)


def _combine(children: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    return st.one_of(
        st.tuples(children, children).map(lambda p: p[0] + p[1]),
        st.tuples(children, children).map(lambda p: p[0] - p[1]),
        st.tuples(children, children).map(lambda p: p[0] * p[1]),
        children.map(lambda c: -c),
    )


@settings(max_examples=200, deadline=None)
@given(term=st.recursive(leaf, _combine, max_leaves=8),
       values=st.tuples(st.integers(-5, 5), st.integers(-5, 5), st.integers(-5, 5)))
def test_printer_respects_precedence(term: Any, values: tuple[int, int, int]) -> None:
    names = dict(zip("xyz", (Fraction(v) for v in values), strict=True))
    subs = [(z3.Real(k), z3.RealVal(int(v))) for k, v in names.items()]
    expected = z3.simplify(z3.substitute(term, *subs))
    got = evaluate(to_kyx(term), names)
    assert Fraction(got) == Fraction(expected.as_fraction())


def test_lever_and_ranking_models_print_the_proof_expressions() -> None:
    from control.proofs import liveness
    from control.proofs.kyx import lever_model, ranking_model
    g, x1, x2, R1, R2, T = (z3.Real(n) for n in ("g", "x1", "x2", "R1", "R2", "T"))
    guard = to_kyx(model.relative_guard(g - (R1 * x1 + R2 * x2), z3.Real("c"),
                                        z3.Real("A_close"), z3.Real("B_close"), T), NAMES)
    assert f"?({guard});" in lever_model().problem
    th, om, thf, B = (z3.Real(n) for n in ("theta", "omega", "theta_f", "B"))
    brake = to_kyx(liveness.robust_zero_guard(thf - th, om, B, T), NAMES)
    assert f"?!({brake}); a:=-b;" in ranking_model().problem
    # The printed guard evaluates like the float guard of the controller.
    values = {"g": Fraction(1, 3), "x1": Fraction(1, 50), "x2": Fraction(1, 70),
              "R1": Fraction(7, 10), "R2": Fraction(2, 5), "T": Fraction(1, 250),
              "c": Fraction(3, 2), "Ac": Fraction(5), "Bc": Fraction(9, 2)}
    for gap in (Fraction(1, 3), Fraction(1, 100), Fraction(1, 1000)):
        values["g"] = gap
        gap_left = gap - (values["R1"] * values["x1"] + values["R2"] * values["x2"])
        assert evaluate(guard, values) == model.relative_guard(
            gap_left, values["c"], values["Ac"], values["Bc"], values["T"])
