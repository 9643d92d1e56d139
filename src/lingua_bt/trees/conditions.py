"""Conditions: testing frames and method atoms against the world, and the leaves that do it.

``evaluate`` is pure given the knowledge base: it says whether a condition frame holds and which
things made it true (the referents a trigger binds "it" to). ``Check`` is the leaf that ticks a
condition frame; ``Holds`` ticks a list of ground method atoms (effects, preconditions).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.frames import Assertion, Frame, Not, Task
from lingua_bt.language.config import default_config
from lingua_bt.memory.method import Condition
from lingua_bt.trees.naming import arg_text
from lingua_bt.trees.runtime import UsesRuntime
from lingua_bt.world.grounding import PREPOSITIONS, ground, has_property
from lingua_bt.world.kb import KnowledgeBase

SENSING_VERBS = default_config().words.sensing_verbs  # one list with the parser's


@dataclass(frozen=True)
class Outcome:
    holds: bool
    referents: tuple[str, ...] = ()
    why: str = ""


def evaluate(frame: Frame, kb: KnowledgeBase) -> Outcome:
    """Does a condition frame hold in ``kb`` now, and of which things?"""
    if isinstance(frame, Not):
        inner = evaluate(frame.child, kb)
        return Outcome(not inner.holds, inner.referents, inner.why)
    if isinstance(frame, Task) and frame.verb in SENSING_VERBS and frame.args:
        found = ground(frame.args[-1], kb)
        seen = tuple(c for c in found.candidates if kb.holds("visible", c))
        outcome = Outcome(bool(seen), seen, "" if seen else messages.cannot_see(found.noun))
        return _negate(outcome) if frame.negated else outcome
    if isinstance(frame, Assertion):
        return _assertion(frame, kb)
    if isinstance(frame, (f.Sequence, f.Selector)):  # "C and D" / "C or D"
        parts = [evaluate(c, kb) for c in frame.children]
        combine = all if isinstance(frame, f.Sequence) else any
        holds = combine(p.holds for p in parts)
        referents = tuple(dict.fromkeys(r for p in parts for r in p.referents))
        return Outcome(holds, referents, next((p.why for p in parts if not p.holds), ""))
    return Outcome(False, (), f"I can't test '{frame}' as a condition.")


def _assertion(frame: Assertion, kb: KnowledgeBase) -> Outcome:
    subject = ground(frame.subject, kb)
    if subject.status == "none" and subject.unresolved:
        return Outcome(False, (), messages.dont_know_referent(subject.unresolved))
    prop = frame.property
    if "adjective" in prop:
        adjective = str(prop["adjective"])
        true_of = tuple(c for c in subject.candidates if has_property(kb, kb[c], adjective))
    else:
        predicate = str(PREPOSITIONS.get(prop["preposition"], prop["preposition"]))
        others = ground(prop["object"], kb).candidates
        true_of = tuple(
            c for c in subject.candidates if any(kb.holds(predicate, c, o) for o in others)
        )
    # "the blocks are red" needs all of them; "a block is red" / "it is red" needs one.
    if subject.wanted is None:
        holds = bool(subject.candidates) and len(true_of) == len(subject.candidates)
    else:
        holds = bool(true_of) and (
            subject.indefinite
            or len(subject.candidates) <= subject.wanted
            or len(true_of) >= subject.wanted
        )
    outcome = Outcome(holds, true_of)
    return _negate(outcome) if frame.negated else outcome


def _negate(outcome: Outcome) -> Outcome:
    return Outcome(not outcome.holds, outcome.referents, outcome.why)


def condition_notation(frame: Frame) -> str:
    """The compact notation of a condition frame (see docs/notation.md)."""
    if isinstance(frame, Not):
        return f"Inverter({condition_notation(frame.child)})"
    if isinstance(frame, (f.Sequence, f.Selector)):
        kind = "Sequence" if isinstance(frame, f.Sequence) else "Selector"
        return f"{kind}(" + ", ".join(condition_notation(c) for c in frame.children) + ")"
    if isinstance(frame, Assertion):
        prop = frame.property
        if "adjective" in prop:
            inner = f'Assert("{arg_text(frame.subject)}", "{prop["adjective"]}")'
        else:
            inner = (
                f'Assert("{arg_text(frame.subject)}", "{prop["preposition"]}", '
                f'"{arg_text(prop["object"])}")'
            )
        return f"Inverter({inner})" if frame.negated else inner
    if isinstance(frame, Task):
        inner = f'Subtree("{frame.name}"' + "".join(f', "{arg_text(a)}"' for a in frame.args) + ")"
        return f"Inverter({inner})" if frame.negated else inner
    return f'Assert("{frame}")'


class Check(UsesRuntime, py_trees.behaviour.Behaviour):
    """Leaf: SUCCESS while a condition frame holds, FAILURE otherwise."""

    def __init__(self, condition: Frame) -> None:
        super().__init__(name=condition_notation(condition))
        self.condition = condition
        self.referents: tuple[str, ...] = ()

    def update(self) -> Status:
        outcome = evaluate(self.condition, self.rt.kb)
        self.referents = outcome.referents
        self.feedback_message = outcome.why
        return Status.SUCCESS if outcome.holds else Status.FAILURE

    def notation(self) -> str:
        return condition_notation(self.condition)


def atoms_hold(kb: KnowledgeBase, atoms: Sequence[Condition]) -> list[Condition]:
    """The ground atoms that do not hold (empty when all do)."""
    return [a for a in atoms if kb.holds(a.predicate, *a.terms[:2]) == a.negated]


class Holds(UsesRuntime, py_trees.behaviour.Behaviour):
    """Leaf: SUCCESS when every ground atom holds (a method's effects or preconditions)."""

    def __init__(self, role: str, atoms: Sequence[Condition]) -> None:
        super().__init__(name=f"{role.capitalize()}({', '.join(map(str, atoms))})")
        self.role = role
        self.atoms = tuple(atoms)
        self.unmet: list[Condition] = []

    def update(self) -> Status:
        self.unmet = atoms_hold(self.rt.kb, self.atoms)
        self.feedback_message = ", ".join(map(str, self.unmet))
        return Status.FAILURE if self.unmet else Status.SUCCESS

    def notation(self) -> str:
        return f"{self.role.capitalize()}(" + ", ".join(f'"{a}"' for a in self.atoms) + ")"
