"""``lingua bench soak``: a long served session, then the server under load, against the targets.

Two parts, both on this machine only (the server listens on 127.0.0.1; every loop is bounded in
count and time and stops by itself):

1. **Growth.** A served tabletop robot learns the block-sorting lesson from an empty methods
   directory, then plays ``--turns`` more turns (the arm moving between the bin and the box,
   questions, unknown words, directives), stepped in process. Every 1,000 turns it measures the
   cost of an idle served step (tick + picture + publish), the process's RSS and the size of
   ``/api/state``. The world stays the same size, so any growth is the session's.
2. **Load.** The same robot is served by uvicorn with its real tick thread, while a separate
   process runs the clients: SSE viewers, polling clients and then chatting clients, plus one
   driver keeping the arm moving (so every tick changes the picture) and a set of bad requests
   (the repros of issue 10). It measures the robot's achieved tick rate, every request's latency,
   and afterwards the log's error records and whether every lesson is still on disk.

Tick costs are wall-clock figures and depend on the machine's load; the table says so.
"""

from __future__ import annotations

import argparse
import asyncio
import csv
import gc
import json
import logging
import multiprocessing
import os
import random
import shutil
import tempfile
import threading
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from lingua_bt.dialogue.script import read_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.interfaces.web.robot import ServedRobot

LESSON = resources.files("lingua_bt") / "examples" / "tabletop" / "scripts" / "teach_sort.txt"
LEARNED = ("pick_up", "put_in", "put_away")
# One cycle of turns: the arm moves, talks, fails and is corrected, and the world keeps its size
# (the learned pick_up takes blocks from the table only, so the sorted blocks stay where they are).
TURNS = (
    "move to the bin",
    "what are you doing?",
    "move to the box",
    "how do you put the block away?",
    "frobnicate the block",
    "move home",
    "@advance 2s",
    "close your gripper",
    "open your gripper",
    "never mind",
)
BAD_REQUESTS: tuple[tuple[str, str, bytes, dict[str, str]], ...] = (
    ("POST", "/api/directive", b'{"text": "@advance 1e9s"}', {}),
    ("POST", "/api/directive", b'{"text": "@advance infs"}', {}),
    ("POST", "/api/directive", b'{"text": "@spawn block at=nan,nan"}', {}),
    ("POST", "/api/directive", b'{"text": "@spawn block in=box"}', {}),
    ("POST", "/api/say", b'{"text": "move home \\ud800"}', {}),
    ("POST", "/api/say", b"[" * 1000 + b"]" * 1000, {}),
    ("POST", "/api/say", b'{"text": "\\u001b[31mred"}', {"content-type": "Application/JSON"}),
    ("GET", "/api/state", b"", {"host": "evil.example"}),
    ("POST", "/api/say", b'{"text": "hi"}', {"x-forwarded-for": "10.1.2.3"}),
)


# --- part 1: growth -------------------------------------------------------------------------
@dataclass
class Checkpoint:
    turn: int
    step_ms: float
    rss_mb: float
    state_kb: float
    transcript: int
    timeline: int


def rss_mb() -> float:
    try:
        import psutil

        return float(psutil.Process().memory_info().rss) / 2**20
    except ImportError:  # pragma: no cover - psutil comes with the bench extra
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def play(robot: ServedRobot, text: str, max_steps: int = 3000) -> None:
    """One turn, as the page would post it, stepped until the robot is idle or waiting."""
    if text.startswith("@"):
        robot.session.directive(text)
    else:
        robot.say(text)
    robot.step()
    for _ in range(max_steps):
        if not robot.session.busy and not robot.pending and not robot.session.inbox:
            break
        robot.step()


def idle_step_ms(robot: ServedRobot, samples: int = 200) -> float:
    """The median cost of a served step while nothing happens (the floor a session adds)."""
    times = []
    for _ in range(samples):
        began = time.perf_counter()
        robot.step()
        times.append(time.perf_counter() - began)
    times.sort()
    return 1000 * times[len(times) // 2]


def checkpoint(robot: ServedRobot, turn: int) -> Checkpoint:
    gc.collect()
    return Checkpoint(
        turn,
        idle_step_ms(robot),
        rss_mb(),
        len(robot.latest.json()) / 1024,
        len(robot.session.transcript),
        len(robot.timeline),
    )


def growth(robot: ServedRobot, turns: int, every: int = 1000) -> list[Checkpoint]:
    for line in read_script(LESSON.read_text(encoding="utf-8").splitlines()):
        play(robot, line.text)
    points = [checkpoint(robot, 0)]
    for turn in range(1, turns + 1):
        play(robot, TURNS[turn % len(TURNS)])
        if turn % every == 0 or turn == turns:
            points.append(checkpoint(robot, turn))
    return points


# --- part 2: load ---------------------------------------------------------------------------
@dataclass
class Phase:
    name: str
    hz: float = 0.0
    requests: int = 0
    refused: int = 0
    slow: int = 0  # answered or refused after more than a second
    max_latency_s: float = 0.0
    events: int = 0
    dropped: int = 0  # connections that ended with no answer
    errors: list[str] = field(default_factory=list)


async def _clients(url: str, plan: dict[str, Any]) -> dict[str, Any]:
    """The load: viewers, pollers, chatters, a driver and the bad requests, for ``seconds``.

    aiohttp (a C-accelerated client) keeps the load generator much cheaper than the server it
    measures; with a slower client the figures would be the client's."""
    import aiohttp

    stop_at = time.monotonic() + plan["seconds"]
    out: dict[str, Any] = {"requests": 0, "refused": 0, "slow": 0, "max": 0.0, "events": 0}
    out["dropped"] = 0
    out["errors"] = []

    async def request(
        http: aiohttp.ClientSession, method: str, path: str, what: str, **kw: Any
    ) -> bytes | None:
        """One request, timed from send to the last byte; its answer, or None for no answer."""
        started = time.monotonic()
        body = None
        try:
            async with http.request(method, path, **kw) as r:
                body = await r.read()
                status = r.status
        except (aiohttp.ClientError, asyncio.TimeoutError):
            out["dropped"] += 1
        spent = time.monotonic() - started
        out["requests"] += 1
        out["max"] = max(out["max"], spent)
        out["slow"] += spent > 1.0
        if body is not None and status >= 400:
            out["refused"] += 1
            try:
                assert isinstance(json.loads(body)["error"]["kind"], str)
            except Exception:
                out["errors"].append(f"{what}: {status} without the JSON error shape")
            if status >= 500 and status != 503:
                out["errors"].append(f"{what}: {status}")
        return body if body is not None and status < 400 else None

    connector = aiohttp.TCPConnector(limit=0, keepalive_timeout=2)  # under the server's 5 s
    timeout = aiohttp.ClientTimeout(total=None, sock_read=15)
    async with aiohttp.ClientSession(url, connector=connector, timeout=timeout) as http:

        async def viewer() -> None:
            marker, carry = b"event: snapshot", b""
            try:
                async with http.get("/api/events") as events:
                    async for chunk in events.content.iter_any():
                        data = carry + chunk
                        out["events"] += data.count(marker)
                        carry = data[-(len(marker) - 1) :]
                        if time.monotonic() > stop_at:
                            return
            except (aiohttp.ClientError, asyncio.TimeoutError) as err:
                out["errors"].append(f"viewer: {type(err).__name__}")

        async def poller(index: int) -> None:
            """Polls once a second, as a page without event streams would: the state, or the
            transcript lines it has not seen yet."""
            await asyncio.sleep(random.random())
            seen = 0
            while time.monotonic() < stop_at:
                path = "/api/state" if index % 2 else f"/api/transcript?since={seen}"
                body = await request(http, "GET", path, "poll")
                if body is not None and not index % 2:
                    seen = json.loads(body)["total"]
                await asyncio.sleep(1.0)

        async def chatter() -> None:
            await asyncio.sleep(2 * random.random())
            while time.monotonic() < stop_at:
                text = random.choice(TURNS[1:6]) if random.random() < 0.5 else "move home"
                path = "/api/directive" if text.startswith("@") else "/api/say"
                await request(http, "POST", path, "chat", json={"text": text})
                await asyncio.sleep(2.0)

        async def driver() -> None:
            moves = ("move to the bin", "move to the box")  # the arm is always on its way
            n = 0
            while time.monotonic() < stop_at:
                await request(http, "POST", "/api/say", "driver", json={"text": moves[n % 2]})
                n += 1
                await asyncio.sleep(1.0)

        async def bad() -> None:
            for method, path, body, headers in BAD_REQUESTS:
                hdrs = {"content-type": "application/json", **headers}
                what = f"{method} {path} {body[:30]!r}"
                await request(http, method, path, what, data=body or None, headers=hdrs)

        tasks = [viewer() for _ in range(plan["viewers"])]
        tasks += [poller(i) for i in range(plan["pollers"])]
        tasks += [chatter() for _ in range(plan["chatters"])]
        tasks += [driver(), bad()] if plan["drive"] else []
        await asyncio.gather(*tasks)
    return out


def _client_process(url: str, plan: dict[str, Any], results: Any) -> None:
    results.put(asyncio.run(_clients(url, plan)))


class _ErrorCounter(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.ERROR)
        self.records: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append(f"{record.name}: {record.getMessage()}")


def load(robot: ServedRobot, phases: list[tuple[str, dict[str, Any]]]) -> list[Phase]:
    import uvicorn

    from lingua_bt.interfaces.web.app import create_app
    from lingua_bt.interfaces.web.security import Exposure
    from lingua_bt.interfaces.web.serving import config, raise_fd_limit

    raise_fd_limit()
    exposure = Exposure.for_host("127.0.0.1")
    app = create_app(robot, allowed_hosts=exposure.allowed_hosts())
    server = uvicorn.Server(config(app, exposure, 0, log_level="error"))
    thread = threading.Thread(target=lambda: asyncio.run(server.serve()), daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("the soak server did not start")
        time.sleep(0.05)
    url = f"http://127.0.0.1:{server.servers[0].sockets[0].getsockname()[1]}"
    out = []
    context = multiprocessing.get_context("spawn")
    try:
        for name, plan in phases:
            results = context.Queue()
            clients = context.Process(target=_client_process, args=(url, plan, results))
            clients.start()
            time.sleep(2.0)  # connections open, streams start
            ticks0, t0 = robot.stats["ticks"], time.perf_counter()
            clients.join(timeout=plan["seconds"] + 60)
            ticks1, t1 = robot.stats["ticks"], time.perf_counter()
            got: dict[str, Any] = {"errors": ["the clients sent no result"]}
            if not results.empty():
                got = results.get(timeout=10)
            if clients.is_alive():
                clients.kill()
            phase = Phase(name, (ticks1 - ticks0) / (t1 - t0))
            phase.requests = got.get("requests", 0)
            phase.refused = got.get("refused", 0)
            phase.slow = got.get("slow", 0)
            phase.max_latency_s = got.get("max", 0.0)
            phase.events = got.get("events", 0)
            phase.dropped = got.get("dropped", 0)
            phase.errors = got.get("errors", [])
            out.append(phase)
    finally:
        server.should_exit = True
        thread.join(timeout=15)
    return out


# --- the command ----------------------------------------------------------------------------
def run(args: argparse.Namespace, console: Console) -> int:
    turns = 1000 if args.quick else args.turns
    seconds = 6 if args.quick else args.seconds
    errors = _ErrorCounter()
    logging.getLogger().addHandler(errors)
    tmp = Path(tempfile.mkdtemp(prefix="lingua-soak-"))
    try:
        methods = tmp / "methods"
        robot = ServedRobot(Session.open(Tabletop(), methods), rate_hz=args.rate)
        console.print(f"Growth: the lesson, then {turns:,} turns …", highlight=False)
        points = growth(robot, turns)
        console.print("Load: a real server, clients in another process …", highlight=False)
        base = {"seconds": seconds, "drive": True}
        phases = load(
            robot,
            [
                (
                    f"{args.viewers} SSE viewers + {args.pollers} polling",
                    {**base, "viewers": args.viewers, "pollers": args.pollers, "chatters": 0},
                ),
                (
                    f"… + {args.chatters} chatting",
                    {
                        **base,
                        "viewers": args.viewers,
                        "pollers": args.pollers,
                        "chatters": args.chatters,
                    },
                ),
            ],
        )
        on_disk = Session.open(Tabletop(), methods)
        kept = [label for label in LEARNED if label in on_disk.methods]
        lost = len(LEARNED) - len(kept) + len(on_disk.load_errors) + len(robot.session.unsaved)
        faults = len(robot.session.faults) + len(robot.faults)
    finally:
        logging.getLogger().removeHandler(errors)
        shutil.rmtree(tmp, ignore_errors=True)
    out = Path(args.out)
    write_csv(out / "soak.csv", points, phases)
    console.print(growth_table(points))
    console.print(load_table(phases))
    console.print(targets(points, phases, errors.records, faults, lost, args.rate))
    console.print(f"CSV written to {out / 'soak.csv'}", markup=False)
    return 0


def write_csv(path: Path, points: list[Checkpoint], phases: list[Phase]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh)
        out.writerow(["part", "turn_or_phase", "step_ms", "rss_mb", "state_kb", "hz", "max_s"])
        for p in points:
            row = [p.turn, f"{p.step_ms:.3f}", f"{p.rss_mb:.1f}", f"{p.state_kb:.1f}", "", ""]
            out.writerow(["growth", *row])
        for ph in phases:
            out.writerow(["load", ph.name, "", "", "", f"{ph.hz:.2f}", f"{ph.max_latency_s:.3f}"])


def growth_table(points: list[Checkpoint]) -> Table:
    table = Table(title="Growth of a served session (idle step: median of 200; wall clock)")
    for column in ("turn", "idle step ms", "RSS MB", "/api/state KB", "transcript", "timeline"):
        table.add_column(column, justify="right")
    for p in points:
        table.add_row(
            f"{p.turn:,}",
            f"{p.step_ms:.2f}",
            f"{p.rss_mb:.1f}",
            f"{p.state_kb:.1f}",
            f"{p.transcript:,}",
            f"{p.timeline:,}",
        )
    return table


def load_table(phases: list[Phase]) -> Table:
    table = Table(title="The served robot under load (clients in another process)")
    columns = ("clients", "tick Hz", "requests", "refused", "no answer", "> 1 s", "max s", "events")
    for column in columns:
        table.add_column(column, justify="right")
    for ph in phases:
        table.add_row(
            ph.name,
            f"{ph.hz:.1f}",
            f"{ph.requests:,}",
            f"{ph.refused:,}",
            str(ph.dropped),
            str(ph.slow),
            f"{ph.max_latency_s:.2f}",
            f"{ph.events:,}",
        )
    return table


def targets(
    points: list[Checkpoint],
    phases: list[Phase],
    log_errors: list[str],
    faults: int,
    lost: int,
    rate: float,
) -> Table:
    first, last = points[0], points[-1]
    per_k = (last.rss_mb - first.rss_mb) / max(1, last.turn / 1000)
    cost = last.step_ms / first.step_ms if first.step_ms else 0.0
    bad = [e for ph in phases for e in ph.errors]
    rows = [
        (
            f"served tick cost at turn {last.turn:,} ≤ 2× turn 0",
            f"{first.step_ms:.2f} → {last.step_ms:.2f} ms ({cost:.2f}×)",
            cost <= 2.0,
        ),
        ("RSS growth ≤ 20 MB per 1,000 turns", f"{per_k:.1f} MB", per_k <= 20.0),
    ]
    # the load is the first phase; the chatting clients come on top of it
    for n, ph in enumerate(phases):
        beyond = " (beyond the target's load)" if n else ""
        rows += [
            (
                f"tick rate ≥ 18 Hz at {rate:g} Hz, {ph.name}{beyond}",
                f"{ph.hz:.1f} Hz",
                ph.hz >= 18.0,
            ),
            (
                f"every request answered or refused within 1 s, {ph.name}{beyond}",
                f"{ph.slow} of {ph.requests:,} over; max {ph.max_latency_s:.2f} s",
                ph.slow == 0,
            ),
        ]
    rows += [
        (
            "every error is the documented JSON",
            f"{len(bad)} not" + (f" ({bad[0]})" if bad else ""),
            not bad,
        ),
        (
            "zero tracebacks (log errors, faults)",
            f"{len(log_errors)} logged, {faults} faults",
            not log_errors and not faults,
        ),
        ("zero lost lessons", f"{lost} lost of {len(LEARNED)}", lost == 0),
    ]
    table = Table(title="Issue 10 targets")
    for column in ("target", "measured", "met"):
        table.add_column(column)
    for name, measured, met in rows:
        table.add_row(name, measured, "[green]met[/]" if met else "[red]not met[/]")
    return table
