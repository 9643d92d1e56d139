"""Inflection helpers shared by the language stage and the robot's sentences.

They use the lexicon's stored irregular forms and regular rules (``wordnet.py``), so
importing this module, or saying "two blocks", never loads lemminflect.
"""

from __future__ import annotations

from functools import lru_cache

from lingua_bt.language.lexicon.wordnet import default_lexicon


@lru_cache(maxsize=4096)
def plural(noun: str) -> str:
    """ "block" -> "blocks", "box" -> "boxes"; compounds inflect their last word."""
    return default_lexicon().inflect(noun, "NNS")


@lru_cache(maxsize=4096)
def gerund(verb: str) -> str:
    """ "boil" -> "boiling"."""
    return default_lexicon().inflect(verb, "VBG")


@lru_cache(maxsize=4096)
def past(verb: str) -> str:
    """ "put" -> "put", "carry" -> "carried"."""
    return default_lexicon().inflect(verb, "VBD")
