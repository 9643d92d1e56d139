"""One real uvicorn server on an ephemeral loopback port, its tick loop running in real time."""

from __future__ import annotations

import asyncio
import json
import threading
import time
from collections.abc import Iterator

import httpx
import pytest
import uvicorn

from lingua_bt.interfaces.web.app import RateLimiter, allowed_hosts_for, create_app
from lingua_bt.interfaces.web.robot import ServedRobot
from lingua_bt.interfaces.web.security import Exposure
from lingua_bt.interfaces.web.serving import config


class ServerThread:
    """uvicorn in a thread on 127.0.0.1:0, configured as ``lingua serve`` is (the guarded
    protocol included); ``url`` once it is up, stopped by ``stop``."""

    def __init__(self, app, exposure: Exposure | None = None) -> None:  # type: ignore[no-untyped-def]
        self.server = uvicorn.Server(config(app, exposure or Exposure(), 0))
        self.thread = threading.Thread(target=lambda: asyncio.run(self.server.serve()), daemon=True)

    def start(self, timeout: float = 10.0) -> str:
        self.thread.start()
        deadline = time.monotonic() + timeout
        while not self.server.started:
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise RuntimeError("the server did not start")
            time.sleep(0.02)
        port = self.server.servers[0].sockets[0].getsockname()[1]
        return f"http://127.0.0.1:{port}"

    def stop(self) -> None:
        self.server.should_exit = True
        self.thread.join(timeout=10)


@pytest.fixture
def live_server(learner: ServedRobot) -> Iterator[str]:
    # a fast tick rate keeps the test short; the loop is the real one
    learner.period = 1.0 / 200
    # the test types faster than a person: the post rate limit (tested in process) is lifted
    app = create_app(
        learner,
        allowed_hosts=allowed_hosts_for("127.0.0.1"),
        limiter=RateLimiter(per_second=1000, burst=1000),
    )
    server = ServerThread(app)
    url = server.start()
    try:
        yield url
    finally:
        server.stop()
    assert not server.thread.is_alive()


def wait_idle(http: httpx.Client, after_tick: int, timeout: float = 10.0) -> None:
    """Wait, as a person would, until the robot has handled what was posted (a snapshot newer than
    ``after_tick``) and is idle or waiting for an answer."""
    deadline = time.monotonic() + timeout
    while True:
        state = http.get("/api/state").json()
        if state["tick"] > after_tick and not state["busy"] and not state["pending"]:
            return
        assert time.monotonic() < deadline, http.get("/api/transcript").json()
        time.sleep(0.02)


def test_real_server_sorts_blocks_and_streams(live_server: str, dialogue, is_sorted) -> None:  # type: ignore[no-untyped-def]
    with httpx.Client(base_url=live_server, timeout=5) as http:
        assert http.get("/").status_code == 200
        # a watcher tab that goes away must not stop the robot
        with http.stream("GET", "/api/events") as events:
            first = next(line for line in events.iter_lines() if line.startswith("data: "))
            assert json.loads(first[6:])["domain"] == "tabletop"
        for line in dialogue:
            path = "/api/directive" if line.startswith("@") else "/api/say"
            posted = http.post(path, json={"text": line})
            assert posted.status_code in (200, 202)
            wait_idle(http, posted.json()["tick"])
        deadline = time.monotonic() + 20
        while not is_sorted(http.get("/api/world").json()):
            assert time.monotonic() < deadline, http.get("/api/transcript").json()
            time.sleep(0.05)
        health = http.get("/api/health").json()
        assert health["ticks"] > 50 and health["achieved_hz"] > 20
        bad = http.post("/api/say", content=b"{oops", headers={"content-type": "application/json"})
        assert bad.status_code == 400 and bad.json()["error"]["kind"] == "MalformedJSON"
        assert http.get("/api/state").status_code == 200  # still serving after the bad post
