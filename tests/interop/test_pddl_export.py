"""PDDL out: each domain's methods (primitive and taught) and a world with a goal, read and solved
by pyperplan and Fast Downward, which find plans as long as lingua's own planner's."""

from __future__ import annotations

import logging
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pytest

from lingua_bt.bench import other_planners
from lingua_bt.bench.planner import to_pddl
from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.domains.household.loader import default_data_dir
from lingua_bt.errors import UsageError
from lingua_bt.interop.pddl import PddlFiles, export_pddl, parse_goal, plans_with, write_pddl
from lingua_bt.memory.method import Condition, Method
from lingua_bt.memory.store import MethodStore
from lingua_bt.planning import Planner
from lingua_bt.planning.pddl import PddlWriter
from lingua_bt.world.kb import KnowledgeBase

HOUSEHOLD_DATA = default_data_dir() / "domainKnowledge.pddl"
PLACES = ["@place robot 2 2", "this is the kitchen", "@place robot 2 4.8", "this is the lounge"]


@dataclass
class World:
    """A domain's methods and world, and the goal to export."""

    name: str
    methods: list[Method]
    kb: KnowledgeBase
    goal: list[Condition]
    taught: int  # how many of the methods are taught (not the robot's own)

    def files(self, strips: bool = False) -> PddlFiles:
        return export_pddl(self.methods, self.kb, self.goal, self.name, strips)


def world(name: str, goal: str, methods: Path | None = None, script: Sequence[str] = ()) -> World:
    session = Session(make_domain(name, "kitchen3" if name == "household" else None))
    for method in MethodStore(methods).load().methods if methods else []:
        session.methods.add(method)
    for _ in run_script(session, read_script(script)):
        pass
    known = list(session.methods)
    taught = sum(1 for m in known if m.primitive is None and plans_with(m))
    return World(
        name, known, session.domain.kb, parse_goal([goal], session.domain.kb, known), taught
    )


@pytest.fixture(params=["tabletop", "patrol", "bell", "household"])
def case(request: pytest.FixtureRequest) -> World:
    if request.param == "tabletop":  # the lesson of teach_sort.txt: pick_up and put_in planned
        methods = request.getfixturevalue("sorting_methods")
        return world("tabletop", "in(block_1, bin)", methods, ["@spawn block color=red on=table"])
    if request.param == "patrol":  # go_to, taught as drive_to's synonym, beside drive_to
        methods = request.getfixturevalue("go_to_methods")  # the robot is at the lounge
        return world("patrol", "at(robot, kitchen)", methods, PLACES)
    if request.param == "bell":  # a negative precondition: the brakes must not be locked
        return world("bell", "rung(bell)")
    if not HOUSEHOLD_DATA.is_file():
        pytest.skip("the VEIL-500 data (../shared/data/veil500) is not beside the repo")
    return world("household", "filled_with(mug_1, water)")


def pyperplan_plan(files: PddlFiles, tmp: Path) -> list[str] | None:
    """pyperplan's parser, grounding and breadth-first search, in this process: the plan's
    actions as ``(name args)`` (an action split for STRIPS is named ``name_N``)."""
    pytest.importorskip("pyperplan", reason="pyperplan is not installed (the bench extra)")
    from pyperplan.grounding import ground
    from pyperplan.pddl.parser import Parser
    from pyperplan.search import breadth_first_search

    assert files.problem is not None
    (tmp / "domain.pddl").write_text(files.domain)
    (tmp / "problem.pddl").write_text(files.problem)
    logging.getLogger().setLevel(logging.WARNING)
    parser = Parser(str(tmp / "domain.pddl"), str(tmp / "problem.pddl"))
    plan = breadth_first_search(ground(parser.parse_problem(parser.parse_domain())))
    return None if plan is None else [op.name for op in plan]


def ours(case: World) -> list[str]:
    result = Planner().solve(case.methods, case.kb, case.goal)
    assert result.found
    return [f"({' '.join((s.label, *s.args))})" for s in result.steps]


def test_pyperplan_reads_the_export_and_plans_like_lingua(case: World, tmp_path: Path) -> None:
    expected = ours(case)
    found = pyperplan_plan(case.files(strips=True), tmp_path)
    assert found is not None and len(found) == len(expected) > 0
    if case.name in ("tabletop", "bell"):  # one shortest plan (patrol: drive_to or go_to)
        assert [re.sub(r"_\d+ ", " ", step) for step in found] == expected


def test_fast_downward_reads_the_export_and_plans_like_lingua(case: World) -> None:
    if other_planners.fast_downward_script() is None:
        pytest.skip("up-fast-downward is not installed (the bench extra)")
    files = case.files()
    assert files.problem is not None
    outcome = other_planners.fast_downward(files.domain, files.problem, timeout=120)
    assert outcome is not None and outcome.plan_length == len(ours(case)) > 0


def test_fast_downward_plans_with_the_robots_own_forall_effects() -> None:
    """Without a lesson, a block gets into the bin only through the gripper's conditional
    effects (closing grasps what is under it, opening drops it into the container below):
    Fast Downward reads them as written (forall, when) and plans as lingua does."""
    if other_planners.fast_downward_script() is None:
        pytest.skip("up-fast-downward is not installed (the bench extra)")
    case = world("tabletop", "in(block_1, bin)", None, ["@spawn block color=red on=table"])
    expected = ["(move_to block_1)", "(close gripper)", "(move_to bin)", "(open gripper)"]
    assert ours(case) == expected
    files = case.files()
    assert files.problem is not None and "(forall (?b - block) " in files.domain
    outcome = other_planners.fast_downward(files.domain, files.problem, timeout=120)
    assert outcome is not None and outcome.plan_length == len(expected)


def test_the_domain_has_the_taught_methods_typed_with_their_negations(case: World) -> None:
    domain = case.files().domain
    assert "(:types " in domain and " - object" in domain
    actions = domain.count("(:action ")
    assert actions == sum(1 for m in case.methods if plans_with(m)) > 0
    assert f"{case.taught} taught" in domain.splitlines()[1]
    if case.name == "tabletop":
        assert "(:action pick_up" in domain and "(:action put_in" in domain
        assert "(not (holding gripper ?x))" in domain  # an effect that deletes
        assert "(when (red ?x) (and (not (holding gripper ?x)) (in ?x bin)))" in domain
        # the robot's own: opening the gripper drops what it holds into the container below
        assert (
            "(forall (?b - block ?c - container) "
            "(when (and (holding ?g ?b) (at ?g ?c)) (in ?b ?c)))"
        ) in domain
        strips = case.files(strips=True).domain
        assert "(when " not in strips and "(forall " not in strips
        assert "effects for every thing of a type (forall) left out" in strips
        assert (
            "(:action put_away_2\n   :parameters (?x - block)\n"
            "   :precondition (and (red ?x) (not-blue ?x))" in strips
        )
    if case.name == "bell":
        assert ":negative-preconditions" in domain and "(not (locked brakes))" in domain
        strips = case.files(strips=True).domain
        assert ":negative-preconditions" not in strips and "(not-locked brakes)" in strips
    if case.name == "household":  # on(x) (switched on) and on(x, y) (on top of): one name each
        assert "(on_1 ?x0 - " in domain and "(on_2 ?x0 - " in domain
        assert "(:action keep_in_portable_object" in domain  # one action per overload


def test_a_method_with_conditional_effects_is_written_with_when() -> None:
    from lingua_bt.planning.pddl import ActionSchema, EffectClause

    kb = make_domain("bell").kb
    toggle = ActionSchema(
        "toggle",
        (),
        (),
        (
            EffectClause(
                (Condition.parse("not locked(brakes)"),), (Condition.parse("locked(brakes)"),)
            ),
            EffectClause(
                (Condition.parse("locked(brakes)"),), (Condition.parse("not locked(brakes)"),)
            ),
        ),
    )
    text = PddlWriter([toggle], kb).domain()
    assert ":conditional-effects" in text and "(when (locked brakes) (not (locked brakes)))" in text
    split = PddlWriter([toggle], kb, negation="complement", effects="split").domain()
    assert ":conditional-effects" not in split and "(when " not in split
    # two ways the brakes can be, a contradictory third dropped: one action each
    assert "(:action toggle_1\n   :parameters ()\n   :precondition (locked brakes)" in split
    assert "(:action toggle_2\n   :parameters ()\n   :precondition (not-locked brakes)" in split
    assert "toggle_3" not in split


@pytest.mark.parametrize(
    ("goal", "message"),
    [
        ("ring the bell", "is not a list of atoms"),
        ("rung(bel)", "there is no 'bel' in the world (things: robot, here, brakes, bell)"),
        ("rung({x})", "names a parameter"),
        ("flies(bell)", "no method and nothing in the world knows 'flies'"),
    ],
)
def test_a_goal_is_checked_against_the_world(goal: str, message: str) -> None:
    domain = make_domain("bell")
    with pytest.raises(UsageError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_goal([goal], domain.kb, domain.primitives())


def test_files_go_to_a_folder_or_beside_the_domain_file(tmp_path: Path) -> None:
    files = PddlFiles("(define (domain d))\n", "(define (problem p))\n")
    folder = tmp_path / "out"
    assert write_pddl(files, folder) == [folder / "domain.pddl", folder / "problem.pddl"]
    single = tmp_path / "bell.pddl"
    assert write_pddl(files, single) == [single, tmp_path / "bell-problem.pddl"]
    assert write_pddl(PddlFiles("(define (domain d))\n", None), tmp_path / "d") == [
        tmp_path / "d" / "domain.pddl"
    ]


def test_the_planner_benchmark_writes_its_pddl_with_the_same_writer() -> None:
    """``lingua bench planner`` gives its problems to Fast Downward and pyperplan through
    ``planning.pddl.PddlWriter``, as the export does: one writer, no second one."""
    from lingua_bt.bench.planner import chain_case

    case = chain_case(2, 1)
    writer = PddlWriter(case.methods, case.kb, name="synth")
    assert to_pddl(case) == (writer.domain(case.goal), writer.problem(case.goal))
