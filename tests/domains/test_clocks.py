"""Domains read time only from their injected clock: simulated by default, or any other."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.errors import UsageError
from lingua_bt.execution.clock import RealClock, SimClock
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.runtime import Runtime, bind


class HandClock:
    """A clock that moves only when the test says (like the wall clock, not like ticks)."""

    def __init__(self) -> None:
        self.t = 0.0

    def now(self) -> float:
        return self.t

    def advance(self, seconds: float) -> None:
        """Ticks do not move this clock."""


def move(domain: Tabletop, target: str):  # type: ignore[no-untyped-def]
    runtime = Runtime(domain.kb, MethodRegistry(domain.primitives()), domain.clock, domain.action)
    action = domain.action("move_to", [target])
    bind(action, runtime)
    return action


def test_default_clock_is_simulated_and_advances_per_tick() -> None:
    domain = Tabletop()
    assert isinstance(domain.clock, SimClock)
    domain.step()
    assert domain.clock.now() == pytest.approx(domain.tick_seconds)


def test_motion_follows_the_injected_clock_not_the_ticks() -> None:
    clock = HandClock()
    domain = Tabletop(clock=clock)
    action = move(domain, "bin")
    for _ in range(200):  # many ticks, no time: the arm cannot get there
        action.tick_once()
        domain.step()
    assert action.status == Status.RUNNING
    clock.t = 10.0  # ten seconds later
    action.tick_once()
    assert action.status == Status.SUCCESS and domain.kb.holds("at", "gripper", "bin")


def test_real_clock_domains_refuse_to_warp_time() -> None:
    with pytest.raises(UsageError):
        Tabletop(clock=RealClock()).directive("@advance 5s")
