"""Classes, types and the words people use for them, all read off the data's object names.

The environments name objects ``Mug_1``, ``Kettle``, ``Tv_1PowerButton``, ``coffeeTable_1``,
``Studytable_1``: a class written in CamelCase (or lower camel case), an optional ``_N`` index, and
for a *part* the name of its owner in front (``Tv_1`` + ``PowerButton``). Casing is not consistent
(``tv_1`` / ``Tv_1``), so every id is the lower-cased name and every comparison ignores case.

* ``class_words("coffeeTable")`` is ``("coffee", "table")``; a run of letters that is no English
  word is split into two words of the lexicon when that is possible (``Studytable`` is "study
  table"); digits glued to a class (``Counter1``) are dropped.
* A part's class is qualified by its owner's class (``Tv_1PowerButton`` is a ``tv_power_button``,
  ``Tv_1Remote_1PowerButton`` a ``tv_remote_power_button``), so the parts of different owners are
  different types, and ``of(part, owner)`` says whose part it is ("the tv's power button").
  ``class_key`` is the same class as ``Objects.xml`` and the data files write it: ``tv_remote``.
* The type of a class is its words (``tv remote power button``); its parents are the shorter
  endings of the same words (``remote power button`` < ``power button`` < ``button``; ``bag of
  chips`` < ``bag``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache

from lingua_bt.language.lexicon.wordnet import default_lexicon

_INDEX = re.compile(r"_(\d+)$")
_CAMEL = re.compile(r"[A-Z]?[a-z]+|[A-Z]+(?![a-z])|\d+")
MIN_PART = 3  # the shortest word a glued run is split into ("xbox" is not "x" + "box")


def object_id(name: str) -> str:
    """The id of an object: its name, lower-cased (the data mixes ``tv_1`` and ``Tv_1``)."""
    return name.strip().lower()


def strip_index(name: str) -> str:
    """``Mug_1`` → ``Mug``; ``Tv_1Remote_1`` → ``Tv_1Remote``."""
    return _INDEX.sub("", name.strip())


@lru_cache(maxsize=1024)
def split_word(token: str) -> tuple[str, ...]:
    """A lower-case run of letters as English words: itself when the lexicon knows it, else the
    first split into two known words (``studytable`` → study, table), else itself."""
    lexicon = default_lexicon()
    if lexicon.is_word(token) or len(token) < 2 * MIN_PART:
        return (token,)
    for cut in range(MIN_PART, len(token) - MIN_PART + 1):
        head, tail = token[:cut], token[cut:]
        if _is_noun(head) and _is_noun(tail):
            return (head, tail)
    return (token,)


def _is_noun(word: str) -> bool:
    return any(r.pos == "noun" for r in default_lexicon().readings(word))


def class_words(class_name: str) -> tuple[str, ...]:
    """The English words of a CamelCase class name: ``BagOfChips`` → bag, of, chips."""
    words: list[str] = []
    for part in _CAMEL.findall(strip_index(class_name).replace("_", "")):
        if part.isdigit():
            continue  # Counter1: a second counter, still a counter
        words.extend(split_word(part.lower()))
    return tuple(words)


def type_of(words: Iterable[str]) -> str:
    """A type is its words (``instant ramen``): it reads well wherever a thing is described."""
    return " ".join(words)


def suffix_types(words: tuple[str, ...]) -> list[str]:
    """The type chain of a class from its words, most specific first, by dropping leading words;
    a class "X of Y" is a kind of X (bag_of_chips → bag)."""
    if "of" in words[1:-1]:
        head = words[: words.index("of")]
        return [type_of(words), *suffix_types(head)]
    return [type_of(words[i:]) for i in range(len(words))]


@dataclass(frozen=True)
class ObjectName:
    """What an object's name says about it."""

    id: str  # lower-cased name
    name: str  # as written in the environment file
    words: tuple[str, ...]  # its class, in words ("tv", "power", "button")
    owner: str | None  # id of the object it is a part of

    @property
    def type(self) -> str:
        return type_of(self.words)

    @property
    def noun(self) -> str:
        return " ".join(self.words)


def analyse_names(names: Iterable[str]) -> dict[str, ObjectName]:
    """Every object name of an environment, analysed (parts need the others: their owners).

    A name is a part of the longest other name it starts with, when what follows starts a new
    CamelCase word (``Tv_1PowerButton`` is a part of ``Tv_1``; ``StoveKnob_1`` of ``Stove``)."""
    written = list(dict.fromkeys(n.strip() for n in names))
    lower = {n.lower(): n for n in written}
    out: dict[str, ObjectName] = {}

    def analyse(name: str) -> ObjectName:
        oid = object_id(name)
        if oid in out:
            return out[oid]
        owner = None
        for other in sorted(lower, key=len, reverse=True):
            rest = name[len(other) :]
            if other != oid and oid.startswith(other) and rest[:1].isupper():
                owner = other
                break
        if owner is None:
            words = class_words(name)
        else:
            words = (*analyse(lower[owner]).words, *class_words(name[len(owner) :]))
        result = ObjectName(oid, name, words or (oid,), owner)
        out[oid] = result
        return result

    for name in written:
        analyse(name)
    return out


def class_key(class_name: str) -> str:
    """A class as a key of the data files: ``Tv_1Remote`` → ``tv_remote``."""
    return "_".join(class_words(class_name))
