"""Where a phrase attaches is settled by the world when the words alone cannot settle it; what
an exception leaves out and what an unknown verb asks, in a dialogue.

"put the block on the table inside the box": the table is not in the box, the block is on the table,
so the block goes into the box (the dialogue's world scorer prefers the reading whose things
exist). Sentences made up for the test.
"""

from __future__ import annotations

from pathlib import Path

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

METHODS = (
    Path(__file__).resolve().parents[2] / "src" / "lingua_bt" / "examples" / "tabletop" / "methods"
)


def run(lines: list[str]) -> Session:
    session = Session.open(Tabletop(), METHODS)
    session.store = None  # never write into the shipped examples
    list(run_script(session, read_script(lines)))
    return session


def test_a_place_that_locates_the_thing_is_not_the_destination() -> None:
    session = run(
        ["@spawn block color=red on=table", "H: put the block on the table inside the box"]
    )
    assert session.domain.kb.holds("in", "block_1", "box")


def test_a_goal_after_a_place_is_the_destination() -> None:
    session = run(
        ["@spawn block color=blue on=table", "H: put the block on the table into the bin"]
    )
    assert session.domain.kb.holds("in", "block_1", "bin")


def test_an_exception_leaves_its_things_out() -> None:
    session = run(
        [
            "@spawn block color=red on=table",
            "@spawn block color=blue on=table",
            "@spawn block color=green on=table",
            "H: put all the blocks except the green one in the bin",
        ]
    )
    kb = session.domain.kb
    in_bin = {b for b in ("block_1", "block_2", "block_3") if kb.holds("in", b, "bin")}
    assert in_bin == {"block_1", "block_2"}
    assert kb.holds("on", "block_3", "table")


def test_a_verb_nobody_knows_is_asked_about() -> None:
    session = Session.open(Tabletop(), METHODS)
    session.store = None
    script = ["@spawn block color=red on=table", "frobnicate the block"]
    said = list(run_script(session, read_script(script)))
    assert any("How do I frobnicate the block?" in str(line) for line in said), said
