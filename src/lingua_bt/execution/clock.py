"""Clocks: every node and domain reads time from an injected clock, never from the system."""

from __future__ import annotations

import time
from typing import Protocol


class Clock(Protocol):
    def now(self) -> float: ...

    def advance(self, seconds: float) -> None:
        """Called once per tick with the tick's length (simulated clocks move, real ones don't)."""
        ...


class SimClock:
    """Simulated time: advances only when told (by the tick loop or an ``@advance`` directive)."""

    def __init__(self, start: float = 0.0) -> None:
        self._now = start

    def now(self) -> float:
        return self._now

    def advance(self, seconds: float) -> None:
        if seconds < 0:
            raise ValueError("time only moves forward")
        self._now += seconds


class RealClock:
    """Wall-clock time (monotonic), for robots that live in the real world."""

    def __init__(self) -> None:
        self._start = time.monotonic()

    def now(self) -> float:
        return time.monotonic() - self._start

    def advance(self, seconds: float) -> None:
        """Real time advances by itself; waiting is the caller's business."""
