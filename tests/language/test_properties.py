"""Property tests: the parser returns a ParseResult, in bounded time, for every string."""

from __future__ import annotations

import csv
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_bt.language.parser import ParseResult, parse

CORPUS = Path(__file__).resolve().parents[3] / "shared" / "data" / "veil500" / "sentences.csv"
_WORDS = [
    "pick",
    "up",
    "the",
    "block",
    "and",
    "put",
    "it",
    "on",
    "table",
    "if",
    "is",
    "red",
    ",",
    "then",
    "until",
    "twice",
    "for",
    "5",
    "minutes",
    "'s",
    "of",
    "a",
    "all",
    "both",
    "xbox",
    "frobnicate",
    "?",
    ".",
    "not",
    "do",
    "don't",
    "when",
    "whenever",
    "keep",
    "stirring",
    "it",
    "them",
]


def _sentences() -> list[str]:
    if not CORPUS.exists():
        return ["pick up the block", "put the ball on the table"]
    with CORPUS.open(newline="", encoding="utf-8") as f:
        return [row["Sentence"] for row in csv.DictReader(f)][:400]


def _check(text: str) -> None:
    res = parse(text)
    assert isinstance(res, ParseResult)
    assert res.ok != (res.error is not None)
    assert res.error is None or not res.error.details.get("internal"), res.error.details
    assert res.error is None or res.error.message


_settings = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@_settings
@given(st.text(max_size=300))
def test_random_text(text: str) -> None:
    _check(text)


@_settings
@given(st.lists(st.sampled_from(_WORDS), max_size=60).map(" ".join))
def test_random_word_salad(text: str) -> None:
    _check(text)


@_settings
@given(st.sampled_from(_sentences()), st.data())
def test_mutated_corpus_sentences(sentence: str, data: st.DataObject) -> None:
    words = sentence.split()
    for _ in range(data.draw(st.integers(0, 4))):
        op = data.draw(st.sampled_from(["drop", "dup", "swap", "insert"]))
        if not words:
            break
        i = data.draw(st.integers(0, len(words) - 1))
        if op == "drop":
            del words[i]
        elif op == "dup":
            words.insert(i, words[i])
        elif op == "swap" and i + 1 < len(words):
            words[i], words[i + 1] = words[i + 1], words[i]
        else:
            words.insert(i, data.draw(st.sampled_from(_WORDS)))
    _check(" ".join(words))


def test_ten_thousand_words_are_too_long() -> None:
    res = parse("block " * 10_000)
    assert res.error is not None and res.error.kind == "InputTooLong"
