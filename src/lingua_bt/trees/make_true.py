"""MakeTrue: "make sure P" / "ensure P", checked, and planned true when it does not hold.

The goal is what P says of the things its descriptions name *now* ("ensure every pillow is on the
loveseat": each one of them put there), derived as a request's goal is (``goals.derive``), then
reached by an ``Achieve`` (``trees/achieve.py``). A P that names no goal (a thing it cannot find)
is said, and the node fails. ``Achieve`` (and with it the planner) is loaded only when a goal is to
be planned, so compiling and parsing stay light (``lingua bench coldstart``).
"""

from __future__ import annotations

from collections.abc import Iterator

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.goals.derive import Deriver, GoalError
from lingua_bt.trees.conditions import Check, condition_notation
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.runtime import UsesRuntime, bind


class MakeTrue(UsesRuntime, py_trees.composites.Composite):
    """ "make sure P" (see the module docstring)."""

    rerunnable = True

    def __init__(self, assertion: f.Assertion) -> None:
        super().__init__(name=f"MakeTrue({condition_notation(assertion)})")
        self.assertion = assertion
        self.check = Check(assertion)
        self.problem = ""

    def notation(self) -> str:
        # the paper's notation writes a goal assertion as the assertion ("make sure C": Assert C);
        # the node's name (the viewer, renderings) and the frame's ``goal`` say it is made true
        return condition_notation(self.assertion)

    def rerun(self) -> None:
        self.problem = ""

    def initialise(self) -> None:
        self.remove_all_children()
        self.problem, self.feedback_message = "", ""
        self.check.setup(runtime=self.runtime)
        self.check.status = Status.INVALID
        if self.check.update() == Status.SUCCESS:
            self.rt.say(messages.already_achieved())  # nothing to plan
            return
        try:
            goal = Deriver(self.rt.methods, self.rt.kb).condition(self.assertion)
        except GoalError as why:
            self.problem = why.message
            return
        if goal is None:
            self.problem = self.check.feedback_message or messages.could_not_do()
            return
        from lingua_bt.trees.achieve import (
            Achieve,  # the planner, only when there is a plan to make
        )

        achieve = Achieve(goal)
        self.add_child(achieve)
        bind(achieve, self.runtime)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status is not Status.RUNNING:
            self.initialise()
        if self.problem or not self.children:
            self.feedback_message = self.problem
            self.stop(Status.FAILURE if self.problem else Status.SUCCESS)
            yield self
            return
        child = self.children[0]
        yield from child.tick()
        if child.status is Status.FAILURE:
            self.feedback_message = failure_reason(child)
        if child.status is not Status.RUNNING:
            self.stop(child.status)
        self.status = child.status
        yield self
