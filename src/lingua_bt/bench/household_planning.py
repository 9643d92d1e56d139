"""The planners side by side on objective-scale goals: the built-in search and Fast Downward.

Each goal is planned from a home's initial state twice: with the whole registry (skills and the
shipped methods, whose macro steps keep plans short) and with the skills alone (the primitives: the
long plans, e.g. nine steps to boil water, where a heuristic search pays). The built-in search runs
within its usual bounds (a longer time limit, 10 s, to see where it ends); Fast Downward runs when
``up-fast-downward`` is installed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from lingua_bt.domains.household import Household
from lingua_bt.domains.household import fast_downward as fd
from lingua_bt.memory.method import Condition
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.planning.problem import problem_for
from lingua_bt.planning.search import Bounds, Planner

GOALS = {
    "kitchen3": {
        "boil water": ["filled_with(kettle, water)", "hot(kettle)"],
        "instant ramen": ["filled_with(instantramen_1, water)", "hot(instantramen_1)"],
    },
    "livingRoom7": {
        "game night": ["has_cd(xbox_1)", "on(tv_1)"],
        "clean the room": ["in(beer_1, garbagebin_1)", "in(coke_1, garbagebin_1)"],
    },
}


@dataclass
class Comparison:
    environment: str
    goal: str
    methods: str  # "skills and methods" | "skills only"
    relevant: int
    builtin_status: str
    builtin_steps: int
    builtin_ms: float
    fd_status: str = "not installed"
    fd_steps: int = 0
    fd_ms: float = 0.0


def compare(data: Path) -> list[Comparison]:
    out = []
    for env, goals in GOALS.items():
        if not (data / "environments" / f"{env}.xml").is_file():
            continue
        domain = Household(env, data)
        registries = {
            "skills and methods": MethodRegistry(domain.primitives()),
            "skills only": MethodRegistry(s.method for s in domain.skill_list()),
        }
        for goal, atoms in goals.items():
            for label, registry in registries.items():
                problem = problem_for(registry, domain.kb, [Condition.parse(a) for a in atoms])
                started = time.perf_counter()
                mine = Planner(Bounds(time_limit=10.0, max_depth=14)).plan(problem)
                row = Comparison(
                    env,
                    goal,
                    label,
                    len(problem.actions),
                    mine.status,
                    len(mine.steps),
                    (time.perf_counter() - started) * 1000,
                )
                if fd.available():
                    started = time.perf_counter()
                    theirs = fd.solve(problem)
                    row.fd_status, row.fd_steps = theirs.status, len(theirs.steps)
                    row.fd_ms = (time.perf_counter() - started) * 1000
                out.append(row)
    return out
