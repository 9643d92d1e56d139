"""The household robot in conversation: repairs, chained methods, lessons, the example scripts."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.household import Household
from lingua_bt.domains.household.fast_downward import HybridPlanner

EXAMPLES = Path(__file__).resolve().parents[3] / "examples" / "household" / "scripts"


def _script(name: str, domain: Household) -> tuple[Session, list[str]]:
    session = Session(domain)
    lines = list(run_script(session, read_script((EXAMPLES / name).read_text().splitlines())))
    return session, [str(line) for line in lines]


def test_the_instant_ramen_script_cooks_it(kitchen: Household) -> None:
    session, lines = _script("make_ramen.txt", kitchen)
    assert kitchen.kb.holds("filled_with", "instantramen_1", "water")
    assert kitchen.kb.holds("hot", "instantramen_1")
    assert lines[-1] == "R: Yes." and session.root.idle


def test_the_boiling_water_script_boils_it(kitchen: Household) -> None:
    session, lines = _script("boil_water.txt", kitchen)
    assert kitchen.kb.holds("filled_with", "kettle", "water") and kitchen.kb.holds("hot", "kettle")
    assert lines[-1] == "R: Yes." and session.root.idle


def test_the_planner_inserts_the_walk_and_the_door(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    said = " ".join(say("put the glass into the microwave"))
    assert "go to the microwave" in said and "open the microwave" in said
    assert kitchen.kb.holds("in", "glass_1", "microwave") and kitchen.kb.holds("open", "microwave")


def test_a_method_chains_methods(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    say("boil the kettle")  # boil: fill_with (planned), then heat: put_on, turn_on
    assert kitchen.kb.holds("hot", "kettle") and kitchen.kb.holds("on", "kettle", "stove")
    assert kitchen.kb.holds("on", "stove")


def test_an_unknown_verb_is_asked_for_and_can_be_taught(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    assert say("stash the glass") == ["How do I stash the glass?"]
    say("put it in the sink")
    assert say("try")[-1] == "Did I finish the task?"
    say("yes")
    assert "stash" in session.methods and kitchen.kb.holds("in", "glass_1", "sink")
    say("pick up the glass")
    assert not kitchen.kb.holds("in", "glass_1", "sink")
    done = say("stash the glass")  # known now: done without a question
    assert len(done) == 1 and done[0].startswith("Done: the glass is in the sink")
    assert kitchen.kb.holds("in", "glass_1", "sink")


def test_the_living_room_switches_and_fills(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    say("switch on the television")
    assert living.kb.holds("on", "tv_1")
    say("put the game in the xbox")
    assert living.kb.holds("has_cd", "xbox_1")


def test_what_no_method_takes_is_asked_for(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    assert say("pick up the tv") == ["How do I pick up the tv?"]  # pick_up takes portable things


def test_the_session_plans_with_the_households_planner(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    planner = session.runtime.hooks["planner"]
    assert isinstance(planner, HybridPlanner)
    repairs: list[tuple[str, float]] = []
    session.runtime.hooks["planned"] = lambda result, seconds: repairs.append(
        (result.status, seconds)
    )
    said = " ".join(say("put the mug in the sink"))
    assert repairs and all(status == "found" and seconds >= 0 for status, seconds in repairs)
    assert planner.used["builtin"] >= 1 and kitchen.kb.holds("in", "mug_1", "sink")
    # only what was unmet is said: the mug is graspable and the sink is a container already
    assert "I need to hold the mug first" in said and "graspable" not in said


def test_a_thing_said_to_be_where_it_is_not_is_used_from_where_it_is(
    kitchen: Household, talker
) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    assert not kitchen.kb.holds("on", "mug_1", "stove")
    said = say("pick up the mug on the stove")
    assert said[0] == "There is no mug on the stove; I'll use the mug."
    assert kitchen.kb.holds("holding", "robot", "mug_1")


def test_several_things_elsewhere_are_asked_about(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    said = say("pick up the plate on the stove")
    assert said[0] == "There is no plate on the stove."
    assert len(said) > 1  # then "which plate?" (these look alike: the robot takes the first)
    held = [p for p in ("plate_1", "plate_2") if kitchen.kb.holds("holding", "robot", p)]
    assert len(held) == 1


def test_a_thing_that_is_nowhere_is_still_not_seen(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    said = " ".join(say("pick up the bowl under the fridge"))
    assert "I can't see a bowl" in said and "There is no" not in said


def test_a_word_the_home_cannot_check_is_dropped_and_said(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    # the files give no colours or makes: the one kettle is used, and the robot says why
    _, say = talker(kitchen)
    said = say("grab the turquoise kettle")
    assert said[0] == "I can't tell which kettle is the turquoise kettle; I'll use the kettle."
    assert kitchen.kb.holds("holding", "robot", "kettle")
    say("put the kettle on the counter")
    said = say("grab the enamel kettle under the sink")
    assert said[0].startswith("There is no enamel kettle under the sink. I can't tell")
    assert kitchen.kb.holds("holding", "robot", "kettle")


def test_unchecked_words_among_several_things_are_asked_about(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    said = say("pick up the heavy plate")
    assert said[0] == "I can't tell which plate is the heavy plate."
    assert len(said) > 1  # then which plate (they look alike: the robot takes the first)
    assert any(kitchen.kb.holds("holding", "robot", p) for p in ("plate_1", "plate_2"))


def test_words_the_home_can_check_are_kept(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    # ... and the words it names its kinds by: "the right door" is never the left one
    assert {"right", "instant", "front"} <= kitchen.kind_words()
    _, say = talker(kitchen)
    assert say("open the right fridge door")[-1] == "Done: the fridge right door is open."
    assert "I can't see a right back burner" in " ".join(say("turn on the right back burner"))
    assert "I can't see a hot mug" in " ".join(say("pick up the hot mug"))
    # "salt" names a thing here: "the salt plate" is not a plate whatever it is
    assert "I can't see a salt plate" in " ".join(say("pick up the salt plate"))


def test_picking_up_a_content_picks_up_what_holds_it(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    say("fill the mug with water")
    say("put the mug on the counter")
    assert not kitchen.kb.holds("holding", "robot", "mug_1")
    assert say("pick up the water") == ["Done."]
    assert kitchen.kb.holds("holding", "robot", "mug_1")
    said = say("take the coffee")  # nothing in this kitchen holds coffee
    assert said == ["I couldn't take the coffee: nothing I can pick up holds the coffee"]


def test_ramen_goes_into_a_fixture_as_any_thing_does(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(kitchen)
    say("put the boiled egg in the microwave")  # not "add" (that is into a vessel)
    assert kitchen.kb.holds("in", "boiledegg_1", "microwave")


def test_making_sure_of_what_already_holds_is_done(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    assert say("is the tv off") == ["Yes."]
    assert not any("couldn't" in line for line in say("make sure the tv is off"))
    say("switch the tv on")
    assert say("is the tv off") == ["No."]


def test_only_where_a_thing_is_is_looked_past(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    _, say = talker(living)
    said = " ".join(say("pick up the books under the armchair"))  # where: looked past
    assert said.startswith("There are no books under the armchair; I'll use the two books.")
    said = " ".join(say("pick up the pillow of the television"))  # what it is: not looked past
    assert "There is no" not in said and "I can't see a pillow" in said


def test_a_hesitant_polite_answer_answers_which_one(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(kitchen)
    assert say("pick up the cup") == ["Which cup: the glass one, the long one or the mug one?"]
    said = say("erm, the second one please")
    assert said[-1].startswith("Done: I am holding the long")
    assert kitchen.kb.holds("holding", "robot", "longcup_1")
    assert session.root.idle and not session.awaiting


def test_a_thing_asked_for_by_the_person_is_fetched(kitchen: Household, talker) -> None:  # type: ignore[no-untyped-def]
    # The recipient is the prepositional argument whatever the surface ("give me X" = "give X to
    # me"): each verb of handing over has a method taking the thing and the person.
    session, say = talker(kitchen)
    say("give me the coke")
    assert kitchen.kb.holds("holding", "robot", "coke_1")
    session, say = talker(kitchen)
    say("pass the coke to me")
    assert kitchen.kb.holds("holding", "robot", "coke_1")
    assert session.root.idle and not session.awaiting


def test_bringing_to_a_person_fetches_it(living: Household, talker) -> None:  # type: ignore[no-untyped-def]
    session, say = talker(living)
    said = say("bring us the remote")
    assert said[-1].startswith("Done")
    assert any(
        living.kb.holds("holding", "robot", t.id)
        for t in living.kb.things()
        if "remote" in t.id.lower()
    )
    assert session.root.idle
