"""An optional Fast Downward backend for long plans, through unified-planning.

``HybridPlanner`` is the household's planner (``Household.planner``, which the session installs):
it answers small problems with the built-in search (A* with h_max) and, when ``up-fast-downward`` is
installed (the ``household`` extra), problems with more than ``threshold`` relevant ground actions
with Fast Downward (``lama-first``, a satisficing search: plans may be longer than the shortest).
The ground STRIPS problem the built-in planner would search is handed over as it is: one Boolean
fluent per atom, one action per ground action. The answer is a finished ``Search``, so the tree's
Planner node reads it like any other. Importing unified-planning takes a second or more, so it
happens on the first problem that needs it.
"""

from __future__ import annotations

import re
import time
from typing import Any

from lingua_bt.planning.problem import Problem
from lingua_bt.planning.search import Bounds, Planner, PlanResult, Search

# Relevant ground actions above which Fast Downward is asked. The benchmark compares both planners
# (``bench/household_planning.py``): up to some 450 relevant actions the built-in search answers in
# milliseconds to two seconds, Fast Downward in one to two seconds (a process per problem, and
# importing unified-planning first), so only far bigger problems go to it.
THRESHOLD = 2000


def available() -> bool:
    try:
        import unified_planning  # noqa: F401
        import up_fast_downward  # noqa: F401
    except ImportError:
        return False
    return True


def _name(parts: tuple[str, ...], index: int) -> str:
    return f"f{index}_" + re.sub(r"[^A-Za-z0-9_]", "_", "_".join(parts))[:60]


def solve(problem: Problem, timeout: float = 20.0) -> PlanResult:
    """Fast Downward on a lingua planning problem (raises ImportError without the extra)."""
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.shortcuts import (
        BoolType,
        Fluent,
        InstantaneousAction,
        OneshotPlanner,
        get_environment,
    )
    from unified_planning.shortcuts import Problem as UPProblem

    get_environment().credits_stream = None
    started = time.perf_counter()
    atoms = sorted(
        problem.initial | problem.goal.atoms() | set().union(*(a.atoms() for a in problem.actions))
    )
    fluents = {atom: Fluent(_name(atom, i), BoolType()) for i, atom in enumerate(atoms)}
    up = UPProblem("household")
    for atom, fluent in fluents.items():
        up.add_fluent(fluent, default_initial_value=atom in problem.initial)
    by_name: dict[str, Any] = {}
    for i, action in enumerate(problem.actions):
        act = InstantaneousAction(f"a{i}")
        for f in action.pre:
            act.add_precondition(fluents[f]())
        for f in action.pre_not:
            act.add_precondition(~fluents[f]())
        for f in action.delete - action.add:
            act.add_effect(fluents[f](), False)
        for f in action.add:
            act.add_effect(fluents[f](), True)
        up.add_action(act)
        by_name[act.name] = action
    for f in problem.goal.true:
        up.add_goal(fluents[f]())
    for f in problem.goal.false:
        up.add_goal(~fluents[f]())
    with OneshotPlanner(name="fast-downward") as planner:
        answer = planner.solve(up, timeout=timeout)
    seconds = time.perf_counter() - started
    if answer.status in (
        PlanGenerationResultStatus.SOLVED_SATISFICING,
        PlanGenerationResultStatus.SOLVED_OPTIMALLY,
    ):
        steps = tuple(by_name[a.action.name].step for a in answer.plan.actions)
        return PlanResult(
            "found",
            steps,
            seconds=seconds,
            ground_actions=problem.ground_actions,
            relevant_actions=len(problem.actions),
        )
    status = "unsolvable" if answer.status.name.startswith("UNSOLVABLE") else "time_limit"
    return PlanResult(
        status,
        seconds=seconds,
        ground_actions=problem.ground_actions,
        relevant_actions=len(problem.actions),
    )


class HybridPlanner(Planner):
    """The built-in planner for small problems, Fast Downward (if installed) for big ones. It is
    a ``Planner``: the repair uses its bounds, its cache of answers and of groundings."""

    def __init__(self, bounds: Bounds | None = None, threshold: int = THRESHOLD) -> None:
        super().__init__(bounds or Bounds())
        self.threshold = threshold
        self.fast = available()
        self.used = {"builtin": 0, "fast-downward": 0}

    def search(self, problem: Problem) -> Search:
        if not self.fast or len(problem.actions) <= self.threshold or problem.unreachable:
            self.used["builtin"] += 1
            return super().search(problem)
        self.used["fast-downward"] += 1
        found = Search(problem, self.bounds)
        found.result = solve(problem, timeout=self.bounds.time_limit * 10)
        return found
