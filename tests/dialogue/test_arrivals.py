"""Arrivals: "when / once / whenever you reach X", "until you get to X" (issue 9).

An arrival is the robot coming to be at X: the condition "you are at X" as a change. It holds when
the robot arrived since the watcher began, or is there already; a trigger on it is never a step."""

from __future__ import annotations

import pytest
from talking import talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.language.parser import parse
from lingua_bt.trees.conditions import evaluate

PLACES = ((2, 2, "kitchen"), (2, 3.4, "hallway"), (2, 4.8, "lounge"), (7, 7, "office"))


def patrol(x: float = 5, y: float = 5) -> Session:
    session = Session(make_domain("patrol"))
    for px, py, name in PLACES:
        talk(session, f"@place robot {px} {py}", f"this is the {name}")
    talk(session, f"@place robot {x} {y}")
    return session


def at(session: Session, place: str) -> bool:
    return session.domain.kb.holds("at", "robot", place)


def office() -> f.ObjectFrame:
    return f.ObjectFrame("office", determiner="the", text="the office")


def arrival(place: f.Frame) -> f.Assertion:
    return f.Assertion(f.Agent(), {"preposition": "at", "object": place}, event=True)


@pytest.mark.parametrize(
    ("text", "persistent"),
    [
        ("when you reach the office drive to the kitchen", False),
        ("once you get to the office drive to the kitchen", False),
        ("as soon as you arrive at the office, drive to the kitchen", False),
        ("when you get back to the office drive to the kitchen", False),
        ("once you come back to the office then drive to the kitchen", False),
        ("whenever you reach the office drive to the kitchen", True),
        ("every time you arrive at the office drive to the kitchen", True),
        ("whenever you return to the office drive to the kitchen", True),
    ],
)
def test_an_arrival_clause_is_a_trigger_on_being_at_the_place(text: str, persistent: bool) -> None:
    frame = parse(text).frame
    assert isinstance(frame, f.When), frame
    assert frame.persistent is persistent
    assert isinstance(frame.condition, f.Assertion) and frame.condition.event
    assert frame.condition.subject == f.Agent()
    assert frame.condition.property["preposition"] == "at"
    assert frame.condition.property["object"].noun == "office"
    # the very condition "you are at the office" gives, said as a change
    state = parse("when you are at the office drive to the kitchen").frame
    assert isinstance(state, f.When)
    said = {k: v for k, v in frame.condition.property.items() if k != "arrival"}
    assert said == state.condition.property  # the words said are kept under "arrival"
    assert frame.condition.subject == state.condition.subject


@pytest.mark.parametrize(
    "text",
    ["drive to the kitchen until you reach the office", "patrol until you get to the office"],
)
def test_until_an_arrival_is_a_loop_condition(text: str) -> None:
    frame = parse(text).frame
    assert isinstance(frame, f.Until), frame
    condition = frame.condition
    assert isinstance(condition, f.Assertion) and condition.event
    assert condition.subject == f.Agent() and condition.property["preposition"] == "at"


@pytest.mark.parametrize(
    "text", ["when you get the cup bring it to me", "once you return the book come home"]
)
def test_the_same_verbs_with_a_thing_stay_the_step_before(text: str) -> None:
    assert isinstance(parse(text).frame, f.Sequence)


def test_an_arrival_holds_after_arriving_or_being_there_of_the_place() -> None:
    session = patrol()
    kb = session.domain.kb
    since = kb.events.cursor
    assert not evaluate(arrival(office()), kb, since).holds
    talk(session, "drive to the office")
    outcome = evaluate(arrival(office()), kb, since)
    assert outcome.holds and outcome.referents == ("office",) and outcome.events
    later = evaluate(arrival(office()), kb, kb.events.cursor)  # no new arrival: still there
    assert later.holds and not later.events


def test_when_you_reach_fires_on_arrival_only_and_is_never_a_step() -> None:
    session = patrol()
    assert talk(session, "when you reach the office drive to the kitchen") == []
    assert not at(session, "office")  # it did not go there to make it true
    said = talk(session, "drive to the office")
    assert said == ["Done: I am at the office.", "Done: I am at the kitchen."]
    assert at(session, "kitchen") and not session.root.children  # one shot: gone


def test_whenever_fires_once_per_arrival_not_while_staying() -> None:
    session = patrol()
    talk(session, "whenever you reach the office drive to the lounge")
    talk(session, "drive to the office", "drive to the office")
    # the second drive starts at the lounge: a second arrival, a second firing
    assert session.said_since(0).count("Done: I am at the lounge.") == 2
    talk(session, "@place robot 7 7")
    assert session.said_since(0).count("Done: I am at the lounge.") == 3


def test_said_at_the_place_a_one_shot_fires_at_once_and_an_until_has_nothing_to_do() -> None:
    session = patrol(7, 7)
    assert talk(session, "drive to the kitchen until you reach the office") == [
        "Nothing needed doing."
    ]
    talk(session, "once you get to the office drive to the lounge")
    assert at(session, "lounge")


def test_until_an_arrival_passed_on_the_way_stops_there() -> None:
    session = patrol()
    talk(session, "drive to the kitchen and the lounge until you get to the hallway")
    assert at(session, "hallway")
