"""The notation custom BT.CPP nodes carry in their names: written, read back, and refused."""

from __future__ import annotations

import pytest

from lingua_bt import frames as f
from lingua_bt.interop import names
from lingua_bt.memory.method import Condition


@pytest.mark.parametrize(
    "text",
    [
        'Assert("{x}", "red")',
        'Inverter(Assert("{x}", "on", "the table"))',
        'Subtree("see", "a block on the table")',
        'Inverter(Subtree("see", "the red ball"))',
        'Sequence(Assert("it", "red"), Selector(Assert("{y}", "blue"), Assert("you", "open")))',
    ],
)
def test_conditions_read_back_as_written(text: str) -> None:
    assert names.format_condition(names.parse_condition(text)) == text


def test_a_pointer_is_a_parameter_and_a_description_a_parsed_object() -> None:
    frame = names.parse_condition('Assert("{x}", "in", "the big box")')
    assert isinstance(frame, f.Assertion)
    assert frame.subject == f.Param("x")
    obj = frame.property["object"]
    assert isinstance(obj, f.ObjectFrame) and (obj.noun, obj.adjectives) == ("box", ("big",))


def test_words_the_parser_cannot_read_stay_a_bare_noun() -> None:
    assert names.parse_arg("home") == f.ObjectFrame("home", text="home")
    assert names.format_arg(names.parse_arg("home")) == "home"


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("Assert(", "ends too early"),
        ('Foo("a")', "is not a condition"),
        ('Assert("a" "b")', "expected ','"),
        ('Assert("a", "b") x', "after the end"),
        ('Inverter("a")', "expected a condition"),
        ('Sequence(Assert("a", "b"))', "two conditions"),
    ],
)
def test_bad_conditions_say_what_is_wrong(text: str, why: str) -> None:
    with pytest.raises(names.NotationError, match=why):
        names.parse_condition(text)


def test_atoms_use_blackboard_pointers_for_parameters() -> None:
    atoms = (Condition("in", ("?x", "?y")), Condition("open", ("gripper",), negated=True))
    assert names.format_atoms(atoms) == "in({x}, {y}); not open(gripper)"
    assert names.parse_atoms("in({x}, {y}); not open(gripper)") == atoms
    with pytest.raises(names.NotationError, match="not an atom"):
        names.parse_atoms("in({x}, {y}")
    with pytest.raises(names.NotationError, match="not a term"):
        names.parse_atoms("in({x y}, bin)")


def test_a_parameter_named_like_a_bt_cpp_attribute_gets_an_underscore() -> None:
    assert names.port_of("name") == "name_" and names.param_of("name_") == "name"
    assert names.port_of("x") == "x" and names.param_of("x_") == "x_"
    assert names.format_atoms([Condition("at", ("?name",))]) == "at({name_})"
    assert names.parse_atoms("at({name_})") == (Condition("at", ("?name",)),)


def test_waits_and_seconds() -> None:
    condition, key = names.parse_wait('Subtree("see", "a block") -> {it}')
    assert key == "it" and isinstance(condition, f.Task)
    assert names.format_wait(condition, key) == 'Subtree("see", "a block") -> {it}'
    with pytest.raises(names.NotationError, match=r"-> \{key\}"):
        names.parse_wait('Subtree("see", "a block")')
    assert names.parse_seconds("1800") == 1800.0
    with pytest.raises(names.NotationError):
        names.parse_seconds("-3")
