"""Constructs that must do what they say in a session: existentials with an adjective and a
relation, corrections outside a lesson, "stop V-ing", "wait" (qa2 findings, issue 9)."""

from __future__ import annotations

from talking import talk

from lingua_bt import frames as f
from lingua_bt.dialogue.scoring import WorldScorer
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.language.parser import ParseContext


def _condition(session: Session, text: str) -> f.Frame:
    context = ParseContext(scorer=WorldScorer(session.methods, session.domain.kb))
    frame = session.parser.parse(text, context).frame
    assert isinstance(frame, (f.If, f.While)), frame
    return frame.condition


def test_the_world_scorer_keeps_the_noun_of_an_existential(example_session: Session) -> None:
    """ "there is a green block in the box": a green block, not "a green" and a verb "block"."""
    talk(example_session, "@spawn block color=green on=table")
    for text in (
        "if there is a green block on the table, move home",
        "while there is a green block on the table put it in the bin",
        "if there is a green block in the box, open your gripper",
    ):
        condition = _condition(example_session, text)
        assert isinstance(condition, f.Assertion)
        assert isinstance(condition.subject, f.ObjectFrame)
        assert (condition.subject.noun, condition.subject.adjectives) == ("block", ("green",))


def test_an_existential_condition_acts_as_the_question_answers(example_session: Session) -> None:
    session = example_session
    talk(session, "@spawn block color=green on=table", "@spawn block color=blue on=table")
    assert talk(session, "is there a green block on the table?") == ["Yes."]
    said = talk(session, "if there is a green block on the table, put the blue block in the box")
    assert said == ["Done: the blue block is in the box."]
    assert talk(session, "is there a green block in the box?") == ["No."]
    said = talk(session, "if there is a green block in the box, put the green block in the bin")
    assert said == ["Nothing needed doing."]
    said = talk(session, "while there is a green block on the table, put it in the bin")
    assert said == ["Done: the green block is in the bin."]
    assert session.domain.kb.holds("in", "block_1", "bin")


def test_a_correction_outside_a_lesson_replaces_the_running_job(example_session: Session) -> None:
    session = example_session
    talk(session, "@spawn block color=green on=table", "@spawn block color=blue on=table")
    start = len(session.transcript)
    session.hear("put the green block in the box")
    for _ in range(3):
        session.tick()  # under way, not finished
    assert session.busy
    talk(session, "actually, put the blue block in the bin instead")
    said = session.said_since(start)
    assert said[0] == "OK, I've stopped putting the green block in the box; I'll do that instead."
    assert said[-1] == "Done: the blue block is in the bin."
    kb = session.domain.kb
    assert kb.holds("in", "block_2", "bin") and not kb.holds("in", "block_1", "box")
    assert session.root.idle


def test_a_correction_leaves_a_waiting_trigger_alone(example_session: Session) -> None:
    session = example_session
    talk(session, "whenever you see a green block put it in the bin")
    talk(session, "@spawn block color=blue on=table")
    said = talk(session, "actually, put the blue block in the box")
    assert said == ["Done: the blue block is in the box."]
    assert talk(session, "@spawn block color=green on=table") == [
        "Done: the green block is in the bin."
    ]


def test_a_correction_without_an_instruction_outside_a_lesson_says_so(
    example_session: Session,
) -> None:
    assert talk(example_session, "scratch that") == [
        "There's no step to change: I'm not learning anything right now."
    ]


def test_stop_v_ing_cancels_only_the_job_doing_that(example_session: Session) -> None:
    session = example_session
    talk(session, "whenever you see a green block put it in the bin")
    talk(session, "whenever you see a blue block put it in the box")
    assert talk(session, "cease putting blocks in the bin") == [
        "Stopped putting blocks in the bin."
    ]
    talk(session, "@spawn block color=green on=table", "@spawn block color=blue on=table")
    kb = session.domain.kb
    assert kb.holds("on", "block_1", "table") and kb.holds("in", "block_2", "box")
    assert talk(session, "stop picking up blocks") == ["I'm not picking up blocks."]


def test_stop_v_ing_cancels_a_running_job(example_session: Session) -> None:
    session = example_session
    talk(session, "@spawn block color=green on=table")
    session.hear("put the green block in the box")
    for _ in range(3):
        session.tick()
    assert talk(session, "quit putting the green block in the box") == [
        "Stopped putting the green block in the box."
    ]
    assert session.root.idle and not session.domain.kb.holds("in", "block_1", "box")


def test_thats_enough_stops_a_waiting_trigger(example_session: Session) -> None:
    session = example_session
    talk(session, "whenever you see a block put it in the bin")
    assert talk(session, "that's enough") == ["Stopped waiting until I see a block."]
    assert talk(session, "@spawn block color=red on=table") == []


def test_wait_until_waits_for_the_world_then_goes_on() -> None:
    """ "wait until C and then A" in the bell domain: nothing happens until C, then A."""
    session = Session(make_domain("bell"))
    session.hear("wait until the brakes are not locked and then ring the bell")
    for _ in range(50):
        session.tick()
    kb = session.domain.kb
    assert session.busy and kb["bell"].attributes.get("rings", 0) == 0
    session.domain.directive("@unlock brakes")
    session.run_until_idle(5000)
    assert kb["bell"].attributes["rings"] == 1
    assert session.root.idle


def test_every_domain_knows_wait() -> None:
    for name in ("tabletop", "patrol", "bell", "household"):
        session = Session(make_domain(name))
        assert talk(session, "wait for 3 seconds") == ["Done: the three seconds are up."], name
