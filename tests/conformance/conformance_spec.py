"""Conformance scripts: a dialogue script with what must be true when it has run.

A conformance script is an ordinary dialogue script (``lingua run`` plays it as is) whose comment
lines starting ``#!`` say what running it must give::

    # construct: until            the construct it exercises (the table of docs/semantics.md)
    #! robot: Done: ...           every line the robot says, in order (none: it says nothing)
    #! holds: in block_1 bin      a relation of the final state (``--state-json``'s relations)
    #! absent: on block_1 table   a relation that must not hold at the end
    #! attribute: bell rings 2    an object's attribute at the end
    #! idle: yes                  the robot has nothing left running (yes) or has (no)
    #! seconds: 10..60            simulated seconds at the end, within these bounds
    #! max-ticks: 500             the tick budget per line (default 3000)
    #! methods: examples          start with the domain's shipped example methods
    #! quiet: yes                 play it with ``--quiet``

The domain is the name of the folder the script is in.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from lingua_bt.dialogue.script import close, read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains import make_domain

SCRIPTS = Path(__file__).parent / "scripts"
EXAMPLES = resources.files("lingua_bt") / "examples"
DEFAULT_MAX_TICKS = 3000


@dataclass
class Spec:
    path: Path
    domain: str
    construct: str = ""
    robot: list[str] = field(default_factory=list)
    holds: list[list[str]] = field(default_factory=list)
    absent: list[list[str]] = field(default_factory=list)
    attributes: list[tuple[str, str, str]] = field(default_factory=list)
    idle: bool = True
    seconds: tuple[float, float] = (0.0, float("inf"))
    max_ticks: int = DEFAULT_MAX_TICKS
    examples: bool = False
    quiet: bool = False

    @property
    def name(self) -> str:
        return f"{self.domain}/{self.path.stem}"

    @property
    def lines(self) -> list[str]:
        return self.path.read_text(encoding="utf-8").splitlines()


def load(path: Path) -> Spec:
    spec = Spec(path, path.parent.name)
    for line in spec.lines:
        if line.startswith("# construct:"):
            spec.construct = line.split(":", 1)[1].strip()
        if not line.startswith("#!"):
            continue
        key, _, value = line[2:].partition(":")
        key, value = key.strip(), value.strip()
        if key == "robot":
            spec.robot.append(value)
        elif key == "holds":
            spec.holds.append(value.split())
        elif key == "absent":
            spec.absent.append(value.split())
        elif key == "attribute":
            thing, name, expected = value.split(maxsplit=2)
            spec.attributes.append((thing, name, expected))
        elif key == "idle":
            spec.idle = value == "yes"
        elif key == "seconds":
            low, _, high = value.partition("..")
            spec.seconds = (float(low), float(high))
        elif key == "max-ticks":
            spec.max_ticks = int(value)
        elif key == "methods":
            spec.examples = value == "examples"
        elif key == "quiet":
            spec.quiet = value == "yes"
        else:
            raise ValueError(f"{path}: unknown key {key!r}")
    if not spec.construct:
        raise ValueError(f"{path}: no '# construct:' line")
    return spec


def all_specs() -> list[Spec]:
    return [load(p) for p in sorted(SCRIPTS.glob("*/*.txt"))]


def methods_dir(spec: Spec, tmp: Path) -> Path:
    """A methods directory for the script: empty, or a copy of the domain's example methods."""
    target = tmp / "methods"
    source = EXAMPLES / spec.domain / "methods"
    if spec.examples:
        shutil.copytree(str(source), target)
    return target


def run(spec: Spec, tmp: Path) -> tuple[Session, list[str]]:
    """Play the script in-process; the session and what the robot said."""
    session = Session.open(make_domain(spec.domain), methods_dir(spec, tmp))
    lines = list(run_script(session, read_script(spec.lines), spec.max_ticks, quiet=spec.quiet))
    lines += close(session)
    return session, [line.text for line in lines if line.speaker == "R"]


def problems(spec: Spec, state: dict, said: list[str], idle: bool | None) -> list[str]:
    """What in the outcome differs from the script's expectations (empty: it conforms)."""
    out = []
    if said != spec.robot:
        out.append(f"robot said {said!r}, expected {spec.robot!r}")
    relations = state["relations"]
    out += [f"{r} does not hold" for r in spec.holds if r not in relations]
    out += [f"{r} holds" for r in spec.absent if r in relations]
    objects = {o["id"]: o for o in state["objects"]}
    for thing, name, expected in spec.attributes:
        value = objects.get(thing, {}).get("attributes", {}).get(name)
        if str(value) != expected:
            out.append(f"{thing}.{name} is {value!r}, expected {expected}")
    low, high = spec.seconds
    if not low <= state["time_s"] <= high:
        out.append(f"took {state['time_s']} s, expected {low}..{high}")
    if idle is not None and idle != spec.idle:
        out.append(f"idle is {idle}, expected {spec.idle}")
    return out
