"""The open-class lexicon: nouns, verbs, adjectives and adverbs from WordNet 3.0.

The data file ``data/lexicon.bin`` is generated once by ``tools/gen_lexicon.py``; nothing
here touches WordNet, NLTK, lemminflect or the network.  It holds columns
(``datafile.py``), per part of speech: the lemmas with their sense and concordance counts
(and the frames of verbs), the lemmas' irregular inflections ("go" ``VBD=went``, "sheep"
``NNS=sheep``), the compound index (every multi-word lemma by its first word, longest
first); and the surface words whose readings the regular rules get wrong, with their exact
readings ``code/lemma/tag|...`` (empty: the word has none).

Morphology without lemminflect at run time.  A surface word is analysed, per part of
speech, as the word itself when it is a lemma (its base tag) plus every lemma whose
*regular* inflection (``morphology.py``: +s/+es/ies, +ed, +ing, +er/+est, e-dropping,
one-syllable consonant doubling) is the word.  The generator computed the reference
analysis with lemminflect and WordNet's exception lists (``tools/gen_morphology.py``) for
every word either analysis can say anything about, and stored the words where they
differ, so rule analysis + stored differences equals the reference for every word, at a
fraction of the size (about 23,000 words of some 300,000 forms) and with no model to
load.  ``inflect`` likewise uses the stored irregular forms, else the regular rule; only
a lemma WordNet does not have falls back to lemminflect, imported on first use.

Loading is built for speed (``lingua parse`` pays it on every run; about 2 ms): the file is
read once, the counts are ``array`` copies, and a column of strings is split into Python
strings a block at a time, when a look-up first needs that block (``datafile.py``), so a
command-line parse makes strings of a few thousand lemmas, not 150,000.  Lemmas are found
by bisection in the sorted columns; nothing is parsed, sorted or indexed at load time (the
compound index is precomputed), and the stored readings stay strings until a word is
looked up.

Weight of a reading: ``log(1 + tagged) + 0.1 * log(1 + senses)`` for its lemma and
part of speech, where ``tagged`` is how often the lemma's senses were tagged in
WordNet's semantic concordances (``cntlist.rev``) and ``senses`` its sense count, so
corpus frequency dominates and the sense count breaks ties.  Inflected forms keep
their lemma's weight, so weights compare across parts of speech for one word.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from pathlib import Path

from lingua_bt.language.lexicon.datafile import Columns
from lingua_bt.language.lexicon.morphology import BASE_TAG, INFLECTED_TAGS, analyse, regular_form

POS_NAMES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
READINGS_CACHED = 16384  # surface words whose readings a lexicon keeps
COMPOUNDS_CACHED = 4096  # first words whose compounds a lexicon keeps as tuples
_POS_CODES = {name: code for code, name in POS_NAMES.items()}
_POS_RANK = {name: rank for rank, name in enumerate(POS_NAMES.values())}
_ALL_TAGS = [tag for code, base in BASE_TAG.items() for tag in (base, *INFLECTED_TAGS[code])]
_TAG_ORDER = {tag: i for i, tag in enumerate(_ALL_TAGS)}
_TAG_POS = {"N": "n", "V": "v", "J": "a", "R": "r"}  # first letter of a Penn tag -> pos code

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
# Of the intransitive frames, those whose subject is a person: what an agent (the robot told
# "sit", "wait", "play with the dog") does with no object. "Something ----s" (1, "the goods
# distribute") or "Somebody ----s Adjective" (7, "she tested positive") is no imperative without
# an object.
AGENT_INTRANSITIVE_FRAMES = frozenset({2, 13, 22, 27})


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
    agent_intransitive: bool  # an imperative of it may have no object (AGENT_INTRANSITIVE_FRAMES)
    ditransitive: bool
    takes_pp: bool


class Lexicon:
    """WordNet lemmas with their counts, verb frames and morphology (see the module docstring)."""

    def __init__(self, path: Path | None = None) -> None:
        """Load the lexicon from ``path`` (default: the packaged ``lexicon.bin``)."""
        if path is None:
            raw = files("lingua_bt.language.data").joinpath("lexicon.bin").read_bytes()
        else:
            raw = path.read_bytes()
        columns = Columns(raw)
        # per pos code: the lemmas, and by row their counts (and the frames of verbs)
        self._lemmas = {code: columns.sorted_text(f"{code}.lemmas") for code in POS_NAMES}
        self._senses = {code: columns.ints(f"{code}.senses") for code in POS_NAMES}
        self._tagged = {code: columns.ints(f"{code}.tagged") for code in POS_NAMES}
        self._frames = columns.text("v.frames")  # "frame,frame,..."
        # per pos code: lemmas whose preferred inflections are irregular -> "TAG=form|..."
        self._irregular = {
            code: (
                columns.sorted_text(f"{code}.irregular_lemmas"),
                columns.text(f"{code}.irregular_forms"),
            )
            for code in POS_NAMES
        }
        # surface words whose readings the regular rules would get wrong -> the exact readings
        self._forms = columns.sorted_text("forms.words"), columns.text("forms.readings")
        # the compound index per pos code: first words; where each one's group ends; the rows
        # in ``_lemmas`` of the compounds of each group, in order
        self._compound_index = {
            code: (
                columns.sorted_text(f"{code}.compound_heads"),
                columns.ints(f"{code}.compound_ends"),
                columns.ints(f"{code}.compound_rows"),
            )
            for code in POS_NAMES
        }
        # bounded, per lexicon: a long session meets many words, each looked up often
        self._readings = lru_cache(maxsize=READINGS_CACHED)(self._analysed_readings)
        self._compounds = lru_cache(maxsize=COMPOUNDS_CACHED)(self._compounds_of)

    def _weight(self, code: str, lemma: str) -> float:
        """The weight of a lemma in a part of speech (see the module docstring)."""
        row = self._lemmas[code].row(lemma)
        if row is None:
            raise KeyError(f"{lemma!r} is not a lemma of part of speech {code!r}")
        return math.log1p(self._tagged[code][row]) + 0.1 * math.log1p(self._senses[code][row])

    def counts(self, lemma: str, pos: str = "noun") -> tuple[int, int]:
        """(senses, tagged) of a lemma in a part of speech; (0, 0) when WordNet lacks it."""
        code = _POS_CODES[pos]
        row = self._lemmas[code].row(lemma)
        if row is None:
            return (0, 0)
        return (self._senses[code][row], self._tagged[code][row])

    def _analysis(self, word: str) -> list[tuple[str, str, str]]:
        """(pos code, lemma, Penn tag) triples of a surface word: stored, else regular rules."""
        words, readings = self._forms
        stored = words.row(word)
        if stored is not None:
            cells = readings[stored].split("|")
            return [tuple(cell.split("/")) for cell in cells if cell]  # type: ignore[misc]
        out = []
        for code, known in self._lemmas.items():
            if word in known:
                out.append((code, word, BASE_TAG[code]))
            out.extend((code, lemma, tag) for lemma, tag in analyse(word, code) if lemma in known)
        return out

    def readings(self, word: str) -> tuple[Reading, ...]:
        """All open-class readings of one surface word (lower-cased), most likely first."""
        return self._readings(word.lower())

    def _analysed_readings(self, word: str) -> tuple[Reading, ...]:
        found = [
            Reading(POS_NAMES[code], lemma, tag, self._weight(code, lemma))
            for code, lemma, tag in self._analysis(word)
        ]
        found.sort(key=lambda r: (-r.weight, _POS_RANK[r.pos], r.lemma, _TAG_ORDER[r.form]))
        return tuple(found)

    def is_word(self, word: str) -> bool:
        """True when the surface word has at least one reading."""
        return bool(self.readings(word))

    def verb(self, lemma: str) -> VerbInfo | None:
        """The frames and valency of a verb lemma, or None if WordNet has no such verb."""
        row = self._lemmas["v"].row(lemma.lower())
        if row is None:
            return None
        frames = frozenset(int(f) for f in self._frames[row].split(",") if f)
        return VerbInfo(
            lemma=lemma.lower(),
            frames=frames,
            intransitive=bool(frames & INTRANSITIVE_FRAMES),
            transitive=bool(frames & TRANSITIVE_FRAMES),
            agent_intransitive=bool(frames & AGENT_INTRANSITIVE_FRAMES),
            ditransitive=bool(frames & DITRANSITIVE_FRAMES),
            takes_pp=bool(frames & PP_FRAMES),
        )

    def phrasal(self, verb_lemma: str, particle: str) -> bool:
        """True when "<verb> <particle>" is a WordNet verb lemma (pick up, turn on, put away)."""
        return f"{verb_lemma} {particle}".lower() in self._lemmas["v"]

    def compounds(self, first: str, pos: str = "noun") -> tuple[tuple[str, ...], ...]:
        """Multi-word lemmas of that pos starting with ``first``, as word tuples, longest first."""
        return self._compounds(_POS_CODES[pos], first.lower())

    def _compounds_of(self, code: str, first: str) -> tuple[tuple[str, ...], ...]:
        """One group of the precomputed compound index (already in order)."""
        heads, ends, rows = self._compound_index[code]
        group = heads.row(first)
        if group is None:
            return ()
        lemmas = self._lemmas[code]
        start = ends[group - 1] if group else 0
        return tuple(tuple(lemmas[row].split(" ")) for row in rows[start : ends[group]])

    def inflect(self, lemma: str, tag: str) -> str:
        """A lemma's surface form for a Penn tag: verbs inflect the first word, others the last."""
        words = lemma.split(" ")
        head = 0 if tag.startswith("V") else len(words) - 1
        if tag in _TAG_ORDER:
            words[head] = self._inflect_word(words[head].lower(), tag)
        return " ".join(words)

    def _inflect_word(self, word: str, tag: str) -> str:
        code = _TAG_POS[tag[0]]
        if tag == BASE_TAG[code]:
            return word
        if word in self._lemmas[code]:
            lemmas, forms = self._irregular[code]
            row = lemmas.row(word)
            for cell in forms[row].split("|") if row is not None else ():
                if cell.startswith(tag + "="):
                    return cell[len(tag) + 1 :]
            return word if tag == "VBP" else regular_form(word, tag) or word
        # not a WordNet lemma of that part of speech ("xbox"): lemminflect's rules, loaded now
        from lemminflect import getInflection

        forms = getInflection(word, tag)
        return forms[0] if forms else word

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
