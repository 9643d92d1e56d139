"""The semantic fixes of the simulator's rules, each shown on the rule and in the simulation."""

from __future__ import annotations

from lingua_bt.domains.household import Household
from lingua_bt.domains.household.loader import rules_of


def _rule(data, name):  # type: ignore[no-untyped-def]
    return rules_of(data)[name]


def _effects(rule):  # type: ignore[no-untyped-def]
    return {str(e.literal): [str(c) for c in e.conditions] for e in rule.effects}


def test_pour_into_writes_the_target_state_not_the_reverse(data) -> None:  # type: ignore[no-untyped-def]
    effects = _effects(_rule(data, "pour-into"))
    assert effects["(state ?y Ramen)"] == ["(state ?x Ramen)"]
    assert "(state Ramen ?y)" not in effects


def test_pouring_moves_chips_too(data) -> None:  # type: ignore[no-untyped-def]
    assert _effects(_rule(data, "pour-into"))["(state ?y Chips)"] == ["(state ?x Chips)"]
    assert "(not (state ?x Garbage))" in _effects(_rule(data, "pour"))


def test_the_microwave_heats_what_is_in_it(kitchen: Household) -> None:
    w = kitchen.world
    for step in (
        "moveto Mug_1",
        "grasp Mug_1",
        "moveto Microwave",
        "open Microwave",
        "keep Mug_1 In Microwave",
    ):
        assert w.run(step.split()[0], step.split()[1:]).ok, step
    assert w.run("press", ["MicrowaveButton"]).ok
    assert ("state", "mug_1", "temperatureHigh") in w.facts
    assert "microwave-contents" in w.rules["press_MicrowaveButton"].fixed


def test_squeezing_passes_the_bottles_vanilla_on(data) -> None:  # type: ignore[no-untyped-def]
    assert _effects(_rule(data, "squeeze"))["(state ?y Vanilla)"] == ["(state ?x Vanilla)"]


def test_the_stove_heats_what_stands_on_its_burner(kitchen: Household) -> None:
    w = kitchen.world
    for step in (
        "moveto Kettle",
        "grasp Kettle",
        "moveto Stove",
        "keep Kettle On StoveFire_2",
        "turn StoveKnob_2",
    ):
        assert w.run(step.split()[0], step.split()[1:]).ok, step
    assert ("state", "kettle", "temperatureHigh") in w.facts


def test_the_fridge_keeps_are_about_the_fridge(kitchen: Household) -> None:
    w = kitchen.world
    for step in (
        "moveto Glass_1",
        "grasp Glass_1",
        "moveto Fridge",
        "open FridgeRightDoor",
        "keep Glass_1 In Fridge",
    ):
        assert w.run(step.split()[0], step.split()[1:]).ok, step
    assert ("In", "glass_1", "fridge") in w.facts


def test_moving_away_ends_being_near_the_old_place(kitchen: Household) -> None:
    w = kitchen.world
    assert w.run("moveto", ["Sink"]).ok
    assert "sink" in w.near_robot()
    assert w.run("moveto", ["Fridge"]).ok
    assert "sink" not in w.near_robot() and "fridge" in w.near_robot()
    assert not w.run("turn", ["SinkKnob"]).ok  # too far from the sink now
