"""The lesson flow of issue 11: steps that run, corrections, tries after a failure, recursion,
the person's words in questions. Corrections are handed over as the frames the parser gives."""

from __future__ import annotations

from talking import questions, talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.patrol import Patrol

PICK_UP = ("open your gripper", "move to the block", "close your gripper", "move home")


def the(noun: str) -> f.ObjectFrame:
    return f.ObjectFrame(noun, determiner="the", text=f"the {noun}")


def move_to(noun: str) -> f.Task:
    return f.Task("move_to", "move", None, (the(noun),), text=f"move to the {noun}")


def correct(session: Session, frame: f.Frame) -> list[str]:
    start = len(session.transcript)
    session.respond(frame)
    session.run_until_idle()
    return session.said_since(start)


def body_nouns(session: Session, label: str) -> set[str]:
    body = session.methods.overloads(label)[0].body
    assert body is not None
    return {x.noun for x in f.walk(body) if isinstance(x, f.ObjectFrame)}


# --- nested lessons only for steps that run -------------------------------------------------
def test_a_step_under_a_false_condition_is_recorded_not_run_and_asks_nothing(
    example_session: Session,
) -> None:
    """The issue's case: taught on a blue block, "if it is red put it in the bin" with put_in
    unknown asks nothing and drops nothing into the bin; the lesson can be finished."""
    session = example_session
    session.methods.remove("put_in")  # the robot knows pick_up only
    talk(session, "@spawn block color=blue on=table")
    said = talk(session, "put the blue block away", "pick it up", "if it is red put it in the bin")
    assert said == ["How do I put the blue block away?"]
    said = talk(session, "try")
    assert said == ["Did I finish the task?"]  # the red branch was not taken: nothing asked
    assert not session.domain.kb.holds("in", "block_1", "bin")
    assert talk(session, "yes") == ["OK, now I know how to put the blue block away."]
    method = session.methods.overloads("put_away")[0]
    assert isinstance(method.body, f.Sequence) and isinstance(method.body.children[1], f.If)


def test_an_unknown_task_in_a_later_step_is_taught_when_the_try_gets_there(
    example_session: Session,
) -> None:
    session = example_session
    talk(session, "@spawn block color=red on=table")
    said = talk(session, "stash the block", "pick it up", "drop it in the box")
    assert (
        said[-1]
        == "I don't know how to drop it in the box yet: I'll ask you when I get to that step."
    )
    said = talk(session, "try")
    assert questions(said) == ["How do I drop the red block in the box?"]
    assert session.domain.kb["gripper"].attributes["holding"] == "block_1"  # pick it up ran
    said = talk(session, "move to the box", "open your gripper", "try", "yes")
    assert said[-2:] == [
        "OK, now I know how to drop the red block in the box.",
        "Did I finish the task?",
    ]
    assert talk(session, "yes") == ["OK, now I know how to stash the block."]
    assert session.domain.kb.holds("in", "block_1", "box")


def test_the_first_step_asks_at_once_as_in_the_paper(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table")
    assert talk(empty_session, "put the block away", "pick it up") == [
        "How do I put the block away?",
        "How do I pick it up?",
    ]


# --- corrections ----------------------------------------------------------------------------
def test_no_replaces_the_last_step_and_says_so(empty_session: Session) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", *PICK_UP[:1])
    talk(session, "move to the bin")
    said = correct(session, f.Correction("replace", move_to("block"), says_no=True))
    assert said == ["OK, not 'move to the bin' but 'move to the block'."]
    talk(session, *PICK_UP[2:], "try", "yes")
    assert session.domain.kb["gripper"].attributes["holding"] == "block_1"
    assert "bin" not in body_nouns(session, "pick_up")


def test_undo_that_drops_the_last_step_and_is_never_learned(empty_session: Session) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", *PICK_UP[:1])
    talk(session, "move to the box")
    assert correct(session, f.Correction("drop")) == ["OK, I've dropped 'move to the box'."]
    talk(session, *PICK_UP[1:], "try", "yes")
    assert session.methods.labels().count("undo") == 0
    assert "box" not in body_nouns(session, "pick_up")
    assert session.store is not None and session.store.labels() == ["pick_up"]


def test_start_again_drops_every_step(empty_session: Session) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", "move home")
    said = correct(session, f.Correction("restart"))
    assert said == ["OK, let's start again. How do I pick up the block?"]
    talk(session, *PICK_UP, "try", "yes")
    assert len(session.methods.overloads("pick_up")[0].step_parameters()) == 4


def test_a_correction_with_nothing_to_correct_says_so(empty_session: Session) -> None:
    assert correct(empty_session, f.Correction("drop")) == [
        "There's no step to change: I'm not learning anything right now."
    ]
    talk(empty_session, "@spawn block color=red on=table", "pick up the block")
    assert correct(empty_session, f.Correction("drop")) == [
        "You haven't told me any steps of how to pick up the block yet."
    ]


def test_no_with_a_step_after_did_i_finish_means_not_yet_and_do_this(
    empty_session: Session,
) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", *PICK_UP[:3], "try")
    home = f.Task("move", "move", None, (f.ObjectFrame("home", text="home"),), text="move home")
    correct(session, f.Correction("replace", home, says_no=True))
    talk(session, "try", "yes")
    assert len(session.methods.overloads("pick_up")[0].step_parameters()) == 4


# --- a try that fails -----------------------------------------------------------------------
def test_after_a_failed_try_a_step_can_be_replaced_and_the_try_goes_on_from_it(
    empty_session: Session,
) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", "open your gripper")
    said = talk(session, "move to the ball", "try")
    assert said[-1].startswith("That didn't work at 'move to the ball': I can't see a ball.")
    assert correct(session, f.Correction("replace", move_to("block"))) == [
        "OK, not 'move to the ball' but 'move to the block'."
    ]
    said = talk(session, "close your gripper", "move home", "try")
    assert said == ["Did I finish the task?"]
    talk(session, "yes")
    assert session.domain.kb["gripper"].attributes["holding"] == "block_1"
    assert "ball" not in body_nouns(session, "pick_up")


def test_after_a_failed_try_a_new_step_goes_before_the_failed_one(empty_session: Session) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", "open your gripper")
    talk(session, "move to the ball", "try")
    said = correct(session, f.Correction("drop"))
    assert said == ["OK, I've dropped 'move to the ball'."]
    talk(session, "move to the block", "close your gripper", "move home", "try", "yes")
    assert session.domain.kb["gripper"].attributes["holding"] == "block_1"


def test_a_step_given_after_a_failure_is_done_before_the_failed_step() -> None:
    session = Session(Patrol())
    talk(session, "@place robot 4 4", "this is the kitchen", "@place robot 1 1")
    talk(session, "tour", "drive to the kitchen", "drive to the cellar", "try")
    said = talk(session, "@place robot 7 7", "this is the cellar")
    assert said == ["OK, first 'this is the cellar', then 'drive to the cellar'."]
    said = talk(session, "try")
    assert said == ["OK, this is the cellar.", "Did I finish the task?"]


# --- recursion ------------------------------------------------------------------------------
def test_a_step_that_runs_the_task_being_taught_is_refused_with_a_reason(
    example_session: Session,
) -> None:
    session = example_session
    talk(session, "@spawn block color=red on=table", "juggle the block", "pick it up")
    said = talk(session, "juggle it")
    assert said == [
        "I can't make 'juggle it' a step of how to juggle the block: I'd have to juggle the "
        "block again inside itself and would never finish. To repeat steps, say "
        "'repeatedly ...' or '... until ...'."
    ]
    talk(session, "put it in the box", "try", "yes")
    assert session.domain.kb.holds("in", "block_1", "box")


# --- the person's words ---------------------------------------------------------------------
def patrol_with_three_places() -> Session:
    session = Session(Patrol())
    for name, x, y in (("garage", 1, 1), ("office", 5, 1), ("hallway", 5, 5)):
        talk(session, f"@place robot {x} {y}", f"this is the {name}")
    return session


def test_a_nested_lesson_for_a_list_is_taught_on_its_first_item_in_the_base_form() -> None:
    """The issue's patrol: "keep going to the garage, the office and the hallway" asks "How do I go
    to the garage?" and go_to is generalised, so the patrol leaves the garage."""
    session = patrol_with_three_places()
    said = talk(session, "patrol", "keep going to the garage, the office and the hallway")
    assert said == ["How do I patrol?", "How do I go to the garage?"]
    talk(session, "drive to the garage", "try", "yes", "try", "yes")
    go_to = session.methods.overloads("go_to")[0]
    assert go_to.words == "go to the garage" and go_to.step_parameters() == [["x"]]
    assert session.domain.kb.holds("at", "robot", "hallway")  # one lap, ending in the hallway
    talk(session, "go to the office")
    assert session.domain.kb.holds("at", "robot", "office")


def test_a_method_that_ignores_its_argument_says_so() -> None:
    session = Session(Patrol())
    talk(session, "@place robot 2 2", "this is the kitchen", "@place robot 6 6")
    talk(session, "this is the lounge", "@place robot 9 1")
    said = talk(session, "visit the kitchen", "drive to the lounge", "try", "yes")
    assert said[-2:] == [
        "OK, now I know how to visit the kitchen.",
        "None of the steps depends on the kitchen, so I'll do the same for any place.",
    ]


def test_the_issues_corrections_in_words(empty_session: Session) -> None:
    session = empty_session
    talk(session, "@spawn block color=red on=table", "pick up the block", "open your gripper")
    assert talk(session, "move to the bin", "no, move to the block") == [
        "OK, not 'move to the bin' but 'move to the block'."
    ]
    assert talk(session, "move to the box", "actually, undo that") == [
        "OK, I've dropped 'move to the box'."
    ]
    assert talk(session, "move home", "that's wrong, close your gripper") == [
        "OK, not 'move home' but 'close your gripper'."
    ]
    talk(session, "move home", "try", "yes")
    assert session.domain.kb["gripper"].attributes["holding"] == "block_1"
    assert session.store is not None and session.store.labels() == ["pick_up"]  # no "undo"
    assert {"bin", "box"}.isdisjoint(body_nouns(session, "pick_up"))


def test_a_step_that_calls_back_through_a_known_method_is_refused(
    example_session: Session,
) -> None:
    """stash (known) calls tidy; teaching tidy a new way with "stash it" would be a ring."""
    from lingua_bt.memory.method import Method, Parameter

    session = example_session
    x = f.Param("x", "block")
    stash = Method(
        "stash",
        (Parameter("x", "block"),),
        body=f.Task("tidy", "tidy", None, (x,)),
        learned=True,
        words="stash the block",
    )
    session.methods.add(stash)
    talk(session, "@spawn block color=red on=table", "tidy the block", "pick it up")
    said = talk(session, "stash it")
    assert len(said) == 1 and said[0].startswith("I can't learn to tidy the block that way:")
    assert "never finish" in said[0]
