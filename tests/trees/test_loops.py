"""Loops as they run: one loop for keep + until, until checks between runs or on events, repeats
redo the work and pick a fresh thing each run (trace tests: statuses tick by tick)."""

from __future__ import annotations

from pathlib import Path

import pytest
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.loops import ForDuration, Loop
from lingua_bt.trees.render import notation

BELL = f.ObjectFrame("bell", determiner="the", text="the bell")
TABLE = f.ObjectFrame("table", determiner="the", text="the table")


def ring() -> f.Task:
    return f.Task("ring", "ring", None, (BELL,), text="ring the bell")


def drive(place: str) -> f.Task:
    return f.Task("drive_to", "drive", None, (f.ObjectFrame(place, determiner="the"),))


RINGS = f.Assertion(BELL, {"adjective": "ringing"}, event=True)


@pytest.fixture
def example_session(methods_dir: Path) -> Session:
    return Session.open(Tabletop(), methods_dir)


def test_keep_until_and_keep_for_are_one_loop() -> None:
    until = f.Until(RINGS, ring())
    for frame in (f.Repeat(None, until), f.Until(RINGS, f.Repeat(None, ring()))):
        tree = compile_frame(frame)
        assert isinstance(tree, Loop) and tree.kind == "until"
        assert notation(tree) == 'Until(Assert("bell", "ringing"), Subtree("ring", "bell"))'
    timed = compile_frame(f.ForDuration(5, f.Repeat(None, ring())))
    assert isinstance(timed, ForDuration)
    assert notation(timed) == 'ForDuration("5", Subtree("ring", "bell"))'
    # a counted repeat around an until is two loops: "do this until C, three times"
    assert notation(compile_frame(f.Repeat(3, until))).startswith('Repeat("3", Until(')


def test_an_event_ends_an_until_loop_mid_run() -> None:
    session = Session(Bell())
    session.domain.directive("@unlock brakes")
    loop = compile_frame(f.Until(RINGS, drive("bell")))
    session.push(loop)
    statuses = []
    for _ in range(4):
        session.tick()
        statuses.append(loop.status)
    assert statuses == [Status.RUNNING] * 4
    kb = session.domain.kb
    kb.events.record("ringing", "bell", time_s=session.domain.clock.now())  # someone rang it
    session.tick()
    assert loop.status == Status.SUCCESS
    assert not kb.holds("at", "robot", "bell")  # stopped half way
    assert kb["robot"].attributes["moving"] is False


def test_a_state_until_lets_the_run_finish(example_session: Session) -> None:
    """The table is empty as soon as the block is lifted, but the run under way is finished:
    the block ends in the bin, not in the gripper."""
    session = example_session
    session.domain.directive("@spawn block color=red on=table")
    empty = f.Assertion(TABLE, {"adjective": "empty"})
    block = f.ObjectFrame("block", determiner="a", text="a block")
    bin_ = f.ObjectFrame("bin", determiner="the", text="the bin")
    loop = compile_frame(f.Until(empty, f.Task("put_in", "put", None, (block, bin_))))
    session.push(loop)
    session.run_until_idle(2000)
    assert loop.status == Status.SUCCESS and isinstance(loop, Loop) and loop.runs == 1
    assert session.domain.kb.holds("in", "block_1", "bin")


def test_an_event_before_the_loop_does_not_count() -> None:
    session = Session(Bell())
    kb = session.domain.kb
    kb.events.record("ringing", "bell")
    session.domain.directive("@unlock brakes")
    session.domain.directive("@place robot 6 5")
    loop = compile_frame(f.Until(RINGS, ring()))
    session.push(loop)
    session.run_until_idle(100)
    assert loop.status == Status.SUCCESS and kb["bell"].attributes["rings"] == 1


def test_a_repeat_redoes_work_whose_effect_holds() -> None:
    session = Session(Bell())
    session.domain.directive("@unlock brakes")
    session.domain.directive("@place robot 6 5")
    session.push(compile_frame(f.Repeat(3, ring())))
    session.run_until_idle(100)
    assert session.domain.kb["bell"].attributes["rings"] == 3


def test_a_repeat_takes_a_fresh_thing_each_run_and_says_when_none_is_left(
    example_session: Session,
) -> None:
    session = example_session
    for _ in range(2):
        session.domain.directive("@spawn block color=red on=table")
    block = f.ObjectFrame("block", determiner="a", text="a block")
    box = f.ObjectFrame("box", determiner="the", text="the box")
    loop = compile_frame(f.Repeat(3, f.Task("put_in", "put", None, (block, box))))
    session.push(loop)
    session.run_until_idle(3000)
    kb = session.domain.kb
    assert kb.holds("in", "block_1", "box") and kb.holds("in", "block_2", "box")
    assert loop.status == Status.FAILURE
    assert session.said_since(0)[-1] == (
        "I couldn't put a block in the box: I've already used both blocks, and there is no other."
    )


def test_while_binds_what_its_condition_saw(example_session: Session) -> None:
    session = example_session
    for colour in ("blue", "red", "red"):
        session.domain.directive(f"@spawn block color={colour} on=table")
    red = f.ObjectFrame("block", ("red",), "a", text="a red block")
    sees = f.Task("see", "see", None, (red,))
    put = f.Task("put_in", "put", None, (f.Anaphora("it", red), f.ObjectFrame("bin")))
    loop = compile_frame(f.While(sees, put))
    session.push(loop)
    session.run_until_idle(3000)
    kb = session.domain.kb
    assert isinstance(loop, Loop) and loop.runs == 2
    assert kb.holds("in", "block_2", "bin") and kb.holds("in", "block_3", "bin")
    assert kb.holds("on", "block_1", "table")
