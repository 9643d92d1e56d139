"""When triggers fire: once per event, once per thing a state becomes true of, and a condition
nothing can make true fails at once (trace tests over the bell and tabletop robots)."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.bell import Bell
from lingua_bt.errors import Unparseable
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.control import Trigger

BELL = f.ObjectFrame("bell", determiner="the", text="the bell")
BRAKES = f.ObjectFrame("brakes", determiner="the", text="the brakes")


def at_the_bell() -> Session:
    session = Session(Bell())
    session.domain.directive("@unlock brakes")
    session.domain.directive("@place robot 6 5")
    return session


def ring() -> f.Task:
    return f.Task("ring", "ring", None, (BELL,), text="ring the bell")


def test_an_event_trigger_fires_once_per_event_even_when_held_up() -> None:
    session = at_the_bell()
    kb = session.domain.kb
    rings = f.Assertion(BELL, {"adjective": "ringing"}, event=True)
    lock = f.Task("lock", "lock", None, (BRAKES,), text="lock the brakes")
    trigger = compile_frame(f.When(rings, lock, persistent=True))
    session.push(trigger)
    session.run_until_idle(50)
    for _ in range(2):  # two rings while a newer job holds the trigger up
        kb.events.record("ringing", "bell")
    session.push(compile_frame(f.Repeat(3, ring())))
    session.run_until_idle(200)
    assert kb["bell"].attributes["rings"] == 3
    assert session.said_since(0).count("Done: the brakes are locked.") == 5  # 2 + 3 events
    assert isinstance(trigger, Trigger) and trigger.waiting


def test_a_state_trigger_fires_when_it_becomes_true_not_while_it_stays_true() -> None:
    session = at_the_bell()
    kb = session.domain.kb
    ringing = f.Assertion(BELL, {"adjective": "ringing"})
    session.push(compile_frame(f.When(ringing, ring(), persistent=True)))
    session.push(compile_frame(ring()))
    session.run_until_idle(100)
    assert kb["bell"].attributes["rings"] == 2  # each ring keeps it ringing: no third ring
    session.domain.directive("@advance 10s")  # it stops ringing, and the trigger sees it...
    session.run_until_idle(5)
    session.push(compile_frame(ring()))  # ...so when it rings again the trigger fires once more
    session.run_until_idle(100)
    assert kb["bell"].attributes["rings"] == 4


def test_a_one_shot_trigger_ends_with_its_body() -> None:
    session = at_the_bell()
    rings = f.Assertion(BELL, {"adjective": "ringing"}, event=True)
    lock = f.Task("lock", "lock", None, (BRAKES,), text="lock the brakes")
    trigger = compile_frame(f.When(rings, lock))
    session.push(trigger)
    session.run_until_idle(20)
    assert trigger.status == Status.RUNNING
    session.push(compile_frame(f.Repeat(2, ring())))
    session.run_until_idle(100)
    assert trigger.status == Status.SUCCESS and not session.root.children
    assert session.domain.kb.holds("locked", "brakes")


def test_a_condition_nothing_can_make_true_fails_at_once() -> None:
    session = at_the_bell()
    cake = f.ObjectFrame("cake", determiner="the", text="the cake")
    finish = f.Task("finish", "finish", None, (cake,), text="finish the cake")
    session.push(compile_frame(f.When(finish, ring(), persistent=True)))
    session.run_until_idle(20)
    assert session.said_since(0) == ["I have no way to tell when I finish the cake."]
    assert not session.root.children


def test_a_trigger_on_something_that_is_no_condition_does_not_compile() -> None:
    with pytest.raises(Unparseable):
        compile_frame(f.When(BELL, ring()))


def test_an_idle_trigger_looks_again_only_when_the_world_changed(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from lingua_bt.domains.tabletop import Tabletop
    from lingua_bt.trees import conditions

    looked: list[int] = []
    real = conditions.evaluate

    def counting(frame: f.Frame, kb: object, since: int | None = None) -> conditions.Outcome:
        looked.append(since or 0)
        return real(frame, kb, since)  # type: ignore[arg-type]

    monkeypatch.setattr(conditions, "evaluate", counting)
    session = Session(Tabletop())
    session.domain.directive("@spawn block color=blue on=table")
    red = f.ObjectFrame("block", ("red",), "a", text="a red block")
    seen = f.Task("see", "see", None, (red,))
    stop = f.Task("stop", "stop", text="stop")
    session.push(compile_frame(f.When(seen, stop, persistent=True)))
    session.run_until_idle(5)
    for _ in range(20):
        session.tick()
    assert len(looked) == 1 and session.quiet  # nothing changed: it looked once
    session.domain.kb["block_1"].position = (0.1, 0.1, 0.0)
    session.tick()
    assert len(looked) == 2  # something moved: it looks again, and still does not fire
    session.domain.directive("@spawn block color=red on=table")
    session.run_until_idle(20)
    assert session.said_since(0) == ["Done."]  # it fired for the red block
