"""The reference morphology of the lexicon generator: lemminflect + WordNet, as exact tables.

Used only by ``gen_lexicon.py`` (lemminflect and numpy load in about 0.6 s, too slow for the
run-time parser).  :class:`Reference` implements the full analysis of a surface word:

per part of speech, the candidate lemmas are the word itself, lemminflect's dictionary
(``getAllLemmas``), WordNet's exception lists ("knives" -> "knife"), and, only for words
lemminflect does not know, WordNet's Morphy suffix rules; a candidate counts only if it is
a WordNet lemma of that part of speech.  The Penn tag of the surface form is found by
comparing it with ``getInflection(lemma, tag)`` (a word equal to its lemma must be the
*preferred* form, so "pick" is not read as a plural); a dictionary or exception-list
candidate that matches no tag gets the tag its ending suggests, a Morphy candidate must
match.

The generator stores only the words where this analysis differs from the run-time regular
rules (``lingua_bt.language.lexicon.morphology``), over every word either side could say anything
about (:meth:`Reference.surface_words`), and the lemmas whose preferred inflection is not
the regular one.
"""

from __future__ import annotations

from collections.abc import Iterator

from lemminflect import Lemmatizer, getAllLemmas, getInflection

from lingua_bt.language.lexicon.morphology import BASE_TAG, INFLECTED_TAGS, analyse, regular_form

_UPOS = {"NOUN": "n", "VERB": "v", "AUX": "v", "ADJ": "a", "ADV": "r"}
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
Analysis = frozenset[tuple[str, str, str]]  # (pos code, lemma, Penn tag)


def _guessed_tag(code: str, word: str) -> str:
    """The Penn tag a known irregular form most likely has, judged by its ending."""
    if code == "n":
        return "NNS"
    if code == "v":
        return "VBG" if word.endswith("ing") else "VBZ" if word.endswith("s") else "VBD"
    return ("JJ" if code == "a" else "RB") + ("S" if word.endswith("st") else "R")


class Reference:
    """lemminflect-based analysis over the WordNet lemma sets (see the module docstring)."""

    def __init__(
        self, lemmas: dict[str, set[str]], exceptions: dict[str, dict[str, tuple[str, ...]]]
    ) -> None:
        self.lemmas = lemmas
        self.exceptions = exceptions

    def _candidates(
        self, code: str, word: str, proposed: dict[str, tuple[str, ...]]
    ) -> dict[str, bool]:
        known = self.lemmas[code]
        candidates = {word: False} if word in known else {}
        dictionary = [
            lemma for upos, found in proposed.items() if _UPOS.get(upos) == code for lemma in found
        ]
        for lemma in (*dictionary, *self.exceptions[code].get(word, ())):
            if lemma in known:
                candidates.setdefault(lemma, False)
        if not dictionary:
            for suffix, replacement in _DETACH[code]:
                if word.endswith(suffix) and (lemma := word[: -len(suffix)] + replacement) in known:
                    candidates.setdefault(lemma, True)
        return candidates

    @staticmethod
    def _tags(code: str, lemma: str, word: str, strict: bool) -> list[str]:
        if word == lemma:  # "put" VBD, "sheep" NNS; but not "pick" NNS or VBP
            tags = [BASE_TAG[code]]
            tags += [
                tag
                for tag in INFLECTED_TAGS[code]
                if tag != "VBP" and getInflection(lemma, tag)[:1] == (word,)
            ]
        else:
            tags = [tag for tag in INFLECTED_TAGS[code] if word in getInflection(lemma, tag)]
        if not tags and not strict:
            tags.append(_guessed_tag(code, word))
        return tags

    def readings(self, word: str) -> Analysis:
        """The exact analysis of a lower-case surface word."""
        proposed = getAllLemmas(word)
        return frozenset(
            (code, lemma, tag)
            for code in BASE_TAG
            for lemma, strict in self._candidates(code, word, proposed).items()
            for tag in self._tags(code, lemma, word, strict)
        )

    def regular_readings(self, word: str) -> Analysis:
        """What the run-time rules say without stored differences (mirrors Lexicon.readings)."""
        out = set()
        for code, known in self.lemmas.items():
            if word in known:
                out.add((code, word, BASE_TAG[code]))
            out.update((code, lemma, tag) for lemma, tag in analyse(word, code) if lemma in known)
        return frozenset(out)

    def _single_word_lemmas(self) -> Iterator[tuple[str, str]]:
        for code, known in sorted(self.lemmas.items()):
            for lemma in sorted(known):
                if " " not in lemma:
                    yield code, lemma

    def surface_words(self) -> set[str]:
        """Every word either analysis can give a reading (outside it both give none)."""
        words: set[str] = set()
        lemmatizer = Lemmatizer()
        words.update(w.lower() for w in lemmatizer._getLemmaDict())
        words.update(w.lower() for w in lemmatizer._getOverridesDict())
        for exc in self.exceptions.values():
            words.update(exc)
        for code, lemma in self._single_word_lemmas():
            words.add(lemma)
            for tag in INFLECTED_TAGS[code]:
                words.update(getInflection(lemma, tag))
                form = regular_form(lemma, tag)
                if form is not None:
                    words.add(form)
        # the data file is ASCII: a non-ASCII spelling lemminflect knows ("naïve") gets no reading
        return {w for w in words if w and w.isascii() and " " not in w and "\t" not in w}

    def irregular_inflections(self) -> Iterator[tuple[str, str, str]]:
        """(code, lemma, "TAG=form|...") where lemminflect's preferred form is not regular."""
        for code, lemma in self._single_word_lemmas():
            cells = []
            for tag in INFLECTED_TAGS[code]:
                forms = getInflection(lemma, tag)
                preferred = forms[0] if forms else lemma
                regular = lemma if tag == "VBP" else regular_form(lemma, tag)
                if preferred != regular:
                    cells.append(f"{tag}={preferred}")
            if cells:
                yield code, lemma, "|".join(cells)
