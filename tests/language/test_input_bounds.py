"""The parser's input bounds (issue 10): floods of punctuation are refused before any search,
numbers the robot cannot count with are refused by name, and its caches have a size."""

from __future__ import annotations

import random
import string

import pytest

from lingua_bt.language.lexicon.wordnet import READINGS_CACHED
from lingua_bt.language.parser import Parser, parse
from lingua_bt.language.syntax import tokens
from lingua_bt.language.syntax.tokens import MAX_MARKS, MAX_WORDS, tokenize


@pytest.mark.parametrize("flood", ["," * 20000, ". " * 5000, "?!" * 3000, "a " * 9000])
def test_a_flood_is_refused_before_any_search(flood: str, monkeypatch: pytest.MonkeyPatch) -> None:
    made = 0

    class Counted(tokens.Token):
        def __post_init__(self) -> None:
            nonlocal made
            made += 1

    monkeypatch.setattr(tokens, "Token", Counted)
    result = parse(flood)
    assert result.error is not None and result.error.kind == "InputTooLong"
    assert made <= MAX_WORDS + MAX_MARKS + 1  # counted work: refused within the bound, linear


def test_punctuation_is_counted_apart_from_words() -> None:
    fine = "pick up the block " + ", " * MAX_MARKS
    assert len(tokenize(fine)) == 4 + MAX_MARKS
    result = parse(fine + ",")
    assert result.error is not None and "punctuation marks" in result.error.message


@pytest.mark.parametrize(
    "text",
    ["repeat " + "9" * 309 + " times", "wait for " + "9" * 400 + " seconds", "ring it 1/0 times"],
)
def test_a_number_it_cannot_count_with_is_refused_by_name(text: str) -> None:
    result = parse(text)
    assert result.error is not None and result.error.kind == "Unparseable"
    assert "too large or not a number" in result.error.message
    assert result.error.span is not None


def test_a_large_finite_number_still_parses() -> None:
    result = parse("wait for " + "9" * 300 + " seconds")
    assert result.frame is not None and result.frame.to_dict()["seconds"] > 1e299


def test_the_reading_cache_has_a_size() -> None:
    parser = Parser()
    rng = random.Random(7)
    for _ in range(300):
        parser.parse(" ".join("".join(rng.choices(string.ascii_lowercase, k=7)) for _ in range(6)))
    info = parser.lexicon._readings.cache_info()  # type: ignore[attr-defined]
    assert info.maxsize == READINGS_CACHED and info.currsize <= info.maxsize


@pytest.mark.parametrize(
    "line", ["z" * 20000, "pick up " + "q" * 17000, "x" * 9000 + " " + "y" * 9000]
)
def test_a_few_huge_words_are_too_long_in_characters_not_words(line: str) -> None:
    result = parse(line)
    assert result.error is not None and result.error.kind == "InputTooLong"
    assert "characters" in result.error.message and "words" not in result.error.message


def test_many_short_words_are_still_too_many_words() -> None:
    result = parse("go " * 9000)
    assert result.error is not None and "words" in result.error.message
