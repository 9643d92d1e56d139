"""Self-repair in one turn: the words after "no wait" / "I mean" replace what they start like."""

from __future__ import annotations

import pytest

from lingua_bt.pipeline import parse_json


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("put the cup on the shelf, no wait, on the tray", "put the cup on the tray"),
        ("put the cup on the shelf, oh wait, the tray", "put the cup on the tray"),
        ("drive to the kitchen, i mean the hall", "drive to the hall"),
        ("open the drawer, no wait, close it", "close the drawer"),
        ("put the cup on the shelf or rather on the tray", "put the cup on the tray"),
    ],
)
def test_the_repair_replaces_what_it_starts_like(said: str, meant: str) -> None:
    got, want = parse_json(said), parse_json(meant)
    assert got["ok"] and got["tree"] == want["tree"]


def test_a_repair_that_fits_nowhere_is_refused_not_guessed() -> None:
    got = parse_json("put the cup on the shelf, no wait, blorp zib")
    assert not got["ok"] and "say the whole instruction again" in got["error"]["message"]


def test_a_repair_marker_opening_the_turn_corrects_the_last_instruction() -> None:
    got, actually = (
        parse_json("no wait, put it on the tray"),
        parse_json("actually, put it on the tray"),
    )
    assert got["ok"] and got["frame"]["name"] == "correct"
    assert got["frame"]["args"] == actually["frame"]["args"]
