"""The knowledge base: what the robot believes about its world.

Objects have an id, a type from a ``TypeHierarchy`` (a query for ``object`` finds blocks),
attributes (colour...) and a position. Relations are either stored facts (``locked(brakes)``) or
computed by callbacks registered per predicate (``on``/``in``/``near`` from geometry), so they never
go stale while things move. Domains own a knowledge base and keep it up to date; everything else
only reads it.

**Version.** ``version`` changes whenever anything the knowledge base holds changes: a thing added,
removed, moved, retyped, renamed or given another attribute value (things report it themselves,
see ``world.things``), a fact asserted or retracted, a type or relation added, an event recorded.
A reader that derives something from the knowledge base (a condition's outcome, a Subtree's
expansion, the planner's ground actions) may keep it for as long as the version stays the same.

That holds for what the knowledge base can see. A computed relation is registered ``pure`` when
its callback reads nothing but this knowledge base; one that reads anything else (the clock: "the
bell is ringing" for three seconds after a ring; another model of the world) is *volatile*, the
default, and every time one is asked ``volatile_reads`` goes up: a reader that saw it go up while
it derived something must not keep the result, since the relation can change while the version
does not. A domain that changes something a pure relation reads in a way the knowledge base
cannot see calls ``touch()``.

**Indices.** Things by type, things by attribute word (``"red"``, or a key whose value is
``True``), stored facts by predicate, and whatever grounding derives from which things there are
(``indexed``): kept up to date or rebuilt when what they depend on changes.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable
from typing import Any, TypeVar

from lingua_bt.world.events import EventLog
from lingua_bt.world.things import Attributes, Position, Thing
from lingua_bt.world.types import TypeHierarchy

# Things and types live in their own modules; they stay importable from here.
__all__ = [
    "Attributes",
    "Fact",
    "KnowledgeBase",
    "Position",
    "RelationFn",
    "Thing",
    "TypeHierarchy",
]

Fact = tuple[str, ...]  # (predicate, subject[, object])
T = TypeVar("T")

# A computed relation answers "does pred(a, b) hold?"; b is None for one-place predicates.
RelationFn = Callable[["KnowledgeBase", str, "str | None"], bool]
# Optionally it can also list the facts that hold, so a planner need not test every pair.
ListingFn = Callable[["KnowledgeBase"], Iterable[Fact]]
INDEX_LIMIT = 1024  # derived values kept at most (all dropped when full: a bound, not an LRU)
SHAPE_FIELDS = frozenset({"id", "type", "names"})


def attribute_words(thing: Thing) -> set[str]:
    """The adjectives a thing's attributes make true of it: each string value ("red") and each
    key whose value is ``True`` ("open")."""
    words = set()
    for key, value in dict.items(thing.attributes):
        if isinstance(value, str):
            words.add(value)
        elif value is True:
            words.add(key)
    return words


class KnowledgeBase:
    """Objects, stored facts and computed relations of one world."""

    def __init__(self, types: TypeHierarchy | None = None) -> None:
        self.types = types or TypeHierarchy()
        self._things: dict[str, Thing] = {}
        self._facts: set[Fact] = set()
        self._by_predicate: dict[str, set[Fact]] = {}  # the same facts, by predicate
        self._computed: dict[str, RelationFn] = {}
        self._listings: dict[str, ListingFn] = {}
        self._volatile: set[str] = set()
        self._counters: dict[str, int] = {}
        self._changes = 0  # every change seen (with the types' own: ``version``)
        self._shape = 0  # changes to which things there are, their ids, types and names
        self.volatile_reads = 0  # how many times a volatile relation was asked
        self._indexed: dict[Hashable, Any] = {}
        self._indexed_at = -1  # the shape version ``_indexed`` was derived at
        self._words: dict[str, set[str]] = {}  # attribute word -> ids of things it is true of
        self._words_of: dict[str, set[str]] = {}  # id -> its attribute words
        self._dirty: set[str] = set()  # ids whose attribute words are not indexed yet
        self.events = EventLog(on_change=self.touch)  # what happened (states are below)

    # --- versions --------------------------------------------------------------------------------
    @property
    def version(self) -> int:
        """Changes whenever anything this knowledge base holds changes (see the module doc)."""
        return self._changes + self.types.version

    @property
    def shape_version(self) -> int:
        """Changes when things are added or removed, or change id, type or names."""
        return self._shape + self.types.version

    def touch(self) -> None:
        """Something a relation reads changed where the knowledge base could not see it."""
        self._changes += 1

    def _thing_changed(self, thing: Thing, field_name: str) -> None:
        self._changes += 1
        if field_name in SHAPE_FIELDS:
            self._shape += 1
            if field_name == "type" and thing.type not in self.types:
                self.types.add(thing.type)
        elif field_name == "attributes":
            self._dirty.add(thing.id)

    # --- objects -------------------------------------------------------------------------
    def add(self, thing: Thing) -> Thing:
        if thing.type not in self.types:
            self.types.add(thing.type)
        old = self._things.get(thing.id)
        if old is not None and old is not thing:
            old._detach(self)
        self._things[thing.id] = thing
        thing._attach(self)
        self._dirty.add(thing.id)
        self._changes += 1
        self._shape += 1
        return thing

    def new_id(self, type_: str) -> str:
        """A fresh id ``<type>_<n>`` never used before in this knowledge base."""
        n = self._counters.get(type_, 0) + 1
        while f"{type_}_{n}" in self._things:
            n += 1
        self._counters[type_] = n
        return f"{type_}_{n}"

    def remove(self, thing_id: str) -> None:
        thing = self._things.pop(thing_id, None)
        if thing is not None:
            thing._detach(self)
            self._changes += 1
            self._shape += 1
        for fact in [f for f in self._facts if thing_id in f[1:]]:
            self.retract_fact(*fact)
        for word in self._words_of.pop(thing_id, ()):
            self._words[word].discard(thing_id)
        self._dirty.discard(thing_id)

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
        return list(
            self.indexed(
                ("type", type_),
                lambda: tuple(t for t in self._things.values() if self.types.is_a(t.type, type_)),
            )
        )

    def indexed(self, key: Hashable, build: Callable[[], T]) -> T:
        """A value derived only from which things there are and their ids, types and names (the
        things of a type, the things a noun names), built once and kept until one of those
        changes. ``key`` names what ``build`` derives."""
        if self._indexed_at != self.shape_version or len(self._indexed) >= INDEX_LIMIT:
            self._indexed.clear()
            self._indexed_at = self.shape_version
        if key in self._indexed:
            return self._indexed[key]  # type: ignore[no-any-return]
        value = build()
        self._indexed[key] = value
        return value

    def having(self, word: str) -> set[str]:
        """The ids of the things whose attributes make ``word`` true of them ("red": colour red;
        "open": ``open`` is ``True``). Facts and computed relations are not included."""
        for thing_id in self._dirty:
            for old in self._words_of.get(thing_id, ()):
                self._words[old].discard(thing_id)
            thing = self._things.get(thing_id)
            words = attribute_words(thing) if thing is not None else set()
            self._words_of[thing_id] = words
            for new in words:
                self._words.setdefault(new, set()).add(thing_id)
        self._dirty.clear()
        return self._words.get(word, set())

    # --- relations -----------------------------------------------------------------------
    def register_relation(
        self,
        predicate: str,
        fn: RelationFn,
        listing: ListingFn | None = None,
        pure: bool = False,
    ) -> None:
        """Compute ``predicate`` with ``fn``; ``listing``, if given, lists the facts that hold.
        ``pure``: both read nothing but this knowledge base (its things and their fields, facts,
        other relations), so what is derived from them can be kept while the version stays the
        same; otherwise the relation is volatile (see the module doc)."""
        self._computed[predicate] = fn
        if listing is not None:
            self._listings[predicate] = listing
        else:
            self._listings.pop(predicate, None)
        if pure:
            self._volatile.discard(predicate)
        else:
            self._volatile.add(predicate)
        self._changes += 1

    def is_volatile(self, predicate: str) -> bool:
        return predicate in self._volatile

    def assert_fact(self, *fact: str) -> None:
        atom = tuple(fact)
        if atom not in self._facts:
            self._facts.add(atom)
            self._by_predicate.setdefault(atom[0], set()).add(atom)
            self._changes += 1

    def retract_fact(self, *fact: str) -> None:
        atom = tuple(fact)
        if atom in self._facts:
            self._facts.discard(atom)
            same_predicate = self._by_predicate[atom[0]]
            same_predicate.discard(atom)
            if not same_predicate:
                del self._by_predicate[atom[0]]
            self._changes += 1

    def holds(self, predicate: str, subject: str, obj: str | None = None) -> bool:
        fn = self._computed.get(predicate)
        if fn is not None:
            if predicate in self._volatile:
                self.volatile_reads += 1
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
            if listing is None:
                return None
            if predicate in self._volatile:
                self.volatile_reads += 1
            return [tuple(f) for f in listing(self)]
        return list(self._by_predicate.get(predicate, ()))

    def predicates(self) -> list[str]:
        return sorted(set(self._by_predicate) | set(self._computed))

    def has_predicate(self, predicate: str) -> bool:
        """Is ``predicate`` a stored fact's or a computed relation's?"""
        return predicate in self._by_predicate or predicate in self._computed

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

    # --- copies ----------------------------------------------------------------------------------
    def __setstate__(self, state: dict[str, Any]) -> None:
        """A copy (``copy.deepcopy``) watches its own things."""
        self.__dict__.update(state)
        for thing in self._things.values():
            thing._attach(self)
        if isinstance(self.events, EventLog):
            self.events.on_change = self.touch
