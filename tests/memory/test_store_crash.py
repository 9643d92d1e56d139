"""A bounded crash test of the store: a writer is killed with SIGKILL in the middle of saving,
a few times over; every method it reported saved is there, nothing is half-written, the history
holds only whole files and no temporary file survives the next load (issue 10)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from lingua_bt.memory.store import MethodStore

WRITER = """
import sys
from lingua_bt import frames as f
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.store import MethodStore

store = MethodStore(sys.argv[1], keep=5)
start = int(sys.argv[2])
for n in range(start, start + 10_000):
    # a new overload of one label: each save re-reads, merges, keeps the old file in the history
    store.add(Method("put", (Parameter("x", f"t{n}"),), body=f.Task("open", "open", None, ())))
    print(n, flush=True)
"""

KILLS = 3


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs POSIX signals")
def test_kill_minus_nine_during_saves_loses_nothing(tmp_path: Path) -> None:
    saved: list[int] = []
    for round_ in range(KILLS):
        writer = subprocess.Popen(
            [sys.executable, "-c", WRITER, str(tmp_path), str(len(saved) + 1000 * round_)],
            stdout=subprocess.PIPE,
            text=True,
        )
        assert writer.stdout is not None
        for _ in range(3 + 4 * round_):  # kill at a different point each round
            line = writer.stdout.readline()
            assert line, "the writer stopped by itself"
            saved.append(int(line))
        os.kill(writer.pid, signal.SIGKILL)  # most likely in the middle of the next save
        writer.wait(timeout=30)
        saved += [int(line) for line in writer.stdout.read().split()]  # printed before it died

        report = MethodStore(tmp_path).load()
        assert not report.errors, [e.message for e in report.errors]
        types = {m.params[0].type for m in report.methods if m.label == "put"}
        assert {f"t{n}" for n in saved} <= types  # every reported save survived
        assert not list(tmp_path.rglob("*.tmp"))  # the load cleaned what the kill left
        history = list((tmp_path / ".history").iterdir())
        assert history and all(p.stat().st_size > 0 for p in history)
        assert len(history) <= 5  # bounded: the last five versions
