"""Fixtures for the web viewer: a served tabletop robot with a temp copy of the example methods."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("starlette", reason="the web extra is not installed (pip install '.[web]')")

from starlette.testclient import TestClient

from lingua_bt.dialogue.script import read_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.interfaces.web.app import RateLimiter, create_app
from lingua_bt.interfaces.web.robot import ServedRobot

EXAMPLES = Path(__file__).resolve().parents[2] / "src" / "lingua_bt" / "examples"

# The block-sorting dialogue typed into the viewer (one constant, shared by the API, server and
# browser tests): the whole teaching dialogue of scenarios.md section 1, the shipped script, played
# to a robot that starts with an EMPTY methods directory (the ``learner`` fixture).
TEACH_SORT = EXAMPLES / "tabletop" / "scripts" / "teach_sort.txt"
SORTING_DIALOGUE = tuple(
    turn.text for turn in read_script(TEACH_SORT.read_text(encoding="utf-8").splitlines())
)
LEARNED = ("pick_up", "put_in", "put_away")


def sorted_blocks(world: dict) -> bool:
    """Every red block in the bin and every blue one in the box (from a /api/world document)."""
    colour = {
        o["id"]: o["attributes"].get("color") for o in world["objects"] if o["type"] == "block"
    }
    held = {(r[1], r[2]) for r in world["relations"] if r[0] == "in"}
    want = {"red": "bin", "blue": "box"}
    return bool(colour) and all((b, want[c]) in held for b, c in colour.items() if c in want)


@pytest.fixture
def robot(methods_dir: Path) -> ServedRobot:
    return ServedRobot(Session.open(Tabletop(), methods_dir), rate_hz=20.0, timeline_length=50)


@pytest.fixture
def learner(tmp_path: Path) -> ServedRobot:
    """A served tabletop robot that knows only its primitives (it learns the rest by dialogue)."""
    return ServedRobot(
        Session.open(Tabletop(), tmp_path / "empty-methods"), rate_hz=20.0, timeline_length=200
    )


@pytest.fixture
def client(robot: ServedRobot) -> Iterator[TestClient]:
    """In-process client; the tick loop does not run: tests step the robot by hand."""
    app = create_app(robot, run_loop=False, limiter=RateLimiter(per_second=1000, burst=1000))
    with TestClient(app) as c:
        yield c


@pytest.fixture
def dialogue() -> tuple[str, ...]:
    return SORTING_DIALOGUE


@pytest.fixture
def is_sorted():  # type: ignore[no-untyped-def]
    return sorted_blocks


def play(robot: ServedRobot, client: TestClient, lines: tuple[str, ...], ticks: int = 5000) -> int:
    """Post each line as the page would, stepping the robot until idle (or waiting for the person)
    after each, as a person waits for the robot; returns the ticks used."""
    used = 0
    for line in lines:
        path = "/api/directive" if line.startswith("@") else "/api/say"
        r = client.post(path, json={"text": line})
        assert r.status_code in (200, 202), r.text
        robot.step()
        used += 1
        while robot.session.busy and used < ticks:
            robot.step()
            used += 1
    return used


@pytest.fixture
def player():  # type: ignore[no-untyped-def]
    return play
