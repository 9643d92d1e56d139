"""Generalisation is pure: frames + a world in, a method (and its effects) out."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.generalise import (
    consumed_facts,
    generalise,
    infer_effects,
    infer_preconditions,
)
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.memory.registry import MethodRegistry


def obj(noun: str, *adjectives: str) -> f.ObjectFrame:
    text = " ".join(("the", *adjectives, noun))
    return f.ObjectFrame(noun, tuple(adjectives), "the", text=text)


def task(name: str, *args: f.Frame) -> f.Task:
    return f.Task(name, name.split("_")[0], None, tuple(args))


def world() -> Tabletop:
    domain = Tabletop()
    domain.directive("@spawn block color=red on=table")
    return domain


def test_pronouns_and_same_descriptions_become_parameters_others_stay_constants() -> None:
    kb = world().kb
    taught = task("put_in", obj("block", "red"), obj("bin"))
    it = f.Anaphora("it", obj("block", "red"))
    steps = [
        task("pick_up", it),
        task("move_to", obj("block")),
        task("move_to", obj("bin")),
        task("open", obj("gripper")),
    ]
    method = generalise(taught, [("block_1",), ("bin",)], steps, kb)
    assert [str(p) for p in method.params] == ["x: block", "y: container"]
    assert method.step_parameters() == [["x"], ["x"], ["y"], []]
    body = method.body
    assert isinstance(body, f.Sequence)
    assert body.children[3] == steps[3]  # a constant keeps its description and the words


def test_two_descriptions_that_fail_to_ground_are_not_confused() -> None:
    kb = world().kb
    taught = task("fetch", obj("cup"))  # no cup in this world
    method = generalise(taught, [()], [task("move_to", obj("saucer"))], kb)
    assert method.step_parameters() == [[]]


def test_a_different_description_of_another_object_stays_a_constant() -> None:
    domain = world()
    domain.directive("@spawn block color=blue on=table")
    taught = task("pick_up", obj("block", "red"))
    method = generalise(taught, [("block_1",)], [task("move_to", obj("block", "blue"))], domain.kb)
    assert method.step_parameters() == [[]]


def test_an_unresolved_it_in_a_lesson_is_the_first_argument() -> None:
    kb = world().kb
    method = generalise(
        task("lift", obj("block")), [("block_1",)], [task("move_to", f.Anaphora("it"))], kb
    )
    assert method.step_parameters() == [["x"]]


def test_effects_are_the_changes_about_the_arguments_lifted() -> None:
    body = task("move_to", f.Param("y", "bin"))
    before = [("holding", "gripper", "block_1"), ("empty", "box")]
    after = [("in", "block_1", "bin"), ("open", "gripper")]
    effects = infer_effects(before, after, {"x": "block_1", "y": "bin"}, body, world().kb)
    assert effects == (
        Condition("in", ("?x", "?y")),
        Condition("holding", ("gripper", "?x"), negated=True),
    )


def test_an_outcome_of_one_branch_is_not_an_effect() -> None:
    body = f.Sequence(
        (
            task("pick_up", f.Param("x")),
            f.If(
                f.Assertion(f.Param("x"), {"adjective": "blue"}),
                task("put_in", f.Param("x"), obj("box")),
            ),
        )
    )
    effects = infer_effects(
        [("on", "block_1", "table")], [("in", "block_1", "box")], {"x": "block_1"}, body, world().kb
    )
    assert effects == ()


def test_preconditions_are_those_no_earlier_step_establishes() -> None:
    kb = world().kb
    registry = MethodRegistry(
        [
            Method(
                "grab",
                (Parameter("x", "block"),),
                (Condition("empty", ("gripper",)),),
                (Condition("holding", ("gripper", "?x")),),
                primitive="grab",
            ),
            Method(
                "lift",
                (Parameter("x", "block"),),
                (Condition("holding", ("gripper", "?x")),),
                primitive="lift",
            ),
        ]
    )
    ref = f.Ref(("block_1",), "red block")
    body = f.Sequence((task("grab", ref), task("lift", ref)))
    assert infer_preconditions(body, {"x": "block_1"}, registry, kb) == (
        Condition("empty", ("gripper",)),
    )


def test_facts_a_demonstration_used_up_become_preconditions() -> None:
    effects = (Condition("in", ("?x", "?y")), Condition("holding", ("gripper", "?x"), True))
    assert consumed_facts(effects) == (Condition("holding", ("gripper", "?x")),)
