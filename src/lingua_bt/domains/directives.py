"""``@`` directives of dialogue scripts: how a line is split, and how its options are checked.

A directive is ``@name word ... key=value ...``; a ``#`` after whitespace starts a comment. Each
domain declares its directives once (``DirectiveSpec``: the handler, a usage line and the options
it takes, each with a converter), so every option is checked before the handler runs: an unknown
option (``in=box``), an empty one (``color=``), a repeated one, or a value that is not what the
option takes (``at=nan,nan``) is refused with the usage and the valid options named. Numbers must
be finite and of a sensible size.
"""

from __future__ import annotations

import math
import re
import shlex
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from lingua_bt.errors import UsageError

Options = dict[str, Any]
Handler = Callable[[list[str], Options], "str | None"]
Converter = Callable[[str], Any]  # raises ValueError with a short reason

MAX_COORDINATE = 1e6  # metres: far beyond any map, small enough to stay exact in a float
_WORD = re.compile(r"[A-Za-z][A-Za-z0-9_-]{0,39}")


@dataclass(frozen=True)
class DirectiveSpec:
    """One directive a domain understands."""

    handler: Handler
    usage: str
    options: Mapping[str, Converter] = field(default_factory=dict)


def split(line: str) -> tuple[str, list[str], list[str]]:
    """``@name a b k=v # note`` to ``("name", ["a", "b"], ["k=v"])``; exactly one ``@``."""
    if not line.startswith("@"):
        raise UsageError(f"A directive starts with @, not {line[:1]!r}.")
    lexer = shlex.shlex(line[1:], posix=True)
    lexer.whitespace_split = True
    lexer.commenters = ""  # comments are cut below: only a '#' after whitespace starts one
    try:
        words = list(lexer)
    except ValueError as err:
        raise UsageError(f"Bad directive {line!r}: {err}.") from None
    words = _cut_comment(words)
    if not words:
        raise UsageError("Empty directive: write @ and a name, e.g. @advance 5s.")
    name = words[0]
    if not _WORD.fullmatch(name):
        raise UsageError(f"Bad directive name {name!r} (a directive is @name, e.g. @advance 5s).")
    rest = words[1:]
    return name, [w for w in rest if "=" not in w], [w for w in rest if "=" in w]


def _cut_comment(words: list[str]) -> list[str]:
    for index, word in enumerate(words):
        if word.startswith("#"):
            return words[:index]
    return words


def check_options(name: str, spec: DirectiveSpec, pairs: list[str]) -> Options:
    """Convert ``key=value`` words with the spec's converters, refusing anything else."""
    valid = ", ".join(sorted(spec.options)) or "none"
    out: Options = {}
    for pair in pairs:
        key, _, raw = pair.partition("=")
        if key not in spec.options:
            raise UsageError(
                f"@{name}: unknown option {key or '='!r} (valid options: {valid}). "
                f"Usage: {spec.usage}"
            )
        if key in out:
            raise UsageError(f"@{name}: {key}= is given twice. Usage: {spec.usage}")
        if not raw:
            raise UsageError(f"@{name}: {key}= needs a value. Usage: {spec.usage}")
        try:
            out[key] = spec.options[key](raw)
        except ValueError as err:
            raise UsageError(f"@{name}: bad {key}={raw!r}: {err}. Usage: {spec.usage}") from None
    return out


# --- converters -----------------------------------------------------------------------------
def word(raw: str) -> str:
    """A plain word (a colour, a name): letters first, then letters, digits, - or _."""
    if not _WORD.fullmatch(raw):
        raise ValueError("expected a plain word such as red")
    return raw


def choice(*names: str) -> Converter:
    def convert(raw: str) -> str:
        if raw not in names:
            raise ValueError(f"expected one of {', '.join(names)}")
        return raw

    return convert


def coordinate(raw: str) -> float:
    """A finite number of metres within ``MAX_COORDINATE``."""
    try:
        value = float(raw)
    except ValueError:
        raise ValueError("expected a number") from None
    if not math.isfinite(value) or abs(value) > MAX_COORDINATE:
        raise ValueError(f"expected a finite number within ±{MAX_COORDINATE:g}")
    return value


def point(raw: str) -> tuple[float, float]:
    """``x,y``: two coordinates."""
    parts = raw.split(",")
    if len(parts) != 2:
        raise ValueError("expected x,y such as 0.1,-0.2")
    x, y = (coordinate(p.strip()) for p in parts)
    return x, y


UNITS = {"ms": 0.001, "s": 1.0, "sec": 1.0, "m": 60.0, "min": 60.0, "h": 3600.0, "d": 86400.0}


def parse_duration(text: str) -> float:
    """``60s``, ``5min``, ``1h``, ``2d``, ``250ms`` or plain seconds; finite, not negative."""
    number, unit = text, "s"
    for suffix in sorted(UNITS, key=len, reverse=True):
        if text.endswith(suffix):
            number, unit = text[: -len(suffix)], suffix
            break
    try:
        seconds = float(number) * UNITS[unit]
    except ValueError:
        raise UsageError(f"Bad duration {text!r} (try 60s, 5min, 1h).") from None
    if not math.isfinite(seconds):
        raise UsageError(f"Bad duration {text!r}: time must be a finite number (try 60s).")
    if seconds < 0:
        raise UsageError(f"Bad duration {text!r}: time only moves forward.")
    return seconds
