"""A turn of several sentences: cutting it, and joining the frames of its sentences."""

from __future__ import annotations

from collections.abc import Callable, Sequence

from lingua_bt import frames as F
from lingua_bt.errors import LinguaError, Unparseable
from lingua_bt.language.syntax.tokens import Token

# A sentence's frame may join others in a turn only if it is something to do or a fact told;
# a dialogue word or a question is a turn of its own.
JOINABLE = (
    F.Task, F.Sequence, F.Selector, F.If, F.When, F.While, F.Until, F.Repeat, F.ForDuration,
    F.Not, F.Assertion, F.Statement,
)  # fmt: skip


def sentences(tokens: Sequence[Token], ends: frozenset[str]) -> list[list[Token]]:
    """The turn cut after each ".", "!" or "?" (the mark stays with its sentence); a mark before
    a comma ends no sentence ("(is it waterproof?), then ...")."""
    out: list[list[Token]] = [[]]
    for k, tok in enumerate(tokens):
        out[-1].append(tok)
        following = tokens[k + 1].text if k + 1 < len(tokens) else ""
        if tok.text in ends and following != ",":
            out.append([])
    return [s for s in out if any(t.text[:1].isalnum() for t in s)]


def text_of(tokens: Sequence[Token]) -> str:
    return " ".join(t.text for t in tokens)


def remap(error: LinguaError, tokens: Sequence[Token]) -> LinguaError:
    """An error about a rewritten sentence, with its span moved back onto the original text:
    the span of the rewritten text's word it points into."""
    if error.span is None or not tokens:
        return error
    offsets, pos = [], 0
    for tok in tokens:
        offsets.append((pos, pos + len(tok.text), tok))
        pos += len(tok.text) + 1
    start, end = error.span
    inside = [t for a, b, t in offsets if a < end and start < b] or [tokens[-1]]
    error.span = (inside[0].start, inside[-1].end)
    return error


def last_object(frame: F.Frame) -> F.Frame | None:
    """What "it" in the next sentence may refer to: the last thing this one mentioned."""
    found: F.Frame | None = None
    for node in F.walk(frame):
        match node:
            case F.Task(args=args):
                for arg in args:
                    if isinstance(arg, F.Anaphora) and arg.resolved is not None:
                        found = arg.resolved
                    elif isinstance(arg, (F.ObjectFrame, F.SetFrame, F.Ref)):
                        found = arg
                        break  # the object of the verb, not its destination
            case F.Assertion(subject=F.ObjectFrame() as subject):
                found = subject
            case F.Statement(args=(F.ObjectFrame() as subject, *_)):
                found = subject  # "the chairs are a mess; could you tidy them up?"
    return found


def combine(frames: Sequence[F.Frame], courtesy: str | None) -> F.Frame:
    """The frames of a turn's sentences as one: a sequence in the order said. A turn of only
    courtesy is a ``Courtesy``; a question or dialogue word must come alone."""
    if not frames:
        return F.Courtesy(courtesy or "greeting")
    if len(frames) == 1:
        return frames[0]
    lone = [f for f in frames if not isinstance(f, JOINABLE)]
    if lone:
        raise Unparseable(
            "Please ask me that on its own: I take one question or one set of requests at a time."
        )
    children: list[F.Frame] = []
    for f in frames:
        children.extend(f.children if isinstance(f, F.Sequence) else (f,))
    return F.Sequence(tuple(children))


ParseOne = Callable[[str, "F.Frame | None"], F.Frame]
