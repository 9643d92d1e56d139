"""A reviewed golden of what the language stage makes of every VEIL-500 sentence, and its diff.

``lingua bench veil --golden-update`` writes, for all 2198 sentences in corpus order, the tree
notation, the frame (the ``frames.md`` JSON) and the error message, one JSON line per sentence and
no timings, so that the file's git diff is the behaviour change. The 200 rows of the fresh
held-out set go to a file of their own whose name says not to read it while fixing the parser;
the other 1998 go to ``corpus_golden.jsonl``, which anyone may read.

``lingua bench veil --golden-diff`` parses the corpus again and prints what changed against the
golden: counts of changed trees (a different tree, a tree gained, a tree lost), of changed frames
with the same tree, and examples. For the fresh held-out rows it prints counts only. It exits 1
when anything changed, like ``diff``.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.bench.veil import Result, Sentence, load_corpus, parse_all, run_one
from lingua_bt.bench.veil_gold import FRESH, load_gold
from lingua_bt.errors import UsageError
from lingua_bt.language.parser import Parser

GOLDEN = "corpus_golden.jsonl"
GOLDEN_FRESH = "corpus_golden_heldout_fresh.DO-NOT-READ-WHILE-FIXING.jsonl"
EXAMPLES = 12

Row = dict[str, object]
Key = tuple[int, int]


def golden_row(sentence: Sentence, parser: Parser | None = None) -> Row:
    return row_of(run_one(sentence, parser))


def row_of(result: Result) -> Row:
    """A sentence's golden row: what it became, without timings."""
    return {
        "sample_id": result.sentence.sample_id,
        "sentence_id": result.sentence.sentence_id,
        "sentence": result.sentence.text,
        "tree": result.tree,
        "frame": result.frame,
        "error": result.error,
    }


def current(
    corpus: list[Sentence],
    parser: Parser | None = None,
    jobs: int = 1,
    overrides: Sequence[str] = (),
    console: Console | None = None,
) -> list[Row]:
    """The golden rows of the corpus now (in ``jobs`` worker processes: see ``veil.parse_all``)."""
    return [row_of(r) for r in parse_all(corpus, parser, jobs, overrides, console)]


def fresh_keys(gold_dir: Path) -> set[Key]:
    return {(r["sample_id"], r["sentence_id"]) for r in load_gold(gold_dir, FRESH)}


def _key(row: Row) -> Key:
    return (int(row["sample_id"]), int(row["sentence_id"]))  # type: ignore[call-overload]


def _write_atomically(path: Path, rows: list[Row]) -> None:
    text = "".join(json.dumps(r, sort_keys=True, separators=(",", ":")) + "\n" for r in rows)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)  # a repository file, not a private one (mkstemp makes it 0600)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def read(path: Path) -> dict[Key, Row]:
    if not path.is_file():
        return {}
    rows = (json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line)
    return {_key(r): r for r in rows}


@dataclass
class Diff:
    """What changed between the golden and the current outputs, over one group of sentences."""

    compared: int = 0
    tree_changed: list[tuple[Row, Row]] = field(default_factory=list)  # a tree, another tree
    tree_gained: list[tuple[Row, Row]] = field(default_factory=list)  # no tree, now a tree
    tree_lost: list[tuple[Row, Row]] = field(default_factory=list)  # a tree, now none
    frame_only: list[tuple[Row, Row]] = field(default_factory=list)  # same tree, other frame/error
    new: int = 0  # sentences not in the golden
    gone: int = 0  # golden rows no longer in the corpus

    @property
    def changed(self) -> int:
        return (
            len(self.tree_changed)
            + len(self.tree_gained)
            + len(self.tree_lost)
            + len(self.frame_only)
            + self.new
            + self.gone
        )


def compare(golden: dict[Key, Row], now: list[Row]) -> Diff:
    d = Diff()
    for row in now:
        old = golden.get(_key(row))
        if old is None:
            d.new += 1
            continue
        d.compared += 1
        if old["tree"] != row["tree"]:
            if old["tree"] is None:
                d.tree_gained.append((old, row))
            elif row["tree"] is None:
                d.tree_lost.append((old, row))
            else:
                d.tree_changed.append((old, row))
        elif old["frame"] != row["frame"] or old["error"] != row["error"]:
            d.frame_only.append((old, row))
    d.gone = len(set(golden) - {_key(r) for r in now})
    return d


def _split(rows: list[Row], fresh: set[Key]) -> tuple[list[Row], list[Row]]:
    return [r for r in rows if _key(r) not in fresh], [r for r in rows if _key(r) in fresh]


def update(console: Console, data: Path, gold_dir: Path, jobs: int = 1) -> int:
    """Write the two golden files from the current outputs."""
    corpus = load_corpus(data)
    rest, held_out = _split(current(corpus, None, jobs, (), console), fresh_keys(gold_dir))
    _write_atomically(gold_dir / GOLDEN, rest)
    _write_atomically(gold_dir / GOLDEN_FRESH, held_out)
    console.print(
        f"Wrote {len(rest)} rows to {gold_dir / GOLDEN} and {len(held_out)} to "
        f"{gold_dir / GOLDEN_FRESH}; review the diff of the first with git (not the second).",
        markup=False,
    )
    return 0


def counts_table(title: str, d: Diff) -> Table:
    table = Table(title=title)
    table.add_column("change")
    table.add_column("sentences", justify="right")
    for name, value in (
        ("compared", d.compared),
        ("tree changed (another tree)", len(d.tree_changed)),
        ("tree gained (none before)", len(d.tree_gained)),
        ("tree lost (none now)", len(d.tree_lost)),
        ("frame or error changed, same tree", len(d.frame_only)),
        ("not in the golden", d.new),
        ("in the golden, not in the corpus", d.gone),
    ):
        table.add_row(name, str(value))
    return table


def examples_table(d: Diff) -> Table:
    table = Table(title=f"Changed trees (up to {EXAMPLES} of each kind)")
    for column in ("sentence", "golden", "now"):
        table.add_column(column, overflow="fold")
    for pairs in (d.tree_changed, d.tree_gained, d.tree_lost):
        for old, row in pairs[:EXAMPLES]:
            table.add_row(
                str(row["sentence"]),
                str(old["tree"] or f"(no tree) {old['error']}".strip()),
                str(row["tree"] or f"(no tree) {row['error']}".strip()),
            )
    return table


def diff(
    console: Console,
    data: Path,
    gold_dir: Path,
    parser: Parser | None = None,
    jobs: int = 1,
    overrides: Sequence[str] = (),
) -> int:
    """Print what changed against the golden files; 0 if nothing did, 1 if something did.

    With ``parser`` (``--set``, naming ``overrides``), the diff shows what a changed setting
    does to every sentence."""
    if not (gold_dir / GOLDEN).is_file():
        raise UsageError(
            f"No corpus golden at {gold_dir / GOLDEN}; write it with "
            "`lingua bench veil --golden-update`."
        )
    corpus = load_corpus(data)
    rest, held_out = _split(current(corpus, parser, jobs, overrides, console), fresh_keys(gold_dir))
    main = compare(read(gold_dir / GOLDEN), rest)
    fresh = compare(read(gold_dir / GOLDEN_FRESH), held_out)
    console.print(counts_table(f"Corpus golden diff ({GOLDEN})", main))
    if main.tree_changed or main.tree_gained or main.tree_lost:
        console.print(examples_table(main))
    console.print(
        counts_table("Fresh held-out rows (counts only: never read them while fixing)", fresh)
    )
    changed = main.changed + fresh.changed
    console.print(
        f"{changed} sentences changed; if intended, run `lingua bench veil --golden-update` "
        "and commit the golden with the change."
        if changed
        else "No change against the golden.",
        markup=False,
    )
    return 1 if changed else 0
