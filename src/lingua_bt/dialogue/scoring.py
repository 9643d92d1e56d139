"""Scoring candidate readings of an utterance against what the robot knows.

The parser proposes readings (where a prepositional phrase attaches, for instance) and asks a scorer
which is best. This one prefers readings whose tasks have a known method of that arity and whose
objects ground in the current world with the cardinality they ask for: a task's arguments, and the
things a condition is about ("there is a red block on the table" is about a red block and the
table, so reading "block" as a verb there, which leaves "a red" to ground, scores lower).
While the robot waits for the answer to "Which block?", a description of some of the candidates
is the likeliest reading: "blue" then is the blue one, not the verb "to blue".
"""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.world.grounding import ground, has_property
from lingua_bt.world.kb import KnowledgeBase

ANSWER = 3.0  # a reading that describes some of the candidates of a pending question


class WorldScorer:
    def __init__(
        self, methods: MethodRegistry, kb: KnowledgeBase, candidates: tuple[str, ...] = ()
    ) -> None:
        self.methods = methods
        self.kb = kb
        self.candidates = candidates  # of the "which one?" question being asked, if any

    def __call__(self, frame: f.Frame) -> float:
        score = ANSWER if self.candidates and self.answers(frame) else 0.0
        for node in f.walk(frame):
            if isinstance(node, f.Task):
                if len(node.args) in self.methods.arities(node.name):
                    score += 2.0
                score += self._grounded(node.args)
            elif isinstance(node, f.Assertion):
                score += self._grounded((node.subject, node.property.get("object")))
        return score

    def _grounded(self, frames: tuple[object, ...]) -> float:
        """One point for each description that grounds as it asks; each thing of a set counts
        ("find the cup and the plate" grounds two things, as its two finds would)."""
        things = [i for x in frames for i in (x.items if isinstance(x, f.SetFrame) else (x,))]
        return sum(1.0 for x in things if isinstance(x, f.ObjectFrame) and ground(x, self.kb).ok)

    def answers(self, frame: f.Frame) -> bool:
        """Is the reading a property of some of the candidates, said alone ("blue")? (Other
        descriptions need no help: they are no verb, and grounding tells what they pick.)"""
        if not isinstance(frame, f.ObjectFrame) or frame.adjectives:
            return False
        things = [self.kb[c] for c in self.candidates if c in self.kb]
        return any(has_property(self.kb, t, frame.noun) for t in things)
