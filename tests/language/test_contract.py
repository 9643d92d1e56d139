"""Dialogue frames inside the JSON contract, and the dialogue words and loops that produce them.

``frames.schema.json`` has no question / forget / cancel types: those frames serialise as a
task or statement with a ``"dialogue"`` marker (frames.py) and come back from
``frame_from_dict`` as the internal classes the dialogue uses.
"""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from lingua_bt import frames as F
from lingua_bt.interfaces.cli import main
from lingua_bt.language.parser import parse

SCHEMA_PATH = Path(__file__).resolve().parents[3] / "shared" / "docs" / "frames.schema.json"


def parsed(text: str) -> F.Frame:
    result = parse(text)
    assert result.frame is not None, (text, result.error)
    return result.frame


def cli_json(capsys: pytest.CaptureFixture[str], text: str) -> dict:  # type: ignore[type-arg]
    assert main(["parse", "--json", text]) == 0
    return json.loads(capsys.readouterr().out)  # type: ignore[no-any-return]


@pytest.mark.parametrize(
    ("text", "frame_type", "name", "marker"),
    [
        ("stop", "task", "stop", "cancel"),
        ("never mind", "task", "stop", "cancel"),
        ("how do you put the block away?", "statement", "ask_how", "question"),
        ("what are you doing?", "statement", "ask_what_doing", "question"),
        ("why is the sky blue?", "statement", "ask", "question"),
        ("forget how to put the block away", "statement", "forget", "forget"),
        ("forget that", "statement", "forget", "forget"),
        ("forget the last lesson", "statement", "forget", "forget"),
        ("no, move to the bin", "statement", "correct", "correction"),
        ("scratch that", "statement", "correct", "correction"),
        ("start again", "statement", "correct", "correction"),
        ("do it again", "statement", "redo", "redo"),
        ("do that twice more", "statement", "redo", "redo"),
    ],
)
def test_dialogue_frames_validate_against_the_schema(
    capsys: pytest.CaptureFixture[str], text: str, frame_type: str, name: str, marker: str
) -> None:
    if not SCHEMA_PATH.is_file():
        pytest.skip("shared/docs/frames.schema.json is not beside the repository")
    out = cli_json(capsys, text)
    jsonschema.validate(out, json.loads(SCHEMA_PATH.read_text()))
    frame = out["frame"]
    assert (frame["type"], frame["name"], frame["dialogue"]) == (frame_type, name, marker)
    assert F.frame_from_dict(frame) == parsed(text)  # the internal class comes back


def test_question_payloads() -> None:
    how = parsed("how do you put the block away?")
    assert isinstance(how, F.Question) and how.kind == "how"
    d = how.to_dict()
    assert d["args"][0]["name"] == "put_away" and d["text"].startswith("how do you")
    other = parsed("why is the sky blue?").to_dict()
    assert other["args"] == [] and "sky" in other["text"]
    forget = parsed("forget how to put the block away")
    assert isinstance(forget, F.Forget) and forget.to_dict()["args"][0]["name"] == "put_away"


def test_cancel_serialises_as_the_stop_task() -> None:
    assert F.Cancel().to_dict() == {
        "type": "task",
        "name": "stop",
        "verb": "stop",
        "particle": None,
        "args": [],
        "negated": False,
        "dialogue": "cancel",
    }
    assert F.frame_from_dict(F.Task("stop", "stop").to_dict()) == F.Task("stop", "stop")


@pytest.mark.parametrize("text", ["stop", "stop everything", "never mind", "Stop!"])
def test_cancel_words(text: str) -> None:
    assert parsed(text) == F.Cancel()


def test_stop_with_an_object_is_a_task() -> None:
    frame = parsed("stop the car")
    assert isinstance(frame, F.Task) and frame.name == "stop"


@pytest.mark.parametrize("text", ["that's it", "that is it", "that's all", "done", "try it"])
def test_terminal_words(text: str) -> None:
    assert parsed(text) == F.Terminal()


def test_object_set_under_a_destination_preposition() -> None:
    frame = parsed("repeatedly drive to the kitchen and the lounge")
    assert isinstance(frame, F.Repeat) and frame.times is None
    task = frame.body
    assert isinstance(task, F.Task) and task.name == "drive_to"
    (places,) = task.args
    assert isinstance(places, F.SetFrame)
    assert [getattr(p, "noun", None) for p in places.items] == ["kitchen", "lounge"]


def test_repeatedly_drive_compiles_to_one_call_per_place(
    capsys: pytest.CaptureFixture[str],
) -> None:
    out = cli_json(capsys, "repeatedly drive to the kitchen and the lounge")
    assert out["tree"] == (
        'Repeat("forever", Sequence(Subtree("drive_to", "kitchen"), Subtree("drive_to", "lounge")))'
    )


def test_duration_of_an_intransitive_verb() -> None:
    frame = parsed("patrol for 30 minutes")
    assert isinstance(frame, F.ForDuration) and frame.seconds == 1800
    assert isinstance(frame.body, F.Task) and frame.body.name == "patrol" and not frame.body.args
