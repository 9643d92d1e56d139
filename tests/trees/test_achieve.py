"""Achieve: a goal formula made true by one of its branches, ticked by hand on the café."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from lingua_bt.domains.cafe import Cafe
from lingua_bt.goals.formula import parse
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.achieve import Achieve
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.render import notation
from lingua_bt.trees.resolution import install_planning
from lingua_bt.trees.runtime import Runtime

pytestmark = pytest.mark.usefixtures("cafe_spec_path")


def rig(goal: str) -> tuple[Cafe, Achieve, list[str]]:
    cafe = Cafe()
    said: list[str] = []
    runtime = Runtime(
        cafe.kb, MethodRegistry(cafe.primitives()), cafe.clock, cafe.action, said.append
    )
    install_planning(runtime)
    node = Achieve(parse(goal))
    for n in node.iterate():
        n.setup(runtime=runtime)
    return cafe, node, said


def run(cafe: Cafe, node: Achieve, limit: int = 2000) -> list[Status]:
    trace = []
    for _ in range(limit):
        node.tick_once()
        cafe.step()
        trace.append(node.status)
        if node.status != Status.RUNNING:
            break
    return trace


def test_a_goal_that_holds_is_done_at_once() -> None:
    cafe, node, said = rig("~Active_AC | Active_TubeLight")
    assert run(cafe, node) == [Status.SUCCESS]
    assert said == []  # the session says so, naming what holds (dialogue/outcomes)
    assert node.already and [str(a) for a in node.held or []] == ["not Active(AC)"]
    assert notation(node) == 'Achieve("~Active_AC | Active_TubeLight")'


def test_a_goal_is_planned_and_run_until_it_holds() -> None:
    cafe, node, said = rig("On_Coffee_Table2 & ~Closed_Curtain")
    cafe.directive("@state Closed_Curtain")
    trace = run(cafe, node)
    assert trace[-1] == Status.SUCCESS and trace.count(Status.RUNNING) > 10  # it takes a while
    kb = cafe.kb
    assert kb.holds("On", "Coffee", "Table2") and not kb.holds("Closed", "Curtain")
    assert said[0].startswith("To open the curtain and get the coffee onto the table 2, I'll")
    assert "make the coffee" in said[0]


def test_the_nearest_branch_is_taken_and_a_constraint_is_kept() -> None:
    cafe, node, _said = rig("(Closed_Curtain | Active_AC) & Holding_Milk & ~RobotNear_Bar")
    cafe.directive("@state Active_AC")
    assert run(cafe, node)[-1] == Status.SUCCESS
    kb = cafe.kb
    assert kb.holds("Holding", "Milk") and not kb.holds("Closed", "Curtain")
    assert not kb.holds("RobotNear", "Bar")  # the robot did not stay at the counter


def test_an_impossible_goal_fails_with_a_reason() -> None:
    cafe, node, _said = rig("On_Coffee_Table2 & Holding_Coffee")  # one coffee: one place
    assert run(cafe, node)[-1] == Status.FAILURE
    assert failure_reason(node).startswith("I can't find a way to")
