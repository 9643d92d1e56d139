"""Precondition repair: find the shortest sequence of known methods that makes conditions true.

Pure: no py_trees here. ``problem`` turns methods and a knowledge base into a planning problem;
``search`` finds shortest plans, in bounded, resumable slices, with a cache.
"""

from lingua_bt.planning.problem import Goal, GroundAction, Problem, Step, instantiate, problem_for
from lingua_bt.planning.search import Bounds, Planner, PlanResult, Search

__all__ = [
    "Bounds",
    "Goal",
    "GroundAction",
    "PlanResult",
    "Planner",
    "Problem",
    "Search",
    "Step",
    "instantiate",
    "problem_for",
]
