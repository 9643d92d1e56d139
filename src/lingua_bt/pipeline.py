"""Text to frame to tree, as one library call (what ``lingua parse --json`` prints)."""

from __future__ import annotations

from typing import Any

from lingua_bt import frames as f
from lingua_bt.errors import LinguaError
from lingua_bt.language.parser import ParseContext, Parser, ParseResult, default_parser
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.naming import arg_text
from lingua_bt.trees.render import notation


def tree_notation(result: ParseResult) -> str | None:
    """The compact notation of what an understood utterance compiles to (None if not a program)."""
    if result.frame is None or not is_program(result.frame):
        return None
    try:
        return notation(compile_frame(result.frame))
    except LinguaError:
        return None


def utterance_notation(result: ParseResult) -> str | None:
    """What ``lingua parse`` prints for an understood utterance: its tree's notation, or for
    one that compiles to no tree (a dialogue word, a question, a correction, a bare object) a
    one-line notation of the frame in the same style (docs/notation.md); None if not understood."""
    if result.frame is None:
        return None
    return tree_notation(result) or frame_notation(result.frame)


def frame_notation(frame: f.Frame) -> str:
    """The notation of a frame that is not a program (see ``utterance_notation``)."""

    def inner(x: f.Frame | None) -> str:
        if x is None:
            return ""
        if is_program(x):
            try:
                return ", " + notation(compile_frame(x))
            except LinguaError:
                pass
        return ", " + frame_notation(x)

    match frame:
        case f.Cancel(task=task) if task is not None:  # "stop patrolling"
            return f"Cancel({inner(task)[2:]})"
        case f.Affirmative() | f.Negative() | f.Terminal() | f.Cancel():
            return f"{type(frame).__name__}()"
        case f.Redo(times=times):
            return f'Redo("{times}")'
        case f.Question(kind=kind, task=task):
            return f'Question("{kind}"{inner(task)})'
        case f.Forget(what=what, task=task):
            return f'Forget("{what}"{inner(task)})'
        case f.Correction(kind=kind, step=step):
            return f'Correction("{kind}"{inner(step)})'
        case f.Permit(task=task):
            return f"Permit({inner(task)[2:]})"
        case f.Not(child=child):
            return f"Not({inner(child)[2:]})"
        case f.ObjectFrame() | f.SetFrame() | f.Anaphora() | f.Agent() | f.Speaker():
            return f'Object("{arg_text(frame)}")'
    return f'{type(frame).__name__}("{frame}")'


def parse_json(
    text: str, context: ParseContext | None = None, parser: Parser | None = None
) -> dict[str, Any]:
    """One ``frames.md`` output object for an utterance (with the default parser unless given)."""
    result = (parser or default_parser()).parse(text, context)
    out = result.to_dict()
    out["tree"] = tree_notation(result)
    return out
