"""Text from outside, made safe to keep, show and encode (used at every boundary).

Whatever a person types, pipes or posts is cleaned once where it comes in, so nothing downstream
(the parser, the transcript, JSON encoders, terminals) ever sees a character it cannot handle:

* lone surrogates (valid in JSON ``"\\ud800"`` and in ``surrogateescape``d command lines, but not
  encodable as UTF-8) become U+FFFD, so a transcript line can always be encoded;
* terminal escape sequences (``ESC [ ... m`` colours, ``ESC ] ... BEL`` titles) are removed, so
  nothing typed is ever echoed raw to a terminal;
* other control characters are removed, and runs of whitespace (tabs, newlines) become one space.
"""

from __future__ import annotations

import re

# CSI (ESC [ params final), OSC (ESC ] ... BEL or ESC \), and two-character escapes (ESC x).
_ESCAPES = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?|\x1b[@-_]?")
_SURROGATES = re.compile("[\ud800-\udfff]")
# C0 and C1 controls and DEL, except the whitespace that the fold below turns into spaces.
_CONTROLS = re.compile("[\x00-\x08\x0b\x0e-\x1f\x7f-\x9f]")


def clean_text(text: str) -> str:
    """``text`` with escapes and control characters removed, lone surrogates replaced and
    whitespace folded to single spaces (stripped at both ends)."""
    text = _SURROGATES.sub("\ufffd", text)
    text = _ESCAPES.sub("", text)
    text = _CONTROLS.sub("", text)
    return " ".join(text.split())


def is_clean(text: str) -> bool:
    """Is ``text`` already as ``clean_text`` would make it?"""
    return clean_text(text) == text
