"""The words people use for the household classes: WordNet's, plus a few aliases.

``data/wordnet_names.tsv`` is generated from WordNet 3.0 by ``tools/gen_household_names.py``
(synonyms, hypernyms, and the kinds of a class named by its own noun); ``data/names.yaml`` chooses
the senses and adds the aliases WordNet cannot give, each group explained there. A class the files
do not know (another environment, ``--env PATH``) is still named by its own words and their
endings (``tv channel up button``, ``channel up button``, ``up button``, ``button``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files

import yaml

from lingua_bt.domains.household.naming import suffix_types


@dataclass(frozen=True)
class Vocabulary:
    classes: dict[str, tuple[str, ...]]  # class type -> words from WordNet and aliases
    contents: dict[str, tuple[str, ...]]  # content ("water") -> its synonyms and aliases only

    def class_names(self, words: tuple[str, ...]) -> tuple[str, ...]:
        """Every noun that names a class given by its words, most specific first."""
        own = suffix_types(words)
        found = self.classes.get("_".join(words), ())
        return tuple(dict.fromkeys([*own, *found]))

    def kind_words(self) -> frozenset[str]:
        """Every word of every name of a class or content ("left", "instant", "energy"): words
        this domain tells its kinds apart by, in any of its homes."""
        names = [*self.classes, *self.contents]
        names += [n for found in (*self.classes.values(), *self.contents.values()) for n in found]
        return frozenset(w for n in names for w in re.split(r"[\s_-]+", n) if w)

    def content_names(self, content: str) -> tuple[str, ...]:
        return tuple(dict.fromkeys([content.replace("_", " "), *self.contents.get(content, ())]))


def _split(cell: str) -> list[str]:
    return [w for w in cell.split("|") if w]


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    root = files("lingua_bt.domains.household").joinpath("data")
    generated: dict[tuple[str, str], list[str]] = {}
    for line in root.joinpath("wordnet_names.tsv").read_text("utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        name, kind, _synset, synonyms, hypernyms, hyponyms = (line.split("\t") + [""] * 6)[:6]
        if kind == "contents":  # "coffee" is a drink, but "the drinks" are the cans and bottles
            generated[(kind, name)] = _split(synonyms)
        else:
            generated[(kind, name)] = [*_split(synonyms), *_split(hypernyms), *_split(hyponyms)]
    doc = yaml.load(  # the C loader where PyYAML has it (the Python one takes 0.2 s here)
        root.joinpath("names.yaml").read_text("utf-8"),
        Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader),
    )
    tables: dict[str, dict[str, tuple[str, ...]]] = {"classes": {}, "contents": {}}
    for kind in tables:
        for name, spec in (doc.get(kind) or {}).items():
            aliases = [str(a).lower() for a in (spec or {}).get("aliases", [])]
            tables[kind][name] = tuple(dict.fromkeys([*generated.get((kind, name), []), *aliases]))
    return Vocabulary(tables["classes"], tables["contents"])
