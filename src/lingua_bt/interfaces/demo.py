"""``lingua demo``: the whole teaching dialogue of scenarios.md §1, played from an empty methods
directory (a fresh temporary one unless ``--methods`` names one): the robot learns pick_up, put_in
and put_away by being told, then sorts the blocks that appear, and the world is shown as a table.

A ``--methods`` directory that already knows the lesson's tasks (a second ``lingua demo`` on the
same directory) is not taught again, which would replay the lesson's steps as commands: the demo
says so and only sorts, with what the robot knows."""

from __future__ import annotations

import tempfile
from importlib import resources
from pathlib import Path

from rich.console import Console
from rich.table import Table

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.interfaces.transcript import print_line

EXAMPLES = resources.files("lingua_bt") / "examples" / "tabletop"
TAUGHT = ("pick_up", "put_in", "put_away")  # what teach_sort.txt teaches


def run_demo(
    console: Console, methods: Path | None, show_tree: bool, max_ticks: int = 20_000
) -> int:
    with tempfile.TemporaryDirectory(prefix="lingua-demo-") as tmp:
        if methods is None:
            methods = Path(tmp) / "methods"
        session = Session.open(Tabletop(), methods)
        console.rule("[bold]lingua-bt demo: a robot arm sorts blocks")
        known = [label for label in TAUGHT if label in session.methods]
        name = "teach_sort.txt"
        if known:
            console.print(
                f"{methods} already knows {', '.join(known)}: I won't teach it again, "
                "only let it sort with what it knows.",
                highlight=False,
            )
            name = "sort_again.txt"
        script = (EXAMPLES / "scripts" / name).read_text(encoding="utf-8").splitlines()
        for line in run_script(session, read_script(script), max_ticks):
            print_line(console, line)
            if show_tree and line.speaker == "H":
                console.print(session.tree_text(), markup=False)
        table = Table(
            title="The world at the end",
            min_width=44,
            caption=f"{session.domain.clock.now():.1f} simulated seconds, {session.ticks} ticks",
        )
        for column in ("block", "colour", "where"):
            table.add_column(column)
        kb = session.domain.kb
        for block in kb.things("block"):
            where = next(
                (
                    p
                    for p in ("bin", "box", "table")
                    if kb.holds("in", block.id, p) or kb.holds("on", block.id, p)
                ),
                "held",
            )
            table.add_row(block.id, str(block.attributes.get("color", "")), where)
        console.print(table)
        learned = ", ".join(session.store.labels()) if session.store else "-"
        console.print(f"Learned methods: {learned}", highlight=False)
    return 0
