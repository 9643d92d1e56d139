"""Goal formulas: atoms joined by and, or and not, in the syntax of the café spec.

An atom is a ground condition (``Condition("On", ("Coffee", "Table2"))``) and is written as the
spec writes it, predicate and terms joined by underscores: ``On_Coffee_Table2``. Formulas print
with ``&``, ``|``, ``~`` and parentheses (``On_Coffee_Table2 & (Active_AC | ~Closed_Curtain)``)
and ``parse`` reads that syntax back, so gold goals and derived ones are the same data.

``dnf`` is the disjunctive normal form as a set of branches, each a set of literals: what the
robot chooses among (it achieves one branch) and what two goals are compared by. It is a small
distribution written here rather than sympy's ``to_dnf`` because the robot needs it on every
request and sympy takes a second to import; the benchmark checks it against sympy.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from itertools import product

from lingua_bt.errors import LinguaError
from lingua_bt.memory.method import Condition

Literal = tuple[str, tuple[str, ...], bool]  # predicate, terms, negated
Branch = frozenset[Literal]
MAX_BRANCHES = 256  # a formula whose normal form is bigger than this is refused, not expanded


class FormulaError(LinguaError):
    kind = "BadGoal"


@dataclass(frozen=True)
class Atom:
    condition: Condition

    def __str__(self) -> str:
        return atom_text(self.condition)


@dataclass(frozen=True)
class Not:
    child: Formula

    def __str__(self) -> str:
        inner = str(self.child)
        return f"~{inner}" if isinstance(self.child, (Atom, Not)) else f"~({inner})"


@dataclass(frozen=True)
class And:
    children: tuple[Formula, ...]

    def __str__(self) -> str:
        return " & ".join(_grouped(c, Or) for c in self.children)


@dataclass(frozen=True)
class Or:
    children: tuple[Formula, ...]

    def __str__(self) -> str:
        return " | ".join(_grouped(c, And) for c in self.children)


Formula = Atom | Not | And | Or


def _grouped(child: Formula, other: type) -> str:
    return f"({child})" if isinstance(child, other) else str(child)


def atom_text(c: Condition) -> str:
    """``On(Coffee, Table2)`` as the spec writes it: ``On_Coffee_Table2``."""
    return "_".join((c.predicate, *c.terms))


def literal(c: Condition) -> Formula:
    """An atom, negated when the condition is."""
    atom = Atom(Condition(c.predicate, c.terms))
    return Not(atom) if c.negated else atom


def conj(parts: Iterable[Formula]) -> Formula | None:
    """The conjunction of the parts (flattened, duplicates dropped), None when there are none."""
    return _join(parts, And)


def disj(parts: Iterable[Formula]) -> Formula | None:
    return _join(parts, Or)


def _join(parts: Iterable[Formula], kind: type[And] | type[Or]) -> Formula | None:
    flat: list[Formula] = []
    for p in parts:
        for q in p.children if isinstance(p, kind) else (p,):
            if q not in flat:
                flat.append(q)
    if not flat:
        return None
    return flat[0] if len(flat) == 1 else kind(tuple(flat))


def negate(f: Formula) -> Formula:
    return f.child if isinstance(f, Not) else Not(f)


# --- normal form -----------------------------------------------------------------------------
def dnf(f: Formula) -> frozenset[Branch]:
    """The disjunctive normal form as a set of branches (contradictory branches dropped)."""
    return frozenset(dnf_branches(f))


def dnf_branches(f: Formula) -> list[Branch]:
    """The branches of the normal form in the order the formula gives them (the order a person
    said the alternatives), each once, contradictory ones dropped."""
    return [b for b in dict.fromkeys(_dnf(f, False)) if not _contradictory(b)]


def _dnf(f: Formula, negated: bool) -> list[Branch]:
    match f:
        case Atom(condition=c):
            return [frozenset({(c.predicate, c.terms, negated)})]
        case Not(child=child):
            return _dnf(child, not negated)
        case And(children=children) | Or(children=children):
            conjunctive = isinstance(f, And) != negated  # De Morgan
            parts = [_dnf(c, negated) for c in children]
            if not conjunctive:
                return [b for p in parts for b in p]
            size = 1
            for p in parts:
                size *= max(1, len(p))
            if size > MAX_BRANCHES:
                raise FormulaError("That goal has too many alternatives for me to consider.")
            return [frozenset().union(*combo) for combo in product(*parts)]
    raise TypeError(f"not a formula: {f!r}")


def _contradictory(branch: Branch) -> bool:
    return any((p, t, not n) in branch for p, t, n in branch)


def branch_conditions(branch: Branch) -> list[Condition]:
    """A branch as the conditions the planner and the ``Holds`` leaf take, in a stable order."""
    return [Condition(p, t, n) for p, t, n in sorted(branch, key=lambda lit: (lit[0], lit[1]))]


def atoms(f: Formula) -> list[Condition]:
    """Every atom of a formula, once, in order of appearance."""
    found: list[Condition] = []
    stack = [f]
    while stack:
        node = stack.pop(0)
        if isinstance(node, Atom):
            if node.condition not in found:
                found.append(node.condition)
        elif isinstance(node, Not):
            stack.insert(0, node.child)
        else:
            stack[0:0] = list(node.children)
    return found


def evaluate(f: Formula, holds: Callable[[Condition], bool]) -> bool:
    """Whether a formula holds, given which atoms do."""
    match f:
        case Atom(condition=c):
            return holds(c)
        case Not(child=child):
            return not evaluate(child, holds)
        case And(children=children):
            return all(evaluate(c, holds) for c in children)
        case Or(children=children):
            return any(evaluate(c, holds) for c in children)
    raise TypeError(f"not a formula: {f!r}")


# --- reading the spec's syntax -----------------------------------------------------------------
_TOKEN = re.compile(r"\s*(?:(\()|(\))|(&)|(\|)|(~)|([A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*))")


def parse_atom(text: str) -> Condition:
    """``On_Coffee_Table2`` to ``Condition("On", ("Coffee", "Table2"))``."""
    predicate, *terms = text.split("_")
    if not terms:
        raise FormulaError(f"'{text}' is not an atom (a predicate and its terms joined by '_').")
    return Condition(predicate, tuple(terms))


def parse(text: str) -> Formula:
    """Read a goal written as the spec writes them: atoms, ``&``, ``|``, ``~``, parentheses."""
    tokens: list[tuple[str, str]] = []
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise FormulaError(f"I can't read the goal '{text}' from character {pos + 1} on.")
        kind = ("(", ")", "&", "|", "~", "atom")[m.lastindex - 1 if m.lastindex else 0]
        tokens.append((kind, m.group(m.lastindex or 0)))
        pos = m.end()
        while pos < len(text) and text[pos].isspace():
            pos += 1
    reader = _Reader(tokens, text)
    formula = reader.disjunction()
    if reader.pos != len(tokens):
        raise FormulaError(f"I can't read the goal '{text}': something is left over at the end.")
    return formula


class _Reader:
    """Recursive descent: ``|`` binds loosest, then ``&``, then ``~``."""

    def __init__(self, tokens: list[tuple[str, str]], text: str) -> None:
        self.tokens, self.text, self.pos = tokens, text, 0

    def peek(self) -> str | None:
        return self.tokens[self.pos][0] if self.pos < len(self.tokens) else None

    def take(self, kind: str) -> str:
        if self.peek() != kind:
            raise FormulaError(f"I can't read the goal '{self.text}': expected '{kind}'.")
        self.pos += 1
        return self.tokens[self.pos - 1][1]

    def disjunction(self) -> Formula:
        parts = [self.conjunction()]
        while self.peek() == "|":
            self.pos += 1
            parts.append(self.conjunction())
        return parts[0] if len(parts) == 1 else Or(tuple(parts))

    def conjunction(self) -> Formula:
        parts = [self.negation()]
        while self.peek() == "&":
            self.pos += 1
            parts.append(self.negation())
        return parts[0] if len(parts) == 1 else And(tuple(parts))

    def negation(self) -> Formula:
        if self.peek() == "~":
            self.pos += 1
            return Not(self.negation())
        if self.peek() == "(":
            self.pos += 1
            inner = self.disjunction()
            self.take(")")
            return inner
        return Atom(parse_atom(self.take("atom")))
