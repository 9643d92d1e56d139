"""Generalisation is pure: frames + a world in, a method with parameters out."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.generalise import generalise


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
