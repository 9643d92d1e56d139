"""Faults: what went wrong inside the robot, kept (boundedly) so interfaces can report the truth.

A fault is a programming error or broken data met while handling an utterance, ticking a job or
stepping the world. The session survives it (the job fails, the person is told, the log gets
the traceback) and records it here; ``/api/health`` lists the recent ones.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any

RECENT = 20


@dataclass(frozen=True)
class Fault:
    tick: int
    where: str
    error: str

    def to_dict(self) -> dict[str, Any]:
        return {"tick": self.tick, "where": self.where, "error": self.error}


class Faults:
    """The last ``RECENT`` faults and how many there were in all."""

    def __init__(self, keep: int = RECENT) -> None:
        self.recent: deque[Fault] = deque(maxlen=keep)
        self.total = 0

    def add(self, fault: Fault) -> None:
        self.recent.append(fault)
        self.total += 1

    def __len__(self) -> int:
        return self.total
