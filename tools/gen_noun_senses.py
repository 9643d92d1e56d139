"""Generate ``lingua_bt/language/data/noun_senses.tsv.gz`` from the WordNet 3.0 database.

The lexicon (``gen_lexicon.py``) knows which words are nouns; this file adds what a noun *means*,
as WordNet orders it: which synsets (senses) each noun lemma has, the lexicographer file of each
synset (``noun.food``, ``noun.artifact``...), and each synset's hypernyms ("latte" is a kind of
"coffee"; "yoghurt" and "yogurt" share a synset). A domain uses it to name its things as people
say them (``lingua_bt.language.lexicon.senses``). Developer tool, run once; nothing at run time
reads WordNet. It parses ``data.noun`` directly (format: ``man 5 wndb``).

Output: gzip-compressed, four lines of tab-separated fields, so that loading is four splits::

    lexfile of synset 0, of synset 1, ...                (synsets numbered in data.noun's order)
    hypernyms of synset 0 (comma-separated), of synset 1, ...
    lemma, lemma, ...                                     (sorted)
    senses of each lemma (comma-separated synset numbers, most frequent first, WordNet's order)

Synset numbers are positions in the first two lines, so no WordNet offset is stored. Hypernyms
are the ``@`` (hypernym) and ``@i`` (instance hypernym) pointers. Lemmas are written as the
lexicon writes them (spaces, lower case), skipped like there when they have other characters or
more than four words. gzip's timestamp is fixed at 0, so regenerating gives identical bytes.

Usage: ``python tools/gen_noun_senses.py [--wordnet DIR] [--out DIR]``
"""

from __future__ import annotations

import argparse
import gzip
import re
from pathlib import Path

MAX_WORDS = 4
LEMMA_RE = re.compile(r"[a-z0-9 .'-]+")
DEFAULT_OUT = Path(__file__).resolve().parent.parent / "src" / "lingua_bt" / "language" / "data"


def normalise(word: str) -> str | None:
    """WordNet spelling (``soft_drink``, ``Saratoga_chip``) to lexicon spelling, or None."""
    word = re.sub(r"\([a-z]+\)$", "", word).replace("_", " ").lower()
    if not LEMMA_RE.fullmatch(word) or len(word.split()) > MAX_WORDS:
        return None
    return word


def read_synsets(data_noun: Path) -> tuple[dict[str, int], list[tuple[int, list[str], list[str]]]]:
    """Offsets to row numbers, and per row: lexicographer file, words, hypernym offsets."""
    rows: list[tuple[int, list[str], list[str]]] = []
    index: dict[str, int] = {}
    for line in data_noun.read_text(encoding="latin-1").splitlines():
        if line.startswith(" "):  # the licence header
            continue
        fields = line.split(" | ")[0].split()
        offset, lexfile, count = fields[0], int(fields[1]), int(fields[3], 16)
        words = [fields[4 + 2 * i] for i in range(count)]
        rest = fields[4 + 2 * count :]
        pointers = int(rest[0])
        hypernyms = [
            rest[1 + 4 * i + 1]
            for i in range(pointers)
            if rest[1 + 4 * i] in ("@", "@i") and rest[1 + 4 * i + 2] == "n"
        ]
        index[offset] = len(rows)
        rows.append((lexfile, words, hypernyms))
    return index, rows


def read_senses(index_noun: Path, synset_row: dict[str, int]) -> dict[str, list[int]]:
    """Each lemma's synsets in WordNet's order (most frequent sense first)."""
    senses: dict[str, list[int]] = {}
    for line in index_noun.read_text(encoding="latin-1").splitlines():
        if line.startswith(" "):
            continue
        fields = line.split()
        lemma = normalise(fields[0])
        if lemma is None:
            continue
        count, pointers = int(fields[2]), int(fields[3])
        offsets = fields[6 + pointers : 6 + pointers + count]
        senses.setdefault(lemma, []).extend(synset_row[o] for o in offsets)
    return senses


def build(wordnet: Path) -> bytes:
    synset_row, rows = read_synsets(wordnet / "data.noun")
    senses = read_senses(wordnet / "index.noun", synset_row)
    lemmas = sorted(senses)
    lines = [
        "\t".join(str(lexfile) for lexfile, _, _ in rows),
        "\t".join(",".join(str(synset_row[h]) for h in hypernyms) for _, _, hypernyms in rows),
        "\t".join(lemmas),
        "\t".join(",".join(map(str, senses[lemma])) for lemma in lemmas),
    ]
    text = ("\n".join(lines) + "\n").encode("utf-8")
    return gzip.compress(text, compresslevel=9, mtime=0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wordnet", type=Path, default=Path("/usr/share/wordnet"))
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args()
    data = build(args.wordnet)
    out = args.out / "noun_senses.tsv.gz"
    out.write_bytes(data)
    print(f"wrote {out} ({len(data)} bytes)")


if __name__ == "__main__":
    main()
