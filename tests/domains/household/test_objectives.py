"""Multi-step household tasks reach their objective's goal: dialogue scripts of our own, each
ending in the world the objective names (``bench/household_goals.py``)."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.bench.household_goals import reached
from lingua_bt.domains.household import Household

MAKING_RAMEN, MAKING_AFFOGATO, BOILING_WATER, GAME_NIGHT, STUDY_NIGHT = 1, 2, 3, 6, 9


def test_a_pot_put_on_a_lit_stove_goes_on_the_fire(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    say("turn on the stove")
    say("fill the kettle with water")
    say("put the kettle on the stove")
    burner = next(b for b in kitchen.named("stove fire") if kitchen.kb.holds("on", "kettle", b))
    assert kitchen.kb.holds("on", burner) and kitchen.kb.holds("hot", "kettle")
    assert reached(kitchen, BOILING_WATER) and session.root.idle


def test_heating_a_thing_on_the_stove_puts_it_there_lit(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    assert say("heat the kettle on the stove")[-1].startswith("Done")
    assert kitchen.kb.holds("on", "kettle", "stove") and kitchen.kb.holds("hot", "kettle")


def test_boiling_the_water_on_the_stove_fills_and_heats_the_pot(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    say("boil the water on the stove")
    assert kitchen.kb.holds("filled_with", "kettle", "water") and kitchen.kb.holds("hot", "kettle")
    assert reached(kitchen, BOILING_WATER) and session.root.idle


def test_boiling_water_in_the_microwave_uses_a_mug(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    say("fill the mug with water")
    say("boil it in the microwave")
    assert kitchen.kb.holds("in", "mug_1", "microwave") and kitchen.kb.holds("hot", "mug_1")
    assert kitchen.kb.holds("filled_with", "mug_1", "water")
    assert reached(kitchen, BOILING_WATER) and session.root.idle


def test_cooking_the_ramen_in_the_pot_makes_ramen(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    assert not reached(kitchen, MAKING_RAMEN)
    say("cook that ramen in the kettle")
    say("any of them")
    assert reached(kitchen, MAKING_RAMEN) and session.root.idle


def test_make_sure_plans_what_does_not_hold_yet(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(living)
    pillows = living.named("pillow")
    said = say("ensure every pillow is on the loveseat")
    assert said[-1].startswith("Done")
    assert all(living.kb.holds("on", p, "loveseat_1") for p in pillows)
    assert say("ensure every pillow is on the loveseat") == ["That's already the case."]
    say("make sure the tv is on")
    assert living.kb.holds("on", "tv_1") and session.root.idle


def test_make_sure_says_what_it_cannot_find(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    assert say("ensure that the unicorn is upon the loveseat") == [
        "I don't know anything called 'unicorn' here."
    ]


def test_make_sure_fills_and_heats_in_the_kitchen(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    say("make sure the kettle is on the stove")
    assert kitchen.kb.holds("on", "kettle", "stove") and session.root.idle


def test_a_thing_put_to_a_cup_goes_into_it(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    say("carry ice cream to mug")
    assert kitchen.kb.holds("filled_with", "mug_1", "ice_cream_content")
    say("put the glass on the plate")  # a plate has a top: on it
    assert any(kitchen.kb.holds("on", "glass_1", p) for p in kitchen.named("plate"))


def test_a_game_moved_to_the_console_goes_into_it(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(living)
    say("move the cd to the xbox")
    say("put the beer to the garbage bin")
    say("turn on the tv")
    assert living.kb.holds("has_cd", "xbox_1") and reached(living, GAME_NIGHT)
    assert living.kb.holds("in", "beer_1", "garbagebin_1") and session.root.idle


def test_taking_a_content_out_of_a_place_takes_what_holds_it(data: Path, talker) -> None:  # type: ignore[no-untyped-def]
    home = Household("kitchen7", data)
    _, say = talker(home)
    assert say("take the coffee out of the microwave")[-1] == "Done."
    held = [h for h in home.relations.holders("coffee") if home.kb.holds("holding", "robot", h)]
    assert held


def test_a_content_named_as_the_place_stands_for_what_holds_it(data: Path, talker) -> None:  # type: ignore[no-untyped-def]
    home = Household("kitchen7", data)
    session, say = talker(home)
    assert not reached(home, MAKING_AFFOGATO)
    say("add the ice cream into the coffee")  # into the cup the coffee is in
    assert reached(home, MAKING_AFFOGATO) and session.root.idle


def test_the_ramen_added_to_the_boiled_water_makes_ramen(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    say("boil the water")
    say("add the ramen to the water")
    say("any of them")
    assert reached(kitchen, MAKING_RAMEN) and session.root.idle


def test_make_sure_there_is_a_thing_somewhere_moves_one(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    books = living.named("book")
    assert len(books) > 1
    say("make sure one book is on the coffee table")
    on_table = [b for b in books if any(living.kb.holds("on", b, t) for t in living.named("table"))]
    assert len(on_table) == 1 and reached(living, STUDY_NIGHT) == (
        not living.kb.holds("on", "tv_1")
    )
