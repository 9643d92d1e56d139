"""Trace tests of the Lingua root: pre-emption, resumption, popping, persistent triggers."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from lingua_bt.frames import Assertion, ObjectFrame, Task
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.root import LinguaRoot


class Work(py_trees.behaviour.Behaviour):
    """RUNNING for ``ticks`` updates, then SUCCESS (or FAILURE); counts its progress."""

    def __init__(self, name: str, ticks: int, fail: bool = False) -> None:
        super().__init__(name=name)
        self.ticks, self.fail, self.progress, self.started = ticks, fail, 0, 0

    def initialise(self) -> None:
        self.started += 1

    def update(self) -> Status:
        self.progress += 1
        if self.progress < self.ticks:
            return Status.RUNNING
        if self.fail:
            self.feedback_message = f"{self.name} broke"
            return Status.FAILURE
        return Status.SUCCESS


def statuses(root: LinguaRoot) -> list[tuple[str, str]]:
    return [(c.name, c.status.name) for c in root.children]


def test_newest_job_pre_empts_and_older_resumes_where_it_was() -> None:
    finished: list[tuple[str, str]] = []
    root = LinguaRoot(on_finish=lambda job, status: finished.append((job.name, status.name)))
    a, b = Work("A", 4), Work("B", 2)
    root.push(a)
    root.tick_once()
    root.tick_once()
    assert statuses(root) == [("A", "RUNNING")] and a.progress == 2

    root.push(b)  # between ticks, newest first
    root.tick_once()
    assert statuses(root) == [("B", "RUNNING"), ("A", "RUNNING")]
    assert a.progress == 2  # paused, not ticked
    root.tick_once()
    assert finished == [("B", "SUCCESS")]  # popped
    assert statuses(root) == [("A", "RUNNING")]

    root.tick_once()
    root.tick_once()
    assert a.progress == 4 and a.started == 1  # resumed, never restarted
    assert finished == [("B", "SUCCESS"), ("A", "SUCCESS")]
    assert root.children == [] and root.status == Status.SUCCESS and root.idle


def test_failed_jobs_are_popped_and_reported() -> None:
    finished: list[tuple[str, str]] = []
    root = LinguaRoot(on_finish=lambda job, status: finished.append((job.name, status.name)))
    root.push(Work("A", 1, fail=True))
    root.tick_once()
    assert finished == [("A", "FAILURE")] and root.children == []


def test_waiting_trigger_stays_and_does_not_block_older_work(rig) -> None:  # type: ignore[no-untyped-def]
    block = ObjectFrame("block", determiner="a", text="a block")
    trigger = Trigger(
        Assertion(block, {"adjective": "red"}),
        Task("pick_up", "pick", "up", (block,)),
        persistent=True,
    )
    work = Work("A", 3)
    rig.root.push(work)
    rig.root.push(trigger)
    rig.tick(3)
    assert work.progress == 3 and rig.finished == [("A", "SUCCESS")]
    assert rig.root.children == [trigger] and trigger.waiting and rig.root.idle


def test_root_embeds_in_a_larger_tree() -> None:
    root = LinguaRoot()
    root.push(Work("A", 2))
    outer = py_trees.composites.Sequence(
        "Mine", memory=True, children=[py_trees.behaviours.Success("Ready"), root]
    )
    tree = py_trees.trees.BehaviourTree(outer)
    tree.tick()
    assert outer.status == Status.RUNNING
    tree.tick()
    assert outer.status == Status.SUCCESS
