"""Scoring candidate readings of an utterance against what the robot knows.

The parser proposes readings (where a prepositional phrase attaches, for instance) and asks a scorer
which is best. This one prefers readings whose tasks have a known method of that arity and whose
objects ground in the current world with the cardinality they ask for.
"""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.grounding import ground
from lingua_bt.world.kb import KnowledgeBase


class WorldScorer:
    def __init__(self, methods: MethodRegistry, kb: KnowledgeBase) -> None:
        self.methods = methods
        self.kb = kb

    def __call__(self, frame: f.Frame) -> float:
        score = 0.0
        for node in f.walk(frame):
            if isinstance(node, f.Task):
                if len(node.args) in self.methods.arities(node.name):
                    score += 2.0
                for arg in node.args:
                    if isinstance(arg, f.ObjectFrame):
                        score += 1.0 if ground(arg, self.kb).ok else 0.0
        return score
