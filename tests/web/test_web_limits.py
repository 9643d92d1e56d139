"""The real server's connection-level limits, on an ephemeral loopback port (issue 10): slow heads
and bodies are cut off, connections are capped, errors are JSON, proxies are not trusted, and the
tick loop survives a fault and reports it. Limits are lowered for the test so it stays short."""

from __future__ import annotations

import json
import socket
import time
from collections.abc import Iterator
from urllib.parse import urlparse

import httpx
import pytest
from test_web_server import ServerThread

from lingua_bt.interfaces.web import security
from lingua_bt.interfaces.web.app import RateLimiter, allowed_hosts_for, create_app
from lingua_bt.interfaces.web.robot import ServedRobot
from lingua_bt.interfaces.web.serving import GuardedH11Protocol


@pytest.fixture
def served(
    robot: ServedRobot, monkeypatch: pytest.MonkeyPatch
) -> Iterator[tuple[str, ServedRobot]]:
    monkeypatch.setattr(GuardedH11Protocol, "header_timeout", 0.5)
    monkeypatch.setattr(GuardedH11Protocol, "max_connections", 6)
    monkeypatch.setattr(security, "BODY_TIMEOUT_S", 0.5)
    robot.period = 1.0 / 50
    app = create_app(
        robot, allowed_hosts=allowed_hosts_for("127.0.0.1"), limiter=RateLimiter(0.001, 2)
    )
    server = ServerThread(app)
    url = server.start()
    try:
        yield url, robot
    finally:
        server.stop()


def connect(url: str) -> socket.socket:
    parts = urlparse(url)
    sock = socket.create_connection((parts.hostname, parts.port), timeout=10)
    return sock


def read_all(sock: socket.socket) -> bytes:
    chunks = []
    while True:
        try:
            chunk = sock.recv(65536)
        except (ConnectionResetError, TimeoutError):
            break
        if not chunk:
            break
        chunks.append(chunk)
    return b"".join(chunks)


def json_body(raw: bytes) -> dict:
    head, _, body = raw.partition(b"\r\n\r\n")
    assert b"application/json" in head.lower(), head
    return json.loads(body)  # type: ignore[no-any-return]


def test_a_slow_request_head_is_cut_off(served: tuple[str, ServedRobot]) -> None:
    url, _ = served
    with connect(url) as sock:
        sock.sendall(b"GET /api/state HTTP/1.1\r\nHost: 127.0.0")  # and nothing more
        began = time.monotonic()
        assert read_all(sock) == b""  # closed by the server ...
        assert time.monotonic() - began < 8  # ... after its head deadline, not never


def test_a_slow_body_gets_a_json_408(served: tuple[str, ServedRobot]) -> None:
    url, _ = served
    with connect(url) as sock:
        sock.sendall(
            b"POST /api/say HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
            b'Content-Length: 40\r\n\r\n{"text": '
        )
        raw = read_all(sock)
    assert raw.startswith(b"HTTP/1.1 408")
    assert json_body(raw)["error"]["kind"] == "RequestTimeout"


def test_connections_past_the_cap_get_a_json_503(served: tuple[str, ServedRobot]) -> None:
    url, _ = served
    idle = [connect(url) for _ in range(6)]
    try:
        time.sleep(0.1)
        with connect(url) as extra:
            raw = read_all(extra)
        assert raw.startswith(b"HTTP/1.1 503") and json_body(raw)["error"]["kind"] == "Busy"
    finally:
        for sock in idle:
            sock.close()
    deadline = time.monotonic() + 5
    while True:  # the idle ones were closed by their deadline: the server answers again
        try:
            if httpx.get(f"{url}/api/health", timeout=2).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        assert time.monotonic() < deadline
        time.sleep(0.1)


def test_malformed_http_and_a_bad_host_are_json(served: tuple[str, ServedRobot]) -> None:
    url, _ = served
    with connect(url) as sock:
        sock.sendall(b"NOT HTTP AT ALL\r\n\r\n")
        raw = read_all(sock)
    assert raw.startswith(b"HTTP/1.1 400") and json_body(raw)["error"]["kind"] == "BadRequest"
    evil = httpx.get(f"{url}/api/state", headers={"host": "evil.example"})
    assert evil.status_code == 400 and evil.json()["error"]["kind"] == "BadHost"


def test_forwarded_for_does_not_dodge_the_rate_limit(served: tuple[str, ServedRobot]) -> None:
    url, _ = served
    codes = [
        httpx.post(
            f"{url}/api/say",
            json={"text": "move home"},
            headers={"x-forwarded-for": f"10.0.0.{n}"},  # a header, never a route
        ).status_code
        for n in range(4)
    ]
    assert codes == [202, 202, 429, 429]


def test_the_loop_survives_a_fault_and_health_tells(
    served: tuple[str, ServedRobot], monkeypatch: pytest.MonkeyPatch
) -> None:
    url, robot = served
    real = robot.session.tick
    calls = {"n": 0}

    def tick_once_broken() -> None:
        calls["n"] += 1
        if calls["n"] == 3:
            raise RuntimeError("a tick that raises")
        real()

    monkeypatch.setattr(robot.session, "tick", tick_once_broken)
    deadline = time.monotonic() + 10
    while True:
        health = httpx.get(f"{url}/api/health").json()
        if health["ticks"] > 20 and health["faults"]:
            break
        assert time.monotonic() < deadline, health
        time.sleep(0.05)
    assert health["ok"] is True and health["loop"] == "running" and health["achieved_hz"] > 0
    assert "a tick that raises" in health["recent_faults"][0]["error"]
    began = time.monotonic()
    note = httpx.post(f"{url}/api/directive", json={"text": "@spawn block color=red on=table"})
    assert note.status_code == 200 and time.monotonic() - began < 1.0 + 0.5  # answered promptly
