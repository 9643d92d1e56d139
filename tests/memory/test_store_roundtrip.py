"""Property tests of the method store: what is saved is what is loaded, and nothing is lost."""

from __future__ import annotations

import string
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_bt import frames as f
from lingua_bt.memory.method import Condition, ConditionalEffect, Method, Parameter
from lingua_bt.memory.store import MethodStore

names = st.text(string.ascii_lowercase, min_size=1, max_size=8)
words = st.text(string.ascii_letters + " éü'\"-:#", max_size=20)


@st.composite
def methods(draw: st.DrawFn) -> Method:
    label = draw(names)
    params = tuple(
        Parameter(n, draw(names)) for n in draw(st.lists(names, max_size=3, unique=True))
    )
    terms = [f"?{p.name}" for p in params] or ["gripper"]
    conds = st.builds(
        Condition,
        names,
        st.lists(st.sampled_from(terms), min_size=1, max_size=2).map(tuple),
        st.booleans(),
    )
    steps = [
        f.Task(
            "do_" + draw(names),  # calls of other labels (recursion is refused: test_store_limits)
            "v",
            None,
            (
                *tuple(f.Param(p.name, p.type) for p in params[: draw(st.integers(0, 3))]),
                f.ObjectFrame(draw(names), (draw(words),), "the", text=draw(words)),
            ),
        )
        for _ in range(draw(st.integers(1, 3)))
    ]
    body = f.Sequence(tuple(steps)) if len(steps) > 1 else steps[0]
    clauses = st.builds(
        ConditionalEffect,
        st.lists(conds, max_size=2).map(tuple),
        st.lists(conds, min_size=1, max_size=2).map(tuple),
    )
    return Method(
        label,
        params,
        tuple(draw(st.lists(conds, max_size=2))),
        tuple(draw(st.lists(conds, max_size=2))),
        body=body,
        doc=draw(words),
        learned=True,
        words=draw(words),
        conditional_effects=tuple(draw(st.lists(clauses, max_size=2))),
    )


@settings(max_examples=60, deadline=None)
@given(st.lists(methods(), min_size=1, max_size=4))
def test_save_then_load_gives_the_same_methods(tmp_path_factory, batch: list[Method]) -> None:  # type: ignore[no-untyped-def]
    store = MethodStore(tmp_path_factory.mktemp("methods"))
    by_label: dict[str, list[Method]] = {}
    for m in batch:
        by_label.setdefault(m.label, []).append(m)
    for label, group in by_label.items():
        store.save(label, group)
    loaded = store.load()
    assert not loaded.errors
    assert sorted(map(repr, loaded.methods)) == sorted(
        repr(m) for group in by_label.values() for m in group
    )


def test_a_broken_file_is_reported_by_name_and_the_rest_still_load(tmp_path: Path) -> None:
    store = MethodStore(tmp_path)
    good = Method("wave", (), body=f.Task("open", "open", None, ()))
    store.save("wave", [good])
    (tmp_path / "broken.yaml").write_text("format: 1\nmethods: [{label: x, params: [", "utf-8")
    (tmp_path / "empty.yaml").write_text("just text\n", "utf-8")
    report = store.load()
    assert report.methods == [good]
    assert sorted(e.details["path"].rsplit("/", 1)[-1] for e in report.errors) == [
        "broken.yaml",
        "empty.yaml",
    ]
    assert all(e.message.startswith(("I can't read", "The method file")) for e in report.errors)


def test_saving_is_atomic_and_leaves_no_temporary_files(tmp_path: Path) -> None:
    store = MethodStore(tmp_path)
    method = Method("wave", (), body=f.Task("open", "open", None, ()))
    store.save("wave", [method])
    store.save("wave", [method])
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != ".lock") == ["wave.yaml"]
    assert "format: 1" in (tmp_path / "wave.yaml").read_text()


def test_replaced_and_forgotten_methods_are_kept_in_the_history(tmp_path: Path) -> None:
    store = MethodStore(tmp_path)
    first = Method("wave", (), body=f.Task("open", "open", None, ()), words="wave")
    second = Method("wave", (), body=f.Task("close", "close", None, ()), words="wave again")
    store.save("wave", [first])
    store.save("wave", [first])  # unchanged: nothing to keep
    store.save("wave", [second])
    assert store.forget("wave") and not store.forget("wave")
    kept = sorted(p.name for p in (tmp_path / ".history").iterdir())
    assert kept == ["wave.1.yaml", "wave.2.yaml"]
    assert "open" in (tmp_path / ".history" / "wave.1.yaml").read_text()
    assert "close" in (tmp_path / ".history" / "wave.2.yaml").read_text()
    assert store.load().methods == [] and store.labels() == []
