"""The served robot: one ``Session`` ticked at a steady wall-clock rate, watched by any number of
subscribers.

Concurrency model. The session lives on its own thread, the *tick thread*: only that thread ever
touches it, so the tree is never changed while it is being ticked, and the robot's tick rate does
not depend on how many pages poll or stream (the web server's event loop runs on another thread).
Requests talk to the robot through a bounded command queue that the tick thread drains between
ticks, within a wall-time budget per tick (the rest waits for the next tick): an utterance is
queued and handled by the session's next tick, a directive runs between ticks and its answer comes
back through a future. Readers never touch the session: they read the latest ``Picture`` (immutable,
already encoded) and the append-only transcript log.

After each tick a picture is made; when what a person would see changed, it is kept in the
timeline (bounded in count and in bytes) and handed to every subscriber's queue; its JSON and its
event are encoded once, whoever reads them. A subscriber is a bounded queue that drops its oldest
event when full, so a slow or vanished browser tab can never hold the robot up.

Faults: a tick that raises (which the session's own isolation should already prevent) is logged and
counted and the loop goes on; ``health`` reports the last tick's age, the achieved rate over the
last seconds and the recent faults, so ``/api/health`` tells the truth.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import logging
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from lingua_bt.dialogue.faults import Fault, Faults
from lingua_bt.dialogue.session import Session
from lingua_bt.interfaces.web.snapshot import MethodsView, Picture, encode, picture

log = logging.getLogger(__name__)

DEFAULT_RATE_HZ = 20.0
DEFAULT_MAX_TICKS = 20_000  # a job busy this many ticks in a row is stopped, and the robot says so
TIMELINE_LENGTH = 500
TIMELINE_BYTES = 16 * 1024 * 1024
SUBSCRIBER_QUEUE = 16
MAX_PENDING = 64  # queued posts; more and the robot answers "busy"
BUDGET_SHARE = 0.5  # of a tick period, for handing queued commands to the session
RATE_WINDOW_S = 5.0


class Timeline:
    """The last distinct pictures, by tick: at most ``maxlen`` of them and ``max_bytes`` of
    JSON (a picture is kept only when it differs from the one before, so an idle robot does not
    push history out). Read from request threads, written by the tick thread: hence the lock."""

    def __init__(self, maxlen: int = TIMELINE_LENGTH, max_bytes: int = TIMELINE_BYTES) -> None:
        self.capacity, self.max_bytes = maxlen, max_bytes
        self._pictures: deque[Picture] = deque()
        self._sizes: deque[int] = deque()
        self.bytes = 0
        self._lock = threading.Lock()

    def record(self, pic: Picture) -> bool:
        with self._lock:
            if self._pictures and pic.same_view(self._pictures[-1]):
                return False
            # a part that did not change is the very same string as before: count it once
            before = self._pictures[-1].parts if self._pictures else {}
            size = sum(len(v) for k, v in pic.parts.items() if before.get(k) is not v)
            self._pictures.append(pic)
            self._sizes.append(size)
            self.bytes += size
            while len(self._pictures) > self.capacity or (
                self.bytes > self.max_bytes and len(self._pictures) > 1
            ):
                self._pictures.popleft()
                self.bytes -= self._sizes.popleft()
            return True

    def index(self, since: int = -1) -> list[dict[str, Any]]:
        """``{tick, time_s, busy, nodes}`` of each kept picture after tick ``since``."""
        with self._lock:
            kept = list(self._pictures)
        return [
            {"tick": p.tick, "time_s": p.time_s, "busy": p.busy, "nodes": p.nodes}
            for p in kept
            if p.tick > since
        ]

    def at(self, tick: int) -> Picture | None:
        """The picture showing the world as it was at ``tick``: the last kept one not after it."""
        with self._lock:
            kept = list(self._pictures)
        best = None
        for pic in kept:
            if pic.tick > tick:
                break
            best = pic
        return best

    def bounds(self) -> tuple[int, int] | None:
        with self._lock:
            if not self._pictures:
                return None
            return self._pictures[0].tick, self._pictures[-1].tick

    def __len__(self) -> int:
        return len(self._pictures)


class Busy(Exception):
    """The robot cannot take this command now (queue full, or no answer in time)."""


@dataclass
class Command:
    kind: str  # "say" | "directive" | "call"
    text: str = ""
    future: concurrent.futures.Future[Any] = field(default_factory=concurrent.futures.Future)
    call: Callable[[Session], Any] | None = None  # for "call": run on the tick thread


@dataclass(eq=False)  # by identity: each open event stream is its own subscriber
class Subscriber:
    queue: asyncio.Queue[Picture]
    loop: asyncio.AbstractEventLoop | None


class ServedRobot:
    """A session, its tick thread, its timeline and its subscribers."""

    def __init__(
        self,
        session: Session,
        rate_hz: float = DEFAULT_RATE_HZ,
        timeline_length: int = TIMELINE_LENGTH,
        timeline_bytes: int = TIMELINE_BYTES,
        max_ticks: int = DEFAULT_MAX_TICKS,
    ) -> None:
        if not rate_hz > 0:
            raise ValueError("rate_hz must be positive")
        self.session = session
        # The script runner's rule in real time: triggers look at the world on every tick, and
        # work that never settles is stopped after the budget, with a sentence saying so.
        session.max_job_ticks = max_ticks
        self.period = 1.0 / rate_hz
        self.timeline = Timeline(timeline_length, timeline_bytes)
        self.subscribers: set[Subscriber] = set()
        self._subscribers_lock = threading.Lock()  # changed on the server's loop, read here
        self.commands: deque[Command] = deque()  # in arrival order, at most MAX_PENDING
        self._commands_lock = threading.Lock()
        self.lines: list[str] = []  # the transcript, each line encoded once, append-only
        self.faults = Faults()
        self._methods = MethodsView()
        self._shown = 0  # transcript length of the last published picture
        self.latest: Picture = self._picture()
        self.timeline.record(self.latest)
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._recent: deque[tuple[float, float]] = deque()  # (finished at, seconds) per tick
        self.stats: dict[str, float] = {
            "ticks": 0,
            "started": 0.0,
            "tick_seconds": 0.0,
            "published": 0,
            "overruns": 0,
            "last_tick_at": 0.0,
        }

    # --- the loop -----------------------------------------------------------------------------
    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def start(self) -> None:
        if self._thread is None:
            self.stats["started"] = time.perf_counter()
            self._stop.clear()
            self._thread = threading.Thread(target=self._run, name="lingua-ticks", daemon=True)
            self._thread.start()

    async def stop(self) -> None:
        thread, self._thread = self._thread, None
        if thread is not None:
            self._stop.set()
            await asyncio.get_running_loop().run_in_executor(None, thread.join, 5.0)

    def _run(self) -> None:
        # Deadline scheduling: sleep to the next slot, not a fixed amount, so the rate holds even
        # when ticks take time; after a long stall, skip the missed slots instead of bursting.
        next_at = time.perf_counter()
        while not self._stop.is_set():
            try:
                self.step()
            except Exception as err:  # the loop never dies; the fault is logged and reported
                log.error("tick %d failed", self.session.ticks, exc_info=err)
                self.faults.add(Fault(self.session.ticks, "serving a tick", f"{err!r}"[:200]))
            next_at += self.period
            now = time.perf_counter()
            if next_at < now - self.period:
                next_at = now
            self._stop.wait(max(0.0, next_at - now))

    def step(self) -> Picture:
        """Hand queued commands over, tick the session once, then publish. Also called directly
        by tests (with no thread running), which keeps them deterministic."""
        began = time.perf_counter()
        self._drain(began + BUDGET_SHARE * self.period)
        self.session.tick()
        pic = self._picture()
        spent = time.perf_counter() - began
        self.latest = pic
        self._note_tick(spent)
        self._log_transcript()
        if self.timeline.record(pic):
            self._shown = pic.transcript_total
            self.publish(pic)
        return pic

    def _picture(self) -> Picture:
        return picture(self.session, self._methods, self._shown, len(self.commands))

    def _drain(self, deadline: float) -> None:
        """Run queued commands, in order, until the budget is spent (at least one per tick).

        At most one utterance per tick: its parsing happens in this tick's ``session.tick``, so
        a burst of posts is spread over ticks instead of stretching one."""
        first, heard = True, False
        while first or time.perf_counter() < deadline:
            first = False
            with self._commands_lock:
                if not self.commands or (heard and self.commands[0].kind == "say"):
                    return
                command = self.commands.popleft()
            if not command.future.set_running_or_notify_cancel():
                continue  # its request gave up waiting
            heard = heard or command.kind == "say"
            try:
                command.future.set_result(self._execute(command))
            except Exception as err:  # a refused directive, or a fault: back to the request
                command.future.set_exception(err)

    def _execute(self, command: Command) -> Any:
        if command.kind == "say":
            self.session.hear(command.text)
            return self.session.ticks + 1
        if command.call is not None:
            return command.call(self.session)
        return self.session.directive(command.text)

    def _note_tick(self, spent: float) -> None:
        now = time.perf_counter()
        self.stats["ticks"] += 1
        self.stats["tick_seconds"] += spent
        self.stats["last_tick_at"] = now
        if spent > self.period:
            self.stats["overruns"] += 1
        self._recent.append((now, spent))
        while self._recent and self._recent[0][0] < now - RATE_WINDOW_S:
            self._recent.popleft()

    def _log_transcript(self) -> None:
        transcript = self.session.transcript
        for line in transcript[len(self.lines) :]:
            self.lines.append(encode(line.to_dict()))

    # --- talking to it ------------------------------------------------------------------------
    def submit(
        self, kind: str, text: str = "", call: Callable[[Session], Any] | None = None
    ) -> concurrent.futures.Future[Any]:
        """Queue a command for the tick thread; ``Busy`` when too many are waiting."""
        command = Command(kind, text, call=call)
        with self._commands_lock:
            if len(self.commands) >= MAX_PENDING:
                raise Busy(f"The robot has {MAX_PENDING} messages waiting; try again shortly.")
            self.commands.append(command)
        return command.future

    def say(self, text: str) -> int:
        """Queue an utterance for the next tick; returns the tick that will handle it."""
        self.submit("say", text)
        return self.session.ticks + 1

    async def directive(self, text: str, timeout: float = 1.0) -> str | None:
        """Run an ``@directive`` between ticks and note it in the transcript, as scripts do
        (at once when no tick thread runs, as in tests that step the robot by hand). Raises
        ``UsageError`` for a bad one, ``Busy`` when the tick thread does not answer in time."""
        return await self.call(lambda session: session.directive(text), timeout, "directive")  # type: ignore[no-any-return]

    async def call(
        self, fn: Callable[[Session], Any], timeout: float = 1.0, kind: str = "call"
    ) -> Any:
        """``fn(session)`` on the tick thread, between ticks (anything that reads the tree or
        the world must: they change while a tick runs); at once when no tick thread runs."""
        if not self.running:
            return fn(self.session)
        future = self.submit(kind, call=fn)
        try:
            return await asyncio.wait_for(asyncio.wrap_future(future), timeout)  # type: ignore[no-any-return]
        except TimeoutError:
            future.cancel()  # not run later behind the person's back
            raise Busy("The robot did not answer in time; try again.") from None

    @property
    def pending(self) -> int:
        return len(self.commands)

    # --- watching it --------------------------------------------------------------------------
    def subscribe(self) -> asyncio.Queue[Picture]:
        """An event queue, holding the current picture's JSON at once."""
        events: asyncio.Queue[Picture] = asyncio.Queue(maxsize=SUBSCRIBER_QUEUE)
        events.put_nowait(self.latest)
        try:
            loop: asyncio.AbstractEventLoop | None = asyncio.get_running_loop()
        except RuntimeError:
            loop = None
        with self._subscribers_lock:
            self.subscribers.add(Subscriber(events, loop))
        return events

    def unsubscribe(self, events: asyncio.Queue[Picture]) -> None:
        with self._subscribers_lock:
            self.subscribers = {s for s in self.subscribers if s.queue is not events}

    def publish(self, pic: Picture) -> None:
        """Hand one picture to every subscriber (on its own event loop); the streams send its
        ``event``, framed once for all of them."""
        self.stats["published"] += 1
        with self._subscribers_lock:
            subscribers = list(self.subscribers)
        if not subscribers:
            return
        for sub in subscribers:
            if sub.loop is None:
                _offer(sub.queue, pic)
            else:
                with contextlib.suppress(RuntimeError):  # its loop has closed
                    sub.loop.call_soon_threadsafe(_offer, sub.queue, pic)

    # --- reporting ----------------------------------------------------------------------------
    def health(self) -> dict[str, Any]:
        """The truth about the loop: is it ticking, how fast lately, what went wrong."""
        now = time.perf_counter()
        recent = list(self._recent)
        window = now - recent[0][0] if len(recent) > 1 else 0.0
        achieved = (len(recent) - 1) / window if window > 0 else 0.0
        ticks = int(self.stats["ticks"])
        last = self.stats["last_tick_at"]
        age = now - last if last else None
        stalled = self._thread is not None and (
            not self._thread.is_alive() or age is None or age > max(2.0, 20 * self.period)
        )
        faults = [f.to_dict() for f in (*self.session.faults.recent, *self.faults.recent)]
        faults.sort(key=lambda f: f["tick"])
        return {
            "ok": not stalled,
            "loop": "stalled" if stalled else ("running" if self.running else "manual"),
            "target_hz": round(1.0 / self.period, 3),
            "achieved_hz": round(achieved, 3),
            "mean_tick_ms": round(1000 * sum(s for _, s in recent) / len(recent), 3)
            if recent
            else 0.0,
            "max_tick_ms": round(1000 * max((s for _, s in recent), default=0.0), 3),
            "ticks": ticks,
            "last_tick_age_s": round(age, 3) if age is not None else None,
            "overruns": int(self.stats["overruns"]),
            "published": int(self.stats["published"]),
            "subscribers": len(self.subscribers),
            "pending": self.pending + len(self.session.inbox),
            "timeline": len(self.timeline),
            "timeline_bytes": self.timeline.bytes,
            "faults": len(self.session.faults) + len(self.faults),
            "recent_faults": faults[-10:],
            "unsaved_lessons": len(self.session.unsaved),
        }


def _offer(events: asyncio.Queue[Picture], pic: Picture) -> None:
    """Put an event, dropping the oldest when the reader is slow (never the newest)."""
    if events.full():
        with contextlib.suppress(asyncio.QueueEmpty):
            events.get_nowait()
    events.put_nowait(pic)
