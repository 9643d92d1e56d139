"""The corpus golden: written, diffed, kept current; the fresh held-out rows are never shown."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from lingua_bt.bench.veil import default_data_dir, load_corpus
from lingua_bt.bench.veil_gold import GOLD_SETS
from lingua_bt.bench.veil_golden import GOLDEN, GOLDEN_FRESH, compare, current, fresh_keys, read
from lingua_bt.interfaces.cli import main

REPO = Path(__file__).resolve().parents[2]
SENTENCES = ["take the lamp", "put the lamp on the shelf", "frobnicate the lamp", "lamps"]


@pytest.fixture
def small(tmp_path: Path) -> tuple[Path, Path]:
    """A four-sentence corpus and gold folder; the third sentence is in the fresh set."""
    data, gold = tmp_path / "data", tmp_path / "gold"
    data.mkdir()
    gold.mkdir()
    with (data / "sentences.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["Sample ID", "Sentence ID", "Tree", "Parsed", "Valid", "Sentence"])
        for i, text in enumerate(SENTENCES):
            w.writerow([7, i, 1, 1, 1, text])
    for gold_set in GOLD_SETS:
        i = 2 if gold_set.key == "heldout_fresh" else 0
        row = {"sample_id": 7, "sentence_id": i, "sentence": SENTENCES[i], "tree": None, "note": ""}
        (gold / gold_set.file).write_text(json.dumps(row) + "\n", encoding="utf-8")
    return data, gold


def veil(*args: str) -> int:
    return main(["bench", "veil", *args])


def test_update_then_diff_finds_nothing(
    small: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    data, gold = small
    assert veil("--data", str(data), "--gold", str(gold), "--golden-update") == 0
    assert len(read(gold / GOLDEN)) == 3 and list(read(gold / GOLDEN_FRESH)) == [(7, 2)]
    assert veil("--data", str(data), "--gold", str(gold), "--golden-diff") == 0
    assert "No change against the golden." in capsys.readouterr().out


def test_golden_written_by_one_process_is_what_workers_find(
    small: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    data, gold = small
    assert veil("--data", str(data), "--gold", str(gold), "--golden-update") == 0
    assert veil("--data", str(data), "--gold", str(gold), "--golden-diff", "--jobs", "2") == 0
    assert "No change against the golden." in capsys.readouterr().out


def test_a_changed_tree_is_counted_and_shown_but_a_fresh_one_only_counted(
    small: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    data, gold = small
    veil("--data", str(data), "--gold", str(gold), "--golden-update")
    for name, row_id in ((GOLDEN, 1), (GOLDEN_FRESH, 2)):
        rows = [json.loads(line) for line in (gold / name).read_text().splitlines()]
        for row in rows:
            if row["sentence_id"] == row_id:
                row["tree"] = 'Subtree("something", "else")'
        (gold / name).write_text("".join(json.dumps(r) + "\n" for r in rows))
    capsys.readouterr()
    assert veil("--data", str(data), "--gold", str(gold), "--golden-diff") == 1
    out = capsys.readouterr().out
    assert "put the lamp on the shelf" in out and 'Subtree("something", "else")' in out
    assert "frobnicate" not in out
    assert "2 sentences changed" in out


def test_diff_without_a_golden_says_how_to_make_one(
    small: tuple[Path, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    data, gold = small
    assert veil("--data", str(data), "--gold", str(gold), "--golden-diff") == 2
    assert "--golden-update" in capsys.readouterr().err


def test_the_golden_covers_every_sentence_and_no_limit(small: tuple[Path, Path]) -> None:
    data, gold = small
    assert veil("--data", str(data), "--gold", str(gold), "--golden-diff", "--limit", "2") == 2


@pytest.mark.skipif(
    not (default_data_dir() / "sentences.csv").is_file(),
    reason="the VEIL-500 corpus (../shared/data/veil500) is not beside the repo",
)
def test_the_committed_corpus_golden_is_current() -> None:
    """Every behaviour change on the corpus shows in the golden's diff (counts only here)."""
    veil_dir = REPO / "benchmarks" / "veil"
    keys = fresh_keys(veil_dir)
    now = current(load_corpus(default_data_dir()))
    golden = {**read(veil_dir / GOLDEN), **read(veil_dir / GOLDEN_FRESH)}
    d = compare(golden, now)
    assert (d.compared, d.changed) == (len(now), 0), (
        f"{d.changed} sentences differ from benchmarks/veil's corpus golden ({len(keys)} of the "
        "corpus are fresh held-out rows): see `lingua bench veil --golden-diff`, and if the "
        "change is intended run `lingua bench veil --golden-update` and commit the golden"
    )
