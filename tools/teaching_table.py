#!/usr/bin/env python3
"""Play the held-out teaching set (tests/teaching/dialogues) and print the table of outcomes.

Each dialogue is played twice, as the test does: the lesson, then a new session on the same
methods directory (a restart) in a new situation. The table says which part failed and the first
problem found; ``bench-results/teaching.csv`` keeps every problem.

Usage: python tools/teaching_table.py [--csv PATH] [NAME_PREFIX ...]
"""

from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

from rich.console import Console
from rich.table import Table

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "teaching"))

from teaching_set import Outcome, dialogue_files, load, play  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="only dialogues whose name starts so")
    parser.add_argument("--csv", type=Path, default=ROOT / "bench-results" / "teaching.csv")
    args = parser.parse_args(argv)
    paths = [p for p in dialogue_files() if not args.names or p.stem.startswith(tuple(args.names))]
    rows: list[tuple[str, str, Outcome]] = []
    for path in paths:
        with tempfile.TemporaryDirectory() as tmp:
            rows.append((path.stem, load(path)["domain"], play(path, Path(tmp))))
    table = Table(title="Held-out teaching set")
    for column in ("dialogue", "domain", "teaching", "after restart", "first problem"):
        table.add_column(column)
    for name, domain, outcome in rows:
        marks = ["pass" if not outcome.problems[p] else "FAIL" for p in outcome.problems]
        first = next((p for ps in outcome.problems.values() for p in ps), "")
        table.add_row(name, domain, *marks, first)
    passed = sum(o.passed for _, _, o in rows)
    table.caption = f"{passed} of {len(rows)} dialogues pass both parts"
    Console().print(table)
    args.csv.parent.mkdir(parents=True, exist_ok=True)
    with args.csv.open("w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh)
        out.writerow(["dialogue", "domain", "part", "problem"])
        for name, domain, outcome in rows:
            for part, problems in outcome.problems.items():
                for problem in problems or [""]:
                    out.writerow([name, domain, part, problem])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
