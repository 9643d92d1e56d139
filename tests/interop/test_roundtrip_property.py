"""Property: for any method lingua can hold, export → import → export gives the same file."""

from __future__ import annotations

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from lingua_bt import frames as f
from lingua_bt.domains import make_domain
from lingua_bt.interop.export import export_methods
from lingua_bt.interop.importer import import_file
from lingua_bt.interop.names import parse_description
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.memory.registry import MethodRegistry

DOMAIN = make_domain("tabletop")
PARAMS = (Parameter("x", "block"), Parameter("y", "container"))
DESCRIPTIONS = [
    "the bin",
    "the box",
    "your gripper",
    "the red block",
    "a block on the table",
    "home",
]

things = st.one_of(
    st.sampled_from([f.Param("x"), f.Param("y")]),
    st.sampled_from(DESCRIPTIONS).map(parse_description),
)
conditions = st.one_of(
    st.builds(
        lambda s, a, n: f.Assertion(s, {"adjective": a}, negated=n),
        things,
        st.sampled_from(["red", "blue", "open"]),
        st.booleans(),
    ),
    st.builds(
        lambda s, o: f.Assertion(s, {"preposition": "in", "object": o}),
        things,
        things,
    ),
    st.builds(lambda o: f.Task("see", "see", None, (o,)), things),
)
# a taught method with effects: its calls may be repeated ("again", loops), so redo="true"
WIPE = Method(
    "wipe",
    (Parameter("x", "block"),),
    (),
    (Condition.parse("at(gripper, ?x)"),),
    body=f.Task("move_to", "move", None, (f.Param("x"),)),
)
calls = st.one_of(
    st.builds(lambda t: f.Task("move_to", "move", None, (t,)), things),
    st.builds(
        lambda t, a: f.Task("wipe", "wipe", None, (t,), adverbs=a),
        things,
        st.sampled_from([(), ("again",)]),
    ),
    st.builds(lambda g: f.Task("open", "open", None, (g,)), things),
    st.just(f.Task("stop", "stop")),
)


def steps(children: st.SearchStrategy[f.Frame]) -> st.SearchStrategy[f.Frame]:
    two = st.lists(children, min_size=2, max_size=3).map(tuple)
    return st.one_of(
        two.map(f.Sequence),
        two.map(f.Selector),
        st.builds(f.If, conditions, children),
        st.builds(f.If, conditions, children, children),
        st.builds(f.Repeat, st.sampled_from([None, 1, 3]), children),
        st.builds(f.While, conditions, children),
        st.builds(f.Until, conditions, children),
        st.builds(f.ForDuration, st.sampled_from([0.5, 30.0, 1800.0]), children),
        st.builds(f.When, conditions, children, st.booleans()),
        st.builds(lambda c: f.Not(c), calls),
        st.builds(lambda s: f.Assertion(s, {"adjective": "red"}, told=True), things),
    )


bodies = st.recursive(calls, steps, max_leaves=6)
atoms = st.lists(
    st.builds(
        Condition,
        st.sampled_from(["in", "on", "holding"]),
        st.sampled_from([("?x", "?y"), ("?x", "table"), ("gripper", "?x")]),
        st.booleans(),
    ),
    max_size=2,
    unique=True,
).map(tuple)
methods = st.builds(
    lambda body, pre, eff, learned: Method(
        "tidy", PARAMS, pre, eff, body=body, learned=learned, words="tidy the block in the bin"
    ),
    bodies,
    atoms,
    atoms,
    st.booleans(),
)


def tidy(body: f.Frame) -> Method:
    return Method("tidy", PARAMS, (), (), body=body)


def move_to(thing: f.Frame) -> f.Task:
    return f.Task("move_to", "move", None, (thing,))


# found by hypothesis: a trigger inside a trigger, whose referent the import read as "it" (which
# lingua binds to the OUTER trigger's referent), so the second export wrote {it} for {it_2}
NESTED_TRIGGERS = tidy(
    f.When(
        f.Task("see", "see", None, (f.Param("y"),)),
        f.When(f.Assertion(f.Param("x"), {"adjective": "red"}), move_to(f.Param("x"))),
    )
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(methods)
@example(NESTED_TRIGGERS)
def test_export_import_export_is_identical(method: Method) -> None:
    registry = MethodRegistry([*DOMAIN.primitives(), WIPE])
    registry.add(method)
    first = export_methods(registry, DOMAIN.kb, [method])
    imported = import_file(first, MethodRegistry(DOMAIN.primitives()))
    (back,) = [m for m in imported.methods if m.label == method.label]
    again = MethodRegistry(DOMAIN.primitives())
    for m in imported.methods:
        again.add(m)
    assert export_methods(again, DOMAIN.kb, [back]) == first
    assert (back.label, back.params, back.preconditions, back.effects) == (
        method.label,
        method.params,
        method.preconditions,
        method.effects,
    )


def round_trip(method: Method) -> Method:
    registry = MethodRegistry(DOMAIN.primitives())
    registry.add(method)
    text = export_methods(registry, DOMAIN.kb, [method])
    (back,) = import_file(text, MethodRegistry(DOMAIN.primitives())).methods
    return back


def test_a_nested_triggers_referent_reads_back_as_what_its_condition_is_about() -> None:
    """{it_2} is the inner trigger's referent: read back as the inner condition's subject (what
    lingua binds when the inner trigger fires), beside {it}, the outer one's ("it")."""
    both = tidy(
        f.When(
            f.Task("see", "see", None, (parse_description("a block on the table"),)),
            f.When(
                f.Assertion(f.Param("x"), {"adjective": "red"}),
                f.Sequence((move_to(f.Param("x")), move_to(f.Anaphora("it")))),
            ),
            persistent=True,
        )
    )
    for method in (NESTED_TRIGGERS, both):
        assert round_trip(method).body == method.body
