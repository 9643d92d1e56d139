"""Generate ``lingua_bt/language/data/lexicon.bin`` from the WordNet 3.0 database.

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

The lexicon is first built as rows of five fields, one per (lemma, part of speech)::

    lemma  pos  senses  tagged  frames

with ``pos`` one of ``n v a r`` (adjective satellites folded into ``a``), multi-word
lemmas written with spaces, and ``frames`` the sorted comma-separated verb frame
numbers (empty except for verbs), plus the morphology rows ``f`` and ``i{pos}`` of
``gen_morphology.py`` (see ``wordnet.py``).  Lemmas with characters outside
``a-z 0-9 space - ' .`` or with more than four words are skipped.

The rows are written as columns (``lingua_bt.language.lexicon.datafile``; ``--tsv`` also
writes them as readable text), per part of speech ``p``:

* ``p.lemmas`` (sorted), ``p.senses``, ``p.tagged`` and, for verbs, ``v.frames``;
* ``p.irregular_lemmas`` / ``p.irregular_forms``: the preferred inflections that are not
  the regular ones (``go`` -> ``VBD=went|VBN=gone``);
* the compound index, every multi-word lemma by its first word: ``p.compound_heads``
  (sorted), ``p.compound_ends`` (where each head's group ends) and ``p.compound_rows``
  (the row in ``p.lemmas`` of each compound, longest first, then alphabetical);

and ``forms.words`` / ``forms.readings``, the surface words whose readings the regular
rules get wrong.  The same WordNet gives the same bytes.  WordNet's licence is copied
next to the data.

Usage: ``python tools/gen_lexicon.py [--wordnet DIR] [--licence FILE] [--out DIR] [--tsv FILE]``
"""

from __future__ import annotations

import argparse
import gzip
import re
from collections import defaultdict
from pathlib import Path

from lingua_bt.language.lexicon.datafile import Column, encode

POS_FILES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
SS_TYPES = {"1": "n", "2": "v", "3": "a", "4": "r", "5": "a"}  # sense-key ss_type, 5 = satellite
MAX_WORDS = 4
LEMMA_RE = re.compile(r"[a-z0-9 .'-]+")
LICENCE_HEADER = (
    "The lingua_bt lexicon (lexicon.bin) is derived from WordNet 3.0, "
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
    """All lexicon rows, sorted by part of speech, then lemma."""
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


def smallest_kind(values: list[int]) -> str:
    """The narrowest integer column that holds ``values``."""
    top = max(values, default=0)
    return "u8" if top <= 0xFF else "u16" if top <= 0xFFFF else "u32"


def compound_index(lemmas: list[str]) -> dict[str, Column]:
    """The multi-word lemmas of one part of speech by first word, longest first."""
    groups: dict[str, list[tuple[tuple[str, ...], int]]] = defaultdict(list)
    for row, lemma in enumerate(lemmas):
        words = tuple(lemma.split(" "))
        if len(words) > 1:
            groups[words[0]].append((words, row))
    heads = sorted(groups)
    ends: list[int] = []
    members: list[int] = []
    for head in heads:
        members.extend(row for _, row in sorted(groups[head], key=lambda c: (-len(c[0]), c[0])))
        ends.append(len(members))
    return {
        "compound_heads": heads,
        "compound_ends": (smallest_kind(ends), ends),
        "compound_rows": (smallest_kind(members), members),
    }


def lexicon_columns(rows: list[Row]) -> dict[str, Column]:
    """The rows as the columns of the data file (see the module docstring)."""
    sections: dict[str, list[Row]] = defaultdict(list)
    for row in rows:
        sections[row[1]].append(row)
    columns: dict[str, Column] = {}
    for code in POS_FILES:
        entries = sorted(sections[code])
        lemmas = columns[f"{code}.lemmas"] = unique(code, [row[0] for row in entries])
        senses, tagged = [int(row[2]) for row in entries], [int(row[3]) for row in entries]
        columns[f"{code}.senses"] = (smallest_kind(senses), senses)
        columns[f"{code}.tagged"] = (smallest_kind(tagged), tagged)
        if code == "v":
            columns["v.frames"] = [row[4] for row in entries]
        elif any(row[4] for row in entries):
            raise ValueError(f"{code}: only verbs have frames")
        columns.update({f"{code}.{k}": v for k, v in compound_index(lemmas).items()})
        irregular = sorted(sections[f"i{code}"])
        columns[f"{code}.irregular_lemmas"] = unique(f"i{code}", [row[0] for row in irregular])
        columns[f"{code}.irregular_forms"] = [row[2] for row in irregular]
    forms = sorted(sections["f"])
    columns["forms.words"] = unique("f", [row[0] for row in forms])
    columns["forms.readings"] = [row[2] for row in forms]
    return columns


def unique(section: str, words: list[str]) -> list[str]:
    """The words of a section, which must each appear once (a lookup maps a word to one row)."""
    if len(set(words)) != len(words):
        raise ValueError(f"section {section}: a word is listed twice")
    return words


def write_lexicon(rows: list[Row], out: Path) -> Path:
    """Write the rows as the lexicon data file and return its path."""
    path = out / "lexicon.bin"
    path.write_bytes(encode(lexicon_columns(rows)))
    return path


def write_tsv(rows: list[Row], path: Path) -> None:
    """The rows as gzip-compressed tab-separated text, to read or diff (never loaded)."""
    text = "".join("\t".join(row) + "\n" for row in rows)
    path.write_bytes(gzip.compress(text.encode("ascii"), compresslevel=9, mtime=0))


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
    parser.add_argument(
        "--tsv",
        type=Path,
        metavar="FILE",
        help="also write the rows as gzip-compressed TSV (lemma, pos, senses, tagged, frames)",
    )
    args = parser.parse_args()

    args.out.mkdir(parents=True, exist_ok=True)
    rows = build_rows(args.wordnet)
    path = write_lexicon(rows, args.out)
    if args.tsv:
        write_tsv(rows, args.tsv)
    licence = args.licence.read_text(encoding="utf-8")
    (args.out / "WORDNET-LICENSE.txt").write_text(LICENCE_HEADER + licence, encoding="utf-8")
    print(f"{path}: {len(rows)} rows, {path.stat().st_size} bytes")


if __name__ == "__main__":
    main()
