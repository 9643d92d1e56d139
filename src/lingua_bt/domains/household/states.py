"""State names: every spelling in the data mapped onto the PDDL's, and what each one means.

Read from ``data/states.yaml`` (documented there). Three kinds of state:

* *contents* (``Water``, ``Coffee``, ``Chips``...): ``(state X Water)`` is shown as
  ``contains(x, water)``, with ``water`` a thing of the knowledge base people can name;
* *flags* (``IsOn``, ``DoorIsOpen``, ``temperatureHigh``...): a one-place relation (``on``,
  ``open``, ``hot``) of the object or of one of its parts;
* ignored ones (``Color``).

``Filled`` (the flag "full") is in no rule of the PDDL, so nothing the rules do would touch it:
``settle_fullness`` keeps it the opposite of "empty", following what an object holds.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from typing import Any

import yaml

from lingua_bt.domains.household.naming import class_words


@dataclass(frozen=True)
class Flag:
    state: str  # PDDL name: "LeftDoorIsOpen"
    relation: str  # "open"
    part: str | None = None  # "LeftDoor": the state is about that part of the object


@dataclass
class StateNames:
    aliases: dict[str, str]
    contents: tuple[str, ...]
    flags: dict[str, Flag]
    filled: str
    false_values: frozenset[str]
    loud_volume: float
    ignored: frozenset[str]

    def canonical(self, name: str) -> str:
        """The PDDL's name for a state written ``name`` (case-insensitive)."""
        name = name.strip()
        aliased = self._aliases.get(name.lower(), name)
        return self._known.get(aliased.lower(), aliased)

    def __post_init__(self) -> None:
        self._known = {n.lower(): n for n in (*self.contents, *self.flags)}
        self._aliases = {k.lower(): v for k, v in self.aliases.items()}

    def truthy(self, state: str, value: str) -> bool:
        text = value.strip().lower()
        if state == "Volume":
            try:
                return float(text) >= self.loud_volume
            except ValueError:
                return text in ("true", "high")
        return text not in self.false_values

    def is_content(self, state: str) -> bool:
        return state in self.contents

    @staticmethod
    def content_type(state: str) -> str:
        """``EnergyDrink`` → ``energy_drink`` (the data files' key of a class of that name)."""
        return "_".join(class_words(state))


Fact = tuple[str, ...]


def settle_fullness(facts: set[Fact], touched: set[str], *, emptied: bool) -> None:
    """Make "full" agree with what each ``touched`` object holds, in place: an object that
    holds a content is full; with ``emptied`` (after a rule took contents away) one that holds
    none is no longer full. A data file's ``Filled=True`` with no content named is kept (it holds
    something the file does not name), so ``emptied`` is False when an environment is read."""
    names = state_names()
    contents = set(names.contents)
    for oid in touched:
        holds = any(f[0] == "state" and f[1] == oid and f[2] in contents for f in facts)
        if holds:
            facts.add(("state", oid, names.filled))
        elif emptied:
            facts.discard(("state", oid, names.filled))


@lru_cache(maxsize=1)
def state_names() -> StateNames:
    doc: dict[str, Any] = yaml.safe_load(
        files("lingua_bt.domains.household").joinpath("data/states.yaml").read_text("utf-8")
    )
    flags = {
        name: Flag(name, str(spec["relation"]), spec.get("part"))
        for name, spec in doc["flags"].items()
    }
    return StateNames(
        aliases=dict(doc.get("aliases", {})),
        contents=tuple(doc["contents"]),
        flags=flags,
        filled=str(doc.get("filled", "Filled")),
        false_values=frozenset(str(v).lower() for v in doc.get("false_values", [])),
        loud_volume=float(doc.get("loud_volume", 50)),
        ignored=frozenset(doc.get("ignored", [])),
    )
