"""Base class of domain primitives: multi-tick, cancellable, clock-driven actions.

A subclass implements ``start`` (begin the work), ``step`` (advance it one tick and say whether it
is still RUNNING, or finished with SUCCESS or FAILURE; never block) and ``cancel`` (undo or halt an
interrupted action). Failures carry a sentence in ``feedback_message``.

A subclass whose ``start`` sets up everything a run needs (nothing left over from an earlier run
matters) says ``rerunnable = True``: a Subtree that starts again in an unchanged world then runs
the same action object again instead of building a new one (``trees.subtree``).
"""

from __future__ import annotations

from collections.abc import Sequence

import py_trees
from py_trees.common import Status

from lingua_bt.trees.runtime import UsesRuntime


class Action(UsesRuntime, py_trees.behaviour.Behaviour):
    """One primitive with its grounded arguments."""

    primitive = "action"
    rerunnable = False  # True when ``start`` sets up each run (see the module doc)

    def __init__(self, args: Sequence[str] = (), name: str | None = None) -> None:
        super().__init__(name=name or f"{self.primitive}({', '.join(args)})")
        self.args = tuple(args)

    def initialise(self) -> None:
        self.feedback_message = ""
        self.start()

    def update(self) -> Status:
        return self.step()

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            self.cancel()

    def fail(self, why: str) -> Status:
        self.feedback_message = why
        return Status.FAILURE

    def notation(self) -> str:
        return f'Action("{self.primitive}"' + "".join(f', "{a}"' for a in self.args) + ")"

    # --- to implement -------------------------------------------------------------------
    def start(self) -> None:
        """Begin the work (called once per run)."""

    def step(self) -> Status:
        raise NotImplementedError

    def cancel(self) -> None:
        """Halt interrupted work."""
