"""Generate ``lingua_bt/domains/household/data/wordnet_names.tsv`` from the WordNet 3.0 database.

A developer tool, run when ``data/names.yaml`` changes; nothing at run time reads WordNet. For each
class of ``names.yaml`` (and each content), it takes a WordNet noun — the class's own words
(``coffee table``) or the ``wordnet:`` noun given there — and one sense of it: sense number
``sense:`` if given, else the first (most frequent) sense filed under the ``lexfile:`` wanted
(default: artifact, food, substance). It writes the sense's synonyms, its hypernyms up to
``hypernym_depth`` levels (except those listed as ``too_general``) with their synonyms, and, for an
artifact named by its own noun, its direct hyponyms (a freezer is a kind of fridge; a snack table,
named "table" in WordNet, gets none of the table's kinds), one tab-separated line per class::

    class  kind  synset  synonyms  hypernyms  hyponyms

with words separated by ``|``, multi-word lemmas with spaces. Same WordNet, same bytes.

Usage: ``python tools/gen_household_names.py [--wordnet DIR] [--out FILE]``
"""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent.parent / "src" / "lingua_bt" / "domains" / "household"
LEXFILES = {"artifact": "06", "food": "13", "substance": "27", "plant": "20", "object": "17"}
DEFAULT_ORDER = ("artifact", "food", "substance")


class WordNet:
    def __init__(self, directory: Path) -> None:
        self.index: dict[str, list[str]] = {}
        for line in (directory / "index.noun").read_text(encoding="latin-1").splitlines():
            if line.startswith(" "):
                continue
            fields = line.split()
            n_synsets = int(fields[2])
            self.index[fields[0]] = fields[-n_synsets:]
        self.synsets: dict[str, tuple[str, list[str], list[tuple[str, str]]]] = {}
        for line in (directory / "data.noun").read_text(encoding="latin-1").splitlines():
            if line.startswith(" "):
                continue
            head = line.split("|", 1)[0].split()
            offset, lexfile, w_cnt = head[0], head[1], int(head[3], 16)
            words = [head[4 + 2 * i] for i in range(w_cnt)]
            at = 4 + 2 * w_cnt
            p_cnt = int(head[at])
            pointers = []
            for i in range(p_cnt):
                symbol, target, pos = head[at + 1 + 4 * i : at + 4 + 4 * i]
                if pos == "n":
                    pointers.append((symbol, target))
            self.synsets[offset] = (lexfile, words, pointers)

    def sense(self, noun: str, wanted: tuple[str, ...], number: int | None = None) -> str | None:
        offsets = self.index.get(noun.replace(" ", "_").lower(), [])
        if number is not None:
            return offsets[number - 1] if 0 < number <= len(offsets) else None
        for lexname in wanted:
            for offset in offsets:
                if self.synsets[offset][0] == LEXFILES[lexname]:
                    return offset
        return offsets[0] if offsets else None

    def words(self, offset: str) -> list[str]:
        return [_clean(w) for w in self.synsets[offset][1]]

    def related(self, offset: str, symbols: tuple[str, ...]) -> list[str]:
        return [t for s, t in self.synsets[offset][2] if s in symbols]


def _clean(word: str) -> str:
    word = word.split("(")[0]  # adjective markers such as "(p)"
    return word.replace("_", " ").lower()


def entry(wn: WordNet, name: str, spec: dict, depth: int, too_general: set[str]) -> list[str]:
    noun = spec.get("wordnet") or name.replace("_", " ")
    wanted = (spec["lexfile"],) if spec.get("lexfile") else DEFAULT_ORDER
    offset = wn.sense(noun, wanted, spec.get("sense"))
    if offset is None:
        return ["", "", "", ""]
    synonyms = wn.words(offset)
    hypernyms: list[str] = []
    frontier = [offset]
    for _ in range(depth):
        frontier = [h for o in frontier for h in wn.related(o, ("@", "@i"))]
        for h in frontier:
            for w in wn.words(h):
                # a "snack food" is a food, a "soft drink" a drink: the head of a compound too
                for word in (w, w.split()[-1]) if " " in w else (w,):
                    if word not in too_general:
                        hypernyms.append(word)
    # a class named by a more general noun (a snack table is a "table") keeps none of its kinds
    own = "wordnet" not in spec and wn.synsets[offset][0] == LEXFILES["artifact"]
    hyponyms = [w for h in wn.related(offset, ("~", "~i")) for w in wn.words(h)] if own else []
    key = f"{wn.words(offset)[0].replace(' ', '_')}.{offset}"

    def join(items: list[str]) -> str:
        return "|".join(dict.fromkeys(items))

    return [key, join(synonyms), join(hypernyms), join(hyponyms)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wordnet", type=Path, default=Path("/usr/share/wordnet"))
    ap.add_argument("--out", type=Path, default=HERE / "data" / "wordnet_names.tsv")
    args = ap.parse_args()
    wn = WordNet(args.wordnet)
    doc = yaml.safe_load((HERE / "data" / "names.yaml").read_text(encoding="utf-8"))
    depth = int(doc.get("hypernym_depth", 2))
    too_general = {w.lower() for w in doc.get("too_general", [])}
    lines = ["# generated by tools/gen_household_names.py from WordNet 3.0: do not edit"]
    for kind in ("classes", "contents"):
        for name, spec in sorted((doc.get(kind) or {}).items()):
            fields = entry(wn, name, spec or {}, depth, too_general)
            lines.append("\t".join([name, kind, *fields]))
    args.out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {args.out} ({len(lines) - 1} entries)")


if __name__ == "__main__":
    main()
