"""Numbered names as people say them, written the one way the grammar reads: noun, then number.

"table number two", "bar no. 2", "bar2" and "the second table" all become "table 2" / "bar 2" /
"the table 2": the noun keeps its number as a label (``ObjectFrame.label``), which is how a world
with numbered things tells them apart. Done on the whole turn before it is cut into sentences,
since the "." of "no." ends no sentence.
"""

from __future__ import annotations

import re

from lingua_bt.language.config import LanguageConfig
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon
from lingua_bt.language.requests.phrases import made
from lingua_bt.language.syntax.tokens import Token

_GLUED = re.compile(r"([a-z]{2,})(\d+)")
MAX_NOUN_RUN = 3


def numbered(
    tokens: list[Token], lexicon: Lexicon, closed: ClosedClass, config: LanguageConfig
) -> tuple[list[Token], bool]:
    """The tokens with numbered names rewritten, and whether anything changed."""
    out: list[Token] = []
    changed = False
    words = config.words
    r = config.requests

    def numeral(word: str) -> bool:
        return word[:1].isdigit() or word in words.numbers

    def noun(word: str) -> bool:
        return word not in closed.by_first and any(x.pos == "noun" for x in lexicon.readings(word))

    for tok in tokens:
        m = _GLUED.fullmatch(tok.text)
        if m and noun(m.group(1)):  # "bar2"
            cut = tok.start + len(m.group(1))
            out.extend((Token(m.group(1), tok.start, cut), Token(m.group(2), cut, tok.end)))
            changed = True
        else:
            out.append(tok)
    i = 0
    while i < len(out):
        w = out[i].text
        after = 2 if i + 2 < len(out) and out[i + 1].text == "." else 1
        if (
            w in r.number_words
            and i > 0
            and noun(out[i - 1].text)
            and i + after < len(out)
            and numeral(out[i + after].text)
        ):  # "table number two", "bar no. 2"
            del out[i : i + after]
            changed = True
            continue
        if w in r.ordinals and i > 0 and out[i - 1].text in words.determiners:
            run = 0
            while run < MAX_NOUN_RUN and i + 1 + run < len(out) and noun(out[i + 1 + run].text):
                run += 1
            if run:  # "the fifth table by the window" -> "the table 5 by the window"
                number = made(str(r.ordinals[w]), out[i])
                nouns = out[i + 1 : i + 1 + run]
                out[i : i + 1 + run] = [*nouns, number]
                changed = True
                i += run
        i += 1
    return out, changed
