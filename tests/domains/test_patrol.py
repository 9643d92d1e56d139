"""The patrol robot: naming places, timed driving, and a 30-minute patrol in simulated time."""

from __future__ import annotations

from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.patrol import Patrol


def name_here(session: Session, name: str) -> None:
    """Run the ``is(this, <name>)`` primitive where the robot stands."""
    action = session.domain.action("is", ["here", name])
    action.setup(runtime=session.runtime)
    action.tick_once()
    assert action.status == Status.SUCCESS


def two_places() -> Session:
    session = Session(Patrol())
    session.domain.directive("@place robot 2 2")
    name_here(session, "kitchen")
    session.domain.directive("@place robot 2 4.8")
    name_here(session, "lounge")
    return session


def drive(place: str) -> f.Task:
    return f.Task("drive_to", "drive", None, (f.ObjectFrame(place, determiner="the"),))


def test_naming_stores_the_current_pose() -> None:
    session = two_places()
    kb = session.domain.kb
    assert kb["kitchen"].position == (2.0, 2.0, 0.0) and kb["lounge"].position == (2.0, 4.8, 0.0)
    assert kb.holds("at", "robot", "lounge") and not kb.holds("at", "robot", "kitchen")


def test_drive_is_a_timed_motion() -> None:
    session = two_places()
    session.respond(drive("kitchen"))
    ticks = session.run_until_idle()
    assert session.domain.kb.holds("at", "robot", "kitchen")
    assert ticks >= 2.8 / 0.5  # 2.8 m at 0.5 m/s, one simulated second per tick


def test_patrol_for_30_minutes_runs_in_simulated_time() -> None:
    session = two_places()
    lap = f.Repeat(None, f.Sequence((drive("kitchen"), drive("lounge"))))
    session.respond(f.ForDuration(1800.0, lap))
    session.run_until_idle()
    clock = session.domain.clock.now()
    assert 1800.0 <= clock <= 1802.0 and session.root.idle


def test_this_grounds_to_where_the_robot_is() -> None:
    session = two_places()
    session.domain.directive("@place robot 3 3")
    start = len(session.transcript)
    session.hear("this is the lounge")  # the lounge exists: naming it again moves it, if agreed
    session.run_until_idle()
    assert session.said_since(start) == [
        "I know the lounge already, somewhere else. Shall I move it here?"
    ]
    session.hear("yes")
    session.run_until_idle()
    assert session.said_since(start)[-1] == "OK, the lounge is here now."
    assert session.domain.kb["lounge"].position == (3.0, 3.0, 0.0)


def test_saying_this_is_names_a_new_place_where_the_robot_stands() -> None:
    session = Session(Patrol())
    session.domain.directive("@place robot 3 7")
    session.hear("this is the kitchen")
    session.run_until_idle()
    assert session.said_since(0) == ["OK, this is the kitchen."]  # not "I can't see a kitchen."
    kitchen = session.domain.kb["kitchen"]
    assert kitchen.type == "place" and kitchen.position == (3.0, 7.0, 0.0)


def test_a_name_argument_is_passed_through_ungrounded() -> None:
    """The Subtree does not ground an argument of a ``name`` parameter: the noun becomes the id."""
    session = Session(Patrol())
    task = f.Task("is", "be", None, (f.ObjectFrame("this"), f.ObjectFrame("living room")))
    session.respond(task)
    session.run_until_idle()
    kb = session.domain.kb
    assert kb["living_room"].position == kb["robot"].position
    session.domain.directive("@place robot 8 8")
    session.respond(drive("living room"))
    session.run_until_idle()
    assert kb.holds("at", "robot", "living_room")


def test_naming_a_thing_that_is_not_a_place_fails_clearly() -> None:
    session = Session(Patrol())
    session.respond(f.Task("is", "be", None, (f.ObjectFrame("this"), f.ObjectFrame("robot"))))
    session.run_until_idle()
    assert session.said_since(0) == ["The robot is not a place I can move."]
