"""Failure reasons: the sentence of the node that decided the failure reaches the person."""

from __future__ import annotations

from pathlib import Path

import py_trees
import pytest
from py_trees.common import Status

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.frames import ObjectFrame, Ref, Task
from lingua_bt.trees.failure import failure_reason
from lingua_bt.world.grounding import ground


@pytest.fixture
def example_session(methods_dir: Path) -> Session:
    return Session.open(Tabletop(), methods_dir)


class Fails(py_trees.behaviour.Behaviour):
    """A leaf that fails saying why."""

    def __init__(self, why: str) -> None:
        super().__init__(name="Fails")
        self.why = why

    def update(self) -> Status:
        self.feedback_message = self.why
        return Status.FAILURE


def test_the_child_that_failed_last_gives_the_reason() -> None:
    """Under ``Selector(Effects, work)`` the effects fail first on purpose: not the reason."""
    work = py_trees.composites.Sequence(
        "work", memory=True, children=[py_trees.behaviours.Success("ok"), Fails("the real reason")]
    )
    tree = py_trees.composites.Selector(
        "Selector", memory=False, children=[Fails("effects not yet true"), work]
    )
    tree.tick_once()
    assert tree.status == Status.FAILURE
    assert failure_reason(tree) == "the real reason"


def test_a_message_of_our_own_nodes_ends_the_search() -> None:
    class Explains(Fails):  # not a py_trees class: its message is a full reason
        pass

    outer = Explains("I can't get to the bell: the brakes are jammed.")
    outer.tick_once()
    assert failure_reason(outer) == "I can't get to the bell: the brakes are jammed."
    plain = py_trees.composites.Sequence("Sequence", memory=True, children=[Fails("deeper")])
    plain.feedback_message = "py_trees' own words"
    plain.tick_once()
    assert failure_reason(plain) == "deeper"


def test_a_thing_taken_away_no_longer_grounds(example_session: Session) -> None:
    kb = example_session.domain.kb
    example_session.domain.directive("@spawn block color=red on=table")
    assert ground(Ref(("block_1",), "red block"), kb).ok
    kb.remove("block_1")
    assert ground(Ref(("block_1",), "red block"), kb).status == "none"
    assert not kb.holds("in", "block_1", "bin")  # relations of a vanished thing are false


def test_put_in_whose_block_vanished_mid_way_says_why(example_session: Session) -> None:
    session = example_session
    session.domain.directive("@spawn block color=red on=table")
    session.respond(
        Task(
            "put_in",
            "put",
            None,
            (ObjectFrame("block", ("red",), "the"), ObjectFrame("bin", determiner="the")),
        )
    )
    for _ in range(3):  # the arm is on its way to the block
        session.tick()
    assert session.domain.kb["gripper"].attributes["moving"]
    start = len(session.transcript)
    session.domain.kb.remove("block_1")
    session.run_until_idle(500)
    assert session.said_since(start) == [
        "I couldn't put the block in the bin: the red block has gone: I can't see it any more."
    ]
    assert not session.domain.kb["gripper"].attributes["moving"]


def test_a_failed_step_inside_a_learned_method_reaches_the_person(
    example_session: Session,
) -> None:
    """pick_up (a composite) fails inside put_in (a composite) inside a plain Sequence job: the
    reason of the innermost Subtree is kept though each Subtree clears its expansion."""
    session = example_session
    session.domain.directive("@spawn block color=red on=table")
    session.domain.directive("@spawn block color=blue on=table")
    session.hear("put the red block in the bin and put the blue block in the box")
    for _ in range(3):
        session.tick()
    start = len(session.transcript)
    session.domain.kb.remove("block_1")
    session.run_until_idle(500)
    assert session.said_since(start) == [
        "I couldn't put the red block in the bin: the red block has gone: I can't see it any more."
    ]
