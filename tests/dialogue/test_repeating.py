"""Repeating the last instruction ("do it again", "once more", ...): issue 9, docs/semantics.md.

The wordings are parsed as a ``Redo`` of the person's last instruction; the session reruns that
whole instruction as a redo and says what it does; in a lesson the last step is repeated."""

from __future__ import annotations

import pytest
from talking import talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.language.parser import parse


def bell_session() -> Session:
    session = Session(make_domain("bell"))
    talk(session, "@unlock brakes", "@place robot 6 5")
    return session


def rings(session: Session) -> int:
    return int(session.domain.kb["bell"].attributes["rings"])


@pytest.mark.parametrize(
    ("text", "times"),
    [
        ("do it again", 1),
        ("do that again", 1),
        ("again", 1),
        ("Again!", 1),
        ("once more", 1),
        ("one more time", 1),
        ("repeat that", 1),
        ("do the same again", 1),
        ("do this once more please", 1),
        ("do it twice more", 2),
        ("do that three more times", 3),
    ],
)
def test_each_wording_is_a_redo_of_the_last_instruction(text: str, times: int) -> None:
    assert parse(text).frame == f.Redo(times)


@pytest.mark.parametrize(
    "text", ["ring the bell again", "ring the bell once more", "start again", "do it"]
)
def test_inside_a_longer_utterance_the_words_keep_their_old_reading(text: str) -> None:
    frame = parse(text).frame
    assert frame is not None and not isinstance(frame, f.Redo)


def test_a_redo_survives_the_json_contract() -> None:
    frame = f.Redo(2)
    assert f.frame_from_dict(frame.to_dict()) == frame
    with pytest.raises(ValueError, match="at least once"):
        f.Redo(0)


@pytest.mark.parametrize("wording", ["do it again", "once more", "repeat that", "one more time"])
def test_the_last_instruction_runs_again_and_the_robot_says_so(wording: str) -> None:
    session = bell_session()
    talk(session, "ring the bell")
    said = talk(session, wording)
    assert rings(session) == 2  # a redo: the bell has rung already, it is rung again
    assert said == ["Again: ring the bell.", "Done: the bell has rung."]
    assert session.root.idle


def test_twice_more_runs_it_twice_and_a_repeat_is_not_the_new_last_instruction() -> None:
    session = bell_session()
    talk(session, "ring the bell")
    assert talk(session, "do it twice more")[0] == "Twice more: ring the bell."
    assert rings(session) == 3
    talk(session, "again")
    assert rings(session) == 4  # still the bell once, not the two of "twice more"


def test_with_no_instruction_yet_the_robot_says_so_and_does_nothing() -> None:
    session = bell_session()
    said = talk(session, "do it again")
    assert said == ["There is nothing to do again: you haven't asked me to do anything yet."]
    assert rings(session) == 0 and not session.root.children


def test_questions_and_told_facts_are_not_the_instruction_repeated() -> None:
    session = bell_session()
    talk(session, "ring the bell", "is the bell ringing?", "this is the kitchen")
    talk(session, "again")
    assert rings(session) == 2


def test_the_whole_last_instruction_is_repeated_with_its_control() -> None:
    session = bell_session()
    talk(session, "lock the brakes and then unlock the brakes and ring the bell")
    assert talk(session, "do that again")[-1] == "Done: the bell has rung."
    assert rings(session) == 2 and not session.domain.kb.holds("locked", "brakes")


def test_a_taught_task_whose_effects_hold_is_done_again() -> None:
    session = Session(make_domain("tabletop"))
    talk(session, "@spawn block color=red on=table")
    talk(session, "pick up the red block", "open your gripper", "move to the block")
    talk(session, "close your gripper", "move home", "try", "yes")
    assert session.domain.kb.holds("holding", "gripper", "block_1")
    assert session.methods.overloads("pick_up")
    said = talk(session, "repeat that")
    assert said[0] == "Again: pick up the red block."
    assert "already" not in said[-1]  # not skipped for its effects holding
    assert session.domain.kb.holds("holding", "gripper", "block_1")


def test_in_a_lesson_it_repeats_the_last_step_given() -> None:
    session = bell_session()
    assert talk(session, "ding") == ["How do I ding?"]
    assert talk(session, "do it again") == [
        "There is no step to do again: you haven't told me any steps of how to ding yet."
    ]
    talk(session, "ring the bell")
    assert talk(session, "do it again") == ["Again: ring the bell."]
    talk(session, "try", "yes")
    (method,) = session.methods.overloads("ding")
    assert method.body is not None
    steps = [x for x in f.walk(method.body) if isinstance(x, f.Task)]
    assert [s.name for s in steps] == ["ring", "ring"]
    assert "again" in steps[1].adverbs  # the repeated step always rings
    before = rings(session)
    talk(session, "ding again")
    assert rings(session) == before + 2
