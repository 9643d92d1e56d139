"""Dispatch on frame and draft types: an unknown type is an error, never silently something else."""

from __future__ import annotations

import pytest

from lingua_bt import frames as f
from lingua_bt.dialogue.explain import ROBOT
from lingua_bt.language.interpretation.builder import Builder
from lingua_bt.language.parser import Parser
from lingua_bt.language.semantics.drafts import Cond, Control, Pred, Seq, TaskD


def builder() -> Builder:
    parser = Parser()
    return Builder(parser.lexicon, parser.closed, parser.config, ["wait"])


def test_a_draft_of_no_known_type_has_no_frame() -> None:
    with pytest.raises(TypeError, match="no frame for draft"):
        builder().build(object())


def test_a_control_of_no_known_kind_is_not_read_as_while() -> None:
    wait = TaskD("wait", start=0, end=1, text="wait")
    with pytest.raises(ValueError, match="no frame for control 'sometimes'"):
        full = Cond("be", None, Pred("adjective", "full"))
        builder().build(Control("sometimes", full, Seq([wait], [])))


def test_an_unknown_frame_type_in_json_is_an_error() -> None:
    with pytest.raises(ValueError, match="unknown frame type 'teleport'"):
        f.frame_from_dict({"type": "teleport", "args": []})


@pytest.mark.parametrize("say", [ROBOT.step, ROBOT.thing, ROBOT.condition])
def test_the_robot_does_not_describe_what_is_not_a_frame(say) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(TypeError, match="not a frame"):
        say("pick up the block")


def test_known_frames_are_described() -> None:
    block = f.ObjectFrame("block", text="the block")
    task = f.Task("pick_up", "pick", "up", (block,))
    assert ROBOT.step(f.Repeat(2, task)) == "I pick the block up 2 times"
    assert ROBOT.step(f.Not(task)) == "I don't pick the block up"
    red = f.Assertion(block, {"adjective": "red"})
    assert ROBOT.condition(f.Not(red)) == "not (the block is red)"


def test_the_robot_says_a_condition_of_several_parts_in_words() -> None:
    block = f.ObjectFrame("block", text="the block")
    red, small = (
        f.Assertion(block, {"adjective": "red"}),
        f.Assertion(block, {"adjective": "small"}),
    )
    task = f.Task("pick_up", "pick", "up", (block,))
    both = ROBOT.step(f.If(f.Sequence((red, small)), task))
    assert both == "if the block is red and the block is small I pick the block up"
    assert ROBOT.condition(f.Selector((red, small))) == "the block is red or the block is small"
