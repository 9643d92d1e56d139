"""The README's examples are run, so the front door stays true."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from lingua_bt.interfaces.cli import main

README = Path(__file__).resolve().parents[1] / "README.md"
TEXT = README.read_text(encoding="utf-8")


def console_examples() -> list[tuple[list[str], list[str]]]:
    """Each ``$ lingua ...`` command of the console blocks with the lines shown after it."""
    examples: list[tuple[list[str], list[str]]] = []
    for block in re.findall(r"```console\n(.*?)```", TEXT, re.S):
        for line in block.splitlines():
            if line.startswith("$ "):
                words = shlex.split(line[2:])
                examples.append((words, []) if words[0] == "lingua" else ([], []))
            elif examples:
                examples[-1][1].append(line)
    return [(words[1:], shown) for words, shown in examples if words]


@pytest.mark.parametrize(("args", "shown"), console_examples())
def test_console_example(
    args: list[str],
    shown: list[str],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.chdir(README.parent)
    args = [str(tmp_path / a) if a.endswith(".json") else a for a in args]
    main(args)
    captured = capsys.readouterr()
    printed = (captured.out + captured.err).splitlines()
    assert [line for line in printed if not line.startswith("#") and line.strip()] == shown


def test_library_example(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    (code,) = re.findall(r"```python\n(.*?)```", TEXT, re.S)
    monkeypatch.chdir(README.parent)
    exec(compile(code, "README.md", "exec"), {})
    assert "['in', 'block_1', 'bin']" in capsys.readouterr().out
