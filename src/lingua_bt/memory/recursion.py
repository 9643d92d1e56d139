"""Recursion between methods, found before anything runs.

A composite method that calls itself, directly (``put_away`` → ``put_away``, as a tail call or
not) or through others (``stow`` → ``tidy`` → ``stow``), would expand for ever when it starts.
Methods are nodes ``(label, arity)``; a call is an edge to the composite overloads of its label
with that many arguments, unless a primitive of the same label and arity is there to take it (a
learned ``open(x: box)`` may well open the gripper with the primitive ``open(g: gripper)``).
Cycles are the strongly connected components with more than one node or with a self-loop.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from lingua_bt.frames import Sequence, Task, walk
from lingua_bt.memory.method import Method

Node = tuple[str, int]


@dataclass(frozen=True)
class Cycle:
    """Labels that call one another in a ring, in call order (the first one repeats at the end
    when described)."""

    labels: tuple[str, ...]
    tail: bool = False  # a single method whose last step calls itself

    def __str__(self) -> str:
        ring = " → ".join((*self.labels, self.labels[0]))
        if len(self.labels) == 1:
            how = "as its last step" if self.tail else "inside its own steps"
            return f"{self.labels[0]} calls itself {how} ({ring})"
        return f"{', '.join(self.labels[:-1])} and {self.labels[-1]} call each other ({ring})"


def calls(method: Method) -> list[tuple[str, int]]:
    """The ``(label, arity)`` of every task a composite method's body runs, in order."""
    if method.body is None:
        return []
    return [(f.name, len(f.args)) for f in walk(method.body) if isinstance(f, Task)]


def last_call(method: Method) -> tuple[str, int] | None:
    body = method.body
    while isinstance(body, Sequence) and body.children:
        body = body.children[-1]
    return (body.name, len(body.args)) if isinstance(body, Task) else None


def find_cycles(methods: Iterable[Method]) -> list[Cycle]:
    """Every recursion among ``methods`` (primitives included, so calls they take don't count)."""
    methods = list(methods)
    primitive = {(m.label, len(m.params)) for m in methods if m.primitive is not None}
    composite: dict[Node, list[Method]] = {}
    for m in methods:
        if m.body is not None:
            composite.setdefault((m.label, len(m.params)), []).append(m)
    known = set(composite) | primitive
    edges: dict[Node, list[Node]] = {}
    for node, overloads in composite.items():
        targets = (_resolve(call, known) for m in overloads for call in calls(m))
        edges[node] = [t for t in targets if t in composite and t not in primitive]
    cycles = []
    for component in _components(edges):
        if len(component) > 1 or component[0] in edges[component[0]]:
            ordered = _ring(component, edges)
            tail = len(ordered) == 1 and any(
                _resolve(last, known) == ordered[0]
                for m in composite[ordered[0]]
                if (last := last_call(m)) is not None
            )
            cycles.append(Cycle(tuple(label for label, _ in ordered), tail))
    return cycles


def _resolve(call: Node, known: set[Node]) -> Node | None:
    """The method a call reaches, as ``Subtree.resolve_label`` finds it: its own label, or the
    one label that extends it with a preposition ("move home" is ``move_to``)."""
    if call in known:
        return call
    name, arity = call
    extended = [
        node
        for node in known
        if node[1] == arity
        and node[0].startswith(name + "_")
        and node[0].count("_") == name.count("_") + 1
    ]
    return extended[0] if len(extended) == 1 else None


def _ring(component: list[Node], edges: dict[Node, list[Node]]) -> list[Node]:
    """The component's nodes in call order, starting from the smallest label."""
    members = set(component)
    start = min(component)
    ring, node = [start], start
    while True:
        nxt = next((n for n in edges[node] if n in members and n not in ring), None)
        if nxt is None:
            break
        ring.append(nxt)
        node = nxt
    ring += sorted(members - set(ring))
    return ring


def _components(edges: dict[Node, list[Node]]) -> list[list[Node]]:
    """Tarjan's strongly connected components, iteratively (no recursion limit to hit)."""
    index: dict[Node, int] = {}
    low: dict[Node, int] = {}
    on_stack: set[Node] = set()
    stack: list[Node] = []
    out: list[list[Node]] = []
    counter = 0
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(edges[child])))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                out.append(sorted(component))
    return out
