"""Why a tree failed: one rule, used by every node that reports a failure upwards.

Plain py_trees composites (Sequence, Selector) and decorators keep no message of their own, and a
Selector's children often fail on purpose: ``Selector(Effects(E), work)`` first checks that the
effects are not true yet, an *expected* FAILURE. So the reason is found by following, from the
failed node down, the child that failed **last** (the one that decided the outcome), until a node
that says why. Our own nodes (Subtree, Preconditions, Resolution, actions...) compose a full
sentence in ``feedback_message``, so a non-empty message on one of them ends the search there; the
Subtree copies the reason it finds into its own message before it clears its expansion, so the
reason survives the children being removed.

Used by ``Subtree.tick``, the ``LinguaRoot`` (a finished job keeps its reason) and the dialogue's
``failure_message``.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Status


def _plain(node: py_trees.behaviour.Behaviour) -> bool:
    """A py_trees node of the library itself (its message, if any, is not a reason for people)."""
    return type(node).__module__.startswith("py_trees.")


def failure_reason(node: py_trees.behaviour.Behaviour) -> str:
    """The sentence saying why ``node`` failed ("" when no node on the failed path says)."""
    own = str(node.feedback_message or "")
    if own and not _plain(node):
        return own
    for child in reversed(node.children):
        if child.status == Status.FAILURE:
            reason = failure_reason(child)
            if reason:
                return reason
    return own
