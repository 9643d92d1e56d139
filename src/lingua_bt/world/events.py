"""Events: what *happened* in the world, as opposed to the states that hold in it.

"The bell rings", "a block appears" and "you reach the hallway" are changes, over in an instant;
"the bell is ringing" and "the block is on the table" are states, true for a while. A domain
declares the events it can produce and records each one as it happens, with a sequence number.
Whoever watches for an event (a trigger, a loop, a check) keeps the number of the last event it
has seen and asks only for the ones after it, so an event is never missed because nobody was
looking at that instant, and never counted twice by the same watcher.

The log is bounded (the oldest events are dropped): a watcher that falls that far behind only
loses what no one could act on any more.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

LOG_CAPACITY = 1000


@dataclass(frozen=True)
class Event:
    """One change: ``name`` is the verb's -ing form, as conditions spell it ("ringing")."""

    seq: int
    time_s: float
    name: str
    subject: str
    object: str | None = None

    def __str__(self) -> str:
        terms = self.subject if self.object is None else f"{self.subject}, {self.object}"
        return f"{self.name}({terms})@{self.time_s:g}s"


class EventLog:
    """The events of one world, in order, with the names the domain declared."""

    def __init__(
        self, capacity: int = LOG_CAPACITY, on_change: Callable[[], None] | None = None
    ) -> None:
        self._events: deque[Event] = deque(maxlen=capacity)
        self._last = 0
        self.declared: dict[str, str] = {}  # event name -> what it means, for people
        self.on_change = on_change  # told of every event and declaration (the kb's version)

    def declare(self, name: str, doc: str = "") -> None:
        self.declared[name] = doc
        if self.on_change is not None:
            self.on_change()

    def record(self, name: str, subject: str, obj: str | None = None, time_s: float = 0.0) -> Event:
        if name not in self.declared:
            raise ValueError(f"event {name!r} was never declared")
        self._last += 1
        event = Event(self._last, time_s, name, subject, obj)
        self._events.append(event)
        if self.on_change is not None:
            self.on_change()
        return event

    @property
    def cursor(self) -> int:
        """The number of the latest event (0 before any): "everything up to here is seen"."""
        return self._last

    def since(self, cursor: int | None) -> list[Event]:
        """The events after ``cursor`` (all kept events for ``None``), oldest first."""
        if cursor is None:
            return list(self._events)
        if cursor >= self._last:
            return []  # the common case: nothing new
        return [e for e in self._events if e.seq > cursor]
