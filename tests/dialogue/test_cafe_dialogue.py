"""The café robot end to end: the shipped scripts, and the turns of a request dialogue."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import pytest

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.cafe import Cafe
from lingua_bt.interfaces.cli import main

pytestmark = pytest.mark.usefixtures("cafe_spec_path")
SCRIPTS = resources.files("lingua_bt") / "examples" / "cafe" / "scripts"


def play(lines: list[str], session: Session | None = None) -> tuple[Session, list[str]]:
    session = session or Session(Cafe())
    said = [str(line) for line in run_script(session, read_script(lines))]
    return session, said


def script(name: str) -> list[str]:
    return (SCRIPTS / name).read_text(encoding="utf-8").splitlines()


def holds(session: Session, *atoms: str) -> bool:
    kb = session.domain.kb
    out = []
    for atom in atoms:
        negated = atom.startswith("~")
        predicate, *terms = atom.lstrip("~").split("_")
        out.append(kb.holds(predicate, *terms) != negated)
    return all(out)


def test_a_polite_request_of_two_sentences_is_served() -> None:
    session, said = play(script("serve.txt"))
    assert holds(session, "On_Coffee_WindowTable4", "~On_Chips_Bar")
    assert said[-1] == "R: You're welcome."
    assert session.root.idle and not session.awaiting


def test_an_offer_taken_up_is_carried_out() -> None:
    session, said = play(script("offer.txt"))
    assert "R: Shall I turn on a light?" in said
    assert holds(session, "Active_TubeLight") or holds(session, "Active_HallLight")


def test_an_offer_declined_does_nothing() -> None:
    session, said = play(["It's rather dark in here.", "no thanks"])
    assert said[-1] == "R: All right, I'll leave it."
    assert holds(session, "~Active_TubeLight", "~Active_HallLight")


def test_a_condition_that_holds_costs_nothing_and_a_choice_takes_one_branch() -> None:
    session, _said = play(script("choice.txt"))
    assert holds(session, "Holding_Milk", "~Closed_Curtain")  # the AC was on already
    assert holds(session, "On_Cake_Table1") != holds(session, "On_Cake_Table2")


def test_where_the_customer_sits_is_remembered_between_turns() -> None:
    session, _said = play(script("seated.txt"))
    assert holds(session, "On_Sandwiches_Table3", "IsClean_Floor", "~RobotNear_Bar")


def test_questions_instead_of_guesses() -> None:
    session, said = play(["Please take a cake to the table."])
    assert said[-1] == "R: Which table do you mean: table 1, table 2 or table 3?"
    assert session.root.idle and not session.domain.kb.holds("Holding", "Cake")


def test_an_unknown_verb_is_taught_like_anywhere_else() -> None:
    _session, said = play(["please spruce up the lounge area"])
    assert said[-1] == "R: How do I spruce up the lounge area?"


def test_lingua_run_writes_the_state_of_the_cafe(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    script_file = tmp_path / "s.txt"
    script_file.write_text("Could you switch on the hall light, please?\n", encoding="utf-8")
    state = tmp_path / "state.json"
    assert main(["run", "--domain", "cafe", str(script_file), "--state-json", str(state)]) == 0
    assert ["Active", "HallLight"] in json.loads(state.read_text())["relations"]


@pytest.mark.parametrize(
    "request_words, answer",
    [
        ("put the pear on the windowsill", "I can't put that: there is no pear here."),
        ("could you dance with the kipper?", "I don't know how to dance with the kipper."),
        ("what is the wifi password?", "I can't answer that kind of question yet."),
        ("zorble the tray", "Sorry, I don't know the word 'zorble'."),
    ],
)
def test_a_request_it_cannot_serve_is_answered_with_a_question(
    request_words: str, answer: str
) -> None:
    session = Session(Cafe())
    session.hear(request_words)
    session.run_until_idle(200)
    (said,) = session.said_since(1)
    assert said.startswith(answer) and said.endswith("?")
    assert session.root.idle and not session.root.children


def test_a_task_named_by_its_words_is_answered_as_lingua_goal_answers_it() -> None:
    # no thing of the café is said: no lesson (docs/cafe.md), the robot says it cannot and
    # asks, idle, as ``lingua goal`` does
    session = Session(Cafe())
    session.hear("could you whistle a tune?")
    session.run_until_idle(50)
    assert session.said_since(1) == [
        "I don't know how to whistle a tune. Is there something else I can do for you?"
    ]
    assert session.root.idle and not session.root.children


def test_thanks_alone_is_answered_in_kind() -> None:
    session = Session(Cafe())
    session.hear("Thanks, that was lovely!")
    session.run_until_idle(50)
    assert session.said_since(1) == ["You're welcome."]


def test_the_answer_to_which_one_carries_out_the_request() -> None:
    session, said = play(["Please take a cake to the table.", "the second table"])
    assert holds(session, "On_Cake_Table2")
    assert session.root.idle and not session.awaiting
    assert "R: I'm not waiting for an answer." not in said


def test_an_answer_naming_none_of_them_asks_again() -> None:
    session, said = play(["Carry some water over to that window table.", "the bar"])
    assert said[-1] == (
        "R: Which window table do you mean: window table 6, window table 4 or window table 5?"
    )
    _session, said = play(["window table 5"], session)
    assert holds(session, "On_Water_WindowTable5")


def test_a_condition_is_tested_in_the_world_never_brought_about() -> None:
    session, said = play(["If the air conditioner is running, draw the blinds."])
    assert said[-2:] == [
        "R: The air conditioner isn't running, so I didn't draw the blinds.",
        "R: Is there something else I can do for you?",
    ]
    assert holds(session, "~Active_AC", "~Closed_Curtain") and session.root.idle
    _session, said = play(["Turn the AC on.", "If the AC is on, draw the blinds."], session)
    assert holds(session, "Active_AC", "Closed_Curtain")
    assert session.root.idle and not session.awaiting


def test_unless_a_state_holds_nothing_is_done_and_it_is_said() -> None:
    session, said = play(["Sweep the floor.", "Unless the floor is clean, mop it."])
    assert "R: The floor is clean, so I didn't mop it." in said
    assert session.root.idle


def test_a_condition_no_sensor_of_the_cafe_can_check_gets_a_clear_answer() -> None:
    session, said = play(["Open the blinds unless it is foggy."])
    assert said[-1] == (
        "R: I can't tell whether it is foggy. Is there something else I can do for you?"
    )
    assert holds(session, "~Closed_Curtain") and session.root.idle
