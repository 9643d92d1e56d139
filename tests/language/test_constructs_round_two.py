"""Classes of misreadings fixed in issue 12's second accuracy round, each tested on sentences
made up for the class (none from the corpus)."""

from __future__ import annotations

import pytest
from compact import tree

from lingua_bt import frames as F
from lingua_bt.frames import frame_from_dict
from lingua_bt.language.parser import parse
from lingua_bt.pipeline import frame_notation


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a run-on whose second imperative is spelled like a participle ("put", "set") is two
        # tasks, the second one's object unsaid, not "the lid (that was) put on the pot"
        (
            "grab the lid put on the pot",
            'Sequence(Subtree("grab", "lid"), Subtree("put_on", "lid", "pot"))',
        ),
        (
            "lift the jar put it on the bench",
            'Sequence(Subtree("lift", "jar"), Subtree("put_on", "jar", "bench"))',
        ),
        # ... while a participle that is no imperative still describes its noun
        ("carry the box placed on the stool", 'Subtree("carry", "box")'),
        (
            "go to the porch open the gate",
            'Sequence(Subtree("go_to", "porch"), Subtree("open", "gate"))',
        ),
    ],
)
def test_run_on_imperatives(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a verb WordNet never has a person do without an object, with a phrase and no object,
        # acts on the previous task's object
        (
            "gather the towels and distribute among the bedrooms",
            'Sequence(Subtree("gather", "towel"), Subtree("distribute_among", "towel", "bedroom"))',
        ),
        (
            "grab the jug and place on the windowsill",
            'Sequence(Subtree("grab", "jug"), Subtree("place_on", "jug", "windowsill"))',
        ),
        # a verb a person does alone keeps no object ("play with the dog" is no playing of it)
        (
            "fetch the ball and play with the puppy",
            'Sequence(Subtree("fetch", "ball"), Subtree("play_with", "puppy"))',
        ),
    ],
)
def test_unsaid_object_recovered(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "away"/"out" already say where a discarded thing goes: "on the desk" locates it
        ("throw away the wrappers on the desk", 'Subtree("throw_away", "wrapper")'),
        ("toss out the peels next to the stove", 'Subtree("toss_out", "peel")'),
        # a container it goes into stays the destination
        ("throw away the wrappers into the bin", 'Subtree("throw_away_in", "wrapper", "bin")'),
        # other verbs keep their destination
        ("put away the mugs on the shelf", 'Subtree("put_away_on", "mug", "shelf")'),
    ],
)
def test_discarding_verbs_locate_their_object(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("stop vacuuming", 'Cancel(Subtree("vacuum"))'),
        ("quit stacking the cups on the tray", 'Cancel(Subtree("stack_on", "cup", "tray"))'),
        ("cease watering the plants", 'Cancel(Subtree("water", "plant"))'),
        # a cancel verb alone or with what the robot is doing cancels everything
        ("stop", "Cancel()"),
        ("quit whatever you are doing", "Cancel()"),
    ],
)
def test_stop_doing_is_a_cancel_of_that_task(text: str, expected: str) -> None:
    result = parse(text)
    assert result.frame is not None, result.error
    assert frame_notation(result.frame) == expected


def test_stop_doing_frame_round_trips_through_the_contract() -> None:
    frame = parse("stop mopping the hall").frame
    assert isinstance(frame, F.Cancel) and isinstance(frame.task, F.Task)
    assert frame.task.name == "mop" and frame.task.args[0].noun == "hall"
    data = frame.to_dict()
    assert data["type"] == "task" and data["dialogue"] == "cancel" and len(data["args"]) == 1
    assert frame_from_dict(data) == frame


def test_a_cancel_verb_with_a_thing_is_a_task() -> None:
    assert tree("stop the mixer") == 'Subtree("stop", "mixer")'


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a decade says which things, as an adjective does (dropped like one)
        ("play some 90s pop songs", 'Subtree("play", "song")'),
        ("put on the 1970s records", 'Subtree("put_on", "record")'),
        # "closer to" is a preposition of its own, a distance before it says how much
        (
            "slide the lamp three inches closer to the bed",
            'Subtree("slide_closer_to", "lamp", "bed")',
        ),
        ("move the sofa closer to the window", 'Subtree("move_closer_to", "sofa", "window")'),
    ],
)
def test_decades_and_comparative_places(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_fraction_before_a_state_is_its_degree_kept_as_an_adverb() -> None:
    frame = parse("fill the jug 3/4 full with milk").frame
    assert isinstance(frame, F.Task) and frame.name == "fill_with"
    assert "3/4" in frame.adverbs
    # a fraction that is the whole value stays the value
    assert tree("turn the volume to 1/2") == 'Subtree("turn_to", "volume", "1/2")'


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # one phrasal verb, one particle: a word before the object that can describe it does
        ("switch back left lamp off", 'Subtree("switch_off", "lamp")'),
        ("turn the back left burner on", 'Subtree("turn_on", "burner")'),
        # a particle alone before its object stays the verb's
        ("turn back the blanket", 'Subtree("turn_back", "blanket")'),
    ],
)
def test_particles_on_both_sides_of_the_object(text: str, expected: str) -> None:
    assert tree(text) == expected
