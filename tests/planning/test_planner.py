"""The planner alone: shortest plans, negative literals, typed instantiation, bounds, cache."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt.domains.base import primitive
from lingua_bt.memory.method import Condition
from lingua_bt.planning import Bounds, Goal, GroundAction, Planner, Problem, Step, problem_for
from lingua_bt.planning.problem import instantiate, kb_holds
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def bell_world(locked: bool = True) -> tuple[KnowledgeBase, list]:
    kb = KnowledgeBase(
        TypeHierarchy(
            {"location": "thing", "place": "location", "fixture": "location", "bell": "fixture"}
        )
    )
    for thing in (
        Thing("robot", "robot"),
        Thing("brakes", "brakes"),
        Thing("bell", "bell"),
        Thing("kitchen", "place"),
    ):
        kb.add(thing)
    if locked:
        kb.assert_fact("locked", "brakes")
    methods = [
        primitive("drive_to", "t: location", pre=["not locked(brakes)"], eff=["at(robot, ?t)"]),
        primitive("unlock", "b: brakes", eff=["not locked(?b)"]),
        primitive("lock", "b: brakes", eff=["locked(?b)"]),
        primitive("ring", "b: bell", pre=["at(robot, ?b)"], eff=["rung(?b)"]),
    ]
    return kb, methods


def goal(*texts: str) -> list[Condition]:
    return [Condition.parse(t) for t in texts]


def test_shortest_plan_uses_negative_precondition_and_effect() -> None:
    kb, methods = bell_world()
    result = Planner().plan(problem_for(methods, kb, goal("rung(bell)")))
    assert result.status == "found"
    assert [str(s) for s in result.steps] == ["unlock(brakes)", "drive_to(bell)", "ring(bell)"]


def test_unlocked_brakes_give_a_shorter_plan() -> None:
    kb, methods = bell_world(locked=False)
    result = Planner().plan(problem_for(methods, kb, goal("at(robot, bell)")))
    assert [str(s) for s in result.steps] == ["drive_to(bell)"]


def test_negative_goal() -> None:
    kb, methods = bell_world()
    result = Planner().plan(problem_for(methods, kb, goal("not locked(brakes)")))
    assert [str(s) for s in result.steps] == ["unlock(brakes)"]


def test_goal_already_true_is_the_empty_plan() -> None:
    kb, methods = bell_world()
    result = Planner().plan(problem_for(methods, kb, goal("locked(brakes)")))
    assert result.found and result.steps == ()


def test_instantiation_follows_the_type_hierarchy() -> None:
    kb, methods = bell_world()
    drive = [a.step for a in instantiate(methods, kb) if a.step.label == "drive_to"]
    # a bell is a fixture is a location; the robot and the brakes are not locations
    assert drive == [Step("drive_to", ("bell",)), Step("drive_to", ("kitchen",))]


def test_substitution_is_structured_not_textual() -> None:
    # a parameter named "b" must not rewrite the "b" inside "bell" or "robot"
    kb, _ = bell_world()
    method = primitive("fetch", "b: bell", pre=["at(robot, bell)"], eff=["held(robot, ?b)"])
    (action,) = instantiate([method], kb, prune_static=False)  # at(...) is static and false here
    assert action.pre == {("at", "robot", "bell")} and action.add == {("held", "robot", "bell")}


def test_unreachable_goal_is_unsolvable_without_search() -> None:
    kb, methods = bell_world()
    result = Planner().plan(problem_for(methods, kb, goal("rung(kitchen)")))
    assert result.status == "unsolvable" and result.unreachable == (("rung", "kitchen"),)
    assert result.expanded == 0


def test_irrelevant_actions_are_dropped() -> None:
    kb, methods = bell_world()
    problem = problem_for(methods, kb, goal("at(robot, bell)"))
    assert {str(a) for a in problem.actions} == {"drive_to(bell)", "unlock(brakes)"}
    assert problem.ground_actions == 5


def chain(n: int) -> Problem:
    """Locks l1..ln; unlocking li needs li locked and l(i-1) unlocked; relocking is always possible
    (and relevant: it makes "locked" true, which unlocking needs), so the space is 2**n states."""
    actions = []
    for i in range(1, n + 1):
        need = frozenset({("locked", f"l{i - 1}")}) if i > 1 else frozenset()
        actions.append(
            GroundAction(
                Step("unlock", (f"l{i}",)),
                pre=frozenset({("locked", f"l{i}")}),
                pre_not=need,
                delete=frozenset({("locked", f"l{i}")}),
            )
        )
        actions.append(GroundAction(Step("lock", (f"l{i}",)), add=frozenset({("locked", f"l{i}")})))
    initial = {("locked", f"l{i}") for i in range(1, n + 1)}
    return Problem.build(
        actions, lambda f: f in initial, Goal(false=frozenset({("locked", f"l{n}")}))
    )


def test_depth_bound_is_reported() -> None:
    result = Planner(Bounds(max_depth=3)).plan(chain(5))
    assert result.status == "depth_limit" and result.bounds.max_depth == 3
    assert Planner(Bounds(max_depth=5)).plan(chain(5)).status == "found"


def test_time_bound_is_reported() -> None:
    ticks = itertools.count(step=10)  # every look at the timer: 10 s later
    planner = Planner(Bounds(time_limit=5.0), timer=lambda: float(next(ticks)))
    result = planner.plan(chain(8))
    assert result.status == "time_limit" and result.bounds.time_limit == 5.0


def test_search_runs_in_slices() -> None:
    clock = [0.0]

    def timer() -> float:
        clock[0] += 0.001
        return clock[0]

    search = Planner(timer=timer).search(chain(10))
    slices = 0
    while (result := search.advance(0.0)) is None:
        slices += 1
    assert slices > 1 and result.found and len(result.steps) == 10


def test_cache_answers_the_same_problem_again() -> None:
    kb, methods = bell_world()
    planner = Planner()
    first = planner.plan(problem_for(methods, kb, goal("rung(bell)")))
    again = planner.plan(problem_for(methods, kb, goal("rung(bell)")))
    assert not first.cached and again.cached and again.steps == first.steps
    kb.retract_fact("locked", "brakes")  # a different relevant state: a new search
    other = planner.plan(problem_for(methods, kb, goal("rung(bell)")))
    assert not other.cached and len(other.steps) == 2
    assert (planner.hits, planner.misses) == (1, 2)


# --- property: random small chain-like problems -------------------------------------------------
@st.composite
def small_problems(draw):  # type: ignore[no-untyped-def]
    n = draw(st.integers(2, 4))
    facts = [("p", f"x{i}") for i in range(n)]
    actions = []
    for k in range(draw(st.integers(1, 6))):

        def some() -> frozenset:
            return frozenset(draw(st.sets(st.sampled_from(facts), max_size=2)))

        pre, pre_not, add, delete = some(), some(), some(), some()
        actions.append(GroundAction(Step(f"a{k}"), pre, pre_not - pre, add, delete))
    initial = frozenset(draw(st.sets(st.sampled_from(facts))))
    target = Goal(frozenset(draw(st.sets(st.sampled_from(facts), min_size=1, max_size=2))))
    return actions, initial, target


def simulate(actions: list[GroundAction], initial: frozenset, steps) -> frozenset | None:  # type: ignore[no-untyped-def]
    by_step = {a.step: a for a in actions}
    state = initial
    for step in steps:
        action = by_step[step]
        if not action.applicable(state):
            return None
        state = action.apply(state)
    return state


@settings(max_examples=150, deadline=None)
@given(small_problems())
def test_plans_are_valid_and_shortest(case) -> None:  # type: ignore[no-untyped-def]
    actions, initial, target = case
    result = Planner(Bounds(max_depth=4)).plan(
        Problem.build(actions, lambda f: f in initial, target)
    )
    shortest = next(
        (
            length
            for length in range(5)
            for seq in itertools.product(actions, repeat=length)
            if (end := simulate(actions, initial, [a.step for a in seq])) is not None
            and target.satisfied(end)
        ),
        None,
    )
    if shortest is None:
        assert not result.found
    else:
        assert result.found and len(result.steps) == shortest
        end = simulate(actions, initial, result.steps)
        assert end is not None and target.satisfied(end)


def test_static_preconditions_prune_bindings_without_changing_plans() -> None:
    """drive(a, b) is only bound over adjacent rooms (adjacent is static), and the simplified
    problem, hence every plan, is the same as with all typed pairs grounded."""
    from lingua_bt.bench.planner import grid_case

    case = grid_case(3, 3, 2)
    pruned = instantiate(case.methods, case.kb)
    full = instantiate(case.methods, case.kb, prune_static=False)
    assert len(full) == 3 * 9 * 9 and len(pruned) == 3 * 24  # 24 adjacent ordered pairs
    assert all(("adjacent", *a.step.args) in a.pre for a in pruned)
    goal = Goal.of(case.goal)
    holds = kb_holds(case.kb)
    assert Problem.build(pruned, holds, goal).key == Problem.build(full, holds, goal).key
    result = Planner().plan(Problem.build(pruned, holds, goal))
    assert result.found and len(result.steps) == 4


def test_a_false_constant_static_precondition_grounds_nothing() -> None:
    kb, _ = bell_world()
    method = primitive("fetch", "b: bell", pre=["at(robot, bell)"], eff=["held(robot, ?b)"])
    assert instantiate([method], kb) == []
