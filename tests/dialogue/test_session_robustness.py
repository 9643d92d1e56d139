"""Whatever the person says, in whatever order, the session answers and never raises."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop

EXAMPLES = Path(__file__).resolve().parents[2] / "src" / "lingua_bt" / "examples" / "tabletop"

SAYINGS = [
    "pick up the block",
    "pick up the red block",
    "put it in the bin",
    "put the block away",
    "the red one",
    "the green one",
    "never mind",
    "stop",
    "yes",
    "no",
    "try",
    "done",
    "that's it",
    "how do you put the block away?",
    "what are you doing?",
    "forget how to pick up the block",
    "whenever you see a block on the table put it away",
    "if it is red put it in the box",
    "open your gripper",
    "move home",
    "frobnicate",
    "",
    "???",
    "the",
    "it",
    "put",
    "and and",
    "do not touch the blue block",
    "pick up all the blocks",
    "repeat 3 times",
    "juggle the bin",
    "move to the block until it is red",
    "for 10 seconds move home",
    "\x00\x07 block ☃",
    "@spawn block color=red on=table",
    "@spawn block color=blue on=table",
    "@advance 5s",
]


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(SAYINGS), min_size=1, max_size=12))
def test_any_dialogue_is_answered_without_an_exception(turns: list[str]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        methods = Path(tmp) / "methods"
        shutil.copytree(EXAMPLES / "methods", methods)
        session = Session.open(Tabletop(), methods)
        for text in turns:
            if text.startswith("@"):
                session.domain.directive(text)
            else:
                session.hear(text)
            session.run_until_idle(max_ticks=3000)
            assert not session.inbox  # every utterance was handled
        assert all(line.text for line in session.transcript if line.speaker == "R")
