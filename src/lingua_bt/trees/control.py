"""Control nodes beyond py_trees' own: triggers, prohibitions and told facts (loops: ``loops``).

Triggers keep their body as a *frame* and compile it when they fire, with the thing that made the
condition true bound in place of its description: in "whenever you see a block put it away" each
firing puts away the one block it saw, never "all blocks".

When a trigger fires (docs/semantics.md):

* on an *event* ("when the bell rings", "every time a block appears"): once per event that happens
  after the trigger was given, in order; events are logged, so one that happened while older work
  held the trigger up is still handled, once;
* on a *state* ("whenever you see a block"): once per thing it becomes true of, and again for the
  same thing only after it has stopped being true (so "whenever the bell is ringing lock the
  brakes" locks them once per ringing, not on every tick of it);
* a one-shot trigger (when / once / as soon as) ends with its body's outcome; a persistent one
  (whenever / every time) reports each firing's outcome and goes back to waiting; a thing whose
  firing failed is not fired on again;
* a condition nothing in this world can make true ("when you finish the cake") fails at once;
* a persistent trigger on an event its own firings cause ("whenever you hear the bell, ring it")
  would feed itself for ever: after ``MAX_CHAIN`` firings in a row, each on an event that happened
  during the firing before, it lets that event go, says so once, and waits for one it did not cause.

A waiting trigger that looked and did not fire looks again only once the knowledge base's version
has moved (a change to anything, an event: ``world.kb``), unless its condition read a volatile
relation: looking again at an unchanged world would decide the same, so an idle trigger costs
next to nothing per tick, however many things the world holds.
"""

from __future__ import annotations

from collections.abc import Iterator

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.frames import Anaphora, Assertion, Frame, Not, Ref, Task, map_frames
from lingua_bt.trees.conditions import Watch, condition_notation
from lingua_bt.trees.naming import (
    arg_text,
    condition_words,
    step_words,
    subtree_notation,
    task_words,
)
from lingua_bt.trees.rules import ANY_TASK, Rule, pinned
from lingua_bt.trees.runtime import FollowsRunningChild, Observer, UsesRuntime, bind
from lingua_bt.world.grounding import ground

RUNNING = Status.RUNNING  # looked up once: on the tick path every lookup of a member counts
NO_REFERENT = ""  # the key of a condition that holds of nothing in particular ("the bell rang")
MAX_CHAIN = 5  # firings in a row set off by the firing before: a trigger feeding itself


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

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.set_child(None)


class Trigger(Observer, DynamicComposite):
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
        self.fired_for: set[str] = set()  # state referents fired on that are still true
        self.cursor: int | None = None  # the events up to this number are seen
        self.firing_since: int | None = None  # the event number when the current firing began
        self.fired_on: str | None = None
        self.active = False  # fired, or ran its body, on the last tick (the robot was not quiet)
        self.watch = Watch(condition)
        self.idle_at: int | None = None  # the kb version it last looked at without firing
        self.span: tuple[int, int] | None = None  # the events during the last finished firing
        self.fired_at_event = 0  # the event cursor when the current firing began
        self.chain = 0  # firings in a row on an event that the firing before caused

    @property
    def waiting(self) -> bool:
        return not self.children

    def looked_already(self) -> bool:
        """Waiting, and it has looked at the world as it is now without firing: a tick would do
        nothing but yield it (the Lingua root does not tick it)."""
        rt = self.runtime
        return (
            not self.children
            and self.status is RUNNING
            and rt is not None
            and self.idle_at == rt.kb.version
        )

    def notation(self) -> str:
        from lingua_bt.trees.render import notation  # render knows every node type

        body = notation(self.children[0]) if self.children else _frame_notation(self.body)
        return f"{self.kind}({condition_notation(self.condition)}, {body})"

    def setup(self, **kwargs: object) -> None:
        super().setup(**kwargs)
        self.idle_at = None  # perhaps another world now: look at it
        if self.cursor is None and self.runtime is not None:
            self.cursor = self.runtime.kb.events.cursor  # events count from when it was given

    def observing_since(self, child: py_trees.behaviour.Behaviour) -> int | None:
        return self.firing_since

    def initialise(self) -> None:
        self.set_child(None)
        self.idle_at = None

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status is not RUNNING:
            self.initialise()
        self.active = False
        if not self.children:
            rt = self.runtime
            if rt is not None and self.idle_at == rt.kb.version:
                yield self  # it has looked at this world already: still RUNNING, waiting
                return
            if not self.look():
                self.stop(Status.FAILURE)
                yield self
                return
        if self.children:
            self.active = True
            child = self.children[0]
            yield from child.tick()
            status = child.status
            if status == Status.FAILURE:
                self.feedback_message = child.feedback_message
                if self.fired_on:
                    self.given_up.add(self.fired_on)
            if status != Status.RUNNING:
                if not self.persistent:
                    self.stop(status)
                    self.status = status
                    yield self
                    return
                self.span = (self.fired_at_event, self.rt.kb.events.cursor)
                report = self.rt.hooks.get("outcome")
                if report is not None:
                    report(child, status)  # the session acknowledges each firing
                elif status == Status.FAILURE and self.feedback_message:
                    self.rt.say(self.feedback_message)  # nobody above reports for us
                self.set_child(None)
        self.status = Status.RUNNING
        yield self

    def look(self) -> bool:
        """Test the condition and fire if it says so; False when it can never be tested."""
        kb = self.rt.kb
        version = kb.version
        if self.idle_at == version:
            return True  # nothing changed since it looked and did not fire
        self.idle_at = None
        if self.cursor is None:
            self.cursor = kb.events.cursor
        seen, latest = self.cursor, kb.events.cursor
        outcome = self.watch.outcome(kb, seen)
        if not outcome.testable:
            self.feedback_message = outcome.why
            return False
        if outcome.holds and outcome.events:
            event, referent = outcome.events[0]
            self.cursor = event.seq  # the next look sees the events after this one
            self.fired_for.add(referent)  # an arrival: being there after it is the same firing
            if self.feeds_itself(event.seq):
                self.cursor = latest  # what its own firings caused is let go
                self.rt.say(messages.feeds_itself(self.words(), MAX_CHAIN))
                return True
            self.fire(referent, seen)
            return True
        self.cursor = latest
        true_of = set(outcome.referents or (NO_REFERENT,)) if outcome.holds else set()
        self.fired_for &= true_of  # what stopped being true may fire again
        fresh = [
            r
            for r in (outcome.referents or (NO_REFERENT,))
            if r in true_of and r not in self.fired_for and r not in self.given_up
        ]
        if fresh:
            self.fired_for.add(fresh[0])
            self.fire(fresh[0], seen)
        elif self.watch.stable:
            self.idle_at = version
        return True

    def feeds_itself(self, seq: int) -> bool:
        """Count a firing on event ``seq``: True when it would be one too many in a chain of
        firings each set off by the one before (the chain is then broken)."""
        span = self.span if self.persistent else None
        self.chain = self.chain + 1 if span and span[0] < seq <= span[1] else 0
        if self.chain < MAX_CHAIN:
            return False
        self.chain, self.span = 0, None
        return True

    def words(self) -> str:
        """The trigger as the person said it: "whenever you hear the bell, ring it"."""
        return f"{self.kind.lower()} {condition_words(self.condition)}, {step_words(self.body)}"

    def abandon(self) -> None:
        """Stop the firing under way (it ran too long) and never fire on its referent again."""
        if self.fired_on:
            self.given_up.add(self.fired_on)
        self.set_child(None)
        self.idle_at = None

    def fire(self, referent: str, since: int) -> None:
        self.fired_at_event = self.rt.kb.events.cursor
        self.fired_on = referent or None
        self.firing_since = since
        self.idle_at = None
        self.set_child(compile_bound(self.body, self.condition, self.fired_on))


def compile_bound(
    body: Frame, condition: Frame, referent: str | None
) -> py_trees.behaviour.Behaviour:
    """Compile a body with the condition's description bound to what made it true."""
    from lingua_bt.trees.compiler import compile_frame

    described = condition_object(condition)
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


def condition_object(condition: Frame) -> Frame | None:
    """What a trigger's condition is about: the frame its referent stands for in the body."""
    match condition:
        case Not(child=child):
            return condition_object(child)
        case Task(args=args) if args:
            return args[-1]
        case Assertion(event=True, property={"object": Frame() as place}):
            return place  # an arrival ("whenever you reach a place"): the place
        case Assertion(subject=subject):
            return subject
        case _:
            return None


def _frame_notation(frame: Frame) -> str:
    from lingua_bt.trees.compiler import compile_frame
    from lingua_bt.trees.render import notation

    return notation(compile_frame(frame))


class Prohibit(UsesRuntime, py_trees.behaviour.Behaviour):
    """``do not A``: remembers that A is forbidden (Subtrees refuse it) and succeeds."""

    rerunnable = True

    def __init__(self, task: Task) -> None:
        super().__init__(name=f"Not({subtree_notation(task)})")
        self.task = task

    def notation(self) -> str:
        return self.name

    def update(self) -> Status:
        kb = self.rt.kb
        args = tuple(pinned(a, kb) for a in self.task.args)
        label = self.task.name
        if not self.rt.methods.arities(label) and args:
            label = ANY_TASK  # no task of that name: "do not touch X" leaves X alone altogether
        words = task_words(self.task)
        self.rt.prohibited[Rule(label, args)] = words
        self.rt.say(messages.dropped(words))
        return Status.SUCCESS


class Tell(UsesRuntime, py_trees.behaviour.Behaviour):
    """``the block is red`` said as a fact: the robot believes it from now on."""

    rerunnable = True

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
