"""A fault in a tick fails one job, never the robot; a lesson the disk refuses is kept (issue 10).

Each test injects the fault the issue saw (an action that raises, a parser bug, a full or
read-only disk, a recursion no check caught) and checks that the person is told, the fault is
recorded, and the robot goes on handling what is said next.
"""

from __future__ import annotations

import errno
from pathlib import Path

import pytest
from talking import talk

from lingua_bt import frames as f
from lingua_bt.dialogue.script import Turn, read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import CloseGripper, Tabletop
from lingua_bt.errors import LinguaError
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.store import MethodStore

LESSON = [
    "@spawn block color=red on=table",
    "pick up the block",
    "open your gripper",
    "move to the block",
    "close your gripper",
    "move home",
    "try",
    "yes",
]


class Broken(CloseGripper):
    def step(self):  # type: ignore[no-untyped-def]
        raise ZeroDivisionError("a bug in an action")


def test_a_job_that_raises_fails_alone_and_the_robot_goes_on(
    example_session: Session, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(Tabletop, "action_classes", lambda self: {"close": Broken})
    said = talk(example_session, "close your gripper")
    assert any("went wrong inside me (ZeroDivisionError" in s for s in said), said
    assert example_session.root.idle and example_session.faults.total == 1
    (fault,) = example_session.faults.recent
    assert "ZeroDivisionError: a bug in an action" in fault.error
    monkeypatch.undo()
    before = example_session.ticks
    said = talk(example_session, "@spawn block color=red on=table", "pick up the red block")
    assert example_session.ticks > before + 10  # the tick never died: the next job ran
    assert example_session.domain.kb.holds("holding", "gripper", "block_1"), said
    assert example_session.faults.total == 1


def test_an_utterance_whose_handling_raises_is_answered(
    example_session: Session, monkeypatch: pytest.MonkeyPatch
) -> None:
    def parse(text, context=None):  # type: ignore[no-untyped-def]
        raise RecursionError("maximum recursion depth exceeded")

    monkeypatch.setattr(example_session.parser, "parse", parse)
    said = talk(example_session, "move home")
    assert said and "working out 'move home'" in said[0] and "RecursionError" in said[0]
    monkeypatch.undo()
    assert talk(example_session, "what are you doing?")  # the next one is understood
    assert example_session.faults.total == 1


def test_a_world_step_that_raises_is_recorded_and_ticks_go_on(
    example_session: Session, monkeypatch: pytest.MonkeyPatch
) -> None:
    def physics(dt: float) -> None:
        raise ValueError("bad physics")

    monkeypatch.setattr(example_session.domain, "physics", physics)
    for _ in range(3):
        example_session.tick()
    assert example_session.ticks == 3 and example_session.faults.total == 3


def test_recursion_no_check_caught_fails_with_a_message(example_session: Session) -> None:
    # put straight into the registry (files and lessons are checked before this can happen)
    x = Parameter("x", "block")
    loop = Method("spin", (x,), body=f.Task("spin", "spin", None, (f.Param("x", "block"),)))
    example_session.methods.add(loop)
    said = talk(example_session, "@spawn block color=red on=table", "spin the block")
    assert any("more than 40 deep" in s for s in said), said
    assert example_session.faults.total == 0 and example_session.root.idle


def test_a_recursive_lesson_is_refused_and_named(example_session: Session) -> None:
    x = Parameter("x", "block")
    arg = (f.Param("x", "block"),)
    stow = Method("stow", (x,), body=f.Task("tidy", "tidy", None, arg))
    example_session.methods.add(stow)  # stow calls tidy, which is not known yet ...
    tidy = Method("tidy", (x,), body=f.Task("stow", "stow", None, arg), words="tidy the block")
    assert example_session.learned(tidy) is False  # ... and the lesson would make tidy call stow
    assert (
        "stow and tidy call each other (stow → tidy → stow)" in example_session.transcript[-1].text
    )
    assert "tidy" not in example_session.methods
    assert example_session.store is not None and "tidy" not in example_session.store.labels()


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EROFS])
def test_a_lesson_the_disk_refuses_is_kept_and_saved_later(
    empty_session: Session, monkeypatch: pytest.MonkeyPatch, tmp_path: Path, code: int
) -> None:
    def refuse(path: Path, data: bytes) -> None:
        raise OSError(code, "simulated disk fault")

    monkeypatch.setattr("lingua_bt.memory.store.atomic_write", refuse)
    said = talk(empty_session, *LESSON)
    assert any("couldn't save it" in s and "@save" in s for s in said), said
    assert (
        "OK, now I know how to pick up the block." not in said or "pick_up" in empty_session.methods
    )
    assert "pick_up" in empty_session.methods  # known in memory: it still works
    assert list(empty_session.unsaved) == [("pick_up", ("block",))]
    talk(empty_session, "@save")  # still failing: said again, nothing lost
    assert empty_session.unsaved and "still couldn't save" in empty_session.transcript[-1].text
    elsewhere = tmp_path / "elsewhere"
    monkeypatch.undo()
    note = empty_session.directive(f"@save {elsewhere}")
    assert note == f"(saved 1 method file(s) to {elsewhere})"
    assert [m.label for m in MethodStore(elsewhere).load().methods] == ["pick_up"]
    assert empty_session.directive("@save") is not None  # the disk is back: saved at home too
    assert not empty_session.unsaved
    assert empty_session.store is not None and empty_session.store.labels() == ["pick_up"]


def test_a_script_names_a_bad_line_and_plays_the_rest(example_session: Session) -> None:
    text = (
        "\ufeff# a script saved by an editor that adds a byte-order mark and CRLF\r\n"
        "@spawn block color=red on=table  # with a trailing comment\r\n"
        "@spawn block in=box\r\n"
        "@advance nans\r\n"
        "pick up the red block\r\n"
    )
    problems: list[tuple[int, str]] = []

    def report(turn: Turn, err: LinguaError) -> None:
        problems.append((turn.line_no, err.message))

    turns = list(read_script(text.splitlines(keepends=True)))
    assert turns[0] == Turn(
        "directive", "@spawn block color=red on=table  # with a trailing comment", 2
    )
    lines = list(run_script(example_session, turns, 3000, on_error=report))
    assert [n for n, _ in problems] == [3, 4]
    assert "unknown option 'in'" in problems[0][1]
    assert lines[0].text == "(a red block appears on the table)"
    assert example_session.domain.kb.holds("holding", "gripper", "block_1")


def test_text_is_cleaned_before_the_transcript(example_session: Session) -> None:
    example_session.hear("move \x1b[31mhome\x1b[0m \ud800\x07")
    example_session.run_until_idle(500)
    said = example_session.transcript[0].text
    assert said == "move home \ufffd"
    said.encode("utf-8")  # always encodable
    assert "\x1b" not in "".join(line.text for line in example_session.transcript)
