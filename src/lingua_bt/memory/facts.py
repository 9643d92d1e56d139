"""What the person taught about a world, kept beside the methods: named places and told facts.

Methods are about kinds of things; a few lessons are about *this* world: "this is the kitchen"
names a place (a saved ``patrol`` goes there after a restart), "the kitchen is next to the
lounge" tells a fact. They are kept per domain in ``<methods>/world/<domain>.yaml``, a
human-readable file with a ``format`` number, written atomically; each version it replaces is kept
in ``world/.history/`` (nothing taught is ever lost). Loading a missing file gives nothing; an
unreadable one is reported by name, as a method file is, and taught nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from lingua_bt.errors import MethodFileError
from lingua_bt.memory.store import MethodStore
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

    def __init__(self, methods_dir: Path | str, domain: str) -> None:
        self.directory = Path(methods_dir) / FOLDER
        self.domain = domain
        self.path = self.directory / f"{domain}.yaml"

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
        text = yaml.safe_dump(
            taught.to_dict(self.domain), sort_keys=False, allow_unicode=True, width=100
        )
        if self.path.exists() and self.path.read_text(encoding="utf-8") == text:
            return
        # the method store's own files: the same atomic replace and history
        store = MethodStore(self.directory)
        store.write(self.path.name, text)
