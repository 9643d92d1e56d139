"""The knowledge base: what the robot believes about its world.

Objects have an id, a type from a ``TypeHierarchy`` (a query for ``object`` finds blocks),
attributes (colour...) and a position. Relations are either stored facts (``locked(brakes)``) or
computed by callbacks registered per predicate (``on``/``in``/``near`` from geometry), so they never
go stale while things move. Domains own a knowledge base and keep it up to date; everything else
only reads it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from lingua_bt.world.events import EventLog

Position = tuple[float, float, float]
Fact = tuple[str, ...]  # (predicate, subject[, object])

# A computed relation answers "does pred(a, b) hold?"; b is None for one-place predicates.
RelationFn = Callable[["KnowledgeBase", str, "str | None"], bool]
# Optionally it can also list the facts that hold, so a planner need not test every pair.
ListingFn = Callable[["KnowledgeBase"], Iterable[Fact]]


class TypeHierarchy:
    """Single-inheritance type tree with ``thing`` at the root."""

    ROOT = "thing"

    def __init__(self, parents: dict[str, str] | None = None) -> None:
        self._parent: dict[str, str] = {}
        for child, parent in (parents or {}).items():
            self.add(child, parent)

    def add(self, type_: str, parent: str = ROOT) -> None:
        if type_ != self.ROOT:
            self._parent[type_] = parent

    def __contains__(self, type_: str) -> bool:
        return type_ == self.ROOT or type_ in self._parent

    def ancestors(self, type_: str) -> list[str]:
        """The type itself and every supertype up to the root."""
        chain = [type_]
        while chain[-1] in self._parent:
            chain.append(self._parent[chain[-1]])
        if chain[-1] != self.ROOT:
            chain.append(self.ROOT)
        return chain

    def is_a(self, type_: str, ancestor: str) -> bool:
        return ancestor in self.ancestors(type_)

    def types(self) -> list[str]:
        return [self.ROOT, *sorted(self._parent)]

    def to_dict(self) -> dict[str, str]:
        return dict(sorted(self._parent.items()))


@dataclass
class Thing:
    """One object of the world. Mutable: domains move things and change their attributes."""

    id: str
    type: str
    attributes: dict[str, Any] = field(default_factory=dict)
    position: Position = (0.0, 0.0, 0.0)
    names: tuple[str, ...] = ()  # extra nouns it answers to ("home" for the table)

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "type": self.type,
            "attributes": dict(self.attributes),
            "position": [round(c, 4) for c in self.position],
        }

    def describe(self) -> str:
        """A short phrase for people: "red block"."""
        colour = self.attributes.get("color")
        return f"{colour} {self.type}" if colour else self.type


class KnowledgeBase:
    """Objects, stored facts and computed relations of one world."""

    def __init__(self, types: TypeHierarchy | None = None) -> None:
        self.types = types or TypeHierarchy()
        self._things: dict[str, Thing] = {}
        self._facts: set[Fact] = set()
        self._by_predicate: dict[str, set[Fact]] = {}  # the same facts, by predicate
        self._computed: dict[str, RelationFn] = {}
        self._listings: dict[str, ListingFn] = {}
        self._counters: dict[str, int] = {}
        self.events = EventLog()  # what happened (states are the relations below)

    # --- objects -------------------------------------------------------------------------
    def add(self, thing: Thing) -> Thing:
        if thing.type not in self.types:
            self.types.add(thing.type)
        self._things[thing.id] = thing
        return thing

    def new_id(self, type_: str) -> str:
        """A fresh id ``<type>_<n>`` never used before in this knowledge base."""
        n = self._counters.get(type_, 0) + 1
        while f"{type_}_{n}" in self._things:
            n += 1
        self._counters[type_] = n
        return f"{type_}_{n}"

    def remove(self, thing_id: str) -> None:
        self._things.pop(thing_id, None)
        self._facts = {f for f in self._facts if thing_id not in f[1:]}
        self._by_predicate = {}
        for f in self._facts:
            self._by_predicate.setdefault(f[0], set()).add(f)

    def get(self, thing_id: str) -> Thing | None:
        return self._things.get(thing_id)

    def __getitem__(self, thing_id: str) -> Thing:
        return self._things[thing_id]

    def __contains__(self, thing_id: str) -> bool:
        return thing_id in self._things

    def things(self, type_: str | None = None) -> list[Thing]:
        """All objects, or those of a type or any of its subtypes, in insertion order."""
        if type_ is None:
            return list(self._things.values())
        return [t for t in self._things.values() if self.types.is_a(t.type, type_)]

    # --- relations -----------------------------------------------------------------------
    def register_relation(
        self, predicate: str, fn: RelationFn, listing: ListingFn | None = None
    ) -> None:
        """Compute ``predicate`` with ``fn``; ``listing``, if given, lists the facts that hold."""
        self._computed[predicate] = fn
        if listing is not None:
            self._listings[predicate] = listing

    def assert_fact(self, *fact: str) -> None:
        self._facts.add(fact)
        self._by_predicate.setdefault(fact[0], set()).add(fact)

    def retract_fact(self, *fact: str) -> None:
        self._facts.discard(fact)
        self._by_predicate.get(fact[0], set()).discard(fact)

    def holds(self, predicate: str, subject: str, obj: str | None = None) -> bool:
        fn = self._computed.get(predicate)
        if fn is not None:
            # Nothing holds of a thing that is not (or no longer) in the world: a block taken
            # away mid-task makes its relations false instead of breaking every callback.
            if subject not in self._things or (obj is not None and obj not in self._things):
                return False
            return fn(self, subject, obj)
        fact = (predicate, subject) if obj is None else (predicate, subject, obj)
        if fact in self._facts:
            return True
        thing = self._things.get(subject) if obj is None else None
        # "red(block_1)": a one-place predicate also holds as an attribute value or a true flag
        return thing is not None and any(
            value == predicate or (value is True and key == predicate)
            for key, value in thing.attributes.items()
        )

    def stored_facts(self) -> set[Fact]:
        """The facts that were asserted (told or set by the domain), not computed ones."""
        return set(self._facts)

    def facts_of(self, predicate: str) -> list[Fact] | None:
        """The facts of one predicate that hold now: the stored ones, or a computed relation's
        listing; None for a computed relation that cannot list them (ask ``holds`` instead)."""
        if predicate in self._computed:
            listing = self._listings.get(predicate)
            return None if listing is None else [tuple(f) for f in listing(self)]
        return list(self._by_predicate.get(predicate, ()))

    def predicates(self) -> list[str]:
        return sorted({f[0] for f in self._facts} | set(self._computed))

    def facts(self) -> list[Fact]:
        """Every fact that holds now: stored ones and computed ones over all pairs of objects."""
        out = set(self._facts)
        ids = list(self._things)
        for predicate, fn in self._computed.items():
            for a in ids:
                if fn(self, a, None):
                    out.add((predicate, a))
                for b in ids:
                    if a != b and fn(self, a, b):
                        out.add((predicate, a, b))
        return sorted(out)

    def snapshot(self) -> dict[str, Any]:
        """Plain-data state: objects and facts (the ``--state-json`` shape, without time)."""
        return {
            "objects": [t.to_dict() for t in self._things.values()],
            "relations": [list(f) for f in self.facts()],
        }
