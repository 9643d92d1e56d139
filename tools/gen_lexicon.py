"""Generate ``lingua_bt/language/data/lexicon.tsv.gz`` from the WordNet 3.0 database.

This is a developer tool, run once when the lexicon is (re)built; nothing at run time
reads WordNet.  It parses the WordNet database files directly (format: ``man 5 wndb``):

* ``index.{noun,verb,adj,adv}`` give the lemmas of each part of speech and their
  number of senses (``synset_cnt``);
* ``cntlist.rev`` gives, per sense key, how often that sense was tagged in WordNet's
  semantic concordances; summed per lemma and part of speech this is the ``tagged``
  column, the corpus frequency used to rank a word's parts of speech.  (The index's
  ``tagsense_cnt`` only counts *how many senses* were tagged at all: it ties noun and
  adjective "red" at 3 and 3, where the concordance counts are 17 and 69.)
* ``data.verb`` gives the generic verb frames of every synset, as
  ``f_cnt + f_num w_num ...`` after the pointers (``w_num`` 00 = every word of the
  synset, otherwise only the word with that hexadecimal number);
* ``{noun,verb,adj,adv}.exc`` list irregular inflections ("knives knife").

Output: one gzip-compressed, tab-separated line per (lemma, part of speech)::

    lemma  pos  senses  tagged  frames

with ``pos`` one of ``n v a r`` (adjective satellites folded into ``a``), multi-word
lemmas written with spaces, and ``frames`` the sorted comma-separated verb frame
numbers (empty except for verbs).  Irregular forms follow the same five columns::

    inflected  n-exc|v-exc|a-exc|r-exc  lemma  (empty)  (empty)

kept only when the base form is itself a lemma of the lexicon.  Lemmas with
characters outside ``a-z 0-9 space - ' .`` or with more than four words are skipped.
The lines are sorted by ``pos`` column first, then lemma, so each section is contiguous
(the run-time loader relies on this), and gzip's timestamp is fixed at 0, so
regenerating from the same WordNet gives identical bytes.  WordNet's licence is copied
next to the data.

Usage: ``python tools/gen_lexicon.py [--wordnet DIR] [--licence FILE] [--out DIR]``
"""

from __future__ import annotations

import argparse
import gzip
import re
from collections import defaultdict
from pathlib import Path

POS_FILES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
SS_TYPES = {"1": "n", "2": "v", "3": "a", "4": "r", "5": "a"}  # sense-key ss_type, 5 = satellite
MAX_WORDS = 4
LEMMA_RE = re.compile(r"[a-z0-9 .'-]+")
LICENCE_HEADER = (
    "The lingua_bt lexicon (lexicon.tsv.gz) is derived from WordNet 3.0, "
    "Princeton University, under the following licence.\n\n"
)
DEFAULT_OUT = Path(__file__).resolve().parent.parent / "src" / "lingua_bt" / "language" / "data"

Row = tuple[str, str, str, str, str]


def normalise(word: str) -> str | None:
    """WordNet spelling (``coffee_table``) to lexicon spelling, or None if it is skipped."""
    lemma = word.lower().replace("_", " ")
    if not LEMMA_RE.fullmatch(lemma) or len(lemma.split()) > MAX_WORDS:
        return None
    return lemma


def database_lines(path: Path) -> list[str]:
    """The lines of a WordNet database file, without the licence header (lines starting '  ')."""
    text = path.read_text(encoding="ascii")
    return [line for line in text.splitlines() if line and not line.startswith("  ")]


def read_index(path: Path) -> dict[str, int]:
    """Map each lemma of an index file to its number of senses."""
    senses: dict[str, int] = {}
    for line in database_lines(path):
        fields = line.split(" ", 3)
        lemma = normalise(fields[0])
        if lemma is not None:
            senses[lemma] = int(fields[2])
    return senses


def read_tag_counts(path: Path) -> dict[tuple[str, str], int]:
    """Map (lemma, pos) to the summed concordance tag counts of its senses (cntlist.rev)."""
    counts: dict[tuple[str, str], int] = defaultdict(int)
    for line in path.read_text(encoding="ascii").splitlines():
        sense_key, _sense_number, tag_cnt = line.split()
        word, lex_sense = sense_key.split("%")
        lemma = normalise(word)
        if lemma is not None:
            counts[lemma, SS_TYPES[lex_sense[0]]] += int(tag_cnt)
    return counts


def read_verb_frames(path: Path) -> dict[str, set[int]]:
    """Map each verb lemma to the generic frame numbers seen over all its synsets."""
    frames: dict[str, set[int]] = defaultdict(set)
    for line in database_lines(path):
        fields = line.split(" | ", 1)[0].split()
        w_cnt = int(fields[3], 16)
        words = [normalise(fields[4 + 2 * i]) for i in range(w_cnt)]
        at = 4 + 2 * w_cnt
        p_cnt = int(fields[at])
        at += 1 + 4 * p_cnt  # each pointer: symbol, offset, pos, source/target
        f_cnt = int(fields[at])
        for i in range(f_cnt):
            plus, f_num, w_num = fields[at + 1 + 3 * i : at + 4 + 3 * i]
            if plus != "+":
                raise ValueError(f"{path}: bad verb frame list in {line[:40]!r}")
            word_no = int(w_num, 16)
            for word in words if word_no == 0 else [words[word_no - 1]]:
                if word is not None:
                    frames[word].add(int(f_num))
    return frames


def read_exceptions(path: Path, lemmas: dict[str, int], pos: str) -> list[Row]:
    """Rows for the irregular forms of an exception file whose base form is a known lemma."""
    rows: list[Row] = []
    for line in path.read_text(encoding="ascii").splitlines():
        inflected, *bases = (normalise(word) for word in line.split())
        if inflected is None:
            continue
        rows.extend(
            (inflected, f"{pos}-exc", base, "", "")
            for base in bases
            if base is not None and base in lemmas and base != inflected
        )
    return rows


def build_rows(wordnet: Path) -> list[Row]:
    """All lexicon rows, sorted by part of speech, then lemma (the loader relies on it)."""
    rows: list[Row] = []
    tag_counts = read_tag_counts(wordnet / "cntlist.rev")
    lemma_sets: dict[str, set[str]] = {}
    exceptions: dict[str, dict[str, tuple[str, ...]]] = {}
    for pos, name in POS_FILES.items():
        lemmas = read_index(wordnet / f"index.{name}")
        lemma_sets[pos] = set(lemmas)
        frames = read_verb_frames(wordnet / "data.verb") if pos == "v" else {}
        for lemma, senses in lemmas.items():
            tagged = tag_counts.get((lemma, pos), 0)
            frame_list = ",".join(str(f) for f in sorted(frames.get(lemma, ())))
            rows.append((lemma, pos, str(senses), str(tagged), frame_list))
        exc: dict[str, tuple[str, ...]] = {}
        for inflected, _, base, _, _ in read_exceptions(wordnet / f"{name}.exc", lemmas, pos):
            exc[inflected] = (*exc.get(inflected, ()), base)
        exceptions[pos] = exc
    rows.extend(morphology_rows(lemma_sets, exceptions))
    return sorted(set(rows), key=lambda row: (row[1], row[0], row[2]))


def morphology_rows(
    lemmas: dict[str, set[str]], exceptions: dict[str, dict[str, tuple[str, ...]]]
) -> list[Row]:
    """The ``f`` and ``i`` rows: where lemminflect's morphology differs from the regular rules."""
    from gen_morphology import Reference  # the lemminflect-based analysis (generation time only)

    reference = Reference(lemmas, exceptions)
    rows: list[Row] = []
    for word in sorted(reference.surface_words()):
        exact = reference.readings(word)
        if exact != reference.regular_readings(word):
            cell = "|".join(f"{code}/{lemma}/{tag}" for code, lemma, tag in sorted(exact))
            rows.append((word, "f", cell, "", ""))
    for code, lemma, cell in reference.irregular_inflections():
        rows.append((lemma, f"i{code}", cell, "", ""))
    return rows


def write_lexicon(rows: list[Row], out: Path) -> Path:
    """Write the rows as a deterministic gzip file and return its path."""
    text = "".join("\t".join(row) + "\n" for row in rows)
    path = out / "lexicon.tsv.gz"
    path.write_bytes(gzip.compress(text.encode("ascii"), compresslevel=9, mtime=0))
    return path


def main() -> None:
    """Parse the command line, build the lexicon and copy the licence."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--wordnet",
        type=Path,
        default=Path("/usr/share/wordnet"),
        help="directory with the WordNet 3.0 database files",
    )
    parser.add_argument(
        "--licence",
        type=Path,
        default=Path("/usr/share/doc/wordnet-base/copyright"),
        help="WordNet licence text to copy next to the data",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=DEFAULT_OUT,
        help="output directory (default: the package's data directory)",
    )
    args = parser.parse_args()

    args.out.mkdir(parents=True, exist_ok=True)
    rows = build_rows(args.wordnet)
    path = write_lexicon(rows, args.out)
    licence = args.licence.read_text(encoding="utf-8")
    (args.out / "WORDNET-LICENSE.txt").write_text(LICENCE_HEADER + licence, encoding="utf-8")
    print(f"{path}: {len(rows)} rows, {path.stat().st_size} bytes")


if __name__ == "__main__":
    main()
