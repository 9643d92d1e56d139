"""The registry of actions: every primitive and every known method, looked up by label and types.

Lookup takes the label and, for each argument, the types of the objects it grounded to; a method
matches when each argument's type is its parameter's type or a subtype of it (so ``drive_to(place)``
and ``drive_to(thing)`` can share a label). Among matches the most specific wins. A parameter of
type ``name`` (``is(x: spot, name: name)``) takes a word that names nothing yet: its argument is
passed with the type ``name`` and matches only such a parameter.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from lingua_bt.memory.method import NAME_TYPE, Method
from lingua_bt.world.kb import TypeHierarchy


class MethodRegistry:
    """Methods by label, each label holding its overloads in the order they were added."""

    def __init__(self, methods: Iterable[Method] = ()) -> None:
        self._by_label: dict[str, list[Method]] = {}
        self.version = 0  # counts changes: what was looked up may be kept while it stays
        for m in methods:
            self.add(m)

    def add(self, method: Method) -> None:
        """Add a method, replacing an earlier one with the same label and parameter types."""
        overloads = self._by_label.setdefault(method.label, [])
        types = [p.type for p in method.params]
        overloads[:] = [m for m in overloads if [p.type for p in m.params] != types]
        overloads.append(method)
        self.version += 1

    def remove(self, label: str) -> list[Method]:
        self.version += 1
        return self._by_label.pop(label, [])

    def __contains__(self, label: str) -> bool:
        return label in self._by_label

    def labels(self) -> list[str]:
        return sorted(self._by_label)

    def overloads(self, label: str) -> list[Method]:
        return list(self._by_label.get(label, []))

    def __iter__(self):  # type: ignore[no-untyped-def]
        for label in self.labels():
            yield from self._by_label[label]

    def lookup(
        self, label: str, arg_types: Sequence[str | None], types: TypeHierarchy
    ) -> Method | None:
        """The most specific method of ``label`` whose parameters accept the argument types.

        An argument type of ``None`` (not grounded yet) matches any parameter; the type ``name``
        (a new name, see ``name_slots``) matches exactly the parameters of type ``name``.
        """
        best: tuple[int, Method] | None = None
        for method in self._by_label.get(label, []):
            if len(method.params) != len(arg_types):
                continue
            score = 0
            for param, arg in zip(method.params, arg_types, strict=True):
                if arg is None:
                    continue
                if param.is_name or arg == NAME_TYPE:
                    if param.is_name and arg == NAME_TYPE:
                        continue
                    break
                chain = types.ancestors(arg)
                if param.type not in chain:
                    break
                score -= chain.index(param.type)  # nearer ancestor = more specific
            else:
                if best is None or score > best[0]:
                    best = (score, method)
        return best[1] if best else None

    def name_slots(self, label: str, arity: int) -> set[int]:
        """Argument positions that take a new name in some method of ``label`` with ``arity``
        parameters (they are not grounded: "kitchen" in "this is the kitchen" names nothing yet)."""
        return {
            index
            for m in self._by_label.get(label, [])
            if len(m.params) == arity
            for index, p in enumerate(m.params)
            if p.is_name
        }

    def arities(self, label: str) -> set[int]:
        return {len(m.params) for m in self._by_label.get(label, [])}

    def resolve(self, name: str, arity: int) -> str | None:
        """The label a task called ``name`` with ``arity`` arguments means: its own, or the one
        label that extends it with a preposition ("move home" is ``move_to``), when that is
        unambiguous."""
        if arity in self.arities(name):
            return name
        extended = [
            label
            for label in self.labels()
            if label.startswith(name + "_")
            and arity in self.arities(label)
            and label.count("_") == name.count("_") + 1
        ]
        return extended[0] if len(extended) == 1 else None
