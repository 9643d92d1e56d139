"""Loops: until / while / n times / repeatedly, and for a duration (docs/semantics.md).

Every loop is ONE node around its body ("keep going to the office until you are at the office" is
one ``Until``, not an endless loop around an until loop: the compiler folds them). Its rules:

* ``A until C``: C is checked before each run of A; when it holds the loop ends with SUCCESS. An
  *event* in C ("until the bell rings", "until you reach the hallway") is watched on every tick
  from the moment the loop starts and ends the loop as soon as it happens, halting A mid-run.
* ``while C A``: C is checked before each run; the loop ends with SUCCESS when it no longer holds.
  The thing that made C true is what the body's description or pronoun means on that run ("while
  you see a red block put it in the bin": each run, one red block in view).
* ``A n times`` (twice, three times): n runs. An indefinite description in A ("a block") means a
  different thing on each run; when none is left the loop fails and says so.
* ``repeatedly A`` / ``keep A-ing`` / ``A forever``: runs until stopped (once while a lesson is
  tried).
* ``A n times`` where A itself never ends (a method taught as "repeatedly drive to ..."): n runs of
  that endless loop's body, its *laps* ("patrol twice" drives the round twice), since n runs of a
  thing that never ends could never be counted.
* ``A for 30 minutes``: runs A again and again and stops it, mid-run, when the time is up.

The calls in a loop's body always do their work (``Subtree.redo``): told to ring the bell twice, the
robot rings it twice, although after the first ring its effect holds. A run that fails fails the
loop. At most one run ends per tick, so a body that succeeds at once cannot spin inside a tick.
"""

from __future__ import annotations

from collections.abc import Iterator

import py_trees
from py_trees.common import Status

from lingua_bt.frames import Frame
from lingua_bt.memory.method import Condition
from lingua_bt.trees.conditions import Outcome, Watch, condition_notation
from lingua_bt.trees.control import Trigger, compile_bound
from lingua_bt.trees.runtime import Observer, UsesRuntime, bind
from lingua_bt.trees.subtree import Subtree

Behaviour = py_trees.behaviour.Behaviour


def calls(node: Behaviour) -> Iterator[Subtree]:
    """The calls a tree makes itself (not the steps inside their methods)."""
    for child in node.children:
        if isinstance(child, Subtree):
            yield child
        else:
            yield from calls(child)


def _redo(body: Behaviour) -> Behaviour:
    if isinstance(body, Subtree):
        body.redo = True
    for call in calls(body):
        call.redo = True
    return body


class Repeating(Observer, UsesRuntime, py_trees.decorators.Decorator):
    """Runs its body again and again until ``verdict`` says to stop; a failed run fails it."""

    def __init__(self, name: str, child: Behaviour) -> None:
        super().__init__(name=name, child=_redo(child))
        self.runs = 0  # runs that ended with SUCCESS
        self.since = 0  # the event number when the loop started
        self.earlier: list[Condition] = []  # effects achieved by bodies since replaced

    def verdict(self, between_runs: bool) -> Status | None:
        """SUCCESS or FAILURE to end the loop now (with ``feedback_message`` set), else None."""
        raise NotImplementedError

    def before_run(self) -> None:
        """Called before each run of the body."""

    def after_run(self) -> None:
        """Called after each successful run of the body."""

    def initialise(self) -> None:
        self.runs = 0
        self.since = self.rt.kb.events.cursor
        self.feedback_message = ""

    def observing_since(self, child: Behaviour) -> int | None:
        return self.since

    def set_body(self, body: Behaviour) -> None:
        """Replace the body between runs (a while loop binds it afresh), keeping what the old
        one achieved."""
        old = self.decorated
        self.earlier.extend(a for c in [old, *calls(old)] for a in getattr(c, "achieved", ()))
        body = _redo(body)
        body.parent = self
        self.decorated = body
        self.children = [body]
        bind(body, self.runtime)

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        between_runs = self.decorated.status != Status.RUNNING
        verdict = self.verdict(between_runs)
        if verdict is not None:
            self.stop(verdict)  # halts a run under way
            self.status = verdict
            yield self
            return
        if between_runs:
            self.before_run()
        yield from self.decorated.tick()
        if self.decorated.status == Status.FAILURE:
            self.feedback_message = self.decorated.feedback_message
            self.stop(Status.FAILURE)
            self.status = Status.FAILURE
        else:
            if self.decorated.status == Status.SUCCESS:
                self.runs += 1
                self.after_run()
            self.status = Status.RUNNING
        yield self

    def update(self) -> Status:  # pragma: no cover - tick() is overridden
        return self.status


class Loop(Repeating):
    """``A until C``, ``while C A``, ``A n times`` and ``repeatedly A``."""

    def __init__(
        self,
        child: Behaviour,
        kind: str,
        condition: Frame | None = None,
        times: int | None = None,
        body: Frame | None = None,
    ) -> None:
        super().__init__(kind.capitalize(), child)
        self.kind, self.condition, self.times = kind, condition, times
        self.body = body  # the body's frame, for a while loop to bind what its condition saw
        self.used: set[str] = set()  # what earlier runs' indefinite descriptions picked
        self.looked = 0  # the event number of the last check (a while loop's events)
        self.referent: str | None = None
        self.laps: Loop | None = None  # the endless loop in the body whose runs this one counts
        self.watch = Watch(condition) if condition is not None else None
        # a while loop replaces its body between runs: it is built again rather than rerun
        self.rerunnable = kind != "while"

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        body = notation(self.decorated)
        if self.kind == "repeat":
            return f'Repeat("{self.times or "forever"}", {body})'
        assert self.condition is not None
        return f"{self.kind.capitalize()}({condition_notation(self.condition)}, {body})"

    def initialise(self) -> None:
        super().initialise()
        self.used.clear()
        self.looked = self.since
        self.referent = None
        self.laps = None

    def verdict(self, between_runs: bool) -> Status | None:
        if self.kind == "repeat":
            limit = 1 if self.times is None and self.rt.training else self.times
            if limit is not None and not between_runs and self.runs == 0 and self.laps is None:
                self.laps = endless_within(self.decorated, self.rt.training)
            if self.laps is not None and limit is not None:
                return self.laps_done(self.laps, limit)
            done = between_runs and limit is not None and self.runs >= limit
            return Status.SUCCESS if done else None
        assert self.watch is not None
        if self.kind == "until":
            outcome = self.watch.outcome(self.rt.kb, self.since)
            if not outcome.testable:
                return self.untestable(outcome)
            ends = outcome.holds and (between_runs or bool(outcome.events))
            return Status.SUCCESS if ends else None
        if not between_runs:
            return None
        outcome = self.watch.outcome(self.rt.kb, self.looked)
        self.looked = self.rt.kb.events.cursor
        if not outcome.testable:
            return self.untestable(outcome)
        if not outcome.holds:
            return Status.SUCCESS
        self.referent = outcome.referents[0] if outcome.referents else None
        return None

    def laps_done(self, laps: Loop, limit: int) -> Status | None:
        """SUCCESS once the endless loop inside has run ``limit`` laps (what they achieved is
        kept, as the run they were part of is halted), else None."""
        if laps.runs < limit:
            return None
        self.earlier.extend(laps.earlier)
        self.earlier.extend(a for n in laps.iterate() for a in getattr(n, "achieved", ()))
        self.runs = laps.runs
        return Status.SUCCESS

    def untestable(self, outcome: Outcome) -> Status:
        self.feedback_message = outcome.why
        return Status.FAILURE

    def before_run(self) -> None:
        body, condition, referent = self.body, self.condition, self.referent
        if self.kind == "while" and body and condition and referent is not None:
            self.set_body(compile_bound(body, condition, referent))
        if self.kind == "repeat":
            for call in [self.decorated, *calls(self.decorated)]:
                if isinstance(call, Subtree):
                    call.avoid = frozenset(self.used)

    def after_run(self) -> None:
        for call in [self.decorated, *calls(self.decorated)]:
            if isinstance(call, Subtree):
                self.used.update(call.picked)


def endless_within(node: Behaviour, training: bool) -> Loop | None:
    """The endless loop running in ``node``'s current run with nothing between them to end it
    (another loop or a trigger would): a run of ``node`` then never ends by itself."""
    while True:
        running = [c for c in node.children if c.status == Status.RUNNING]
        if not running:
            return None
        node = running[0]
        if isinstance(node, Loop) and node.kind == "repeat" and node.times is None:
            return None if training else node
        if isinstance(node, (Repeating, Trigger)):
            return None  # it ends (or can be ended) on its own terms: a run of it is countable


class ForDuration(Repeating):
    """Run the body (again and again) for a span of the runtime's clock, then succeed; the run
    under way when the time is up is halted."""

    rerunnable = True

    def __init__(self, child: Behaviour, seconds: float) -> None:
        super().__init__(f"ForDuration({seconds:g}s)", child)
        self.seconds = seconds
        self.started = 0.0

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        return f'ForDuration("{self.seconds:g}", {notation(self.decorated)})'

    def initialise(self) -> None:
        super().initialise()
        self.started = self.rt.clock.now()

    def elapsed(self) -> float:
        return self.rt.clock.now() - self.started

    def verdict(self, between_runs: bool) -> Status | None:
        return Status.SUCCESS if time_is_up(self.elapsed(), self.seconds) else None


def time_is_up(elapsed: float, seconds: float) -> bool:
    """The clock adds float steps (a hundred 0.1 s steps are a hair under 10 s): a hair counts."""
    return elapsed >= seconds - 1e-9
