"""PDDL front end of the task planner: reads STRIPS domains and problems (with typing) into data.

We tried the PyPI `pddl` package (0.5.1) first: it rejects the upper-case section keywords
(`(:INIT ...`) of the IPC 2000 blocks problems, although PDDL is case-insensitive, and its lark
errors do not name the file. This small reader covers exactly the fragment we plan with
(`:strips`, `:typing`), lower-cases every name, and reports `file:line: expected ..., found ...`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Final

from hri.core.errors import InputDataError, choices

ACCEPTED_REQUIREMENTS: Final = (":strips", ":typing")
ROOT_TYPE: Final = "object"


class PddlError(InputDataError):
    """A PDDL file is malformed or uses a feature outside the STRIPS-with-typing fragment."""


@dataclass(frozen=True)
class Token:
    """One atom of an s-expression with the line it came from."""

    text: str
    line: int


@dataclass(frozen=True)
class SList:
    """One parenthesised s-expression; `line` is the line of its opening parenthesis."""

    items: tuple[Token | SList, ...]
    line: int


SExpr = Token | SList


@dataclass(frozen=True)
class TypedName:
    """A variable (`?x`) or an object name with its declared type."""

    name: str
    type: str


@dataclass(frozen=True)
class Atom:
    """A predicate applied to arguments (variables `?x` in a schema, objects when ground)."""

    predicate: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


@dataclass(frozen=True)
class Predicate:
    """A predicate declaration of the domain."""

    name: str
    params: tuple[TypedName, ...]


@dataclass(frozen=True)
class ActionSchema:
    """A lifted STRIPS action: conjunctive positive precondition, add and delete lists."""

    name: str
    params: tuple[TypedName, ...]
    precondition: tuple[Atom, ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]


@dataclass(frozen=True)
class Domain:
    """A parsed STRIPS domain; `types` maps each type to its parent (`object` is the root)."""

    name: str
    requirements: tuple[str, ...]
    types: dict[str, str]
    constants: tuple[TypedName, ...]
    predicates: dict[str, Predicate]
    actions: tuple[ActionSchema, ...]

    def is_subtype(self, sub: str, sup: str) -> bool:
        """Whether type `sub` equals `sup` or descends from it."""
        seen: set[str] = set()
        t = sub
        while t not in seen:
            if t == sup:
                return True
            seen.add(t)
            t = self.types.get(t, ROOT_TYPE)
        return sup == ROOT_TYPE


@dataclass(frozen=True)
class Problem:
    """A parsed STRIPS problem: objects, ground initial atoms and a conjunctive ground goal."""

    name: str
    domain_name: str
    objects: tuple[TypedName, ...]
    init: frozenset[Atom]
    goal: tuple[Atom, ...]


_TOKEN_RE: Final = re.compile(r"\(|\)|[^\s()]+")


def tokenize(text: str) -> list[tuple[str, int]]:
    """Split PDDL text into lower-cased tokens with 1-based line numbers; `;` starts a comment."""
    out: list[tuple[str, int]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0]
        out.extend((m.group(0).lower(), lineno) for m in _TOKEN_RE.finditer(line))
    return out


def parse_sexpr(text: str, source: str) -> SList:
    """Parse the one top-level s-expression of a PDDL file; raises PddlError naming source:line."""
    tokens = tokenize(text)
    if not tokens:
        raise PddlError(f"{source}:1: expected '(define ...', found an empty file")
    stack: list[tuple[list[SExpr], int]] = []
    result: SList | None = None
    for text_, line in tokens:
        if result is not None:
            raise PddlError(f"{source}:{line}: expected end of file after the closing ')' of "
                            f"'(define ...', found {text_!r}")
        if text_ == "(":
            stack.append(([], line))
        elif text_ == ")":
            if not stack:
                raise PddlError(f"{source}:{line}: unbalanced ')': no '(' is open")
            items, start = stack.pop()
            node = SList(tuple(items), start)
            if stack:
                stack[-1][0].append(node)
            else:
                result = node
        else:
            if not stack:
                raise PddlError(f"{source}:{line}: expected '(', found {text_!r}")
            stack[-1][0].append(Token(text_, line))
    if result is None:
        _, start = stack[-1]
        raise PddlError(f"{source}:{tokens[-1][1]}: expected ')' to close the '(' opened on line "
                        f"{start}, found end of file")
    return result


class _Reader:
    """Shared helpers that turn s-expressions into the data above, with located errors."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, line: int, msg: str) -> PddlError:
        return PddlError(f"{self.source}:{line}: {msg}")

    def describe(self, node: SExpr) -> str:
        if isinstance(node, Token):
            return repr(node.text)
        head = node.items[0] if node.items else None
        return f"'({head.text} ...'" if isinstance(head, Token) else "a list"

    def token(self, node: SExpr, what: str) -> str:
        if not isinstance(node, Token):
            raise self.fail(node.line, f"expected {what}, found {self.describe(node)}")
        return node.text

    def slist(self, node: SExpr, what: str) -> SList:
        if not isinstance(node, SList):
            raise self.fail(node.line, f"expected {what}, found {self.describe(node)}")
        return node

    def keyword_list(self, node: SExpr, keyword: str, what: str) -> SList:
        lst = self.slist(node, what)
        if not lst.items or not isinstance(lst.items[0], Token) or lst.items[0].text != keyword:
            raise self.fail(lst.line, f"expected {what}, found {self.describe(lst)}")
        return lst

    def typed_list(self, items: tuple[SExpr, ...], line: int, variables: bool,
                   what: str) -> tuple[TypedName, ...]:
        """Read `a b - t c` (or `?x ?y - t`), untyped names get `object`."""
        out: list[TypedName] = []
        pending: list[str] = []
        i = 0
        while i < len(items):
            text = self.token(items[i], what)
            if text == "-":
                if i + 1 >= len(items):
                    raise self.fail(items[i].line, f"expected a type name after '-' in {what}, "
                                    "found ')'")
                type_node = items[i + 1]
                if isinstance(type_node, SList):
                    raise self.fail(type_node.line, "expected a type name after '-', found "
                                    f"{self.describe(type_node)} ('either' types are not "
                                    "supported)")
                if not pending:
                    raise self.fail(items[i].line, f"expected a name before '-' in {what}")
                out.extend(TypedName(n, type_node.text) for n in pending)
                pending = []
                i += 2
                continue
            if variables != text.startswith("?"):
                kind = "a variable '?name'" if variables else "a name (not a variable)"
                raise self.fail(items[i].line, f"expected {kind} in {what}, found {text!r}")
            pending.append(text)
            i += 1
        out.extend(TypedName(n, ROOT_TYPE) for n in pending)
        return tuple(out)

    def atom(self, node: SExpr, what: str) -> Atom:
        lst = self.slist(node, what)
        if not lst.items:
            raise self.fail(lst.line, f"expected {what}, found '()'")
        pred = self.token(lst.items[0], f"a predicate name in {what}")
        if pred in ("and", "not", "or", "forall", "exists", "when", "imply", "="):
            raise self.fail(lst.line, f"expected {what}, found {self.describe(lst)} (only "
                            "conjunctions of positive atoms are accepted here)")
        args = tuple(self.token(a, f"an argument of ({pred} ...)") for a in lst.items[1:])
        return Atom(pred, args)

    def conjunction(self, node: SExpr, what: str, allow_not: bool) -> tuple[list[Atom],
                                                                             list[Atom]]:
        """Read an atom, `(and ...)` of atoms or (in effects) `(not atom)`: (positive, negated)."""
        lst = self.slist(node, what)
        if not lst.items:
            return [], []
        head = lst.items[0]
        parts: tuple[SExpr, ...] = (lst,)
        if isinstance(head, Token) and head.text == "and":
            parts = lst.items[1:]
        pos: list[Atom] = []
        neg: list[Atom] = []
        for part in parts:
            p = self.slist(part, f"an atom in {what}")
            if p.items and isinstance(p.items[0], Token) and p.items[0].text == "not":
                if not allow_not:
                    raise self.fail(p.line, f"expected a positive atom in {what}, found "
                                    "'(not ...' (negative preconditions are outside STRIPS)")
                if len(p.items) != 2:
                    raise self.fail(p.line, "expected exactly one atom inside '(not ...)'")
                neg.append(self.atom(p.items[1], f"an atom inside '(not ...)' in {what}"))
            else:
                pos.append(self.atom(p, f"an atom in {what}"))
        return pos, neg


def _header(reader: _Reader, root: SList, kind: str) -> tuple[str, tuple[SExpr, ...]]:
    if not root.items or reader.token(root.items[0], "'define'") != "define":
        raise reader.fail(root.line, f"expected '(define ({kind} NAME) ...', found "
                          f"{reader.describe(root)}")
    if len(root.items) < 2:
        raise reader.fail(root.line, f"expected '({kind} NAME)' after 'define'")
    head = reader.keyword_list(root.items[1], kind, f"'({kind} NAME)'")
    if len(head.items) != 2:
        raise reader.fail(head.line, f"expected '({kind} NAME)' with one name")
    return reader.token(head.items[1], f"a {kind} name"), root.items[2:]


def _check_atom(reader: _Reader, atom: Atom, line: int, predicates: dict[str, Predicate],
                names: set[str], what: str) -> None:
    pred = predicates.get(atom.predicate)
    if pred is None:
        raise reader.fail(line, f"undeclared predicate {atom.predicate!r} in {what}; declared: "
                          f"{choices(sorted(predicates))}")
    if len(atom.args) != len(pred.params):
        raise reader.fail(line, f"predicate {atom.predicate!r} takes {len(pred.params)} "
                          f"arguments, found {len(atom.args)} in {atom}")
    for arg in atom.args:
        if arg not in names:
            kind = "variable" if arg.startswith("?") else "object"
            raise reader.fail(line, f"unknown {kind} {arg!r} in {atom} in {what}")


def parse_domain_text(text: str, source: str = "<domain>") -> Domain:
    """Parse a domain from text; `source` names it in error messages."""
    reader = _Reader(source)
    name, sections = _header(reader, parse_sexpr(text, source), "domain")
    requirements: tuple[str, ...] = ()
    types: dict[str, str] = {}
    constants: tuple[TypedName, ...] = ()
    predicates: dict[str, Predicate] = {}
    actions: list[ActionSchema] = []
    action_lines: list[tuple[SList, int]] = []
    for sec in sections:
        lst = reader.slist(sec, "a domain section '(:keyword ...)'")
        key = reader.token(lst.items[0], "a section keyword") if lst.items else "()"
        if key == ":requirements":
            requirements = tuple(reader.token(r, "a requirement") for r in lst.items[1:])
            for r, node in zip(requirements, lst.items[1:], strict=True):
                if r not in ACCEPTED_REQUIREMENTS:
                    raise reader.fail(node.line, f"unsupported requirement {r!r}; accepted: "
                                      f"{choices(ACCEPTED_REQUIREMENTS)}")
        elif key == ":types":
            for tn in reader.typed_list(lst.items[1:], lst.line, False, "':types'"):
                types[tn.name] = tn.type
        elif key == ":constants":
            constants = reader.typed_list(lst.items[1:], lst.line, False, "':constants'")
        elif key == ":predicates":
            for p in lst.items[1:]:
                pl = reader.slist(p, "a predicate declaration '(name ?x - type ...)'")
                if not pl.items:
                    raise reader.fail(pl.line, "expected a predicate declaration, found '()'")
                pname = reader.token(pl.items[0], "a predicate name")
                params = reader.typed_list(pl.items[1:], pl.line, True,
                                           f"the parameters of predicate {pname!r}")
                predicates[pname] = Predicate(pname, params)
        elif key == ":action":
            action_lines.append((lst, lst.line))
        else:
            accepted = (":requirements", ":types", ":constants", ":predicates", ":action")
            raise reader.fail(lst.line, f"unsupported domain section {key!r}; accepted: "
                              f"{choices(accepted)}")
    known_types = {ROOT_TYPE, *types, *types.values()}
    for lst, line in action_lines:
        actions.append(_action(reader, lst, line, predicates, constants, known_types))
    return Domain(name, requirements, types, constants, predicates, tuple(actions))


def _action(reader: _Reader, lst: SList, line: int, predicates: dict[str, Predicate],
            constants: tuple[TypedName, ...], known_types: set[str]) -> ActionSchema:
    if len(lst.items) < 2:
        raise reader.fail(line, "expected an action name after ':action'")
    aname = reader.token(lst.items[1], "an action name")
    params: tuple[TypedName, ...] = ()
    pre: list[Atom] = []
    add: list[Atom] = []
    delete: list[Atom] = []
    items = lst.items[2:]
    if len(items) % 2:
        raise reader.fail(items[-1].line, f"expected a value after {reader.describe(items[-1])} "
                          f"in action {aname!r}")
    body_lines: dict[str, int] = {}
    for key_node, value in zip(items[::2], items[1::2], strict=True):
        key = reader.token(key_node, f"':parameters', ':precondition' or ':effect' in action "
                           f"{aname!r}")
        body_lines[key] = value.line
        if key == ":parameters":
            pl = reader.slist(value, f"a parameter list '(?x - type ...)' in action {aname!r}")
            params = reader.typed_list(pl.items, pl.line, True, f"the parameters of {aname!r}")
        elif key == ":precondition":
            pre, _ = reader.conjunction(value, f"the precondition of {aname!r}", False)
        elif key == ":effect":
            add, delete = reader.conjunction(value, f"the effect of {aname!r}", True)
        else:
            raise reader.fail(key_node.line, f"expected ':parameters', ':precondition' or "
                              f"':effect' in action {aname!r}, found {key!r}")
    for p in params:
        if p.type not in known_types:
            raise reader.fail(line, f"unknown type {p.type!r} of parameter {p.name} in action "
                              f"{aname!r}; declared types: {choices(sorted(known_types))}")
    names = {p.name for p in params} | {c.name for c in constants}
    for atoms, key in ((pre, ":precondition"), (add, ":effect"), (delete, ":effect")):
        for a in atoms:
            _check_atom(reader, a, body_lines.get(key, line), predicates, names,
                        f"action {aname!r}")
    return ActionSchema(aname, params, tuple(pre), tuple(add), tuple(delete))


def parse_problem_text(text: str, domain: Domain, source: str = "<problem>") -> Problem:
    """Parse a problem from text against its domain; `source` names it in error messages."""
    reader = _Reader(source)
    name, sections = _header(reader, parse_sexpr(text, source), "problem")
    domain_name = ""
    objects: tuple[TypedName, ...] = ()
    init: list[tuple[Atom, int]] = []
    goal: list[Atom] = []
    goal_line = 0
    for sec in sections:
        lst = reader.slist(sec, "a problem section '(:keyword ...)'")
        key = reader.token(lst.items[0], "a section keyword") if lst.items else "()"
        if key == ":domain":
            if len(lst.items) != 2:
                raise reader.fail(lst.line, "expected '(:domain NAME)'")
            domain_name = reader.token(lst.items[1], "a domain name")
            if domain_name != domain.name:
                raise reader.fail(lst.line, f"problem is for domain {domain_name!r} but the "
                                  f"domain file defines {domain.name!r}")
        elif key == ":objects":
            objects = reader.typed_list(lst.items[1:], lst.line, False, "':objects'")
        elif key == ":init":
            init.extend((reader.atom(a, "a ground atom in ':init'"), a.line)
                        for a in lst.items[1:])
        elif key == ":goal":
            if len(lst.items) != 2:
                raise reader.fail(lst.line, "expected '(:goal FORMULA)' with one formula")
            goal, _ = reader.conjunction(lst.items[1], "the goal", False)
            goal_line = lst.line
        elif key == ":requirements":
            continue
        else:
            accepted = (":domain", ":objects", ":init", ":goal", ":requirements")
            raise reader.fail(lst.line, f"unsupported problem section {key!r}; accepted: "
                              f"{choices(accepted)}")
    if goal_line == 0:
        raise reader.fail(1, "expected a '(:goal ...)' section, found none")
    all_objects = (*domain.constants, *objects)
    known_types = {ROOT_TYPE, *domain.types, *domain.types.values()}
    for o in objects:
        if o.type not in known_types:
            raise PddlError(f"{source}: unknown type {o.type!r} of object {o.name!r}; declared "
                            f"types: {choices(sorted(known_types))}")
    names = {o.name for o in all_objects}
    for atom, line in init:
        _check_atom(reader, atom, line, domain.predicates, names, "':init'")
    for atom in goal:
        _check_atom(reader, atom, goal_line, domain.predicates, names, "the goal")
    return Problem(name, domain_name, all_objects, frozenset(a for a, _ in init), tuple(goal))


def parse_domain(path: Path | str) -> Domain:
    """Read and parse a domain file."""
    p = Path(path)
    return parse_domain_text(_read(p), str(p))


def parse_problem(path: Path | str, domain: Domain) -> Problem:
    """Read and parse a problem file against its domain."""
    p = Path(path)
    return parse_problem_text(_read(p), domain, str(p))


def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError as exc:
        raise PddlError(f"cannot read PDDL file {path}: {exc.strerror}") from exc
