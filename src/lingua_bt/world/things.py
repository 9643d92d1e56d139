"""Things: the objects of a world, which tell their knowledge base whenever they change.

Domains move things and change their attributes directly (``block.position = ...``,
``gripper.attributes["holding"] = ...``, ``attributes.update(open=True)``). What the knowledge base
derives from them (its version, its indices, every condition cached on that version) would go stale
if a change could slip past it, so a ``Thing`` reports every assignment to its fields, and its
``attributes`` are an ``Attributes`` dict that reports every change made through any of its
methods; assigning a plain dict to ``attributes`` wraps it. Only real changes count: setting a value
it already has changes nothing.

Attribute values are replaced, never changed in place (``attributes["holding"] = sorted(...)``, not
``attributes["holding"].append(...)``): a change inside a value is not a change of the thing.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from lingua_bt.world.kb import KnowledgeBase

Position = tuple[float, float, float]
WATCHED = frozenset({"id", "type", "attributes", "position", "names"})


def same(a: Any, b: Any) -> bool:
    """Is ``b`` no change from ``a``? Equal values of one type (``1`` and ``True`` differ: an
    attribute that becomes ``True`` becomes a flag)."""
    if a is b:
        return True
    if type(a) is not type(b):
        return False
    try:
        return bool(a == b)
    except (TypeError, ValueError):  # values without a plain truth of equality
        return False


class Attributes(dict):  # type: ignore[type-arg]
    """A thing's attributes: a dict that tells its thing about every change."""

    __slots__ = ("_thing",)

    def __init__(
        self, items: Mapping[str, Any] | Iterable[Any] = (), *, thing: Thing | None = None
    ) -> None:
        super().__init__(items)
        self._thing = thing

    def _changed(self) -> None:
        if self._thing is not None:
            self._thing._changed("attributes")

    def __setitem__(self, key: str, value: Any) -> None:
        if key in self and same(dict.__getitem__(self, key), value):
            return
        super().__setitem__(key, value)
        self._changed()

    def __delitem__(self, key: str) -> None:
        super().__delitem__(key)
        self._changed()

    def update(self, *args: Any, **kwargs: Any) -> None:  # type: ignore[override]
        changed = False
        for key, value in dict(*args, **kwargs).items():
            if key not in self or not same(dict.__getitem__(self, key), value):
                super().__setitem__(key, value)
                changed = True
        if changed:
            self._changed()

    def __ior__(self, other: Any) -> Attributes:  # type: ignore[override,misc]
        self.update(other)
        return self

    def setdefault(self, key: str, default: Any = None) -> Any:
        if key not in self:
            self[key] = default
        return dict.__getitem__(self, key)

    def pop(self, key: str, *default: Any) -> Any:
        had = key in self
        value = super().pop(key, *default)
        if had:
            self._changed()
        return value

    def popitem(self) -> tuple[str, Any]:
        item = super().popitem()
        self._changed()
        return item

    def clear(self) -> None:
        if self:
            super().clear()
            self._changed()

    def __reduce__(self) -> tuple[Any, ...]:
        return (dict, (dict(self),))  # copied or pickled as a plain dict: its thing re-wraps it


@dataclass
class Thing:
    """One object of the world. Mutable: domains move things and change their attributes."""

    id: str
    type: str
    attributes: dict[str, Any] = field(default_factory=dict)
    position: Position = (0.0, 0.0, 0.0)
    names: tuple[str, ...] = ()  # extra nouns it answers to ("home" for the table)

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "attributes" and not (isinstance(value, Attributes) and value._thing is self):
            value = Attributes(value, thing=self)
        old = self.__dict__.get(name, value)
        object.__setattr__(self, name, value)
        if name in WATCHED and not same(old, value):
            self._changed(name)

    def _changed(self, field_name: str) -> None:
        for kb in self.__dict__.get("_owners", ()):
            kb._thing_changed(self, field_name)

    def _attach(self, kb: KnowledgeBase) -> None:
        owners: list[KnowledgeBase] = self.__dict__.setdefault("_owners", [])
        if not any(o is kb for o in owners):
            owners.append(kb)

    def _detach(self, kb: KnowledgeBase) -> None:
        owners = self.__dict__.get("_owners", [])
        owners[:] = [o for o in owners if o is not kb]

    def __getstate__(self) -> dict[str, Any]:
        # a copy belongs to no knowledge base until it is added to one
        return {k: v for k, v in self.__dict__.items() if k != "_owners"}

    def __setstate__(self, state: dict[str, Any]) -> None:
        for key, value in state.items():
            object.__setattr__(self, key, value)
        object.__setattr__(self, "attributes", Attributes(state.get("attributes", {}), thing=self))

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "type": self.type,
            "attributes": dict(self.attributes),
            "position": [round(c, 4) for c in self.position],
        }

    def describe(self) -> str:
        """A short phrase for people: "red block"."""
        colour = self.attributes.get("color")
        return f"{colour} {self.type}" if colour else self.type
