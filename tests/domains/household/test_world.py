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
