"""The held-out teaching set: load a dialogue file, play it, restart, play again, check.

Each file in ``dialogues/`` (format: ``dialogue.schema.json``, described in ``README.md``) is a
teaching dialogue and what must be true after it, then a second script played by a new session on
the same methods directory (a restart) in a new situation. ``play`` returns every problem found, in
words, so the test and the table (``tools/teaching_table.py``) report the same thing.
"""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain
from lingua_bt.memory.method import Condition

HERE = Path(__file__).resolve().parent
DIALOGUES = HERE / "dialogues"
SCHEMA = json.loads((HERE / "dialogue.schema.json").read_text(encoding="utf-8"))
EXAMPLE_METHODS = resources.files("lingua_bt") / "examples" / "tabletop" / "methods"
MAX_TICKS = 20_000  # per line, as ``lingua run``
TOLERANCE = 0.05  # metres, for positions


@dataclass
class Outcome:
    """What playing one dialogue found: the problems of each part, and the transcript."""

    name: str
    problems: dict[str, list[str]] = field(default_factory=dict)
    transcript: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return not any(self.problems.values())


def dialogue_files() -> list[Path]:
    return sorted(DIALOGUES.glob("*.yaml"))


def load(path: Path) -> dict[str, Any]:
    doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    jsonschema.validate(doc, SCHEMA)
    return doc


def play(path: Path, workdir: Path) -> Outcome:
    """Teach (first session), restart (second session on the same store), check both."""
    doc = load(path)
    store = workdir / "methods"
    if doc.get("methods") == "examples":
        shutil.copytree(str(EXAMPLE_METHODS), store)
    outcome = Outcome(path.stem)
    for part, spec in (("teaching", doc), ("after restart", doc["after_restart"])):
        session = Session.open(make_domain(doc["domain"]), store)
        start = len(session.transcript)
        list(run_script(session, read_script(spec["script"].splitlines()), MAX_TICKS))
        outcome.transcript += [f"-- {part}"] + [str(line) for line in session.transcript]
        outcome.problems[part] = check(session, start, spec["expect"])
    return outcome


def check(session: Session, start: int, expect: dict[str, Any]) -> list[str]:
    kb = session.domain.kb
    said = session.said_since(start)
    problems: list[str] = []
    if not session.root.idle or session.awaiting:
        problems.append(f"not idle at the end (state {session.state})")
    for text in expect.get("holds", []):
        if not _holds(session, text):
            problems.append(f"{text} does not hold")
    for text in expect.get("not_holds", []):
        if _holds(session, text):
            problems.append(f"{text} holds")
    options = expect.get("holds_one_of", [])
    if options and not any(_holds(session, t) for t in options):
        problems.append(f"none of {', '.join(options)} holds")
    for thing, (x, y) in expect.get("position", {}).items():
        px, py, _ = kb[thing].position
        if math.hypot(px - x, py - y) > TOLERANCE:
            problems.append(f"{thing} is at ({px:.2f}, {py:.2f}), not ({x}, {y})")
    if "on_segment" in expect:
        problems += _on_segment(session, *expect["on_segment"])
    asked = [line for line in said if line.endswith("?")]
    if "asks" in expect and asked != expect["asks"]:
        problems.append(f"asked {asked}, expected {expect['asks']}")
    for text in expect.get("said", []):
        if not any(text in line for line in said):
            problems.append(f"never said {text!r}")
    for text in expect.get("not_said", []):
        hits = [line for line in said if text in line]
        if hits:
            problems.append(f"said {text!r}: {hits[0]!r}")
    labels = set(session.store.labels()) if session.store is not None else set()
    for label in expect.get("learned", []):
        if label not in labels:
            problems.append(f"no method {label} was saved")
    for label in expect.get("not_learned", []):
        if label in labels:
            problems.append(f"a method {label} was saved")
    return problems


def _holds(session: Session, text: str) -> bool:
    atom = Condition.parse(text)
    return session.domain.kb.holds(atom.predicate, *atom.terms[:2])


def _on_segment(session: Session, thing: str, a: str, b: str) -> list[str]:
    kb = session.domain.kb
    for name in (thing, a, b):
        if name not in kb:
            return [f"there is no {name}"]
    (px, py, _), (ax, ay, _), (bx, by, _) = (kb[n].position for n in (thing, a, b))
    length = math.hypot(bx - ax, by - ay)
    along = ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / (length or 1.0)
    off = abs((px - ax) * (by - ay) - (py - ay) * (bx - ax)) / (length or 1.0)
    problems = []
    if off > TOLERANCE or not -TOLERANCE <= along <= length + TOLERANCE:
        problems.append(f"{thing} at ({px:.2f}, {py:.2f}) is not between the {a} and the {b}")
    if kb[thing].attributes.get("moving"):
        problems.append(f"{thing} is still moving")
    return problems
