"""Reading the café domain description (``../shared/data/cafe/domain_spec.txt``) at load time.

The description is the one the instruction-to-goal systems are given (see its README): a line of
condition predicates (``RobotNear_<items_place>, On_<items>_<place>, ...``), lists of objects
(``<items>=['Coffee', ...]``, ``<items_place>=<items>+<place>``) and a few demonstrations
(``Instruction: ...`` followed by its goal). Nothing of it is copied into the code: the domain is
built from what this module reads, so a changed description changes the café.

Where it is: ``$LINGUA_CAFE_DATA`` (a folder holding ``domain_spec.txt``, or the file itself),
else ``../shared/data/cafe`` from the working directory, else beside the checkout (as CI has it).
"""

from __future__ import annotations

import ast
import os
import re
from dataclasses import dataclass
from pathlib import Path

from lingua_bt.errors import UsageError

ENV = "LINGUA_CAFE_DATA"
FILE = "domain_spec.txt"
_SECTION = re.compile(r"^\[(?P<name>[^\]]+)\]\s*$", re.M)
_LIST = re.compile(r"^<(?P<name>\w+)>\s*=\s*(?P<value>.+)$")
_PREDICATE = re.compile(r"(?P<name>[A-Za-z]+)((?:_<\w+>)+)")


@dataclass(frozen=True)
class Demonstration:
    instruction: str
    goal: str


@dataclass(frozen=True)
class CafeSpec:
    """The predicates (name -> the object list of each argument), the object lists and the
    demonstrations of a café description."""

    predicates: dict[str, tuple[str, ...]]
    objects: dict[str, tuple[str, ...]]
    demonstrations: tuple[Demonstration, ...]
    path: Path
    unions: frozenset[str] = frozenset()  # lists written as others joined: <items>+<place>

    def kinds(self, name: str) -> list[str]:
        """The object lists an object belongs to, in the order the description gives them."""
        return [kind for kind, members in self.objects.items() if name in members]

    def predicate_of(self, kind: str) -> list[str]:
        """The predicates whose (only or first) argument is of this kind."""
        return [p for p, args in self.predicates.items() if args and args[0] == kind]


def default_path() -> Path:
    """``$LINGUA_CAFE_DATA``, else ``../shared/data/cafe`` here, else beside the checkout."""
    env = os.environ.get(ENV)
    if env:
        return Path(env)
    here = Path("../shared/data/cafe")
    if here.is_dir():
        return here
    return Path(__file__).resolve().parents[5] / "shared" / "data" / "cafe"


def load(path: Path | None = None) -> CafeSpec:
    """Read a café description (a folder with ``domain_spec.txt``, or the file)."""
    where = path if path is not None else default_path()
    file = where / FILE if where.is_dir() else where
    try:
        text = file.read_text(encoding="utf-8")
    except OSError:
        raise UsageError(
            f"The café domain needs its description, {file}, and it is not there: put the "
            f"shared data beside the checkout or set {ENV} to the folder holding {FILE}."
        ) from None
    return parse(text, file)


def parse(text: str, path: Path = Path(FILE)) -> CafeSpec:
    sections = _sections(text)
    for needed in ("Condition Predicates", "Objects"):
        if needed not in sections:
            raise UsageError(f"{path}: there is no [{needed}] section.")
    objects, unions = _objects(sections["Objects"], path)
    predicates: dict[str, tuple[str, ...]] = {}
    for m in _PREDICATE.finditer(sections["Condition Predicates"]):
        kinds = tuple(re.findall(r"<(\w+)>", m.group(2)))
        missing = [k for k in kinds if k not in objects]
        if missing:
            raise UsageError(f"{path}: predicate {m.group('name')} names unknown <{missing[0]}>.")
        predicates[m.group("name")] = kinds
    if not predicates:
        raise UsageError(f"{path}: no predicates in [Condition Predicates].")
    demonstrations = _demonstrations(sections.get("Few-shot Demonstrations"))
    return CafeSpec(predicates, objects, demonstrations, path, unions)


def _sections(text: str) -> dict[str, str]:
    marks = list(_SECTION.finditer(text))
    return {
        m.group("name").strip(): text[
            m.end() : marks[i + 1].start() if i + 1 < len(marks) else None
        ]
        for i, m in enumerate(marks)
    }


def _objects(body: str, path: Path) -> tuple[dict[str, tuple[str, ...]], frozenset[str]]:
    """``<name>=[...]`` lists, and ``<a>=<b>+<c>`` unions, each name once, in order."""
    objects: dict[str, tuple[str, ...]] = {}
    unions: set[str] = set()
    for line in body.splitlines():
        m = _LIST.match(line.strip())
        if m is None:
            continue
        name, value = m.group("name"), m.group("value").strip()
        if value.startswith("["):
            try:
                members = ast.literal_eval(value)
            except (ValueError, SyntaxError):
                raise UsageError(f"{path}: the list <{name}> cannot be read.") from None
        else:
            unions.add(name)
            members = []
            for part in re.findall(r"<(\w+)>", value):
                if part not in objects:
                    raise UsageError(f"{path}: <{name}> uses <{part}> before it is given.")
                members.extend(objects[part])
        objects[name] = tuple(dict.fromkeys(str(m) for m in members))  # the lists repeat names
    return objects, frozenset(unions)


def _demonstrations(body: str | None) -> tuple[Demonstration, ...]:
    if not body:
        return ()
    lines = [line.strip() for line in body.splitlines() if line.strip()]
    found = []
    for line, following in zip(lines, [*lines[1:], ""], strict=True):
        if line.startswith("Instruction:") and following and not following.startswith("Instr"):
            found.append(Demonstration(line.removeprefix("Instruction:").strip(), following))
    return tuple(found)
