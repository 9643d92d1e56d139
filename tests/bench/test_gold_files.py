"""The hand-annotated VEIL gold sets are well formed, disjoint and re-derivable from the corpus."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VEIL = REPO / "benchmarks" / "veil"
CORPUS = REPO.parent / "shared" / "data" / "veil500" / "sentences.csv"
SETS = {"veil_gold.jsonl": 340, "veil_gold_heldout.jsonl": 160, "heldout_fresh.jsonl": 200}
NODES = {
    "Subtree",
    "Sequence",
    "Selector",
    "Inverter",
    "Assert",
    "When",
    "Whenever",
    "While",
    "Until",
    "Repeat",
    "ForDuration",
    "Not",
    "Tell",
}
OPEN = re.compile(r"([A-Za-z]+)\(")
ARG = re.compile(r'"[^"]*"')


def rows(name: str) -> list[dict[str, object]]:
    lines = (VEIL / name).read_text(encoding="utf-8").splitlines()
    return [json.loads(line) for line in lines if line]


def check_tree(text: str) -> None:
    """Parse the compact notation exactly: Node(arg, arg, ...), quoted strings, ", " between."""

    def node(pos: int) -> int:
        m = OPEN.match(text, pos)
        assert m, f"a node expected at {pos}: {text[pos:]!r}"
        assert m.group(1) in NODES, f"unknown node {m.group(1)}"
        pos = m.end()
        while True:
            arg = ARG.match(text, pos)
            pos = arg.end() if arg else node(pos)
            if text.startswith(", ", pos):
                pos += 2
            elif text.startswith(")", pos):
                return pos + 1
            else:
                raise AssertionError(f"', ' or ')' expected at {pos}: {text[pos:]!r}")

    assert node(0) == len(text), f"trailing text in {text!r}"


@pytest.mark.parametrize("name", sorted(SETS))
def test_every_row_is_well_formed(name: str) -> None:
    gold = rows(name)
    assert len(gold) == SETS[name]
    for row in gold:
        assert set(row) == {"sample_id", "sentence_id", "sentence", "tree", "note"}
        if row["tree"] is None:
            assert row["note"], f"a null tree says why: {row['sentence']!r}"
        else:
            assert isinstance(row["tree"], str)
            check_tree(row["tree"])


def test_the_sets_share_no_row() -> None:
    seen: set[tuple[object, object]] = set()
    for name in SETS:
        keys = {(r["sample_id"], r["sentence_id"]) for r in rows(name)}
        assert len(keys) == SETS[name] and not keys & seen
        seen |= keys


def test_the_notation_checker_rejects_what_it_should() -> None:
    check_tree('Sequence(Subtree("take", "cup"), Until(Assert("cup", "full"), Subtree("wait")))')
    for bad in ('Subtree("take", "cup"', 'Subtree("take","cup")', 'Grab("cup")', 'Subtree("a"))'):
        with pytest.raises(AssertionError):
            check_tree(bad)


@pytest.mark.skipif(not CORPUS.is_file(), reason="the VEIL-500 corpus is not beside the repo")
@pytest.mark.parametrize(
    ("option", "name"),
    [
        ([], "veil_gold.jsonl"),
        (["--held-out"], "veil_gold_heldout.jsonl"),
        (["--fresh"], "heldout_fresh.jsonl"),
    ],
)
def test_the_selection_script_re_derives_each_set(option: list[str], name: str) -> None:
    script = REPO / "tools" / "select_gold.py"
    out = subprocess.run(
        [sys.executable, str(script), *option, str(CORPUS)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    selected = [json.loads(line) for line in out.splitlines()]
    assert selected == [
        {k: r[k] for k in ("sample_id", "sentence_id", "sentence")} for r in rows(name)
    ]
