"""The goal conditions of the ten VEIL-500 objectives, and whether a home satisfies them.

The conditions live in ``bench/household_objectives.yaml`` (documented there); ``reached``
evaluates one objective against a household domain's knowledge base, grounding nouns the way the
robot does, so a goal says "a table" exactly as a person would.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from lingua_bt.domains.household import Household

Atom = list[Any]


@dataclass(frozen=True)
class Objective:
    number: int
    name: str
    alternatives: tuple[dict[str, Any], ...]


@lru_cache(maxsize=1)
def objectives() -> dict[int, Objective]:
    text = (resources.files("lingua_bt.bench") / "household_objectives.yaml").read_text("utf-8")
    doc = yaml.safe_load(text)
    return {
        int(n): Objective(int(n), str(spec["name"]), tuple(spec["any"]))
        for n, spec in doc["objectives"].items()
    }


def things_named(domain: Household, nouns: str) -> list[str]:
    """The objects a noun names ("a|b": either), as the robot grounds it."""
    out: list[str] = []
    for noun in nouns.split("|"):
        out += domain.named(noun.strip())
    return list(dict.fromkeys(out))


def _term(domain: Household, term: str, binding: dict[str, str]) -> list[str]:
    if term in binding:
        return [binding[term]]
    cid = domain.relations.content_of.get(term)
    if cid is not None:
        return [cid]
    return things_named(domain, term)


def atom_holds(domain: Household, atom: Atom, binding: dict[str, str]) -> bool:
    if atom[0] == "not":
        return not atom_holds(domain, atom[1], binding)
    relation, *terms = atom
    choices = [_term(domain, str(t), binding) for t in terms]
    kb = domain.kb
    for ids in itertools.product(*choices):
        if relation == "on_or_in":
            if kb.holds("on", ids[0], ids[1]) or kb.holds("in", ids[0], ids[1]):
                return True
        elif kb.holds(relation, *ids):
            return True
    return False


def _bindings(domain: Household, variables: dict[str, str]) -> Iterator[dict[str, str]]:
    names = list(variables)
    pools = [things_named(domain, variables[n]) for n in names]
    for ids in itertools.product(*pools):
        yield dict(zip(names, ids, strict=True))


def alternative_holds(domain: Household, alt: dict[str, Any]) -> bool:
    some: dict[str, str] = alt.get("some", {}) or {}
    every: dict[str, str] = alt.get("every", {}) or {}
    atoms: list[Atom] = alt["all"]
    for outer in _bindings(domain, some):
        universal = list(_bindings(domain, every))
        if every and not universal:
            continue
        if all(
            all(atom_holds(domain, a, {**outer, **inner}) for a in atoms)
            for inner in (universal or [{}])
        ):
            return True
    return False


def reached(domain: Household, number: int) -> bool:
    objective = objectives()[number]
    return any(alternative_holds(domain, alt) for alt in objective.alternatives)
