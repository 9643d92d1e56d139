"""Precondition repair inside the running tree: Preconditions, Resolution and Planner nodes.

A Subtree whose method declares preconditions P expands to ``Sequence(Preconditions(P), body)``.
``Preconditions`` ticks its conditions; the first time they fail it inserts a ``Resolution`` in
front of them::

    Preconditions                          Preconditions
      Holds(at(robot, bell))      ──▶        Resolution
                                               Planner(at(robot, bell))
                                             Holds(at(robot, bell))

The ``Planner`` leaf plans a little on every tick (``planning.Job.advance`` with a small time
slice: grounding, building the problem and searching all pause), so a hard problem or a world with
many objects never stalls the tick loop; the work is bounded (``planning.Bounds``) and a bound hit
is said in words ("... there are more than 100,000 actions I could take"). When it has a plan, the
Resolution replaces it with the plan's steps in a memory Sequence, each step a normal Subtree (so
its own preconditions are checked, and repaired, in turn)::

      Resolution
        Sequence
          Subtree("unlock", "brakes")
          Subtree("drive_to", "bell")

When the plan has run the conditions are ticked again. A step that fails, no plan, or conditions
still false after the plan make the node fail with a sentence saying what could not be achieved and
why ("I can't find a way to get to the bell: the brakes won't unlock."). Repairs nest at most
``MAX_NESTING`` deep, so a world that keeps undoing the robot's work cannot recurse for ever.

``install_planning(runtime, planner=...)`` sets the Subtree hook that builds these nodes and the
planner they ask (a domain may bring its own). An observer in ``runtime.hooks["planned"]`` is told
what each repair found and the time it took (a benchmark's measure).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.frames import Ref, Task
from lingua_bt.memory.method import Condition
from lingua_bt.planning import grounding, search
from lingua_bt.planning import problem as planning
from lingua_bt.trees.conditions import Holds
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.runtime import FollowsRunningChild, Runtime, UsesRuntime, bind
from lingua_bt.trees.subtree import Subtree
from lingua_bt.world.kb import Fact, KnowledgeBase

MAX_NESTING = 3
SLICE_SECONDS = 0.004  # search time per tick


def install_planning(
    runtime: Runtime, bounds: search.Bounds | None = None, planner: search.Searcher | None = None
) -> None:
    """Let Subtrees repair their unmet preconditions by planning (called by the Session), with
    the domain's ``planner`` if it has one, else the built-in one."""
    runtime.hooks["planner"] = planner or search.Planner(bounds or search.Bounds())
    runtime.hooks["preconditions"] = Preconditions


# --- words ---------------------------------------------------------------------------------
def thing_name(kb: KnowledgeBase, term: str) -> str:
    """How the robot names a thing: "red block" for ``block_2``, "kitchen" for a named place."""
    if term == "robot" or term not in kb:
        return term
    thing = kb[term]
    spelled = term.lower() == thing.type.replace(" ", "")  # the café's "WindowTable4"
    if term == thing.type or term.startswith(thing.type + "_") or spelled:
        return thing.describe()
    return term.replace("_", " ")


_name = thing_name


def goal_words(kb: KnowledgeBase, atoms: Sequence[Condition]) -> str:
    """What making the atoms true is called: "get to the bell and unlock the brakes"."""
    return messages.achieve_all(
        [messages.achieve(a.predicate, [_name(kb, t) for t in a.terms], a.negated) for a in atoms]
    )


def fact_words(kb: KnowledgeBase, f: Fact, true: bool) -> str:
    """A fact as a statement: ``(locked, brakes)`` true is "the brakes are locked"."""
    return messages.state(f[0], [_name(kb, t) for t in f[1:]], negated=not true)


# --- nodes ---------------------------------------------------------------------------------
class Planner(UsesRuntime, py_trees.behaviour.Behaviour):
    """Leaf: searches for a plan that makes the atoms true, a slice per tick. SUCCESS with
    ``result`` holding the plan; FAILURE with the reason there is none."""

    def __init__(self, atoms: Sequence[Condition], primitives_only: bool = False) -> None:
        super().__init__(name=f"Planner({', '.join(map(str, atoms))})")
        self.atoms = tuple(atoms)
        # with composites as single steps a plan trusts their declared effects alone; a goal of
        # several parts (where the robot ends up, what it holds) needs every change modelled
        self.primitives_only = primitives_only
        self.job: search.Job | None = None
        self.result: search.PlanResult | None = None

    def notation(self) -> str:
        return "Planner(" + ", ".join(f'"{a}"' for a in self.atoms) + ")"

    def initialise(self) -> None:
        rt = self.rt
        planner = rt.hooks.setdefault("planner", search.Planner())
        methods = [m for m in rt.methods if m.primitive] if self.primitives_only else rt.methods
        self.job, self.result = search.Job(planner, methods, rt.kb, self.atoms), None
        self.feedback_message = ""
        self.spent = 0.0  # seconds of this thread's time in update (the job, and why not)

    def update(self) -> Status:
        assert self.job is not None
        began = time.thread_time()
        status = self._work(self.job)
        self.spent += time.thread_time() - began
        planned = self.rt.hooks.get("planned")  # an observer: what each repair found and cost
        if status != Status.RUNNING and planned is not None:
            assert self.result is not None
            planned(self.result, self.spent)
        return status

    def _work(self, job: search.Job) -> Status:
        self.result = job.advance(SLICE_SECONDS)
        if self.result is None:
            self.feedback_message = self.progress(job)
            return Status.RUNNING
        if self.result.found:
            self.feedback_message = f"plan: {' ; '.join(map(str, self.result.steps))}"
            return Status.SUCCESS
        self.feedback_message = self.why_not(self.result)
        return Status.FAILURE

    @staticmethod
    def progress(job: search.Job) -> str:
        if job.stage == "grounding" and job.grounder is not None:
            return f"working out what I could do ({len(job.grounder.built)} actions so far)"
        return f"searching ({job.expanded} situations so far)"

    def why_not(self, result: search.PlanResult) -> str:
        kb = self.rt.kb
        if result.status == "unsolvable" and result.unreachable:
            holds = planning.kb_holds(kb)
            fluent = {c.predicate for m in self.rt.methods for c in m.effects}
            for f in result.unreachable:
                want = f in planning.Goal.of(self.atoms).true
                # the achievers that can never run were not grounded: ground them (a bounded
                # number) with their static preconditions, which are what blocks the goal
                achievers = grounding.achievers(self.rt.methods, kb, f, want)
                blocking = planning.blockers(achievers, holds, f, want, fluent)
                if blocking:
                    return messages.blocked_by(
                        [fact_words(kb, b, not true) for b, true in blocking]
                    )
                if f[0] not in fluent:  # "the shed is not reachable": no action changes it
                    return messages.never_changes(fact_words(kb, f, not want))
                words = messages.achieve(f[0], [_name(kb, t) for t in f[1:]], not want)
                return messages.nothing_achieves(words)
        if result.status == "unsolvable":
            return messages.no_plan_from_here(result.bounds.max_depth)
        if result.status == "action_limit":
            return messages.too_many_actions(result.bounds.max_actions)
        why = {
            "depth_limit": f"no plan of up to {result.bounds.max_depth} steps",
            "time_limit": f"out of time after {result.seconds:.1f} s",
            "state_limit": "too many situations to consider",
        }[result.status]
        return messages.plan_gave_up(why, result.expanded)

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.job = None


Announce = Callable[[KnowledgeBase, Sequence[Condition], list[str]], str]


def _plan_found(kb: KnowledgeBase, atoms: Sequence[Condition], steps: list[str]) -> str:
    """ "I need to get to the bell first: I'll unlock the brakes, then drive to the bell."."""
    return messages.plan_found(goal_words(kb, atoms), steps)


def plan_step(step: planning.Step, kb: KnowledgeBase) -> Subtree:
    """One step of a plan: a normal Subtree (it keeps why it failed, see ``trees.failure``)."""
    args = tuple(Ref((i,), kb[i].describe() if i in kb else i) for i in step.args)
    return Subtree(Task(step.label, step.label.partition("_")[0], None, args))


class Resolution(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Holds a Planner, then the plan it found (a memory Sequence of PlanSteps). It plans for
    every atom (the plan must leave them all true) and speaks of the ``unmet`` ones only (not
    "make sure the mug is graspable" when it is)."""

    def __init__(
        self,
        atoms: Sequence[Condition],
        unmet: Sequence[Condition] = (),
        primitives_only: bool = False,
        announce: Announce | None = None,
    ) -> None:
        super().__init__(name="Resolution")
        self.atoms = tuple(atoms)
        self.unmet = tuple(unmet) or self.atoms
        self.add_child(Planner(self.atoms, primitives_only))
        self.announce = announce or _plan_found  # what the robot says when it has a plan
        self.plan: tuple[planning.Step, ...] | None = None

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        return f"Resolution({notation(self.children[0])})"

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        while True:
            child = self.children[0]
            yield from child.tick()
            if child.status == Status.SUCCESS and isinstance(child, Planner):
                assert child.result is not None
                self.plan = child.result.steps
                steps = [plan_step(s, self.rt.kb) for s in self.plan]
                self.rt.say(
                    self.announce(self.rt.kb, self.unmet, [task_words(s.task) for s in steps])
                )
                sequence = py_trees.composites.Sequence("Plan", memory=True, children=steps)
                self.remove_all_children()
                self.add_child(sequence)
                bind(sequence, self.runtime)
                continue  # start the plan in this same tick
            break
        if child.status == Status.FAILURE:
            self.feedback_message = failure_reason(child)
        if child.status != Status.RUNNING:
            self.stop(child.status)
        self.status = child.status
        yield self


class Preconditions(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Checks a method's (ground) preconditions and repairs them once by planning."""

    rerunnable = True  # ``initialise`` drops the repair of an earlier run

    def __init__(self, atoms: Sequence[Condition]) -> None:
        super().__init__(name=f"Preconditions({', '.join(map(str, atoms))})")
        self.atoms = tuple(atoms)
        self.check = Holds("holds", self.atoms)
        self.add_child(self.check)
        self.resolution: Resolution | None = None

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        atoms = ", ".join(f'"{a}"' for a in self.atoms)
        if self.resolution is None:
            return f"Preconditions({atoms})"
        return f"Preconditions({notation(self.resolution)}, {atoms})"

    def initialise(self) -> None:
        if self.resolution is not None:
            self.remove_child(self.resolution)
        self.resolution = None
        self.feedback_message = ""

    def nesting(self) -> int:
        depth, node = 0, self.parent
        while node is not None:
            depth += isinstance(node, Resolution)
            node = node.parent
        return depth

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        resolution = self.resolution
        if resolution is not None and resolution.status in (Status.RUNNING, Status.INVALID):
            yield from resolution.tick()
            if resolution.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            if resolution.status == Status.FAILURE:
                yield from self._end(Status.FAILURE, resolution.feedback_message)
                return
        yield from self.check.tick()  # the first check, or the re-check after the plan
        if self.check.status == Status.SUCCESS:
            yield from self._end(Status.SUCCESS)
        elif self.resolution is not None:
            unmet = "; ".join(
                fact_words(self.rt.kb, planning.fact(a), a.negated) for a in self.check.unmet
            )
            yield from self._end(Status.FAILURE, messages.still_unmet(unmet))
        elif self.nesting() >= MAX_NESTING:
            yield from self._end(Status.FAILURE, messages.too_deep())
        else:
            self.resolution = Resolution(self.atoms, self.check.unmet)
            self.insert_child(self.resolution, 0)
            bind(self.resolution, self.runtime)
            yield from self.tick_resolution()

    def tick_resolution(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """Tick a freshly inserted Resolution (the same path as later ticks)."""
        self.status = Status.RUNNING
        yield from self.tick()

    def _end(self, status: Status, why: str = "") -> Iterator[py_trees.behaviour.Behaviour]:
        if status == Status.FAILURE:
            unmet = self.resolution.unmet if self.resolution is not None else self.check.unmet
            self.feedback_message = (
                why
                if messages.is_never_changes(why)
                else messages.cannot_achieve(
                    goal_words(self.rt.kb, unmet or self.atoms), messages.step_failed_in_plan(why)
                )
            )
        self.stop(status)
        self.status = status
        yield self
