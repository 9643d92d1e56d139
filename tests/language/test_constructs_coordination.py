"""Coordination read right: shared objects and modifiers, verb ellipsis, "one" for a noun.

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
        # a verb with only a particle shares the object too
        (
            "switch on and test the kettle",
            'Sequence(Subtree("switch_on", "kettle"), Subtree("test", "kettle"))',
        ),
        (
            "turn off and unplug the heater",
            'Sequence(Subtree("turn_off", "heater"), Subtree("unplug", "heater"))',
        ),
        # the modifiers after the shared object cover both verbs
        (
            "open and close the drawer three times",
            'Repeat("3", Sequence(Subtree("open", "drawer"), Subtree("close", "drawer")))',
        ),
        (
            "scrub and rinse the pan until it is clean",
            'Until(Assert("pan", "clean"), Sequence(Subtree("scrub", "pan"), '
            'Subtree("rinse", "pan")))',
        ),
        (
            "stir and taste the sauce for two minutes",
            'ForDuration("120", Sequence(Subtree("stir", "sauce"), Subtree("taste", "sauce")))',
        ),
        # a verb with its own object keeps its scope
        (
            "pick up the ball and bounce it twice",
            'Sequence(Subtree("pick_up", "ball"), Repeat("2", Subtree("bounce", "ball")))',
        ),
        # motion and waiting keep no object
        ("wait and pick up the sock", 'Sequence(Subtree("wait"), Subtree("pick_up", "sock"))'),
    ],
)
def test_coordinated_verbs_share_the_object_and_its_modifiers(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "walk to the shed and after that to the pond twice",
            'Sequence(Subtree("walk_to", "shed"), Repeat("2", Subtree("walk_to", "pond")))',
        ),
        (
            "drive to the bakery , then to the bank",
            'Sequence(Subtree("drive_to", "bakery"), Subtree("drive_to", "bank"))',
        ),
        (
            "put the green ball in the basket and the yellow one in the box",
            'Sequence(Subtree("put_in", "ball", "basket"), Subtree("put_in", "ball", "box"))',
        ),
        (
            "hang the coat on the hook and the scarf on the chair",
            'Sequence(Subtree("hang_on", "coat", "hook"), Subtree("hang_on", "scarf", "chair"))',
        ),
        (
            "place the fork near the plate and the knife next to the glass",
            'Sequence(Subtree("place_near", "fork", "plate"), '
            'Subtree("place_next_to", "knife", "glass"))',
        ),
    ],
)
def test_verb_ellipsis_repeats_the_verb_before(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_list_of_objects_is_still_one_task() -> None:
    assert tree("put the fork and the knife in the drawer") == (
        'Sequence(Subtree("put_in", "fork", "drawer"), Subtree("put_in", "knife", "drawer"))'
    )


@pytest.mark.parametrize(
    ("text", "noun", "adjective"),
    [
        ("put the green ball in the basket and the yellow one in the box", "ball", "yellow"),
        ("take the big jar and the small one", "jar", "small"),
    ],
)
def test_a_described_one_stands_for_the_noun_before(text: str, noun: str, adjective: str) -> None:
    frame = parse(text).frame
    assert frame is not None
    ones = [a for a in F.walk(frame) if isinstance(a, F.Anaphora) and a.word == "one"]
    assert ones and isinstance(ones[0].resolved, F.ObjectFrame)
    assert (ones[0].resolved.noun, ones[0].resolved.adjectives) == (noun, (adjective,))


def test_a_one_with_nothing_before_stays_one() -> None:
    frame = parse("the striped one").frame
    assert isinstance(frame, F.ObjectFrame) and frame.noun == "one"
