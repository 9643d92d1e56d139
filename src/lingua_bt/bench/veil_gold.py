"""The hand-annotated VEIL gold sets and how the system's outputs are scored against them.

Three sets live in ``benchmarks/veil`` of the source checkout (benchmark data, not package data;
``benchmarks/veil/README.md`` says how each was selected and annotated). They are reported in the
order of how much their figure generalises: the fresh held-out set first (frozen before the fixes
it measures, never read while fixing), then the older held-out set (partly tuned since), then the
tuning set.

Scoring is strict and counts every item. A gold tree is matched string for string, after one
change of spelling: the gold sets annotated before issue 12 write a double object recipient first
(``give("me", "cup")``), the notation now writes the recipient as the prepositional argument
(``give_to("cup", "me")``, ``get_for("towel", "me")``: docs/notation.md); both sides are read in one
spelling, so the old convention is not counted as a misreading. A gold item
whose tree is ``null`` ("not a command": a statement, a question, a fragment) is right only if the
system makes no tree of it or marks it a statement (a fact told, not an action to carry out).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from lingua_bt import frames as f
from lingua_bt.errors import UsageError


@dataclass(frozen=True)
class GoldSet:
    key: str
    file: str
    label: str
    mismatches: str  # the file of its mismatches in the output folder


FRESH = GoldSet(
    "heldout_fresh",
    "heldout_fresh.jsonl",
    "fresh held-out (frozen before the issue-12 fixes; never read while fixing)",
    "veil_heldout_fresh_mismatches.DO-NOT-READ-WHILE-FIXING.jsonl",
)
OLDER = GoldSet(
    "heldout_older",
    "veil_gold_heldout.jsonl",
    "older held-out (partly tuned: a guard and two constructs come from it)",
    "veil_heldout_mismatches.jsonl",
)
TUNING = GoldSet(
    "tuning",
    "veil_gold.jsonl",
    "tuning gold (its mismatches guided the fixes)",
    "veil_gold_mismatches.jsonl",
)
GOLD_SETS = (FRESH, OLDER, TUNING)


def default_gold_dir() -> Path:
    """``benchmarks/veil`` from the working directory, else in the checkout this source lives in."""
    here = Path("benchmarks/veil")
    if here.is_dir():
        return here
    return Path(__file__).resolve().parents[3] / "benchmarks" / "veil"


def check_gold_dir(gold_dir: Path) -> None:
    """Refuse a folder that lacks a gold set, naming what is missing and where it was looked for."""
    missing = [s.file for s in GOLD_SETS if not (gold_dir / s.file).is_file()]
    if missing:
        raise UsageError(
            f"No VEIL gold sets at {gold_dir} (missing {', '.join(missing)}); they are "
            "benchmark data of the source checkout (benchmarks/veil): run from the checkout "
            "or use --gold DIR."
        )


def load_gold(gold_dir: Path, gold_set: GoldSet) -> list[dict]:  # type: ignore[type-arg]
    """The rows of one gold set (JSONL: sample_id, sentence_id, sentence, tree, note)."""
    text = (gold_dir / gold_set.file).read_text(encoding="utf-8")
    return [json.loads(line) for line in text.splitlines() if line]


@dataclass(frozen=True)
class Output:
    """What the system made of one sentence, as far as scoring needs it."""

    tree: str | None
    statement: bool  # the whole utterance is a fact told (no action to carry out)


def is_statement(frame: f.Frame | None) -> bool:
    match frame:
        case f.Statement():
            return True
        case f.Assertion(told=True):
            return True
        case f.Sequence(children=children):
            return all(is_statement(child) for child in children)
        case _:
            return False


@dataclass
class Score:
    """One gold set, scored. ``right`` counts every item; the split says where the errors are."""

    items: int = 0
    right: int = 0
    commands: int = 0
    commands_right: int = 0
    not_commands: int = 0
    not_commands_right: int = 0
    tree_right: int = 0
    tree_wrong: int = 0
    no_tree_right: int = 0
    no_tree_wrong: int = 0
    mismatches: list[dict[str, object]] = field(default_factory=list)

    @property
    def pct(self) -> float:
        return 100.0 * self.right / self.items if self.items else float("nan")


# A recipient written as the prepositional argument ("V_to"/"V_for", thing, me), as the notation
# does since issue 12, read in the gold sets' older spelling (V, me, thing).
_RECIPIENT_LAST = re.compile(r'Subtree\("([a-z ]+(?:_[a-z ]+)*?)_(?:to|for)", ("[^"]*"), "me"\)')


def one_spelling(tree: str) -> str:
    """A tree with each double object written recipient first, as the older gold sets do."""
    return _RECIPIENT_LAST.sub(r'Subtree("\1", "me", \2)', tree)


def item_is_right(gold_tree: str | None, out: Output) -> bool:
    if gold_tree is None:
        return out.tree is None or out.statement
    return out.tree is not None and one_spelling(out.tree) == one_spelling(gold_tree)


def score(gold: list[dict], outputs: dict[tuple[int, int], Output]) -> Score:  # type: ignore[type-arg]
    """Score the outputs (by sample_id, sentence_id) against the gold rows."""
    s = Score()
    for row in gold:
        out = outputs[(row["sample_id"], row["sentence_id"])]
        right = item_is_right(row["tree"], out)
        s.items += 1
        s.right += right
        if row["tree"] is None:
            s.not_commands += 1
            s.not_commands_right += right
        else:
            s.commands += 1
            s.commands_right += right
        if out.tree is None:
            s.no_tree_right += right
            s.no_tree_wrong += not right
        else:
            s.tree_right += right
            s.tree_wrong += not right
        if not right:
            s.mismatches.append(
                {
                    "sample_id": row["sample_id"],
                    "sentence_id": row["sentence_id"],
                    "sentence": row["sentence"],
                    "gold": row["tree"],
                    "got": out.tree,
                    "statement": out.statement,
                }
            )
    return s
