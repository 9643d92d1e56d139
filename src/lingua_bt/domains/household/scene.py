"""Reading the VEIL-500 environment files and ``Objects.xml``.

An environment file lists objects: a name, a position ``(x, y, z)`` (y is up; parts without a
place of their own, like buttons and knobs, sit at ``-200,-200,-200``), a rotation, and states
``<statename>/<statevalue>`` whose values are ``True``/``False``, numbers (``ScoopsLeft`` 2,
``HasChips`` 12) or words (``Volume`` Low). ``Objects.xml`` gives each class (several ``<name>``s
may share one entry, and a class may appear in several entries, which add up) its states with
defaults and its affordances; its layout is irregular (affordances and states sometimes inside
``<attributes>``, sometimes not), so every ``<state>``/``<affordance>`` below an entry counts.

Nothing here decides what the data means: that is ``states`` (names) and ``domain`` (relations).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from lingua_bt.domains.household.naming import class_key
from lingua_bt.errors import UsageError

Position = tuple[float, float, float]
VIRTUAL = -200.0  # the coordinate of objects that have no place of their own
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE]-?\d+)?")


@dataclass(frozen=True)
class SceneObject:
    name: str
    position: Position | None  # None: a part with no place of its own (a button, a knob)
    states: dict[str, str] = field(default_factory=dict)  # as written: "True", "2", "Low"


@dataclass(frozen=True)
class Scene:
    name: str  # "kitchen3"
    objects: tuple[SceneObject, ...]


@dataclass
class ClassInfo:
    states: dict[str, str] = field(default_factory=dict)  # state name -> default
    affordances: set[str] = field(default_factory=set)


def parse_position(text: str | None) -> Position | None:
    numbers = [float(n) for n in _NUMBER.findall(text or "")]
    if len(numbers) < 3 or all(abs(n - VIRTUAL) < 1e-6 for n in numbers[:3]):
        return None
    return (numbers[0], numbers[1], numbers[2])


def _parse(path: Path) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except OSError as err:
        raise UsageError(f"can't read {path}: {err.strerror or err}") from None
    except ET.ParseError as err:
        raise UsageError(f"{path} is not a valid XML file: {err}") from None


def load_scene(path: Path) -> Scene:
    """The objects of one environment file."""
    root = _parse(path)
    objects = []
    for node in root.iter("object"):
        name = (node.findtext("name") or "").strip()
        if not name:
            continue
        states = {}
        for state in node.iter("state"):
            key = (state.findtext("statename") or state.findtext("stateName") or "").strip()
            if key:
                value = state.findtext("statevalue") or state.findtext("stateValue") or ""
                states[key] = value.strip()
        objects.append(SceneObject(name, parse_position(node.findtext("position")), states))
    if not objects:
        raise UsageError(f"{path} has no <object> entries: is it a VEIL-500 environment?")
    return Scene(path.stem, tuple(objects))


def load_catalog(path: Path) -> dict[str, ClassInfo]:
    """``Objects.xml``: class type (``tv_remote``) -> states with defaults, affordances."""
    root = _parse(path)
    catalog: dict[str, ClassInfo] = {}
    for entry in root.findall("object"):
        names = [n.text.strip() for n in entry.findall("name") if n.text and n.text.strip()]
        states: dict[str, str] = {}
        for holder in [entry, *entry.iter("property")]:
            for state in holder.iter("state") if holder is entry else [holder]:
                key = (state.findtext("stateName") or "").strip()
                if key:
                    states[key] = (state.findtext("default") or "").strip()
        affordances = {a.text.strip() for a in entry.iter("affordance") if a.text}
        for name in names:
            info = catalog.setdefault(class_key(name), ClassInfo())
            info.states.update(states)
            info.affordances |= affordances
    return catalog
