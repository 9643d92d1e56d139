"""The household robot says what happened: an action that changed nothing is not done, and a
thing is never full and empty at once."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.domains.household import Household


def test_pouring_from_an_empty_can_is_not_done(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    assert say("is the coke empty?") == ["Yes."]  # kitchen3's can of coke is written Filled=False
    said = say("pour the coke into the long cup")
    assert said[-1].endswith("the coke is empty.") and not said[-1].startswith("Done")
    assert say("is the long cup empty?") == ["Yes."]
    assert not kitchen.kb.holds("full", "longcup_1")
    assert session.root.idle


def test_pouring_a_full_glass_fills_the_mug_and_says_done(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    say("fill the glass with water")
    assert say("is the glass full?") == ["Yes."] and say("is the glass empty?") == ["No."]
    assert say("pour the glass into the mug")[-1].startswith("Done")
    assert kitchen.kb.holds("filled_with", "mug_1", "water")
    assert say("is the mug full?") == ["Yes."] and say("is the mug empty?") == ["No."]


def test_a_bowl_of_chips_written_not_filled_is_full_not_empty(data: Path, talker) -> None:  # type: ignore[no-untyped-def]
    home = Household("livingRoom1", data)  # its bowl: Filled=False, HasChips=True
    _, say = talker(home)
    assert home.kb.holds("filled_with", "bowl_1", "chips_content")
    assert say("is the bowl full?") == ["Yes."] and say("is the bowl empty?") == ["No."]


def test_pouring_a_thing_out_leaves_it_empty_and_not_full(kitchen: Household) -> None:
    world = kitchen.world
    world.facts.add(("state", "mug_1", "Coffee"))
    world.facts.add(("state", "mug_1", "Filled"))
    world.facts.add(("Grasping", "robot", "mug_1"))
    outcome = world.run("pour", ["Mug_1"])
    kitchen.sync()
    assert outcome.ok and ("state", "mug_1", "Filled") in outcome.deleted
    assert kitchen.kb.holds("empty", "mug_1") and not kitchen.kb.holds("full", "mug_1")


def test_full_and_empty_never_hold_together_in_any_home(data: Path) -> None:
    for env in ("kitchen1", "kitchen3", "livingRoom1", "livingRoom7"):
        home = Household(env, data)
        for oid in home.world.objects:
            assert not (home.kb.holds("full", oid) and home.kb.holds("empty", oid)), (env, oid)


def test_a_button_whose_conditions_fail_says_which(living: Household) -> None:
    from lingua_bt.domains.household.actions import nothing_happened

    world = living.world
    world.facts.discard(("state", "tv_1", "IsOn"))
    world.facts.add(("Grasping", "robot", "tv_1remote_1"))
    outcome = world.run("press", ["Tv_1Remote_1VolumeUpButton"])
    assert outcome.ok and not outcome.added  # it ran: the tv is off, so the volume stays
    assert nothing_happened(world, outcome, living) == "the tv is not on."
