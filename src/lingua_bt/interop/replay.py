"""A dialogue script run twice: by lingua (py_trees), then by BehaviorTree.CPP, to compare worlds.

The py_trees run is a normal ``Session``; every job it pushes onto the Lingua root is exported at
that moment (``export``: the instruction's tree and every method it calls, with the methods known
then). The BT.CPP run plays the same script against a fresh domain: directives are applied as
before, and each exported job is loaded into the real engine (``engine``) and ticked there, one
tick per simulated step, until idle, exactly as ``Session.run_until_idle`` does. The job queue
itself (newest first, waiting triggers do not hold older work up) is the Lingua root's, kept in
Python: BT.CPP has no job queue. Lessons and questions only exist in the py_trees run, so a
script that teaches does not replay to the same world (``Replay.same_world`` says so).

Both runs plan with a planner whose clock is its own work (``WorkClock``), not the CPU's: a
repair spread over several ticks takes as many in both runs, on a busy machine or a quiet one,
so the simulated time the worlds are compared on does not depend on the machine.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees

from lingua_bt.dialogue.script import Turn, run_script
from lingua_bt.dialogue.session import Line, Session
from lingua_bt.domains import make_domain
from lingua_bt.interop.engine import Engine, Job
from lingua_bt.interop.export import ExportError, export_tree
from lingua_bt.interop.model import MAIN
from lingua_bt.memory.method import Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore
from lingua_bt.planning import search


class WorkClock:
    """A planner's timer that counts steps of work, each as ``STEP`` seconds (about what one
    costs on a laptop), so a slice holds the same work in every run."""

    STEP = 0.0002

    def __init__(self) -> None:
        self.steps = 0

    def __call__(self) -> float:
        self.steps += 1
        return self.steps * self.STEP


def counted_planner() -> search.Planner:
    return search.Planner(search.Bounds(), timer=WorkClock())


class RecordingSession(Session):
    """A session that exports every job it starts, as a BT.CPP file, when it starts it."""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.exported: list[tuple[int, str]] = []  # (turn number, file)
        self.unexported: list[str] = []
        self.turn = 0

    def push(self, job: py_trees.behaviour.Behaviour) -> None:
        try:
            self.exported.append((self.turn, export_tree(job, self.methods, self.domain.kb)))
        except ExportError as err:
            self.unexported.append(err.message)
        super().push(job)


@dataclass
class BtcppRun:
    """What the BT.CPP run of a script did."""

    state: dict[str, Any]
    loaded: int
    ticks: int
    plans: int
    said: list[str] = field(default_factory=list)
    btlogs: list[Path] = field(default_factory=list)


@dataclass
class Replay:
    """What the two runs did."""

    domain: str
    lingua_state: dict[str, Any]
    lingua_ticks: int
    jobs: int
    unexported: list[str]
    btcpp: BtcppRun
    files: list[str] = field(default_factory=list)  # the exported jobs, in order

    @property
    def same_world(self) -> bool:
        return self.lingua_state == self.btcpp.state

    def differences(self) -> list[str]:
        """The parts of the state JSON that differ (for a message)."""
        return differences(self.lingua_state, self.btcpp.state)


def differences(a: dict[str, Any], b: dict[str, Any]) -> list[str]:
    out = (
        [f"time_s: {a.get('time_s')} vs {b.get('time_s')}"]
        if a.get("time_s") != b.get("time_s")
        else []
    )
    objects = {o["id"]: o for o in b.get("objects", [])}
    for o in a.get("objects", []):
        if objects.get(o["id"]) != o:
            out.append(f"{o['id']}: {o} vs {objects.get(o['id'])}")
    facts_a = {tuple(r) for r in a.get("relations", [])}
    facts_b = {tuple(r) for r in b.get("relations", [])}
    out += [f"only with py_trees: {list(r)}" for r in sorted(facts_a - facts_b)]
    out += [f"only with BT.CPP: {list(r)}" for r in sorted(facts_b - facts_a)]
    return out


def record(session: RecordingSession, turns: Iterable[Turn], max_ticks: int) -> Iterator[Line]:
    """Play a script in a recording session (``dialogue.script.run_script``), turn by turn."""
    for turn in turns:
        yield from run_script(session, [turn], max_ticks)
        session.turn += 1


def learned(session: Session) -> list[Method]:
    """The methods a session knows beyond its domain's primitives (a replay starts from them)."""
    return [m for m in session.methods if m.primitive is None]


def replay(
    domain: str,
    turns: Iterable[Turn],
    methods_dir: Path | None = None,
    max_ticks: int = 20_000,
    btlog: Path | None = None,
) -> Replay:
    """Run ``turns`` with lingua, then with BT.CPP, from the same methods and world (neither
    run writes to ``methods_dir``)."""
    turns = list(turns)
    start = MethodStore(methods_dir).load().methods if methods_dir is not None else []
    session = RecordingSession(make_domain(domain))  # no store: neither run writes a file
    session.runtime.hooks["planner"] = counted_planner()
    for method in start:
        session.methods.add(method)
    for _ in record(session, turns, max_ticks):
        pass
    run = play_btcpp(domain, start, turns, session.exported, max_ticks, btlog)
    jobs = len(session.exported) + len(session.unexported)
    files = [text for _, text in session.exported]
    return Replay(
        domain, session.domain.state(), session.ticks, jobs, session.unexported, run, files
    )


def play_btcpp(
    domain: str,
    start: Iterable[Method],
    turns: Iterable[Turn],
    exported: Iterable[tuple[int, str]],
    max_ticks: int = 20_000,
    btlog: Path | None = None,
) -> BtcppRun:
    """The script again on a fresh domain, each recorded job ticked by BT.CPP."""
    world = make_domain(domain)
    methods = MethodRegistry(world.primitives())
    for method in start:
        methods.add(method)
    engine = Engine(world, methods)
    engine.runtime.hooks["planner"] = counted_planner()
    if btlog is not None:
        engine.plan_logs = lambda n: btlog.with_name(f"{btlog.stem}.plan{n}{btlog.suffix}")
    queue: list[Job] = []
    files = iter(exported)
    pending = next(files, None)
    loaded, ticks = 0, 0
    logs: list[Path] = []
    for number, turn in enumerate(turns):
        if turn.kind == "directive":
            world.directive(turn.text)
        while pending is not None and pending[0] == number:
            engine.load(pending[1])
            log = _log_path(btlog, len(logs)) if btlog is not None else None
            job = engine.job(MAIN, log)
            job.persistent = _persistent(pending[1])
            queue.insert(0, job)
            if log is not None:
                logs.append(log)
            loaded += 1
            pending = next(files, None)
        ticks += _run_until_idle(engine, queue, world, max_ticks)
    for job in queue:
        job.close()
    return BtcppRun(world.state(), loaded, ticks, engine.plans, engine.said, logs + engine.logged)


def _run_until_idle(engine: Engine, queue: list[Job], world: Any, max_ticks: int) -> int:
    """Tick until quiet, as ``Session.run_turn``: a tick after which every job waits and in
    which nothing ran (so each waiting trigger has looked at the world as it now is). Work still
    busy after ``max_ticks`` is stopped: a job is dropped, a "whenever" trigger loses its firing."""
    used = 0
    while used < max_ticks:
        busy = _tick_queue(engine, queue)
        world.step()
        used += 1
        if not queue or (not busy and all(job.waiting for job in queue)):
            return used
    for job in [j for j in queue if not j.waiting]:
        if job.persistent:
            engine.abandon(job)
        else:
            engine.halt(job)
            queue.remove(job)
            job.close()
    return used


def _persistent(text: str) -> bool:
    """Is the exported instruction a "whenever" trigger (``export``'s Repeat named Whenever)?"""
    main = ET.fromstring(text).find(f"BehaviorTree[@ID='{MAIN}']")
    return main is not None and len(main) == 1 and main[0].get("name") == "Whenever"


def _tick_queue(engine: Engine, queue: list[Job]) -> bool:
    """One tick of the Lingua root over BT.CPP jobs (``trees.root.LinguaRoot.tick``); whether
    anything ran or ended in it."""
    busy = False
    for job in list(queue):
        was_waiting = job.waiting or job.status == "IDLE"  # a trigger's first look is no firing
        fired = job.fired
        status = engine.tick(job)
        if status == "RUNNING":
            if job.waiting:
                # a trigger fired (its body may be done already), or its firing ended: it
                # looks again next tick (``LinguaRoot.tick``: the job was active)
                busy = busy or not was_waiting or job.fired != fired
                continue
            return True
        queue.remove(job)
        job.close()
        return True
    return busy


def _log_path(btlog: Path, index: int) -> Path:
    return btlog if index == 0 else btlog.with_name(f"{btlog.stem}.{index + 1}{btlog.suffix}")
