"""Subtrees that restart without rebuilding: the same tree in the same situation, a kept tree for
the same binding, and everything decided afresh whenever anything it read has changed."""

from __future__ import annotations

import uuid
from collections.abc import Iterator

import py_trees
import pytest
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.memory.method import Method
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.loops import Loop
from lingua_bt.trees.rules import Rule
from lingua_bt.trees.runtime import fresh_run, rerunnable
from lingua_bt.trees.subtree import Subtree
from lingua_bt.world.kb import Thing


def the(noun: str, *adjectives: str) -> f.ObjectFrame:
    return f.ObjectFrame(noun, adjectives, "the", text=" ".join(["the", *adjectives, noun]))


def see(*adjectives: str) -> f.Task:
    return f.Task("see", "see", None, (the("block", *adjectives),))


@pytest.fixture
def built(monkeypatch: pytest.MonkeyPatch) -> Iterator[list[int]]:
    """Counts the py_trees nodes built (each draws one uuid4 in ``Behaviour.__init__``)."""
    count = [0]
    real = uuid.uuid4

    def counting() -> uuid.UUID:
        count[0] += 1
        return real()

    monkeypatch.setattr(uuid, "uuid4", counting)
    yield count


def looping(rig, body: f.Task) -> tuple[Loop, Subtree]:  # type: ignore[no-untyped-def]
    loop = compile_frame(f.Repeat(None, body))
    assert isinstance(loop, Loop) and isinstance(loop.decorated, Subtree)
    rig.root.push(loop)
    return loop, loop.decorated


def spawn(rig, colour: str) -> None:  # type: ignore[no-untyped-def]
    rig.domain.directive(f"@spawn block color={colour} on=table")


def test_a_restart_in_an_unchanged_world_builds_nothing(rig, built) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    _, call = looping(rig, see("red"))
    rig.tick(2)
    child = call.last.child if call.last else None
    assert child is not None and child.args == ("block_1",)
    before = built[0]
    rig.tick(20)  # twenty runs of the body, one per tick
    assert built[0] == before
    assert call.started == 22 and call.last is not None and call.last.child is child


def test_a_restart_after_a_change_grounds_again(rig, built) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    spawn(rig, "blue")
    _, call = looping(rig, see("red"))
    rig.tick(2)
    assert call.last is not None
    first = call.last.child
    kb = rig.domain.kb
    kb["block_1"].attributes["color"] = "blue"
    kb["block_2"].attributes["color"] = "red"
    rig.tick(1)
    assert call.last.child.args == ("block_2",)  # the red block is the other one now
    kb["block_1"].attributes["color"] = "red"
    kb["block_2"].attributes["color"] = "blue"
    before = built[0]
    rig.tick(1)
    assert call.last.child is first and built[0] == before  # that binding's tree, kept


def test_a_tree_is_kept_for_its_binding_while_other_things_change(rig, built) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    _, call = looping(rig, see("red"))
    rig.tick(2)
    assert call.last is not None
    child, kb = call.last.child, rig.domain.kb
    before = built[0]
    for n in range(5):
        kb["bin"].attributes["dusty"] = n  # the world changes, but not what the call is about
        rig.tick(1)
        assert call.last.child is child
    assert built[0] == before


def test_a_method_taught_between_runs_is_used(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    _, call = looping(rig, f.Task("stop", "stop"))
    rig.tick(2)
    assert call.method is not None and call.method.primitive == "stop"
    rig.runtime.methods.add(Method("stop", body=see("red")))
    rig.tick(1)
    assert call.method is not None and call.method.body is not None
    assert call.last is not None and call.last.child.name.startswith('Subtree("see"')


def test_a_prohibition_given_between_runs_is_kept(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    loop, _ = looping(rig, see("red"))
    rig.tick(2)
    rig.runtime.prohibited[Rule("see", (f.Ref(("block_1",), "block"),))] = "see the red block"
    rig.tick(1)
    assert loop.status == Status.FAILURE
    assert "You told me not to see the red block" in loop.feedback_message


def test_what_read_a_volatile_relation_is_decided_again(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    spawn(rig, "red")
    kb, clock = rig.domain.kb, rig.domain.clock
    kb.register_relation("lit", lambda kb, a, b: (a == "block_1") != (clock.now() > 1.0))
    loop, call = looping(rig, see("lit"))
    rig.tick(2)
    assert call.last is None  # "the lit block" asked a relation the version does not cover
    assert loop.runs == 2 and call.picked == () and call.effects == []
    [entry] = call.trees.values()  # (method, hook, tree)
    assert entry[-1].args == ("block_1",)
    version = kb.version
    while clock.now() <= 1.0:  # time passes, nothing in the world changes: block_2 is lit now
        rig.tick(1)
    rig.tick(1)
    assert kb.version == version and call.last is None
    assert sorted(t[-1].args for t in call.trees.values()) == [("block_1",), ("block_2",)]
    assert loop.status == Status.RUNNING


def test_a_rerun_starts_clean(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    spawn(rig, "blue")
    both = f.Sequence((see("red"), see("blue")))
    rig.runtime.methods.add(Method("check", body=both))
    loop, call = looping(rig, f.Task("check", "check"))
    rig.tick(3)
    assert call.last is not None
    tree = call.last.child
    inner = [n for n in tree.iterate() if isinstance(n, Subtree)]
    assert [len(s.achieved) for s in inner] == [0, 0]  # primitives here have no effects
    assert all(s.started == 1 for s in inner)  # each inner call counts one start per run
    rig.domain.kb.remove("block_2")  # the blue block is taken away
    rig.tick(1)
    assert loop.status == Status.FAILURE
    assert "blue block" in loop.feedback_message


def test_reset_leaves_a_tree_as_built_and_cancels_nothing(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    tree = compile_frame(f.Sequence((see("red"), f.Task("stop", "stop"))))
    rig.root.push(tree)
    rig.tick(3)
    assert tree.status == Status.SUCCESS
    cancelled: list[str] = []
    for node in tree.iterate():
        if hasattr(node, "cancel"):
            node.cancel = lambda n=node: cancelled.append(n.name)  # type: ignore[method-assign]
    fresh_run(tree)
    assert all(n.status == Status.INVALID and not n.feedback_message for n in tree.iterate())
    assert cancelled == []


def test_only_trees_whose_every_node_can_run_again_are_kept() -> None:
    block = the("block")
    assert rerunnable(compile_frame(f.Sequence((see(), f.Repeat(3, see())))))
    assert rerunnable(compile_frame(f.If(f.Assertion(block, {"adjective": "red"}), see())))
    assert not rerunnable(compile_frame(f.When(f.Assertion(block, {"adjective": "red"}), see())))
    assert not rerunnable(compile_frame(f.While(f.Assertion(block, {"adjective": "red"}), see())))
    assert not rerunnable(
        py_trees.composites.Parallel("P", py_trees.common.ParallelPolicy.SuccessOnAll())
    )


def test_a_thing_added_between_runs_is_seen_by_the_next(rig) -> None:  # type: ignore[no-untyped-def]
    spawn(rig, "red")
    loop, call = looping(rig, see("red"))
    rig.tick(3)
    assert loop.status == Status.RUNNING and call.last is not None
    rig.domain.kb.add(Thing("block_9", "block", {"color": "red"}, (0.1, 0.1, 0.0)))
    rig.tick(1)  # "the red block" now means two things
    assert loop.status == Status.FAILURE and "two blocks" in loop.feedback_message
