"""Learning by being told: steps are collected, tried once, confirmed and stored; lessons nest."""

from __future__ import annotations

import yaml
from talking import questions, talk

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

PICK_UP = (
    "pick up the block",
    "open your gripper",
    "move to the block",
    "close your gripper",
    "move home",
)


def test_unknown_task_asks_how_and_collects_steps_without_doing_them(
    empty_session: Session,
) -> None:
    talk(empty_session, "@spawn block color=red on=table")
    said = talk(empty_session, *PICK_UP)
    assert said == ["How do I pick up the block?"]
    assert empty_session.state == "lesson" and not empty_session.busy
    gripper = empty_session.domain.kb["gripper"]
    assert gripper.position == (0.0, 0.0, 0.3) and gripper.attributes["holding"] is None
    assert empty_session.tree_notation().startswith('Lingua(Subtree("pick_up", "block"))')


def test_try_runs_the_steps_then_yes_stores_the_method(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table", *PICK_UP)
    said = talk(empty_session, "try")
    assert said == ["Did I finish the task?"]
    assert empty_session.domain.kb["gripper"].attributes["holding"] == "block_1"
    said = talk(empty_session, "yes")
    assert said == ["OK, now I know how to pick up the block."]
    assert empty_session.root.children == [] and empty_session.state == "normal"
    method = empty_session.methods.overloads("pick_up")[0]
    assert method.learned and [p.type for p in method.params] == ["block"]
    doc = yaml.safe_load(empty_session.store.path("pick_up").read_text())  # type: ignore[union-attr]
    assert doc["format"] == 1 and doc["methods"][0]["step_parameters"] == [[], ["x"], [], []]
    assert ["holding", "gripper", "?x"] in doc["methods"][0]["effects"]


def test_no_lets_the_person_add_steps_and_only_new_steps_run(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table", *PICK_UP[:4], "try")
    said = talk(empty_session, "no")
    assert said == ["What else should I do?"]
    said = talk(empty_session, "move home", "try", "yes")
    assert questions(said) == ["Did I finish the task?"]
    method = empty_session.methods.overloads("pick_up")[0]
    assert len(method.step_parameters()) == 4
    assert empty_session.domain.kb["gripper"].position == (0.0, 0.0, 0.3)


def test_taught_methods_are_reused_and_generalise_to_other_objects(empty_session: Session) -> None:
    talk(
        empty_session,
        "@spawn block color=red on=table",
        *PICK_UP,
        "try",
        "yes",
        "put the block in the bin",
        "move to the bin",
        "open your gripper",
        "move home",
        "try",
        "yes",
    )
    assert empty_session.domain.kb.holds("in", "block_1", "bin")
    put_in = empty_session.methods.overloads("put_in")[0]
    assert [str(p) for p in put_in.params] == ["x: block", "y: container"]
    said = talk(
        empty_session,
        "@spawn block color=blue on=table",
        "pick up the blue block",
        "put it in the box",
    )
    assert questions(said) == []
    assert empty_session.domain.kb.holds("in", "block_2", "box")


def test_an_unknown_verb_inside_a_lesson_starts_a_nested_lesson(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table")
    said = talk(empty_session, "put the block away", "pick it up")
    assert said == ["How do I put the block away?", "How do I pick it up?"]
    said = talk(empty_session, *PICK_UP[1:], "try", "yes")
    assert said == ["Did I finish the task?", "OK, now I know how to pick it up."]
    assert empty_session.state == "lesson"  # back in the outer lesson
    said = talk(empty_session, "move to the box", "open your gripper", "try", "yes")
    assert said[-1] == "OK, now I know how to put the block away."
    assert empty_session.domain.kb.holds("in", "block_1", "box")
    outer = empty_session.methods.overloads("put_away")[0]
    assert outer.step_parameters() == [["x"], [], []]


def test_endless_loops_run_once_while_trying(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table")
    said = talk(empty_session, "wave", "repeatedly move to the bin and move home", "try")
    assert said[-1] == "Did I finish the task?"
    assert not empty_session.runtime.training
    talk(empty_session, "yes")
    assert empty_session.methods.overloads("wave")[0].learned


def test_never_mind_abandons_a_lesson(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table", *PICK_UP[:2])
    said = talk(empty_session, "never mind")
    assert said == ["OK, I won't learn how to pick up the block."]
    assert "pick_up" not in empty_session.methods and empty_session.root.children == []


def test_learned_methods_survive_a_restart(empty_session: Session) -> None:
    talk(empty_session, "@spawn block color=red on=table", *PICK_UP, "try", "yes")
    assert empty_session.store is not None
    again = Session(Tabletop(), empty_session.store)
    talk(again, "@spawn block color=blue on=table")
    said = talk(again, "pick up the block")
    assert questions(said) == []
    assert again.domain.kb["gripper"].attributes["holding"] == "block_1"
