"""The household robot in conversation: repairs, chained methods, lessons, the example scripts."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.household import Household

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
