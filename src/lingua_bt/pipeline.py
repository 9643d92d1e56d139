"""Text to frame to tree, as one library call (what ``lingua parse --json`` prints)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from lingua_bt import frames as f
from lingua_bt.errors import LinguaError
from lingua_bt.language.parser import ParseContext, Parser, ParseResult, default_parser
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.naming import NOTATION
from lingua_bt.trees.render import notation


def program_notation(frame: f.Frame) -> str | None:
    """The compact notation of the tree a frame compiles to (None if it compiles to none)."""
    if not is_program(frame):
        return None
    try:
        return notation(compile_frame(frame))
    except LinguaError:
        return None


def tree_notation(result: ParseResult) -> str | None:
    """The compact notation of what an understood utterance compiles to (None if not a program)."""
    return program_notation(result.frame) if result.frame is not None else None


# A frame that compiles to no tree (a dialogue word, a question, a correction, a bare object) in
# a one-line notation of the same style (docs/notation.md), the programs inside it as their trees.
frame_notation = replace(NOTATION, program=program_notation).step


def utterance_notation(result: ParseResult) -> str | None:
    """What ``lingua parse`` prints for an understood utterance: its tree's notation, else its
    frame's (``frame_notation``); None if not understood."""
    return frame_notation(result.frame) if result.frame is not None else None


def parse_json(
    text: str, context: ParseContext | None = None, parser: Parser | None = None
) -> dict[str, Any]:
    """One ``frames.md`` output object for an utterance (with the default parser unless given)."""
    result = (parser or default_parser()).parse(text, context)
    out = result.to_dict()
    out["tree"] = tree_notation(result)
    return out
