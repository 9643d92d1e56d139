"""The runtime: what a tree's nodes bind to when they are set up.

A tree can be built and drawn with no robot attached; ``setup(runtime=...)`` gives each node the
knowledge base, the method registry, the clock, the domain's action factory and a way to speak. The
runtime is scoped to one session (no process-global blackboard).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import py_trees
from py_trees.common import Status

from lingua_bt.execution.clock import Clock
from lingua_bt.memory.method import Condition
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.rules import Rule
from lingua_bt.world.kb import KnowledgeBase


class ActionFactory(Protocol):
    """Builds the py_trees behaviour that carries out a primitive with grounded arguments."""

    def __call__(self, primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour: ...


@dataclass
class Runtime:
    kb: KnowledgeBase
    methods: MethodRegistry
    clock: Clock
    actions: ActionFactory
    say: Callable[[str], None] = lambda text: None
    training: bool = False  # endless loops run one iteration while a lesson is tried
    # "do not A": the rule (``rules``) -> the person's words, for the refusal
    prohibited: dict[Rule, str] = field(default_factory=dict)
    hooks: dict[str, Any] = field(default_factory=dict)  # extension points (planner, dialogue)
    placed: list[Condition] = field(
        default_factory=list
    )  # effects made for the person (``placed``)


def forbidden(rt: Runtime, label: str, ids: Sequence[str]) -> str | None:
    """The words of the prohibition the call ``label(ids)`` breaks, if any: each rule's
    descriptions are checked against the world as it is now (``rules``)."""
    for rule, words in rt.prohibited.items():
        if rule.forbids(rt.kb, label, ids):
            return words
    return None


def bind(node: py_trees.behaviour.Behaviour, runtime: Runtime | None) -> None:
    """Set up a node and all its descendants with the runtime (used when trees grow at run time)."""
    for n in node.iterate():
        n.setup(runtime=runtime)


# Running a tree again instead of building it again (a Subtree that restarts in an unchanged world).
# A node can run again when all a run needs is set up by ``initialise`` (and ``rerun``, below):
# py_trees' own memory composites and inverters, and every node type of ours that says so with
# ``rerunnable = True``. Nodes that keep state from one run to the next (a trigger's cursor, a
# dialogue) are built afresh.
LIBRARY_RERUNNABLE = (
    py_trees.composites.Sequence,
    py_trees.composites.Selector,
    py_trees.decorators.Inverter,
)


def _nodes(node: py_trees.behaviour.Behaviour) -> Iterator[py_trees.behaviour.Behaviour]:
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(n.children)


def rerunnable(node: py_trees.behaviour.Behaviour) -> bool:
    """Can this tree be run again, once reset by ``fresh_run``, instead of being built again?"""
    return all(
        getattr(n, "rerunnable", type(n) in LIBRARY_RERUNNABLE) is True for n in _nodes(node)
    )


def fresh_run(node: py_trees.behaviour.Behaviour) -> None:
    """Put a tree that has run back as it was when built: every node INVALID with no message and
    no current child, and each node's own run state cleared by its ``rerun()``. Statuses are set
    rather than stopped: nothing is interrupted (the tree is not running), so no ``terminate``
    runs and no domain action is cancelled."""
    for n in _nodes(node):
        n.status = Status.INVALID
        n.feedback_message = ""
        if isinstance(n, py_trees.composites.Composite):
            n.current_child = None
        reset = getattr(n, "rerun", None)
        if reset is not None:
            reset()


class Observer:
    """Mixin for nodes that watch for events on behalf of the conditions below them (a loop, a
    trigger, the Lingua root for each job): an event condition under such a node counts only the
    events after the number ``observing_since`` gives for the child on the path down."""

    def observing_since(self, child: py_trees.behaviour.Behaviour) -> int | None:
        raise NotImplementedError


def observation_start(node: py_trees.behaviour.Behaviour) -> int | None:
    """From which event number a condition at ``node`` counts events: the nearest Observer's
    (``None``, every event still logged, when nothing above watches)."""
    child, parent = node, node.parent
    while parent is not None:
        if isinstance(parent, Observer):
            return parent.observing_since(child)
        child, parent = parent, parent.parent
    return None


class FollowsRunningChild:
    """Mixin for our composites: ``tip()`` (the node doing the work now, which the renderers and
    the viewer's running path use) goes down through the RUNNING child. py_trees' own ``tip``
    follows ``current_child``, which only its built-in composites keep."""

    children: list[py_trees.behaviour.Behaviour]
    status: Status

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        for child in self.children:
            if child.status == Status.RUNNING:
                return child.tip()
        return self if self.status != Status.INVALID else None  # type: ignore[return-value]


class UsesRuntime:
    """Mixin for nodes that need the runtime: stores it at ``setup`` (``__init__`` stays pure)."""

    runtime: Runtime | None = None

    def setup(self, **kwargs: object) -> None:
        runtime = kwargs.get("runtime")
        if isinstance(runtime, Runtime):
            self.runtime = runtime

    @property
    def rt(self) -> Runtime:
        if self.runtime is None:
            raise RuntimeError(f"{type(self).__name__} ticked before setup(runtime=...)")
        return self.runtime
