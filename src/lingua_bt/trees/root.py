"""The Lingua root: where the dialogue hands new trees to the running robot.

A one-shot selector over *jobs*, newest first:

* a new job pre-empts older ones: while it is RUNNING the older ones are not ticked (they are
  paused, not cancelled, and resume when the newer work is done);
* a job that succeeds or fails is popped (its outcome goes to the ``on_finish`` callback, which the
  session uses to speak; a failed job keeps the reason ``trees.failure`` finds in its
  ``feedback_message``);
* triggers that are waiting for their condition do not hold older work up, and persistent ones
  ("whenever ...") stay for ever.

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
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.runtime import Runtime, UsesRuntime, bind

FinishCallback = Callable[[py_trees.behaviour.Behaviour, Status], None]
CrashCallback = Callable[[py_trees.behaviour.Behaviour, Exception], None]
log = logging.getLogger(__name__)


class LinguaRoot(UsesRuntime, py_trees.composites.Composite):
    def __init__(
        self,
        name: str = "Lingua",
        on_finish: FinishCallback | None = None,
        on_crash: CrashCallback | None = None,
    ) -> None:
        super().__init__(name=name)
        self.on_finish = on_finish
        self.on_crash = on_crash  # told of a job that raised (after it is logged)
        self.busy = False  # did a job (not a waiting trigger) run on the last tick?

    def push(self, job: py_trees.behaviour.Behaviour, runtime: Runtime | None = None) -> None:
        """Add a new job in front of all others (call between ticks)."""
        self.insert_child(job, 0)
        bind(job, runtime or self.runtime)

    def cancel_all(self) -> int:
        """Stop and drop every job; returns how many there were."""
        jobs = list(self.children)
        for job in jobs:
            if job.status == Status.RUNNING:
                job.stop(Status.INVALID)
        self.remove_all_children()
        return len(jobs)

    @property
    def idle(self) -> bool:
        """Nothing to do but wait for a trigger or for the person."""
        return all(getattr(j, "waiting", False) for j in self.children)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        self.busy = False
        for job in list(self.children):
            try:
                yield from job.tick()
            except Exception as err:  # a fault in one job fails that job, never the robot
                self._crashed(job, err)
                self.busy = True
                break
            if job.status == Status.RUNNING:
                if getattr(job, "waiting", False):
                    continue  # a trigger still waiting: let older work go on
                self.busy = True
                break
            if job.status == Status.FAILURE:
                job.feedback_message = failure_reason(job)  # kept when the job is popped
            self.remove_child(job)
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
