"""The shipped dialogue scripts, read as turns."""

from __future__ import annotations

from importlib import resources

from lingua_bt.dialogue.script import Turn, read_script

EXAMPLES = resources.files("lingua_bt") / "examples"


def turns(domain: str, name: str) -> list[Turn]:
    text = (EXAMPLES / domain / "scripts" / name).read_text(encoding="utf-8")
    return list(read_script(text.splitlines()))
