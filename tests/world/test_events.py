"""The event log: declared names, numbered in order, read after a cursor, bounded."""

from __future__ import annotations

import pytest

from lingua_bt.world.events import EventLog


def test_events_are_numbered_and_read_after_a_cursor() -> None:
    log = EventLog()
    log.declare("ringing", "the bell rings")
    assert log.cursor == 0 and log.since(0) == []
    first = log.record("ringing", "bell", time_s=1.5)
    second = log.record("ringing", "bell", time_s=2.0)
    assert (first.seq, second.seq) == (1, 2) and log.cursor == 2
    assert log.since(1) == [second] and log.since(None) == [first, second]
    assert str(first) == "ringing(bell)@1.5s"


def test_an_undeclared_event_is_a_programming_error() -> None:
    with pytest.raises(ValueError):
        EventLog().record("exploding", "bell")


def test_the_log_is_bounded_and_numbers_keep_growing() -> None:
    log = EventLog(capacity=3)
    log.declare("appearing")
    for n in range(5):
        log.record("appearing", f"block_{n}")
    assert [e.seq for e in log.since(None)] == [3, 4, 5] and log.cursor == 5
