"""Download as BehaviorTree.CPP XML: the running tree and each method (``GET /api/btcpp``)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from starlette.testclient import TestClient

from lingua_bt.interfaces.web.robot import ServedRobot


def test_a_method_downloads_with_everything_it_calls(client: TestClient) -> None:
    response = client.get("/api/btcpp", params={"method": "put_in"})
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("application/xml")
    assert response.headers["content-disposition"] == 'attachment; filename="put_in.btcpp.xml"'
    root = ET.fromstring(response.text.split("\n", 1)[1])
    ids = {t.get("ID") for t in root.iter("BehaviorTree")}
    assert {"put_in", "pick_up", "move_to", "open", "close"} <= ids
    missing = client.get("/api/btcpp", params={"method": "dance"})
    assert missing.status_code == 404 and missing.json()["error"]["kind"] == "NotFound"


def test_the_running_tree_downloads_as_main(client: TestClient, robot: ServedRobot) -> None:
    empty = ET.fromstring(client.get("/api/btcpp").text.split("\n", 1)[1])
    main = empty.find("BehaviorTree")
    assert main is not None and main.get("ID") == "Main" and main[0].tag == "AlwaysSuccess"
    robot.session.directive("@spawn block color=red on=table")  # stepped by hand: no thread
    robot.say("pick up the red block")
    robot.step()
    running = client.get("/api/btcpp")
    assert running.headers["content-disposition"] == 'attachment; filename="tree.btcpp.xml"'
    assert '<SubTree ID="pick_up" x="the red block" />' in running.text


def test_the_page_links_the_downloads(client: TestClient) -> None:
    assert 'href="/api/btcpp"' in client.get("/").text
    assert "/api/btcpp?method=" in client.get("/static/app.js").text
