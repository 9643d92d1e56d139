"""Yes/no questions and polite requests, by undoing subject-auxiliary inversion.

"is the block red?" is the question of whether "the block is red": the copula is moved back after
each possible end of the subject and the first declarative that parses as an assertion is the
question's content ("is there a cup on the table?": whether "a cup is on the table"). "do you see
a block?" asks whether the sensing task "you see a block" succeeds. "can you pick up the block?"
is not a question about ability but a request: the task itself. The number of re-parses is
bounded by the sentence length (at most ``limits.question_words``). The copulas, auxiliaries,
modals and sensing verbs are the configuration's word lists.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from lingua_bt import frames as F
from lingua_bt.language.config import Words

Declarative = Callable[[str], "F.Frame | None"]


def inverted(
    words: list[str], declarative: Declarative, classes: Words, max_words: int
) -> F.Frame | None:
    """The question or request an inverted utterance stands for, or None if it is not one."""
    asked = words[-1] == "?"
    body = [w for w in words if w != "?"]
    if len(body) < 3 or len(body) > max_words:
        return None
    first, rest = body[0], body[1:]
    text = " ".join(body)
    copula = first in classes.copulas
    perfect = first in classes.perfect_auxiliaries and asked  # "has the bell rung?"
    if (copula and asked) or (copula and len(body) <= 6) or perfect:
        if copula and rest[0] == "there" and len(rest) > 2:
            # "is there a red block on the table?": whether "a red block is on the table"; the
            # existential "there" is the question's form, no word of its content
            rest = rest[1:]
        for end in range(1, len(rest)):
            frame = declarative(" ".join([*rest[:end], first, *rest[end:]]))
            if isinstance(frame, F.Assertion):
                return F.Question("yesno", replace(frame, told=False), text)
        return None
    if rest[0] != "you" or not (first in classes.do_auxiliaries or first in classes.modals):
        return None
    frame = declarative(" ".join(rest[1:]))  # "(do|can) you see X" asks about "see X"
    if isinstance(frame, F.Task) and frame.verb in classes.sensing_verbs:
        return F.Question("yesno", frame, text)
    if first in classes.modals and frame is not None and not isinstance(frame, F.Question):
        return frame  # "can you pick up the block?": please do
    return None
