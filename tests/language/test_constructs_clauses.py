"""Constructs fixed against the VEIL failures, continued from test_constructs.py (kept < 400 lines).

Each case states a rule of English with made-up sentences, next to a counter-example where the rule
must not fire.
"""

from __future__ import annotations

import pytest
from compact import tree

from lingua_bt import frames as F
from lingua_bt.language.parser import ParseContext, Parser, parse


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a semicolon joins two clauses like a comma
        ("rinse the mug ; dry it", 'Sequence(Subtree("rinse", "mug"), Subtree("dry", "mug"))'),
        (
            "wipe the table; then put the cups away",
            'Sequence(Subtree("wipe", "table"), Subtree("put_away", "cup"))',
        ),
        # ... and is harmless at the end
        ("rinse the mug;", 'Subtree("rinse", "mug")'),
    ],
)
def test_semicolon_joins_clauses(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_vocative_name_before_an_imperative_is_dropped() -> None:
    assert tree("maria , bring me the towel") == 'Subtree("bring_to", "towel", "me")'
    # counter-example: a verb before the comma is the first task, not a name
    assert tree("stir , then serve it") == 'Sequence(Subtree("stir", "it"), Subtree("serve", "it"))'


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a measure with no adjective is the property itself
        (
            "wait until the oven is 200 degrees",
            'Until(Assert("oven", "200 degrees"), Subtree("wait"))',
        ),
        # counter-example: with an adjective, the adjective is what is tested
        (
            "wait until the tower is 3 blocks high",
            'Until(Assert("tower", "high"), Subtree("wait"))',
        ),
    ],
)
def test_measure_predicates(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a number alone after a preposition is a value, and the verb's
        ("raise the temperature to 70", 'Subtree("raise_to", "temperature", "70")'),
        (
            "turn the dial to 4 and wait",
            'Sequence(Subtree("turn_to", "dial", "4"), Subtree("wait"))',
        ),
        # counter-example: a number before a noun is still a determiner
        ("put the lamp near 3 chairs", 'Subtree("put_near", "lamp", "chair")'),
    ],
)
def test_bare_number_is_a_value_for_the_verb(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # what a creation verb makes is not yet anywhere: the PP is the verb's
        ("bake a cake in the oven", 'Subtree("bake_in", "cake", "oven")'),
        ("make tea for the guests", 'Subtree("make_for", "tea", "guest")'),
        # counter-example: an object that exists can be described by where it is
        ("take the mug on the shelf", 'Subtree("take", "mug")'),
        # ... and with "using" naming the instrument, "with" is not the creation verb's
        ("prepare the cup with tea using the kettle", 'Subtree("prepare_with", "cup", "kettle")'),
    ],
)
def test_creation_verbs_take_their_pp(text: str, expected: str) -> None:
    assert tree(text) == expected


def _items(text: str) -> list[tuple[str, tuple[str, ...]]]:
    frame = parse(text).frame
    assert isinstance(frame, F.Task), frame
    obj = frame.args[0]
    assert isinstance(obj, F.SetFrame), obj
    return [(i.noun, i.adjectives) for i in obj.items if isinstance(i, F.ObjectFrame)]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # coordinated modifiers share the head noun
        ("put red and blue blocks in the box", [("block", ("red",)), ("block", ("blue",))]),
        (
            "put red , green and blue blocks in the box",
            [("block", ("red",)), ("block", ("green",)), ("block", ("blue",))],
        ),
        (
            "put the salt and pepper shaker on the table",
            [("salt shaker", ()), ("pepper shaker", ())],
        ),
        # counter-examples: a plain noun is a thing of its own
        ("bring coffee and chocolate syrup", [("coffee", ()), ("chocolate syrup", ())]),
        ("put bread and peanut butter on the plate", [("bread", ()), ("peanut butter", ())]),
        # ... and so is a second phrase with its own determiner
        ("go to the sofa or the other armchair", [("sofa", ()), ("armchair", ("other",))]),
    ],
)
def test_shared_head_across_and(text: str, expected: list[tuple[str, tuple[str, ...]]]) -> None:
    assert _items(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a verb of connecting takes its partner with "with"
        ("hook up the speaker with the laptop", 'Subtree("hook_up_with", "speaker", "laptop")'),
        # counter-example: other verbs leave "with" to the object it describes
        ("take the cup with the handle", 'Subtree("take", "cup")'),
    ],
)
def test_with_phrase_of_connecting_verbs(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "A after B-ing" is written in execution order; the pronoun still reads sentence order
        (
            "dry the cups after rinsing them",
            'Sequence(Subtree("rinse", "cup"), Subtree("dry", "cup"))',
        ),
        (
            "after rinsing the cups , dry them",
            'Sequence(Subtree("rinse", "cup"), Subtree("dry", "cup"))',
        ),
        # "A before B-ing": B is the next step
        (
            "wait 2 minutes before pouring it",
            'Sequence(ForDuration("120", Subtree("wait")), Subtree("pour", "it"))',
        ),
        # counter-example: after an event (not one of the robot's steps) the robot waits for it
        (
            "dry the cups after the kettle boils",
            'When(Assert("kettle", "boiling"), Subtree("dry", "cup"))',
        ),
    ],
)
def test_after_and_before_an_ing_step(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # the goal "to" before a preposition of place adds nothing
        ("push the chair to behind the desk", 'Subtree("push_behind", "chair", "desk")'),
        # counter-example: "to" before a noun phrase is the goal itself
        ("push the chair to the desk", 'Subtree("push_to", "chair", "desk")'),
        # a verbless "if needed" only says the task is optional
        ("add salt if necessary", 'Subtree("add", "salt")'),
        # counter-example: a real condition is kept
        (
            "add salt if the soup is bland",
            'Selector(Inverter(Assert("soup", "bland")), Subtree("add", "salt"))',
        ),
    ],
)
def test_redundant_to_and_optional_conditions(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_question_reparse_does_not_invert_again(monkeypatch: pytest.MonkeyPatch) -> None:
    # "is is ...": re-inserting the copula gives a sentence that starts with one again; each
    # candidate is parsed once as a declarative, never inverted in turn
    parser = Parser()
    calls: list[str] = []
    original = parser._parse

    def counting(text: str, context: ParseContext, questions: bool = True) -> F.Frame:
        calls.append(text)
        return original(text, context, questions)

    monkeypatch.setattr(parser, "_parse", counting)
    parser.parse("is is pick pick")
    assert len(calls) <= 4
    frame = parser.parse("is the mug empty").frame
    assert isinstance(frame, F.Question) and frame.kind == "yesno"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # with a "to" goal, an earlier place says where the object is now
        ("move everything on the floor to the shelf", 'Subtree("move_to", "everything", "shelf")'),
        # counter-examples: a place alone is the destination, and "close to" is a place, not a goal
        ("move the lamp on the floor", 'Subtree("move_on", "lamp", "floor")'),
        ("move the lamp close to the sofa", 'Subtree("move_close_to", "lamp", "sofa")'),
    ],
)
def test_place_before_a_goal_describes_the_object(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_existential_there_asserts_that_the_thing_exists() -> None:
    assert tree("if there is milk , pour it into the cup") == (
        'Selector(Inverter(Assert("milk", "existing")), Subtree("pour_in", "milk", "cup"))'
    )
    # counter-example: with a place, the assertion is where it is
    assert tree("wait until there is a cup on the table") == (
        'Until(Assert("cup", "on", "table"), Subtree("wait"))'
    )
