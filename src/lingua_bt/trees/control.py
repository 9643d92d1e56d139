"""Control nodes beyond py_trees' own: triggers, loops, durations, prohibitions and told facts.

Triggers keep their body as a *frame* and compile it when they fire, with the thing that made the
condition true bound in place of its description: in "whenever you see a block put it away" each
firing puts away the one block it saw, never "all blocks".
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.frames import Anaphora, Assertion, Frame, Not, Ref, Task, map_frames
from lingua_bt.trees.conditions import condition_notation, evaluate
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.naming import arg_text, task_words
from lingua_bt.trees.runtime import ANY_TASK, FollowsRunningChild, UsesRuntime, bind
from lingua_bt.world.grounding import ground


def _tick_child(node: py_trees.composites.Composite) -> Iterator[py_trees.behaviour.Behaviour]:
    yield from node.children[0].tick()


class DynamicComposite(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """A composite whose (single) child is created while it runs."""

    def set_child(self, child: py_trees.behaviour.Behaviour | None) -> None:
        for old in self.children:
            if old.status == Status.RUNNING:
                old.stop(Status.INVALID)
        self.remove_all_children()
        if child is not None:
            self.add_child(child)
            bind(child, self.runtime)

    def finish(self, status: Status, message: str = "") -> Status:
        if message:
            self.feedback_message = message
        return status

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.set_child(None)


class Trigger(DynamicComposite):
    """``when C, A`` (one-shot) or ``whenever C, A`` (persistent). Waiting counts as RUNNING but
    does not hold up older work in the Lingua root (see ``waiting``)."""

    def __init__(self, condition: Frame, body: Frame, persistent: bool) -> None:
        kind = "Whenever" if persistent else "When"
        super().__init__(name=f"{kind}({condition_notation(condition)})")
        self.kind = kind
        self.condition = condition
        self.body = body
        self.persistent = persistent
        self.given_up: set[str] = set()  # referents whose body failed: don't loop on them
        self.fired_on: str | None = None

    @property
    def waiting(self) -> bool:
        return not self.children

    def notation(self) -> str:
        from lingua_bt.trees.render import notation  # render knows every node type

        body = notation(self.children[0]) if self.children else _frame_notation(self.body)
        return f"{self.kind}({condition_notation(self.condition)}, {body})"

    def initialise(self) -> None:
        self.set_child(None)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        if not self.children:
            outcome = evaluate(self.condition, self.rt.kb)
            fresh = [r for r in outcome.referents if r not in self.given_up]
            if outcome.holds and (fresh or not outcome.referents):
                self.fired_on = fresh[0] if fresh else None
                self.set_child(compile_bound(self.body, self.condition, self.fired_on))
        if self.children:
            yield from _tick_child(self)
            status = self.children[0].status
            if status == Status.FAILURE:
                self.feedback_message = self.children[0].feedback_message
                if self.fired_on:
                    self.given_up.add(self.fired_on)
            if status != Status.RUNNING:
                if self.persistent:
                    if status == Status.FAILURE and self.feedback_message:
                        self.rt.say(self.feedback_message)  # nobody above reports for us
                    self.set_child(None)
                else:
                    self.stop(status)
                    self.status = status
                    yield self
                    return
        self.status = Status.RUNNING
        yield self


def compile_bound(
    body: Frame, condition: Frame, referent: str | None
) -> py_trees.behaviour.Behaviour:
    """Compile a trigger's body with the condition's description bound to what fired it."""
    from lingua_bt.trees.compiler import compile_frame

    described = _condition_object(condition)
    if referent is None or described is None:
        return compile_frame(body)
    ref = Ref((referent,), arg_text(described))

    def bind_referent(frame: Frame) -> Frame:
        if frame == described:
            return ref
        if isinstance(frame, Anaphora) and (
            frame.resolved is None or frame.resolved == described or frame.resolved == ref
        ):
            return ref
        return frame

    return compile_frame(map_frames(body, bind_referent))


def _condition_object(condition: Frame) -> Frame | None:
    if isinstance(condition, Not):
        return _condition_object(condition.child)
    if isinstance(condition, Task) and condition.args:
        return condition.args[-1]
    if isinstance(condition, Assertion):
        return condition.subject
    return None


def _frame_notation(frame: Frame) -> str:
    from lingua_bt.trees.compiler import compile_frame
    from lingua_bt.trees.render import notation

    return notation(compile_frame(frame))


class Repeating(UsesRuntime, py_trees.decorators.Decorator):
    """Runs its body again and again until ``finished()``; a failed run fails it.

    At most one run ends per tick, so a body that succeeds at once cannot spin inside a tick. A
    repeating node that ``interrupts`` checks ``finished()`` even while a run is under way (a
    deadline stops the robot mid-drive); the others only between runs.
    """

    interrupts = False

    def finished(self) -> bool:
        raise NotImplementedError

    def run_ended(self) -> None:
        """Called after each successful run of the body."""

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        between_runs = self.decorated.status != Status.RUNNING
        if (self.interrupts or between_runs) and self.finished():
            self.stop(Status.SUCCESS)
            self.status = Status.SUCCESS
            yield self
            return
        yield from self.decorated.tick()
        if self.decorated.status == Status.FAILURE:
            self.feedback_message = self.decorated.feedback_message
            self.stop(Status.FAILURE)
            self.status = Status.FAILURE
        else:
            if self.decorated.status == Status.SUCCESS:
                self.run_ended()
            self.status = Status.RUNNING
        yield self

    def update(self) -> Status:  # pragma: no cover - tick() is overridden
        return self.status


class Loop(Repeating):
    """``while C A``, ``A until C``, ``A n times`` and ``repeatedly A``. While a lesson is tried
    (``Runtime.training``) an endless loop runs once."""

    def __init__(
        self,
        child: py_trees.behaviour.Behaviour,
        kind: str,
        condition: Frame | None = None,
        times: int | None = None,
    ) -> None:
        super().__init__(name=kind.capitalize(), child=child)
        self.kind, self.condition, self.times = kind, condition, times
        self.done = 0

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        body = notation(self.decorated)
        if self.kind == "repeat":
            return f'Repeat("{self.times or "forever"}", {body})'
        assert self.condition is not None
        return f"{self.kind.capitalize()}({condition_notation(self.condition)}, {body})"

    def initialise(self) -> None:
        self.done = 0

    def run_ended(self) -> None:
        self.done += 1

    def finished(self) -> bool:
        if self.kind == "repeat":
            limit = 1 if self.times is None and self.rt.training else self.times
            return limit is not None and self.done >= limit
        assert self.condition is not None
        holds = evaluate(self.condition, self.rt.kb).holds
        return holds if self.kind == "until" else not holds


class ForDuration(Repeating):
    """Run the body (again and again) for a span of the runtime's clock, then succeed."""

    interrupts = True

    def __init__(self, child: py_trees.behaviour.Behaviour, seconds: float) -> None:
        super().__init__(name=f"ForDuration({seconds:g}s)", child=child)
        self.seconds = seconds
        self.started = 0.0

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        return f'ForDuration("{self.seconds:g}", {notation(self.decorated)})'

    def initialise(self) -> None:
        self.started = self.rt.clock.now()

    def elapsed(self) -> float:
        return self.rt.clock.now() - self.started

    def finished(self) -> bool:
        return self.elapsed() >= self.seconds


class Prohibit(UsesRuntime, py_trees.behaviour.Behaviour):
    """``do not A``: remembers that A is forbidden (Subtrees refuse it) and succeeds."""

    def __init__(self, task: Task) -> None:
        from lingua_bt.trees.subtree import subtree_notation

        super().__init__(name=f"Not({subtree_notation(task)})")
        self.task = task

    def notation(self) -> str:
        return self.name

    def update(self) -> Status:
        ids: tuple[str, ...] = ()
        groundings = [ground(a, self.rt.kb) for a in self.task.args]
        if all(g.ok for g in groundings):
            ids = tuple(c for g in groundings for c in g.chosen[:1])
        label = self.task.name
        if not self.rt.methods.arities(label) and ids:
            label = ANY_TASK  # no task of that name: "do not touch X" leaves X alone altogether
        words = task_words(self.task)
        self.rt.prohibited[(label, ids)] = words
        self.rt.say(messages.dropped(words))
        return Status.SUCCESS


class Tell(UsesRuntime, py_trees.behaviour.Behaviour):
    """``the block is red`` said as a fact: the robot believes it from now on."""

    def __init__(self, assertion: Assertion) -> None:
        super().__init__(name=f"Tell({condition_notation(assertion)})")
        self.assertion = assertion

    def notation(self) -> str:
        return self.name

    def update(self) -> Status:
        subject = ground(self.assertion.subject, self.rt.kb)
        if not subject.ok:
            self.feedback_message = f"I don't know which {subject.noun} you mean."
            return Status.FAILURE
        prop = self.assertion.property
        for thing_id in subject.chosen:
            fact: tuple[str, ...]
            if "adjective" in prop:
                fact = (str(prop["adjective"]), thing_id)
            else:
                others = ground(prop["object"], self.rt.kb).chosen
                if not others:
                    continue
                fact = (str(prop["preposition"]), thing_id, others[0])
            if self.assertion.negated:
                self.rt.kb.retract_fact(*fact)
            else:
                self.rt.kb.assert_fact(*fact)
        return Status.SUCCESS


class ForEach(py_trees.composites.Composite):
    """One call per object ("put all the blocks in the bin"): every call is tried, in order, even
    after one fails, so one unreachable block does not stop the others; it fails at the end, with
    the reasons, if any call failed."""

    def __init__(self, calls: Sequence[py_trees.behaviour.Behaviour]) -> None:
        super().__init__(name="ForEach", children=list(calls))
        self.next = 0
        self.reasons: list[str] = []

    def initialise(self) -> None:
        self.next, self.reasons = 0, []

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        while self.next < len(self.children):
            child = self.children[self.next]
            yield from child.tick()
            if child.status == Status.RUNNING:
                self.status = Status.RUNNING
                yield self
                return
            if child.status == Status.FAILURE:
                self.reasons.append(failure_reason(child))
            self.next += 1
        status = Status.FAILURE if self.reasons else Status.SUCCESS
        self.feedback_message = " ".join(dict.fromkeys(r for r in self.reasons if r))
        self.stop(status)
        self.status = status
        yield self

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        if self.next < len(self.children):
            return self.children[self.next].tip()
        return self
