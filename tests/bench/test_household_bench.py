"""lingua bench household: one test per outcome and reason class, the goals, the replay, the CLI.

The sentences are made up for these tests (none is a corpus sentence).
"""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest

from lingua_bt.bench.household import Player, classify, load_sequences, not_in_home, replay
from lingua_bt.bench.household_goals import objectives, reached
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.household import Household
from lingua_bt.domains.household.loader import default_data_dir
from lingua_bt.interfaces.cli import main

DATA = default_data_dir()
pytestmark = pytest.mark.skipif(
    not (DATA / "scenarios.csv").is_file(),
    reason="the VEIL-500 data (../shared/data/veil500) is not beside the repo",
)


def _play(env: str, *lines: str, max_ticks: int = 1200) -> list:  # type: ignore[type-arg]
    domain = Household(env, DATA)
    player = Player(Session(domain), domain, max_ticks)
    return [player.play(0, i, text, True) for i, text in enumerate(lines)]


def _outcome(result) -> tuple[str, str]:  # type: ignore[no-untyped-def]
    return result.outcome, result.reason


def test_executed() -> None:
    (r,) = _play("kitchen3", "open the fridge")
    assert _outcome(r) == ("executed", "") and r.plan_ms > 0 and r.ticks > 1


def test_unknown_word() -> None:
    # an unknown word with no place in the syntax ("frobnicate the mug" is a verb to learn)
    assert _outcome(_play("kitchen3", "frobnicate")[0]) == ("failed", "unknown word")


def test_not_understood() -> None:
    assert _outcome(_play("kitchen3", "put the")[0]) == ("failed", "not understood")


def test_not_a_command() -> None:
    assert _outcome(_play("kitchen3", "is the fridge open")[0]) == ("not a command", "")


def test_unknown_verb_is_a_lesson_request_dropped() -> None:
    (r,) = _play("kitchen3", "stash the mug")
    assert _outcome(r) == ("failed", "unknown verb") and "How do I stash the mug?" in r.detail


def test_no_method_for_these_things() -> None:
    (r,) = _play("livingRoom7", "pick up the tv")
    assert _outcome(r) == ("failed", "no method for these things")


def test_nothing_matches() -> None:
    # the home has mugs, none of them hot: the description excludes them
    assert _outcome(_play("kitchen3", "pick up the hot mug")[0]) == ("failed", "nothing matches")


def test_nothing_matches_whatever_the_article() -> None:
    assert _outcome(_play("kitchen3", "pick up an open mug")[0]) == ("failed", "nothing matches")
    assert classify("I can't see an egg.", action_failed=False) == "nothing matches"


def test_not_in_this_home() -> None:
    # a kitchen has no pillow or armchair at all: still a clear sentence, counted on its own
    for line in ("pick up the pillow", "put the mug on the armchair", "pick up the red pillow"):
        (r,) = _play("kitchen3", line)
        assert _outcome(r) == ("failed", "not in this home") and "I can't see a" in r.detail
    assert not_in_home("I can't see an armchair.", Household("kitchen3", DATA))
    assert not not_in_home("I can't see an armchair.", Household("livingRoom7", DATA))
    assert not not_in_home("I can't see an everything.", Household("kitchen3", DATA))


def test_a_kind_of_another_home_is_not_loosened() -> None:
    # a living room has no instant ramen: not "the ramen" (a content) with "instant" dropped
    (r,) = _play("livingRoom7", "pick up the instant ramen")
    assert r.outcome == "failed" and "I can't see an instant ramen" in r.detail


def test_a_word_the_home_cannot_check_is_counted() -> None:
    (r,) = _play("kitchen3", "pick up the crimson kettle")
    assert _outcome(r) == ("executed", "") and r.unchecked and not r.elsewhere


def test_a_thing_used_from_elsewhere_is_counted() -> None:
    (r,) = _play("kitchen3", "pick up the mug on the stove")
    assert _outcome(r) == ("executed", "") and r.elsewhere
    (r,) = _play("kitchen3", "pick up the mug")
    assert not r.elsewhere


def test_plan_not_found() -> None:
    (r,) = _play("kitchen3", "fill the glass with coffee")  # no coffee in this kitchen
    assert _outcome(r) == ("failed", "plan not found")


def test_action_failed() -> None:
    domain = Household("kitchen3", DATA)
    domain.world.facts.discard(("IsGraspable", "mug_1"))  # the rules now disagree with the guard
    r = Player(Session(domain), domain).play(0, 0, "pick up the mug", True)
    assert _outcome(r) == ("failed", "action failed") and "graspable" in r.detail
    assert classify("I can't find a way to get the mug", action_failed=True) == "action failed"


def test_budget() -> None:
    (r,) = _play("kitchen3", "wait until the mug is hot", max_ticks=40)
    assert _outcome(r) == ("failed", "budget") and r.ticks == 40


def test_waiting() -> None:
    (r,) = _play("kitchen3", "when the mug is hot , pick it up")
    assert _outcome(r) == ("failed", "waiting")


def test_refused() -> None:
    results = _play("kitchen3", "do not touch the mug", "pick up the mug")
    assert _outcome(results[1]) == ("failed", "refused")


def test_any_of_them_is_the_answer_to_which() -> None:
    (r,) = _play("kitchen3", "pick up the ramen")  # the noodles or the instant ramen?
    assert r.chose == "ramen: ramen_1" and r.outcome == "executed"


def test_goals_say_what_was_achieved() -> None:
    domain = Household("kitchen3", DATA)
    assert not reached(domain, 3)
    player = Player(Session(domain), domain)
    player.play(0, 0, "boil the water", True)
    assert reached(domain, 3) and not reached(domain, 2)
    assert len(objectives()) == 10


def test_replay_counts_failed_preconditions(tmp_path: Path) -> None:
    folder = _mini_data(tmp_path)
    (folder / "controller_sequences_unaligned.xml").write_text(
        "<root><point><instruction>moveto Kettle</instruction>"
        "<instruction>grasp Kettle</instruction><instruction>moveto Sink</instruction>"
        "<instruction>keep Kettle On Sink</instruction><instruction>turn SinkKnob</instruction>"
        "</point><point><instruction>grasp Kettle</instruction></point>"
        "<point><instruction>moveto Tv_1</instruction></point><point></point></root>"
    )
    assert len(load_sequences(folder)) == 4
    results = replay(folder)
    assert [(r.sequence, r.ok) for r in results] == [(0, True), (1, False)]  # no tv here
    assert results[1].why == "I'm not near the kettle." and results[0].goals == []


def test_replay_with_either_nearness_and_repeats_done_already(tmp_path: Path) -> None:
    folder = _mini_data(tmp_path)
    (folder / "controller_sequences_unaligned.xml").write_text(
        "<root><point><instruction>moveto Sink</instruction>"
        "<instruction>moveto Kettle</instruction><instruction>grasp Kettle</instruction>"
        "<instruction>grasp Kettle</instruction><instruction>turn SinkKnob</instruction>"
        "</point></root>"
    )
    (reach,) = replay(folder)
    (visited,) = replay(folder, "visited")
    assert not reach.ok and reach.why == "I'm not near the sink." and reach.already == 1
    assert visited.ok and visited.nearness == "visited" and visited.already == 1


def _mini_data(tmp_path: Path) -> Path:
    folder = tmp_path / "veil"
    (folder / "environments").mkdir(parents=True)
    for name in ("Objects.xml", "domainKnowledge.pddl", "controller_sequences_unaligned.xml"):
        shutil.copy(DATA / name, folder / name)
    shutil.copy(DATA / "environments" / "kitchen3.xml", folder / "environments")
    (folder / "scenarios.csv").write_text(
        "sample_id,scenario,objective,environment\n900,3,3,kitchen3.xml\n901,3,2,kitchen3.xml\n"
    )
    (folder / "sentences.csv").write_text(
        '"Sample ID","Sentence ID","Tree","Parsed","Valid","Sentence"\n'
        '900,0,1,1,1,"boil the water"\n901,0,1,1,1,"open the fridge"\n901,1,1,1,0,"the mug"\n'
    )
    return folder


def test_the_command_writes_its_files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = _mini_data(tmp_path)
    shutil.copy(DATA / "controller_sequences_unaligned.xml", folder)
    out = tmp_path / "out"
    assert main(["bench", "household", "--data", str(folder), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "Objectives reached" in printed and "Human demonstrations replayed" in printed
    rows = list(csv.DictReader((out / "household_sentences.csv").open()))
    assert [(r["sample_id"], r["outcome"]) for r in rows] == [
        ("900", "executed"),
        ("901", "executed"),
        ("901", "not a command"),
    ]
    interactions = [json.loads(line) for line in (out / "household_interactions.jsonl").open()]
    assert [i["reached"] for i in interactions] == [True, False]
    assert {"objects", "relations"} <= set(interactions[0]["final_state"])
    assert (out / "household_replay.csv").is_file() and (out / "household_outcomes.png").is_file()


def test_the_command_rejects_bad_options(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "household", "--jobs", "0"]) == 2
    assert "--jobs" in capsys.readouterr().err
