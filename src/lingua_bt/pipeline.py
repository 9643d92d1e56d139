"""Text to frame to tree, as one library call (what ``lingua parse --json`` prints)."""

from __future__ import annotations

from typing import Any

from lingua_bt.errors import LinguaError
from lingua_bt.language.parser import ParseContext, Parser, ParseResult, default_parser
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.render import notation


def tree_notation(result: ParseResult) -> str | None:
    """The compact notation of what an understood utterance compiles to (None if not a program)."""
    if result.frame is None or not is_program(result.frame):
        return None
    try:
        return notation(compile_frame(result.frame))
    except LinguaError:
        return None


def parse_json(
    text: str, context: ParseContext | None = None, parser: Parser | None = None
) -> dict[str, Any]:
    """One ``frames.md`` output object for an utterance (with the default parser unless given)."""
    result = (parser or default_parser()).parse(text, context)
    out = result.to_dict()
    out["tree"] = tree_notation(result)
    return out
