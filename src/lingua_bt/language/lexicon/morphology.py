"""Regular English inflection, in both directions, for the run-time lexicon.

The lexicon's surface forms come from lemminflect, but only at generation time
(``tools/gen_lexicon.py``): loading lemminflect and numpy costs more than half a second,
too much for a command-line parse.  At run time a surface word is analysed by the
*regular* rules here, and the generated data file stores only the words where these rules
give a different answer from lemminflect's (irregular forms such as "went", "knives",
"put" as a past tense, and words the rules would wrongly analyse such as "bosses" vs the
genus "bos").  Because a rule-based analysis is accepted only when re-inflecting the
candidate lemma gives the word back (:func:`analyse` is the exact inverse of
:func:`regular_form`), the set of words the rules say anything about can be enumerated at
generation time, which is what makes the stored differences complete: for every word, rule
analysis + stored differences equals the lemminflect-based analysis.

Rules (``regular_form``), per Penn tag:

* NNS, VBZ: +es after s, x, z, ch, sh; consonant + y -> ies; otherwise +s;
* VBD, VBN: e -> +d; consonant + y -> ied; otherwise +ed;
* VBG: ie -> ying; a final silent e (not ee, oe, ye) is dropped; otherwise +ing;
* JJR/JJS, RBR/RBS: e -> +r/+st; consonant + y -> ier/iest; otherwise +er/+est;
* before -ed, -ing, -er, -est a one-syllable word ending in one vowel + one consonant
  (not w, x, y) doubles it: "stop" -> "stopped", "red" -> "redder".
"""

from __future__ import annotations

BASE_TAG = {"n": "NN", "v": "VB", "a": "JJ", "r": "RB"}
# Inflected tags per part of speech; VBP matters only where it differs from VB ("am", "are").
INFLECTED_TAGS = {
    "n": ("NNS",),
    "v": ("VBP", "VBZ", "VBD", "VBN", "VBG"),
    "a": ("JJR", "JJS"),
    "r": ("RBR", "RBS"),
}
_VOWELS = frozenset("aeiou")
_SUFFIX = {
    "NNS": "s",
    "VBZ": "s",
    "VBD": "ed",
    "VBN": "ed",
    "VBG": "ing",
    "JJR": "er",
    "RBR": "er",
    "JJS": "est",
    "RBS": "est",
}
# Endings an inflected word may have, and what to put back for a candidate lemma.
_UNDO = {
    "s": (("ies", "y"), ("es", ""), ("s", "")),
    "ed": (("ied", "y"), ("ed", ""), ("d", "")),
    "ing": (("ying", "ie"), ("ing", "e"), ("ing", "")),
    "er": (("ier", "y"), ("er", ""), ("r", "")),
    "est": (("iest", "y"), ("est", ""), ("st", "")),
}
_TAGS_OF_SUFFIX: dict[str, dict[str, tuple[str, ...]]] = {
    "n": {"s": ("NNS",)},
    "v": {"s": ("VBZ",), "ed": ("VBD", "VBN"), "ing": ("VBG",)},
    "a": {"er": ("JJR",), "est": ("JJS",)},
    "r": {"er": ("RBR",), "est": ("RBS",)},
}


def _doubles(word: str) -> bool:
    """One syllable ending in one vowel + one consonant: "stop", "red", "run" (not "fix")."""
    if len(word) < 3 or not word.isalpha():
        return False
    last, vowel, before = word[-1], word[-2], word[-3]
    groups = sum(
        1 for i, c in enumerate(word) if c in _VOWELS and (i == 0 or word[i - 1] not in _VOWELS)
    )
    return (
        last not in _VOWELS
        and last not in "wxy"
        and vowel in _VOWELS
        and before not in _VOWELS
        and groups == 1
    )


def regular_form(lemma: str, tag: str) -> str | None:
    """The regular inflection of a one-word lemma for a Penn tag (None for a base tag)."""
    suffix = _SUFFIX.get(tag)
    if suffix is None or not lemma:
        return None
    consonant_y = len(lemma) > 1 and lemma[-1] == "y" and lemma[-2] not in _VOWELS
    if suffix == "s":
        if lemma.endswith(("s", "x", "z", "ch", "sh")):
            return lemma + "es"
        return lemma[:-1] + "ies" if consonant_y else lemma + "s"
    if suffix == "ing":
        if lemma.endswith("ie"):
            return lemma[:-2] + "ying"
        if lemma.endswith("e") and not lemma.endswith(("ee", "oe", "ye")) and len(lemma) > 2:
            return lemma[:-1] + "ing"
        return lemma + lemma[-1] + "ing" if _doubles(lemma) else lemma + "ing"
    # -ed, -er, -est
    if lemma.endswith("e"):
        return lemma + suffix[1:]
    if consonant_y:
        return lemma[:-1] + "i" + suffix
    return lemma + lemma[-1] + suffix if _doubles(lemma) else lemma + suffix


def analyse(word: str, code: str) -> list[tuple[str, str]]:
    """(lemma, tag) pairs ``word`` regularly inflects, for a part of speech; lemmas unchecked.

    Exactly the inverse of :func:`regular_form`: a pair is returned only when
    ``regular_form(lemma, tag) == word``; the caller checks the lemma is in the lexicon.
    """
    out: list[tuple[str, str]] = []
    for suffix, tags in _TAGS_OF_SUFFIX[code].items():
        for ending, replacement in _UNDO[suffix]:
            if not word.endswith(ending) or len(word) <= len(ending):
                continue
            stem = word[: -len(ending)]
            for lemma in (
                {stem + replacement, stem[:-1]}
                if stem[-1:] * 2 == stem[-2:]
                else {stem + replacement}
            ):
                for tag in tags:
                    if regular_form(lemma, tag) == word and (lemma, tag) not in out:
                        out.append((lemma, tag))
    return out
