"""What is taught persists: named places and told facts beside the methods; forgetting asks."""

from __future__ import annotations

from pathlib import Path

import yaml
from talking import questions, talk

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.patrol import Patrol
from lingua_bt.domains.tabletop import Tabletop


def named(tmp_path: Path) -> Session:
    session = Session.open(Patrol(), tmp_path)
    said = talk(session, "@place robot 2 2", "this is the kitchen", "@place robot 2 5")
    said += talk(session, "this is the living room")
    assert said == ["OK, this is the kitchen.", "OK, this is the living room."]
    return session


def test_named_places_are_kept_beside_the_methods_and_reload(tmp_path: Path) -> None:
    named(tmp_path)
    doc = yaml.safe_load((tmp_path / "world" / "patrol.yaml").read_text())
    assert doc["format"] == 1 and [p["id"] for p in doc["places"]] == ["kitchen", "living_room"]
    again = Session.open(Patrol(), tmp_path)
    said = talk(again, "drive to the living room")
    assert said == ["Done: I am at the living room."]  # not "I can't see a living room."
    assert again.domain.kb.holds("at", "robot", "living_room")


def test_a_saved_patrol_finds_its_places_after_a_restart(tmp_path: Path) -> None:
    """The issue's case: a saved patrol said "I can't see a kitchen." after a restart."""
    session = named(tmp_path)
    talk(session, "patrol", "repeatedly drive to the kitchen and the living room", "try", "yes")
    again = Session.open(Patrol(), tmp_path)
    said = talk(again, "patrol for 1 minute")
    assert not any("can't see" in line for line in said)
    assert again.root.idle and again.domain.state()["time_s"] >= 60


def test_moving_a_known_place_is_asked_first(tmp_path: Path) -> None:
    session = named(tmp_path)
    said = talk(session, "@place robot 8 8", "this is the kitchen")
    assert said == ["I know the kitchen already, somewhere else. Shall I move it here?"]
    assert session.state == "answering" and not session.busy
    assert talk(session, "what are you doing?") == [
        "I'm waiting for your answer: I know the kitchen already, somewhere else. "
        "Shall I move it here?"
    ]
    assert talk(session, "no") == ["OK, the kitchen stays as it was."]
    assert session.domain.kb["kitchen"].position == (2.0, 2.0, 0.0)
    talk(session, "this is the kitchen", "yes")
    assert session.domain.kb["kitchen"].position == (8.0, 8.0, 0.0)
    assert Session.open(Patrol(), tmp_path).domain.kb["kitchen"].position == (8.0, 8.0, 0.0)


def test_renaming_a_known_place_is_asked_first(tmp_path: Path) -> None:
    session = named(tmp_path)
    said = talk(session, "@place robot 2 2", "this is the pantry")
    assert said == ["This is the kitchen. Shall I call it the pantry instead?"]
    assert talk(session, "yes") == ["OK, this is the pantry."]
    kb = session.domain.kb
    assert "kitchen" not in kb and kb["pantry"].position == (2.0, 2.0, 0.0)
    assert "pantry" in Session.open(Patrol(), tmp_path).domain.kb


def test_forget_that_after_naming_a_place_asks_and_forgets_it(tmp_path: Path) -> None:
    from lingua_bt import frames as f

    session = named(tmp_path)
    session.respond(f.Forget(None, "that"))
    assert session.transcript[-1].text == "Do you want me to forget where the living room is?"
    assert talk(session, "yes") == ["OK, I've forgotten where the living room is."]
    assert "living_room" not in Session.open(Patrol(), tmp_path).domain.kb


def test_told_facts_about_lasting_things_are_kept(tmp_path: Path) -> None:
    session = Session.open(Bell(), tmp_path)
    talk(session, "this is the dock", "the dock is near the bell")
    assert ("near", "dock", "bell") in session.domain.kb.stored_facts()
    again = Session.open(Bell(), tmp_path)
    assert ("near", "dock", "bell") in again.domain.kb.stored_facts()


def test_facts_about_things_that_come_and_go_are_not_kept(tmp_path: Path) -> None:
    session = Session.open(Tabletop(), tmp_path)
    talk(session, "@spawn block color=red on=table", "the block is heavy")
    assert ("heavy", "block_1") in session.domain.kb.stored_facts()
    assert not (tmp_path / "world" / "tabletop.yaml").exists()


def test_an_unreadable_world_file_is_reported_and_the_rest_loads(tmp_path: Path) -> None:
    named(tmp_path)
    (tmp_path / "world" / "patrol.yaml").write_text("places: [{id: 3", encoding="utf-8")
    again = Session.open(Patrol(), tmp_path)
    assert again.said_since(0)[0].startswith(
        "I can't read what you taught me about this world (world/patrol.yaml)"
    )
    assert "kitchen" not in again.domain.kb


def test_forgetting_a_method_that_others_use_names_them_and_asks(example_session: Session) -> None:
    session = example_session
    talk(session, "@spawn block color=red on=table", "put the block away", "pick it up")
    talk(session, "put it in the bin", "try", "yes")
    said = talk(session, "forget how to pick up the block")
    assert said == [
        "I use it to put the block away and put the block in the bin, which would stop working. "
        "Do you want me to forget how to pick up the block anyway?"
    ]
    assert talk(session, "no") == ["OK, I still know how to pick up the block."]
    assert "pick_up" in session.methods


def test_a_lesson_after_a_restart_uses_the_places_and_asks_nothing_about_them(
    tmp_path: Path,
) -> None:
    named(tmp_path)
    again = Session.open(Patrol(), tmp_path)
    said = talk(again, "@place robot 9 9", "head to the kitchen", "drive to the kitchen", "try")
    assert questions(said) == ["How do I head to the kitchen?", "Did I finish the task?"]


def test_a_disk_that_refuses_the_world_file_is_said_once_and_nothing_stops(
    tmp_path: Path,
) -> None:
    (tmp_path / "world").write_text("not a folder", encoding="utf-8")  # mkdir will fail
    session = Session.open(Patrol(), tmp_path)
    said = talk(session, "@place robot 2 2", "this is the kitchen", "@place robot 5 5")
    said += talk(session, "this is the lounge", "drive to the kitchen")
    refusals = [line for line in said if "I couldn't write world/patrol.yaml" in line]
    assert len(refusals) == 1 and refusals[0].endswith("until I stop.")
    assert session.domain.kb.holds("at", "robot", "kitchen")  # the robot carries on
