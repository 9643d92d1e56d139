"""Other planners, run on PDDL text for ``lingua bench planner``: Fast Downward and pyperplan.

* Fast Downward: the ``fast-downward.py`` driver shipped (with its compiled search binary) in the
  ``up-fast-downward`` package, run as a user runs it: one process per problem, reading the PDDL
  files, translating and searching with an optimal configuration (``astar(lmcut())``,
  or ``astar(hmax())`` for a domain with conditional effects). The whole process is timed,
  from start to exit.
* pyperplan: its parser, grounding and A* search with its h_max heuristic (the same heuristic as
  ours), in a forked child so a run can be stopped at the timeout; timed inside the child, so the
  fork is not counted against it.

Each returns an ``Outcome`` (time, plan length, states expanded), or None when the planner is not
installed or ran out of time (``timed_out`` tells which).
"""

from __future__ import annotations

import importlib.util
import logging
import multiprocessing
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Outcome:
    ms: float
    plan_length: int  # -1: no plan
    expanded: int | None


class TimedOut(Exception):
    """The planner did not finish within the timeout."""


def fast_downward_script() -> Path | None:
    """The ``fast-downward.py`` driver of the installed ``up-fast-downward`` package."""
    spec = importlib.util.find_spec("up_fast_downward")  # finds it without importing it
    if spec is None or not spec.submodule_search_locations:
        return None
    script = Path(next(iter(spec.submodule_search_locations))) / "downward" / "fast-downward.py"
    return script if script.is_file() else None


def fast_downward(
    domain: str, problem: str, timeout: float, search: str | None = None
) -> Outcome | None:
    """Fast Downward on the PDDL texts; raises ``TimedOut`` past ``timeout`` seconds. The search
    is optimal: A* with LM-cut, or with h_max where there are conditional effects (which LM-cut
    does not support)."""
    script = fast_downward_script()
    if script is None:
        return None
    if search is None:
        search = "astar(hmax())" if ":conditional-effects" in domain else "astar(lmcut())"
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, "domain.pddl").write_text(domain)
        Path(tmp, "problem.pddl").write_text(problem)
        command = [sys.executable, str(script), "domain.pddl", "problem.pddl", "--search", search]
        began = time.perf_counter()
        try:
            done = subprocess.run(
                command, cwd=tmp, capture_output=True, text=True, timeout=timeout, check=False
            )
        except subprocess.TimeoutExpired:
            raise TimedOut from None
        ms = (time.perf_counter() - began) * 1000
    length = re.search(r"Plan length: (\d+) step", done.stdout)
    expanded = re.findall(r"Expanded (\d+) state", done.stdout)
    return Outcome(
        ms, int(length.group(1)) if length else -1, int(expanded[-1]) if expanded else None
    )


def _pyperplan_child(domain: str, problem: str, send) -> None:  # type: ignore[no-untyped-def]
    from pyperplan.grounding import ground
    from pyperplan.heuristics.relaxation import hMaxHeuristic
    from pyperplan.pddl.parser import Parser
    from pyperplan.search import astar_search

    expanded: list[int] = []

    class Count(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            found = re.match(r"(\d+) Nodes expanded", record.getMessage())
            if found:
                expanded.append(int(found.group(1)))

    root = logging.getLogger()
    root.handlers[:] = [Count()]
    root.setLevel(logging.INFO)
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, "domain.pddl").write_text(domain)
        Path(tmp, "problem.pddl").write_text(problem)
        began = time.perf_counter()
        parser = Parser(str(Path(tmp, "domain.pddl")), str(Path(tmp, "problem.pddl")))
        task = ground(parser.parse_problem(parser.parse_domain()))
        plan = astar_search(task, hMaxHeuristic(task))
        ms = (time.perf_counter() - began) * 1000
    send.send((ms, len(plan) if plan is not None else -1, expanded[-1] if expanded else None))


def pyperplan(domain: str, problem: str, timeout: float) -> Outcome | None:
    """pyperplan's A* with h_max on the (STRIPS) PDDL texts; raises ``TimedOut``."""
    if importlib.util.find_spec("pyperplan") is None:
        return None
    context: Any = multiprocessing.get_context("fork" if sys.platform != "win32" else "spawn")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(target=_pyperplan_child, args=(domain, problem, send), daemon=True)
    child.start()
    send.close()
    try:
        if not receive.poll(timeout):
            raise TimedOut
        ms, length, expanded = receive.recv()
    except EOFError:  # the child died (out of memory, a parse error): no answer
        return None
    finally:
        if child.is_alive():
            child.kill()
        child.join()
    return Outcome(ms, length, expanded)
