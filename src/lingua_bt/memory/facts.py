"""What the person taught about a world, kept beside the methods: named places and told facts.

Methods are about kinds of things; a few lessons are about *this* world: "this is the kitchen"
names a place (a saved ``patrol`` goes there after a restart), "the kitchen is next to the
lounge" tells a fact. They are kept per domain in ``<methods>/world/<domain>.yaml``, a
human-readable file with a ``format`` number, written with the method store's safe files
(``memory.files``: atomic, under the methods directory's lock, each replaced version kept in
``world/.history/``, the last ``keep``). Loading a missing file gives nothing; an unreadable one is
reported by name, as a method file is, and taught nothing; a disk that refuses the write raises
``StoreError``, as the method store does.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from lingua_bt.errors import MethodFileError, StoreError
from lingua_bt.memory.files import DirectoryLock, History, atomic_write
from lingua_bt.memory.store import default_keep
from lingua_bt.world.kb import Fact, Thing

FORMAT = 1
FOLDER = "world"


@dataclass
class Taught:
    """The things and facts of one world that the person taught."""

    things: list[Thing] = field(default_factory=list)
    facts: list[Fact] = field(default_factory=list)

    def to_dict(self, domain: str) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "domain": domain,
            "places": [
                {
                    "id": t.id,
                    "type": t.type,
                    "names": list(t.names),
                    "position": [round(c, 4) for c in t.position],
                }
                for t in self.things
            ],
            "facts": [list(fact) for fact in self.facts],
        }

    @staticmethod
    def from_dict(doc: Any) -> Taught:
        if not isinstance(doc, dict):
            raise ValueError("not a mapping with places and facts")
        if int(doc.get("format", FORMAT)) > FORMAT:
            raise ValueError(f"format {doc['format']}; I only know formats up to {FORMAT}")
        things = []
        for place in doc.get("places") or []:
            x, y, z = (float(c) for c in place["position"])
            names = tuple(str(n) for n in place.get("names") or ())
            things.append(
                Thing(str(place["id"]), str(place.get("type", "place")), {}, (x, y, z), names)
            )
        facts = [tuple(str(t) for t in fact) for fact in doc.get("facts") or []]
        if any(not 2 <= len(fact) <= 3 for fact in facts):
            raise ValueError("a fact is [predicate, term] or [predicate, term, term]")
        return Taught(things, facts)


class FactStore:
    """The taught things of one domain, in a methods directory."""

    def __init__(self, methods_dir: Path | str, domain: str, keep: int | None = None) -> None:
        self.methods_dir = Path(methods_dir)
        self.directory = self.methods_dir / FOLDER
        self.domain = domain
        self.path = self.directory / f"{domain}.yaml"
        self.history = History(self.directory / ".history", keep or default_keep())

    def load(self) -> Taught:
        if not self.path.exists():
            return Taught()
        try:
            return Taught.from_dict(yaml.safe_load(self.path.read_text(encoding="utf-8")))
        except (
            OSError,
            UnicodeDecodeError,
            yaml.YAMLError,
            KeyError,
            TypeError,
            ValueError,
        ) as err:
            first = (str(err).strip().splitlines() or [type(err).__name__])[0]
            raise MethodFileError(
                f"I can't read what you taught me about this world ({FOLDER}/{self.path.name}): "
                f"{first}; I left it alone.",
                path=str(self.path),
            ) from None

    def save(self, taught: Taught) -> None:
        data = yaml.safe_dump(
            taught.to_dict(self.domain), sort_keys=False, allow_unicode=True, width=100
        ).encode("utf-8")
        with self._writing():
            if self.path.exists():
                if self.path.read_bytes() == data:
                    return
                self.history.add(self.path)  # the version this one replaces stays
            atomic_write(self.path, data)

    @contextlib.contextmanager
    def _writing(self) -> Iterator[None]:
        """The folder made, the methods directory locked; a refusing disk is a ``StoreError``."""
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            with DirectoryLock(self.methods_dir).held():
                yield
        except OSError as err:
            reason = err.strerror or type(err).__name__
            raise StoreError(
                f"I couldn't write {FOLDER}/{self.path.name} in {self.methods_dir}: {reason}.",
                errno=err.errno,
            ) from None
