"""Every shipped example method runs all its steps in its domain, and its declared effects hold
after it has run (a method whose effects came true half way used to stop there: the shipped
``pick_up`` never lifted the block home)."""

from __future__ import annotations

import shutil
from collections.abc import Sequence
from importlib import resources
from pathlib import Path

import py_trees
import pytest
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.memory.method import Method
from lingua_bt.memory.store import MethodStore
from lingua_bt.trees.conditions import atoms_hold
from lingua_bt.trees.runtime import Runtime
from lingua_bt.trees.subtree import Subtree

EXAMPLES = Path(str(resources.files("lingua_bt") / "examples"))
# How to make a thing of a parameter's type appear, where the world has none to start with.
MAKE = {("tabletop", "block"): "@spawn block color=red on=table"}


def example_methods() -> list[tuple[str, Method]]:
    found = []
    for folder in sorted(p for p in EXAMPLES.glob("*/methods") if p.is_dir()):
        report = MethodStore(folder).load()
        assert not report.errors, report.errors
        found += [(folder.parent.name, m) for m in report.methods]
    return found


METHODS = example_methods()


def test_every_domain_with_methods_ships_some() -> None:
    assert {d for d, _ in METHODS} == {"tabletop"} and len(METHODS) >= 2


def steps(method: Method, runtime: Runtime) -> list[str]:
    """The primitives a method's body comes to, in order, composite steps expanded."""
    out: list[str] = []
    assert method.body is not None
    for frame in f.walk(method.body):
        if not isinstance(frame, f.Task):
            continue
        probe = Subtree(frame)
        probe.runtime = runtime
        label = probe.resolve_label(len(frame.args))
        assert label is not None, frame
        (overload, *_) = runtime.methods.overloads(label)
        out += [label] if overload.primitive is not None else steps(overload, runtime)
    return out


@pytest.mark.parametrize("domain, method", METHODS, ids=[m.label for _, m in METHODS])
def test_example_method_runs_every_step_and_its_effects_hold(
    domain: str, method: Method, tmp_path: Path
) -> None:
    shutil.copytree(EXAMPLES / domain / "methods", tmp_path / "methods")
    session = Session.open(make_domain(domain), tmp_path / "methods")
    kb = session.domain.kb
    ids = []
    for param in method.params:
        free = [t.id for t in kb.things(param.type) if t.id not in ids]
        if not free:
            session.domain.directive(MAKE[(domain, param.type)])
            free = [t.id for t in kb.things(param.type) if t.id not in ids]
        ids.append(free[0])
    started: list[py_trees.behaviour.Behaviour] = []
    factory = session.runtime.actions

    def recording(primitive: str, args: Sequence[str]) -> py_trees.behaviour.Behaviour:
        action = factory(primitive, args)
        started.append(action)
        return action

    session.runtime.actions = recording
    args = tuple(f.Ref((i,), kb[i].describe()) for i in ids)
    call = Subtree(f.Task(method.label, method.label.split("_")[0], None, args))
    session.push(call)
    session.run_until_idle(5000)

    assert call.status == Status.SUCCESS, call.feedback_message
    assert [a.primitive for a in started] == steps(method, session.runtime)  # type: ignore[attr-defined]
    assert all(a.status == Status.SUCCESS for a in started)
    binding = {p.name: i for p, i in zip(method.params, ids, strict=True)}
    assert not atoms_hold(kb, [c.bind(binding) for c in method.effects])
