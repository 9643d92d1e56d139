#!/usr/bin/env python3
"""Check café gold files: every goal parses and uses only atoms the domain spec allows.

The spec is ../shared/data/cafe/domain_spec.txt (beside the checkout). Its
[Condition Predicates] line gives the predicate templates (``On_<items>_<place>``),
its [Objects] section the object lists (``<items_place>=<items>+<place>`` is resolved),
and its [Few-shot Demonstrations] the example goals, which must parse too.

A gold file is JSONL, one object a line: ``id`` (unique), ``text``, ``goal`` (a formula
over the atoms with ``&``, ``|``, ``~`` and parentheses, or null for a turn that is not a
request or cannot be expressed; a null goal needs a ``note`` saying why), ``note``, and
optionally ``register``. A goal must also be satisfiable (a contradiction can never be
executed), and no text may be one of the spec's demonstrations.

Standard library only. Exit status 0 when every file is clean, 1 otherwise.

Usage: python3 tools/check_cafe_gold.py [--spec PATH] [FILE.jsonl ...]
       (default FILE: benchmarks/cafe/heldout.jsonl)
"""

from __future__ import annotations

import argparse
import ast
import itertools
import json
import re
import sys
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULT_SPEC = REPO.parent / "shared" / "data" / "cafe" / "domain_spec.txt"
DEFAULT_FILES = [REPO / "benchmarks" / "cafe" / "heldout.jsonl"]
REGISTERS = {
    "imperative",
    "polite",
    "goal",
    "constraint",
    "choice",
    "condition",
    "multi-sentence",
    "not-expressible",
}
KEYS = {"id", "text", "goal", "note"}
MAX_ATOMS = 16  # the satisfiability check enumerates 2**n assignments
TOKEN = re.compile(r"\s*(?:([A-Za-z][A-Za-z0-9_]*)|([&|~()]))")
CATEGORY = re.compile(r"<([a-z_]+)>")

Formula = tuple  # ("atom", name) | ("not", f) | ("and", f, g) | ("or", f, g)


@dataclass(frozen=True)
class Spec:
    templates: dict[str, list[str]]  # predicate name -> category of each argument
    categories: dict[str, frozenset[str]]
    demonstrations: list[tuple[str, str]]  # (instruction, goal)

    def atom_error(self, atom: str) -> str | None:
        """Why ``atom`` is not one the spec allows, or None when it is."""
        name, *args = atom.split("_")
        if name not in self.templates:
            return f"unknown predicate {name!r} in {atom!r}"
        slots = self.templates[name]
        if len(args) != len(slots):
            return f"{atom!r}: {name} takes {len(slots)} argument(s)"
        for arg, slot in zip(args, slots, strict=True):
            if arg not in self.categories[slot]:
                return f"{atom!r}: {arg!r} is not in <{slot}>"
        return None


def sections(text: str) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    current = ""
    for line in text.splitlines():
        head = re.fullmatch(r"\[(.+)\]", line.strip())
        if head:
            current = head.group(1)
            out[current] = []
        elif line.strip():
            out.setdefault(current, []).append(line.strip())
    return out


def read_spec(path: Path) -> Spec:
    parts = sections(path.read_text(encoding="utf-8"))
    definitions = {}
    for line in parts["Objects"]:
        name, _, value = line.partition("=")
        head = CATEGORY.fullmatch(name.strip())
        if not head:
            raise ValueError(f"not a category definition: {line!r}")
        definitions[head.group(1)] = value.strip()

    categories: dict[str, frozenset[str]] = {}

    def resolve(name: str) -> frozenset[str]:
        if name not in categories:
            members: set[str] = set()
            for term in definitions[name].split("+"):
                ref = CATEGORY.fullmatch(term.strip())
                members |= resolve(ref.group(1)) if ref else set(ast.literal_eval(term.strip()))
            categories[name] = frozenset(members)
        return categories[name]

    for name in definitions:
        resolve(name)
    templates = {}
    for template in " ".join(parts["Condition Predicates"]).split(","):
        name, *slots = template.strip().split("_<")
        templates[name] = [slot.rstrip(">") for slot in slots]
    for slots in templates.values():
        missing = [s for s in slots if s not in categories]
        if missing:
            raise ValueError(f"the spec uses undefined categories {missing}")
    lines = parts["Few-shot Demonstrations"]
    demos = [
        (line.removeprefix("Instruction:").strip(), goal)
        for line, goal in zip(lines[::2], lines[1::2], strict=True)
        if line.startswith("Instruction:")
    ]
    return Spec(templates, categories, demos)


def tokenize(text: str) -> list[str]:
    tokens, pos = [], 0
    while pos < len(text.rstrip()):
        m = TOKEN.match(text, pos)
        if not m:
            raise ValueError(f"unexpected character at {pos}: {text[pos:]!r}")
        tokens.append(m.group(1) or m.group(2))
        pos = m.end()
    return tokens


def parse(text: str) -> Formula:
    """Parse a goal: ``|`` binds loosest, then ``&``, then ``~``; parentheses group."""
    tokens = tokenize(text)
    pos = 0

    def peek() -> str | None:
        return tokens[pos] if pos < len(tokens) else None

    def take(expected: str | None = None) -> str:
        nonlocal pos
        tok = peek()
        if tok is None or (expected is not None and tok != expected):
            raise ValueError(f"expected {expected or 'more'} at token {pos} of {text!r}")
        pos += 1
        return tok

    def binary(op: str, sym: str, operand: Callable[[], Formula]) -> Formula:
        left = operand()
        while peek() == sym:
            take(sym)
            left = (op, left, operand())
        return left

    def disjunction() -> Formula:
        return binary("or", "|", conjunction)

    def conjunction() -> Formula:
        return binary("and", "&", negation)

    def negation() -> Formula:
        tok = peek()
        if tok == "~":
            take("~")
            return ("not", negation())
        if tok == "(":
            take("(")
            inner = disjunction()
            take(")")
            return inner
        if tok is None or tok in "&|)":
            raise ValueError(f"an atom expected at token {pos} of {text!r}")
        return ("atom", take())

    formula = disjunction()
    if pos != len(tokens):
        raise ValueError(f"trailing {tokens[pos]!r} in {text!r}")
    return formula


def atoms(formula: Formula) -> set[str]:
    if formula[0] == "atom":
        return {formula[1]}
    return set().union(*(atoms(sub) for sub in formula[1:]))


def holds(formula: Formula, world: dict[str, bool]) -> bool:
    kind = formula[0]
    if kind == "atom":
        return world[formula[1]]
    if kind == "not":
        return not holds(formula[1], world)
    if kind == "and":
        return holds(formula[1], world) and holds(formula[2], world)
    return holds(formula[1], world) or holds(formula[2], world)


def satisfiable(formula: Formula) -> bool:
    names = sorted(atoms(formula))
    if len(names) > MAX_ATOMS:
        raise ValueError(f"{len(names)} atoms: too many to check satisfiability")
    return any(
        holds(formula, dict(zip(names, values, strict=True)))
        for values in itertools.product((False, True), repeat=len(names))
    )


def goal_errors(goal: str, spec: Spec) -> list[str]:
    try:
        formula = parse(goal)
    except ValueError as err:
        return [f"does not parse: {err}"]
    errors = [e for e in map(spec.atom_error, sorted(atoms(formula))) if e]
    if not errors and not satisfiable(formula):
        errors.append(f"{goal!r} is a contradiction: no final state satisfies it")
    return errors


def normal(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


def check_file(path: Path, spec: Spec) -> tuple[list[str], Counter[str]]:
    """The errors of one gold file (each prefixed by file:line) and its count by register."""
    errors: list[str] = []
    registers: Counter[str] = Counter()
    demos = {normal(text) for text, _ in spec.demonstrations}
    seen: set[str] = set()
    lines = path.read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, 1):
        where = f"{path.name}:{number}"
        try:
            row = json.loads(line)
        except json.JSONDecodeError as err:
            errors.append(f"{where}: not JSON ({err})")
            continue
        if not isinstance(row, dict) or not row.keys() >= KEYS:
            errors.append(f"{where}: an object with keys {sorted(KEYS)} expected")
            continue
        if row["id"] in seen:
            errors.append(f"{where}: duplicate id {row['id']!r}")
        seen.add(row["id"])
        if not isinstance(row["text"], str) or not row["text"].strip():
            errors.append(f"{where}: empty text")
        elif normal(row["text"]) in demos:
            errors.append(f"{where}: the text is one of the spec's demonstrations")
        if not isinstance(row["note"], str):
            errors.append(f"{where}: note must be a string")
        register = row.get("register", "")
        if "register" in row and register not in REGISTERS:
            errors.append(f"{where}: unknown register {register!r}")
        registers[register] += 1
        goal = row["goal"]
        if goal is None:
            if not str(row["note"]).strip():
                errors.append(f"{where}: a null goal needs a note saying why")
        elif isinstance(goal, str):
            errors += [f"{where}: {e}" for e in goal_errors(goal, spec)]
        else:
            errors.append(f"{where}: goal must be a string or null")
    return errors, registers


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", type=Path, default=DEFAULT_FILES)
    parser.add_argument("--spec", type=Path, default=DEFAULT_SPEC)
    args = parser.parse_args(argv)
    try:
        spec = read_spec(args.spec)
    except (OSError, KeyError, ValueError, SyntaxError) as err:
        print(f"cannot read the spec {args.spec}: {err}", file=sys.stderr)
        return 1
    failed = [
        f"demonstration {g!r}: {e}" for _, g in spec.demonstrations for e in goal_errors(g, spec)
    ]
    for path in args.files:
        try:
            errors, registers = check_file(path, spec)
        except OSError as err:
            failed.append(f"{path}: {err}")
            continue
        failed += errors
        total = sum(registers.values())
        counts = ", ".join(f"{name or '(none)'} {n}" for name, n in sorted(registers.items()))
        print(f"{path.name}: {total} rows ({counts}); {len(errors)} error(s)")
    for error in failed:
        print(error, file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
