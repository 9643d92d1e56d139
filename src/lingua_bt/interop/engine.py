"""The real BehaviorTree.CPP engine (behaviortreepy) ticking exported files, on a domain.

BT.CPP runs every built-in node itself (Sequence, Fallback, Repeat, Parallel, SubTree remapping);
this module registers a Python callable for each custom node type of the registry (``model``) and
for each of the domain's primitives, so the leaves act on the same simulated world as a py_trees
run, through the same classes: a primitive leaf *is* the domain's ``Action``, ticked by BT.CPP's
StatefulActionNode callbacks (start: ``initialise`` + ``update`` in the same tick, as py_trees
does; halted: ``terminate(INVALID)``); ``Check`` uses ``trees.conditions.evaluate``;
``Preconditions`` ticks lingua's ``Planner`` and runs the plan it finds as a nested BT.CPP tree
exported from the plan's steps. Python leaves cannot declare ports, so they read their data from
their names (``names``) and their parameters from the blackboard of the tree they are in.

Per-node state is keyed by (job, node uid): uids are unique within one BT.CPP tree only.
behaviortreepy is an optional dependency (the ``btcpp`` extra): import this module only when it is
installed (``available()``). No Groot2Publisher is ever created (deleting one while its tree
lives blocks for ever).
"""

from __future__ import annotations

import functools
import importlib.util
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.domains.base import Domain
from lingua_bt.interop import model
from lingua_bt.interop.export import WAITING, Exporter, to_text
from lingua_bt.interop.names import (
    parse_atoms,
    parse_condition,
    parse_description,
    parse_seconds,
    parse_task,
    parse_wait,
    pointer,
    port_of,
)
from lingua_bt.memory.method import Condition, Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.conditions import atoms_hold, evaluate
from lingua_bt.trees.control import NO_REFERENT
from lingua_bt.trees.loops import time_is_up
from lingua_bt.trees.resolution import MAX_NESTING, Planner, plan_step
from lingua_bt.trees.runtime import Runtime, forbidden
from lingua_bt.trees.subtree import grounding_problem, name_grounding
from lingua_bt.world.grounding import ground

GIVEN_UP = "_given_up"  # beside a trigger's {key}: the referents it no longer fires on


def available() -> bool:
    """Is behaviortreepy installed?"""
    return importlib.util.find_spec("behaviortreepy") is not None


class Unbound(Exception):
    """A leaf's argument that grounds to nothing usable (the leaf fails with the message)."""


@dataclass
class Job:
    """One BT.CPP tree being ticked (an instruction, or a plan inside a Preconditions)."""

    serial: int
    tree: Any  # behaviortreepy.Tree
    logger: Any = None  # behaviortreepy.FileLogger, when recording a .btlog
    running: dict[int, str] = field(default_factory=dict)  # leaf uid → "wait" | "work"
    status: str = "IDLE"
    since: int = 0  # the event number when it was given: its triggers count events after it
    persistent: bool = False  # a "whenever" trigger: a budget stops its firing, not the trigger
    fired: int = 0  # how many times a trigger in it has fired (its WaitFor succeeded)

    @property
    def waiting(self) -> bool:
        """Only triggers waiting for their condition are running (``LinguaRoot.idle``)."""
        return bool(self.running) and all(kind == "wait" for kind in self.running.values())

    def close(self) -> None:
        if self.logger is not None:
            self.logger.flush()
            self.logger = None


class Engine:
    """A behaviortreepy factory whose custom nodes and primitives act on ``domain``."""

    def __init__(self, domain: Domain, methods: MethodRegistry, planning: bool = True) -> None:
        import behaviortreepy as bt

        self.bt = bt
        self.domain = domain
        self.methods = methods
        self.said: list[str] = []
        self.runtime = Runtime(
            kb=domain.kb,
            methods=methods,
            clock=domain.clock,
            actions=domain.action,
            say=self.said.append,
        )
        self.planning = planning
        self.plan_logs: Callable[[int], Path] | None = None  # where plan n's .btlog goes, if kept
        self.logged: list[Path] = []
        self.factory = bt.BehaviorTreeFactory()
        self.jobs: list[Job] = []  # the stack of jobs being ticked (plans nest inside)
        self.state: dict[tuple[int, int], Any] = {}
        self.serial = 0
        self.plans = 0
        self.depth = 0
        self.status = {"SUCCESS": bt.NodeStatus.SUCCESS, "FAILURE": bt.NodeStatus.FAILURE}
        self.status["RUNNING"] = bt.NodeStatus.RUNNING
        self.leaves = {model.leaf_id(m.primitive): m for m in methods if m.primitive is not None}
        self.register()

    # --- registration ---------------------------------------------------------------------
    def register(self) -> None:
        for node_id, implementation in self.implementations().items():
            kind = implementation[0]
            if kind == "condition":
                self.factory.register_simple_condition(node_id, self.guard(implementation[1]))
            elif kind == "sync":
                self.factory.register_simple_action(node_id, self.guard(implementation[1]))
            else:
                start, running, halted = implementation[1:]
                self.factory.register_simple_stateful_action(
                    node_id, self.guard(start), self.guard(running), self.quiet(halted)
                )

    def implementations(self) -> dict[str, tuple[Any, ...]]:
        """Every custom node type of the registry, and every primitive leaf, in Python."""
        out: dict[str, tuple[Any, ...]] = {
            "Check": ("condition", self.check),
            "Effects": ("condition", self.holds),
            "Holds": ("condition", self.holds),
            "Preconditions": ("stateful", self.pre_start, self.pre_running, self.pre_halted),
            "WaitFor": ("stateful", self.wait_running, self.wait_running, _keep),
            "NextTick": ("stateful", self.next_start, self.next_running, self.forget),
            "GiveUp": ("sync", self.give_up),
            "Deadline": ("stateful", self.deadline_start, self.deadline_running, self.forget),
            "Tell": ("sync", self.tell),
            "Prohibit": ("sync", self.prohibit),
            "UnknownTask": ("sync", self.unknown),
        }
        for leaf, method in self.leaves.items():
            start = functools.partial(self.act_start, method)
            out[leaf] = ("stateful", start, self.act_running, self.act_halted)
        return out

    def guard(self, fn: Callable[[Any], str]) -> Callable[[Any], Any]:
        """A callback: our status word to BT.CPP's; a leaf that cannot run fails with why."""

        def callback(node: Any) -> Any:
            try:
                word = fn(node)
            except Unbound as why:
                self.said.append(str(why))
                word = "FAILURE"
            job = self.jobs[-1]
            if word == "RUNNING":
                job.running.setdefault(node.uid(), "work")
            else:
                job.running.pop(node.uid(), None)
            return self.status[word]

        return callback

    def quiet(self, fn: Callable[[Any], None]) -> Callable[[Any], None]:
        def callback(node: Any) -> None:
            if self.jobs:  # not when a tree is torn down between ticks
                self.jobs[-1].running.pop(node.uid(), None)
            fn(node)

        return callback

    # --- files and ticks ------------------------------------------------------------------
    def load(self, text: str) -> list[str]:
        """Register every tree of a file (BT.CPP checks it: unknown nodes, children)."""
        self.factory.register_behavior_tree_from_text(text)
        return list(self.factory.registered_behavior_trees())

    def job(self, tree_id: str, btlog: Path | None = None) -> Job:
        """A new tree of ``tree_id`` on a fresh blackboard (BT.CPP checks ports and remaps)."""
        self.serial += 1
        tree = self.factory.create_tree(tree_id, self.bt.Blackboard.create())
        job = Job(self.serial, tree, since=self.domain.kb.events.cursor)
        if btlog is not None:
            job.logger = self.bt.FileLogger(tree, str(btlog))
        return job

    def tick(self, job: Job) -> str:
        """Tick one job once; returns SUCCESS, FAILURE or RUNNING."""
        self.jobs.append(job)
        try:
            # exactly once: tickOnce re-ticks on the wake-up signals of a Repeat whose body ran
            # through in one tick, and so spins for ever on such a loop
            job.status = self.bt.to_string(job.tree.tick_exactly_once())
        finally:
            self.jobs.pop()
        if job.status != "RUNNING":
            job.running.clear()
        return job.status

    def halt(self, job: Job) -> None:
        """Stop a job's tree: its running leaves are halted (py_trees' ``stop(INVALID)``), each
        finding its state under this job (a plan halted from inside its Preconditions too)."""
        self.jobs.append(job)
        try:
            job.tree.halt_tree()
        finally:
            self.jobs.pop()
        job.running.clear()

    def abandon(self, job: Job, key: str = "it") -> None:
        """A "whenever" trigger's firing that ran too long: stopped, and never fired on that
        referent again (``Trigger.abandon``); the trigger waits on."""
        blackboard = job.tree.root_blackboard()
        try:
            referent = str(blackboard.get_string(key))
        except Exception:  # behaviortreepy raises RuntimeError: it had not fired
            referent = ""
        self.halt(job)
        if referent:
            try:
                given = str(blackboard.get_string(key + GIVEN_UP))
            except Exception:
                given = ""
            blackboard.set_string(key + GIVEN_UP, ",".join(filter(None, [given, referent])))

    # --- reading the blackboard -----------------------------------------------------------
    def key(self, node: Any) -> tuple[int, int]:
        return (self.jobs[-1].serial if self.jobs else 0, node.uid())

    def entry(self, node: Any, name: str) -> str:
        try:
            return str(node.config().blackboard.get_string(name))
        except Exception:  # behaviortreepy raises RuntimeError for a missing entry
            raise Unbound(f"{node.name()}: nothing in the blackboard entry {{{name}}}") from None

    def thing(self, node: Any, value: str, is_name: bool = False) -> str:
        """The object an argument stands for: an id, or a description grounded now."""
        if value in self.domain.kb:
            return value
        frame = parse_description(value)
        if is_name:
            return name_grounding(frame).chosen[0]
        grounding = ground(frame, self.domain.kb)
        if not grounding.ok or len(grounding.chosen) != 1:
            raise Unbound(grounding_problem(grounding) if not grounding.ok else f"which {value}?")
        return grounding.chosen[0]

    def bound(self, node: Any, frame: f.Frame) -> f.Frame:
        """A frame read from a name with each ``{p}`` replaced by the thing in entry p."""

        def bind(part: f.Frame) -> f.Frame:
            if isinstance(part, f.Param):
                thing = self.thing(node, self.entry(node, port_of(part.name)))
                return f.Ref((thing,), self.domain.kb[thing].describe())
            return part

        return f.map_frames(frame, bind)

    def atoms(self, node: Any) -> list[Condition]:
        atoms = parse_atoms(node.name())
        keys = {t[1:] for a in atoms for t in a.terms if t.startswith("?")}
        binding = {k: self.thing(node, self.entry(node, port_of(k))) for k in keys}
        return [a.bind(binding) for a in atoms]

    def tick_lingua(self, behaviour: py_trees.behaviour.Behaviour) -> str:
        """Tick one of lingua's own behaviours once (it keeps its py_trees lifecycle)."""
        behaviour.tick_once()
        if behaviour.status == Status.FAILURE and behaviour.feedback_message:
            self.said.append(behaviour.feedback_message)
        return "RUNNING" if behaviour.status == Status.RUNNING else behaviour.status.name

    def forget(self, node: Any) -> None:
        self.state.pop(self.key(node), None)

    # --- leaves ---------------------------------------------------------------------------
    def check(self, node: Any) -> str:
        # an event counts from when the job was given, as lingua's Check under no nearer watcher
        # (not every event the world has kept: leaving the kitchen an hour ago is not news)
        condition = self.bound(node, parse_condition(node.name()))
        holds = evaluate(condition, self.domain.kb, self.jobs[-1].since).holds
        return "SUCCESS" if holds else "FAILURE"

    def holds(self, node: Any) -> str:
        return "FAILURE" if atoms_hold(self.domain.kb, self.atoms(node)) else "SUCCESS"

    def act_start(self, method: Method, node: Any) -> str:
        ids = [
            self.thing(node, self.entry(node, port_of(p.name)), p.is_name) for p in method.params
        ]
        assert method.primitive is not None
        broken = forbidden(self.runtime, method.label, ids)
        if broken is not None:
            raise Unbound(f"You told me not to {broken}.")
        action = self.domain.action(method.primitive, ids)
        action.setup(runtime=self.runtime)
        self.state[self.key(node)] = action
        return self.tick_lingua(action)

    def act_running(self, node: Any) -> str:
        return self.tick_lingua(self.state[self.key(node)])

    def act_halted(self, node: Any) -> None:
        action = self.state.pop(self.key(node), None)
        if action is not None:
            action.stop(Status.INVALID)

    def pre_start(self, node: Any) -> str:
        atoms = self.atoms(node)
        unmet = atoms_hold(self.domain.kb, atoms)
        if not unmet:
            return "SUCCESS"
        if not self.planning or self.depth >= MAX_NESTING:
            self.said.append("unmet: " + ", ".join(map(str, unmet)))
            return "FAILURE"
        planner = Planner(atoms)
        planner.setup(runtime=self.runtime)
        self.state[self.key(node)] = _Repair(atoms, planner)
        return self.pre_running(node)

    def pre_running(self, node: Any) -> str:
        repair: _Repair = self.state[self.key(node)]
        if repair.plan is None:
            found = self.tick_lingua(repair.planner)
            if found != "SUCCESS":
                return found
            assert repair.planner.result is not None
            repair.plan = self.plan_job(repair.planner.result.steps)
        self.depth += 1
        try:
            status = self.tick(repair.plan)
        finally:
            self.depth -= 1
        if status == "SUCCESS":
            return "FAILURE" if atoms_hold(self.domain.kb, repair.atoms) else "SUCCESS"
        return status

    def pre_halted(self, node: Any) -> None:
        repair: _Repair | None = self.state.pop(self.key(node), None)
        if repair is not None and repair.plan is not None:
            self.halt(repair.plan)

    def plan_job(self, steps: tuple[Any, ...]) -> Job:
        """The plan as a BT.CPP tree: a Sequence of calls, exported and loaded like any file."""
        self.plans += 1
        plan = py_trees.composites.Sequence(
            "Plan", memory=True, children=[plan_step(s, self.domain.kb) for s in steps]
        )
        exporter = Exporter(self.methods, self.domain.kb)
        tree_id = exporter.instruction(plan, f"Plan_{self.plans}")
        self.load(to_text(exporter.document(tree_id)))
        log = self.plan_logs(self.plans) if self.plan_logs is not None else None
        if log is not None:
            self.logged.append(log)
        return self.job(tree_id, log)

    def wait_running(self, node: Any) -> str:
        """A trigger's look at the world, by ``Trigger.look``'s rules (docs/semantics.md): an
        event fires once per event since the trigger was given; a state once per thing it
        becomes true of, again only after it was seen to stop being true; never on a referent
        given up. What it has seen is kept for the job's life, as the Trigger node keeps it."""
        condition, key = parse_wait(node.name())
        kb = self.domain.kb
        watch = self.state.setdefault(self.key(node), _Watch(self.jobs[-1].since))
        latest = kb.events.cursor
        outcome = evaluate(self.bound(node, condition), kb, watch.cursor)
        if not outcome.testable:
            raise Unbound(outcome.why)
        if outcome.holds and outcome.events:
            event, referent = outcome.events[0]
            watch.cursor = event.seq  # the next look sees the events after this one
            return self.fire(node, key, referent)
        watch.cursor = latest
        true_of = set(outcome.referents or (NO_REFERENT,)) if outcome.holds else set()
        watch.fired_for &= true_of  # what stopped being true may fire again
        given_up = self.given_up(node, key)
        fresh = [
            r
            for r in (outcome.referents or (NO_REFERENT,))
            if r in true_of and r not in watch.fired_for and r not in given_up
        ]
        if fresh:
            watch.fired_for.add(fresh[0])
            return self.fire(node, key, fresh[0])
        self.jobs[-1].running[node.uid()] = "wait"
        return "RUNNING"

    def fire(self, node: Any, key: str, referent: str) -> str:
        node.config().blackboard.set_string(key, referent)
        self.jobs[-1].fired += 1
        return "SUCCESS"

    def next_start(self, node: Any) -> str:
        if node.name() == WAITING:  # a trigger between firings: idle, as in the Lingua root
            self.jobs[-1].running[node.uid()] = "wait"
        return "RUNNING"

    def next_running(self, node: Any) -> str:
        return "SUCCESS"

    def given_up(self, node: Any, key: str) -> list[str]:
        try:
            text = str(node.config().blackboard.get_string(key + GIVEN_UP))
        except Exception:  # not written yet
            return []
        return [t for t in text.split(",") if t]

    def give_up(self, node: Any) -> str:
        key = pointer(node.name())
        if key is None:
            raise Unbound(f"GiveUp names no entry: {node.name()!r}")
        given = [*self.given_up(node, key), self.entry(node, key)]
        node.config().blackboard.set_string(key + GIVEN_UP, ",".join(given))
        return "SUCCESS"

    def deadline_start(self, node: Any) -> str:
        self.state[self.key(node)] = self.domain.clock.now()
        return self.deadline_running(node)

    def deadline_running(self, node: Any) -> str:
        elapsed = self.domain.clock.now() - self.state[self.key(node)]
        return "SUCCESS" if time_is_up(elapsed, parse_seconds(node.name())) else "RUNNING"

    def tell(self, node: Any) -> str:
        told = self.bound(node, parse_condition(node.name(), told=True))
        return self.tick_lingua(_setup(compile_frame(told), self.runtime))

    def prohibit(self, node: Any) -> str:
        task = self.bound(node, f.Not(parse_task(node.name())))
        return self.tick_lingua(_setup(compile_frame(task), self.runtime))

    def unknown(self, node: Any) -> str:
        self.said.append(f"I don't know how to {parse_task(node.name()).name.replace('_', ' ')}.")
        return "FAILURE"


@dataclass
class _Watch:
    """What one trigger has seen: events up to ``cursor``, states it fired on still true."""

    cursor: int
    fired_for: set[str] = field(default_factory=set)


def _keep(node: Any) -> None:
    """A trigger halted keeps what it has seen (``Trigger`` keeps it for the job's life)."""


@dataclass
class _Repair:
    atoms: list[Condition]
    planner: Planner
    plan: Job | None = None


def _setup(node: py_trees.behaviour.Behaviour, runtime: Runtime) -> py_trees.behaviour.Behaviour:
    for n in node.iterate():
        n.setup(runtime=runtime)
    return node
