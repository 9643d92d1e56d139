"""The open-class lexicon: nouns, verbs, adjectives and adverbs from WordNet 3.0.

The data file ``data/lexicon.tsv.gz`` is generated once by ``tools/gen_lexicon.py``;
nothing here touches WordNet, NLTK or the network.  Each line is
``lemma, pos, senses, tagged, frames`` (``pos`` in ``n v a r``), or an irregular form
``inflected, n-exc|v-exc|a-exc|r-exc, lemma, "", ""``, sorted by ``pos`` first.

Loading is built for speed (well under 0.3 s): the whole file is split into one flat
list of fields, each column is a slice of it, and because every part of speech is a
contiguous block, one dict per part of speech maps a lemma to its row number.  The
counts stay strings until a word is looked up; no per-entry objects are made at load
time.  Multi-word compounds are indexed on the first call of :meth:`Lexicon.compounds`.

A surface word is mapped to WordNet lemmas by, per part of speech: the word itself;
lemminflect's dictionary (``getAllLemmas``); WordNet's exception lists ("knives" ->
"knife"); and, only for words lemminflect does not know, WordNet's Morphy suffix rules.
A candidate counts only if it is a WordNet lemma of that part of speech (unknown
words give no readings).  The Penn tag of the surface form is found by comparing it
with ``getInflection(lemma, tag)`` (a word equal to its lemma must be the *preferred*
form, so "pick" is not read as a plural); a dictionary or exception-list candidate
that matches no tag gets the tag its ending suggests, a Morphy candidate must match.

Weight of a reading: ``log(1 + tagged) + 0.1 * log(1 + senses)`` for its lemma and
part of speech, where ``tagged`` is how often the lemma's senses were tagged in
WordNet's semantic concordances (``cntlist.rev``) and ``senses`` its sense count, so
corpus frequency dominates and the sense count breaks ties.  Inflected forms keep
their lemma's weight, so weights compare across parts of speech for one word.
"""

from __future__ import annotations

import gzip
import math
from bisect import bisect_left, bisect_right
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from pathlib import Path

from lemminflect import getAllLemmas, getInflection

POS_NAMES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
_POS_CODES = {name: code for code, name in POS_NAMES.items()}
_POS_RANK = {name: rank for rank, name in enumerate(POS_NAMES.values())}
_UPOS = {"NOUN": "n", "VERB": "v", "AUX": "v", "ADJ": "a", "ADV": "r"}
_BASE_TAG = {"n": "NN", "v": "VB", "a": "JJ", "r": "RB"}
# Inflected tags per pos; VBP matters only where it differs from VB ("am", "are").
_INFLECTED_TAGS = {
    "n": ("NNS",),
    "v": ("VBP", "VBZ", "VBD", "VBN", "VBG"),
    "a": ("JJR", "JJS"),
    "r": ("RBR", "RBS"),
}
_ALL_TAGS = [tag for code, base in _BASE_TAG.items() for tag in (base, *_INFLECTED_TAGS[code])]
_TAG_ORDER = {tag: i for i, tag in enumerate(_ALL_TAGS)}
# Morphy's detachment rules (WordNet morphy(7WN)): (suffix, replacement).
# fmt: off
_DETACH = {
    "n": (("s", ""), ("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"),
          ("men", "man"), ("ies", "y")),
    "v": (("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"), ("ed", ""),
          ("ing", "e"), ("ing", "")),
    "a": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "r": (),
}
# fmt: on

# WordNet's 35 generic verb frames (wninput(5WN)), grouped by what follows the verb.
# No noun-phrase object -> intransitive:
#   1 Something ----s, 2 Somebody ----s, 3 It is ----ing, 4 Something is ----ing PP,
#   6 Something ----s Adjective/Noun, 7 Somebody ----s Adjective,
#   12 Something ----s to somebody, 13 Somebody ----s on something, 22 Somebody ----s PP,
#   23 Somebody's (body part) ----s, 27 Somebody ----s to somebody.
# A noun-phrase object -> transitive:
#   5 Something ----s something Adjective/Noun, 8 Somebody ----s something,
#   9 Somebody ----s somebody, 10 Something ----s somebody, 11 Something ----s something,
#   16 Somebody ----s something from somebody, 17 Somebody ----s somebody with something,
#   18 Somebody ----s somebody of something, 19 Somebody ----s something on somebody,
#   20 Somebody ----s somebody PP, 21 Somebody ----s something PP,
#   24 Somebody ----s somebody to INFINITIVE, 25 Somebody ----s somebody INFINITIVE,
#   30 Somebody ----s somebody into V-ing something,
#   31 Somebody ----s something with something.
# An object and a recipient -> ditransitive (and transitive):
#   14 Somebody ----s somebody something, 15 Somebody ----s something to somebody.
#   (21, "put something PP", is a transitive verb with a PP, not a ditransitive.)
# A clause or verb complement only (none of the flags): 26 Somebody ----s that CLAUSE,
#   28 ... to INFINITIVE, 29 ... whether INFINITIVE, 32 ... INFINITIVE, 33 ... VERB-ing,
#   34 It ----s that CLAUSE, 35 Something ----s INFINITIVE.
# A prepositional phrase follows -> takes_pp: 4, 12, 13, 15-22, 27, 31.
INTRANSITIVE_FRAMES = frozenset({1, 2, 3, 4, 6, 7, 12, 13, 22, 23, 27})
TRANSITIVE_FRAMES = frozenset({5, 8, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 21, 24, 25, 30, 31})
DITRANSITIVE_FRAMES = frozenset({14, 15})
PP_FRAMES = frozenset({4, 12, 13, 15, 16, 17, 18, 19, 20, 21, 22, 27, 31})


@dataclass(frozen=True)
class Reading:
    """One way to read a surface word: part of speech, lemma, Penn tag and likelihood."""

    pos: str  # "noun" | "verb" | "adj" | "adv"
    lemma: str  # WordNet lemma, e.g. "knife", "pick", "boil"
    form: str  # Penn tag of the surface form: "NN", "NNS", "VB", "VBZ", "VBD", ...
    weight: float  # likelihood from WordNet's counts; higher = likelier


@dataclass(frozen=True)
class VerbInfo:
    """The valency of a verb lemma, from the WordNet frames of all its senses."""

    lemma: str
    frames: frozenset[int]
    intransitive: bool
    transitive: bool
    ditransitive: bool
    takes_pp: bool


def _guessed_tag(code: str, word: str) -> str:
    """The Penn tag a known irregular form most likely has, judged by its ending."""
    if code == "n":
        return "NNS"
    if code == "v":
        return "VBG" if word.endswith("ing") else "VBZ" if word.endswith("s") else "VBD"
    return ("JJ" if code == "a" else "RB") + ("S" if word.endswith("st") else "R")


def _section(pos_column: list[str], pos: str) -> range:
    """The rows of one part of speech in the (pos-sorted) data file."""
    return range(bisect_left(pos_column, pos), bisect_right(pos_column, pos))


class Lexicon:
    """WordNet lemmas with their counts and verb frames, plus lemminflect morphology."""

    def __init__(self, path: Path | None = None) -> None:
        """Load the lexicon from ``path`` (default: the packaged ``lexicon.tsv.gz``)."""
        if path is None:
            raw = files("lingua_bt.language.data").joinpath("lexicon.tsv.gz").read_bytes()
        else:
            raw = path.read_bytes()
        text = gzip.decompress(raw).decode("ascii").rstrip("\n")
        fields = text.replace("\n", "\t").split("\t")
        lemmas, pos_column = fields[0::5], fields[1::5]
        self._senses, self._tagged, self._frames = fields[2::5], fields[3::5], fields[4::5]
        self._rows: dict[str, dict[str, int]] = {}  # pos code -> lemma -> row
        self._exceptions: dict[str, dict[str, tuple[str, ...]]] = {}  # -> inflected -> lemmas
        for code in POS_NAMES:
            rows = _section(pos_column, code)
            self._rows[code] = dict(zip(lemmas[rows.start : rows.stop], rows, strict=True))
            exc: dict[str, tuple[str, ...]] = {}
            for row in _section(pos_column, f"{code}-exc"):  # inflected, pos, lemma, "", ""
                exc[lemmas[row]] = (*exc.get(lemmas[row], ()), self._senses[row])
            self._exceptions[code] = exc
        self._compounds: dict[str, dict[str, tuple[tuple[str, ...], ...]]] = {}
        self._memo: dict[str, tuple[Reading, ...]] = {}  # a session's vocabulary is small

    def _weight(self, code: str, lemma: str) -> float:
        """The weight of a lemma in a part of speech (see the module docstring)."""
        row = self._rows[code][lemma]
        return math.log1p(int(self._tagged[row])) + 0.1 * math.log1p(int(self._senses[row]))

    def _candidates(
        self, code: str, word: str, proposed: dict[str, tuple[str, ...]]
    ) -> dict[str, bool]:
        """Known lemmas ``word`` may be a form of; True marks a Morphy guess, to be verified."""
        known = self._rows[code]
        candidates = {word: False} if word in known else {}
        dictionary = [
            lemma for upos, found in proposed.items() if _UPOS.get(upos) == code for lemma in found
        ]
        for lemma in (*dictionary, *self._exceptions[code].get(word, ())):
            if lemma in known:
                candidates.setdefault(lemma, False)
        if not dictionary:
            for suffix, replacement in _DETACH[code]:
                if word.endswith(suffix) and (lemma := word[: -len(suffix)] + replacement) in known:
                    candidates.setdefault(lemma, True)
        return candidates

    def _tags(self, code: str, lemma: str, word: str, strict: bool) -> list[str]:
        """The Penn tags under which ``word`` is a form of ``lemma``."""
        if word == lemma:  # "put" VBD, "sheep" NNS; but not "pick" NNS or VBP
            tags = [_BASE_TAG[code]]
            tags += [
                tag
                for tag in _INFLECTED_TAGS[code]
                if tag != "VBP" and getInflection(lemma, tag)[:1] == (word,)
            ]
        else:
            tags = [tag for tag in _INFLECTED_TAGS[code] if word in getInflection(lemma, tag)]
        if not tags and not strict:
            tags.append(_guessed_tag(code, word))
        return tags

    def readings(self, word: str) -> tuple[Reading, ...]:
        """All open-class readings of one surface word (lower-cased), most likely first."""
        word = word.lower()
        if word not in self._memo:
            proposed = getAllLemmas(word)
            found = [
                Reading(POS_NAMES[code], lemma, tag, self._weight(code, lemma))
                for code in POS_NAMES
                for lemma, strict in self._candidates(code, word, proposed).items()
                for tag in self._tags(code, lemma, word, strict)
            ]
            found.sort(key=lambda r: (-r.weight, _POS_RANK[r.pos], r.lemma, _TAG_ORDER[r.form]))
            self._memo[word] = tuple(found)
        return self._memo[word]

    def is_word(self, word: str) -> bool:
        """True when the surface word has at least one reading."""
        return bool(self.readings(word))

    def verb(self, lemma: str) -> VerbInfo | None:
        """The frames and valency of a verb lemma, or None if WordNet has no such verb."""
        row = self._rows["v"].get(lemma.lower())
        if row is None:
            return None
        frames = frozenset(int(f) for f in self._frames[row].split(",") if f)
        return VerbInfo(
            lemma=lemma.lower(),
            frames=frames,
            intransitive=bool(frames & INTRANSITIVE_FRAMES),
            transitive=bool(frames & TRANSITIVE_FRAMES),
            ditransitive=bool(frames & DITRANSITIVE_FRAMES),
            takes_pp=bool(frames & PP_FRAMES),
        )

    def phrasal(self, verb_lemma: str, particle: str) -> bool:
        """True when "<verb> <particle>" is a WordNet verb lemma (pick up, turn on, put away)."""
        return f"{verb_lemma} {particle}".lower() in self._rows["v"]

    def compounds(self, first: str, pos: str = "noun") -> tuple[tuple[str, ...], ...]:
        """Multi-word lemmas of that pos starting with ``first``, as word tuples, longest first."""
        code = _POS_CODES[pos]
        if code not in self._compounds:
            index: dict[str, list[tuple[str, ...]]] = {}
            for lemma in self._rows[code]:
                if " " in lemma:
                    words = tuple(lemma.split(" "))
                    index.setdefault(words[0], []).append(words)
            self._compounds[code] = {
                head: tuple(sorted(entries, key=lambda w: (-len(w), w)))
                for head, entries in index.items()
            }
        return self._compounds[code].get(first.lower(), ())

    def inflect(self, lemma: str, tag: str) -> str:
        """A lemma's surface form for a Penn tag: verbs inflect the first word, others the last."""
        words = lemma.split(" ")
        head = 0 if tag.startswith("V") else len(words) - 1
        forms = getInflection(words[head], tag) if tag in _TAG_ORDER else ()
        if forms:
            words[head] = forms[0]
        return " ".join(words)

    def singular(self, noun: str) -> str:
        """The singular lemma of a noun surface form (lower-cased), or the word if unknown."""
        words = noun.lower().split()
        if not words:
            return noun
        lemmas = [r.lemma for r in self.readings(words[-1]) if r.pos == "noun"]
        if lemmas:
            words[-1] = lemmas[0]
        return " ".join(words)


@lru_cache(maxsize=1)
def default_lexicon() -> Lexicon:
    """The packaged lexicon, loaded once."""
    return Lexicon()
