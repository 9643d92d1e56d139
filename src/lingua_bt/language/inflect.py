"""Inflection helpers shared by the language stage and the robot's sentences (via lemminflect)."""

from __future__ import annotations

from functools import lru_cache

from lemminflect import getInflection


@lru_cache(maxsize=4096)
def plural(noun: str) -> str:
    """"block" -> "blocks", "box" -> "boxes"; compounds inflect their last word."""
    head, _, last = noun.rpartition(" ")
    forms = getInflection(last, tag="NNS")
    out = forms[0] if forms else last + "s"
    return f"{head} {out}" if head else out


@lru_cache(maxsize=4096)
def gerund(verb: str) -> str:
    """"boil" -> "boiling"."""
    forms = getInflection(verb, tag="VBG")
    return forms[0] if forms else verb + "ing"
