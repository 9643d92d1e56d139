"""Parse-level fixes the run-time semantics needs (docs/semantics.md), each on sentences of our
own: perceptions in when-clauses are waited for, events are marked as events, the state a change
leaves ("has rung") is a state, and "non-" negates an adjective."""

from __future__ import annotations

import pytest
from compact import tree

from lingua_bt import frames as F
from lingua_bt.language.parser import parse


def frame(text: str) -> F.Frame:
    result = parse(text)
    assert result.frame is not None, result.error
    return result.frame


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "when you see a green cup pick it up",
            'When(Subtree("see", "cup"), Subtree("pick_up", "cup"))',
        ),
        ("once you notice a box open it", 'When(Subtree("notice", "box"), Subtree("open", "box"))'),
        ("as soon as you hear the alarm stop", 'When(Subtree("hear", "alarm"), Subtree("stop"))'),
        ("wash the mug when you spot it", 'When(Subtree("spot", "mug"), Subtree("wash", "mug"))'),
        # one of the robot's own steps is still the step before, not an event
        (
            "after drying the plates stack them",
            'Sequence(Subtree("dry", "plate"), Subtree("stack", "plate"))',
        ),
    ],
)
def test_a_perception_in_a_when_clause_is_waited_for(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "event"),
    [
        ("when the kettle whistles pour the water", True),
        ("whenever a cup falls pick it up", True),
        ("when the alarm goes off open the door", True),
        ("once the kettle has whistled pour the water", False),  # the state the change left
        ("when the kettle is whistling pour the water", False),
        ("if the oven is hot open the window", False),
    ],
)
def test_a_change_is_marked_as_an_event_and_a_state_is_not(text: str, event: bool) -> None:
    condition = frame(text).condition  # type: ignore[attr-defined]
    assert isinstance(condition, F.Assertion)
    assert condition.event is event


def test_the_state_a_change_left_is_a_state_named_by_the_participle() -> None:
    condition = frame("once the water has boiled add the pasta").condition  # type: ignore[attr-defined]
    assert condition == F.Assertion(
        condition.subject, {"adjective": "boiled"}, negated=False, told=False
    )
    question = frame("has the alarm rung?")
    assert isinstance(question, F.Question) and question.kind == "yesno"
    assert isinstance(question.task, F.Assertion) and question.task.property == {
        "adjective": "rung"
    }


@pytest.mark.parametrize(
    ("text", "negated", "kept"),
    [
        ("pick up the non-green cup", ("green",), ()),
        ("bring me a non red apple", ("red",), ()),
        ("wash the big non-blue plates", ("blue",), ("big",)),
    ],
)
def test_non_negates_the_adjective_it_is_written_with(
    text: str, negated: tuple[str, ...], kept: tuple[str, ...]
) -> None:
    task = frame(text)
    assert isinstance(task, F.Task)
    thing = task.args[0]  # "bring me a non red apple": the apple first, then the recipient
    assert isinstance(thing, F.ObjectFrame)
    assert thing.negated_adjectives == negated and thing.adjectives == kept


def test_nothing_is_no_thing() -> None:
    condition = frame("if nothing is in the sink wipe the counter").condition  # type: ignore[attr-defined]
    assert isinstance(condition, F.Assertion)
    subject = condition.subject
    assert isinstance(subject, F.ObjectFrame) and subject.cardinality == F.Cardinality("exact", 0)


@pytest.mark.parametrize("text", ["close the door again", "wave at me again and sit down"])
def test_again_stays_on_the_task(text: str) -> None:
    parsed = frame(text)
    first = parsed.children[0] if isinstance(parsed, F.Sequence) else parsed
    assert isinstance(first, F.Task) and first.adverbs == ("again",)
