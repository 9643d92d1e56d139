"""The places and facts taught about a world: what is saved is what is loaded, nothing is lost."""

from __future__ import annotations

import string
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt.errors import MethodFileError
from lingua_bt.memory.facts import FactStore, Taught
from lingua_bt.world.kb import Thing

names = st.text(string.ascii_lowercase + "_", min_size=1, max_size=10)
coordinate = st.floats(-50, 50, allow_nan=False).map(lambda v: round(v, 4))


@st.composite
def taught(draw: st.DrawFn) -> Taught:
    ids = draw(st.lists(names, max_size=4, unique=True))
    things = [
        Thing(
            i,
            "place",
            {},
            (draw(coordinate), draw(coordinate), 0.0),
            tuple(draw(st.lists(names, max_size=2))),
        )
        for i in ids
    ]
    terms = st.sampled_from(ids or ["bell"])
    facts = draw(
        st.lists(st.tuples(names, terms) | st.tuples(names, terms, terms), max_size=4, unique=True)
    )
    return Taught(things, facts)


@settings(max_examples=60, deadline=None)
@given(taught())
def test_save_then_load_gives_the_same_world(tmp_path_factory, world: Taught) -> None:  # type: ignore[no-untyped-def]
    store = FactStore(tmp_path_factory.mktemp("methods"), "patrol")
    store.save(world)
    loaded = store.load()
    assert [t.to_dict() | {"names": t.names} for t in loaded.things] == [
        t.to_dict() | {"names": t.names} for t in world.things
    ]
    assert loaded.facts == world.facts


def test_each_replaced_version_is_kept(tmp_path: Path) -> None:
    store = FactStore(tmp_path, "patrol")
    kitchen = Thing("kitchen", "place", position=(2.0, 2.0, 0.0))
    store.save(Taught([kitchen]))
    store.save(Taught([kitchen]))  # the same: nothing to keep
    store.save(Taught([]))
    kept = sorted(p.name for p in (tmp_path / "world" / ".history").iterdir())
    assert kept == ["patrol.1.yaml"]
    assert store.load().things == []


def test_a_newer_format_is_refused_by_name(tmp_path: Path) -> None:
    store = FactStore(tmp_path, "bell")
    store.directory.mkdir(parents=True)
    store.path.write_text("format: 9\nplaces: []\n", encoding="utf-8")
    with pytest.raises(MethodFileError, match=r"world/bell.yaml.*format 9"):
        store.load()


def test_method_files_keep_conditional_effects_and_refuse_unbound_terms(tmp_path: Path) -> None:
    from lingua_bt import frames as f
    from lingua_bt.memory.method import Condition, ConditionalEffect, Method, Parameter
    from lingua_bt.memory.store import MethodStore

    store = MethodStore(tmp_path)
    sort = Method(
        "sort",
        (Parameter("x", "block"),),
        body=f.Task("open", "open", None, ()),
        learned=True,
        conditional_effects=(
            ConditionalEffect((Condition.parse("red(?x)"),), (Condition.parse("in(?x, bin)"),)),
            ConditionalEffect(
                (Condition.parse("holding(gripper, ?b)"),),
                (Condition.parse("not holding(gripper, ?b)"),),
                (Parameter("b", "block"),),
            ),
        ),
    )
    store.save("sort", [sort])
    report = store.load()
    assert not report.errors and report.methods == [sort]
    text = store.path("sort").read_text(encoding="utf-8").replace("?b", "?q", 1)
    store.path("sort").write_text(text, encoding="utf-8")
    report = store.load()
    assert report.methods == [] and "conditional_effects[1]" in report.errors[0].message
