"""``lingua bench coldstart``: how long a fresh ``lingua`` process takes, and what it loads.

Every row is a new interpreter, timed from outside (wall clock, start to exit), ``repeat`` times,
the rows interleaved so that other work on the machine falls on all of them alike; the table gives
the fastest run (other work only ever adds to it), the median, and the least CPU time (user +
system, of the whole process: less sensitive to other work than the wall time). Two floors come
first, so the rest can be read against the machine: the bare interpreter and ``import py_trees``.
Two rows are timed inside a fresh process instead, after its imports: loading the packaged
lexicon, and building the default parser with its first parse. For each ``lingua`` command a
probe run records the modules it imported and which of the session, the planner and the web stack
were among them (``lingua parse`` must load none: ``tests/cli/test_imports.py``).

The targets are issue 16's: ``lingua parse`` within 0.35 s, the lexicon loaded within 50 ms.
Writes ``coldstart.csv`` into the output directory.
"""

from __future__ import annotations

import csv
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

SENTENCE = "pick up the red block and put it in the bin"
CLI = (sys.executable, "-m", "lingua_bt.interfaces.cli")
# What a command that only parses has no use for (the names are module prefixes).
HEAVY = {
    "session": "lingua_bt.dialogue",
    "planner": "lingua_bt.planning",
    "web": "lingua_bt.interfaces.web",
}
TIMED_INSIDE = """
import time
{setup}
start = time.perf_counter()
{body}
print(time.perf_counter() - start)
"""  # the modules are imported before the clock starts
LEXICON = TIMED_INSIDE.format(
    setup="from lingua_bt.language.lexicon.wordnet import Lexicon", body="Lexicon()"
)
FIRST_PARSE = TIMED_INSIDE.format(
    setup="from lingua_bt.language.parser import default_parser",
    body=f"default_parser().parse({SENTENCE!r})",
)
PROBE = """
import json, sys
from lingua_bt.interfaces.cli import main
try:
    main(sys.argv[1:])
except SystemExit:
    pass
sys.stdout.flush()
print(json.dumps(sorted(sys.modules)), file=sys.stderr)
"""


@dataclass(frozen=True)
class Case:
    name: str
    argv: tuple[str, ...]  # a fresh process; timed from outside unless ``inside``
    target_s: float | None = None
    inside: bool = False  # the process prints the seconds it measured itself
    lingua: tuple[str, ...] | None = None  # the command's arguments, to probe its imports


@dataclass(frozen=True)
class Row:
    name: str
    fastest_s: float
    median_s: float
    cpu_s: float  # the least CPU time (user + system) of the process, whole
    target_s: float | None
    modules: int | None  # imported by the command (None: not a lingua command)
    heavy: tuple[str, ...]  # which of HEAVY it loaded

    @property
    def met(self) -> bool | None:
        return None if self.target_s is None else self.fastest_s <= self.target_s


def cases() -> list[Case]:
    parse = ("parse", SENTENCE)
    json_parse = (*parse, "--json")
    return [
        Case("python -c pass (interpreter floor)", (sys.executable, "-c", "pass")),
        Case("python -c 'import py_trees'", (sys.executable, "-c", "import py_trees")),
        Case("lingua --version", (*CLI, "--version"), lingua=("--version",)),
        Case(f'lingua parse "{SENTENCE}"', (*CLI, *parse), 0.35, lingua=parse),
        Case("lingua parse --json (same)", (*CLI, *json_parse), 0.35, lingua=(*parse, "--json")),
        Case("lexicon load, inside", (sys.executable, "-c", LEXICON), 0.05, inside=True),
        Case(
            "default parser + first parse, inside", (sys.executable, "-c", FIRST_PARSE), inside=True
        ),
    ]


def seconds(case: Case) -> float:
    """One fresh process of ``case``: its wall time, or the time it measured itself."""
    return timed(case)[0]


def timed(case: Case) -> tuple[float, float]:
    """One fresh process of ``case``: its wall time (or the time it measured itself) and the CPU
    time it used (user + system; less sensitive than the wall time to other work)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(case.argv, capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if case.inside:
        if done.returncode != 0:
            raise RuntimeError(f"{case.name}: {done.stderr.strip()[-300:]}")
        return float(done.stdout.split()[-1]), cpu
    return elapsed, cpu


def modules_of(arguments: tuple[str, ...]) -> list[str]:
    """The modules a fresh ``lingua ARGUMENTS`` imported."""
    done = subprocess.run(
        [sys.executable, "-c", PROBE, *arguments], capture_output=True, text=True, check=False
    )
    lines = done.stderr.strip().splitlines()
    if not lines:
        raise RuntimeError(f"lingua {' '.join(arguments)}: no module list (exit {done.returncode})")
    return list(json.loads(lines[-1]))


def heavy_in(modules: list[str]) -> tuple[str, ...]:
    return tuple(
        name
        for name, prefix in HEAVY.items()
        if any(m == prefix or m.startswith(prefix + ".") for m in modules)
    )


def measure(repeat: int) -> list[Row]:
    chosen = cases()
    times: dict[str, list[float]] = {c.name: [] for c in chosen}
    cpu: dict[str, list[float]] = {c.name: [] for c in chosen}
    for _ in range(repeat):  # interleaved: load on the machine falls on every row alike
        for case in chosen:
            wall, used = timed(case)
            times[case.name].append(wall)
            cpu[case.name].append(used)
    rows = []
    for case in chosen:
        modules = modules_of(case.lingua) if case.lingua is not None else None
        rows.append(
            Row(
                case.name,
                min(times[case.name]),
                statistics.median(times[case.name]),
                min(cpu[case.name]),
                case.target_s,
                len(modules) if modules is not None else None,
                heavy_in(modules) if modules is not None else (),
            )
        )
    return rows


def table(rows: list[Row], repeat: int) -> Table:
    t = Table(title=f"Cold start: fresh processes, {repeat} runs each, interleaved")
    columns = ("", "fastest", "median", "CPU", "target", "met", "modules", "session/planner/web")
    for column in columns:
        t.add_column(column, justify="left" if not column else "right")
    for r in rows:
        t.add_row(
            r.name,
            _s(r.fastest_s),
            _s(r.median_s),
            _s(r.cpu_s),
            f"≤ {_s(r.target_s)}" if r.target_s is not None else "",
            {True: "yes", False: "NO", None: ""}[r.met],
            str(r.modules) if r.modules is not None else "",
            (", ".join(r.heavy) or "none") if r.modules is not None else "",
        )
    return t


def save_csv(rows: list[Row], out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "coldstart.csv"
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(
            ["case", "fastest_s", "median_s", "cpu_s", "target_s", "met", "modules", "heavy"]
        )
        for r in rows:
            w.writerow(
                [
                    r.name,
                    f"{r.fastest_s:.4f}",
                    f"{r.median_s:.4f}",
                    f"{r.cpu_s:.4f}",
                    "" if r.target_s is None else r.target_s,
                    "" if r.met is None else r.met,
                    "" if r.modules is None else r.modules,
                    " ".join(r.heavy),
                ]
            )
    return path


def parse_seconds(runs: int) -> float:
    """The fastest of ``runs`` fresh ``lingua parse`` processes (``lingua bench veil``'s row)."""
    case = Case("lingua parse", (*CLI, "parse", SENTENCE))
    return min(seconds(case) for _ in range(runs))


def run(console: Console, out_dir: Path, repeat: int = 7) -> int:
    rows = measure(repeat)
    console.print(table(rows, repeat))
    console.print(
        "Wall time from outside unless the row says inside; the fastest run is compared with the "
        "target. Timings depend on the load of the machine: read them against the two floors "
        f"(load average now {_load()}).",
        markup=False,
    )
    console.print(f"Wrote {save_csv(rows, out_dir)}", markup=False)
    return 0


def _s(value: float) -> str:
    return f"{value * 1000:.0f} ms" if value < 1 else f"{value:.2f} s"


def _load() -> str:
    try:
        return " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover - not on this platform
        return "unknown"
