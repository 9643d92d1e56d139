"""Tests of the WordNet-derived lexicon (``lingua_bt.language.lexicon``) and its generator."""

from __future__ import annotations

import gzip
import subprocess
import sys
import time
from importlib.resources import files
from pathlib import Path

import pytest

from lingua_bt.language.lexicon import Lexicon, Reading, default_lexicon

REPO = Path(__file__).resolve().parents[1]
GENERATOR = REPO / "tools" / "gen_lexicon.py"
WORDNET = Path("/usr/share/wordnet")
LICENCE = Path("/usr/share/doc/wordnet-base/copyright")
DATA = files("lingua_bt.language.data")


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    return default_lexicon()


def forms(lexicon: Lexicon, word: str, pos: str) -> set[tuple[str, str]]:
    """The (lemma, Penn tag) pairs of a word's readings in one part of speech."""
    return {(r.lemma, r.form) for r in lexicon.readings(word) if r.pos == pos}


@pytest.mark.parametrize(
    ("word", "expected"),
    [
        ("pick", {("pick", "VB")}),
        ("picks", {("pick", "VBZ")}),
        ("picked", {("pick", "VBD"), ("pick", "VBN")}),
        ("picking", {("pick", "VBG")}),
        ("boiling", {("boil", "VBG")}),
        ("went", {("go", "VBD")}),
        ("put", {("put", "VB"), ("put", "VBD"), ("put", "VBN")}),
    ],
)
def test_verb_forms(lexicon: Lexicon, word: str, expected: set[tuple[str, str]]) -> None:
    assert forms(lexicon, word, "verb") == expected


def test_pick_is_a_verb_first_and_never_a_plural(lexicon: Lexicon) -> None:
    readings = lexicon.readings("pick")
    assert readings[0] == Reading("verb", "pick", "VB", readings[0].weight)
    assert ("pick", "NNS") not in forms(lexicon, "pick", "noun")


@pytest.mark.parametrize(
    ("word", "lemma"),
    [("boxes", "box"), ("knives", "knife"), ("mice", "mouse"), ("aardwolves", "aardwolf")],
)
def test_plural_nouns(lexicon: Lexicon, word: str, lemma: str) -> None:
    assert (lemma, "NNS") in forms(lexicon, word, "noun")
    assert lexicon.singular(word) == lemma


def test_word_that_is_a_lemma_and_a_plural(lexicon: Lexicon) -> None:
    assert {("chip", "NNS"), ("chips", "NN")} <= forms(lexicon, "chips", "noun")
    assert lexicon.singular("chips") == "chip"  # the likelier reading wins


def test_morphy_rules_cover_words_lemminflect_does_not_know(lexicon: Lexicon) -> None:
    assert forms(lexicon, "abacinates", "verb") == {("abacinate", "VBZ")}


def test_adjective(lexicon: Lexicon) -> None:
    assert ("red", "JJ") in forms(lexicon, "red", "adj")
    assert lexicon.readings("red")[0].pos == "adj"  # concordance counts: adj 69, noun 17
    assert ("good", "JJR") in forms(lexicon, "better", "adj")


def test_block_is_a_noun_first_then_a_verb(lexicon: Lexicon) -> None:
    readings = lexicon.readings("block")
    assert [(r.pos, r.lemma, r.form) for r in readings] == [
        ("noun", "block", "NN"),
        ("verb", "block", "VB"),
    ]
    assert readings[0].weight > readings[1].weight


def test_readings_are_sorted_and_case_insensitive(lexicon: Lexicon) -> None:
    readings = lexicon.readings("Picks")
    assert readings == lexicon.readings("picks")
    assert [r.weight for r in readings] == sorted((r.weight for r in readings), reverse=True)


@pytest.mark.parametrize("word", ["frobnicate", "xyzzies", "", "the-unknown-word"])
def test_unknown_words_have_no_readings(lexicon: Lexicon, word: str) -> None:
    assert lexicon.readings(word) == ()
    assert not lexicon.is_word(word)


def test_is_word(lexicon: Lexicon) -> None:
    assert lexicon.is_word("knives")
    assert lexicon.is_word("table")


@pytest.mark.parametrize(
    ("verb", "particle"), [("pick", "up"), ("throw", "out"), ("turn", "on"), ("put", "away")]
)
def test_phrasal_verbs(lexicon: Lexicon, verb: str, particle: str) -> None:
    assert lexicon.phrasal(verb, particle)
    assert lexicon.verb(f"{verb} {particle}") is not None


def test_not_phrasal(lexicon: Lexicon) -> None:
    assert not lexicon.phrasal("pick", "table")
    assert not lexicon.phrasal("frobnicate", "up")


def test_compounds(lexicon: Lexicon) -> None:
    assert ("coffee", "table") in lexicon.compounds("coffee")
    assert ("ice", "cream") in lexicon.compounds("ice")
    lengths = [len(c) for c in lexicon.compounds("ice")]
    assert lengths == sorted(lengths, reverse=True)
    assert all(c[0] == "ice" and len(c) > 1 for c in lexicon.compounds("ice"))
    assert ("pick", "up") in lexicon.compounds("pick", pos="verb")
    assert ("pick", "up") not in lexicon.compounds("pick")
    assert lexicon.compounds("frobnicate") == ()


def test_verb_valency(lexicon: Lexicon) -> None:
    put = lexicon.verb("put")
    assert put is not None and put.transitive and put.takes_pp and not put.ditransitive
    give = lexicon.verb("give")
    assert give is not None and give.ditransitive and give.transitive
    sleep = lexicon.verb("sleep")
    assert sleep is not None and sleep.intransitive and 2 in sleep.frames
    assert all(1 <= f <= 35 for f in give.frames)
    assert lexicon.verb("frobnicate") is None
    assert lexicon.verb("table") is not None and lexicon.verb("kitchen") is None


@pytest.mark.parametrize(
    ("lemma", "tag", "surface"),
    [
        ("boil", "VBG", "boiling"),
        ("block", "NNS", "blocks"),
        ("knife", "NNS", "knives"),
        ("go", "VBD", "went"),
        ("pick up", "VBZ", "picks up"),
        ("coffee table", "NNS", "coffee tables"),
        ("block", "NOT-A-TAG", "block"),
    ],
)
def test_inflect(lexicon: Lexicon, lemma: str, tag: str, surface: str) -> None:
    assert lexicon.inflect(lemma, tag) == surface


def test_singular(lexicon: Lexicon) -> None:
    assert lexicon.singular("coffee tables") == "coffee table"
    assert lexicon.singular("block") == "block"
    assert lexicon.singular("frobs") == "frobs"


def test_default_lexicon_is_cached() -> None:
    assert default_lexicon() is default_lexicon()


def test_load_time() -> None:
    start = time.perf_counter()
    Lexicon()
    assert time.perf_counter() - start < 1.0


def test_data_file_format() -> None:
    raw = DATA.joinpath("lexicon.tsv.gz").read_bytes()
    assert len(raw) < 3_000_000
    lines = gzip.decompress(raw).decode("ascii").splitlines()
    rows = [line.split("\t") for line in lines]
    assert all(len(row) == 5 for row in rows)
    assert {row[1] for row in rows} == {"n", "v", "a", "r", "n-exc", "v-exc", "a-exc", "r-exc"}
    assert rows == sorted(rows, key=lambda row: (row[1], row[0], row[2]))
    assert "coffee table\tn" in {f"{row[0]}\t{row[1]}" for row in rows}
    assert all(not row[4] for row in rows if row[1] != "v")
    assert "derived from WordNet 3.0" in DATA.joinpath("WORDNET-LICENSE.txt").read_text()


@pytest.mark.skipif(
    not (WORDNET / "index.noun").exists() or not LICENCE.exists(),
    reason="WordNet database (Debian wordnet-base) not installed",
)
def test_generator_is_deterministic_and_matches_committed_data(tmp_path: Path) -> None:
    outputs = []
    for run in ("a", "b"):
        out = tmp_path / run
        subprocess.run(
            [
                sys.executable,
                str(GENERATOR),
                "--wordnet",
                str(WORDNET),
                "--licence",
                str(LICENCE),
                "--out",
                str(out),
            ],
            check=True,
            capture_output=True,
        )
        outputs.append(
            ((out / "lexicon.tsv.gz").read_bytes(), (out / "WORDNET-LICENSE.txt").read_text())
        )
    assert outputs[0] == outputs[1]
    generated, licence = outputs[0]
    committed = DATA.joinpath("lexicon.tsv.gz").read_bytes()
    # compare contents: another zlib build may compress the same text to other bytes
    assert gzip.decompress(generated) == gzip.decompress(committed)
    assert licence == DATA.joinpath("WORDNET-LICENSE.txt").read_text()
