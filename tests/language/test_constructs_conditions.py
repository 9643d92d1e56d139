"""Conditions read right: aspect, negative quantifiers, perception as a trigger.

Every sentence here is made up for the test; each class has several of its own.
"""

from __future__ import annotations

import pytest
from compact import notation as tree

from lingua_bt import frames as F
from lingua_bt.language.parser import parse


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a perfect tests the result of the event: its participle
        (
            "when the soup has cooled , serve it",
            'When(Assert("soup", "cooled"), Subtree("serve", "soup"))',
        ),
        (
            "once the dryer has stopped , fold the towels",
            'When(Assert("dryer", "stopped"), Subtree("fold", "towel"))',
        ),
        (
            "if the cat has eaten , wash its bowl",
            'Selector(Inverter(Assert("cat", "eaten")), Subtree("wash", "bowl"))',
        ),
        (
            "after the iron has heated up , press the shirt",
            'When(Assert("iron", "heated"), Subtree("press", "shirt"))',
        ),
        # the progressive is the ongoing state
        (
            "while the baby is sleeping , dim the lights",
            'While(Assert("baby", "sleeping"), Subtree("dim", "light"))',
        ),
        # an aspect verb with an event: the aspect's state is tested, the event kept
        (
            "when the rice has finished cooking , turn off the hob",
            'When(Assert("rice", "finished"), Subtree("turn_off", "hob"))',
        ),
    ],
)
def test_perfect_and_progressive_aspect(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize("text", ["the dryer has stopped", "the kettle does work", "he has gone"])
def test_an_auxiliary_is_never_a_noun(text: str) -> None:
    result = parse(text)
    nouns = (
        [o.noun for o in F.walk(result.frame) if isinstance(o, F.ObjectFrame)]
        if result.frame is not None
        else []
    )
    assert not {"ha", "doe", "dryer ha"} & set(nouns), nouns


def test_the_event_of_an_aspect_verb_is_kept_beside_the_state() -> None:
    frame = parse("when the rice has finished cooking , turn off the hob").frame
    assert isinstance(frame, F.When) and isinstance(frame.condition, F.Assertion)
    assert frame.condition.property == {"adjective": "finished", "event": "cooking"}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "if no one is at the gate , lock it",
            'Selector(Inverter(Inverter(Assert("person", "at", "gate"))), Subtree("lock", "gate"))',
        ),
        (
            "if nothing is in the basket , fill it",
            'Selector(Inverter(Inverter(Assert("thing", "in", "basket"))), '
            'Subtree("fill", "basket"))',
        ),
        (
            "when no plate is left on the table , wipe it",
            'When(Inverter(Assert("plate", "left_on", "table")), Subtree("wipe", "table"))',
        ),
        (
            "if there is no bread , buy some",
            'Selector(Inverter(Inverter(Assert("bread", "existing"))), Subtree("buy", "bread"))',
        ),
        (
            "when nobody is in the hall , switch off the lamp",
            'When(Inverter(Assert("person", "in", "hall")), Subtree("switch_off", "lamp"))',
        ),
        (
            "if none of the windows are open , start the fan",
            'Selector(Inverter(Inverter(Assert("window", "open"))), Subtree("start", "fan"))',
        ),
        (
            "if the jar has no lid , cover it",
            'Selector(Inverter(Inverter(Assert("jar", "have", "lid"))), Subtree("cover", "jar"))',
        ),
        (
            "bake a cake if there is none",
            'Selector(Inverter(Inverter(Assert("cake", "existing"))), Subtree("bake", "cake"))',
        ),
    ],
)
def test_a_negative_quantifier_negates_the_condition(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_negative_quantifier_asks_for_none_of_the_things() -> None:
    """The subject asks for none (exactly 0: the trees test that no such thing has the property);
    the negative word stays its determiner; "nothing" is no thing."""
    frame = parse("if no cup is on the tray , set the table").frame
    assert isinstance(frame, F.If) and isinstance(frame.condition, F.Assertion)
    cond = frame.condition
    assert not cond.negated and isinstance(cond.subject, F.ObjectFrame)
    assert cond.subject.determiner == "no"
    assert cond.subject.cardinality == F.Cardinality("exact", 0)
    frame = parse("if nothing is in the basket , fill it").frame
    assert isinstance(frame, F.If) and isinstance(frame.condition, F.Assertion)
    assert isinstance(frame.condition.subject, F.ObjectFrame)
    assert (frame.condition.subject.noun, frame.condition.subject.determiner) == (
        "thing",
        "nothing",
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "when you hear the doorbell , open the door",
            'When(Subtree("hear", "doorbell"), Subtree("open", "door"))',
        ),
        (
            "as soon as you see a sock on the rug , pick it up",
            'When(Subtree("see", "sock"), Subtree("pick_up", "sock"))',
        ),
        (
            "close the window once you notice rain",
            'When(Subtree("notice", "rain"), Subtree("close", "window"))',
        ),
        (
            "whenever you spot a fly , open the window",
            'Whenever(Subtree("spot", "fly"), Subtree("open", "window"))',
        ),
    ],
)
def test_perceiving_is_a_trigger_not_a_step(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_the_robots_own_earlier_step_still_goes_first() -> None:
    assert tree("after rinsing the mugs , dry them") == (
        'Sequence(Subtree("rinse", "mug"), Subtree("dry", "mug"))'
    )
    assert tree("when you have ironed the shirt , fold it") == (
        'Sequence(Subtree("iron", "shirt"), Subtree("fold", "shirt"))'
    )


@pytest.mark.parametrize(
    ("text", "container"),
    [
        ("tip the rice into the jar until it is full", "jar"),
        ("pour the juice into the jug until it is full", "jug"),
        ("fill the bucket from the hose until it is full", "bucket"),
        ("scoop the sand out of the box until it is empty", "box"),
    ],
)
def test_a_pronoun_agrees_with_what_its_state_is_said_of(text: str, container: str) -> None:
    frame = parse(text).frame
    assert isinstance(frame, F.Until) and isinstance(frame.condition, F.Assertion)
    subject = frame.condition.subject
    assert isinstance(subject, F.Anaphora) and isinstance(subject.resolved, F.ObjectFrame)
    assert subject.resolved.noun == container


def test_a_state_of_the_thing_itself_still_finds_the_thing() -> None:
    assert tree("stir the stew until it is thick") == (
        'Until(Assert("stew", "thick"), Subtree("stir", "stew"))'
    )
