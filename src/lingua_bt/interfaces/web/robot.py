"""The served robot: one ``Session`` ticked at a steady wall-clock rate, watched by any number of
subscribers.

Concurrency model: everything that touches the session runs on the event loop's one thread. The
tick loop is an asyncio task whose ticks are synchronous (a tick never awaits), and request
handlers that post utterances or directives are coroutines on the same loop, so they always run
*between* ticks: the tree is never changed while it is being ticked, with no locks. ``hear`` only
queues; the next ``tick`` handles the inbox, exactly as in the CLI.

After each tick a snapshot is built; when what a person would see changed, it is kept in the
bounded timeline and handed to every subscriber's queue. A subscriber is a bounded queue that drops
its oldest snapshot when full, so a slow or vanished browser tab can never hold the robot up, and a
tab going away only removes its queue: the robot keeps running.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections import deque
from typing import Any

from lingua_bt.dialogue.session import Line, Session
from lingua_bt.interfaces.web.snapshot import Json, change_key, snapshot

DEFAULT_RATE_HZ = 20.0
DEFAULT_MAX_TICKS = 20_000  # a job busy this many ticks in a row is stopped, and the robot says so
TIMELINE_LENGTH = 500
SUBSCRIBER_QUEUE = 16


class Timeline:
    """The last ``maxlen`` distinct snapshots, by tick (a snapshot is kept only when it differs from
    the one before, so an idle robot does not push history out)."""

    def __init__(self, maxlen: int = TIMELINE_LENGTH) -> None:
        self.capacity = maxlen
        self._snaps: deque[Json] = deque(maxlen=maxlen)
        self._last_key = ""

    def record(self, snap: Json) -> bool:
        key = change_key(snap)
        if key == self._last_key:
            return False
        self._last_key = key
        self._snaps.append(snap)
        return True

    def index(self, since: int = -1) -> list[Json]:
        """``{tick, time_s, busy, nodes}`` of each kept snapshot after tick ``since``."""
        return [
            {"tick": s["tick"], "time_s": s["time_s"], "busy": s["busy"], "nodes": s["nodes"]}
            for s in self._snaps
            if s["tick"] > since
        ]

    def at(self, tick: int) -> Json | None:
        """The snapshot showing the world as it was at ``tick``: the last kept one not after it."""
        best = None
        for snap in self._snaps:
            if snap["tick"] > tick:
                break
            best = snap
        return best

    def bounds(self) -> tuple[int, int] | None:
        return (self._snaps[0]["tick"], self._snaps[-1]["tick"]) if self._snaps else None

    def __len__(self) -> int:
        return len(self._snaps)


class ServedRobot:
    """A session, its tick loop, its timeline and its subscribers."""

    def __init__(
        self,
        session: Session,
        rate_hz: float = DEFAULT_RATE_HZ,
        timeline_length: int = TIMELINE_LENGTH,
        max_ticks: int = DEFAULT_MAX_TICKS,
    ) -> None:
        if rate_hz <= 0:
            raise ValueError("rate_hz must be positive")
        self.session = session
        # The script runner's rule in real time: triggers look at the world on every tick, and
        # work that never settles is stopped after the budget, with a sentence saying so.
        session.max_job_ticks = max_ticks
        self.period = 1.0 / rate_hz
        self.timeline = Timeline(timeline_length)
        self.subscribers: set[asyncio.Queue[Json]] = set()
        self.latest: Json = snapshot(session)
        self.timeline.record(self.latest)
        self._task: asyncio.Task[None] | None = None
        self.stats = {"ticks": 0, "started": 0.0, "tick_seconds": 0.0, "published": 0}

    # --- the loop -----------------------------------------------------------------------------
    def start(self) -> None:
        if self._task is None:
            self.stats["started"] = time.perf_counter()
            self._task = asyncio.get_running_loop().create_task(self._run(), name="lingua-ticks")

    async def stop(self) -> None:
        task, self._task = self._task, None
        if task is not None:
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await task

    async def _run(self) -> None:
        # Deadline scheduling: sleep to the next slot, not a fixed amount, so the rate holds even
        # when ticks take time; after a long stall, skip the missed slots instead of bursting.
        next_at = time.perf_counter()
        while True:
            self.step()
            next_at += self.period
            now = time.perf_counter()
            if next_at < now - self.period:
                next_at = now
            await asyncio.sleep(max(0.0, next_at - now))

    def step(self) -> Json:
        """One tick of the session, then publish. Also used directly by tests (no loop needed)."""
        began = time.perf_counter()
        self.session.tick()
        snap = snapshot(self.session)
        self.stats["tick_seconds"] += time.perf_counter() - began
        self.stats["ticks"] += 1
        self.latest = snap
        if self.timeline.record(snap):
            self.publish(snap)
        return snap

    # --- talking to it ------------------------------------------------------------------------
    def say(self, text: str) -> int:
        """Queue an utterance for the next tick; returns the tick that will handle it."""
        self.session.hear(text)
        return self.session.ticks + 1

    def directive(self, text: str) -> str | None:
        """Run an ``@directive`` now (between ticks) and note it in the transcript, as scripts do.

        Raises ``UsageError`` for a bad one (the caller turns it into a JSON error).
        """
        note = self.session.domain.directive(text)
        if note:
            self.session.transcript.append(Line("#", note))
        return note

    # --- watching it --------------------------------------------------------------------------
    def subscribe(self) -> asyncio.Queue[Json]:
        queue: asyncio.Queue[Json] = asyncio.Queue(maxsize=SUBSCRIBER_QUEUE)
        queue.put_nowait(self.latest)
        self.subscribers.add(queue)
        return queue

    def unsubscribe(self, queue: asyncio.Queue[Json]) -> None:
        self.subscribers.discard(queue)

    def publish(self, snap: Json) -> None:
        self.stats["published"] += 1
        for queue in list(self.subscribers):
            if queue.full():  # a slow reader loses its oldest frame, never the newest
                with contextlib.suppress(asyncio.QueueEmpty):
                    queue.get_nowait()
            queue.put_nowait(snap)

    def rate(self) -> dict[str, Any]:
        """Achieved tick rate and mean tick cost since start (for ``/api/health``)."""
        elapsed = time.perf_counter() - self.stats["started"] if self.stats["started"] else 0.0
        ticks = self.stats["ticks"]
        return {
            "target_hz": round(1.0 / self.period, 3),
            "achieved_hz": round(ticks / elapsed, 3) if elapsed > 0 else 0.0,
            "mean_tick_ms": round(1000 * self.stats["tick_seconds"] / ticks, 3) if ticks else 0.0,
            "ticks": ticks,
            "published": self.stats["published"],
            "subscribers": len(self.subscribers),
            "timeline": len(self.timeline),
        }
