"""Over the whole VEIL-500 corpus: every word of a sentence the parser understood is in its frame.

The parser refuses a reading that leaves a word out (``interpretation/coverage.py``). This test
checks the outcome independently, with a coarser method of its own, on the frames of all 2198
sentences as committed in the corpus golden (``benchmarks/veil/corpus_golden*.jsonl``;
``test_the_committed_corpus_golden_is_current`` keeps those equal to what the parser makes now,
so no parsing is needed here and the test takes a few seconds):

- the frame's JSON is read as a bag of words: every string value except ``text`` (which repeats
  the sentence), split at spaces and underscores, every number, plus "me"/"you" for the
  speaker and the robot, and the types of its nodes;
- each word of the sentence must be among them (any lemma of it will do; a preposition also
  under its canonical spelling, "into" as "in"), unless it only shapes the sentence (an article,
  a conjunction, a form of "be" or "do", "of", a filler of the configuration), or is a control
  word whose node is there ("if" and an ``if`` node, "twice" and a ``repeat``), a number or
  time unit of a duration, or the name the sentence opens with to address the robot;
- a request's wrapping, where the café's unwrapping (``language/requests``) takes it: an opener, a
  request prefix or a wish prefix at the start of a sentence or clause ("also", "go and",
  "remember to", "i will take"), and a modal of what a thing ought to have ("needs to go"), whose
  meaning the request made of it carries.

A sentence without a frame (refused, or a question the robot cannot answer) passes: the robot
said so. Failures on the fresh held-out rows are counted, never shown.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from lingua_bt.bench.veil_golden import GOLDEN, GOLDEN_FRESH
from lingua_bt.language.config import LanguageConfig, default_config
from lingua_bt.language.lexicon.closed_class import ClosedClass
from lingua_bt.language.lexicon.wordnet import Lexicon, default_lexicon
from lingua_bt.language.syntax.prepare import prepare
from lingua_bt.language.syntax.tokens import tokenize

VEIL = Path(__file__).resolve().parents[2] / "benchmarks" / "veil"
# control terminals of closed_class.yaml and the frame types that stand for them
CONTROL = {
    "IF": {"if"},
    "UNLESS": {"if"},
    "WHEN": {"when", "sequence"},  # "after rinsing the cups, ...": one's own step comes first
    "WHENEVER": {"when"},
    "UNTIL": {"until"},
    "WHILE": {"while"},
    "TIMES": {"repeat"},
    "FOREVER": {"repeat"},
    "FOR": {"for_duration", "until"},  # "for 10 minutes"; "wait for it to cool"
    "NOT": {"not"},
    "NEVER": {"not"},
    "PERMIT": {"permitted"},  # "you can ...": the task marked "may"
}
# control terminals that only shape the sentence
SHAPE = {"BE", "DO", "HAVE", "TO", "REL", "THERE", "ENSURE", "PURPOSE", "USING", "ELSE", "COMMA"}
SHAPE |= {"STOP", "QMARK", "GEN", "HOW", "WHAT", "FORGET", "KEEP", "BEGIN"}
SHAPE |= {"AMEND", "UNDO", "FORGETLAST"}  # a correction's words: the frame is the correction
# "wait before serving it", "open it by pulling the handle": steps of a sequence
ORDER = {"before", "after", "by"}
QUESTIONS = {"ask", "ask_what_doing"}  # questions the robot answers it cannot take
DIALOGUE = {"affirmative", "negative", "terminal"}  # a dialogue word is the whole utterance


class Checker:
    def __init__(self, config: LanguageConfig, lexicon: Lexicon) -> None:
        words = config.words
        self.words, self.lexicon = words, lexicon
        r = config.requests
        # a request's wrapping at a clause start, longest first; the modals anywhere
        self.wrapping = _phrases([*r.openers, *r.request_prefixes, *r.wish_prefixes])
        self.modals = _phrases([*r.modal_states, *r.modal_moves])
        self.clause_starts = {*r.clause_breaks, *r.leads}
        self.closed = ClosedClass.index(words)
        shape = {*words.articles, "and", "or", "but", "then", "so", "of", "'s"}
        shape |= {*words.fillers, *words.then_words, *words.duration_bounds}
        shape |= {str(phrase) for phrase, term in words.control.items() if term in SHAPE}
        self.shape = {w for w in shape if " " not in w}
        # phrases that only shape the sentence ("go ahead and", "make sure"), longest first
        self.shape_phrases = sorted(
            [tuple(w.split()) for w in shape if " " in w], key=len, reverse=True
        )
        self.control = {
            tuple(str(p).split()): str(term)
            for p, term in words.control.items()
            if " " in str(p) and term in CONTROL
        }
        self.control |= {tuple(p.split()): "PERMIT" for p in words.permissions}
        # multi-word prepositions and numbers, longest first: "on top of", "a few"
        self.phrases = sorted(
            [tuple(p.split()) for p in (*words.prepositions, *words.numbers) if " " in p],
            key=len,
            reverse=True,
        )

    def missing(self, sentence: str, frame: dict[str, Any]) -> list[str]:
        found, types = set(), set()
        _collect(frame, found, types)
        have = {lemma for w in found for lemma in self.lemmas(w)}
        tokens = [t.text for t in prepare(tokenize(sentence), self.lexicon, self.closed)]
        out: list[str] = []
        i = 0
        while i < len(tokens):
            at_start = i == 0 or tokens[i - 1] in self.clause_starts
            wrapped = next(
                (p for p in self.wrapping if at_start and tuple(tokens[i : i + len(p)]) == p), None
            ) or next((p for p in self.modals if tuple(tokens[i : i + len(p)]) == p), None)
            if wrapped is not None:
                i += len(wrapped)
                continue
            shaping = next(
                (p for p in self.shape_phrases if tuple(tokens[i : i + len(p)]) == p), None
            )
            if shaping is not None:
                i += len(shaping)
                continue
            control = next((p for p in self.control if tuple(tokens[i : i + len(p)]) == p), None)
            if control is not None and CONTROL[self.control[control]] & types:
                i += len(control)  # "no need to ...": a negation
                continue
            phrase = next((p for p in self.phrases if tuple(tokens[i : i + len(p)]) == p), None)
            if phrase is not None:
                text = " ".join(phrase)
                canon = self.words.prepositions.get(text) or str(self.words.numbers.get(text))
                if not (set(canon.split("_")) & have or types & {"for_duration", "repeat"}):
                    out.append(text)
                i += len(phrase)
                continue
            word = tokens[i]
            i += 1
            if not self.accounted(word, tokens, i - 1, have, types):
                out.append(word)
        return out

    def accounted(
        self, word: str, tokens: list[str], i: int, have: set[str], types: set[str]
    ) -> bool:
        if word in self.shape or not word[0].isalnum() or self.lemmas(word) & have:
            return True
        terms = {e[0] for e in self.closed.entries.get((word,), ())}
        if any(CONTROL.get(str(t), set()) & types for t in terms):
            return True
        timed = bool(types & {"for_duration", "repeat"})
        number = word[0].isdigit() or word in self.words.numbers
        if (word in self.words.time_units or number) and timed:
            return True
        if word in self.words.frequencies and "repeat" in types:
            return True
        if word in ORDER and "sequence" in types:
            return True
        if word == "you" and "tested task" in types:
            return True  # "if you find a cup": the robot, whose own task is the test
        if word in ("you", "i", "we") and "question" in types:
            return True  # "how do you ...", "do you see ...": who is asked or asks
        if word in self.words.floating_quantifiers and i and tokens[i - 1] in self.words.pronouns:
            return True  # "put them all away": all of them
        if (
            word in self.words.serial_verbs
            and i + 1 < len(tokens)
            and self.lemmas(tokens[i + 1]) & have
        ):
            return True  # "go get the cup"
        return i == 0 and tokens[1:2] == [","]  # "dave , take the cup": the robot's name

    def lemmas(self, word: str) -> set[str]:
        out = {word} | {r.lemma for r in self.lexicon.readings(word)}
        if word in self.words.prepositions:
            out |= set(self.words.prepositions[word].split("_"))
        if word in self.words.numbers:
            out.add(str(self.words.numbers[word]))
        if word in self.words.speaker:
            out.add("me")
        if word in ("they", "themselves", "itself"):
            out |= {"them", "it"}
        return out


def _phrases(texts: list[str]) -> list[tuple[str, ...]]:
    return sorted({tuple(t.split()) for t in texts}, key=len, reverse=True)


def _collect(node: Any, words: set[str], types: set[str]) -> None:
    """The words and node types of a frame's JSON (not its ``text``, which repeats the input)."""
    if isinstance(node, dict):
        kind = node.get("type")
        if isinstance(kind, str):
            types.add(kind)
            words.update({"speaker": ["me"], "agent": ["you"]}.get(kind, []))
        if node.get("negated") is True:
            types.add("not")
        if "may" in node.get("adverbs", ()):
            types.add("permitted")
        if node.get("dialogue") == "question":
            types.add("question")
        test = node.get("condition")
        if isinstance(test, dict) and "task" in (
            test.get("type"),
            test.get("child", {}).get("type"),
        ):
            types.add("tested task")
        for key, value in node.items():
            if key not in ("text", "type", "dialogue"):
                _collect(value, words, types)
    elif isinstance(node, list):
        for value in node:
            _collect(value, words, types)
    elif isinstance(node, str):
        for word in node.replace("_", " ").split():
            words.add(word)
            if word == "not":
                types.add("not")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        words.update({str(node), str(int(node))})


def rows(name: str) -> list[dict[str, Any]]:
    path = VEIL / name
    if not path.is_file():
        pytest.skip(f"benchmarks/veil/{name} is missing")
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line]


def failures(checker: Checker, name: str) -> list[tuple[str, list[str]]]:
    out = []
    for row in rows(name):
        frame = row["frame"]
        if frame is None or frame["type"] in DIALOGUE or frame.get("dialogue") == "cancel":
            continue
        if frame.get("name") in QUESTIONS and frame.get("dialogue"):
            continue
        missing = checker.missing(row["sentence"], frame)
        if missing:
            out.append((row["sentence"], missing))
    return out


@pytest.fixture(scope="module")
def checker() -> Checker:
    return Checker(default_config(), default_lexicon())


def test_every_word_of_every_understood_corpus_sentence_is_in_its_frame(checker: Checker) -> None:
    shown = failures(checker, GOLDEN)
    fresh = len(failures(checker, GOLDEN_FRESH))
    assert not shown and not fresh, (
        f"{len(shown)} corpus sentences (and {fresh} fresh held-out rows, not shown) have words "
        "missing from their frames:\n"
        + "\n".join(f"  {s!r}: {', '.join(m)}" for s, m in shown[:40])
    )


def test_the_check_finds_a_missing_word(checker: Checker) -> None:
    frame = {
        "type": "task",
        "name": "put_on",
        "verb": "put",
        "args": [
            {"type": "object", "noun": "cup", "text": "the cup on the shelf in the cupboard"},
            {"type": "object", "noun": "shelf"},
        ],
    }
    assert checker.missing("put the cup on the shelf in the cupboard", frame) == ["in", "cupboard"]
    assert checker.missing("put the cup on the shelf", frame) == []
    twice = {"type": "repeat", "times": 2, "body": frame}
    assert checker.missing("put the cup on the shelf twice", frame) == ["twice"]
    assert checker.missing("put the cup on the shelf twice", twice) == []
    # a request's wrapping is accounted where the unwrapping takes it, at a clause start only
    assert checker.missing("also , go and put the cup on the shelf", frame) == []
    assert checker.missing("put the cup also on the shelf", frame) == ["also"]


def test_every_understood_corpus_sentence_prints_a_notation() -> None:
    """``lingua parse`` prints a tree for a program and a frame notation for the rest: never a
    program without a tree (which would print nothing the person can read)."""
    from lingua_bt.frames.codec import frame_from_dict
    from lingua_bt.pipeline import frame_notation
    from lingua_bt.trees.compiler import is_program

    for name in (GOLDEN, GOLDEN_FRESH):
        for row in rows(name):
            if row["frame"] is None or row["tree"]:
                continue
            frame = frame_from_dict(row["frame"])
            assert not is_program(frame), "a program without a tree (fresh rows not shown)" + (
                f": {row['sentence']!r}" if name == GOLDEN else ""
            )
            assert frame_notation(frame)
