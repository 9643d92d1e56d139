"""Conditions: testing frames and method atoms against the world, and the leaves that do it.

``evaluate`` is pure given the knowledge base: it says whether a condition frame holds and which
things made it true (the referents a trigger binds "it" to). ``Check`` is the leaf that ticks a
condition frame; ``Holds`` ticks a list of ground method atoms (effects, preconditions).

States and events (docs/semantics.md). A *state* holds for a while and is read off the world now:
"the block is on the table", "the bell is ringing" (the bell domain keeps ``ringing`` true for a
few seconds after each ring), "you see a block". An *event* is a change, recorded in the
knowledge base's event log as it happens: "a block appears", "the bell rings" (when the frame says
it was phrased as an event, or when the domain knows the word only as an event), "you hear the
bell", "you reach the hallway". An event condition holds when a matching event happened *after*
``since`` (the number of the last event the watcher had already seen; ``None``: any event still in
the log), so nobody misses an event for not looking at that instant.

Arrivals. "you reach the office" / "you get to the office" is the state "you are at the office"
said as a change (``Assertion.event`` on ``at``): it holds when the robot arrived there after
``since`` (the domain's ``reaching`` event, which passing a place on the way also logs) or is
there now, having arrived before the watcher began; its referent is the place.

Quantifiers: "no block ..." holds when none does; "all/every/the blocks ..." when every one does
(also when there are none); "two blocks ..." when at least two do; "a block" / "the block" / "it"
when one does; a bare plural in "there are blocks on the table" when some do.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.errors import Unparseable
from lingua_bt.language.config import default_config
from lingua_bt.language.lexicon.inflect import gerund
from lingua_bt.memory.method import Condition
from lingua_bt.trees.naming import arg_text, subtree_notation
from lingua_bt.trees.runtime import UsesRuntime, observation_start
from lingua_bt.world.events import Event
from lingua_bt.world.grounding import PREPOSITIONS, Grounding, ground, has_property
from lingua_bt.world.kb import KnowledgeBase

SENSING_VERBS = default_config().words.sensing_verbs  # one list with the parser's
# Condition verbs that are one event of the domain's under another word: "get to" is "reach".
EVENT_SYNONYMS = {"arrive": "reaching", "get": "reaching", "get_to": "reaching"}
EXISTING = "existing"  # "there is a block" is Assert(block, existing)
EMPTY = "empty"  # "the table is empty": nothing is on or in it (unless the domain says otherwise)
PLACE = "place"  # the type of what things are put on or in
ROBOT = "robot"  # the id every domain gives the robot itself (the subject of "you reach ...")
AT, ARRIVING = "at", "reaching"  # the robot's place, and the event of its coming to be at one


@dataclass(frozen=True)
class Outcome:
    """Whether a condition holds, of which things, and, for an event, which events made it so
    (``events`` pairs each event with the referent it is about, oldest first)."""

    holds: bool
    referents: tuple[str, ...] = ()
    why: str = ""
    events: tuple[tuple[Event, str], ...] = ()
    testable: bool = True  # False: nothing in this world can ever make it true or false


def evaluate(frame: f.Frame, kb: KnowledgeBase, since: int | None = None) -> Outcome:
    """Does a condition frame hold in ``kb`` now (an event: since event number ``since``)?"""
    match frame:
        case f.Not(child=child):
            return _negate(evaluate(child, kb, since))
        case f.Task(verb=verb, negated=negated) if verb in SENSING_VERBS and not _heard(verb, kb):
            outcome = _sensing(frame, kb)
            return _negate(outcome) if negated else outcome
        case f.Task(negated=negated):
            outcome = _task_event(frame, kb, since)
            return _negate(outcome) if negated else outcome
        case f.Assertion():
            return _assertion(frame, kb, since)
        case f.Sequence(children=children) | f.Selector(children=children):  # "C and D", "C or D"
            parts = [evaluate(c, kb, since) for c in children]
            combine = all if isinstance(frame, f.Sequence) else any
            holds = combine(p.holds for p in parts)
            return Outcome(
                holds,
                tuple(dict.fromkeys(r for p in parts for r in p.referents)),
                next((p.why for p in parts if not p.holds), ""),
                tuple(e for p in parts for e in p.events) if holds else (),
                all(p.testable for p in parts),
            )
        case _:
            raise TypeError(f"not a condition frame: {frame.type}")


def check_condition(frame: f.Frame) -> None:
    """Refuse, at compile time, a frame that is not a condition ("if the kitchen ...")."""
    match frame:
        case f.Not(child=child):
            check_condition(child)
        case f.Sequence(children=children) | f.Selector(children=children):
            for child in children:
                check_condition(child)
        case f.Task() | f.Assertion():
            return
        case _:
            raise Unparseable(messages.not_a_condition(str(frame)))


def _heard(verb: str, kb: KnowledgeBase) -> bool:
    """A sense the domain knows as events ("hearing" the bell ring) rather than as what is in
    view now ("seeing" a block)."""
    return gerund(verb) in kb.events.declared


def _sensing(frame: f.Task, kb: KnowledgeBase) -> Outcome:
    """ "you see a block": a state, the matching things in view now."""
    if not frame.args:
        return Outcome(False, (), messages.cannot_test(frame.text or frame.verb), testable=False)
    found = ground(frame.args[-1], kb)
    seen = tuple(c for c in found.candidates if kb.holds("visible", c))
    return Outcome(bool(seen), seen, "" if seen else messages.cannot_see(found.noun))


def _task_event(frame: f.Task, kb: KnowledgeBase, since: int | None) -> Outcome:
    """ "you reach the hallway", "you hear the bell": an event of the robot's, about the task's
    object, after ``since``."""
    name = EVENT_SYNONYMS.get(frame.name) or EVENT_SYNONYMS.get(frame.verb) or gerund(frame.verb)
    if name not in kb.events.declared:
        return Outcome(False, (), messages.cannot_test(frame.text or frame.verb), testable=False)
    objects = ground(frame.args[-1], kb).candidates if frame.args else None
    happened = tuple(
        (e, e.object or e.subject)
        for e in kb.events.since(since)
        if e.name == name
        and e.subject == ROBOT
        and (objects is None or (e.object or e.subject) in objects)
    )
    return Outcome(bool(happened), tuple(dict.fromkeys(r for _, r in happened)), "", happened)


def is_event(frame: f.Assertion, kb: KnowledgeBase) -> bool:
    """Is an adjective condition about an event ("a block appears")? When the frame says so,
    or when the domain knows the word as an event and not as a state."""
    word = frame.property.get("adjective")
    if word is None or word not in kb.events.declared:
        return False
    return frame.event or not kb.has_predicate(str(word))


def _assertion(frame: f.Assertion, kb: KnowledgeBase, since: int | None) -> Outcome:
    prop = frame.property
    if isinstance(frame.subject, f.Agent) and prop.get("preposition") in SENSING_VERBS:
        # "you do not see a block" read as a relation between the robot and the block
        task = f.Task(str(prop["preposition"]), str(prop["preposition"]), args=(prop["object"],))
        outcome = _sensing(task, kb)
        return _negate(outcome) if frame.negated else outcome
    subject = ground(frame.subject, kb)
    if subject.status == "none" and subject.unresolved:
        return Outcome(False, (), messages.dont_know_referent(subject.unresolved))
    if frame.event and prop.get("preposition") == AT:
        outcome = _arrival(frame, subject, kb, since)
    elif is_event(frame, kb):
        outcome = _assertion_event(frame, subject, kb, since)
    else:
        true_of = _true_of(frame, subject, kb)
        outcome = Outcome(_quantified(frame.subject, subject, true_of), true_of)
    return _negate(outcome) if frame.negated else outcome


def _true_of(frame: f.Assertion, subject: Grounding, kb: KnowledgeBase) -> tuple[str, ...]:
    prop = frame.property
    if "adjective" in prop:
        adjective = str(prop["adjective"])
        if adjective == EXISTING:
            return subject.candidates
        if adjective == EMPTY:
            return tuple(c for c in subject.candidates if _empty(kb, c))
        return tuple(c for c in subject.candidates if has_property(kb, kb[c], adjective))
    predicate = str(PREPOSITIONS.get(prop["preposition"], prop["preposition"]))
    others = ground(prop["object"], kb).candidates
    # "until you are in the garage": the robot is in a place by being at it
    robot_in = predicate == "in" and isinstance(frame.subject, f.Agent)
    return tuple(
        c
        for c in subject.candidates
        if any(kb.holds(predicate, c, o) or (robot_in and kb.holds(AT, c, o)) for o in others)
    )


def _empty(kb: KnowledgeBase, thing: str) -> bool:
    """Empty as the domain says (the gripper), or, for a place, nothing on or in it ("the table
    is empty"; read here rather than computed by the domain, so a lesson never learns "the bin
    must be empty" as a precondition of putting a block in it)."""
    if has_property(kb, kb[thing], EMPTY):
        return True
    if not kb.types.is_a(kb[thing].type, PLACE):
        return False
    return not any(
        kb.holds("on", other.id, thing) or kb.holds("in", other.id, thing)
        for other in kb.things()
        if other.id != thing
    )


def _quantified(described: f.Frame, subject: Grounding, true_of: tuple[str, ...]) -> bool:
    """Does the property hold of as many of the subject's things as its words ask?"""
    if _none_wanted(described):  # "no block is on the table", "there are no blocks"
        return not true_of
    if subject.wanted is None:
        if isinstance(described, f.ObjectFrame) and described.determiner is None:
            return bool(true_of)  # "there are blocks on the table": some
        return len(true_of) == len(subject.candidates)  # "all the blocks are in the bin"
    return len(true_of) >= max(subject.wanted, 1)


def _none_wanted(described: f.Frame) -> bool:
    if isinstance(described, f.ObjectFrame):
        return described.determiner == "no" or (
            described.cardinality.kind == "exact" and described.cardinality.n == 0
        )
    return False


def _assertion_event(
    frame: f.Assertion, subject: Grounding, kb: KnowledgeBase, since: int | None
) -> Outcome:
    name = str(frame.property["adjective"])
    happened = tuple(
        (e, e.subject)
        for e in kb.events.since(since)
        if e.name == name and e.subject in subject.candidates
    )
    if _none_wanted(frame.subject):  # "until no block appears" is odd, but means no event
        return Outcome(not happened)
    return Outcome(bool(happened), tuple(dict.fromkeys(r for _, r in happened)), "", happened)


def _arrival(
    frame: f.Assertion, subject: Grounding, kb: KnowledgeBase, since: int | None
) -> Outcome:
    """ "you reach the office": an arrival after ``since``, or being there already; of the place."""
    places = ground(frame.property["object"], kb).candidates
    happened = tuple(
        (e, str(e.object))
        for e in kb.events.since(since)
        if e.name == ARRIVING and e.subject in subject.candidates and e.object in places
    )
    there = [p for p in places if any(kb.holds(AT, s, p) for s in subject.candidates)]
    referents = tuple(dict.fromkeys([r for _, r in happened] + there))
    return Outcome(bool(referents), referents, "", happened)


def _negate(outcome: Outcome) -> Outcome:
    return replace(outcome, holds=not outcome.holds, events=())


def condition_notation(frame: f.Frame) -> str:
    """The compact notation of a condition frame (see docs/notation.md)."""
    match frame:
        case f.Not(child=child):
            return f"Inverter({condition_notation(child)})"
        case f.Sequence(children=children) | f.Selector(children=children):
            kind = "Sequence" if isinstance(frame, f.Sequence) else "Selector"
            return f"{kind}(" + ", ".join(condition_notation(c) for c in children) + ")"
        case f.Assertion(subject=subject, property=prop, negated=negated):
            if "adjective" in prop:
                inner = f'Assert("{arg_text(subject)}", "{prop["adjective"]}")'
            else:
                inner = (
                    f'Assert("{arg_text(subject)}", "{prop["preposition"]}", '
                    f'"{arg_text(prop["object"])}")'
                )
            # "no block is on the table" holds when it is not so that a block is (the "no" is
            # the subject's, and the notation writes it as the inverted assertion)
            shown = negated != _none_wanted(subject)
            return f"Inverter({inner})" if shown else inner
        case f.Task(negated=negated):
            return f"Inverter({subtree_notation(frame)})" if negated else subtree_notation(frame)
        case _:
            raise TypeError(f"not a condition frame: {frame.type}")


class Watch:
    """One condition's latest outcome, evaluated again only when something it could read may
    have changed: the knowledge base's version (which counts events too) or the event number it
    counts from. An evaluation that asked a volatile relation (``KnowledgeBase.volatile_reads``)
    is never kept: such a relation can change while the version does not."""

    __slots__ = ("_kb", "_kept", "_since", "_version", "frame", "stable")

    def __init__(self, frame: f.Frame) -> None:
        self.frame = frame
        self._kb: KnowledgeBase | None = None
        self._kept: Outcome | None = None
        self._version = -1
        self._since: int | None = None
        self.stable = False  # the latest outcome is kept (it read only what the version covers)

    def outcome(self, kb: KnowledgeBase, since: int | None = None) -> Outcome:
        version = kb.version
        kept = self._kept
        if (
            kept is not None
            and self._version == version
            and self._since == since
            and self._kb is kb
        ):
            return kept
        reads = kb.volatile_reads
        outcome = evaluate(self.frame, kb, since)
        self.stable = kb.volatile_reads == reads
        self._kept = outcome if self.stable else None
        self._kb, self._version, self._since = kb, version, since
        return outcome


class Check(UsesRuntime, py_trees.behaviour.Behaviour):
    """Leaf: SUCCESS while a condition frame holds, FAILURE otherwise. An event counts from when
    the nearest watcher above it (a loop, a trigger, the job itself) began watching."""

    rerunnable = True

    def __init__(self, condition: f.Frame) -> None:
        super().__init__(name=condition_notation(condition))
        self.condition = condition
        self.watch = Watch(condition)
        self.referents: tuple[str, ...] = ()

    def rerun(self) -> None:
        self.referents = ()

    def update(self) -> Status:
        outcome = self.watch.outcome(self.rt.kb, observation_start(self))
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

    rerunnable = True

    def __init__(self, role: str, atoms: Sequence[Condition]) -> None:
        super().__init__(name=f"{role.capitalize()}({', '.join(map(str, atoms))})")
        self.role = role
        self.atoms = tuple(atoms)
        self.unmet: list[Condition] = []

    def rerun(self) -> None:
        self.unmet = []

    def update(self) -> Status:
        self.unmet = atoms_hold(self.rt.kb, self.atoms)
        self.feedback_message = ", ".join(map(str, self.unmet))
        return Status.FAILURE if self.unmet else Status.SUCCESS

    def notation(self) -> str:
        return f"{self.role.capitalize()}(" + ", ".join(f'"{a}"' for a in self.atoms) + ")"
