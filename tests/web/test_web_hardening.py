"""The served robot against the requests that used to stop it or poison its state (issue 10), in
process: every request is answered with the documented JSON, and the robot goes on."""

from __future__ import annotations

import json
import math

import pytest
from starlette.testclient import TestClient

from lingua_bt.errors import UsageError
from lingua_bt.interfaces.web import robot as robot_module
from lingua_bt.interfaces.web.app import RateLimiter, create_app
from lingua_bt.interfaces.web.robot import ServedRobot
from lingua_bt.interfaces.web.security import Exposure
from lingua_bt.interfaces.web.snapshot import encode

JSON = {"content-type": "application/json"}


def strict(text: str) -> object:
    """Parse JSON as a browser does: NaN and Infinity are not JSON."""

    def refuse(name: str) -> float:
        raise ValueError(f"{name} in JSON")

    return json.loads(text, parse_constant=refuse)


def error_of(response) -> dict:  # type: ignore[no-untyped-def]
    body = response.json()
    assert set(body) == {"error"} and set(body["error"]) == {"kind", "message"}
    return body["error"]


def all_views_answer(client: TestClient) -> None:
    for path in ("/api/state", "/api/tree", "/api/world", "/api/methods", "/api/transcript"):
        response = client.get(path)
        assert response.status_code == 200, path
        strict(response.text)
    index = client.get("/api/timeline").json()
    for entry in index["ticks"]:
        assert client.get(f"/api/timeline/{entry['tick']}").status_code == 200


@pytest.mark.parametrize(
    "text", ["@advance 1e9s", "@advance infs", "@advance nans", "@advance -5s"]
)
def test_an_unbounded_advance_is_refused_at_once(client: TestClient, text: str) -> None:
    response = client.post("/api/directive", json={"text": text})
    assert response.status_code == 400 and error_of(response)["kind"] == UsageError.kind


def test_a_lone_surrogate_never_poisons_the_state(client: TestClient, robot: ServedRobot) -> None:
    body = b'{"text": "move home \\ud800"}'  # valid JSON, not encodable as UTF-8
    assert client.post("/api/say", content=body, headers=JSON).status_code == 202
    for _ in range(5):
        robot.step()
    all_views_answer(client)
    assert client.get("/api/transcript").json()["lines"][0]["text"] == "move home \ufffd"


def test_escapes_and_controls_are_cleaned(client: TestClient, robot: ServedRobot) -> None:
    body = json.dumps({"text": "move \x1b[31mhome\x1b[0m\x07"}).encode()
    assert client.post("/api/say", content=body, headers=JSON).status_code == 202
    robot.step()
    assert client.get("/api/transcript").json()["lines"][0]["text"] == "move home"


def test_nan_never_reaches_a_snapshot(
    client: TestClient, robot: ServedRobot, monkeypatch: pytest.MonkeyPatch
) -> None:
    bad = client.post("/api/directive", json={"text": "@spawn block at=nan,nan"})
    assert bad.status_code == 400 and "finite" in error_of(bad)["message"]
    real = robot.session.domain.state
    monkeypatch.setattr(
        robot.session.domain, "state", lambda: {**real(), "objects": [{"x": math.nan}]}
    )
    robot.step()  # a NaN from anywhere else still becomes null
    assert strict(client.get("/api/world").text)["objects"] == [{"x": None}]  # type: ignore[index]
    assert encode([math.inf, 1.5]) == "[null,1.5]"


def test_deep_json_is_a_json_error(client: TestClient) -> None:
    response = client.post("/api/say", content=b"[" * 1000 + b"]" * 1000, headers=JSON)
    assert response.status_code == 400 and error_of(response)["kind"] == "MalformedJSON"


@pytest.mark.parametrize(
    "media", ["Application/JSON", "application/json; charset=utf-8", "APPLICATION/JSON;x=1"]
)
def test_media_types_are_case_insensitive(client: TestClient, media: str) -> None:
    response = client.post(
        "/api/say", content=b'{"text": "move home"}', headers={"content-type": media}
    )
    assert response.status_code == 202


def test_a_full_queue_answers_busy(client: TestClient, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(robot_module, "MAX_PENDING", 2)
    app_robot = ServedRobot(client.app.state.robot.session)  # type: ignore[attr-defined]
    app = create_app(app_robot, run_loop=False, limiter=RateLimiter(1000, 1000))
    with TestClient(app) as busy:
        codes = [busy.post("/api/say", json={"text": "move home"}).status_code for _ in range(3)]
        assert codes == [202, 202, 503]
        assert error_of(busy.post("/api/say", json={"text": "x"}))["kind"] == "Busy"


def test_an_internal_error_is_json_too(robot: ServedRobot, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken() -> dict:
        raise KeyError("a bug")

    monkeypatch.setattr(robot, "health", broken)
    app = create_app(robot, run_loop=False)
    with TestClient(app, raise_server_exceptions=False) as client:
        response = client.get("/api/health")
        assert response.status_code == 500 and error_of(response)["kind"] == "Internal"


def test_health_reports_faults(
    robot: ServedRobot, client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    def physics(dt: float) -> None:
        raise ValueError("bad physics")

    monkeypatch.setattr(robot.session.domain, "physics", physics)
    robot.step()
    health = client.get("/api/health").json()
    assert health["ok"] is True and health["loop"] == "manual"
    assert (
        health["faults"] == 1 and "ValueError: bad physics" in health["recent_faults"][0]["error"]
    )


def test_rate_limit_buckets_are_evicted_oldest_first() -> None:
    limiter = RateLimiter(per_second=0.0001, burst=1, max_clients=3)
    assert limiter.allow("flooder") and not limiter.allow("flooder")
    for client in ("b", "c"):
        assert limiter.allow(client)
    assert not limiter.allow("flooder")  # still empty, and now the most recent
    for client in ("d", "e"):  # new addresses push out the least recently seen ones ...
        assert limiter.allow(client)
    assert not limiter.allow("flooder")  # ... not the active one, and not everyone at once
    assert len(limiter) == 3


def test_beyond_loopback_needs_the_flag_and_a_token(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("LINGUA_TOKEN", raising=False)
    with pytest.raises(UsageError, match="--allow-remote"):
        Exposure.for_host("0.0.0.0")
    with pytest.raises(UsageError, match="--allow-remote"):
        Exposure.for_host("my-laptop.example")
    remote = Exposure.for_host("0.0.0.0", allow_remote=True)
    assert remote.token and len(remote.token) >= 16 and remote.warnings()
    assert remote.allowed_hosts() is None  # the token guards instead of the Host header
    local = Exposure.for_host("127.0.0.1")
    assert local.token is None and local.allowed_hosts() and not local.warnings()
    with pytest.raises(UsageError, match="at least 16"):
        Exposure.for_host("0.0.0.0", allow_remote=True, token="short")
    with pytest.raises(UsageError, match="IP address"):
        Exposure.for_host("127.0.0.1", trusted_proxy="proxy.example")


def test_every_request_needs_the_token(robot: ServedRobot) -> None:
    token = "s3cret-token-0123456789"
    app = create_app(robot, run_loop=False, token=token)
    with TestClient(app) as client:
        for path in ("/", "/api/state", "/static/app.js"):
            refused = client.get(path)
            assert refused.status_code == 401 and error_of(refused)["kind"] == "Unauthorized"
        assert client.get("/api/state?token=wrong-token-0000000").status_code == 401
        bearer = {"authorization": f"Bearer {token}"}
        assert client.get("/api/state", headers=bearer).status_code == 200
        page = client.get(f"/?token={token}")  # the page, opened from the printed URL ...
        assert page.status_code == 200 and "HttpOnly" in page.headers["set-cookie"]
        assert client.get("/api/state").status_code == 200  # ... and its requests, by cookie
        assert client.post("/api/say", json={"text": "move home"}).status_code == 202


def test_per_tick_work_does_not_grow_with_the_session(
    robot: ServedRobot, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Counted, not timed: the picture a tick builds stays the same size however long the
    transcript, the timeline stays within its bytes, and each change is encoded once whatever
    the number of subscribers."""

    def turn(text: str) -> None:
        robot.say(text)
        for _ in range(30):
            robot.step()

    turn("what are you doing?")
    early = len(robot.latest.json()) - len(robot.latest.parts["transcript"])
    for n in range(150):
        turn("frobnicate the block" if n % 2 else "what are you doing?")
    late = len(robot.latest.json()) - len(robot.latest.parts["transcript"])
    assert len(robot.session.transcript) > 300
    assert abs(late - early) < 50  # only the tick counter's digits
    assert robot.timeline.bytes <= robot.timeline.max_bytes
    queues = [robot.subscribe() for _ in range(20)]
    robot.say("move home")
    robot.step()
    assert all(q.qsize() == 2 for q in queues)  # the current picture, then the new one
    for q in queues:
        q.get_nowait()
    new = [q.get_nowait() for q in queues]
    assert all(p is new[0] for p in new)  # one picture for all twenty ...
    assert all(p.event is new[0].event for p in new)  # ... and its event framed once


def test_a_burst_of_posts_is_spread_over_ticks_in_order(
    client: TestClient, robot: ServedRobot
) -> None:
    for text in ("move home", "what are you doing?"):
        assert client.post("/api/say", json={"text": text}).status_code == 202
    robot.submit("directive", "@spawn block color=red on=table")
    assert client.post("/api/say", json={"text": "stop"}).status_code == 202
    heard = []
    for _ in range(3):
        robot.step()  # one utterance per tick; the directive keeps its place in the queue
        heard.append([line.text for line in robot.session.transcript if line.speaker in "H#"])
    assert heard == [
        ["move home"],
        ["move home", "what are you doing?", "(a red block appears on the table)"],
        ["move home", "what are you doing?", "(a red block appears on the table)", "stop"],
    ]
