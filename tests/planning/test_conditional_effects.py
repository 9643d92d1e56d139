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


def test_goal_directed_grounding_finds_achievers_among_conditional_effects() -> None:
    from lingua_bt.planning.grounding import Grounder, schemas
    from lingua_bt.planning.problem import Goal, drain

    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    goal = Goal.of([Condition.parse("in(block_1, bin)")])
    methods = [*domain.primitives(), sorter()]
    grounder = Grounder(schemas(methods, goal), domain.kb, goal)
    drain(grounder.run())
    labels = {str(a.step) for a in grounder.actions}
    assert "put_away(block_1)" in labels  # through its "when red" clause
    assert "open(gripper)" in labels  # drops a held block into the container it is over
    # what opening needs for that: the block held and the gripper over the bin, so closing
    # (which grasps) and moving are grounded too
    assert {"close(gripper)", "move_to(bin)"} <= labels


def test_the_robot_plans_with_a_taught_conditional_method(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A method that needs the block in the bin: the planner puts it there with the taught
    put_away, whose only way into the bin is its "if it is red" branch."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "dialogue"))
    from talking import talk  # type: ignore[import-not-found]

    from lingua_bt.dialogue.session import Session

    session = Session.open(Tabletop(), tmp_path)
    lesson = [
        "@spawn block color=red on=table",
        "pick up the block",
        "open your gripper",
        "move to the block",
        "close your gripper",
        "move home",
        "try",
        "yes",
        "put the block in the box",
        "move to the box",
        "open your gripper",
        "move home",
        "try",
        "yes",
        "@spawn block color=blue on=table",
        "put the block away",
        "pick it up",
        "if it is red put it in the bin",
        "if it is blue put it in the box",
        "try",
        "yes",
    ]
    talk(session, *lesson)
    put_away = session.methods.overloads("put_away")[0]
    assert [str(c) for c in put_away.conditional_effects] == [
        "when red(?x): not holding(gripper, ?x), in(?x, bin)",
        "when blue(?x): not holding(gripper, ?x), in(?x, box)",
    ]
    session.methods.add(
        Method(
            "show",
            (Parameter("x", "block"),),
            (Condition.parse("in(?x, bin)"),),
            body=Sequence(()),
            learned=True,
        )
    )
    said = talk(session, "@spawn block color=red on=table", "show the red block")
    assert said[0] == "I need to get the red block into the bin first: I'll put away the red block."
    assert session.domain.kb.holds("in", "block_3", "bin")


def test_the_pddl_writer_writes_a_conditional_effect_as_when() -> None:
    from lingua_bt.planning.pddl import PddlWriter

    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    text = PddlWriter([sorter()], domain.kb).domain()
    assert ":conditional-effects" in text
    assert "(when (red ?x) (in ?x bin))" in text
