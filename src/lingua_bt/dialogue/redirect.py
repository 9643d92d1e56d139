"""Changing what the robot is doing without teaching it: "actually, put it in the box" /
"... instead" outside a lesson (do that, in place of the job under way, and say which job it
replaces). A waiting trigger is not "the job under way": a correction never silently drops one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import py_trees

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.dialogue import explain
from lingua_bt.trees.compiler import is_program
from lingua_bt.trees.control import Trigger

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
