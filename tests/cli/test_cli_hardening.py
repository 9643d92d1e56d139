"""The CLI's promises under bad options, files, disks and pipes: one line, never a traceback
(issue 10). In process through ``main`` where possible, as real processes for pipes and stdin."""

from __future__ import annotations

import errno
import json
import subprocess
import sys
from pathlib import Path

import pytest

from lingua_bt.interfaces.cli import main


def run_cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(code: int, out: str, err: str, words: str) -> None:
    assert code == 2, (code, out, err)
    assert err.startswith("lingua: ") and len(err.strip().splitlines()) == 1, err
    assert words in err, err
    assert "Traceback" not in out + err


def process(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["run", "--max-ticks", "0", "x.txt"], "out of range"),
        (["run", "--max-ticks", "-5", "x.txt"], "out of range"),
        (["chat", "--max-ticks", "1e9"], "not a whole number"),
        (["serve", "--rate", "nan"], "out of range"),
        (["serve", "--rate", "0"], "out of range"),
        (["serve", "--port", "70000"], "out of range"),
        (["bench", "veil", "--limit", "0"], "out of range"),
        (["bench", "planner", "--repeat", "-1"], "out of range"),
        (["serve", "--host", "0.0.0.0"], "--allow-remote"),
    ],
)
def test_numbers_and_exposure_are_checked(
    capsys: pytest.CaptureFixture[str], args: list[str], words: str
) -> None:
    one_line_error(*run_cli(capsys, *args), words)


def test_methods_option_is_accepted_before_and_after_the_action(
    capsys: pytest.CaptureFixture[str], methods_dir: Path
) -> None:
    for args in (
        ["methods", "--methods", str(methods_dir), "list"],
        ["methods", "list", "--methods", str(methods_dir)],
        ["methods", "show", "put_in", "--methods", str(methods_dir)],
    ):
        code, out, err = run_cli(capsys, *args)
        assert code == 0 and "put_in" in out, (args, err)


@pytest.mark.parametrize("command", [["run", "-"], ["chat"], ["methods", "list"]])
def test_methods_naming_a_file_is_one_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, command: list[str]
) -> None:
    file = tmp_path / "methods.txt"
    file.write_text("not a directory", encoding="utf-8")
    one_line_error(*run_cli(capsys, *command, "--methods", str(file)), "is a file, not a directory")


def test_forget_refuses_a_path_and_touches_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, methods_dir: Path
) -> None:
    victim = tmp_path / "victim" / "put_in.yaml"
    victim.parent.mkdir()
    victim.write_text("keep me", encoding="utf-8")
    code, out, err = run_cli(
        capsys, "methods", "forget", "../victim/put_in", "--methods", str(methods_dir)
    )
    one_line_error(code, out, err, "not a method name")
    assert victim.read_text(encoding="utf-8") == "keep me"


def test_export_onto_a_file_is_one_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, methods_dir: Path
) -> None:
    target = tmp_path / "export.txt"
    target.write_text("a file", encoding="utf-8")
    code, out, err = run_cli(
        capsys, "methods", "export", str(target), "--methods", str(methods_dir)
    )
    one_line_error(code, out, err, "is a file, not a directory")
    assert target.read_text(encoding="utf-8") == "a file"


def test_import_refuses_recursion_and_writes_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, methods_dir: Path
) -> None:
    source = tmp_path / "incoming"
    source.mkdir()
    (source / "tidy.yaml").write_text(
        "format: 1\nlabel: tidy\nmethods:\n- label: tidy\n  params: [{name: x, type: block}]\n"
        "  steps: ['move_to(?x)', 'tidy(?x)']\n",
        encoding="utf-8",
    )
    code, out, _ = run_cli(capsys, "methods", "import", str(source), "--methods", str(methods_dir))
    assert code == 2 and "tidy calls itself as its last step" in out
    assert not (methods_dir / "tidy.yaml").exists()


def test_a_disk_that_refuses_is_one_line(
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    methods_dir: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def refuse(path: Path, data: bytes) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("lingua_bt.memory.store.atomic_write", refuse)
    code, out, err = run_cli(
        capsys, "methods", "export", str(tmp_path / "out"), "--methods", str(methods_dir)
    )
    one_line_error(code, out, err, "No space left on device")


SCRIPT = (
    "\ufeff@spawn block color=red on=table # the block\r\n"
    "@spawn block in=box\r\n"
    "pick up the red block\r\n"
    "@advance -5s\r\n"
    "say \x1b[31mred\x1b[0m\r\n"
)


def test_run_names_bad_lines_plays_the_rest_and_writes_the_state(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, methods_dir: Path
) -> None:
    script, state = tmp_path / "s.txt", tmp_path / "state.json"
    script.write_bytes(SCRIPT.encode("utf-8"))
    code, out, err = run_cli(
        capsys, "run", str(script), "--methods", str(methods_dir), "--state-json", str(state)
    )
    assert code == 2  # a usage error in the script, reported; the rest ran
    assert [line.split(": ")[1] for line in err.splitlines()] == [
        f"{script} line 2",
        f"{script} line 4",
    ]
    assert "(a red block appears on the table)" in out and "\x1b" not in out
    assert ["holding", "gripper", "block_1"] in json.loads(state.read_text())["relations"]


def test_state_json_into_a_missing_directory_is_refused_before_the_script_runs(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, methods_dir: Path
) -> None:
    script = tmp_path / "s.txt"
    script.write_text("@spawn block color=red on=table\n", encoding="utf-8")
    missing = tmp_path / "nowhere" / "state.json"
    code, out, err = run_cli(
        capsys, "run", str(script), "--methods", str(methods_dir), "--state-json", str(missing)
    )
    one_line_error(code, out, err, "does not exist")
    assert "block appears" not in out  # checked first, not after the whole script


def test_run_reads_a_script_from_stdin(tmp_path: Path, methods_dir: Path) -> None:
    state = tmp_path / "state.json"
    done = process(
        "run", "-", "--methods", str(methods_dir), "--state-json", str(state), stdin=SCRIPT
    )
    assert done.returncode == 2 and "stdin line 2" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr
    assert ["holding", "gripper", "block_1"] in json.loads(state.read_text())["relations"]


def test_a_closed_pipe_ends_quietly(tmp_path: Path) -> None:
    source = tmp_path / "many.txt"
    source.write_text("pick up the block\n" * 3000, encoding="utf-8")
    parse = subprocess.Popen(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", "parse", "--jsonl", str(source)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert parse.stdout is not None and parse.stderr is not None
    first = parse.stdout.readline()  # like '| head -1': read one line, then hang up
    parse.stdout.close()
    err = parse.stderr.read().decode()
    code = parse.wait(timeout=120)
    assert json.loads(first)["ok"] is True
    assert code == 141 and err == "", err


def test_undecodable_stdin_is_replaced_not_a_traceback() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", "parse", "--jsonl", "-"],
        input=b"pick up the block \xff\xfe\n",
        capture_output=True,
        timeout=120,
    )
    assert done.returncode == 0 and b"Traceback" not in done.stderr
    assert json.loads(done.stdout.splitlines()[0])["ok"] in (True, False)


def test_run_names_a_broken_method_file_as_chat_does(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    methods = tmp_path / "methods"
    methods.mkdir()
    (methods / "stow.yaml").write_text("format: 1\nmethods:\n  - label: [stow\n", encoding="utf-8")
    script = tmp_path / "s.txt"
    script.write_text("@spawn block color=red on=table\n", encoding="utf-8")
    main(["chat", "--methods", str(methods)])  # stdin is empty under pytest: it just starts
    chat_out, _ = capsys.readouterr()
    code, out, _err = run_cli(capsys, "run", str(script), "--methods", str(methods))
    assert code == 0
    named = [line for line in out.splitlines() if "stow.yaml" in line]
    assert named and named[0].startswith("R: ") and "method file stow.yaml" in named[0]
    assert named[0] in chat_out.splitlines()
    assert out.index("stow.yaml") < out.index("block appears")  # said before the script runs
