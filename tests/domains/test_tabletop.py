"""The tabletop arm's primitives: multi-tick, cancellable, geometry-based relations."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import UsageError
from lingua_bt.trees.runtime import bind


def start(rig, primitive: str, *args: str):  # type: ignore[no-untyped-def]
    action = rig.domain.action(primitive, args)
    bind(action, rig.runtime)
    return action


def tick(rig, action) -> Status:  # type: ignore[no-untyped-def]
    action.tick_once()
    rig.domain.step()
    return action.status


def test_move_runs_for_several_ticks_then_succeeds(rig) -> None:  # type: ignore[no-untyped-def]
    rig.domain.directive("@spawn block color=red on=table at=0.3,0.2")
    move = start(rig, "move_to", "block_1")
    trace = [tick(rig, move) for _ in range(40)]
    running = trace.index(Status.SUCCESS)
    assert running >= 5 and all(s == Status.RUNNING for s in trace[:running])
    assert rig.domain.kb.holds("at", "gripper", "block_1")


def test_cancelled_move_stops_where_it_is(rig) -> None:  # type: ignore[no-untyped-def]
    move = start(rig, "move_to", "bin")
    for _ in range(3):
        assert tick(rig, move) == Status.RUNNING
    assert rig.domain.kb["gripper"].attributes["moving"]
    move.stop(Status.INVALID)
    where = rig.domain.kb["gripper"].position
    rig.domain.step()
    assert rig.domain.kb["gripper"].position == where
    assert not rig.domain.kb["gripper"].attributes["moving"]
    assert not rig.domain.kb.holds("at", "gripper", "bin")


def test_grasp_carry_and_release_into_the_bin(rig) -> None:  # type: ignore[no-untyped-def]
    kb = rig.domain.kb
    rig.domain.directive("@spawn block color=red on=table")
    assert kb.holds("on", "block_1", "table") and kb.holds("visible", "block_1")
    for primitive, arg in [
        ("move_to", "block_1"),
        ("close", "gripper"),
        ("move_to", "bin"),
        ("open", "gripper"),
    ]:
        action = start(rig, primitive, arg)
        while tick(rig, action) == Status.RUNNING:
            if primitive == "move_to" and arg == "bin":
                assert kb.holds("holding", "gripper", "block_1")
                assert not kb.holds("visible", "block_1")
    assert kb.holds("in", "block_1", "bin") and not kb.holds("on", "block_1", "table")
    assert kb.holds("empty", "gripper")


def test_state_json_lists_relations_and_time() -> None:
    domain = Tabletop()
    domain.directive("@spawn block color=blue on=box")
    state = domain.state()
    assert ["in", "block_1", "box"] in state["relations"]
    assert state["objects"][-1]["attributes"] == {"color": "blue"}
    assert state["time_s"] == 0


@pytest.mark.parametrize(
    "line",
    ["@spawn", "@spawn cube", "@spawn block on=moon", "@fly", "@spawn block at=x", "@advance soon"],
)
def test_bad_directives_are_usage_errors(line: str) -> None:
    with pytest.raises(UsageError):
        Tabletop().directive(line)


def test_open_your_gripper_end_to_end() -> None:
    """The possessive grounds through the domain's ``of(gripper, robot)`` fact."""
    from lingua_bt.dialogue.session import Session

    session = Session(Tabletop())
    gripper = session.domain.kb["gripper"]
    gripper.attributes["open"] = False
    session.hear("open your gripper")
    session.run_until_idle(100)
    assert session.said_since(0) == ["Done: the gripper is open and empty."]
    assert gripper.attributes["open"] is True
    session.hear("close your bin")  # not the robot's: no such thing
    session.run_until_idle(100)
    assert session.said_since(2) == ["I couldn't close your bin: I can't see a bin."]
