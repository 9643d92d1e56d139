"""Tests of the WordNet-derived lexicon (``lingua_bt.language.lexicon``) and its generator."""

from __future__ import annotations

import os
import subprocess
import sys
from importlib.resources import files
from pathlib import Path

import pytest

from lingua_bt.language.lexicon.datafile import BLOCK, Columns, DataFileError, encode
from lingua_bt.language.lexicon.wordnet import Lexicon, Reading, default_lexicon

REPO = Path(__file__).resolve().parents[1]
GENERATOR = REPO / "tools" / "gen_lexicon.py"
WORDNET = Path("/usr/share/wordnet")
LICENCE = Path("/usr/share/doc/wordnet-base/copyright")
DATA = files("lingua_bt.language.data")
CODES = {"noun": "n", "verb": "v", "adj": "a", "adv": "r"}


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


def test_a_fresh_lexicon_loads() -> None:
    # how long it takes is measured by ``lingua bench veil`` (cold start), not here
    assert Lexicon().readings("knives")[0].lemma == "knife"


@pytest.fixture(scope="module")
def columns() -> Columns:
    return Columns(DATA.joinpath("lexicon.bin").read_bytes())


def test_data_file_format(columns: Columns) -> None:
    assert len(DATA.joinpath("lexicon.bin").read_bytes()) < 5_000_000
    sections = ("lemmas", "senses", "tagged", "irregular_lemmas", "irregular_forms")
    compound = ("compound_heads", "compound_ends", "compound_rows")
    expected = {f"{c}.{s}" for c in CODES.values() for s in sections + compound}
    assert set(columns.names()) == expected | {"v.frames", "forms.words", "forms.readings"}
    for code in CODES.values():
        lemmas = list(columns.text(f"{code}.lemmas"))
        assert lemmas == sorted(set(lemmas))  # sorted and unique: searched by bisection
        assert len(columns.ints(f"{code}.senses")) == len(columns.ints(f"{code}.tagged"))
        assert len(columns.ints(f"{code}.senses")) == len(lemmas)
        irregular = list(columns.text(f"{code}.irregular_lemmas"))
        assert irregular == sorted(set(irregular)) and set(irregular) <= set(lemmas)
    words = list(columns.text("forms.words"))
    assert words == sorted(set(words))
    assert "went" in words and "picks" not in words  # regular forms are derived by rule
    assert "coffee table" in columns.sorted_text("n.lemmas")
    assert "go" in columns.sorted_text("v.irregular_lemmas")
    assert "derived from WordNet 3.0" in DATA.joinpath("WORDNET-LICENSE.txt").read_text()


def test_compound_index_lists_every_compound_once_longest_first(columns: Columns) -> None:
    for code in CODES.values():
        lemmas = list(columns.text(f"{code}.lemmas"))
        heads = list(columns.text(f"{code}.compound_heads"))
        ends, rows = columns.ints(f"{code}.compound_ends"), columns.ints(f"{code}.compound_rows")
        assert heads == sorted(set(heads)) and len(ends) == len(heads)
        assert sorted(rows) == [i for i, lemma in enumerate(lemmas) if " " in lemma]
        start = 0
        for head, end in zip(heads, ends, strict=True):
            group = [tuple(lemmas[row].split(" ")) for row in rows[start:end]]
            assert group and all(words[0] == head for words in group)
            assert group == sorted(group, key=lambda words: (-len(words), words))
            start = end


@pytest.mark.parametrize("n", [0, 1, BLOCK - 1, BLOCK, BLOCK + 1, 3 * BLOCK + 5])
def test_columns_round_trip(n: int) -> None:
    words = sorted(f"w{i:05d}" for i in range(n))
    blanks = ["" if i % 3 else "x y" for i in range(n)]  # empty strings survive
    raw = encode({"words": words, "blanks": blanks, "counts": ("u16", list(range(n)))})
    assert raw == encode({"words": words, "blanks": blanks, "counts": ("u16", list(range(n)))})
    read = Columns(raw)
    assert list(read.text("words")) == words and list(read.text("blanks")) == blanks
    assert list(read.ints("counts")) == list(range(n)) and len(read.text("words")) == n
    found = read.sorted_text("words")
    assert [found.row(w) for w in words] == list(range(n))
    assert found.row("a") is None and found.row("w") is None and found.row("zz") is None
    assert read.text("blanks")[n - 1 : n] == blanks[n - 1 : n]


def test_columns_refuse_what_they_cannot_hold() -> None:
    with pytest.raises(ValueError, match="newline"):
        encode({"bad": ["a\nb"]})
    with pytest.raises(ValueError, match="does not fit"):
        encode({"bad": ("u8", [256])})
    with pytest.raises(DataFileError, match="not a lingua-bt lexicon"):
        Columns(b"lemma\tn\t1\t0\t\n")
    with pytest.raises(DataFileError, match="no column"):
        Columns(encode({"a": ["x"]})).text("b")
    with pytest.raises(DataFileError, match="is u8, not text"):
        Columns(encode({"a": ("u8", [1])})).text("a")


HAVE_WORDNET = (WORDNET / "index.noun").exists() and LICENCE.exists()


def test_parse_never_loads_lemminflect() -> None:
    code = (
        "import sys\n"
        "from lingua_bt.language.parser import parse\n"
        "from lingua_bt.messages import count\n"  # plural() of the robot's sentences
        "for text in ('pick up the blocks', 'when the water boils pour it into the mugs',"
        " 'the knives went running'):\n"
        "    parse(text)\n"
        "print(count(2, 'box'))\n"
        "assert 'lemminflect' not in sys.modules and 'numpy' not in sys.modules\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "two boxes"


@pytest.mark.skipif(not HAVE_WORDNET, reason="WordNet database (wordnet-base) not installed")
def test_rules_plus_stored_forms_equal_the_lemminflect_reference(lexicon: Lexicon) -> None:
    """The run-time analysis matches the generator's lemminflect reference on a word sample."""
    sys.path.insert(0, str(REPO / "tools"))
    try:
        from gen_lexicon import POS_FILES, read_exceptions, read_index
        from gen_morphology import Reference
    finally:
        sys.path.pop(0)
    lemmas = {code: set(lexicon._lemmas[code]) for code in POS_FILES}
    exceptions: dict[str, dict[str, tuple[str, ...]]] = {}
    for code, name in POS_FILES.items():
        index = read_index(WORDNET / f"index.{name}")
        exc: dict[str, tuple[str, ...]] = {}
        for inflected, _, base, _, _ in read_exceptions(WORDNET / f"{name}.exc", index, code):
            exc[inflected] = (*exc.get(inflected, ()), base)
        exceptions[code] = exc
    reference = Reference(lemmas, exceptions)
    verbs = sorted(w for w in lemmas["v"] if " " not in w)[::40]
    nouns = sorted(w for w in lemmas["n"] if " " not in w)[::400]
    adjectives = sorted(w for w in lemmas["a"] if " " not in w)[::200]
    words = {"put", "went", "knives", "sheep", "bosses", "redder", "running", "stopped", "pulps"}
    for lemma in verbs + nouns + adjectives:
        words.add(lemma)
        for tag in ("NNS", "VBZ", "VBD", "VBG", "JJR", "JJS"):
            words.add(lexicon.inflect(lemma, tag))
            words.add(lemma + tag[-1].lower())  # near misses: "pickd", "redr"
    for word in sorted(words):
        got = {(CODES[r.pos], r.lemma, r.form) for r in lexicon.readings(word)}
        want = {(code, lemma, tag) for code, lemma, tag in reference.readings(word)}
        assert got == want, word


@pytest.mark.skipif(
    not HAVE_WORDNET or not os.environ.get("LINGUA_SLOW_TESTS"),
    reason="needs WordNet (wordnet-base) and LINGUA_SLOW_TESTS=1 (about 2.5 minutes)",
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
            ((out / "lexicon.bin").read_bytes(), (out / "WORDNET-LICENSE.txt").read_text())
        )
    assert outputs[0] == outputs[1]
    generated, licence = outputs[0]
    assert generated == DATA.joinpath("lexicon.bin").read_bytes()
    assert licence == DATA.joinpath("WORDNET-LICENSE.txt").read_text()


def test_counts_give_senses_and_concordance_tags(lexicon: Lexicon) -> None:
    # WordNet 3.0: "hot dog" has three noun senses, "hot water" one; "living room" was tagged
    assert lexicon.counts("hot dog")[0] == 3
    assert lexicon.counts("hot water") == (1, 0)
    assert lexicon.counts("living room")[1] > 0
    assert lexicon.counts("no such lemma") == (0, 0)
    assert lexicon.counts("boil", "verb")[0] > 1
