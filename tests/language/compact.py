"""The construct tests' helper (a uniquely named module, so test folders never clash)."""

from __future__ import annotations

from lingua_bt.pipeline import parse_json


def tree(text: str) -> str:
    """The compact notation an utterance compiles to (the utterance must be understood)."""
    out = parse_json(text)
    assert out["ok"], (text, out["error"])
    return str(out["tree"])
