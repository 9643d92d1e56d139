"""The construct tests' helper (a uniquely named module, so test folders never clash)."""

from __future__ import annotations

from lingua_bt.language.parser import parse
from lingua_bt.pipeline import parse_json, tree_notation


def tree(text: str) -> str:
    """The compact notation an utterance compiles to (the utterance must be understood)."""
    out = parse_json(text)
    assert out["ok"], (text, out["error"])
    return str(out["tree"])


def notation(text: str) -> str | None:
    """The tree notation of what the parser made of an utterance (it must be understood)."""
    result = parse(text)
    assert result.ok, (text, result.error and result.error.message)
    return tree_notation(result)
