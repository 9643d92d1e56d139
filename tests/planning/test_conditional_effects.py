"""Conditional effects in planning: ground clauses, decided in the state an action starts in."""

from __future__ import annotations

from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.frames import Sequence
from lingua_bt.memory.method import Condition, ConditionalEffect, Method, Parameter
from lingua_bt.planning import Planner, problem_for
from lingua_bt.planning.problem import Clause, GroundAction, Step


def test_clauses_fire_on_the_state_before_the_action() -> None:
    toggle = GroundAction(
        Step("toggle", ("lamp",)),
        clauses=(
            Clause(pre=frozenset({("on", "lamp")}), delete=frozenset({("on", "lamp")})),
            Clause(pre_not=frozenset({("on", "lamp")}), add=frozenset({("on", "lamp")})),
        ),
    )
    assert toggle.apply(frozenset()) == {("on", "lamp")}
    assert toggle.apply(frozenset({("on", "lamp")})) == frozenset()


def sorter() -> Method:
    """A learned put_away: red blocks end in the bin, blue ones in the box."""
    return Method(
        "put_away",
        (Parameter("x", "block"),),
        conditional_effects=(
            ConditionalEffect((Condition.parse("red(?x)"),), (Condition.parse("in(?x, bin)"),)),
            ConditionalEffect((Condition.parse("blue(?x)"),), (Condition.parse("in(?x, box)"),)),
        ),
        body=Sequence(()),
        learned=True,
    )


def test_the_planner_uses_a_conditional_effect_whose_condition_holds() -> None:
    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    domain.directive("@spawn block color=blue on=table")
    planner = Planner()
    goal = [Condition.parse("in(block_1, bin)")]
    found = planner.plan(problem_for([sorter()], domain.kb, goal))
    assert found.found and [str(s) for s in found.steps] == ["put_away(block_1)"]
    # the blue block never goes to the bin that way: the clause's static condition is false
    goal = [Condition.parse("in(block_2, bin)")]
    assert planner.plan(problem_for([sorter()], domain.kb, goal)).status == "unsolvable"


def test_forall_effects_of_primitives_let_the_planner_grasp_with_primitives_alone() -> None:
    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    goal = [Condition.parse("holding(gripper, block_1)")]
    found = Planner().plan(problem_for(domain.primitives(), domain.kb, goal))
    assert [str(s) for s in found.steps] == ["move_to(block_1)", "close(gripper)"]
