"""``lingua goal`` and ``lingua bench cafe``: the CLI over the goal reader."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from lingua_bt import messages
from lingua_bt.interfaces.cli import main

pytestmark = pytest.mark.usefixtures("cafe_spec_path")


def test_goal_prints_the_goal_in_the_spec_syntax(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["goal", "--domain", "cafe", "a", "coffee", "for", "table", "2,", "please"]) == 0
    assert capsys.readouterr().out == "On_Coffee_Table2\n"
    assert main(["goal", "It's a bit dim over here."]) == 1  # the default domain is the café
    assert capsys.readouterr().err == "Shall I turn on a light?\n"


def test_goal_jsonl_gives_one_object_per_line_and_never_stops(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    requests = tmp_path / "in.txt"
    requests.write_text(
        "Could you close the curtains? And turn the AC on.\n"
        "\n"
        "frobnicate the table\n"
        "I'm at table 3. Bring me a sandwich.\n",
        encoding="utf-8",
    )
    assert main(["goal", "--domain", "cafe", "--jsonl", str(requests)]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [line["ok"] for line in lines] == [True, False, False, True]
    assert lines[0]["goal"] == "Closed_Curtain & Active_AC"
    assert lines[1]["error"]["kind"] == "Unparseable" and lines[1]["error"]["message"]
    assert lines[2]["error"] == {
        "kind": "UnknownWord",
        "message": "Sorry, I don't know the word 'frobnicate'. " + messages.say_again(),
        "span": [0, 10],
    }
    assert lines[3]["goal"] == "On_Sandwiches_Table3"  # context carried within a line only
    assert all(set(line) <= {"text", "ok", "goal", "error", "ms"} for line in lines)


def test_goal_refuses_a_robot_that_takes_no_goals(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["goal", "--domain", "tabletop", "pick up the block"]) == 2
    assert "takes instructions, not goals" in capsys.readouterr().err


def test_bench_cafe_scores_held_out_first_and_hides_its_mismatches(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    gold = tmp_path / "gold"
    gold.mkdir()
    rows = [
        {"id": "h1", "text": "Could you bring the tray to bar 2?", "goal": "On_Tray_Bar2"},
        {"id": "h2", "text": "Please switch the hall light on.", "goal": "Active_TubeLight"},
    ]
    (gold / "heldout.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    dev = [
        {"id": "d1", "text": "Lower the temperature, please.", "goal": "Low_ACTemperature"},
        {"id": "d2", "text": "It's so hot in here.", "goal": None, "expect": "question"},
    ]
    (gold / "dev.jsonl").write_text("".join(json.dumps(r) + "\n" for r in dev))
    out = tmp_path / "out"
    assert main(["bench", "cafe", "--gold", str(gold), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert printed.index("held-out") < printed.index("development")
    assert "1/2 = 50.0%" in printed and "2/2 = 100.0%" in printed
    assert "tray" not in printed.lower() and "hall light" not in printed.lower()
    hidden = out / "cafe_heldout_mismatches.DO-NOT-READ-WHILE-FIXING.jsonl"
    assert [json.loads(line)["id"] for line in hidden.read_text().splitlines()] == ["h2"]
    with (out / "cafe_dev.csv").open() as fh:
        assert [r["exact"] for r in csv.DictReader(fh)] == ["1", "1"]
    assert not list(out.glob("*heldout*.csv"))


def test_bench_cafe_names_a_bad_line_without_showing_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "heldout.jsonl").write_text('{"secret words here": 1}\n')
    assert main(["bench", "cafe", "--gold", str(tmp_path), "--no-exec"]) == 2
    err = capsys.readouterr().err
    assert "heldout.jsonl line 1" in err and "secret" not in err
