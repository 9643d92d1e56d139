"""Objects, names, initial relations and the controller of the simulated home."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.domains.household import Household
from lingua_bt.domains.household.actions import STEP_SECONDS
from lingua_bt.domains.household.loader import rules_of
from lingua_bt.domains.household.naming import analyse_names, class_words
from lingua_bt.domains.household.scene import Scene, SceneObject, load_catalog
from lingua_bt.domains.household.world import SPEED, World


def test_classes_and_parts_come_from_the_names() -> None:
    names = analyse_names(
        [
            "Tv_1",
            "Tv_1PowerButton",
            "tv_1Remote_1",
            "Tv_1Remote_1MuteButton",
            "Stove",
            "StoveKnob_3",
            "coffeeTable_1",
            "Studytable_1",
            "Counter1_1",
        ]
    )
    assert names["tv_1powerbutton"].type == "tv power button"
    assert names["tv_1powerbutton"].owner == "tv_1"
    assert names["tv_1remote_1mutebutton"].owner == "tv_1remote_1"
    assert names["stoveknob_3"].type == "stove knob"
    assert names["coffeetable_1"].type == "coffee table"
    assert names["studytable_1"].type == "study table"
    assert names["counter1_1"].type == "counter"
    assert class_words("BagOfChips") == ("bag", "of", "chips")


def test_names_match_whatever_their_case(kitchen: Household, living: Household) -> None:
    assert living.world.resolve("Tv_1") == living.world.resolve("tv_1") == "tv_1"
    assert kitchen.world.resolve("mug_1") == "mug_1"
    assert kitchen.world.resolve("Nothing_1") is None


def test_supports_are_found_on_the_ground_plane(data: Path) -> None:
    catalog, rules = load_catalog(data / "Objects.xml"), rules_of(data)
    scene = Scene(
        "test",
        (
            SceneObject("Counter_1", (0.0, 10.0, 0.0)),
            SceneObject("Mug_1", (5.0, 50.0, 10.0)),  # 11 away on x–z, 40 up
            SceneObject("Sink", (0.0, 50.0, 60.0)),  # level with the mug, far on z
        ),
    )
    world = World(scene, catalog, rules)
    assert ("On", "mug_1", "counter_1") in world.facts
    assert ("On", "mug_1", "sink") not in world.facts


def test_states_come_from_the_file_and_the_class_defaults(living: Household) -> None:
    facts = living.world.facts
    assert ("state", "bagofchips_1", "Chips") in facts  # HasChips=12
    assert ("state", "cd_1", "CD") in facts  # a default of Objects.xml
    assert ("state", "tv_1", "Volume") not in facts  # Volume=20 is quiet


def test_an_unknown_instruction_or_object_is_refused_in_words(kitchen: Household) -> None:
    w = kitchen.world
    assert "no Spaceship" in w.run("moveto", ["Spaceship"]).why
    assert "don't know" in w.run("juggle", ["Mug_1"]).why
    refused = w.run("grasp", ["Mug_1"])
    assert not refused.ok and refused.unmet and refused.unmet[0].predicate == "Near"


def test_a_skill_takes_the_time_its_distance_needs(kitchen: Household) -> None:
    w = kitchen.world
    target = max(w.positions, key=w.travel_seconds)
    start = kitchen.clock.now()
    far = w.travel_seconds(target)
    action = kitchen.action("go_to", [target])
    action.setup()
    while action.status.name != "SUCCESS":
        action.tick_once()
        kitchen.step()
        assert action.status.name != "FAILURE", action.feedback_message
    took = kitchen.clock.now() - start
    assert far > 2 * STEP_SECONDS and abs(took - far) <= kitchen.tick_seconds * 2
    assert w.travel_seconds(target) == 0.0 and target in w.near_robot()
    assert SPEED > 0


def test_an_instruction_that_would_change_nothing_is_done_already(kitchen: Household) -> None:
    w = kitchen.world
    for step in ("moveto Kettle", "grasp Kettle"):
        assert w.run(step.split()[0], step.split()[1:]).ok
    before = set(w.facts)
    again = w.run("grasp", ["Kettle"])  # the rule refuses: the kettle is held
    assert again.ok and again.already and w.facts == before
    assert w.run("moveto", ["Kettle"]).ok  # the robot "goes to" what it holds
    assert w.run("grasp", ["Kettle"]).already  # still nothing to do
    assert not w.run("grasp", ["Stove"]).ok  # refused, and it would change things


def test_the_robot_is_near_what_is_within_reach_of_where_it_stands(kitchen: Household) -> None:
    w = kitchen.world
    for step in ("moveto Kettle", "grasp Kettle", "moveto Sink", "keep Kettle On Sink"):
        assert w.run(step.split()[0], step.split()[1:]).ok
    assert w.run("grasp", ["Kettle"]).ok  # no (Near Robot Kettle) fact: it is within reach


def test_the_corpus_simulator_keeps_the_robot_near_every_place_it_went(data: Path) -> None:
    visited = Household("kitchen3", data, nearness="visited").world
    reach = Household("kitchen3", data).world
    for w in (visited, reach):
        assert w.run("moveto", ["Sink"]).ok and w.run("moveto", ["Fridge"]).ok
    assert "sink" in visited.near_robot() and "sink" not in reach.near_robot()
    assert "moveto-leaves" not in visited.rules["moveto"].fixed
    assert visited.run("turn", ["SinkKnob"]).ok and not reach.run("turn", ["SinkKnob"]).ok


def test_a_content_is_hot_when_what_holds_it_is(kitchen: Household) -> None:
    """ "The water is boiling" is said of the water; the rules heat the kettle holding it."""
    relations, world = kitchen.relations, kitchen.world
    facts, positions, robot = world.snapshot()
    world.restore((facts | {("state", "kettle", "Water")}, positions, robot))
    assert relations.holders("water") == ["kettle"]
    assert not relations.holds("hot", "water", None)
    world.restore(
        (
            facts | {("state", "kettle", "Water"), ("state", "kettle", "temperatureHigh")},
            positions,
            robot,
        )
    )
    assert relations.holds("hot", "water", None)
    assert not relations.holds("hot", "coffee", None)  # nothing holds coffee


def test_off_is_a_switchable_thing_that_is_not_on(living: Household) -> None:
    kb = living.kb
    assert kb.holds("off", "tv_1") and not kb.holds("on", "tv_1")
    assert not kb.holds("off", "pillow_1")  # a pillow is neither on nor off
