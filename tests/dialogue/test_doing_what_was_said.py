"""Rules, self-feeding triggers, counted endless tasks and lessons left open (issue 9), in sentences
of these tests' own making."""

from __future__ import annotations

from pathlib import Path

from talking import talk  # type: ignore[import-not-found]

from lingua_bt.dialogue.script import close
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain


def where(session: Session, thing: str) -> set[tuple[str, ...]]:
    return {tuple(r) for r in session.domain.state()["relations"] if r[1] == thing}


def test_a_plural_rule_forbids_each_thing_it_describes_and_no_other(example_session) -> None:  # type: ignore[no-untyped-def]
    said = talk(
        example_session,
        "@spawn block color=red on=table",
        "@spawn block color=blue on=table",
        "@spawn block color=red on=table",
        "don't put the red blocks in the bin",
        "put all the blocks in the bin",
    )
    assert said[0] == "OK, I won't put the red blocks in the bin."
    assert "you told me not to put the red blocks in the bin" in said[-1]
    assert ("in", "block_2", "bin") in where(example_session, "block_2")
    for red in ("block_1", "block_3"):
        assert ("on", red, "table") in where(example_session, red)


def test_a_rule_given_before_its_things_exist_binds_the_ones_that_come(example_session) -> None:  # type: ignore[no-untyped-def]
    said = talk(
        example_session,
        "never put a red block in the bin",
        "@spawn block color=blue on=table",
        "put the blue block in the bin",
        "@spawn block color=red on=table",
        "put the red block in the bin",
        "put the red block in the box",
    )
    assert said[1] == "Done: the blue block is in the bin."
    assert said[2].startswith("I couldn't put the red block in the bin: you told me not to")
    assert said[3] == "Done: the red block is in the box."  # another task on it is allowed


def test_a_rule_on_a_verb_with_no_task_keeps_every_task_off_what_it_names(example_session) -> None:  # type: ignore[no-untyped-def]
    said = talk(
        example_session,
        "do not touch red blocks",
        "@spawn block color=red on=table",
        "@spawn block color=blue on=table",
        "pick up the red block",
        "put the blue block in the box",
    )
    assert "you told me not to touch red blocks" in said[1]
    assert said[2] == "Done: the blue block is in the box."


def test_permission_lifts_a_rule_said_in_the_same_words(example_session) -> None:  # type: ignore[no-untyped-def]
    talk(example_session, "never put red blocks in the box")
    talk(example_session, "you can put red blocks in the box now")
    assert example_session.runtime.prohibited == {}
    said = talk(example_session, "@spawn block color=red on=table", "put the red block in the box")
    assert said == ["Done: the red block is in the box."]


def test_a_trigger_feeding_itself_stops_says_so_once_and_answers_the_next_ring(
    tmp_path: Path,
) -> None:
    session = Session.open(make_domain("bell"), tmp_path / "methods")
    said = talk(session, "each time the bell rings ring the bell", "ring the bell")
    stops = [line for line in said if line.startswith("I stopped answering")]
    assert len(stops) == 1 and "set it off again" in stops[0]
    bell = next(o for o in session.domain.state()["objects"] if o["id"] == "bell")
    assert bell["attributes"]["rings"] == 6  # the person's ring and five answers
    again = talk(session, "ring the bell")
    assert sum(line.startswith("I stopped answering") for line in again) == 1
    assert session.root.idle


def test_a_trigger_on_events_it_does_not_cause_is_never_stopped(tmp_path: Path) -> None:
    session = Session.open(make_domain("bell"), tmp_path / "methods")
    talk(session, "whenever the bell rings lock the brakes")
    for _ in range(7):
        said = talk(session, "@unlock brakes", "ring the bell")
        assert not any(line.startswith("I stopped") for line in said), said
    assert ["locked", "brakes"] in session.domain.state()["relations"]


def test_a_count_of_an_endless_task_counts_its_laps(tmp_path: Path) -> None:
    session = Session.open(make_domain("patrol"), tmp_path / "methods")
    talk(
        session,
        "@place robot 1 1",
        "this is the shed",
        "@place robot 5 1",
        "this is the gate",
        "walk the round",
        "keep driving to the shed and the gate",
    )
    said = talk(session, "try", "yes")
    assert said[-1] == "OK, now I know how to walk the round."
    start = session.domain.clock.now()
    said = talk(session, "walk the round twice", max_ticks=3000)
    twice = session.domain.clock.now() - start
    assert said == ["Done (twice): I am at the gate."] and session.root.idle
    start = session.domain.clock.now()
    talk(session, "walk the round 4 times", max_ticks=3000)
    assert abs((session.domain.clock.now() - start) - 2 * twice) <= 0.25 * twice


def test_the_end_of_a_session_names_each_open_lesson_and_its_steps(empty_session) -> None:  # type: ignore[no-untyped-def]
    talk(empty_session, "@spawn block color=blue on=table", "clear the table", "move home")
    lines = [line.text for line in close(empty_session)]
    assert lines == [
        "I hadn't finished learning how to clear the table, so it is not saved. "
        "The steps you gave me were: move home."
    ]
    assert empty_session.root.idle and not empty_session.awaiting
    assert close(empty_session) == []  # said once
