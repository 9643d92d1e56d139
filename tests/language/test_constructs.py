"""One test per construct fixed against the VEIL gold set (docs/notation.md conventions).

Each case is a construct, written with other words than the corpus sentences it came from.
"""

from __future__ import annotations

import pytest

from lingua_bt.pipeline import parse_json


def tree(text: str) -> str:
    out = parse_json(text)
    assert out["ok"], (text, out["error"])
    return str(out["tree"])


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # an attested adjective before a noun modifies it (dropped), not a noun-noun compound
        ("heat the instant noodles", 'Subtree("heat", "noodle")'),
        ("light the front left burner", 'Subtree("light", "burner")'),
        # ... but a rarely-adjective word stays part of the compound, and WordNet compounds stay
        ("take the vanilla syrup", 'Subtree("take", "vanilla syrup")'),
        ("wipe the coffee table", 'Subtree("wipe", "coffee table")'),
    ],
)
def test_adjective_versus_noun_modifier(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a with-verb keeps its "with" phrase even when another PP could take it
        ("fill the bucket with water at the tap", 'Subtree("fill_with", "bucket", "water")'),
        # source and destination: the destination is the verb's, the source describes the object
        ("move the plates from the shelf into the box", 'Subtree("move_in", "plate", "box")'),
    ],
)
def test_attachment_of_with_and_of_sources(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("carry the tray over to the sofa", 'Subtree("carry_to", "tray", "sofa")'),
        ("take the rubbish outside", 'Subtree("take_outside", "rubbish")'),
        ("stack the plates together on the shelf", 'Subtree("stack_on", "plate", "shelf")'),
        ("put them in the box one at a time", 'Subtree("put_in", "them", "box")'),
    ],
)
def test_path_particles_and_manner_adjuncts(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_destination_after_an_earlier_object_is_not_a_phrasal_particle() -> None:
    assert tree("grab the kettle , rinse it , set on the stove") == (
        'Sequence(Subtree("grab", "kettle"), Subtree("rinse", "kettle"), '
        'Subtree("set_on", "kettle", "stove"))'
    )
    # a phrasal verb of a complete-object verb keeps its particle
    assert tree("put the pan in the oven and turn on the oven") == (
        'Sequence(Subtree("put_in", "pan", "oven"), Subtree("turn_on", "oven"))'
    )
    # with nothing named before, "put on" is the phrasal verb
    assert tree("put on the hat") == 'Subtree("put_on", "hat")'
