"""Printing transcript lines in a terminal, the same way for every command."""

from __future__ import annotations

from rich.console import Console
from rich.text import Text

from lingua_bt.dialogue.session import Line

STYLES = {"H": "bold cyan", "R": "bold green"}


def print_line(console: Console, line: Line) -> None:
    """``H: ...`` / ``R: ...`` with the speaker coloured; simulator notes dim. The text itself is
    never read as markup (people type brackets too)."""
    if line.speaker == "#":
        console.print(Text(line.text, style="dim"))
        return
    console.print(Text.assemble((f"{line.speaker}: ", STYLES.get(line.speaker, "")), line.text))
