"""Grounding: from a description (an object frame) to the things in the world it picks out.

``ground`` is a pure function of a frame and a knowledge base. It returns a ``Grounding`` value that
says which things match and whether that is the number the description asks for; an ambiguous or
empty result is data the caller acts on (the dialogue asks, a tree node fails with a message).

Possessives are relations too: the parser reads "your gripper" as ``gripper`` with the relation
``of`` to the ``Agent`` (who grounds to the robot) and "the pot's lid" as ``of`` to the pot, so a
domain states which parts belong to what with ``of(part, whole)`` facts.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from lingua_bt.frames import (
    Agent,
    Anaphora,
    Frame,
    ObjectFrame,
    Param,
    Ref,
    SetFrame,
    Speaker,
)
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy

# Prepositions of the language mapped to the relation predicates domains compute.
PREPOSITIONS = {
    "on": "on",
    "onto": "on",
    "on top of": "on",
    "upon": "on",
    "in": "in",
    "into": "in",
    "inside": "in",
    "inside of": "in",
    "within": "in",
    "near": "near",
    "next to": "near",
    "beside": "near",
    "by": "near",
    "close to": "near",
    "at": "at",
    "under": "under",
    "below": "under",
    "beneath": "under",
    "in front of": "in_front_of",
    "behind": "behind",
    "between": "between",
    "from": "from",
    "off": "on",
    "off of": "on",
    "with": "with",
    "of": "of",
}
# Determiners that let the robot pick any matching thing rather than asking which.
INDEFINITE = {"a", "an", "some", "any", "another", None}
# Nouns that fit any thing ("nothing is on the table": no thing there is, of any kind, is on it).
GENERIC_NOUNS = {"thing", "object", "item", "one", "stuff", "nothing"}


@dataclass(frozen=True)
class Grounding:
    """The things a description picks out, checked against how many it asks for."""

    noun: str
    candidates: tuple[str, ...]
    wanted: int | None  # None = all of them
    indefinite: bool = False
    unresolved: str | None = None  # a pronoun with no antecedent

    @property
    def status(self) -> str:
        """``ok``, ``none``, ``ambiguous`` or ``too_few``."""
        if self.unresolved is not None or not self.candidates:
            return "none"
        if self.wanted is None:
            return "ok"
        if len(self.candidates) < self.wanted:
            return "too_few"
        if len(self.candidates) > self.wanted and not self.indefinite:
            return "ambiguous"
        return "ok"

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def chosen(self) -> tuple[str, ...]:
        """The referents when ``ok``: all, or the first ``wanted`` for an indefinite."""
        if self.wanted is None or not self.ok:
            return self.candidates
        return self.candidates[: self.wanted]

    def narrowed(self, keep: set[str]) -> Grounding:
        return Grounding(
            self.noun, tuple(c for c in self.candidates if c in keep), self.wanted, self.indefinite
        )


def ground(frame: Frame, kb: KnowledgeBase) -> Grounding:
    """What ``frame`` refers to in ``kb``."""
    match frame:
        case Ref(ids=ids, noun=noun):
            # Already grounded, but the world may have changed since: a thing taken away is gone.
            return Grounding(noun or "thing", tuple(i for i in ids if i in kb), len(ids))
        case Anaphora(resolved=None, word=word):
            return Grounding(word or "it", (), 1, unresolved=word or "it")
        case Anaphora(resolved=resolved, word=word) if resolved is not None:
            inner = ground(resolved, kb)
            return Grounding(inner.noun, inner.candidates, None) if word == "them" else inner
        case Agent() | Speaker():
            role = "robot" if isinstance(frame, Agent) else "person"
            return Grounding(role, tuple(t.id for t in kb.things(role)), 1)
        case SetFrame(items=items, connective=connective):
            parts = [ground(i, kb) for i in items]
            found = tuple(dict.fromkeys(c for p in parts for c in p.chosen))
            return Grounding(
                str(items[0]),
                found,
                len(found) if connective == "and" else 1,
                indefinite=connective == "or",
            )
        case Param(name=name):
            raise ValueError(f"parameter {name!r} must be bound before grounding")
        case ObjectFrame():
            return _ground_object(frame, kb)
        case _:
            raise TypeError(f"cannot ground a {frame.type} frame")


def _ground_object(frame: ObjectFrame, kb: KnowledgeBase) -> Grounding:
    matches = list(named(frame.noun, kb))
    if frame.label is not None and any("label" in t.attributes for t in matches):
        # "table 4": the thing numbered 4, where things are numbered (elsewhere "the second
        # drawer" cannot be told by its number)
        matches = [t for t in matches if str(t.attributes.get("label")) == frame.label]
    for adjective in frame.adjectives:
        true_of = _described_by(kb, adjective, matches)
        matches = [t for t in matches if t.id in true_of]
    for adjective in frame.negated_adjectives:
        true_of = _described_by(kb, adjective, matches)
        matches = [t for t in matches if t.id not in true_of]
    for relation in frame.relations:
        if relation.preposition == "except":  # "everything but the plates": those left out
            left_out = set(ground(relation.object, kb).candidates)
            matches = [t for t in matches if t.id not in left_out]
            continue
        predicate = PREPOSITIONS.get(relation.preposition, relation.preposition)
        others = ground(relation.object, kb).candidates
        matches = [t for t in matches if any(_related(kb, predicate, t.id, o) for o in others)]
    card = frame.cardinality
    wanted: int | None = None if card.kind == "all" else (card.n or 1)
    indefinite = card.kind == "any" or frame.determiner in INDEFINITE
    if wanted is not None and not indefinite and len(matches) > wanted:
        # "the block" / "both blocks" refer to what is in view when enough of it is (and a
        # question, if one is still needed, offers only those)
        in_view = [t for t in matches if kb.holds("visible", t.id)]
        if len(in_view) >= wanted:
            matches = in_view
    return Grounding(frame.noun, tuple(t.id for t in matches), wanted, indefinite)


def checkable(kb: KnowledgeBase, word: str) -> bool:
    """Can this world tell whether ``word`` holds of a thing: some thing has it as an attribute
    value or key (true or false now), a relation computes it, or it names things? A home whose
    files give no colours cannot check "brown"; "open" it can, even with nothing open."""
    if kb.has_predicate(word) or kb.having(word) or named(word, kb):
        return True
    return any(
        word in (key, value) for thing in kb.things() for key, value in dict.items(thing.attributes)
    )


def unchecked(
    frame: ObjectFrame, kb: KnowledgeBase, kept: frozenset[str] = frozenset()
) -> tuple[ObjectFrame, tuple[str, ...]]:
    """The description without the words this world has no way to check, and those words: the
    adjectives (``checkable``) and the leading words of a compound noun that names nothing here
    while its last words do, each word naming nothing itself ("the school book": a book; not
    "the ramen cup", whose "ramen" names a thing here). Words it can check are all kept ("the
    open fridge" stays a fridge that is open), and so are the ``kept`` words (those the domain
    names its kinds by) and every word of a generic noun ("the small items" are not everything).
    """
    if frame.noun in GENERIC_NOUNS:
        return frame, ()

    def loose(word: str) -> bool:
        return word not in kept and not checkable(kb, word)

    dropped = [a for a in frame.adjectives if loose(a)]
    noun = frame.noun
    words = noun.split()
    if len(words) > 1 and not named(noun, kb):
        for start in range(1, len(words)):
            head, modifiers = " ".join(words[start:]), words[:start]
            if named(head, kb) and all(loose(m) for m in modifiers):
                noun = head
                dropped.extend(modifiers)
                break
    if not dropped:
        return frame, ()
    adjectives = tuple(a for a in frame.adjectives if a not in dropped)
    return replace(frame, noun=noun, adjectives=adjectives), tuple(dropped)


def _described_by(kb: KnowledgeBase, adjective: str, things: list[Thing]) -> set[str]:
    """The ids of ``things`` an adjective holds of (``has_property`` for many things at once:
    the attribute index, and the relation only where the adjective is one)."""
    having = kb.having(adjective)
    if not kb.has_predicate(adjective):
        return having
    return having | {t.id for t in things if kb.holds(adjective, t.id)}


def _related(kb: KnowledgeBase, predicate: str, a: str, b: str) -> bool:
    if predicate == "from":  # "the cup from the shelf": where it is now
        return kb.holds("on", a, b) or kb.holds("in", a, b)
    return kb.holds(predicate, a, b)


def named(noun: str, kb: KnowledgeBase) -> tuple[Thing, ...]:
    """The things a noun describes, in the knowledge base's order (indexed: it changes only
    when things come, go, or change type or names)."""
    return kb.indexed(
        ("noun", noun), lambda: tuple(t for t in kb.things() if noun_matches(noun, t, kb.types))
    )


def names_a_kind(frame: ObjectFrame, kb: KnowledgeBase) -> bool:
    """Does a description's noun name something this world knows: a type (whether or not one is
    here now: "the green block"), a thing or another name of one, or a generic noun? "The rounds"
    in a world of places and a bell does not."""
    noun = frame.noun
    if noun in GENERIC_NOUNS or noun in kb.types or noun.replace(" ", "_") in kb.types:
        return True
    return bool(named(noun, kb))


def noun_matches(noun: str, thing: Thing, types: TypeHierarchy) -> bool:
    """Does a noun describe a thing: its type or a supertype, an extra name, or a generic noun?"""
    if noun == thing.id or noun in thing.names:
        return True
    if noun in types:
        return types.is_a(thing.type, noun)
    return noun in GENERIC_NOUNS or noun.replace(" ", "_") == thing.type


def has_property(kb: KnowledgeBase, thing: Thing, adjective: str) -> bool:
    """An adjective holds of a thing as an attribute value ("red"), a true flag or a fact
    ("open"). (``_ground_object`` asks the same of many things at once through ``kb.having``.)"""
    for key, value in thing.attributes.items():
        if value == adjective or (value is True and key == adjective):
            return True
    return kb.holds(adjective, thing.id)


def distinguishing(kb: KnowledgeBase, candidates: tuple[str, ...]) -> list[str] | None:
    """One word per candidate that tells it apart from the others ("red", "green"), if any."""
    things = [kb[c] for c in candidates]
    keys = sorted({k for t in things for k in t.attributes})
    for key in keys:
        values = [t.attributes.get(key) for t in things]
        if all(isinstance(v, str) for v in values) and len(set(values)) == len(values):
            return [str(v) for v in values]
    return None
