"""The bell robot end to end: its scripts through the library and through ``lingua run``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.interfaces.cli import main

SCRIPTS = Path(__file__).parents[2] / "src" / "lingua_bt" / "examples" / "bell" / "scripts"

PLAN = "I need to get to the bell first: I'll unlock the brakes, then drive to the bell."
DONE = "Done: the bell has rung."
COULD_NOT = "I couldn't ring the bell: I can't find a way to get to the bell: "
EXPECTED = {  # script: (rings, robot ends at the bell, what the robot said)
    "ring.txt": (1, True, [PLAN, DONE]),
    "ring_unlocked.txt": (
        1,
        True,
        ["I need to get to the bell first: I'll drive to the bell.", DONE],
    ),
    "ring_unreachable.txt": (0, False, [COULD_NOT + "the bell is not reachable."]),
    "ring_jammed.txt": (0, False, [PLAN, COULD_NOT + "the brakes won't unlock."]),
}


@pytest.mark.parametrize("script", sorted(EXPECTED))
def test_script_through_the_library(script: str) -> None:
    session = Session(make_domain("bell"))
    lines = list(run_script(session, read_script((SCRIPTS / script).read_text().splitlines())))
    rings, at_bell, said = EXPECTED[script]
    kb = session.domain.kb
    assert kb["bell"].attributes["rings"] == rings
    assert kb.holds("at", "robot", "bell") == at_bell
    robot = [line.text for line in lines if line.speaker == "R"]
    assert robot == said


@pytest.mark.parametrize("script", ["ring.txt", "ring_unreachable.txt"])
def test_script_through_the_cli(script: str, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    state = tmp_path / "state.json"
    code = main(
        [
            "run",
            "--domain",
            "bell",
            "--methods",
            str(tmp_path / "m"),
            str(SCRIPTS / script),
            "--state-json",
            str(state),
        ]
    )
    assert code == 0
    relations = json.loads(state.read_text())["relations"]
    if script == "ring.txt":
        assert ["rung", "bell"] in relations and ["at", "robot", "bell"] in relations
        assert ["locked", "brakes"] not in relations
    else:
        assert ["rung", "bell"] not in relations and ["locked", "brakes"] in relations
        assert "the bell is not reachable" in capsys.readouterr().out


def test_brakes_are_a_slow_actuator() -> None:
    session = Session(make_domain("bell"))
    session.hear("unlock the brakes")
    ticks = session.run_until_idle()
    assert not session.domain.kb.holds("locked", "brakes")
    assert ticks * session.domain.tick_seconds >= 3.0


def test_directive_errors_are_usage_errors() -> None:
    from lingua_bt.errors import UsageError

    domain = make_domain("bell")
    for bad in ("@jam bell", "@place robot x 1", "@place unicorn 1 1"):
        with pytest.raises(UsageError):
            domain.directive(bad)
