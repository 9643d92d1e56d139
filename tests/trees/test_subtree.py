"""Subtree expansion from the method registry, argument binding, set expansion, failures."""

from __future__ import annotations

from py_trees.common import Status

from lingua_bt.frames import Anaphora, Cardinality, ObjectFrame, Sequence, Task
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.render import notation


def the(noun: str, *adjectives: str) -> ObjectFrame:
    return ObjectFrame(noun, adjectives, "the", text=" ".join(["the", *adjectives, noun]))


def test_pick_up_then_put_in_sorts_a_block(rig) -> None:  # type: ignore[no-untyped-def]
    rig.domain.directive("@spawn block color=red on=table")
    red = the("block", "red")
    rig.root.push(
        compile_frame(
            Sequence(
                (
                    Task("pick_up", "pick", "up", (red,)),
                    Task("put_in", "put", None, (Anaphora("it", red), the("bin"))),
                )
            )
        )
    )
    rig.tick()
    job = rig.root.children[0]
    first = job.children[0]
    assert first.method is not None and first.method.label == "pick_up"
    # Effects not yet true when the call starts: expanded as Sequence(Preconditions, body), with
    # the bound parameter, and the bound effects kept to acknowledge the outcome
    assert [str(c) for c in first.effects] == ["holding(gripper, block_1)"]
    assert "Preconditions(empty(gripper))" in [n.name for n in first.iterate()]
    ticks = rig.run()
    assert ticks > 20
    assert rig.domain.kb.holds("in", "block_1", "bin")
    assert rig.finished == [("Sequence", "SUCCESS")]


def test_effects_already_true_skip_the_work(rig) -> None:  # type: ignore[no-untyped-def]
    rig.domain.directive("@spawn block color=red on=bin")
    rig.root.push(compile_frame(Task("put_in", "put", None, (the("block"), the("bin")))))
    assert rig.run() <= 2
    assert rig.finished == [('Subtree("put_in", "block", "bin")', "SUCCESS")]


def test_all_blocks_expand_into_one_call_each(rig) -> None:  # type: ignore[no-untyped-def]
    for colour in ("red", "blue"):
        rig.domain.directive(f"@spawn block color={colour} on=table")
    blocks = ObjectFrame("block", determiner="all", cardinality=Cardinality("all", None))
    rig.root.push(compile_frame(Task("put_in", "put", None, (blocks, the("box")))))
    rig.tick()
    calls = [n.name for n in rig.root.children[0].children[0].children]
    assert calls == [
        'Subtree("put_in", "red block", "box")',
        'Subtree("put_in", "blue block", "box")',
    ]
    rig.run()
    assert all(rig.domain.kb.holds("in", b, "box") for b in ("block_1", "block_2"))


def test_unknown_task_fails_with_a_sentence(rig) -> None:  # type: ignore[no-untyped-def]
    job = compile_frame(Task("juggle", "juggle", None, (the("block"),)))
    rig.root.push(job)
    rig.run()
    assert job.status == Status.FAILURE
    assert job.feedback_message == "I don't know how to juggle the block."


def test_failure_message_names_what_is_missing(rig) -> None:  # type: ignore[no-untyped-def]
    job = compile_frame(Task("pick_up", "pick", "up", (the("block", "green"),)))
    rig.root.push(job)
    rig.run()
    assert job.status == Status.FAILURE and job.feedback_message == "I can't see a green block."


def test_ambiguous_reference_fails_cleanly_without_a_dialogue(rig) -> None:  # type: ignore[no-untyped-def]
    for colour in ("red", "blue"):
        rig.domain.directive(f"@spawn block color={colour} on=table")
    job = compile_frame(Task("pick_up", "pick", "up", (the("block"),)))
    rig.root.push(job)
    rig.run()
    assert job.status == Status.FAILURE
    assert "two blocks" in job.feedback_message


def test_move_home_uses_move_to(rig) -> None:  # type: ignore[no-untyped-def]
    job = compile_frame(Task("move", "move", None, (ObjectFrame("home", text="home"),)))
    assert notation(job) == 'Subtree("move", "home")'
    rig.root.push(job)
    rig.run()
    assert job.status == Status.SUCCESS and rig.domain.kb.holds("at", "gripper", "table")


def test_one_call_each_goes_on_past_a_failure_and_reports_it(rig) -> None:  # type: ignore[no-untyped-def]
    from lingua_bt.memory.method import Condition, Method, Parameter

    # "reach" moves the arm to a block, but only to red ones (a precondition no plan can repair)
    rig.runtime.methods.add(
        Method(
            "reach", (Parameter("x", "block"),), (Condition("red", ("?x",)),), primitive="move_to"
        )
    )
    for colour in ("blue", "red"):
        rig.domain.directive(f"@spawn block color={colour} on=table")
    rig.domain.kb.assert_fact("red", "block_2")
    blocks = ObjectFrame("block", determiner="all", cardinality=Cardinality("all", None))
    job = compile_frame(Task("reach", "reach", None, (blocks,)))
    rig.root.push(job)
    rig.tick()
    assert type(job.children[0]).__name__ == "ForEach"
    rig.run()
    assert rig.domain.kb.holds("at", "gripper", "block_2")  # the red one was reached after all
    assert job.status == Status.FAILURE and "red" in job.feedback_message
