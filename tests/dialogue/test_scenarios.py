"""The dialogues of scenarios.md, run as the shipped scripts (library and ``lingua run``)."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import pytest

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import DOMAINS
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.interfaces.cli import main

EXAMPLES = resources.files("lingua_bt") / "examples"


def script(domain: str, name: str) -> list[str]:
    return (EXAMPLES / domain / "scripts" / name).read_text(encoding="utf-8").splitlines()


def sorted_correctly(state: dict) -> bool:
    where = {r[1]: r[2] for r in state["relations"] if r[0] == "in"}
    blocks = [o for o in state["objects"] if o["type"] == "block"]
    target = {"red": "bin", "blue": "box"}
    return bool(blocks) and all(
        where.get(b["id"]) == target[b["attributes"]["color"]] for b in blocks
    )


def test_teaching_dialogue_sorts_blocks_and_survives_a_restart(tmp_path: Path) -> None:
    session = Session.open(Tabletop(), tmp_path)
    lines = [
        str(line) for line in run_script(session, read_script(script("tabletop", "teach_sort.txt")))
    ]
    # when put_away is taught one block is in the bin and one on the table: "the block" is the one
    # in view, so the robot asks no question and learns with the person's own words
    at = lines.index("H: put the block away")
    assert lines[at + 1] == "R: How do I put the block away?"
    assert sorted_correctly(session.domain.state())
    assert sum(1 for b in session.domain.state()["objects"] if b["type"] == "block") == 6
    assert sorted(p.name for p in tmp_path.glob("*.yaml")) == [
        "pick_up.yaml",
        "put_away.yaml",
        "put_in.yaml",
    ]
    restarted = Session.open(Tabletop(), tmp_path)
    list(run_script(restarted, read_script(script("tabletop", "sort_again.txt"))))
    assert sorted_correctly(restarted.domain.state())
    assert not any(line.text.startswith("How do I") for line in restarted.transcript)

    # The learned put_in puts the block in by opening the gripper over the container, which drops
    # the block only if the gripper holds it: by regression that is its precondition. Told to put
    # a block that is not held in the box, the robot plans to pick it up first (with the learned
    # pick_up), and the other block it was holding stays out.
    planner = Session.open(Tabletop(), tmp_path)
    said = [
        line.text
        for line in run_script(
            planner,
            read_script(
                [
                    "@spawn block color=red on=table",
                    "@spawn block color=blue on=table",
                    "pick up the blue block",
                    "put the red block in the box",
                ]
            ),
        )
        if line.speaker == "R"
    ]
    assert said == [
        "Done: the gripper is at the blue block and holding the blue block.",
        "I need to hold the red block first: I'll pick up the red block.",
        "Done: the red block is in the box.",
    ]
    relations = planner.domain.state()["relations"]
    assert ["in", "block_1", "box"] in relations and ["in", "block_2", "box"] not in relations


def test_lingua_run_plays_the_scripts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scripts = Path(str(EXAMPLES / "tabletop" / "scripts"))
    state = tmp_path / "state.json"
    assert main(["run", "--methods", str(tmp_path / "m"), str(scripts / "teach_sort.txt")]) == 0
    assert (
        main(
            [
                "run",
                "--methods",
                str(tmp_path / "m"),
                str(scripts / "sort_again.txt"),
                "--state-json",
                str(state),
            ]
        )
        == 0
    )
    assert sorted_correctly(json.loads(state.read_text()))
    assert "R: Did I finish the task?" in capsys.readouterr().out.replace("\x1b", "")


def test_ambiguity_script_asks_one_question(tmp_path: Path) -> None:
    session = Session.open(Tabletop(), Path(str(EXAMPLES / "tabletop" / "methods")))
    session.store = None  # never write into the shipped examples
    lines = list(run_script(session, read_script(script("tabletop", "ambiguity.txt"))))
    asked = [line.text for line in lines if line.speaker == "R" and line.text.endswith("?")]
    assert asked == ["Which block: the red one or the blue one?"]
    assert session.domain.kb.holds("in", "block_1", "box")


def stopped_on_the_patrol_route(state: dict) -> bool:
    """At the end of "patrol for 30 minutes" the robot stands still at the kitchen (2, 2), at the
    lounge (2, 4.8) or between them: the duration is a deadline, so it stops where it is then."""
    robot = next(o for o in state["objects"] if o["id"] == "robot")
    x, y, _ = robot["position"]
    return not robot["attributes"]["moving"] and x == 2.0 and 2.0 <= y <= 4.8


def test_go_to_is_taught_as_a_synonym_of_drive_to(tmp_path: Path) -> None:
    session = Session.open(DOMAINS["patrol"](), tmp_path)
    lines = [str(x) for x in run_script(session, read_script(script("patrol", "go_to.txt")))]
    assert "R: How do I go to the lounge?" in lines
    assert not any("can't see" in line for line in lines), lines  # the places were named
    assert session.domain.kb.holds("at", "robot", "kitchen")  # the lesson was given with the lounge
    assert [str(p) for p in session.methods.overloads("go_to")[0].params] == ["x: place"]
    assert (tmp_path / "go_to.yaml").exists()


def test_patrol_dialogue_with_the_lesson_step_given_as_a_frame(tmp_path: Path) -> None:
    """The §2 dialogue through the library, the one lesson step handed over as the frame the parser
    should give for "repeatedly drive to the kitchen and the lounge" (so this runs whatever the
    parser does today; the script test below checks the words)."""
    from lingua_bt import frames as f

    def drive(place: str) -> f.Task:
        return f.Task("drive_to", "drive", None, (f.ObjectFrame(place, determiner="the"),))

    session = Session.open(DOMAINS["patrol"](), tmp_path)
    turns = [
        "@place robot 2 2",
        "this is the kitchen",
        "@place robot 2 4.8",
        "this is the lounge",
        "drive to the kitchen",
        "patrol",
    ]
    list(run_script(session, read_script(turns)))
    assert session.said_since(0) == [
        "OK, this is the kitchen.",
        "OK, this is the lounge.",
        "Done: I am at the kitchen.",
        "How do I patrol?",
    ]
    session.respond(f.Repeat(None, f.Sequence((drive("kitchen"), drive("lounge")))))
    list(run_script(session, read_script(["try", "yes", "patrol for 30 minutes"])))
    state = session.domain.state()
    assert "Did I finish the task?" in session.said_since(0)
    assert 1800 <= state["time_s"] <= 1900 and session.root.idle
    assert stopped_on_the_patrol_route(state)


def test_patrol_script_via_the_library(tmp_path: Path) -> None:
    session = Session.open(DOMAINS["patrol"](), tmp_path)
    lines = [str(x) for x in run_script(session, read_script(script("patrol", "patrol.txt")))]
    assert "R: How do I patrol?" in lines and "R: Did I finish the task?" in lines, lines
    state = session.domain.state()
    assert state["time_s"] >= 1800 and session.root.idle
    assert stopped_on_the_patrol_route(state)


def test_patrol_script_via_lingua_run(tmp_path: Path) -> None:
    scripts = Path(str(EXAMPLES / "patrol" / "scripts"))
    state = tmp_path / "state.json"
    args = [
        "run",
        "--domain",
        "patrol",
        "--methods",
        str(tmp_path / "m"),
        str(scripts / "patrol.txt"),
        "--state-json",
        str(state),
    ]
    assert main(args) == 0
    doc = json.loads(state.read_text())
    assert doc["time_s"] >= 1800 and stopped_on_the_patrol_route(doc)
    assert (tmp_path / "m" / "patrol.yaml").exists()


def test_demo_plays_the_whole_lesson_from_an_empty_methods_dir() -> None:
    import io

    from rich.console import Console

    from lingua_bt.interfaces.demo import run_demo

    out = io.StringIO()
    assert run_demo(Console(file=out, width=120), None, show_tree=False) == 0
    text = out.getvalue()
    assert (
        "How do I pick up the block?" in text
        and "Learned methods: pick_up, put_away, put_in" in text
    )


def test_demo_on_a_methods_dir_that_knows_the_lesson_only_sorts(tmp_path: Path) -> None:
    import io

    from rich.console import Console

    from lingua_bt.interfaces.demo import run_demo

    runs = []
    for _ in range(2):
        out = io.StringIO()
        assert run_demo(Console(file=out, width=120), tmp_path, show_tree=False) == 0
        runs.append(out.getvalue())
    assert "How do I pick up the block?" in runs[0]
    assert "already knows pick_up, put_in, put_away" in runs[1]
    assert "How do I" not in runs[1] and "Did I finish" not in runs[1]
    assert "Learned methods: pick_up, put_away, put_in" in runs[1]
