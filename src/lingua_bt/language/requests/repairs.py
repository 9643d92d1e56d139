"""Self-repair inside one turn: "put it in the bin, no wait, in the box".

The words after a repair marker replace what came before. A whole instruction replaces the whole
instruction; a fragment replaces the last part of it that starts the same way: the same word, or
a word of the same closed class ("in the box" replaces "in the bin", "the blue one" replaces "the
red block"). A repair that fits nowhere is refused with a request to say it again, never guessed.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from lingua_bt import frames as F
from lingua_bt.errors import LinguaError, Unparseable
from lingua_bt.language.requests.phrases import Phrases
from lingua_bt.language.requests.turns import JOINABLE, last_object
from lingua_bt.language.syntax.tokens import Token

Parse = Callable[[Sequence[Token], "F.Frame | None"], F.Frame]


def split_repair(
    tokens: Sequence[Token], markers: Phrases
) -> tuple[list[Token], list[Token]] | None:
    """The words before the last repair marker and those after it, or None when there is none
    (a marker that opens the turn is a correction of the last instruction, not a repair)."""
    words = [t.text for t in tokens]
    found: tuple[int, int] | None = None
    for i in range(1, len(words)):
        n = markers.at(words, i)
        if n:
            found = (i, i + n)
    if found is None:
        return None
    before = _trimmed(tokens[: found[0]])
    after = _trimmed(tokens[found[1] :])
    if not before or not after:
        return None
    return before, after


def repaired(
    before: list[Token], after: list[Token], classes: Sequence[frozenset[str]], parse: Parse
) -> F.Frame:
    """The instruction as repaired: ``after`` alone when it is a whole instruction ("it" in it
    is what ``before`` was about), else ``after`` in place of the last part of ``before`` that
    starts like it."""
    try:
        topic = last_object(parse(before, None))
    except LinguaError:
        topic = None
    try:
        alone = parse(after, topic)
        if isinstance(alone, JOINABLE):
            return alone
    except LinguaError:
        pass
    first = after[0].text
    kin = next((c for c in classes if first in c), frozenset({first}))
    for j in range(len(before) - 1, 0, -1):
        if before[j].text == first or before[j].text in kin:
            try:
                return parse([*before[:j], *after], None)
            except LinguaError:
                continue
    raise Unparseable(
        "I did not follow the change you made: please say the whole instruction again.",
        (after[0].start, after[-1].end),
    )


def _trimmed(tokens: Sequence[Token]) -> list[Token]:
    """The tokens without the punctuation marks around them ("..., no wait, ...")."""
    out = list(tokens)
    while out and not out[0].text[0].isalnum():
        out.pop(0)
    while out and not out[-1].text[0].isalnum():
        out.pop()
    return out
