"""Snapshots: the plain-data picture of one served robot at one tick (the JSON of every view).

A snapshot is built from the ``Session`` facade only (tree from ``session.root``, transcript, world
from ``session.domain.state()``, methods from ``session.methods``) and is pure data: the page draws
it, the API returns it, the timeline keeps copies of it. Nothing here changes the session.

The shape is documented in ``docs/web-api.md``; keep the two in step.
"""

from __future__ import annotations

import hashlib
import json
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
_BODY_CACHE: dict[int, tuple[Method, str]] = {}


def body_notation(method: Method) -> str:
    """The compact notation of a composite method's body (cached per method object)."""
    if method.body is None:
        return ""
    hit = _BODY_CACHE.get(id(method))
    if hit is not None and hit[0] is method:
        return hit[1]
    try:
        text = notation(compile_frame(method.body))
    except LinguaError as err:  # a body the compiler rejects is shown, not hidden
        text = f"(cannot compile: {err.message})"
    _BODY_CACHE[id(method)] = (method, text)
    return text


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


# --- the whole snapshot -----------------------------------------------------------------------
def snapshot(session: Session) -> Json:
    """Everything the page shows, at the session's current tick."""
    root = session.root
    tree = tree_json(root)
    world = world_json(session.domain)
    return {
        "tick": session.ticks,
        "time_s": world["time_s"],
        "domain": session.domain.name,
        "busy": session.busy,
        "pending": len(session.inbox),
        "tree": tree,
        "nodes": count_nodes(tree),
        "notation": notation(root),
        "running_path": running_path(root),
        "transcript": [line.to_dict() for line in session.transcript],
        "world": world,
        "methods": methods_json(session.methods),
    }


def change_key(snap: Json) -> str:
    """A digest of what a person would see change: everything but the tick counter and the clock
    (those move every tick even when the robot stands idle)."""
    rest = {k: v for k, v in snap.items() if k not in ("tick", "time_s", "world")}
    rest["world"] = {k: v for k, v in snap["world"].items() if k != "time_s"}
    data = json.dumps(rest, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.blake2b(data.encode(), digest_size=12).hexdigest()
