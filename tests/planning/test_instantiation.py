"""Grounding from the goal: the same shortest plans as exhaustive grounding, static relations looked
up (never tested on every pair), and instantiation bounded, sliced and cached like the search.

The two repros of issue 10 ("a two-block-parameter method over 601 blocks made one tick take
10.8 s"; "a three-parameter method over 100 objects instantiates 1M actions") are here with an
injected clock that counts work, so they are fast and show each slice stays small."""

from __future__ import annotations

import itertools
import tracemalloc
from collections import deque

from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt.bench.planner import chain_case, grid_case
from lingua_bt.domains.base import primitive
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.method import Condition
from lingua_bt.planning import Bounds, Goal, Planner, instantiate
from lingua_bt.planning.grounding import STEPS, Grounder, schemas
from lingua_bt.planning.problem import EMPTY, Problem, drain, kb_holds
from lingua_bt.world.kb import KnowledgeBase, Thing, TypeHierarchy


def ticking_timer(step: float = 0.001):  # type: ignore[no-untyped-def]
    """A clock that moves ``step`` seconds each time it is read: work is counted, not timed."""
    now = [0.0]

    def timer() -> float:
        now[0] += step
        return now[0]

    return timer


# --- the same plans as exhaustive grounding ------------------------------------------------------
def shortest_by_brute_force(methods, kb, goal) -> int | None:  # type: ignore[no-untyped-def]
    """Breadth-first over every typed ground action, no simplification at all."""
    holds = kb_holds(kb)
    actions = instantiate(methods, kb, prune_static=False)
    atoms = set().union(*(a.atoms() for a in actions), Goal.of(goal).atoms())
    start = frozenset(f for f in atoms if holds(f))
    target = Goal.of(goal)
    seen, queue = {start}, deque([(start, 0)])
    while queue:
        state, depth = queue.popleft()
        if target.satisfied(state):
            return depth
        if depth == 6:
            continue
        for a in actions:
            if a.applicable(state):
                child = a.apply(state)
                if child not in seen:
                    seen.add(child)
                    queue.append((child, depth + 1))
    return None


@st.composite
def small_worlds(draw):  # type: ignore[no-untyped-def]
    kb = KnowledgeBase(TypeHierarchy({"box": "thing", "room": "thing"}))
    objects = [("a", "box"), ("b", "box"), ("r", "room"), ("s", "room")]
    for name, type_ in objects:
        kb.add(Thing(name, type_))
    pairs = list(itertools.product("abrs", repeat=2))
    for x, y in draw(st.sets(st.sampled_from(pairs), max_size=6)):
        kb.assert_fact("link", x, y)  # static: no method changes it
    for x in draw(st.sets(st.sampled_from("abrs"), max_size=3)):
        kb.assert_fact("lit", x)
    literals = ["lit(?x)", "not lit(?x)", "lit(?y)", "not lit(?y)", "in(?x, ?y)", "not in(?x, ?y)"]
    statics = ["link(?x, ?y)", "not link(?y, ?x)", "link(?y, ?y)"]
    methods = []
    for k in range(draw(st.integers(1, 4))):
        pre = draw(st.lists(st.sampled_from(literals + statics), max_size=2, unique=True))
        eff = draw(st.lists(st.sampled_from(literals[:6]), min_size=1, max_size=2, unique=True))
        kinds = draw(st.sampled_from(["x: box, y: room", "x: thing, y: thing", "x: box, y: box"]))
        methods.append(primitive(f"m{k}", kinds, pre=pre, eff=eff))
    goal = [Condition.parse(draw(st.sampled_from(["in(a, r)", "lit(b)", "not lit(s)"])))]
    return methods, kb, goal


@settings(max_examples=60, deadline=None)
@given(small_worlds())
def test_goal_directed_grounding_finds_the_shortest_plans(world) -> None:  # type: ignore[no-untyped-def]
    methods, kb, goal = world
    shortest = shortest_by_brute_force(methods, kb, goal)
    result = Planner(Bounds(max_depth=6)).solve(methods, kb, goal)
    if shortest is None:
        assert not result.found
    else:
        assert result.found and len(result.steps) == shortest


# --- static relations are looked up ------------------------------------------------------------
class CountingKB(KnowledgeBase):
    def __init__(self, types: TypeHierarchy) -> None:
        super().__init__(types)
        self.asked: list[str] = []

    def holds(self, predicate: str, subject: str, obj: str | None = None) -> bool:
        self.asked.append(predicate)
        return super().holds(predicate, subject, obj)


def test_adjacency_is_enumerated_from_its_facts_not_tested_on_every_pair() -> None:
    case = grid_case(20, 20, 2)
    kb = CountingKB(case.kb.types)
    for thing in case.kb.things():
        kb.add(thing)
    for f in case.kb.facts():
        kb.assert_fact(*f)
    result = Planner(Bounds(max_depth=60)).solve(case.methods, kb, case.goal)
    assert result.found and len(result.steps) == 38
    assert "adjacent" not in kb.asked  # 400 rooms: 160,000 pairs, none of them tested
    assert result.ground_actions == 20 * 19 * 2 * 2  # one drive per ordered adjacent pair


def test_identical_distractors_cost_nothing_in_search() -> None:
    one = Planner(Bounds(max_depth=12)).solve(*_parts(chain_case(8, 1)))
    many = Planner(Bounds(max_depth=12)).solve(*_parts(chain_case(8, 40)))
    assert [str(s) for s in many.steps] == [str(s) for s in one.steps]
    # 40 ways to relock a lock, all alike once their (true) static preconditions are decided
    assert many.relevant_actions == one.relevant_actions and many.expanded == one.expanded


def _parts(case):  # type: ignore[no-untyped-def]
    return case.methods, case.kb, case.goal


# --- bounded, sliced, cached (issue 10) ------------------------------------------------------
def blocks_world(n: int) -> Tabletop:
    domain = Tabletop()
    for i in range(n):
        domain.kb.add(Thing(f"b{i}", "block", {"color": "red"}, (0.0, 0.0, 0.0)))
    return domain


def test_two_block_method_over_601_blocks_is_sliced_and_bounded() -> None:
    domain = blocks_world(601)
    pair = primitive(
        "pair",
        "a: block, b: block",
        pre=["in(?b, box)", "open(gripper)"],
        eff=["in(?a, box)"],
    )
    lift = primitive("lift", "a: block, b: block", pre=["in(?a, bin)"], eff=["in(?b, box)"])
    methods = [*domain.primitives(), pair, lift]
    planner = Planner(Bounds(max_actions=5_000), timer=ticking_timer())
    job = planner.job(methods, domain.kb, [Condition.parse("in(b0, box)")])
    slices, largest, before = 0, 0, 0
    while (result := job.advance(0.0035)) is None:  # a slice ends at its 4th look at the clock
        slices += 1
        built = len(job.grounder.built) if job.grounder else 0
        largest, before = max(largest, built - before), built
    assert result.status == "action_limit" and result.ground_actions == 5_000
    assert slices > 50 and largest <= 4 * STEPS  # every slice did a few steps, never a flood
    assert "more than 5,000 actions" in _words(result)


def _words(result) -> str:  # type: ignore[no-untyped-def]
    from lingua_bt import messages

    return messages.too_many_actions(result.bounds.max_actions)


def test_three_parameter_method_over_100_objects_stops_at_the_bound_in_bounded_memory() -> None:
    kb = KnowledgeBase()
    for i in range(100):
        kb.add(Thing(f"o{i}", "thing"))
    link = primitive(
        "link", "a: thing, b: thing, c: thing", pre=["marked(?b)", "marked(?c)"], eff=["marked(?a)"]
    )
    tracemalloc.start()
    result = Planner(Bounds(max_actions=5_000)).solve([link], kb, [Condition.parse("marked(o0)")])
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    # exhaustive grounding would build 1,000,000 actions; the bound stops it at 5,000
    assert result.status == "action_limit" and result.ground_actions == 5_000
    assert peak < 40 * 2**20


def test_grounding_is_reused_while_only_fluents_change() -> None:
    case = grid_case(6, 6, 1)
    planner = Planner(Bounds(max_depth=20))
    first = planner.solve(*_parts(case))
    case.kb.retract_fact("at", "robot", "r0_0")
    case.kb.assert_fact("at", "robot", "r3_3")  # the robot moved: a fluent
    second = planner.solve(*_parts(case))
    assert planner.grounding_hits == 1 and len(second.steps) == 4 < len(first.steps)
    case.kb.retract_fact("adjacent", "r4_3", "r5_3")  # a static fact changed: ground again
    planner.solve(*_parts(case))
    assert planner.grounding_hits == 1


def test_grounder_pauses_and_can_be_resumed() -> None:
    case = grid_case(10, 10, 0)
    grounder = Grounder(schemas(case.methods, case.goal), case.kb, Goal.of(case.goal))
    steps = grounder.run()
    pauses = sum(1 for _ in steps)
    assert grounder.done and not grounder.capped and pauses > 10
    assert len(grounder.actions) == 10 * 9 * 2 * 2
    assert drain(schemas_gen(case)) == schemas(case.methods, case.goal)


def schemas_gen(case):  # type: ignore[no-untyped-def]
    from lingua_bt.planning.grounding import schemas_sliced

    return schemas_sliced(case.methods, case.goal)


# --- few long-lived objects: what a full pass of the garbage collector walks -------------------
def test_a_grounding_shares_equal_fact_sets_and_simplifying_keeps_unchanged_actions() -> None:
    case = grid_case(6, 6, 0)
    grounder = Grounder(schemas(case.methods, case.goal), case.kb, Goal.of(case.goal))
    drain(grounder.run())
    actions = grounder.actions
    # drive(a, b) for every b needs and deletes the one set {at(robot, a)}
    by_room: dict[str, set[int]] = {}
    for a in actions:
        by_room.setdefault(a.step.args[0], set()).update({id(a.pre), id(a.delete)})
    assert all(len(ids) == 1 for ids in by_room.values())
    assert all(a.pre_not is EMPTY for a in actions)
    problem = drain(Problem.building(actions, kb_holds(case.kb), Goal.of(case.goal)))
    assert problem.actions and set(map(id, problem.actions)) <= set(map(id, actions))


def test_a_problem_key_hashes_once_and_compares_by_content() -> None:
    case = grid_case(4, 4, 0)
    one, two = (
        drain(Problem.building(instantiate(case.methods, case.kb), kb_holds(case.kb), goal))
        for goal in (Goal.of(case.goal), Goal.of(case.goal))
    )
    assert one.key == two.key and hash(one.key) == hash(two.key)
    other = drain(
        Problem.building(
            instantiate(case.methods, case.kb),
            kb_holds(case.kb),
            Goal.of([Condition.parse("at(robot, r1_1)")]),
        )
    )
    assert other.key != one.key
    built = Problem(one.initial, one.goal, one.actions, one.ground_actions, one.unreachable)
    assert built.key == one.key  # a problem made directly hashes its parts the same way
