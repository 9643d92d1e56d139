"""Disambiguate: the node that asks "Which ball: the red one or the green one?".

When an argument of a Subtree grounds to more things than the task wants, the session's grounding
hook puts a ``Disambiguate`` node where the Subtree's expansion would go. It asks a question naming
what tells the candidates apart, waits (RUNNING, but *waiting for the person*, which the session
counts as idle), and narrows the candidates with each answer, a bare description such as "the red
one": the answer is grounded and intersected with the candidates, and the question repeats until
exactly the wanted number remain. Then it runs the task with that argument fixed to the chosen
things (a ``Ref``), so the rest of the expansion goes on as if the reference had been clear.

Nodes that need the person talk to the session through a ``Port`` (defined here, implemented by the
dialogue layer, which sits above the trees): they ``listen`` while they wait, and the session hands
the person's next frame to the innermost listener between ticks, never during one.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Protocol

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.memory.method import Method
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.runtime import FollowsRunningChild, UsesRuntime, bind
from lingua_bt.world.grounding import Grounding, distinguishing, ground
from lingua_bt.world.kb import KnowledgeBase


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


def question(noun: str, kb: KnowledgeBase, candidates: tuple[str, ...], wanted: int) -> str | None:
    """A useful "which" question, or None when the candidates cannot be told apart."""
    words = distinguishing(kb, candidates)
    if words is not None:
        return messages.ambiguous(noun, words, wanted)
    kinds = sorted({kb[c].describe() for c in candidates})
    if len(kinds) > 1:  # some differ: offer the kinds ("the red ones or the blue one")
        return messages.ambiguous(noun, [k.rsplit(" ", 1)[0] for k in kinds], wanted)
    return None


class Disambiguate(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Ask which of the candidates an argument means, then run the task with the answer."""

    def __init__(self, task: f.Task, index: int, grounding: Grounding, port: Port) -> None:
        super().__init__(name=f"Disambiguate({grounding.noun})")
        self.task, self.index, self.grounding, self.port = task, index, grounding, port
        self.candidates = grounding.candidates
        self.wanted = grounding.wanted or 1
        self.asking = ""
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
        self.ask()

    def ask(self) -> None:
        text = question(self.grounding.noun, self.rt.kb, self.candidates, self.wanted)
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
        if isinstance(frame, f.Negative):
            self.cancel()
            return True
        if not isinstance(frame, (f.ObjectFrame, f.SetFrame, f.Ref, f.Anaphora)):
            self.cancel()  # the person moved on to something else: drop the question
            return False
        try:
            keep = set(ground(frame, self.rt.kb).candidates)
        except (TypeError, ValueError):
            keep = set()
        narrowed = tuple(c for c in self.candidates if c in keep)
        if len(narrowed) == self.wanted:
            self.choose(narrowed)
            return True
        if not narrowed:
            self.rt.say(messages.no_match(str(frame), self.grounding.noun))
        elif len(narrowed) < self.wanted:
            self.rt.say(messages.too_few(self.grounding.noun, len(narrowed), self.wanted))
        else:
            self.candidates = narrowed
        self.port.unlisten(self)
        self.ask()
        return True

    def cancel(self) -> None:
        self.asking = ""
        self.port.unlisten(self)
        self.dropped = True
