"""Explain and correct: "how do you ...?", "what are you doing?", "stop", "forget how to ..."."""

from __future__ import annotations

from talking import talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session

TEACH = (
    "@spawn block color=red on=table",
    "put the block away",
    "pick it up",
    "if it is red put it in the bin",
    "if it is blue put it in the box",
    "try",
    "yes",
)


def test_how_do_you_answers_from_the_stored_method(example_session: Session) -> None:
    talk(example_session, *TEACH)
    said = talk(example_session, "how do you put the block away?")
    assert said == [
        "To put a block away, I pick it up, then if it is red I put it in the bin, "
        "then if it is blue I put it in the box."
    ]
    said = talk(example_session, "how do you open the gripper?")
    assert said[0].startswith("That's one of my basic skills.")
    assert talk(example_session, "how do you dance?") == ["I don't know how to dance."]


def test_what_are_you_doing_names_the_running_task(example_session: Session) -> None:
    talk(example_session, "@spawn block color=red on=table")
    example_session.hear("put the red block in the box")
    for _ in range(5):
        example_session.tick()
    example_session.hear("what are you doing?")
    example_session.tick()
    assert example_session.transcript[-1].text.startswith("I'm putting the red block in the box;")
    example_session.run_until_idle()
    assert talk(example_session, "what are you doing?") == ["Nothing at the moment."]


def _busy_session(session: Session) -> Session:
    talk(
        session,
        "@spawn block color=red on=table",
        "whenever you see a blue block put it in the bin",
    )
    session.hear("put the red block in the box")
    for _ in range(5):
        session.tick()
    assert session.busy
    return session


def test_cancel_stops_everything_running(example_session: Session) -> None:
    session = _busy_session(example_session)
    start = len(session.transcript)
    session.respond(f.Cancel())
    assert session.said_since(start) == [
        "Stopped putting the red block in the box and waiting until I see a blue block."
    ]
    assert session.root.children == [] and not session.busy  # the waiting trigger is gone too
    assert not session.domain.kb["gripper"].attributes["moving"]


def test_saying_stop_cancels_everything_running(example_session: Session) -> None:
    session = _busy_session(example_session)
    assert talk(session, "stop") == [
        "Stopped putting the red block in the box and waiting until I see a blue block."
    ]
    assert session.root.children == []


def test_stop_with_nothing_running_says_so(example_session: Session) -> None:
    example_session.respond(f.Cancel())
    assert example_session.said_since(0) == ["I'm not doing anything."]


def test_forget_asks_first_then_removes_the_method_and_its_file(example_session: Session) -> None:
    talk(example_session, *TEACH)
    store = example_session.store
    assert store is not None and store.path("put_away").exists()
    said = talk(example_session, "forget how to put the block away")
    assert said == ["Do you want me to forget how to put the block away?"]
    assert talk(example_session, "no") == ["OK, I still know how to put the block away."]
    assert "put_away" in example_session.methods
    talk(example_session, "forget how to put the block away")
    assert talk(example_session, "yes") == ["OK, I've forgotten how to put the block away."]
    assert "put_away" not in example_session.methods and not store.path("put_away").exists()
    assert talk(example_session, "forget how to open the gripper") == [
        "I can't forget how to open the gripper: it is one of my basic skills."
    ]


def test_yes_no_questions_are_answered_from_the_world(example_session) -> None:  # type: ignore[no-untyped-def]
    from lingua_bt import frames as f
    from lingua_bt.dialogue import explain

    session = example_session
    session.domain.directive("@spawn block color=red on=table")
    block = f.ObjectFrame("block", determiner="the")

    def ask(prop: dict) -> str:  # type: ignore[type-arg]
        return explain.answer(f.Question("yesno", f.Assertion(block, prop)), session)

    assert ask({"adjective": "red"}) == "Yes."
    assert ask({"adjective": "blue"}) == "No."
    assert ask({"preposition": "on", "object": f.ObjectFrame("table", determiner="the")}) == "Yes."
    ball = f.Assertion(f.ObjectFrame("ball", determiner="the"), {"adjective": "red"})
    assert explain.answer(f.Question("yesno", ball), session) == "I can't see a ball."
