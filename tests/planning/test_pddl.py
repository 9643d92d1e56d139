"""PDDL writing: typed domains with negative preconditions, problems from a knowledge base, names
that round-trip, conditional-effect clauses, and planners that read the files agree with ours."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from lingua_bt.bench.planner import chain_case, grid_case
from lingua_bt.domains.base import primitive
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.method import Condition, Parameter
from lingua_bt.planning import Planner, problem_for
from lingua_bt.planning.pddl import ActionSchema, EffectClause, Names, PddlWriter
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def bell() -> tuple[KnowledgeBase, list]:
    kb = KnowledgeBase(TypeHierarchy({"location": "thing", "bell": "location"}))
    for thing in (Thing("robot", "robot"), Thing("brakes", "brakes"), Thing("bell", "bell")):
        kb.add(thing)
    kb.assert_fact("locked", "brakes")
    methods = [
        primitive("drive_to", "t: location", pre=["not locked(brakes)"], eff=["at(robot, ?t)"]),
        primitive("unlock", "b: brakes", eff=["not locked(?b)"]),
        primitive("ring", "b: bell", pre=["at(robot, ?b)"], eff=["rung(?b)"]),
        primitive("wave"),  # no effects: nothing a planner can use
    ]
    return kb, methods


def test_domain_is_typed_with_constants_and_negative_preconditions() -> None:
    kb, methods = bell()
    text = PddlWriter(methods, kb, name="bell").domain([Condition.parse("rung(bell)")])
    assert "(:requirements :strips :typing :negative-preconditions)" in text
    assert "(:types bell - location brakes - object location - object robot - object)" in text
    assert "(:constants brakes - brakes robot - robot)" in text
    assert "(at ?x0 - robot ?x1 - location)" in text and "(locked ?x0 - brakes)" in text
    assert ":precondition (not (locked brakes))" in text
    assert ":effect (not (locked ?b))" in text and "wave" not in text


def test_problem_lists_objects_facts_and_goal() -> None:
    kb, methods = bell()
    text = PddlWriter(methods, kb, name="bell").problem([Condition.parse("rung(bell)")], "ring")
    assert "(define (problem ring) (:domain bell)" in text
    assert "(:objects bell - bell)" in text  # robot and brakes are the domain's constants
    assert "(:init (locked brakes))" in text and "(:goal (rung bell))" in text


def test_complement_compilation_for_strips_planners() -> None:
    kb, methods = bell()
    writer = PddlWriter(methods, kb, name="bell", negation="complement")
    domain = writer.domain([Condition.parse("rung(bell)")])
    assert ":negative-preconditions" not in domain
    assert ":precondition (not-locked brakes)" in domain
    assert ":effect (and (not (locked ?b)) (not-locked ?b))" in domain
    problem = writer.problem([Condition.parse("not locked(brakes)")])
    assert "(:init (locked brakes))" in problem and "(:goal (not-locked brakes))" in problem


def test_conditional_effects_are_written_as_when_clauses() -> None:
    kb, _ = bell()
    schema = ActionSchema(
        "toggle",
        (Parameter("b", "brakes"),),
        (),
        (
            EffectClause((Condition.parse("not locked(?b)"),), (Condition.parse("locked(?b)"),)),
            EffectClause((Condition.parse("locked(?b)"),), (Condition.parse("not locked(?b)"),)),
        ),
    )
    text = PddlWriter([schema], kb).domain()
    assert ":conditional-effects" in text
    assert "(when (locked ?b) (not (locked ?b)))" in text
    assert "(when (not (locked ?b)) (locked ?b))" in text


def test_names_are_valid_distinct_and_read_back() -> None:
    names = Names({"thing": "object"})
    assert names("object") == "object_" and names("thing") == "object"
    assert names("Red Block") == "red_block" and names("red_block") == "red_block-2"
    assert names("3d") == "x3d" and names.ours("RED_BLOCK") == "Red Block"


def test_a_real_domain_exports() -> None:
    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    writer = PddlWriter(domain.primitives(), domain.kb, name="tabletop")
    text = writer.domain() + writer.problem([Condition.parse("open(gripper)")])
    assert "object_ - object" in text and "block - object_" in text
    assert "(open gripper)" in text


def solve_with_pyperplan(domain: str, problem: str, tmp: Path) -> int:
    pytest.importorskip("pyperplan")
    from pyperplan.grounding import ground
    from pyperplan.pddl.parser import Parser
    from pyperplan.search import breadth_first_search

    (tmp / "d.pddl").write_text(domain)
    (tmp / "p.pddl").write_text(problem)
    logging.getLogger().setLevel(logging.WARNING)
    parser = Parser(str(tmp / "d.pddl"), str(tmp / "p.pddl"))
    plan = breadth_first_search(ground(parser.parse_problem(parser.parse_domain())))
    return -1 if plan is None else len(plan)


@pytest.mark.parametrize("case", [chain_case(3, 2), grid_case(3, 2, 1)], ids=["chain", "grid"])
def test_pyperplan_reads_the_files_and_agrees(case, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    writer = PddlWriter(case.methods, case.kb, negation="complement")
    theirs = solve_with_pyperplan(writer.domain(case.goal), writer.problem(case.goal), tmp_path)
    ours = Planner().plan(problem_for(case.methods, case.kb, case.goal))
    assert ours.found and theirs == len(ours.steps)


def test_fast_downward_and_pyperplan_read_the_files_and_agree() -> None:
    from lingua_bt.bench import other_planners
    from lingua_bt.bench.planner import to_pddl

    if other_planners.fast_downward_script() is None:
        pytest.skip("up-fast-downward is not installed")
    case = chain_case(3, 2)
    ours = Planner().plan(problem_for(case.methods, case.kb, case.goal))
    fd = other_planners.fast_downward(*to_pddl(case, "native"), timeout=60)
    pp = other_planners.pyperplan(*to_pddl(case, "complement"), timeout=60)
    assert fd is not None and pp is not None
    assert fd.plan_length == pp.plan_length == len(ours.steps) == 3
    assert fd.expanded is not None and pp.expanded is not None


def test_a_simulated_robot_exports_and_fast_downward_plans_like_us() -> None:
    from lingua_bt.bench import other_planners
    from lingua_bt.domains.bell import Bell

    if other_planners.fast_downward_script() is None:
        pytest.skip("up-fast-downward is not installed")
    domain = Bell()
    goal = [Condition.parse("rung(bell)")]
    writer = PddlWriter(domain.primitives(), domain.kb, name="bell")
    problem = writer.problem(goal)
    assert "(:init (locked brakes) (reachable bell))" in problem  # computed relations, tested
    fd = other_planners.fast_downward(writer.domain(goal), problem, timeout=60)
    ours = Planner().solve(domain.primitives(), domain.kb, goal)
    assert fd is not None and fd.plan_length == len(ours.steps) == 3
