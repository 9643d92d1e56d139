"""Arguments read right: where a phrase attaches, recipients, manner, unknown nouns, compounds,
exceptions and choices.

Every sentence here is made up for the test; each class has several of its own.
"""

from __future__ import annotations

import pytest
from compact import notation as tree

from lingua_bt import frames as F
from lingua_bt.language.interpretation.anaphora import resolved
from lingua_bt.language.parser import parse


def task(text: str) -> F.Task:
    frame = parse(text).frame
    assert isinstance(frame, F.Task), frame
    return frame


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a goal of motion after a place: the place says where the thing is now
        ("drop each sock on the bed into the basket", 'Subtree("drop_in", "sock", "basket")'),
        ("put everything on the desk onto the shelf", 'Subtree("put_on", "everything", "shelf")'),
        ("pour the milk in the jug into the glass", 'Subtree("pour_in", "milk", "glass")'),
        ("move the toys on the rug to the box", 'Subtree("move_to", "toy", "box")'),
        # a place after the destination describes the destination
        ("put the lamp on the table near the sofa", 'Subtree("put_on", "lamp", "table")'),
        ("hang the coat in the closet in the hall", 'Subtree("hang_in", "coat", "closet")'),
    ],
)
def test_a_phrase_locating_the_thing_or_the_destination(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_the_located_thing_keeps_its_place() -> None:
    sock = task("drop each sock on the bed into the basket").args[0]
    assert isinstance(sock, F.ObjectFrame)
    assert [(r.preposition, r.object.to_dict()["noun"]) for r in sock.relations] == [("on", "bed")]


@pytest.mark.parametrize(
    ("one", "other", "expected"),
    [
        ("hand me the scissors", "hand the scissors to me", 'Subtree("hand_to", "scissors", "me")'),
        (
            "give the cat its dinner",
            "give its dinner to the cat",
            'Subtree("give_to", "dinner", "cat")',
        ),
        ("show us the map", "show the map to us", 'Subtree("show_to", "map", "me")'),
        ("fetch me a blanket", "fetch a blanket for me", 'Subtree("fetch_for", "blanket", "me")'),
        ("cook us some rice", "cook some rice for us", 'Subtree("cook_for", "rice", "me")'),
    ],
)
def test_one_argument_order_for_a_recipient_whatever_the_surface(
    one: str, other: str, expected: str
) -> None:
    assert tree(one) == expected
    assert tree(other) == expected
    a, b = task(one), task(other)
    assert (a.name, [x.type for x in a.args]) == (b.name, [x.type for x in b.args])


@pytest.mark.parametrize(
    ("text", "expected", "manner"),
    [
        ("serve the soup hot", 'Subtree("serve", "soup")', "hot"),
        ("serve it cold", 'Subtree("serve", "it")', "cold"),
        ("paint the gate green", 'Subtree("paint", "gate")', "green"),
    ],
)
def test_a_manner_word_after_the_object_is_no_object(text: str, expected: str, manner: str) -> None:
    assert tree(text) == expected
    assert manner in task(text).adverbs


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("keep the milk cold", 'Assert("milk", "cold")'),
        ("leave the window open", 'Assert("window", "open")'),
    ],
)
def test_a_state_to_keep_is_a_goal_not_a_manner(text: str, expected: str) -> None:
    """ "keep X cold", "leave X open": the state is what is asked for (made true, then kept),
    not a way of doing a "keep" task no robot knows (``requests/wishes.py``: a state kept)."""
    assert tree(text) == expected


def test_a_property_before_its_verb_is_still_a_verb() -> None:
    assert tree("fill the cup , open the door") == (
        'Sequence(Subtree("fill", "cup"), Subtree("open", "door"))'
    )


@pytest.mark.parametrize(
    ("text", "noun"),
    [
        ("wipe the kitchen counter", "kitchen counter"),
        ("grab the remote control", "remote control"),
        ("tie up the trash bag", "trash bag"),
        ("dust the coffee table", "coffee table"),
        ("fetch that soft drink", "soft drink"),
        # a property before its noun describes it, even where WordNet lists the pair
        ("pour the hot water", "water"),
        ("brew some green tea", "tea"),
        # an amount gives way to what it holds
        ("give me a cup of tea", "tea"),
    ],
)
def test_compounds_stay_whole(text: str, noun: str) -> None:
    frame = task(text)
    nouns = [a.noun for a in frame.args if isinstance(a, F.ObjectFrame)]
    assert nouns[0] == noun, nouns


@pytest.mark.parametrize(
    ("text", "expected", "excepted"),
    [
        ("pick up everything but the spoons", 'Subtree("pick_up", "everything")', "spoon"),
        ("wash every plate apart from the big one", 'Subtree("wash", "plate")', "plate"),
        (
            "put all the toys except the ball in the box",
            'Subtree("put_in", "toy", "box")',
            "ball",
        ),
        (
            "move every chair other than the red one to the wall",
            'Subtree("move_to", "chair", "wall")',
            "chair",
        ),
        ("dust all the shelves except for the top one", 'Subtree("dust", "shelf")', "shelf"),
    ],
)
def test_an_exception_describes_the_object_never_the_verb(
    text: str, expected: str, excepted: str
) -> None:
    assert tree(text) == expected
    (relation,) = task(text).args[0].relations  # type: ignore[attr-defined]
    assert relation.preposition == "except"
    assert resolved(relation.object).noun == excepted  # type: ignore[union-attr]


def test_but_between_clauses_still_joins_them() -> None:
    assert tree("wash the cups but do not dry them") == (
        'Sequence(Subtree("wash", "cup"), Not(Subtree("dry", "cup")))'
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a word the lexicon lacks, where the syntax wants a noun, is a noun
        ("plug in the zorblat", 'Subtree("plug_in", "zorblat")'),
        ("drop a spoon into a blicket", 'Subtree("drop_in", "spoon", "blicket")'),
        # ... and opening a clause before its object, a verb to learn (the robot asks how)
        ("frobnicate the lamp", 'Subtree("frobnicate", "lamp")'),
        (
            "pick up the cup and zorble it",
            'Sequence(Subtree("pick_up", "cup"), Subtree("zorble", "cup"))',
        ),
    ],
)
def test_an_unknown_word_takes_the_place_the_syntax_gives_it(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize("text", ["frobnicate", "asdf qwer zxcv"])
def test_an_unknown_word_with_no_place_is_named(text: str) -> None:
    result = parse(text)
    assert not result.ok and result.error is not None and result.error.kind == "UnknownWord"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "or" between things or places is a choice: one of them will do
        (
            "fetch a spoon or a fork",
            'Selector(Subtree("fetch", "spoon"), Subtree("fetch", "fork"))',
        ),
        (
            "carry the tray to the den or the porch",
            'Selector(Subtree("carry_to", "tray", "den"), Subtree("carry_to", "tray", "porch"))',
        ),
        # under a prohibition neither is done
        (
            "never touch the knife or open the oven",
            'Sequence(Not(Subtree("touch", "knife")), Not(Subtree("open", "oven")))',
        ),
    ],
)
def test_or_is_a_choice(text: str, expected: str) -> None:
    assert tree(text) == expected
