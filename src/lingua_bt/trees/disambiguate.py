"""Disambiguate: the node that asks "Which ball: the red one or the green one?".

When an argument of a Subtree grounds to more things than the task wants, the session's grounding
hook puts a ``Disambiguate`` node where the Subtree's expansion would go. It asks a question naming
what tells the candidates apart (a property, or, for things that look alike, where they are:
"the left one or the right one?"), waits (RUNNING, but *waiting for the person*, which the session
counts as idle), and narrows the candidates with each answer until exactly the wanted number
remain. An answer is a description ("the red one"), a bare property word ("red"), a position
("the left one", "the nearest one", where the domain knows positions: ``Runtime.hooks["arrange"]``),
a place in the question ("the first one", "the last one"), all of them ("both", "all of them") or
any ("any of them": the robot chooses). Then it runs the task with that argument fixed to the
chosen things (a ``Ref``), so the rest of the expansion goes on as if the reference had been clear.

Nodes that need the person talk to the session through a ``Port`` (defined here, implemented by the
dialogue layer, which sits above the trees): they ``listen`` while they wait, and the session hands
the person's next frame to the innermost listener between ticks, never during one.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace
from typing import Protocol

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.memory.method import Method
from lingua_bt.trees.naming import phrase, task_words
from lingua_bt.trees.runtime import FollowsRunningChild, UsesRuntime, bind
from lingua_bt.world.grounding import (
    GENERIC_NOUNS,
    Grounding,
    distinguishing,
    ground,
    has_property,
    noun_matches,
)
from lingua_bt.world.kb import KnowledgeBase, Thing


class Listener(Protocol):
    """A node waiting for the person (or, while it works, keeping its turn in the dialogue)."""

    @property
    def waiting_for_person(self) -> bool: ...

    @property
    def topic(self) -> f.Frame | None: ...

    def hear(self, frame: f.Frame) -> bool:
        """Take the person's frame; False if it is not an answer (the session then handles it)."""
        ...

    def cancel(self) -> None:
        """ "never mind": give up what is being asked, failing with a message."""
        ...


class Port(Protocol):
    """What the dialogue offers tree nodes (implemented by ``dialogue.session.Session``)."""

    def listen(self, node: Listener) -> None: ...

    def unlisten(self, node: Listener) -> None: ...

    def push(self, job: py_trees.behaviour.Behaviour) -> None: ...

    def resolved(self, frame: f.Frame) -> None: ...

    def learned(self, method: Method) -> bool:
        """Remember a taught method; False when it is refused (the port says why)."""
        ...

    def learning(self, label: str) -> bool: ...


ORDINALS = {"first": 0, "second": 1, "third": 2, "fourth": 3, "last": -1}
Arrange = Callable[[str, Sequence[str]], "list[str] | None"]
Offer = list[tuple[str, tuple[str, ...]]]  # what a question names: a word, the things it means


def options(
    kb: KnowledgeBase, candidates: tuple[str, ...], arrange: Arrange | None = None
) -> Offer:
    """What a "which" question offers, in order, as phrases and the candidates each stands for
    (empty when the candidates cannot be told apart): one property per candidate ("the red
    one"), else the names of named things ("the kitchen"), else the kinds, else, for things that
    look alike, where they are (when the world knows left from right)."""
    words = distinguishing(kb, candidates)
    if words is not None:
        return [(messages.one(w), (c,)) for w, c in zip(words, candidates, strict=True)]
    names = [_name(kb[c]) for c in candidates]
    if all(names) and len(set(names)) == len(names):  # named things: "the kitchen or the hall"
        return [(f"the {n}", (c,)) for n, c in zip(names, candidates, strict=True)]
    kinds: dict[str, list[str]] = {}
    for c in candidates:
        kinds.setdefault(kb[c].describe().rsplit(" ", 1)[0], []).append(c)
    if len(kinds) > 1:  # some differ: offer the kinds ("the red ones or the blue one")
        return [(messages.one(k), tuple(ids)) for k, ids in sorted(kinds.items())]
    if arrange is not None and len(candidates) in (2, 3):
        sides = ["left", "right"] if len(candidates) == 2 else ["left", "middle", "right"]
        picked = [(arrange(w, candidates) or [""])[0] for w in sides]
        if all(picked) and len(set(picked)) == len(sides):
            return [(messages.one(w), (c,)) for w, c in zip(sides, picked, strict=True)]
    return []


def _name(thing: Thing) -> str:
    """The name a person gave a thing ("kitchen", "living room"), if it has one: its id is then
    neither its type nor a generated ``<type>_<n>``."""
    if thing.id == thing.type or re.fullmatch(rf"{re.escape(thing.type)}_\d+", thing.id):
        return ""
    return thing.names[0] if thing.names else thing.id.replace("_", " ")


class YesNo:
    """A yes/no question a primitive asks through the dialogue (``Runtime.hooks["ask"]``): "I know
    the kitchen already, somewhere else. Shall I move it here?". ``answer`` stays None until the
    person says yes or no; anything else, or "never mind", counts as no and is handled as usual."""

    def __init__(self, text: str, port: Port) -> None:
        self.text, self.port = text, port
        self.answer: bool | None = None

    @property
    def waiting_for_person(self) -> bool:
        return self.answer is None

    @property
    def topic(self) -> f.Frame | None:
        return None

    def hear(self, frame: f.Frame) -> bool:
        self.answer = isinstance(frame, f.Affirmative)
        self.port.unlisten(self)
        return isinstance(frame, (f.Affirmative, f.Negative))

    def cancel(self) -> None:
        self.answer = False
        self.port.unlisten(self)


def question(noun: str, offered: Offer, wanted: int) -> str | None:
    """A useful "which" question, or None when there is nothing to offer."""
    return messages.ambiguous(noun, [w for w, _ in offered], wanted) if offered else None


class Disambiguate(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Ask which of the candidates an argument means, then run the task with the answer."""

    def __init__(
        self, task: f.Task, index: int, grounding: Grounding, port: Port, preface: str = ""
    ) -> None:
        super().__init__(name=f"Disambiguate({grounding.noun})")
        self.task, self.index, self.grounding, self.port = task, index, grounding, port
        self.preface = preface  # said first ("There is no table in front of the couch.")
        self.candidates = grounding.candidates
        self.wanted = grounding.wanted or 1
        self.asking = ""
        self.offered: Offer = []  # what the last question named, in order
        self.questions = 0  # questions asked for this reference
        self.dropped = False

    def notation(self) -> str:
        return f'Disambiguate("{self.grounding.noun}", {len(self.candidates)})'

    @property
    def waiting_for_person(self) -> bool:
        return bool(self.asking)

    @property
    def topic(self) -> f.Frame | None:
        return None

    # --- lifecycle ---------------------------------------------------------------------------
    def initialise(self) -> None:
        self.remove_all_children()
        self.candidates, self.dropped, self.questions = self.grounding.candidates, False, 0
        if self.preface:
            self.rt.say(self.preface)
        if len(self.candidates) == self.wanted:  # nothing to ask: the preface said what is used
            self.choose(self.candidates)
            return
        self.ask()

    def ask(self) -> None:
        self.offered = options(self.rt.kb, self.candidates, self.rt.hooks.get("arrange"))
        text = question(self.grounding.noun, self.offered, self.wanted)
        if text is None:  # indistinguishable: any of them will do, and asking cannot help
            self.rt.say(
                messages.look_alike(self.rt.kb[self.candidates[0]].describe(), len(self.candidates))
            )
            self.choose(self.candidates[: self.wanted])
            return
        self.asking = text
        self.questions += 1
        self.port.listen(self)
        self.rt.say(text)

    def choose(self, ids: tuple[str, ...]) -> None:
        self.asking = ""
        self.port.unlisten(self)
        noun = self.rt.kb[ids[0]].describe() if len(ids) == 1 else self.grounding.noun
        ref = f.Ref(ids, noun)
        self.port.resolved(ref)
        args = list(self.task.args)
        args[self.index] = ref
        from lingua_bt.trees.subtree import Subtree  # Subtree's hook builds us: mutual import

        child = Subtree(
            f.Task(
                self.task.name,
                self.task.verb,
                self.task.particle,
                tuple(args),
                text=self.task.text,  # the person's words: "How do I put the block away?"
                adverbs=self.task.adverbs,
            )
        )
        self.add_child(child)
        bind(child, self.runtime)

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        if self.dropped:
            self.feedback_message = messages.dropped(task_words(self.task))
            self.stop(Status.FAILURE)
            yield self
            return
        if self.children:
            child = self.children[0]
            self.current_child = child
            yield from child.tick()
            self.status = child.status
            if child.status == Status.FAILURE:
                self.feedback_message = child.feedback_message
            if child.status != Status.RUNNING:
                self.stop(child.status)
        else:
            self.status = Status.RUNNING
        yield self

    def terminate(self, new_status: Status) -> None:
        if self.asking:
            self.asking = ""
            self.port.unlisten(self)
        if new_status == Status.INVALID:
            for child in self.children:
                child.stop(Status.INVALID)

    # --- the person's answers (between ticks) -------------------------------------------------
    def hear(self, frame: f.Frame) -> bool:
        if isinstance(frame, f.Negative) or _takes_none(frame):
            self.cancel()
            return True
        if isinstance(frame, f.Correction) and frame.step is not None:
            frame = frame.step  # "no, the blue one"
        if not isinstance(frame, (f.ObjectFrame, f.SetFrame, f.Ref, f.Anaphora)):
            self.cancel()  # the person moved on to something else: drop the question
            return False
        narrowed = self.answer(frame)
        if narrowed is not None and (
            len(narrowed) == self.wanted or (narrowed and _takes_all(frame))
        ):
            self.choose(narrowed)
            return True
        if narrowed is None:
            pass  # refused, and said why
        elif not narrowed:
            self.rt.say(messages.no_match(phrase(frame), self.grounding.noun))
        elif len(narrowed) < self.wanted:
            self.rt.say(messages.too_few(self.grounding.noun, len(narrowed), self.wanted))
        else:
            self.candidates = narrowed
        self.port.unlisten(self)
        self.ask()
        return True

    def answer(self, frame: f.Frame) -> tuple[str, ...] | None:
        """The candidates an answer picks (None when it is refused, with the reason said)."""
        if not isinstance(frame, f.ObjectFrame):
            return tuple(self.ground_among(frame, list(self.candidates)))
        if _takes_all(frame):
            n = frame.cardinality.n if frame.determiner == "both" else None
            if n is not None and n != len(self.candidates):
                there = len(self.candidates)
                self.rt.say(messages.not_that_many(self.grounding.noun, there, n))
                return None
            return self.candidates
        if frame.cardinality.kind == "any":  # "any of them": the robot may choose
            return self.candidates[: self.wanted]
        frame = self.as_property(frame)
        picked = list(self.candidates)
        positional = [a for a in frame.adjectives if self.position(a, picked) is not None]
        described = replace(
            frame, adjectives=tuple(a for a in frame.adjectives if a not in positional)
        )
        picked = self.ground_among(described, picked)
        for word in positional:
            picked = (self.position(word, picked) or [])[: self.wanted]
        return tuple(picked)

    def ground_among(self, frame: f.Frame, among: list[str]) -> list[str]:
        try:
            keep = set(ground(frame, self.rt.kb).candidates)
        except (TypeError, ValueError):
            keep = set()
        return [c for c in among if c in keep]

    def position(self, word: str, among: list[str]) -> list[str] | None:
        """``among`` in the order a word picks them: by place in the question ("the first one",
        "the last one") or in the world ("the left one", "the nearest one"); None if the word
        says nothing about order."""
        if word in ORDINALS:
            if not -len(self.offered) <= ORDINALS[word] < len(self.offered):
                return None
            chosen = self.offered[ORDINALS[word]][1]
            return [c for c in chosen if c in among] + [c for c in among if c not in chosen]
        arrange = self.rt.hooks.get("arrange")
        return arrange(word, among) if arrange is not None else None

    def as_property(self, frame: f.ObjectFrame) -> f.ObjectFrame:
        """A bare word that names no thing but a property of the candidates ("red") describes
        them, as "the red one" would."""
        kb = self.rt.kb
        if frame.adjectives or frame.noun in kb.types or frame.noun in GENERIC_NOUNS:
            return frame
        things = [kb[c] for c in self.candidates]
        if any(noun_matches(frame.noun, t, kb.types) for t in things):
            return frame
        if not any(has_property(kb, t, frame.noun) for t in things):
            return frame
        return f.ObjectFrame("one", (frame.noun,), "the", text=f"the {frame.noun} one")

    def cancel(self) -> None:
        self.asking = ""
        self.port.unlisten(self)
        self.dropped = True


def _takes_none(frame: f.Frame) -> bool:
    """ "neither", "none of them": no candidate, so the person does not want it done."""
    return isinstance(frame, f.ObjectFrame) and (
        frame.noun == "neither" or frame.determiner == "none"
    )


def _takes_all(frame: f.Frame) -> bool:
    """ "both", "all of them": every candidate, however many the task wanted."""
    return isinstance(frame, f.ObjectFrame) and (
        frame.cardinality.kind == "all" or frame.determiner == "both"
    )
