"""Frames in the person's words: the task words the robot quotes back and asks about."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.trees.naming import task_words

BLOCK = f.ObjectFrame("block")


def test_task_words_keep_every_word_of_the_name() -> None:
    # a task with no words of its own (a planned step) is said from its name, none of it dropped
    assert task_words(f.Task("open_gripper", "open")) == "open gripper"
    assert task_words(f.Task("drive_to", "drive")) == "drive to"
    assert task_words(f.Task("put_away_in", "put", "away", (BLOCK,))) == "put away in the block"


def test_task_words_put_the_object_where_it_goes() -> None:
    assert task_words(f.Task("pick_up", "pick", "up", (BLOCK,))) == "pick the block up"
    assert task_words(f.Task("drive_to", "drive", None, (BLOCK,))) == "drive to the block"
    box = f.ObjectFrame("box")
    assert task_words(f.Task("put_in", "put", None, (BLOCK, box))) == "put the block in the box"
    assert (
        task_words(f.Task("ring", "ring", None, (BLOCK,), text="keep ringing it"))
        == "keep ringing it"
    )
    assert task_words(f.Task("ring", "ring", None, (BLOCK,), text="ringing it")) == "ring it"
