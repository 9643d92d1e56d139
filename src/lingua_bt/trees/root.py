"""The Lingua root: where the dialogue hands new trees to the running robot.

A one-shot selector over *jobs*, newest first:

* a new job pre-empts older ones: while it is RUNNING the older ones are not ticked (they are
  paused, not cancelled, and resume when the newer work is done);
* a job that succeeds or fails is popped (its outcome goes to the ``on_finish`` callback, which the
  session uses to speak; a failed job keeps the reason ``trees.failure`` finds in its
  ``feedback_message``);
* triggers that are waiting for their condition do not hold older work up, and persistent ones
  ("whenever ...") stay for ever; one that has already looked at the world as it is now is not
  even ticked (``Trigger.looked_already``), so idle triggers cost next to nothing;
* an event condition in a job ("if the bell rang ...") counts the events since the job was given.

After each tick ``busy`` says whether anything happened: a job ran, ended, or a trigger fired. A
tick that is not busy, with every job a waiting trigger, means each trigger has looked at the world
as it is and found nothing to do: the robot is *quiet* (what the script runner waits for).
``streak`` counts, per job, the ticks it has been busy in a row (a waiting trigger's count restarts
at each firing), for the session's tick budget.

It is a normal py_trees composite, so it can be embedded as one node in a user's larger tree. Jobs
are only added or removed between ticks (``push``/``cancel_all``), never while the tree is ticking.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Callable, Iterator

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.runtime import Observer, Runtime, UsesRuntime, bind

RUNNING = Status.RUNNING  # looked up once: on the tick path every lookup of a member counts
FinishCallback = Callable[[py_trees.behaviour.Behaviour, Status], None]
CrashCallback = Callable[[py_trees.behaviour.Behaviour, Exception], None]
log = logging.getLogger(__name__)


class LinguaRoot(Observer, UsesRuntime, py_trees.composites.Composite):
    def __init__(
        self,
        name: str = "Lingua",
        on_finish: FinishCallback | None = None,
        on_crash: CrashCallback | None = None,
    ) -> None:
        super().__init__(name=name)
        self.on_finish = on_finish
        self.on_crash = on_crash  # told of a job that raised (after it is logged)
        self.busy = False  # did anything happen on the last tick?
        self.since: dict[py_trees.behaviour.Behaviour, int] = {}  # job -> event number at push
        self.streak: dict[py_trees.behaviour.Behaviour, int] = {}  # job -> busy ticks in a row

    def push(self, job: py_trees.behaviour.Behaviour, runtime: Runtime | None = None) -> None:
        """Add a new job in front of all others (call between ticks)."""
        self.insert_child(job, 0)
        bind(job, runtime or self.runtime)
        rt = runtime or self.runtime
        self.since[job] = rt.kb.events.cursor if rt is not None else 0
        self.streak[job] = 0

    def observing_since(self, child: py_trees.behaviour.Behaviour) -> int | None:
        return self.since.get(child)

    def drop(self, job: py_trees.behaviour.Behaviour) -> None:
        """Stop one job and remove it (between ticks)."""
        if job.status == Status.RUNNING:
            job.stop(Status.INVALID)
        self.remove_child(job)
        self.since.pop(job, None)
        self.streak.pop(job, None)

    def cancel_all(self) -> int:
        """Stop and drop every job; returns how many there were."""
        jobs = list(self.children)
        for job in jobs:
            if job.status == Status.RUNNING:
                job.stop(Status.INVALID)
        self.remove_all_children()
        self.since.clear()
        self.streak.clear()
        return len(jobs)

    @property
    def idle(self) -> bool:
        """Nothing to do but wait for a trigger or for the person."""
        return all(getattr(j, "waiting", False) for j in self.children)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        self.busy = False
        streak = self.streak
        for job in list(self.children):
            if type(job) is Trigger and job.looked_already():
                continue  # waiting, and nothing has changed since it looked: nothing to do
            try:
                yield from job.tick()
            except Exception as err:  # a fault in one job fails that job, never the robot
                self._crashed(job, err)
                self.busy = True
                break
            if getattr(job, "active", False):
                self.busy = True  # a trigger fired or ran its body (it may be done already)
            if job.status is RUNNING:
                if getattr(job, "waiting", False):
                    if streak.get(job):
                        streak[job] = 0
                    continue  # a trigger still waiting: let older work go on
                self.streak[job] = self.streak.get(job, 0) + 1
                self.busy = True
                break
            if job.status == Status.FAILURE:
                job.feedback_message = failure_reason(job)  # kept when the job is popped
            self.remove_child(job)
            self.since.pop(job, None)
            self.streak.pop(job, None)
            if self.on_finish is not None:
                self.on_finish(job, job.status)
            self.busy = True
            break
        self.status = Status.RUNNING if self.children else Status.SUCCESS
        yield self

    def _crashed(self, job: py_trees.behaviour.Behaviour, err: Exception) -> None:
        """A job raised: log it with its traceback, stop it, and finish it as a FAILURE whose
        message the person is told."""
        log.error("job %s raised", job.name, exc_info=err)
        if self.on_crash is not None:
            self.on_crash(job, err)
        with contextlib.suppress(Exception):  # it may fail again while stopping: already failing
            job.stop(Status.INVALID)
        job.status = Status.FAILURE
        job.feedback_message = messages.job_crashed(f"{type(err).__name__}: {err}"[:200])
        self.remove_child(job)
        self.since.pop(job, None)
        self.streak.pop(job, None)
        if self.on_finish is not None:
            self.on_finish(job, Status.FAILURE)

    def tip(self) -> py_trees.behaviour.Behaviour | None:
        running = [
            c
            for c in self.children
            if c.status == Status.RUNNING and not getattr(c, "waiting", False)
        ]
        return running[0].tip() if running else self

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        return "Lingua(" + ", ".join(notation(c) for c in self.children) + ")"
