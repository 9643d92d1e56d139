"""The type tree of a world: ``block`` under ``object`` under ``thing``.

Grounding and method lookup ask "is a block an object?" for every candidate and every overload, so
each type's chain of ancestors is worked out once and kept until the tree changes (``add``);
``version`` counts those changes, for the knowledge base's own version.
"""

from __future__ import annotations


class TypeHierarchy:
    """Single-inheritance type tree with ``thing`` at the root."""

    ROOT = "thing"

    def __init__(self, parents: dict[str, str] | None = None) -> None:
        self._parent: dict[str, str] = {}
        self._chains: dict[str, tuple[str, ...]] = {}  # known type -> itself and its ancestors
        self._sets: dict[str, frozenset[str]] = {}
        self.version = 0
        for child, parent in (parents or {}).items():
            self.add(child, parent)

    def add(self, type_: str, parent: str = ROOT) -> None:
        if type_ != self.ROOT and self._parent.get(type_) != parent:
            self._parent[type_] = parent
            self._chains.clear()
            self._sets.clear()
            self.version += 1

    def __contains__(self, type_: str) -> bool:
        return type_ == self.ROOT or type_ in self._parent

    def chain(self, type_: str) -> tuple[str, ...]:
        """The type itself and every supertype up to the root (kept for the types it knows; an
        unknown one is worked out each time, so asking about any word cannot grow the cache)."""
        found = self._chains.get(type_)
        if found is not None:
            return found
        chain = [type_]
        while chain[-1] in self._parent and len(chain) <= len(self._parent):
            chain.append(self._parent[chain[-1]])
        if chain[-1] != self.ROOT:
            chain.append(self.ROOT)
        found = tuple(chain)
        if type_ in self:
            self._chains[type_] = found
        return found

    def ancestors(self, type_: str) -> list[str]:
        """The type itself and every supertype up to the root."""
        return list(self.chain(type_))

    def is_a(self, type_: str, ancestor: str) -> bool:
        found = self._sets.get(type_)
        if found is None:
            found = frozenset(self.chain(type_))
            if type_ in self:
                self._sets[type_] = found
        return ancestor in found

    def types(self) -> list[str]:
        return [self.ROOT, *sorted(self._parent)]

    def to_dict(self) -> dict[str, str]:
        return dict(sorted(self._parent.items()))
