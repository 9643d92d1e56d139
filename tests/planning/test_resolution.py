"""Trace tests: the Resolution node is inserted, its plan runs, the condition is re-checked."""

from __future__ import annotations

import shutil
from pathlib import Path

import py_trees
from py_trees.common import Status

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.trees.render import notation, unicode_tree
from lingua_bt.trees.resolution import Preconditions, Resolution

EXAMPLES = Path(__file__).parents[2] / "src" / "lingua_bt" / "examples"
HERE = Path(__file__).parent


def find(root: py_trees.behaviour.Behaviour, cls: type, label: str | None = None):  # type: ignore[no-untyped-def]
    for node in root.iterate():
        if isinstance(node, cls) and (label is None or label in node.name):
            return node
    return None


def trace(session: Session, text: str, max_ticks: int = 200) -> list[dict[str, object]]:
    """Per tick: the status of the ring's Preconditions node, of its Resolution and its plan."""
    session.hear(text)
    rows: list[dict[str, object]] = []
    pre = None  # kept once found: the node outlives its removal when the job ends
    for _ in range(max_ticks):
        session.tick()
        pre = find(session.root, Preconditions, "at(robot, bell)") or pre
        rows.append(
            {
                "pre": pre.status if pre else None,
                "resolution": pre.resolution.status if pre and pre.resolution else None,
                "notation": notation(pre) if pre else "",
                "check": pre.check.status if pre else None,
            }
        )
        if session.root.idle:
            break
    return rows


def test_ring_the_bell_inserts_runs_and_rechecks() -> None:
    session = Session(Bell())
    rows = trace(session, "ring the bell")
    first = rows[0]
    # tick 1: the condition failed, a Resolution was inserted and its plan started at once
    assert first["pre"] == Status.RUNNING and first["resolution"] == Status.RUNNING
    assert first["notation"] == (
        'Preconditions(Resolution(Sequence(Subtree("unlock", "brakes"), '
        'Subtree("drive_to", "bell"))), "at(robot, bell)")'
    )
    assert first["check"] == Status.FAILURE
    # the plan runs over many ticks (slow brakes, then driving) ...
    running = [r for r in rows if r["resolution"] == Status.RUNNING]
    assert len(running) > 10
    # ... then the condition is re-checked and holds: the ring happens once
    done = next(r for r in rows if r["pre"] == Status.SUCCESS)
    assert done["resolution"] == Status.SUCCESS and done["check"] == Status.SUCCESS
    kb = session.domain.kb
    assert kb["bell"].attributes["rings"] == 1 and kb.holds("at", "robot", "bell")
    assert not kb.holds("locked", "brakes")


def test_rendering_shows_the_plan() -> None:
    session = Session(Bell())
    session.hear("ring the bell")
    session.tick()
    view = unicode_tree(session.root)
    lines = [line.strip() for line in view.splitlines()]
    assert any(line.startswith("--> Resolution [*]") for line in lines)
    assert any('Subtree("unlock", "brakes") [*]' in line for line in lines)
    assert any('Subtree("drive_to", "bell") [-]' in line for line in lines)
    pre = find(session.root, Preconditions)
    assert notation(pre).startswith('Preconditions(Resolution(Sequence(Subtree("unlock", "brakes")')


def test_brakes_already_unlocked_plan_is_drive_only() -> None:
    session = Session(Bell())
    session.domain.directive("@unlock brakes")
    rows = trace(session, "ring the bell")
    assert rows[0]["notation"] == (
        'Preconditions(Resolution(Sequence(Subtree("drive_to", "bell"))), "at(robot, bell)")'
    )
    assert session.domain.kb["bell"].attributes["rings"] == 1


def test_unreachable_bell_fails_cleanly() -> None:
    session = Session(Bell())
    session.domain.directive("@place bell 30 30")
    rows = trace(session, "ring the bell")
    assert len(rows) <= 3 and rows[-1]["pre"] in (Status.FAILURE, None)
    assert session.transcript[-1].text == (
        "I couldn't ring the bell: "
        "I can't find a way to get to the bell: the bell is not reachable."
    )
    assert session.domain.kb["bell"].attributes["rings"] == 0 and session.root.idle


def test_failed_plan_step_says_why() -> None:
    session = Session(Bell())
    session.domain.directive("@jam brakes")
    trace(session, "ring the bell")
    assert session.transcript[-1].text == (
        "I couldn't ring the bell: I can't find a way to get to the bell: the brakes won't unlock."
    )
    assert session.domain.kb["bell"].attributes["rings"] == 0


def test_tabletop_frees_the_gripper_first(tmp_path: Path) -> None:
    shutil.copytree(EXAMPLES / "tabletop" / "methods", tmp_path / "methods")
    session = Session.open(Tabletop(), tmp_path / "methods")
    turns = list(read_script((HERE / "scripts" / "free_gripper.txt").read_text().splitlines()))
    list(run_script(session, turns[:-1]))
    kb = session.domain.kb
    blue = next(b.id for b in kb.things("block") if b.attributes["color"] == "blue")
    red = next(b.id for b in kb.things("block") if b.attributes["color"] == "red")
    assert kb.holds("holding", "gripper", blue)
    session.hear(turns[-1].text)
    plans = set()
    for _ in range(500):
        session.tick()
        res = find(session.root, Resolution)
        if res is not None and res.plan is not None:
            plans.add(tuple(map(str, res.plan)))
        if session.root.idle:
            break
    assert plans == {("open(gripper)",)}
    assert kb.holds("in", red, "box") and not kb.holds("in", blue, "box")


def test_too_many_possible_actions_is_said_not_stalled() -> None:
    """Issue 10: a two-block method over 601 blocks. Planning is sliced over ticks and stops at
    the action bound, which the robot says in words."""
    from lingua_bt.domains.base import primitive
    from lingua_bt.memory.method import Condition
    from lingua_bt.planning import Bounds
    from lingua_bt.trees.resolution import install_planning
    from lingua_bt.trees.runtime import bind
    from lingua_bt.world.kb import Thing

    session = Session(Tabletop())
    for i in range(601):
        session.domain.kb.add(Thing(f"b{i}", "block", {"color": "red"}))
    session.methods.add(
        primitive("pair", "a: block, b: block", pre=["in(?b, box)"], eff=["in(?a, box)"])
    )
    install_planning(session.runtime, Bounds(max_actions=2_000))
    node = Resolution([Condition.parse("in(b0, box)")])
    bind(node, session.runtime)
    ticks = 0
    while node.status in (Status.INVALID, Status.RUNNING) and ticks < 1000:
        for _ in node.tick():
            pass
        ticks += 1
    assert node.status == Status.FAILURE and ticks < 1000
    assert "more than 2,000 actions" in node.feedback_message
