"""Precondition repair: find the shortest sequence of known methods that makes conditions true.

Pure: no py_trees here. ``grounding`` builds the ground actions that could matter, backwards from
the goal over indexed static facts, bounded; ``problem`` evaluates the initial state from the
knowledge base and simplifies; ``compiled`` turns a problem into bit sets and the h_max heuristic;
``search`` finds shortest plans with A*, every stage in bounded, resumable slices, with caches;
``pddl`` writes the same domains and problems for other planners.
"""

from lingua_bt.planning.grounding import Grounder, achievers, schemas
from lingua_bt.planning.problem import Goal, GroundAction, Problem, Step, instantiate, problem_for
from lingua_bt.planning.search import Bounds, Job, Planner, PlanResult, Search

__all__ = [
    "Bounds",
    "Goal",
    "GroundAction",
    "Grounder",
    "Job",
    "PlanResult",
    "Planner",
    "Problem",
    "Search",
    "Step",
    "achievers",
    "instantiate",
    "problem_for",
    "schemas",
]
