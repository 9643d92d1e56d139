"""Every construct does what it says when it runs: the conformance scripts, construct × domain.

Each script in ``scripts/<domain>/`` runs through the Session in-process (all of them) and
through ``lingua run`` as a real process (one per construct and domain where the construct has
a script there, at most ``PROCESS_PER_DOMAIN`` per domain), and must end in the world, with the
robot lines, the idleness and the simulated time its ``#!`` lines give (see ``spec.py``).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conformance_spec import all_specs, methods_dir, problems, run  # type: ignore[import-not-found]

SPECS = all_specs()
DOMAINS = ("tabletop", "patrol", "bell")
PROCESS_PER_DOMAIN = 3


def test_there_are_enough_scripts_over_every_domain() -> None:
    assert len(SPECS) >= 80
    for domain in DOMAINS:
        constructs = {s.construct for s in SPECS if s.domain == domain}
        assert len(constructs) >= 8, (domain, constructs)


@pytest.mark.parametrize("spec", SPECS, ids=[s.name for s in SPECS])
def test_script_in_process(spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    session, said = run(spec, tmp_path)
    state = session.domain.state()
    idle = session.root.idle and not session.awaiting
    assert not problems(spec, state, said, idle), problems(spec, state, said, idle)


def _unwrapped(out: str) -> list[str]:
    """The transcript lines of ``lingua run``'s output, long ones joined again (piped output is
    wrapped at 160 columns)."""
    lines: list[str] = []
    for line in out.splitlines():
        if lines and not line.startswith(("H: ", "R: ", "(")):
            lines[-1] += " " + line
        else:
            lines.append(line)
    return lines


def _process_subset() -> list:  # type: ignore[type-arg]
    chosen = []
    for domain in DOMAINS:
        seen: set[str] = set()
        for spec in SPECS:
            if spec.domain == domain and spec.construct not in seen:
                seen.add(spec.construct)
                chosen.append(spec)
            if len(seen) >= PROCESS_PER_DOMAIN:
                break
    return chosen


PROCESS = _process_subset()


@pytest.mark.parametrize("spec", PROCESS, ids=[s.name for s in PROCESS])
def test_script_through_lingua_run(spec, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    state_file = tmp_path / "state.json"
    args = [sys.executable, "-m", "lingua_bt.interfaces.cli", "run", "--domain", spec.domain]
    args += ["--methods", str(methods_dir(spec, tmp_path)), "--max-ticks", str(spec.max_ticks)]
    args += [str(spec.path), "--state-json", str(state_file)]
    if spec.quiet:
        args.append("--quiet")
    done = subprocess.run(args, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    said = [line[3:] for line in _unwrapped(done.stdout) if line.startswith("R: ")]
    state = json.loads(state_file.read_text())
    assert not problems(spec, state, said, None), problems(spec, state, said, None)


def test_the_table_in_docs_semantics_counts_the_scripts() -> None:
    """docs/semantics.md's construct × domain table says how many scripts each cell has."""
    doc = (Path(__file__).parents[2] / "docs" / "semantics.md").read_text(encoding="utf-8")
    table = doc.split("## The conformance suite", 1)[1]
    written: dict[tuple[str, str], int] = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 4 or (not cells[1][:1].isdigit() and cells[1][:1] != "—"):
            continue
        construct = cells[0].split(" (")[0].split(" ")[0]
        for domain, cell in zip(DOMAINS, cells[1:], strict=True):
            written[(construct, domain)] = int(cell.split()[0]) if cell[:1].isdigit() else 0
    counted: dict[tuple[str, str], int] = {}
    for spec in SPECS:
        counted[(spec.construct, spec.domain)] = counted.get((spec.construct, spec.domain), 0) + 1
    constructs = {c for c, _ in written}
    assert constructs == {s.construct for s in SPECS}
    assert {k: v for k, v in written.items() if v} == counted
