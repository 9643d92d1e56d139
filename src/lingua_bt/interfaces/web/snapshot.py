"""Snapshots: the plain-data picture of one served robot at one tick (the JSON of every view).

A snapshot is built from the ``Session`` facade only (tree from ``session.root``, world from
``session.domain.state()``, methods from ``session.methods``) and nothing here changes the session.

Its cost per tick does not grow with the session: the transcript is not in it (only its length and
the lines added since the previous picture: the full log is served by ``/api/transcript``), the
method library is encoded again only when the registry changes, and each part is encoded to JSON
once, here. A ``Picture`` holds those encoded parts; every view, event and timeline entry is cut
from them, so JSON is encoded once per change, never once per reader.

The shape is documented in ``docs/web-api.md``; keep the two in step.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import py_trees
from py_trees.common import Status

from lingua_bt.dialogue.session import Session
from lingua_bt.domains.base import Domain
from lingua_bt.errors import LinguaError
from lingua_bt.memory.method import Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.render import notation
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.subtree import Subtree

Json = dict[str, Any]
Behaviour = py_trees.behaviour.Behaviour

STATUS = {
    Status.RUNNING: "RUNNING",
    Status.SUCCESS: "SUCCESS",
    Status.FAILURE: "FAILURE",
    Status.INVALID: "INVALID",
}
MAX_DELTA_LINES = 200  # transcript lines carried by one picture; more: the page asks for them


def encode(value: Any) -> str:
    """Compact JSON that any browser can parse: a non-finite number (which ``json`` would write
    as the invalid ``NaN``) becomes ``null``."""
    try:
        return json.dumps(value, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    except ValueError:
        return json.dumps(_finite(value), separators=(",", ":"), ensure_ascii=False)


def _finite(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    return value


def obj(pairs: Iterable[tuple[str, str]]) -> str:
    """A JSON object from already encoded members."""
    return "{" + ",".join(f"{json.dumps(k)}:{v}" for k, v in pairs) + "}"


# --- the tree -----------------------------------------------------------------------------------
def category(node: Behaviour) -> str:
    """The drawing category of a node: root, subtree, sequence, selector, parallel, decorator or
    leaf. Our own composites (Trigger...) that are none of py_trees' named kinds count as
    ``composite``; the page draws them like a sequence."""
    if isinstance(node, LinguaRoot):
        return "root"
    if isinstance(node, Subtree):
        return "subtree"
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.composites.Parallel):
        return "parallel"
    if isinstance(node, py_trees.decorators.Decorator):
        return "decorator"
    if isinstance(node, py_trees.composites.Composite):
        return "composite"
    return "leaf"


def running_path(root: Behaviour) -> list[str]:
    """Ids from the root down to the node doing the work now (the root's ``tip``).

    Following RUNNING children from the top is not enough: the Lingua root keeps paused older jobs
    RUNNING, and waiting triggers are RUNNING too. ``tip()`` knows which one is really ticking, and
    parent links give the path back up to the root.
    """
    if root.status != Status.RUNNING:
        return []
    tip = root.tip()
    path: list[str] = []
    node = tip
    while node is not None:
        path.append(str(node.id))
        if node is root:
            break
        node = node.parent
    if not path or path[-1] != str(root.id):
        return []
    path.reverse()
    return path if len(path) > 1 else []


def tree_json(node: Behaviour) -> Json:
    """One node and its children, recursively."""
    out: Json = {
        "id": str(node.id),
        "name": node.name,
        "type": category(node),
        "class": type(node).__name__,
        "status": STATUS.get(node.status, str(node.status)),
        "feedback_message": str(node.feedback_message or ""),
        "children": [tree_json(c) for c in node.children],
    }
    if getattr(node, "waiting", False):
        out["waiting"] = True
    return out


def count_nodes(tree: Json) -> int:
    return 1 + sum(count_nodes(c) for c in tree["children"])


# --- the world ----------------------------------------------------------------------------------
def regions(domain: Domain) -> dict[str, Json]:
    """Drawable areas of the world: ``{name: {"center": [x, y], "half": [hx, hy]}}`` (the same
    geometry the domain's relations test against)."""
    return {
        name: {"center": [cx, cy], "half": [hx, hy], "height": height}
        for name, ((cx, cy), (hx, hy), height) in domain.regions().items()
    }


def world_json(domain: Domain) -> Json:
    """``domain.state()`` (objects, relations, time) plus what the picture needs to draw it."""
    return {
        "domain": domain.name,
        "description": domain.description,
        **domain.state(),
        "regions": regions(domain),
        "bounds": domain.bounds(),
        "axes": list(domain.plan_axes),
    }


# --- the methods ---------------------------------------------------------------------------------
def body_notation(method: Method) -> str:
    """The compact notation of a composite method's body."""
    if method.body is None:
        return ""
    try:
        return notation(compile_frame(method.body))
    except LinguaError as err:  # a body the compiler rejects is shown, not hidden
        return f"(cannot compile: {err.message})"


def method_json(method: Method) -> Json:
    return {
        "label": method.label,
        "signature": method.signature,
        "params": [{"name": p.name, "type": p.type} for p in method.params],
        "preconditions": [str(c) for c in method.preconditions],
        "effects": [str(c) for c in method.effects],
        "body": body_notation(method),
        "primitive": method.primitive,
        "learned": method.learned,
        "doc": method.doc,
        "words": method.words,
    }


def methods_json(registry: MethodRegistry) -> list[Json]:
    """Composite methods first (what the robot was taught), then primitives, each by label."""
    methods = list(registry)
    methods.sort(key=lambda m: (m.primitive is not None, m.label))
    return [method_json(m) for m in methods]


class MethodsView:
    """The encoded method library, rebuilt only when the registry holds other method objects
    (methods are frozen: a lesson or a forget replaces objects, it never edits one)."""

    def __init__(self) -> None:
        self._key: tuple[int, ...] = ()
        self._methods: list[Method] = []  # keeps the keyed objects alive, so ids stay unique
        self.encoded = "[]"

    def of(self, registry: MethodRegistry) -> str:
        methods = list(registry)
        key = tuple(id(m) for m in methods)
        if key != self._key:
            self._key, self._methods = key, methods
            self.encoded = encode(methods_json(registry))
        return self.encoded


# --- the whole picture -----------------------------------------------------------------------
@dataclass(frozen=True)
class Picture:
    """One tick, encoded: ``parts`` are the JSON of each snapshot member except the clock."""

    tick: int
    time_s: float
    busy: bool
    nodes: int
    transcript_total: int
    parts: dict[str, str]  # name -> JSON text ("world" without its time_s)

    def same_view(self, other: Picture | None) -> bool:
        """Would a person see the same thing (everything but the tick counter and the clock; the
        transcript by its length, as its delta is relative to the picture before)?"""
        if other is None or other.transcript_total != self.transcript_total:
            return False
        return all(v == other.parts[k] for k, v in self.parts.items() if k != "transcript")

    def world(self) -> str:
        rest = self.parts["world"][1:]
        return f'{{"time_s":{encode(self.time_s)}' + ("," + rest if rest != "}" else "}")

    def member(self, name: str) -> str:
        if name == "tick":
            return str(self.tick)
        if name == "time_s":
            return encode(self.time_s)
        if name == "world":
            return self.world()
        return self.parts[name]

    def view(self, *names: str, extra: Iterable[tuple[str, str]] = ()) -> str:
        """A JSON object of some members (and extra encoded ones)."""
        return obj([*((n, self.member(n)) for n in names), *extra])

    def json(self, extra: Iterable[tuple[str, str]] = ()) -> str:
        """The whole snapshot (what ``/api/state`` and the event stream carry)."""
        return self.view("tick", "time_s", *self.parts, extra=extra)

    @functools.cached_property
    def encoded(self) -> str:
        """``json()``, made once per picture however many readers ask."""
        return self.json()

    @functools.cached_property
    def event(self) -> bytes:
        """The server-sent event carrying this picture, framed once for every open stream
        (compact JSON has no newline, so it is one ``data:`` line)."""
        return f"event: snapshot\r\nid: {self.tick}\r\ndata: {self.encoded}\r\n\r\n".encode(
            "utf-8", "replace"
        )

    def with_members(self, extra: Iterable[tuple[str, str]]) -> str:
        """The whole snapshot with more members, cut from ``encoded`` (no re-assembly)."""
        more = ",".join(f"{json.dumps(k)}:{v}" for k, v in extra)
        return self.encoded[:-1] + ("," + more if more else "") + "}"

    def bytes(self) -> int:
        return sum(len(v) for v in self.parts.values())


def picture(
    session: Session, methods: MethodsView, transcript_from: int, pending: int = 0
) -> Picture:
    """The session now. ``transcript_from``: the transcript length the previous picture showed
    (its later lines, up to ``MAX_DELTA_LINES``, travel with this one)."""
    root = session.root
    tree = tree_json(root)
    world = world_json(session.domain)
    time_s = world.pop("time_s")
    total = len(session.transcript)
    start = max(transcript_from, total - MAX_DELTA_LINES)
    delta = [line.to_dict() for line in session.transcript[start:total]]
    busy = session.busy
    nodes = count_nodes(tree)
    parts = {
        "domain": encode(session.domain.name),
        "busy": encode(busy),
        "pending": encode(len(session.inbox) + pending),
        "tree": encode(tree),
        "nodes": str(nodes),
        "notation": encode(notation(root)),
        "running_path": encode(running_path(root)),
        "transcript": encode({"total": total, "from": start, "lines": delta}),
        "world": encode(world),
        "methods": methods.of(session.methods),
    }
    return Picture(session.ticks, time_s, busy, nodes, total, parts)


def snapshot(session: Session) -> Json:
    """The snapshot of a session as plain data (the JSON of ``/api/state`` without the timeline;
    its transcript delta is the whole transcript)."""
    return json.loads(picture(session, MethodsView(), 0).json())  # type: ignore[no-any-return]
