"""Constructs of teaching dialogue: corrections, forgetting what was taught last, permission,
negated and describing modifiers, answers. Sentences made up for these tests."""

from __future__ import annotations

import pytest

from lingua_bt import frames as F
from lingua_bt.language.parser import parse


def parsed(text: str) -> F.Frame:
    result = parse(text)
    assert result.frame is not None, (text, result.error)
    return result.frame


@pytest.mark.parametrize(
    ("text", "kind", "says_no", "step"),
    [
        ("no, wipe the shelf", "replace", True, "wipe_shelf"),
        ("no drive to the porch", "replace", True, "drive_to"),
        ("that's wrong, open the lid", "replace", False, "open"),
        ("that was not right , carry the tray to the sink", "replace", False, "carry_to"),
        ("actually, grab the spoon", "replace", False, "grab"),
        ("fold the towel instead", "replace", False, "fold"),
        ("undo that", "drop", False, None),
        ("scratch that", "drop", False, None),
        ("actually, delete the last step", "drop", False, None),
        ("no, undo that", "drop", True, None),
        ("oops, wipe the shelf", "replace", False, "wipe_shelf"),
        ("whoops fold the towel", "replace", False, "fold"),
        ("no, i meant carry the tray to the sink", "replace", True, "carry_to"),
        ("no, I meant, open the lid", "replace", True, "open"),
        ("undo that step", "drop", False, None),
        ("cancel the last step", "drop", False, None),
        ("start over", "restart", False, None),
        ("let's start again", "restart", False, None),
    ],
)
def test_corrections(text: str, kind: str, says_no: bool, step: str | None) -> None:
    frame = parsed(text)
    assert isinstance(frame, F.Correction), frame
    assert (frame.kind, frame.says_no) == (kind, says_no)
    if step is None:
        assert frame.step is None
    else:
        assert isinstance(frame.step, F.Task) and frame.step.name.startswith(step.split("_")[0])


def test_no_alone_and_dialogue_words_are_unchanged() -> None:
    assert isinstance(parsed("no"), F.Negative)
    assert isinstance(parsed("try"), F.Terminal)
    assert isinstance(parsed("start the dishwasher"), F.Task)  # "start" is still a verb


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("forget that", "that"),
        ("forget about that", "that"),
        ("forget the last lesson", "lesson"),
        ("forget what i just taught you", "lesson"),
        ("forget that rule", "rule"),
        ("forget about the rule", "rule"),
    ],
)
def test_forgetting_what_was_taught_last(text: str, what: str) -> None:
    frame = parsed(text)
    assert isinstance(frame, F.Forget) and frame.task is None and frame.what == what


def test_forget_how_to_still_names_the_task() -> None:
    frame = parsed("forget how to water the plants")
    assert isinstance(frame, F.Forget) and frame.what == "how"
    assert isinstance(frame.task, F.Task) and frame.task.name == "water"


@pytest.mark.parametrize(
    "text", ["you can lift the green cup now", "you may open the drawer", "feel free to wipe it"]
)
def test_permission_marks_the_task_allowed(text: str) -> None:
    frame = parsed(text)
    assert isinstance(frame, F.Task) and "may" in frame.adverbs


def test_a_polite_you_can_keeps_its_tree() -> None:
    frame = parsed("you can wash the mug and dry it")
    assert isinstance(frame, F.Sequence)
    assert [c.name for c in frame.children if isinstance(c, F.Task)] == ["wash", "dry"]


@pytest.mark.parametrize(
    ("text", "adjectives", "negated"),
    [
        ("the non-green cup", (), ("green",)),
        ("the non green cup", (), ("green",)),
        ("lift the non-blue spoon", (), ("blue",)),
        ("the other cup", ("other",), ()),
        ("the other big cup", ("other", "big"), ()),
    ],
)
def test_modifiers_that_negate_or_describe(
    text: str, adjectives: tuple[str, ...], negated: tuple[str, ...]
) -> None:
    frame = parsed(text)
    obj = frame.args[0] if isinstance(frame, F.Task) else frame
    assert isinstance(obj, F.ObjectFrame), obj
    assert (obj.adjectives, obj.negated_adjectives) == (adjectives, negated)


@pytest.mark.parametrize(
    ("text", "kind"),
    [("either", "any"), ("either one", "any"), ("whichever", "any"), ("any of them", "any")],
)
def test_answers_that_let_the_robot_choose(text: str, kind: str) -> None:
    frame = parsed(text)
    assert isinstance(frame, F.ObjectFrame) and frame.cardinality.kind == kind


def test_ordinal_answers_keep_their_word() -> None:
    for word in ("first", "second", "last"):
        frame = parsed(f"the {word} one")
        assert isinstance(frame, F.ObjectFrame) and frame.adjectives == (word,)
