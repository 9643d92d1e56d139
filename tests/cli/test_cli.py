"""The ``lingua`` command, in-process (``main``) and once as a real subprocess."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from lingua_bt.interfaces.cli import main

SCHEMA = (
    json.loads(
        (Path(__file__).resolve().parents[3] / "shared" / "docs" / "frames.schema.json").read_text()
    )
    if (Path(__file__).resolve().parents[3] / "shared" / "docs" / "frames.schema.json").is_file()
    else None
)

SORT = """\
# two blocks, sorted with the example methods
@spawn block color=red on=table
@spawn block color=blue on=table
pick up the red block and put it in the bin
H: put the blue block in the box
"""


def run_cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def validate(obj: dict) -> None:  # type: ignore[type-arg]
    if SCHEMA is None:
        pytest.skip("shared/docs/frames.schema.json is not beside the repository")
    jsonschema.validate(obj, SCHEMA)


def test_parse_prints_the_tree(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "parse", "pick up the red block and put it in the bin")
    assert code == 0
    assert out.strip() == 'Sequence(Subtree("pick_up", "block"), Subtree("put_in", "block", "bin"))'


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            "don't mop while the cat is asleep",
            'While(Assert("cat", "asleep"), Not(Subtree("mop")))',
        ),
        ("sure", "Affirmative()"),
        ("halt whatever you are doing", "Cancel()"),
        ("how do you fold a towel?", 'Question("how", Subtree("fold", "towel"))'),
        ("forget how to dust the lamp", 'Forget("how", Subtree("dust", "lamp"))'),
        ("no, rinse the spoon", 'Correction("replace", Subtree("rinse", "spoon"))'),
        ("the small jug", 'Object("jug")'),
    ],
)
def test_parse_prints_a_notation_for_every_frame(
    capsys: pytest.CaptureFixture[str], text: str, expected: str
) -> None:
    code, out, _ = run_cli(capsys, "parse", text)
    assert (code, out.strip()) == (0, expected)


def test_parse_json_throw_out_a_set_of_three(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "parse", "--json", "throw out the bottle , can and chips")
    obj = json.loads(out)
    validate(obj)
    frame = obj["frame"]
    assert code == 0 and frame["type"] == "task" and frame["name"] == "throw_out"
    (arg,) = frame["args"]
    assert arg["type"] == "set" and [i["noun"] for i in arg["items"]] == ["bottle", "can", "chip"]


def test_parse_json_resolves_it_to_the_pot(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run_cli(capsys, "parse", "--json", "get a pot and fill it with water")
    obj = json.loads(out)
    validate(obj)
    fill = obj["frame"]["children"][1]
    assert fill["name"] == "fill_with"
    assert fill["args"][0]["type"] == "anaphora" and fill["args"][0]["resolved"]["noun"] == "pot"
    assert obj["tree"] == 'Sequence(Subtree("get", "pot"), Subtree("fill_with", "pot", "water"))'


def test_parse_failure_is_a_typed_error_with_exit_1(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "parse", "--json", "please frobnicate")
    obj = json.loads(out)
    validate(obj)
    assert code == 1 and obj["ok"] is False and obj["frame"] is None
    assert obj["error"]["kind"] == "UnknownWord" and "frobnicate" in obj["error"]["message"]


def test_jsonl_keeps_going_past_bad_lines(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src = tmp_path / "in.txt"
    src.write_text("pick up the block\n\x00\x01 ???\n\nput it in the bin\n", encoding="utf-8")
    code, out, _ = run_cli(capsys, "parse", "--jsonl", str(src))
    rows = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and len(rows) == 4
    for row in rows:
        validate(row)
    assert rows[0]["ok"] and not rows[1]["ok"]
    assert rows[3]["frame"]["args"][0]["resolved"] is None  # each line has an empty context


def test_run_sorts_the_blocks(
    tmp_path: Path, methods_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    script, state = tmp_path / "sort.txt", tmp_path / "state.json"
    script.write_text(SORT, encoding="utf-8")
    code, out, _ = run_cli(
        capsys,
        "run",
        "--domain",
        "tabletop",
        "--methods",
        str(methods_dir),
        str(script),
        "--state-json",
        str(state),
    )
    assert code == 0
    assert "H: pick up the red block and put it in the bin" in out
    relations = json.loads(state.read_text())["relations"]
    assert ["in", "block_1", "bin"] in relations and ["in", "block_2", "box"] in relations


@pytest.mark.parametrize(
    "args",
    [
        ["run", "--domain", "moon", "x.txt"],
        ["run", "nope.txt"],
        ["parse"],
        ["frobnicate"],
        ["run", "--max-ticks", "many", "x"],
    ],
)
def test_usage_errors_are_one_line_with_exit_2(
    args: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run_cli(capsys, *args)
    assert code == 2
    assert err.startswith("lingua: ") and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err + out


def test_real_process_run(tmp_path: Path, methods_dir: Path) -> None:
    script, state = tmp_path / "sort.txt", tmp_path / "state.json"
    script.write_text(SORT, encoding="utf-8")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "lingua_bt.interfaces.cli",
            "run",
            "--methods",
            str(methods_dir),
            str(script),
            "--state-json",
            str(state),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    assert ["in", "block_2", "box"] in json.loads(state.read_text())["relations"]
