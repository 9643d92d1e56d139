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


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a clause-initial verb's "of" takes a whole list ("dispose of"), a noun's does not
        ("get rid of the cans and the jars", None),
        (
            "dispose of the cans and the jars",
            'Sequence(Subtree("dispose_of", "can"), Subtree("dispose_of", "jar"))',
        ),
        (
            "take a bag of nuts and a cup",
            'Sequence(Subtree("take", "nut"), Subtree("take", "cup"))',
        ),
        # "from inside" is a source
        ("lift the plate from inside the oven", 'Subtree("lift_from", "plate", "oven")'),
        # a fused phrasal verb at the start of a clause
        ("pickup the towels", 'Subtree("pick_up", "towel")'),
        # a stranded locative preposition at the end of a clause adds nothing
        (
            "open the oven , take the tray inside",
            'Sequence(Subtree("open", "oven"), Subtree("take", "tray"))',
        ),
        # serial "go"/"come" before a verb is not written
        ("go fetch the newspaper", 'Subtree("fetch", "newspaper")'),
        ("go to the door", 'Subtree("go_to", "door")'),
        # "A by B-ing": B first
        (
            "open the window by pushing the latch",
            'Sequence(Subtree("push", "latch"), Subtree("open", "window"))',
        ),
    ],
)
def test_prepositional_verbs_serial_verbs_and_means(text: str, expected: str | None) -> None:
    if expected is None:  # only that it parses to a tree
        assert tree(text)
    else:
        assert tree(text) == expected


def test_conjoined_subjects_and_purpose_clauses_build_one_check_per_item() -> None:
    from lingua_bt.language import frames as F
    from lingua_bt.language.parser import parse

    frame = parse("if the jar and the tin are empty , refill them").frame
    assert isinstance(frame, F.If)
    cond = frame.condition
    assert isinstance(cond, F.Sequence)
    assert [c.subject.noun for c in cond.children] == ["jar", "tin"]  # type: ignore[attr-defined]
    # "A so that C": the action, then the goal; a pronoun for a set checks each item
    frame = parse("push the boxes and crates so that they are by the door").frame
    assert isinstance(frame, F.Sequence)
    checks = [c for c in frame.children if isinstance(c, F.Assertion)]
    assert [c.subject.noun for c in checks] == ["box", "crate"]  # type: ignore[attr-defined]
    assert all(c.property["preposition"] == "by" for c in checks)
    # a plural subject's base-form verb is a condition too
    frame = parse("turn the lamps so the shades face the wall").frame
    assert isinstance(frame, F.Sequence)
    assert isinstance(frame.children[-1], F.Assertion)
    # "make sure" of a single subject stays one goal assertion
    frame = parse("make sure the lamp is next to the sofa").frame
    assert isinstance(frame, F.Assertion) and frame.property["preposition"] == "next_to"
