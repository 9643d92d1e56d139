"""Multi-word nouns: when a WordNet compound spelled over several tokens is one noun.

"living room", "garbage can", "ice cream" are nouns of their own. A compound whose first word
is an adjective or participle before it is a noun ("hot water", "boiled egg", "cold water") is
usually the literal description, adjective + head, which docs/notation.md writes as the head
alone; WordNet lists such phrases mostly for an idiomatic sense ("hot water": trouble). The
exception is a compound WordNet knows as a word of its own (``lexicalised``): several senses,
as "hot dog" (a sausage, a sandwich, a show-off), whose meaning is not the head's.
"""

from __future__ import annotations

from typing import Any

from lingua_bt.language.lexicon.wordnet import Lexicon


def noun_compound(
    i: int,
    words: list[str],
    lexicon: Lexicon,
    lexicalised_senses: int,
    properties: frozenset[str] = frozenset(),
) -> tuple[int, str, str] | None:
    """The WordNet noun compound starting at token ``i``: (tokens, lemma, Penn tag), or None.

    A compound whose first word is a property the robot can see or feel (``properties``:
    colours, temperatures, sizes, states: "hot water", "green tea") or a participle ("boiled
    egg") is the literal description unless lexicalised; so is an amount ("a cup of tea": the
    amount words are among ``properties`` too): with at least ``lexicalised_senses``
    senses of its own (see ``lexicalised``). Another adjective makes a kind of thing of its own:
    "remote control", "soft drink", "electric blanket" stay whole."""
    for parts in lexicon.compounds(words[i], "noun"):
        k = len(parts)
        if k < 2 or k > 3 or i + k > len(words):
            continue
        span = words[i : i + k]
        if list(parts[:-1]) != span[:-1]:
            continue
        last = span[-1]
        if last != parts[-1] and lexicon.singular(last) != parts[-1]:
            continue
        lemma = " ".join(parts)
        if parts[0] in properties and "of" in parts:
            continue  # "a cup of tea": an amount of tea (an amount word is listed with them)
        modified = any(
            _modifier_first(lexicon.readings(w)) and (w in properties or _participle(w, lexicon))
            for w in span[:-1]
        )
        if modified and not lexicalised(lexicon.counts(lemma), lexicalised_senses):
            # "hot water", "boiled egg": an adjective or participle modifying a noun, not a
            # noun-noun compound (docs/notation.md writes only the head noun) -- unless WordNet
            # knows the whole as a word of its own: "hot dog" (a sausage, a sandwich, a show-off)
            continue
        return (k, lemma, "NNS" if last != parts[-1] else "NN")
    return None


def _participle(word: str, lexicon: Lexicon) -> bool:
    """Whether ``word`` can be a participle ("boiled", "fried", "living")."""
    return any(r.form in ("VBN", "VBD", "VBG") for r in lexicon.readings(word))


def _modifier_first(readings: tuple[Any, ...]) -> bool:
    """Whether a word is an adjective (or participle) before it is a noun: "hot", "cold"."""
    nouns = [r.weight for r in readings if r.pos == "noun"]
    others = [r.weight for r in readings if r.pos in ("adj", "verb") and r.form != "VB"]
    return not nouns or (bool(others) and max(others) > max(nouns))


def lexicalised(counts: tuple[int, int], min_senses: int) -> bool:
    """Whether an adjective + noun compound is a word of its own, not a literal description.

    WordNet lists many adjective + noun phrases with a single, idiomatic sense ("hot water":
    trouble, "cold water": disparagement) that an instruction does not mean; the literal
    phrase then is adjective + head. A compound with several senses of its own ("hot dog": 3,
    "sweet potato": 3) is lexicalised: its meaning is not the head's ("dog"). Concordance
    counts do not decide: "fried egg" was tagged once and is still an egg that was fried.
    """
    senses, _tagged = counts
    return senses >= min_senses


def compound_over_rare_verb(
    i: int,
    words: list[str],
    lexicon: Lexicon,
    rare_verb_weight: float,
    lexicalised_senses: int,
    properties: frozenset[str] = frozenset(),
) -> bool:
    """Whether token ``i`` starts a noun compound rather than a clause with a rare verb.

    "serve the lemonade and ginger ale": "ginger" has a verb sense (to spice, to liven
    up) but WordNet's concordance barely attests it, while "ginger ale" is a noun of its own;
    after "and" the compound continues the list of objects. A verb attested in use keeps its
    clause ("put the pot down and water plants", "take the soap and hand cream"): the rule
    needs both the compound and a verb reading too rare to outweigh it: one weighing less than
    ``rare_verb_weight`` (log(1 + tagged): tagged less than about twice).
    """
    if i >= len(words) or noun_compound(i, words, lexicon, lexicalised_senses, properties) is None:
        return False
    readings = lexicon.readings(words[i])
    verbs = [r.weight for r in readings if r.pos == "verb"]
    nouns = [r.weight for r in readings if r.pos == "noun"]
    return bool(nouns) and (not verbs or max(verbs) < min(rare_verb_weight, max(nouns)))
