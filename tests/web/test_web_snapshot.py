"""Snapshots and the timeline, straight from a session (no HTTP)."""

from __future__ import annotations

import itertools
import json

from lingua_bt.interfaces.web.robot import ServedRobot, Timeline
from lingua_bt.interfaces.web.snapshot import MethodsView, Picture, picture, snapshot


def find(tree: dict, node_id: str) -> dict | None:
    if tree["id"] == node_id:
        return tree
    for child in tree["children"]:
        hit = find(child, node_id)
        if hit is not None:
            return hit
    return None


def test_idle_snapshot_shape(robot: ServedRobot) -> None:
    snap = snapshot(robot.session)
    assert snap["tree"]["type"] == "root" and snap["tree"]["children"] == []
    assert snap["notation"] == "Lingua()" and snap["running_path"] == []
    labels = {m["label"]: m for m in snap["methods"]}
    assert labels["put_in"]["params"] == [
        {"name": "x", "type": "block"},
        {"name": "y", "type": "container"},
    ]
    assert labels["put_in"]["effects"] == ["in(?x, ?y)"]
    assert labels["pick_up"]["body"].startswith('Sequence(Subtree("open", "gripper")')
    assert labels["move_to"]["primitive"] == "move_to" and labels["move_to"]["body"] == ""
    # composite methods are listed before primitives
    assert [m["primitive"] is None for m in snap["methods"]][:2] == [True, True]
    regions = snap["world"]["regions"]
    assert set(regions) == {"table", "bin", "box"} and regions["bin"]["center"] == [0.9, 0.35]
    json.dumps(snap)  # plain data all the way down


def test_running_path_follows_the_working_node(robot: ServedRobot) -> None:
    robot.session.domain.directive("@spawn block color=red on=table")
    robot.say("put the red block in the bin")
    kinds_seen: set[str] = set()
    paths = 0
    for _ in range(200):
        snap = json.loads(robot.step().json())
        path = snap["running_path"]
        if not path:
            continue
        paths += 1
        assert path[0] == snap["tree"]["id"]
        nodes = [find(snap["tree"], i) for i in path]
        assert all(n is not None for n in nodes)
        for parent, child in itertools.pairwise(nodes):  # each step goes to a child
            assert child in parent["children"]
        assert all(n["status"] == "RUNNING" for n in nodes)
        assert nodes[-1]["type"] == "leaf"  # the action being carried out
        kinds_seen |= {n["type"] for n in nodes}
        if not robot.session.busy:
            break
    assert paths > 10
    assert {"root", "subtree", "sequence", "leaf"} <= kinds_seen
    assert ["in", "block_1", "bin"] in json.loads(robot.latest.world())["relations"]


def test_a_change_is_anything_but_the_clock(robot: ServedRobot) -> None:
    view = MethodsView()
    robot.session.tick()  # the root goes from INVALID (never ticked) to SUCCESS: a real change
    a = picture(robot.session, view, 0)
    robot.session.tick()
    b = picture(robot.session, view, 0)
    assert a.tick != b.tick and a.time_s != b.time_s
    assert b.same_view(a)
    assert a.parts["methods"] is b.parts["methods"]  # the library is encoded once, not per tick
    robot.session.domain.directive("@spawn block color=red on=table")
    assert not picture(robot.session, view, 0).same_view(b)
    robot.session.hear("what are you doing?")
    robot.session.tick()
    c = picture(robot.session, view, 0)
    assert not c.same_view(b) and c.transcript_total == 2


def test_the_transcript_travels_as_new_lines_only(robot: ServedRobot) -> None:
    robot.say("move home")
    robot.step()
    first = json.loads(robot.latest.json())["transcript"]
    assert first["total"] == first["from"] + len(first["lines"]) >= 1
    for _ in range(60):
        robot.step()
    later = json.loads(robot.latest.json())["transcript"]
    assert later["lines"] == [] and later["from"] == later["total"] == len(robot.session.transcript)
    assert len(robot.lines) == len(robot.session.transcript)  # the log for /api/transcript


def test_timeline_keeps_changes_only_and_is_bounded(robot: ServedRobot) -> None:
    robot = ServedRobot(robot.session, timeline_length=10)
    robot.step()  # first tick: the root's status changes once
    kept = len(robot.timeline)
    for _ in range(30):
        robot.step()
    assert len(robot.timeline) == kept == 2  # idle ticks add nothing
    robot.session.domain.directive("@spawn block color=red on=table")
    robot.say("pick up the red block")
    for _ in range(200):
        robot.step()
    assert len(robot.timeline) == 10  # the bound
    first, last = robot.timeline.bounds()  # type: ignore[misc]
    assert robot.timeline.at(last).tick == last  # type: ignore[union-attr]
    assert robot.timeline.at(first - 1) is None
    assert [t["tick"] for t in robot.timeline.index(last - 1)] == [last]


def pic(tick: int, text: str, size: int = 10) -> Picture:
    return Picture(tick, 0.0, False, 1, 0, {"x": json.dumps(text), "pad": "0" * size})


def test_timeline_at_returns_the_latest_not_after() -> None:
    timeline = Timeline(10)
    for tick, text in [(1, "a"), (5, "b"), (9, "c")]:
        assert timeline.record(pic(tick, text))
    assert not timeline.record(pic(10, "c"))  # nothing new to see
    assert timeline.at(7).parts["x"] == '"b"'  # type: ignore[union-attr]
    assert timeline.at(9).parts["x"] == '"c"'  # type: ignore[union-attr]
    assert timeline.at(0) is None


def test_timeline_is_bounded_in_bytes_too() -> None:
    timeline = Timeline(maxlen=1000, max_bytes=10_000)
    for tick in range(100):
        timeline.record(pic(tick, str(tick), size=1000))
    assert timeline.bytes <= 10_000 and 5 <= len(timeline) <= 10
    assert timeline.bounds() == (100 - len(timeline), 99)


def test_every_domain_has_a_drawable_snapshot() -> None:
    from lingua_bt.dialogue.session import Session
    from lingua_bt.domains import DOMAINS, make_domain

    for name in sorted(DOMAINS):
        session = Session(make_domain(name))
        session.tick()
        snap = json.loads(json.dumps(snapshot(session)))
        assert snap["world"]["domain"] == name
        assert any(o["type"] == "robot" for o in snap["world"]["objects"]), name
        assert all(len(o["position"]) == 3 for o in snap["world"]["objects"])
