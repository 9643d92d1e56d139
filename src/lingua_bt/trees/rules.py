"""Prohibitions ("never put red blocks in the box"): a task and descriptions, checked at each call.

A rule keeps the *descriptions* the person used, not the things they picked out when it was said:
"red blocks" forbids every red block, including ones that appear later, and nothing else. Only a
pronoun ("do not touch it") is pinned to what it meant when the rule was given.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from lingua_bt.frames import Anaphora, Frame, ObjectFrame, Ref
from lingua_bt.world.grounding import ground
from lingua_bt.world.kb import KnowledgeBase

ANY_TASK = "*"  # a prohibition on a verb the robot has no task for: "do not touch the red block"


@dataclass(frozen=True)
class Rule:
    """``do not <label>(<args>)``; no args forbids the task on anything."""

    label: str
    args: tuple[Frame, ...] = ()

    def forbids(self, kb: KnowledgeBase, label: str, ids: Sequence[str]) -> bool:
        """Whether the call ``label(ids)`` breaks this rule in the world as it is now."""
        if self.label == ANY_TASK:  # a thing one must not touch is off limits to every task
            return any(fits(kb, arg, i) for arg in self.args for i in ids)
        if self.label != label:
            return False
        if not self.args:
            return True
        return len(self.args) == len(ids) and all(
            fits(kb, arg, i) for arg, i in zip(self.args, ids, strict=True)
        )


def pinned(frame: Frame, kb: KnowledgeBase) -> Frame:
    """A rule's argument as it is kept: a resolved pronoun becomes the things it meant."""
    if isinstance(frame, Anaphora):
        found = ground(frame, kb)
        if found.ok:
            return Ref(found.chosen, found.noun)
    return frame


def fits(kb: KnowledgeBase, description: Frame, thing: str) -> bool:
    """Whether ``thing`` is one of the things ``description`` picks out now (however many it asks
    for: "the red block" fits every red block), or the place it names."""
    if isinstance(description, ObjectFrame) and description.noun.replace(" ", "_") == thing:
        return True
    try:
        return thing in ground(description, kb).candidates
    except (TypeError, ValueError):  # a frame that describes no thing names no thing
        return False
