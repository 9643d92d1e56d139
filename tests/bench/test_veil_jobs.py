"""``lingua bench veil --jobs N``: worker processes give the same outcomes as one process."""

from __future__ import annotations

import dataclasses
import multiprocessing
from pathlib import Path

import pytest

from lingua_bt.bench.veil import Result, Sentence, parse_all
from lingua_bt.interfaces.cli import main
from lingua_bt.language.config import load_config
from lingua_bt.language.parser import Parser

# instructions, a statement, a question, a fragment, an unknown word, nonsense, a bare noun
TEXTS = [
    "pick up the red cup and put it on the tray",
    "whenever you see a ball kick it",
    "walk to the door three times",
    "the kettle is on the stove",
    "where is the spoon?",
    "slowly",
    "please zorble the plate",
    "the the the",
    "lamps",
    "if the kettle is hot pour it into the mug",
    "wait for five minutes then ring the bell",
    "bring me the knives from the drawer",
    "empty basin",
]


def sentences() -> list[Sentence]:
    return [Sentence(1, i, text, True, "tree", None) for i, text in enumerate(TEXTS)]


def outcome(result: Result) -> tuple[object, ...]:
    """Everything a result says about its sentence, without the times."""
    fields = dataclasses.asdict(result)
    return tuple(value for name, value in fields.items() if name not in ("ms", "total_ms"))


@pytest.mark.parametrize("jobs", [2, 3, 20])
def test_workers_give_the_outcomes_of_one_process_in_corpus_order(jobs: int) -> None:
    one = [outcome(r) for r in parse_all(sentences(), jobs=1)]
    many = [outcome(r) for r in parse_all(sentences(), jobs=jobs)]
    assert many == one
    assert [o[0]["text"] for o in many] == TEXTS  # type: ignore[index]
    assert {o[1] for o in one} == {"tree", "parse only", "failed"}  # the sample tests each kind


def test_workers_parse_with_the_parser_they_are_given() -> None:
    changed = Parser(config=load_config(["costs.fragment_penalty=0"]))
    plain = [outcome(r) for r in parse_all(sentences(), jobs=2)]
    ablated = [outcome(r) for r in parse_all(sentences(), changed, 2, ["costs.fragment_penalty=0"])]
    assert ablated == [outcome(r) for r in parse_all(sentences(), changed, 1)]
    # without the penalty for a bare noun phrase, "empty basin" is a thing, not a command
    assert ablated[-1] != plain[-1]


def test_without_fork_workers_are_spawned_and_build_the_same_parser(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    one = [outcome(r) for r in parse_all(sentences(), jobs=1)]
    monkeypatch.setattr(multiprocessing, "get_all_start_methods", lambda: ["spawn"])
    assert [outcome(r) for r in parse_all(sentences(), jobs=2)] == one


def test_jobs_must_be_at_least_one(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "veil", "--jobs", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--jobs" in err and "out of range" in err
