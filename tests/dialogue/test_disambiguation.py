"""Disambiguation: one useful question per ambiguous reference, none when it is clear."""

from __future__ import annotations

from talking import questions, talk

from lingua_bt.dialogue.session import Session

TWO = ("@spawn block color=red on=table", "@spawn block color=blue on=table")


def held(session: Session) -> str | None:
    return session.domain.kb["gripper"].attributes["holding"]


def test_ambiguous_reference_asks_which_naming_the_difference(example_session: Session) -> None:
    talk(example_session, *TWO)
    said = talk(example_session, "pick up the block")
    assert said == ["Which block: the red one or the blue one?"]
    assert example_session.state == "answering" and not example_session.busy
    said = talk(example_session, "the red one")
    assert questions(said) == []
    assert held(example_session) == "block_1"
    assert example_session.root.children == []


def test_clear_reference_asks_nothing(example_session: Session) -> None:
    talk(example_session, *TWO)
    said = talk(example_session, "pick up the blue block")
    assert questions(said) == []
    assert held(example_session) == "block_2"


def test_pronoun_after_an_answer_needs_no_second_question(example_session: Session) -> None:
    talk(example_session, *TWO)
    said = talk(example_session, "pick up the block", "the red one", "now put it in the box")
    assert len(questions(said)) == 1
    assert example_session.domain.kb.holds("in", "block_1", "box")
    assert example_session.domain.kb.holds("on", "block_2", "table")


def test_an_answer_that_matches_nothing_asks_again(example_session: Session) -> None:
    talk(example_session, *TWO)
    said = talk(example_session, "pick up the block", "the green one")
    assert said[-2:] == [
        "None of them is the green one.",
        "Which block: the red one or the blue one?",
    ]
    said += talk(example_session, "the blue one")
    assert len(questions(said)) == 2
    assert held(example_session) == "block_2"


def test_answers_narrow_step_by_step(example_session: Session) -> None:
    talk(
        example_session,
        "@spawn block color=red on=table",
        "@spawn block color=red on=table",
        "@spawn block color=blue on=table",
    )
    said = talk(example_session, "pick up the block")
    assert said == ["Which block: the blue one or the red one?"]
    # two red blocks look the same: the robot says so and takes one instead of asking forever
    said = talk(example_session, "the red one")
    assert said[0].startswith("I can see two red blocks that look the same")
    assert held(example_session) == "block_1"


def test_nothing_to_ground_fails_cleanly_without_a_question(example_session: Session) -> None:
    said = talk(example_session, "pick up the ball")
    assert said == ["I couldn't pick up the ball: I can't see a ball."]
    assert example_session.root.children == [] and example_session.state == "normal"


def test_never_mind_drops_the_task(example_session: Session) -> None:
    talk(example_session, *TWO)
    talk(example_session, "pick up the block")
    said = talk(example_session, "never mind")
    assert said == ["OK, I won't pick up the block."]
    assert example_session.root.children == [] and held(example_session) is None


def test_a_new_instruction_replaces_the_question(example_session: Session) -> None:
    talk(example_session, *TWO)
    talk(example_session, "pick up the block")
    said = talk(example_session, "pick up the blue block")
    # the new instruction runs first (it pre-empts the older job), then the question is dropped
    assert said == [
        "Done: the gripper is holding the blue block.",
        "OK, I won't pick up the block.",
    ]
    assert held(example_session) == "block_2"
