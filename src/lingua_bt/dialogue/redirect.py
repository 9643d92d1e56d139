"""Changing what the robot is doing without teaching it.

- "actually, put it in the box" / "... instead" outside a lesson: do that, in place of the job
  under way, and say which job it replaces. A waiting trigger is not "the job under way": a
  correction never silently drops one.
- "stop / quit / cease V-ing ...": cancel the jobs and triggers doing that task (the parser
  reads it as a Cancel frame naming the task), say which, or say that none is.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import py_trees

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.dialogue import explain
from lingua_bt.dialogue.explain import gerund_phrase
from lingua_bt.trees.compiler import is_program
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.loops import calls
from lingua_bt.trees.subtree import Subtree

if TYPE_CHECKING:
    from lingua_bt.dialogue.session import Session


def current_job(session: Session) -> py_trees.behaviour.Behaviour | None:
    """The newest job that is neither done nor a trigger (a question pending in it counts)."""
    jobs = [j for j in session.root.children if not isinstance(j, Trigger)]
    return jobs[0] if jobs else None  # the root keeps the newest job first


def instead(correction: f.Correction, session: Session) -> bool:
    """Carry out a correction's instruction in place of the current job; False when it carries
    none (the caller says there is nothing to correct)."""
    step = correction.step
    if step is None or not is_program(step):
        return False
    job = current_job(session)
    if job is not None:
        session.say(messages.instead_of(explain.activity(job)))
        session.root.drop(job)
    session.respond(step)
    return True


def stop_doing(frame: f.Cancel, session: Session) -> bool:
    """Cancel every job doing the task a "stop V-ing ..." request names; False when the frame
    names no single task (the caller cancels everything)."""
    if frame.task is None:
        return False
    # "stop putting blocks in the bin twice": the task named, whatever says how often
    task = next((t for t in f.walk(frame.task) if isinstance(t, f.Task)), None)
    if task is None:
        return False
    jobs = [j for j in session.root.children if any(_same(task, t) for t in _tasks(j))]
    said = (task.text or "").split()
    # the person's own gerund ("stop locking the brakes") is said back as it was said
    doing = task.text if said and said[0] != task.verb else gerund_phrase(task.text or task.verb)
    if not jobs:
        session.say(messages.not_doing(doing))
        return True
    for job in jobs:
        session.root.drop(job)
    session.say(messages.stopped_what([doing]))
    return True


def _same(named: f.Task, done: f.Task) -> bool:
    """Is ``done`` the task ``named``? The same task, and, where both say what kind of thing an
    argument is, the same kind ("putting blocks in the bin" is not putting them in the box)."""
    if named.name != done.name:
        return False
    return all(
        a.noun == b.noun
        for a, b in zip(named.args, done.args, strict=False)
        if isinstance(a, f.ObjectFrame) and isinstance(b, f.ObjectFrame)
    )


def _tasks(job: py_trees.behaviour.Behaviour) -> list[f.Task]:
    """The tasks a job calls itself (a trigger: the tasks its body names)."""
    if isinstance(job, Trigger):
        return [n for n in f.walk(job.body) if isinstance(n, f.Task)]
    made = [job] if isinstance(job, Subtree) else list(calls(job))
    return [c.task for c in made if isinstance(c.task, f.Task)]
