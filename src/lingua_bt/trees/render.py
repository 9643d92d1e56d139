"""Renderings of a behaviour tree: the compact notation and the terminal view.

The compact notation (``docs/notation.md``) is stable: same tree, same string; golden tests rely on
it. Our own nodes say how they are written (``notation()``); py_trees' composites and decorators are
written by class name.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Status


def notation(node: py_trees.behaviour.Behaviour) -> str:
    """The paper's one-line notation of a tree: ``Sequence(Subtree("pick_up", "block"), ...)``."""
    own = getattr(node, "notation", None)
    if callable(own):
        return str(own())
    if isinstance(node, py_trees.decorators.Inverter):
        return f"Inverter({notation(node.decorated)})"
    kind = type(node).__name__
    if node.children:
        return f"{kind}(" + ", ".join(notation(c) for c in node.children) + ")"
    return f'{kind}("{node.name}")'


def unicode_tree(root: py_trees.behaviour.Behaviour) -> str:
    """py_trees' unicode view with statuses, the running path marked by py_trees' own symbols."""
    return str(py_trees.display.unicode_tree(root, show_status=True))


def running_path(root: py_trees.behaviour.Behaviour) -> list[str]:
    """Names from the root down to the deepest RUNNING node."""
    path: list[str] = []
    node: py_trees.behaviour.Behaviour | None = root
    while node is not None and node.status == Status.RUNNING:
        path.append(node.name)
        node = next((c for c in node.children if c.status == Status.RUNNING), None)
    return path
