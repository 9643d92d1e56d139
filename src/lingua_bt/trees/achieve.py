"""Achieve: the node that makes a goal formula true, the way a request asks.

The goal's disjunctive normal form lists the ways to satisfy it (branches, in the order they were
said: "a coffee, or perhaps a cake"). ``Achieve`` is a memory Selector over::

    Goal(branch 1) ... Goal(branch n)                 one already true: nothing to do
    Sequence(Resolution(branch 1), Goal(branch 1))    else plan for a branch, run the plan,
    ...                                               check it holds; on failure the next branch
    Sequence(Resolution(branch n), Goal(branch n))

``Goal`` is a ``Holds`` leaf of the branch's literals (a negated literal is a constraint the end
state keeps: "don't hang around the bar"). The plans are made over the primitives only: they model
every change (where the robot ends up), which a composite's declared effects need not. Each plan
step is an ordinary Subtree, so its own preconditions are checked (and repaired) when it runs.

When it starts, the branches are tried in order of how many of their literals are unmet, fewest
first, in the order said among equals ("if the curtains are closed or the AC is on, bring me a
milk" with the AC on: only the milk is fetched). A branch gets ``ATTEMPTS`` plans: a model is
never the world (driving to the yoghurt, which is on the bar, leaves the robot near the bar too,
which the model of driving cannot say), so when a plan has run and the branch still does not
hold, the robot plans again from where it is.
"""

from __future__ import annotations

from collections.abc import Sequence

import py_trees
from py_trees.common import Status

from lingua_bt import messages
from lingua_bt.goals.formula import Formula, branch_conditions, dnf_branches
from lingua_bt.memory.method import Condition
from lingua_bt.trees.conditions import Holds, atoms_hold
from lingua_bt.trees.failure import failure_reason
from lingua_bt.trees.resolution import Resolution, goal_words
from lingua_bt.trees.runtime import UsesRuntime
from lingua_bt.world.kb import KnowledgeBase

ATTEMPTS = 2


def _announce(kb: KnowledgeBase, atoms: Sequence[Condition], steps: list[str]) -> str:
    """ "To get the coffee onto table 2, I'll ...": what is still to change, and how."""
    return messages.will_achieve(goal_words(kb, atoms_hold(kb, atoms) or atoms), steps)


class Achieve(UsesRuntime, py_trees.composites.Selector):
    """Make a goal true by one of its branches (see the module docstring)."""

    def __init__(self, goal: Formula) -> None:
        self.goal = goal
        branches = [branch_conditions(b) for b in dnf_branches(goal)]
        holds = [Holds("goal", b) for b in branches]
        work = [
            py_trees.composites.Sequence(
                "Sequence",
                memory=True,
                children=[
                    Resolution(b, primitives_only=True, announce=_announce),
                    Holds("goal", b),
                ],
            )
            for b in branches
            for _ in range(ATTEMPTS)
        ]
        super().__init__(name=f'Achieve("{goal}")', memory=True, children=[*holds, *work])
        self.branches = branches
        self.work = work
        self.held: list[Condition] | None = None  # the literals of the branch that holds
        self.already = False  # it held before anything was done

    def initialise(self) -> None:
        """Order the work by how far each branch is from holding (see the module docstring)."""
        super().initialise()
        if self.runtime is None:
            return
        kb = self.rt.kb
        unmet = [len(atoms_hold(kb, b)) for b in self.branches for _ in range(ATTEMPTS)]
        order = sorted(range(len(self.work)), key=lambda k: unmet[k])
        self.children[len(self.branches) :] = [self.work[k] for k in order]

    def notation(self) -> str:
        return f'Achieve("{self.goal}")'

    def terminate(self, new_status: Status) -> None:
        already = self.current_child in self.children[: len(self.branches)]
        if new_status == Status.SUCCESS and self.current_child is not None:
            # the Goal leaf of the branch that holds (the one that already did, or was made to)
            made = self.current_child if already else self.current_child.children[-1]
            self.held = list(made.atoms) if isinstance(made, Holds) else []
            self.already = already
        if new_status == Status.FAILURE and self.runtime is not None:
            # what was asked, and why the last way tried did not work
            why = next(
                (r for c in reversed(self.children) if (r := failure_reason(c))), "no way worked"
            )
            unmet = atoms_hold(self.rt.kb, self.branches[0]) or self.branches[0]
            self.feedback_message = messages.cannot_achieve(
                goal_words(self.rt.kb, unmet), messages.step_failed_in_plan(why)
            )
        super().terminate(new_status)
