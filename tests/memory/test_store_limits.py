"""The method store against bad files, bad names, recursion, two writers and full disks (issue 10).

Each test is one repro of the issue: a file or a call that used to crash every command, hang, or
lose or escape files, and now gets one clear error naming the file and the field.
"""

from __future__ import annotations

import errno
import multiprocessing
from pathlib import Path

import pytest

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import MethodFileError, StoreError
from lingua_bt.memory import files
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.store import MethodStore, read_file

GOOD = """\
format: 1
label: wave
methods:
- label: wave
  params: [{name: x, type: block}]
  steps: ["move_to(?x)", "open(gripper)"]
"""


def steps_method(label: str, steps: list[str], params: str = "x: block") -> str:
    name, _, type_ = params.partition(":")
    return (
        f"format: 1\nlabel: {label}\nmethods:\n- label: {label}\n"
        f"  params: [{{name: {name.strip()}, type: {type_.strip()}}}]\n"
        f"  steps: {steps!r}\n"
    )


def load_one(tmp_path: Path, name: str, text: str) -> tuple[list[Method], list[str]]:
    (tmp_path / "wave.yaml").write_text(GOOD, encoding="utf-8")
    (tmp_path / name).write_text(text, encoding="utf-8")
    report = MethodStore(tmp_path).load()
    return report.methods, [e.message for e in report.errors]


@pytest.mark.parametrize(
    ("text", "field"),
    [
        ("format: one\nlabel: bad\nmethods: []\n", "at format"),
        ("format: null\nlabel: bad\nmethods: []\n", "at format"),
        ("format: [1]\nlabel: bad\nmethods: []\n", "at format"),
        ("format: 2\nlabel: bad\nmethods: []\n", "formats up to 1"),
        ("format: 1\nlabel: bad\nmethods: 5\n", "at methods"),
        ("[1, 2]\n", "not a mapping"),
        (steps_method("bad", ["move_to(?y)"]), "methods[0].steps[0]: uses ?y"),
        (steps_method("bad", ["move_to(?x"]), "methods[0].steps[0]"),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  preconditions: [[empty]]\n"
            "  steps: ['open(gripper)']\n",
            "methods[0].preconditions[0]",
        ),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  effects: [[at, gripper, '?z']]\n"
            "  steps: ['open(gripper)']\n",
            "methods[0].effects[0]: uses ?z",
        ),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  effects: [[at, gripper, ?z]]\n"
            "  steps: ['open(gripper)']\n",
            "methods[0].effects[0][2]: Input should be a valid string (YAML read ?z as a mapping",
        ),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  steps: ['open(gripper)']\n"
            "  descripton: typo\n",
            "methods[0].descripton",
        ),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: other\n  steps: ['open(gripper)']\n",
            "methods[0].label",
        ),
        ("format: 1\nlabel: bad\nmethods:\n- label: bad\n", "exactly one of"),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  body: {type: task, name: 5}\n",
            "methods[0].body",
        ),
        (
            "format: 1\nlabel: bad\nmethods:\n- label: bad\n  params: [{name: x}]\n"
            "  body: {type: task, name: go, verb: go, args: [{type: param, name: q}]}\n",
            "parameter 'q'",
        ),
    ],
)
def test_a_broken_file_names_the_field_and_the_others_still_load(
    tmp_path: Path, text: str, field: str
) -> None:
    methods, errors = load_one(tmp_path, "bad.yaml", text)
    assert [m.label for m in methods] == ["wave"]
    assert len(errors) == 1 and "bad.yaml" in errors[0] and field in errors[0], errors


@pytest.mark.parametrize("depth", [150, 5000])
def test_a_deeply_nested_file_is_refused_by_the_reader(tmp_path: Path, depth: int) -> None:
    deep = "format: 1\nlabel: deep\nmethods: " + "[" * depth + "]" * depth + "\n"
    _, errors = load_one(tmp_path, "deep.yaml", deep)
    assert len(errors) == 1 and errors[0].startswith("I can't read the method file deep.yaml")
    # ours, or libyaml's own limit (1,000 levels) when it is the parser: one clear line either way
    assert "nested more than 100 levels deep" in errors[0] or "not valid YAML" in errors[0]


def test_an_alias_bomb_is_refused_before_it_expands(tmp_path: Path) -> None:
    levels = ["a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for prev, name in zip("abcdefgh", "bcdefghi", strict=True):
        levels.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    bomb = "\n".join(levels) + "\nformat: 1\nlabel: bomb\nmethods: [*i]\n"
    assert len(bomb.encode()) < 1000  # 9^9 values when expanded
    _, errors = load_one(tmp_path, "bomb.yaml", bomb)
    assert len(errors) == 1 and "aliases" in errors[0]


def test_an_oversized_file_is_not_read(tmp_path: Path) -> None:
    big = GOOD.replace("wave", "big") + "# " + "x" * 300_000 + "\n"
    _, errors = load_one(tmp_path, "big.yaml", big)
    assert len(errors) == 1 and "at most" in errors[0]


def test_every_command_survives_a_broken_file(tmp_path: Path) -> None:
    (tmp_path / "bad.yaml").write_text("format: one\nmethods: []\n", encoding="utf-8")
    session = Session.open(Tabletop(), tmp_path)
    assert any("bad.yaml" in line.text for line in session.transcript)
    session.hear("move home")
    session.run_until_idle(500)
    assert not session.faults.total


@pytest.mark.parametrize("label", ["../victim/put_in", "a/b", ".hidden", "x y", "", "é"])
def test_a_label_is_checked_before_it_becomes_a_path(tmp_path: Path, label: str) -> None:
    store = MethodStore(tmp_path / "methods")
    victim = tmp_path / "victim" / "put_in.yaml"
    victim.parent.mkdir()
    victim.write_text("keep me\n", encoding="utf-8")
    method = Method("wave", (), body=f.Task("open", "open", None, ()))
    for action in (
        lambda: store.forget(label),
        lambda: store.save(label, [method]),
        lambda: store.path(label),
    ):
        with pytest.raises(StoreError, match="not a method name"):
            action()
    assert victim.read_text(encoding="utf-8") == "keep me\n"


def test_a_crafted_label_inside_a_file_is_refused(tmp_path: Path) -> None:
    crafted = GOOD.replace(
        "label: wave\nmethods:\n- label: wave", "label: ../../x\nmethods:\n- label: ../../x"
    )
    _, errors = load_one(tmp_path, "crafted.yaml", crafted)
    assert len(errors) == 1 and "at label" in errors[0]


@pytest.mark.parametrize(
    ("texts", "words"),
    [
        ({"tidy": ["move_to(?x)", "tidy(?x)"]}, "tidy calls itself as its last step (tidy → tidy)"),
        ({"tidy": ["tidy(?x)", "move_to(?x)"]}, "tidy calls itself inside its own steps"),
        (
            {"stow": ["move_to(?x)", "tidy(?x)"], "tidy": ["stow(?x)"]},
            "stow and tidy call each other (stow → tidy → stow)",
        ),
    ],
)
def test_recursion_from_files_is_refused_at_load_and_named(
    tmp_path: Path, texts: dict[str, list[str]], words: str
) -> None:
    for label, steps in texts.items():
        (tmp_path / f"{label}.yaml").write_text(steps_method(label, steps), encoding="utf-8")
    (tmp_path / "wave.yaml").write_text(GOOD, encoding="utf-8")
    session = Session.open(Tabletop(), tmp_path)
    assert [m.label for m in session.methods if m.primitive is None] == ["wave"]
    (error,) = session.load_errors
    assert words in error.message
    session.domain.directive("@spawn block color=red on=table")
    session.hear("tidy the block")  # unknown now, so the robot asks how: it never expands forever
    session.run_until_idle(500)
    assert not session.faults.total


def test_a_call_a_primitive_takes_is_not_a_recursion(tmp_path: Path) -> None:
    # a learned open(x: box) that opens the gripper with the primitive open(g: gripper)
    text = steps_method("open", ["move_to(?x)", "open(gripper)"], params="x: box")
    (tmp_path / "open.yaml").write_text(text, encoding="utf-8")
    session = Session.open(Tabletop(), tmp_path)
    assert not session.load_errors
    assert [m.params for m in session.methods.overloads("open") if m.primitive is None] == [
        (Parameter("x", "box"),)
    ]


def test_history_is_atomic_and_keeps_the_last_n(tmp_path: Path) -> None:
    store = MethodStore(tmp_path, keep=3)
    for n in range(10):
        store.save("wave", [Method("wave", (), body=f.Task("open", "open", None, ()), doc=str(n))])
    kept = sorted((tmp_path / ".history").iterdir())
    assert [p.name for p in kept] == ["wave.7.yaml", "wave.8.yaml", "wave.9.yaml"]
    assert all(p.stat().st_size > 0 for p in kept)
    assert "doc: '8'" in (tmp_path / ".history" / "wave.9.yaml").read_text()
    assert store.forget("wave")
    assert len(list((tmp_path / ".history").iterdir())) == 3


def test_history_keep_is_configurable(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LINGUA_HISTORY_KEEP", "2")
    assert MethodStore(tmp_path).keep == 2
    monkeypatch.setenv("LINGUA_HISTORY_KEEP", "many")
    assert MethodStore(tmp_path).keep == 20


def test_stale_temporary_files_are_removed_at_load(tmp_path: Path) -> None:
    (tmp_path / "wave.yaml").write_text(GOOD, encoding="utf-8")
    (tmp_path / ".wave.yaml.abc123.tmp").write_text("half a method", encoding="utf-8")
    (tmp_path / ".history").mkdir()
    (tmp_path / ".history" / ".wave.1.yaml.x.tmp").write_bytes(b"")
    report = MethodStore(tmp_path).load()
    assert [m.label for m in report.methods] == ["wave"] and not report.errors
    assert not list(tmp_path.rglob("*.tmp"))


def test_loading_a_clean_store_writes_nothing(tmp_path: Path) -> None:
    (tmp_path / "wave.yaml").write_text(GOOD, encoding="utf-8")
    MethodStore(tmp_path).load()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["wave.yaml"]


def overload(types: str, n: int = 0) -> Method:
    return Method(
        "put",
        tuple(Parameter(f"p{i}", t) for i, t in enumerate(types.split())),
        body=f.Task("open", "open", None, ()),
        doc=f"version {n}",
    )


def test_two_stores_on_one_directory_keep_each_others_overloads(tmp_path: Path) -> None:
    first, second = MethodStore(tmp_path), MethodStore(tmp_path)
    first.add(overload("block"))
    second.add(overload("ball"))  # second never saw first's overload: the merge keeps it
    first.add(overload("block bin", 1))
    second.remove("put", [overload("ball")])
    loaded = {tuple(p.type for p in m.params) for m in first.load().methods}
    assert loaded == {("block",), ("block", "bin")}


def _add_many(directory: str, kind: str, count: int) -> None:
    store = MethodStore(directory)
    for i in range(count):
        store.add(overload(f"{kind}{i}"))


def test_two_processes_teaching_one_label_lose_nothing(tmp_path: Path) -> None:
    spawn = multiprocessing.get_context("spawn")
    workers = [
        spawn.Process(target=_add_many, args=(str(tmp_path), kind, 8)) for kind in ("a", "b")
    ]
    for w in workers:
        w.start()
    for w in workers:
        w.join(timeout=120)
        assert w.exitcode == 0
    loaded = {m.params[0].type for m in MethodStore(tmp_path).load().methods}
    assert loaded == {f"{k}{i}" for k in "ab" for i in range(8)}


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EROFS])
def test_a_refused_write_is_one_store_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, code: int
) -> None:
    def refuse(path: Path, data: bytes) -> None:
        raise OSError(code, "simulated")

    monkeypatch.setattr("lingua_bt.memory.store.atomic_write", refuse)
    with pytest.raises(StoreError) as caught:
        MethodStore(tmp_path).add(overload("block"))
    assert caught.value.details["errno"] == code
    assert "couldn't write put.yaml" in caught.value.message


def test_a_directory_that_is_a_file_is_one_store_error(tmp_path: Path) -> None:
    file = tmp_path / "methods"
    file.write_text("not a directory", encoding="utf-8")
    with pytest.raises(StoreError, match="is a file, not a directory"):
        MethodStore(file).load()


def test_an_unreadable_file_is_kept_in_the_history_when_replaced(tmp_path: Path) -> None:
    (tmp_path / "put.yaml").write_text("format: one\n", encoding="utf-8")
    MethodStore(tmp_path).add(overload("block"))
    (kept,) = (tmp_path / ".history").iterdir()
    assert kept.read_text(encoding="utf-8") == "format: one\n"
    with pytest.raises(MethodFileError):
        read_file(kept)


def test_atomic_write_leaves_the_old_file_when_interrupted(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "x.yaml"
    target.write_text("old", encoding="utf-8")

    def crash(src: str, dst: str) -> None:
        raise OSError(errno.EIO, "simulated crash before the rename")

    monkeypatch.setattr(files.os, "replace", crash)
    with pytest.raises(OSError):
        files.atomic_write(target, b"new")
    assert target.read_text(encoding="utf-8") == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.yaml"]
