"""Dialogue state: what "it" and "the other one" mean, answers to "which one?", rules lifted."""

from __future__ import annotations

from talking import questions, talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.patrol import Patrol

TWO = ("@spawn block color=red on=table", "@spawn block color=blue on=table")
ALIKE = (
    "@spawn block color=red on=table at=0.0,0.2",
    "@spawn block color=red on=table at=0.0,-0.2",
)


def held(session: Session) -> str | None:
    return session.domain.kb["gripper"].attributes["holding"]


def say(session: Session, frame: f.Frame) -> list[str]:
    start = len(session.transcript)
    session.respond(frame)
    session.run_until_idle()
    return session.said_since(start)


def block(*adjectives: str, noun: str = "block") -> f.ObjectFrame:
    return f.ObjectFrame(noun, tuple(adjectives), "the", text=" ".join(("the", *adjectives, noun)))


def pick_up(thing: f.Frame) -> f.Task:
    return f.Task("pick_up", "pick", "up", (thing,), text="")


# --- "it" and "the other one" ---------------------------------------------------------------
def test_it_is_what_the_robot_last_acted_on(example_session: Session) -> None:
    """The issue's case: after "pick up the other one", "put it in the box" asks nothing."""
    session = example_session
    talk(session, *TWO, "pick up the red block", "put it in the bin")
    said = say(session, pick_up(block("other", noun="one")))
    assert questions(said) == [] and held(session) == "block_2"
    said = talk(session, "put it in the box")
    assert questions(said) == []
    assert session.domain.kb.holds("in", "block_2", "box")
    assert session.domain.kb.holds("in", "block_1", "bin")


def test_the_other_block_after_a_question(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "pick up the block", "the blue one", "put it in the box")
    said = say(session, pick_up(block("other")))
    assert questions(said) == [] and held(session) == "block_1"


# --- answers to "which one?" ----------------------------------------------------------------
def test_a_bare_property_word_answers(example_session: Session) -> None:
    talk(example_session, *TWO, "pick up the block")
    said = talk(example_session, "red")  # not "None of them is red."
    assert questions(said) == [] and held(example_session) == "block_1"


def test_a_colour_that_is_also_a_verb_answers_too(example_session: Session) -> None:
    talk(example_session, *TWO, "pick up the block")
    said = talk(example_session, "blue")  # "to blue" is a verb; here it answers "which block?"
    assert questions(said) == [] and held(example_session) == "block_2"


def test_things_that_look_alike_are_asked_for_by_position(example_session: Session) -> None:
    talk(example_session, *ALIKE)
    said = talk(example_session, "pick up the block")
    assert said == ["Which block: the left one or the right one?"]  # the arm looks along +x
    talk(example_session, "the right one")
    assert held(example_session) == "block_2"


def test_left_and_nearest_pick_by_position_in_the_world(example_session: Session) -> None:
    talk(example_session, *TWO, "pick up the block")
    assert held(example_session) is None
    talk(example_session, "the nearest one")  # block_1 (x=-0.4) vs block_2 (x=-0.2): nearer home
    assert held(example_session) == "block_2"


def test_the_first_and_the_last_one_are_places_in_the_question(example_session: Session) -> None:
    talk(example_session, *TWO, "@spawn block color=green on=table", "pick up the block")
    assert example_session.transcript[-1].text == (
        "Which block: the red one, the blue one or the green one?"
    )
    talk(example_session, "the last one")
    assert held(example_session) == "block_3"


def test_both_and_all_of_them_do_the_task_for_every_candidate(example_session: Session) -> None:
    talk(example_session, *TWO, "put the block in the box")
    said = talk(example_session, "both")
    assert questions(said) == []
    assert all(example_session.domain.kb.holds("in", b, "box") for b in ("block_1", "block_2"))
    talk(example_session, "@spawn block color=red on=table", "@spawn block color=blue on=table")
    talk(example_session, "put the block in the bin", "all of them")
    assert all(example_session.domain.kb.holds("in", b, "bin") for b in ("block_3", "block_4"))


def test_both_with_three_candidates_is_refused_and_asked_again(example_session: Session) -> None:
    talk(example_session, *TWO, "@spawn block color=green on=table", "pick up the block")
    said = talk(example_session, "both")
    assert said == [
        "I can see three blocks, not two.",
        "Which block: the red one, the blue one or the green one?",
    ]


def test_any_of_them_lets_the_robot_choose(example_session: Session) -> None:
    talk(example_session, *TWO, "pick up the block")
    said = talk(example_session, "any of them")
    assert questions(said) == [] and held(example_session) == "block_1"


def test_the_nearest_place_in_the_patrol_world() -> None:
    session = Session(Patrol())
    talk(session, "@place robot 2 2", "this is the kitchen", "@place robot 8 8", "this is the hall")
    talk(session, "@place robot 7 6", "drive to the place")
    assert session.transcript[-1].text == "Which place: the kitchen or the hall?"
    talk(session, "the nearest one")
    assert session.domain.kb.holds("at", "robot", "hall")


# --- negative descriptions ------------------------------------------------------------------
def test_the_block_that_is_not_red(example_session: Session) -> None:
    said = talk(example_session, *TWO, "pick up the block that isn't red")
    assert questions(said) == [] and held(example_session) == "block_2"


def test_a_description_with_a_negated_adjective_grounds_to_the_others(
    example_session: Session,
) -> None:
    non_red = f.ObjectFrame(
        "block", (), "the", negated_adjectives=("red",), text="the non-red block"
    )
    talk(example_session, *TWO)
    say(example_session, pick_up(non_red))
    assert held(example_session) == "block_2"


# --- rules ----------------------------------------------------------------------------------
def touch(thing: f.Frame) -> f.Task:
    return f.Task("touch", "touch", None, (thing,), text="touch the red block")


def test_you_can_touch_it_now_lifts_the_prohibition(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "do not touch the red block")
    assert talk(session, "pick up the red block") == [
        "I couldn't pick up the red block: you told me not to touch the red block."
    ]
    assert say(session, f.Permit(touch(block("red")))) == ["OK, I may touch the red block again."]
    talk(session, "pick up the red block")
    assert held(session) == "block_1"
    assert say(session, f.Permit(touch(block("red")))) == [
        "You didn't tell me not to touch the red block."
    ]


def test_forget_that_rule_lifts_the_last_prohibition(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "do not touch the red block")
    assert say(session, f.Forget(None, "rule")) == [
        "OK, I've forgotten that I mustn't touch the red block."
    ]
    talk(session, "pick up the red block")
    assert held(session) == "block_1"
    assert say(session, f.Forget(None, "rule")) == ["You haven't given me any rule to forget."]


def test_forget_that_means_the_newest_thing_taught(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "shelve the red block", "pick it up", "put it in the box", "try", "yes")
    talk(session, "do not touch the blue block")
    assert say(session, f.Forget(None, "that")) == [
        "OK, I've forgotten that I mustn't touch the blue block."
    ]
    assert say(session, f.Forget(None, "that")) == [
        "Do you want me to forget how to shelve the red block?"
    ]
    assert talk(session, "yes") == ["OK, I've forgotten how to shelve the red block."]
    assert "shelve" not in session.methods
    assert session.store is not None and not session.store.path("shelve").exists()


def test_forget_the_last_lesson(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "shelve the red block", "pick it up", "put it in the box", "try", "yes")
    talk(session, "do not touch the blue block")  # a rule, not a lesson
    assert say(session, f.Forget(None, "lesson")) == [
        "Do you want me to forget how to shelve the red block?"
    ]
    assert talk(session, "no") == ["OK, I still know how to shelve the red block."]
    assert "shelve" in session.methods


# --- the same, in words ----------------------------------------------------------------------
def test_the_issues_dialogue_state_cases_in_words(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "pick up the red block", "put it in the bin")
    said = talk(session, "pick up the other one", "put it in the box")
    assert questions(said) == []
    assert session.domain.kb.holds("in", "block_2", "box")
    talk(session, "@spawn block color=green on=table", "do not touch the green block")
    assert talk(session, "you can touch the green block now") == [
        "OK, I may touch the green block again."
    ]
    assert session.runtime.prohibited == {} and session.root.children == []  # nothing started
    talk(session, "do not touch the green block")
    assert talk(session, "forget that rule") == [
        "OK, I've forgotten that I mustn't touch the green block."
    ]


def test_you_can_with_no_rule_against_it_is_a_polite_instruction(
    example_session: Session,
) -> None:
    talk(example_session, *TWO, "you can pick up the blue block")
    assert held(example_session) == "block_2"


def test_forget_that_and_the_last_lesson_in_words(example_session: Session) -> None:
    session = example_session
    talk(session, *TWO, "shelve the red block", "pick it up", "put it in the box", "try", "yes")
    assert talk(session, "forget the last lesson") == [
        "Do you want me to forget how to shelve the red block?"
    ]
    assert talk(session, "no") == ["OK, I still know how to shelve the red block."]
    assert (
        talk(session, "forget that", "yes")[-1] == "OK, I've forgotten how to shelve the red block."
    )
