"""Preconditions by regression and effects by progression over the steps' declared models."""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.memory.method import Condition, ConditionalEffect, Method, Parameter
from lingua_bt.memory.models import learned_model
from lingua_bt.memory.registry import MethodRegistry


def the(noun: str) -> f.ObjectFrame:
    return f.ObjectFrame(noun, determiner="the", text=f"the {noun}")


def call(name: str, *args: f.Frame) -> f.Task:
    return f.Task(name, name.split("_")[0], None, tuple(args))


BLOCK = f.Ref(("block_1",), "red block")
PICK_UP = f.Sequence(
    (call("open", the("gripper")), call("move_to", BLOCK), call("close", the("gripper")),
     call("move_to", the("table")))
)  # fmt: skip
PUT_IN = f.Sequence(
    (call("move_to", f.Ref(("bin",), "bin")), call("open", the("gripper")),
     call("move_to", the("table")))
)  # fmt: skip


def tabletop(*colours: str) -> Tabletop:
    domain = Tabletop()
    for colour in colours:
        domain.directive(f"@spawn block color={colour} on=table")
    return domain


def method(label: str, *params: str) -> Method:
    typed = tuple(Parameter(p.split(":")[0], p.split(":")[1]) for p in params)
    return Method(label, typed, body=f.Sequence(()))


def strs(conditions: object) -> list[str]:
    return [str(c) for c in conditions]  # type: ignore[attr-defined]


def test_pick_up_needs_nothing_about_the_table_and_holds_the_block() -> None:
    domain = tabletop("red")
    registry = MethodRegistry(domain.primitives())
    # the world after the demonstration: the block is held above the table
    domain.kb["gripper"].attributes.update(holding="block_1", open=False)
    domain.kb["block_1"].position = (0.0, 0.0, 0.25)
    model = learned_model(
        method("pick_up", "x:block"), {"x": "block_1"}, PICK_UP, registry, domain.kb,
        domain.kb.facts(),
    )  # fmt: skip
    assert model.preconditions == ()  # not on(?x, table): no step needs it
    assert "holding(gripper, ?x)" in strs(model.effects)
    assert not any("on(" in str(e) for e in model.effects)


def test_put_in_needs_the_block_held_because_opening_drops_only_what_is_held() -> None:
    domain = tabletop("red")
    registry = MethodRegistry(domain.primitives())
    domain.kb["block_1"].position = (0.9, 0.35, -0.2)  # in the bin after the demonstration
    model = learned_model(
        method("put_in", "x:block", "y:container"), {"x": "block_1", "y": "bin"}, PUT_IN,
        registry, domain.kb, domain.kb.facts(),
    )  # fmt: skip
    assert strs(model.preconditions) == ["holding(gripper, ?x)"]
    assert set(strs(model.effects)) == {"in(?x, ?y)", "not holding(gripper, ?x)"}


def test_a_precondition_an_earlier_step_provides_is_not_needed() -> None:
    domain = Bell()
    registry = MethodRegistry(domain.primitives())
    body = f.Sequence(
        (call("unlock", the("brakes")), call("drive_to", the("bell")), call("ring", the("bell")))
    )
    domain.kb["robot"].position = domain.kb["bell"].position
    domain.kb["brakes"].attributes["locked"] = False
    domain.kb["bell"].attributes["rings"] = 1
    model = learned_model(method("signal"), {}, body, registry, domain.kb, domain.kb.facts())
    # drive_to needs the brakes unlocked (unlock did it) and ring needs the robot at the bell
    # (drive_to did it); only the bell being reachable is left to the start
    assert strs(model.preconditions) == ["reachable(bell)"]
    assert set(strs(model.effects)) == {"not locked(brakes)", "at(robot, bell)", "rung(bell)"}


def test_a_prediction_the_demonstration_contradicts_is_no_effect() -> None:
    domain = Bell()
    registry = MethodRegistry(domain.primitives())
    body = call("drive_to", the("bell"))
    # the brakes held the robot back: it never got to the bell
    model = learned_model(method("go"), {}, body, registry, domain.kb, domain.kb.facts())
    assert model.effects == ()
    assert "not locked(brakes)" in strs(model.preconditions)


def sorter(registry: MethodRegistry) -> tuple[f.Frame, MethodRegistry]:
    """put_away: pick it up; if it is red put it in the bin; if it is blue put it in the box."""
    x = f.Param("x", "block")
    held = Condition.parse("holding(gripper, ?x)")
    registry.add(Method("pick_up", (Parameter("x", "block"),), (), (held,), body=call("open", x)))
    registry.add(
        Method("put_in", (Parameter("x", "block"), Parameter("y", "container")),
               (Condition.parse("holding(gripper, ?x)"),),
               Condition.parse_all("in(?x, ?y), not holding(gripper, ?x)"), body=call("open", x))
    )  # fmt: skip

    def branch(colour: str, place: str) -> f.If:
        test = f.Assertion(BLOCK, {"adjective": colour})
        return f.If(test, call("put_in", BLOCK, f.Ref((place,), place)))

    body = f.Sequence((call("pick_up", BLOCK), branch("red", "bin"), branch("blue", "box")))
    return body, registry


def test_a_conditional_body_gets_one_conditional_effect_per_branch() -> None:
    domain = tabletop("red")
    body, registry = sorter(MethodRegistry(domain.primitives()))
    domain.kb["block_1"].position = (0.9, 0.35, -0.2)  # the demonstration put it in the bin
    model = learned_model(
        method("put_away", "x:block"), {"x": "block_1"}, body, registry, domain.kb,
        domain.kb.facts(),
    )  # fmt: skip
    assert model.preconditions == ()  # what put_in needs, pick_up provides
    assert model.effects == ()  # held or put away: it depends on the colour
    assert set(model.conditional_effects) == {
        ConditionalEffect(
            (Condition.parse("red(?x)"),),
            Condition.parse_all("in(?x, bin), not holding(gripper, ?x)"),
        ),
        ConditionalEffect(
            (Condition.parse("blue(?x)"),),
            Condition.parse_all("in(?x, box), not holding(gripper, ?x)"),
        ),
    }


def test_what_a_loop_or_a_sensing_condition_may_change_is_claimed_by_nothing() -> None:
    domain = Bell()
    registry = MethodRegistry(domain.primitives())
    forever = f.Repeat(None, call("drive_to", the("bell")))
    model = learned_model(method("loop"), {}, forever, registry, domain.kb, domain.kb.facts())
    assert model.effects == () and model.conditional_effects == ()
    seen = f.If(call("see", the("bell")), call("ring", the("bell")))
    model = learned_model(method("maybe"), {}, seen, registry, domain.kb, domain.kb.facts())
    assert model.effects == () and model.conditional_effects == ()


def test_an_else_branch_is_guarded_by_the_negated_condition() -> None:
    domain = Bell()
    registry = MethodRegistry(domain.primitives())
    locked = f.Assertion(the("brakes"), {"adjective": "locked"})
    body = f.If(locked, call("unlock", the("brakes")), call("lock", the("brakes")))
    model = learned_model(method("toggle"), {}, body, registry, domain.kb, domain.kb.facts())
    assert set(strs(model.conditional_effects)) == {
        "when locked(brakes): not locked(brakes)",
        "when not locked(brakes): locked(brakes)",
    }


def test_a_called_method_without_declared_effects_is_read_through_its_steps() -> None:
    domain = tabletop("red")
    registry = MethodRegistry(domain.primitives())
    x = f.Param("x", "block")
    registry.add(Method("grab", (Parameter("x", "block"),), body=grasp_steps(x)))
    registry.add(Method("loop", (Parameter("x", "block"),), body=call("loop", x)))  # recursive
    domain.kb["gripper"].attributes.update(holding="block_1", open=False)
    body = call("grab", BLOCK)
    model = learned_model(
        method("fetch", "x:block"), {"x": "block_1"}, body, registry, domain.kb, domain.kb.facts()
    )
    assert "holding(gripper, ?x)" in strs(model.effects)
    forever = learned_model(
        method("spin", "x:block"), {"x": "block_1"}, call("loop", BLOCK), registry, domain.kb, []
    )
    assert forever.effects == ()  # followed only so deep, then nothing is claimed


def grasp_steps(x: f.Frame) -> f.Frame:
    return f.Sequence(
        (call("open", the("gripper")), call("move_to", x), call("close", the("gripper")))
    )
