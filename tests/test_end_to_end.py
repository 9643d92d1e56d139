"""Instruction → frames → py_trees → simulated arm, through the Session facade."""

from __future__ import annotations

from pathlib import Path

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

SCRIPT = """\
@spawn block color=red on=table
@spawn block color=blue on=table
pick up the red block and put it in the bin
put the blue block in the box
"""


def test_sorting_script_through_the_library(methods_dir: Path) -> None:
    session = Session.open(Tabletop(), methods_dir)
    lines = list(run_script(session, read_script(SCRIPT.splitlines())))
    assert [str(line) for line in lines if line.speaker == "H"] == [
        "H: pick up the red block and put it in the bin",
        "H: put the blue block in the box",
    ]
    relations = session.domain.state()["relations"]
    assert ["in", "block_1", "bin"] in relations and ["in", "block_2", "box"] in relations
    assert session.ticks > 40  # each motion took several ticks of RUNNING


def test_motion_is_multi_tick_and_observable_while_running(methods_dir: Path) -> None:
    session = Session.open(Tabletop(), methods_dir)
    session.domain.directive("@spawn block color=red on=table")
    session.hear("put the red block in the bin")
    statuses = []
    for _ in range(15):
        session.tick()
        statuses.append(session.root.status.name)
    assert statuses == ["RUNNING"] * 15
    assert "move_to" in session.tree_text()
    session.run_until_idle()
    assert session.domain.kb.holds("in", "block_1", "bin")
