"""Tokeniser: raw text to normalised word tokens with character spans into the original string.

Design:

- Normalisation happens per character so every token keeps the span of the characters it came from:
  Unicode compatibility forms (NFKC), lower case, typographic quotes and dashes to ASCII, control
  and
  other invisible characters to spaces.
- Words are runs of letters/digits with inner apostrophes, hyphens, dots, slashes ("2/3", "1.5",
  "x-box"); digits glued to letters are split ("10minutes" -> "10", "minutes"); punctuation marks
  that
  matter to the grammar (, . ; : ! ?) are tokens of their own; every other symbol is dropped.
- English clitics are split off: "don't" -> "do" "not", "it's" -> "it" "'s", "pot's" -> "pot" "'s";
  the tagger decides whether "'s" is "is" or a genitive. Text-speak "u" / "ur" is "you" / "your".
- The length bound is checked before anything expensive: more than ``MAX_WORDS`` words, or more
  than ``MAX_MARKS`` punctuation marks (",,,," is no words but a long search), is an
  ``InputTooLong`` error, raised in time linear in a bounded prefix of the input.
- A number must be one the robot can count with: digits beyond a float's range ("9" × 400) or a
  fraction over zero ("1/0") are refused by name, never read as infinity.
"""

from __future__ import annotations

import math
import re
import unicodedata
from dataclasses import dataclass

from lingua_bt.errors import InputTooLong, Unparseable
from lingua_bt.language.syntax.context import is_number, number_value

MAX_WORDS = 200
MAX_MARKS = MAX_WORDS  # punctuation marks, counted apart from words
_MAX_CHARS = MAX_WORDS * 40  # beyond this the input cannot be under the bound in any sane form

_QUOTES = {
    "\u2018": "'",
    "\u2019": "'",
    "\u201b": "'",
    "\u2032": "'",
    "`": "'",
    "\u00b4": "'",
    "\u201c": '"',
    "\u201d": '"',
    "\u2013": "-",
    "\u2014": "-",
    "\u2212": "-",
    "\u2010": "-",
    "\u2011": "-",
}
_WORD = re.compile(r"[^\W_]+(?:['\-./][^\W_]+)*'?|[,.;:!?%&]")
_CLITICS = (
    ("n't", ("not",)),
    ("'ll", ("will",)),
    ("'re", ("are",)),
    ("'m", ("am",)),
    ("'ve", ("have",)),
    ("'d", ("would",)),
    ("'s", ("'s",)),
)
_IRREGULAR = {
    "won't": ("will", "not"),
    "can't": ("can", "not"),
    "cannot": ("can", "not"),
    "shan't": ("shall", "not"),
    "ain't": ("is", "not"),
    "let's": ("let's",),
    "o'clock": ("o'clock",),
    # text-speak for the person addressed ("could u ...", "put it on ur left")
    "u": ("you",),
    "ur": ("your",),
}
_SYMBOLS = {"%": "percent", "&": "and"}


@dataclass(frozen=True)
class Token:
    """One normalised word and the span ``[start, end)`` of the original text it came from."""

    text: str
    start: int
    end: int

    def __str__(self) -> str:
        return self.text


def normalise(text: str) -> tuple[str, list[int]]:
    """Return the normalised text and, per normalised character, its index in ``text``."""
    out: list[str] = []
    index: list[int] = []
    for i, ch in enumerate(text):
        ch = _QUOTES.get(ch, ch)
        if ch.isascii():
            norm = ch.lower() if ch.isprintable() else " "
        else:
            cat = unicodedata.category(ch)
            if cat[0] in "CZ":  # control, format, separators: a word break
                norm = " "
            else:
                norm = unicodedata.normalize("NFKC", ch).lower()
                norm = "".join(_QUOTES.get(c, c) for c in norm)
        for c in norm:
            out.append(c)
            index.append(i)
    return "".join(out), index


def tokenize(text: str, max_words: int = MAX_WORDS) -> list[Token]:
    """Split ``text`` into tokens; raise ``InputTooLong`` beyond ``max_words`` words."""
    too_many_words = len(text) > _MAX_CHARS and len(text.split(None, max_words + 1)) > max_words
    if too_many_words or len(text) > 2 * _MAX_CHARS:  # nothing that long is under the bound
        # a few huge "words" are too long in characters, not in words
        what = f"{max_words} words" if too_many_words else f"{2 * _MAX_CHARS} characters"
        raise InputTooLong(
            f"That is too long for me: please say it in at most {what}.", (0, len(text))
        )
    norm, index = normalise(text)
    tokens: list[Token] = []
    words = marks = 0  # counted as they come: the bound costs nothing per token
    for m in _WORD.finditer(norm):
        start, end = index[m.start()], index[m.end() - 1] + 1
        for piece, s, e in _split_word(m.group(), m.start()):
            token = Token(piece, index[s], index[e - 1] + 1 if e > s else end)
            if is_number(piece) and not math.isfinite(number_value(piece)):
                shown = piece if len(piece) <= 12 else piece[:9] + "…"
                raise Unparseable(
                    f"I can't count with {shown}: it is too large or not a number.",
                    (token.start, token.end),
                )
            tokens.append(token)
            if piece[0].isalnum():
                words += 1
            else:
                marks += 1
        if words > max_words or marks > MAX_MARKS:
            what = f"{max_words} words" if words > max_words else f"{MAX_MARKS} punctuation marks"
            raise InputTooLong(
                f"That is too long for me: please say it in at most {what}.",
                (start, len(text)),
            )
    return tokens


def _split_word(word: str, offset: int) -> list[tuple[str, int, int]]:
    """Split one raw word into normalised pieces with offsets into the normalised text."""
    if word in _SYMBOLS:
        return [(_SYMBOLS[word], offset, offset + 1)]
    word = word.rstrip("'") or word
    if word in _IRREGULAR:
        return [(w, offset, offset + len(word)) for w in _IRREGULAR[word]]
    for suffix, expansion in _CLITICS:
        if word.endswith(suffix) and len(word) > len(suffix):
            stem = word[: -len(suffix)]
            cut = offset + len(stem)
            return [*_split_word(stem, offset), *((w, cut, offset + len(word)) for w in expansion)]
    m = re.fullmatch(r"(\d+(?:[./]\d+)?)([a-z]{2,})", word)
    if m and m.group(2) not in ("st", "nd", "rd", "th"):  # "10minutes"; "2nd" stays whole
        n = len(m.group(1))
        return [(m.group(1), offset, offset + n), (m.group(2), offset + n, offset + len(word))]
    return [(word, offset, offset + len(word))]
