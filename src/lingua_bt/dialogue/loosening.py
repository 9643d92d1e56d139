"""A description that matches nothing, loosened where the domain says its world may not know
what the person knows, and the sentence the robot says about it.

Two ways a home's files fall short of what people see (``Domain`` flags):

* ``places_may_be_stale``: things are not where the person believes ("the pot on the counter",
  the kettle on the stove): the description without where it was said to be;
* ``ignores_uncheckable_words``: words the world has no way to check (``world.grounding.unchecked``:
  "the brown book" in a home without colours, "the school book"): the description without them.

The first loosening that finds enough things is used: places, then words, then both. The robot
never pretends: it says what it dropped ("There is no pot on the counter; I'll use the kettle.",
"I can't tell which book is the brown book; I'll use the book."), and asks which when several
fit (``Session`` answers with ``Disambiguate``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.world.grounding import PREPOSITIONS, Grounding, ground, unchecked
from lingua_bt.world.kb import KnowledgeBase

# The relations that say where a thing is (what a stale belief about a home gets wrong), as
# grounding names them; "of", "with"... say what it is.
PLACES = frozenset({"on", "in", "near", "at", "under", "in_front_of", "behind", "from", "out of"})


def _where(preposition: str) -> str:
    words = preposition.replace("_", " ")  # "off_of" is "off of"
    return PREPOSITIONS.get(words, words)


@dataclass(frozen=True)
class Loosened:
    grounding: Grounding  # what the loosened description finds ("ok" or "ambiguous")
    said: str  # what the robot says first; when ``grounding`` is ok it names what it uses


def loosen(
    said: f.ObjectFrame,
    kb: KnowledgeBase,
    places: bool,
    words: bool,
    kept: frozenset[str] = frozenset(),
) -> Loosened | None:
    """``said`` (which matches nothing) without its places (if ``places``), its unchecked words
    (if ``words``; never the ``kept`` ones), or both, whichever first finds enough things; None
    if none does."""
    where = [r for r in said.relations if _where(r.preposition) in PLACES] if places else []
    unplaced = replace(said, relations=tuple(r for r in said.relations if r not in where))
    plain, dropped = unchecked(said, kb, kept) if words else (said, ())
    tries: list[tuple[f.ObjectFrame, bool, bool]] = []
    if where:
        tries.append((unplaced, True, False))
    if dropped:
        tries.append((plain, False, True))
    if where and dropped:
        tries.append((unchecked(unplaced, kb, kept)[0], True, True))
    for frame, no_place, no_words in tries:
        loose = ground(frame, kb)
        if loose.status in ("none", "too_few"):
            continue
        return Loosened(loose, _saying(said, frame, kb, loose, no_place, no_words))
    return None


def _saying(
    said: f.ObjectFrame,
    frame: f.ObjectFrame,
    kb: KnowledgeBase,
    loose: Grounding,
    no_place: bool,
    no_words: bool,
) -> str:
    many = said.cardinality.kind == "all"
    noun = messages.plural(said.noun) if many else said.noun
    described = " ".join([*said.adjectives, noun])
    instead = ""
    if loose.status == "ok":
        chosen = loose.chosen
        instead = (
            f"the {kb[chosen[0]].describe()}"
            if len(chosen) == 1
            else f"the {messages.count(len(chosen), loose.noun)}"
        )
    placed = described + "".join(
        f" {r.preposition.replace('_', ' ')} {r.object}" for r in said.relations
    )
    if not no_words:
        return messages.not_there(placed, instead, many)
    told = messages.cannot_tell(frame.noun, described, instead)
    return f"{messages.not_there(placed, many=many)} {told}" if no_place else told
