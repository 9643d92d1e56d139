"""Noun senses from WordNet 3.0: which synsets a noun has, and what each is a kind of.

The data file ``data/noun_senses.tsv.gz`` is generated once by ``tools/gen_noun_senses.py``
(nothing here reads WordNet). It answers the questions a domain asks when it names its things as
people say them: do two words share a sense ("yoghurt", "yogurt"), is one a kind of the other and
how far up ("latte" is a "coffee" one step up), and in which of WordNet's lexicographer files a
sense lies (13 is ``noun.food``, 6 ``noun.artifact``), so a café can keep to the senses that are
things one serves.

Loading takes about a tenth of a second (four string splits) and is done only by what needs it
(the café domain); ``default_senses`` keeps one loaded copy.
"""

from __future__ import annotations

import gzip
from collections.abc import Iterable
from functools import lru_cache
from importlib.resources import files

# WordNet's lexicographer files of nouns (lexnames(5WN)) that name things one can hand over.
LEXFILES = {
    "artifact": 6,
    "food": 13,
    "object": 17,
    "plant": 20,
    "substance": 27,
}


class NounSenses:
    """Lemma -> synsets, synset -> lexicographer file and hypernyms."""

    def __init__(self, text: str) -> None:
        # Four splits (see the generator); a field is turned into numbers only when asked about.
        lexfiles, hypernyms, lemmas, senses = text.split("\n")[:4]
        self._lexfiles = lexfiles.split("\t")
        self._hypernyms = hypernyms.split("\t")
        self._senses = dict(zip(lemmas.split("\t"), senses.split("\t"), strict=True))

    def _row(self, synset: int) -> tuple[int, tuple[int, ...]]:
        hypernyms = self._hypernyms[synset]
        return int(self._lexfiles[synset]), tuple(int(h) for h in hypernyms.split(",") if h)

    def synsets(self, lemma: str, lexfiles: Iterable[int] | None = None) -> tuple[int, ...]:
        """The senses of a noun lemma, most frequent first (only those in ``lexfiles``)."""
        raw = self._senses.get(lemma)
        found = tuple(int(s) for s in raw.split(",")) if raw else ()
        if lexfiles is None:
            return found
        keep = set(lexfiles)
        return tuple(s for s in found if self.lexfile(s) in keep)

    def lexfile(self, synset: int) -> int:
        return self._row(synset)[0]

    def ancestors(self, synset: int, depth: int) -> dict[int, int]:
        """The synset and its hypernyms up to ``depth`` steps, each with its distance."""
        found = {synset: 0}
        frontier = [synset]
        for step in range(1, depth + 1):
            frontier = [h for s in frontier for h in self._row(s)[1] if h not in found]
            for h in frontier:
                found.setdefault(h, step)
        return found

    def distance(
        self, lemma: str, ancestor: str, depth: int, lexfiles: Iterable[int]
    ) -> int | None:
        """How many steps up from a sense of ``lemma`` a sense of ``ancestor`` is (0: a shared
        sense, a synonym), or None when it is not within ``depth``."""
        targets = set(self.synsets(ancestor, lexfiles))
        best: int | None = None
        for synset in self.synsets(lemma, lexfiles):
            for other, steps in self.ancestors(synset, depth).items():
                if other in targets and (best is None or steps < best):
                    best = steps
        return best

    def __contains__(self, lemma: str) -> bool:
        return lemma in self._senses


@lru_cache(maxsize=1)
def default_senses() -> NounSenses:
    raw = files("lingua_bt.language.data").joinpath("noun_senses.tsv.gz").read_bytes()
    return NounSenses(gzip.decompress(raw).decode("utf-8"))
