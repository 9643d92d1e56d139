"""Golden files: ``to_dict()`` of representative utterances, one JSON file per utterance.

A diff in tests/language/golden/ shows a behaviour change. To accept changes on purpose, run
``LINGUA_UPDATE_GOLDEN=1 pytest tests/language/test_golden.py`` and review the diff.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest

from lingua_bt.language.parser import parse

GOLDEN = Path(__file__).parent / "golden"
UTTERANCES = [
    "pick up the block",
    "pick the block up",
    "put the ball on the table",
    "pick up the ball on the table",
    "give me the cup",
    "take the cup and place in the sink",
    "get a pot and fill it with water",
    "throw out the bottle , can and chips",
    "put 1 cup of milk in the pan",
    "give me a bag of pretzels",
    "take the mug from the microwave and pour its contents into the sink",
    "if the block is red put it in the bin",
    "put it in the bin if it is red",
    "if the cup is full pour it into the sink otherwise fill it with water",
    "when the water is boiling , turn the stove off",
    "whenever you see a block , pick it up",
    "pour the chips into the bowl until it is full",
    "stir the soup three times",
    "keep stirring the soup",
    "microwave the soup in the bowl for 45 seconds",
    "do not touch the red block",
    "get the milk pour into cup",
    "take all cups , mugs , spoons , and forks and place in sink",
    "the red one",
    "this is the kitchen",
    "the block is red",
    "how do you put the block away?",
    "what are you doing?",
    "forget how to put the block away",
    "that's it",
    "never mind",
    "pick up the block that is not red",
    "please frobnicate",
]


def _name(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")[:60] + ".json"


@pytest.mark.parametrize("text", UTTERANCES)
def test_golden(text: str) -> None:
    d = parse(text).to_dict()
    d.pop("parse_ms")
    got = json.dumps(d, indent=2, sort_keys=True) + "\n"
    path = GOLDEN / _name(text)
    if os.environ.get("LINGUA_UPDATE_GOLDEN") or not path.exists():
        GOLDEN.mkdir(exist_ok=True)
        path.write_text(got, encoding="utf-8")
    assert got == path.read_text(encoding="utf-8")


def test_golden_output_matches_schema() -> None:
    """Every golden object has the fields frames.md requires (a light check without jsonschema)."""
    for path in sorted(GOLDEN.glob("*.json")):
        d = json.loads(path.read_text(encoding="utf-8"))
        assert {"utterance", "ok", "frame", "error"} <= set(d)
        assert (d["frame"] is None) == (not d["ok"])
