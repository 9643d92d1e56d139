"""The JSON API, in process (Starlette's TestClient; the robot is stepped by hand)."""

from __future__ import annotations

import json

import pytest
from starlette.testclient import TestClient

from lingua_bt.errors import UsageError
from lingua_bt.interfaces.web.app import RateLimiter, create_app
from lingua_bt.interfaces.web.robot import ServedRobot


def error_of(response) -> dict:  # type: ignore[no-untyped-def]
    body = response.json()
    assert set(body) == {"error"} and set(body["error"]) == {"kind", "message"}
    return body["error"]


def test_page_and_assets_are_served_locally(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200 and "text/html" in page.headers["content-type"]
    assert "script-src 'self'" in page.headers["content-security-policy"]
    for asset in ("/static/app.js", "/static/app.css", "/static/favicon.svg"):
        assert client.get(asset).status_code == 200, asset
        assert f'"{asset}"' in page.text, asset
    assert "http://" not in page.text and "https://" not in page.text  # no CDN
    js = client.get("/static/app.js").text
    assert "innerHTML" not in js and "insertAdjacentHTML" not in js  # text goes in as text


def test_every_view_has_a_json_twin(client: TestClient) -> None:
    state = client.get("/api/state").json()
    assert {"tick", "tree", "running_path", "transcript", "world", "methods", "timeline"} <= set(
        state
    )
    tree = client.get("/api/tree").json()
    assert tree["tree"]["type"] == "root" and tree["notation"] == "Lingua()"
    world = client.get("/api/world").json()
    assert world["domain"] == "tabletop" and {o["id"] for o in world["objects"]} >= {"bin", "box"}
    methods = client.get("/api/methods").json()["methods"]
    assert {"pick_up", "put_in"} <= {m["label"] for m in methods}
    assert client.get("/api/transcript").json() == {"tick": 0, "total": 0, "lines": []}
    assert client.get("/api/health").json()["ok"] is True


def test_sorting_dialogue_through_the_api(
    learner: ServedRobot, dialogue, is_sorted, player
) -> None:  # type: ignore[no-untyped-def]
    app = create_app(learner, run_loop=False, limiter=RateLimiter(per_second=1000, burst=1000))
    with TestClient(app) as client:
        _teach_and_sort(client, learner, dialogue, is_sorted, player)


def _teach_and_sort(client, robot, dialogue, is_sorted, player) -> None:  # type: ignore[no-untyped-def]
    assert not is_sorted(client.get("/api/world").json())
    assert not [m for m in client.get("/api/methods").json()["methods"] if m.get("learned")]
    player(robot, client, dialogue)
    assert is_sorted(client.get("/api/world").json())
    learned = {m["label"] for m in client.get("/api/methods").json()["methods"] if m["learned"]}
    assert learned == {"pick_up", "put_in", "put_away"}
    lines = client.get("/api/transcript").json()["lines"]
    said = [line["text"] for line in lines if line["speaker"] == "H"]
    assert said == [d for d in dialogue if not d.startswith("@")]
    assert client.get("/api/transcript?since=3").json()["lines"] == lines[3:]
    # the timeline can go back to before anything was sorted
    index = client.get("/api/timeline").json()
    assert index["length"] == len(index["ticks"]) > 10
    first = client.get(f"/api/timeline/{index['first']}").json()
    assert not is_sorted(first["world"])
    later = client.get(f"/api/timeline?since={index['ticks'][-3]['tick']}").json()["ticks"]
    assert len(later) == 2


def test_say_is_queued_for_the_next_tick(client: TestClient, robot: ServedRobot) -> None:
    response = client.post("/api/say", json={"text": "  pick up\nthe block  "})
    assert response.status_code == 202 and response.json() == {"accepted": True, "tick": 1}
    assert robot.pending == 1 and not robot.session.inbox  # queued for the tick thread
    robot.step()
    assert not robot.session.inbox and not robot.pending
    assert robot.session.transcript[0].text == "pick up the block"  # whitespace folded


@pytest.mark.parametrize(
    ("body", "headers", "status", "kind"),
    [
        (b"{not json", {"content-type": "application/json"}, 400, "MalformedJSON"),
        (b"\xff\xfe", {"content-type": "application/json"}, 400, "MalformedJSON"),
        (b'["text"]', {"content-type": "application/json"}, 400, "BadRequest"),
        (b'{"text": 5}', {"content-type": "application/json"}, 400, "BadRequest"),
        (b'{"text": "   "}', {"content-type": "application/json"}, 400, "BadRequest"),
        (b'{"text": "@spawn block"}', {"content-type": "application/json"}, 400, "BadRequest"),
        (b'{"text": "hi"}', {"content-type": "text/plain"}, 415, "UnsupportedMediaType"),
        (
            json.dumps({"text": "x" * 5000}).encode(),
            {"content-type": "application/json"},
            413,
            "TooLarge",
        ),
        (
            json.dumps({"text": "x" * 1200}).encode(),
            {"content-type": "application/json"},
            413,
            "TooLarge",
        ),
    ],
)
def test_bad_posts_get_json_errors(
    client: TestClient,
    robot: ServedRobot,
    body: bytes,
    headers: dict[str, str],
    status: int,
    kind: str,
) -> None:
    response = client.post("/api/say", content=body, headers=headers)
    assert response.status_code == status
    assert error_of(response)["kind"] == kind
    assert not robot.pending and client.get("/api/state").status_code == 200


def test_oversize_body_without_content_length_is_capped(client: TestClient) -> None:
    def chunks():  # type: ignore[no-untyped-def]
        yield b'{"text": "'
        for _ in range(10):
            yield b"y" * 1000
        yield b'"}'

    response = client.post(
        "/api/say", content=chunks(), headers={"content-type": "application/json"}
    )
    assert response.status_code == 413 and error_of(response)["kind"] == "TooLarge"


def test_directives(client: TestClient, robot: ServedRobot) -> None:
    ok = client.post("/api/directive", json={"text": "@spawn block color=red on=table"})
    assert ok.status_code == 200 and "red block" in ok.json()["note"]
    assert any(o["type"] == "block" for o in robot.session.domain.state()["objects"])
    robot.step()
    assert client.get("/api/transcript").json()["lines"][-1]["speaker"] == "#"
    usage = UsageError.kind
    for text, kind in [
        ("@fly away", usage),
        ("@spawn block on=moon", usage),
        ('@spawn "unclosed', usage),
        ("spawn block", "BadRequest"),
    ]:
        bad = client.post("/api/directive", json={"text": text})
        assert bad.status_code == 400 and error_of(bad)["kind"] == kind, text


def test_unknown_routes_and_bad_queries(client: TestClient) -> None:
    assert error_of(client.get("/api/nope"))["kind"] == "NotFound"
    assert client.get("/api/say").status_code == 405
    assert error_of(client.get("/api/timeline/99999"))["kind"] == "NotFound"
    bad = client.get("/api/timeline?since=soon")
    assert bad.status_code == 400 and error_of(bad)["kind"] == "BadRequest"


def test_posting_too_fast_is_refused(robot: ServedRobot) -> None:
    app = create_app(robot, run_loop=False, limiter=RateLimiter(per_second=0.01, burst=3))
    with TestClient(app) as client:
        codes = [client.post("/api/say", json={"text": f"stop {i}"}).status_code for i in range(5)]
        assert codes == [202, 202, 202, 429, 429]
        assert error_of(client.post("/api/say", json={"text": "x"}))["kind"] == "TooManyRequests"
        assert client.get("/api/state").status_code == 200  # reading is never limited
    assert robot.pending == 3


def test_host_header_is_checked_on_loopback(robot: ServedRobot) -> None:
    app = create_app(robot, run_loop=False, allowed_hosts=["127.0.0.1", "localhost"])
    with TestClient(app, base_url="http://127.0.0.1") as client:
        assert client.get("/api/state").status_code == 200
        evil = client.get("/api/state", headers={"host": "evil.example"})
        assert evil.status_code == 400 and error_of(evil)["kind"] == "BadHost"


def test_events_stream_snapshots(client: TestClient, robot: ServedRobot) -> None:
    with client.stream("GET", "/api/events?limit=1") as response:
        assert response.headers["content-type"].startswith("text/event-stream")
        text = "".join(response.iter_text())
    assert "event: snapshot" in text
    data = next(line[6:] for line in text.splitlines() if line.startswith("data: "))
    assert json.loads(data)["tree"]["type"] == "root"
    assert robot.subscribers == set()  # the stream ended: its queue is gone, the robot is not
