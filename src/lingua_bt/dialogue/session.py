"""The session: one conversation with one robot, and the single facade every interface drives.

The CLI, the web viewer, the demo and the tests all do the same thing: ``hear`` what the person
says, ``tick`` (or ``run_until_idle``) and read what the robot said in the ``transcript``.
Utterances are queued and handled between ticks, so a tree is never changed while it is being
ticked.

Turn state. The session routes each understood frame by what the dialogue is waiting for:

* a ``forget`` being confirmed ("Do you want me to forget how to ...?") takes yes / no;
* otherwise the innermost *listener* takes it: a tree node that waits for the person, registered
  through the ``Port`` methods below (a ``Disambiguate`` node answering "which ball?", a
  ``LearnMethod`` node collecting steps or asking "Did I finish the task?"; lessons nest, so
  listeners form a stack);
* questions ("how do you ...?", "what are you doing?") are answered at any time without disturbing
  the turn; "never mind" / "stop" drops the innermost pending question or lesson, or, when nothing
  is pending, cancels everything running;
* "do it again" / "once more" / "repeat that" reruns the person's last instruction (in a lesson:
  the last step), ``dialogue.repeating``;
* forgetting ("forget how to ...", "forget that", "forget the last lesson", "forget that rule")
  and permitting ("you can touch the red block now") are ``dialogue.forgetting``'s;
* anything else that is a program becomes a new job on the Lingua root.

Waiting for the person counts as idle for ``run_until_idle``, so scripts move on to their next line.
Idle means *quiet*: nothing ran on the last tick and every waiting trigger looked at the world as it
is and did not fire (so a block that appears as a script's last line is still handled). Each job's
outcome is acknowledged (``dialogue.outcomes``; ``acknowledge=False`` keeps successes quiet, never
failures), and a job busy for more than ``max_job_ticks`` ticks in a row is stopped with a sentence
saying so (``run_turn`` does the same for a script line that does not settle in its tick budget).
The topic for pronouns is the innermost lesson's argument while a lesson listens, else what the
robot last acted on (``dialogue.topic``), or the thing a "which one?" question settled on.

What the person taught about the world itself (named places, told facts) is kept beside the
methods (``memory.facts``) and brought back when a session opens on the same directory.
"""

from __future__ import annotations

import logging
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.dialogue import (
    explain,
    forgetting,
    helping,
    outcomes,
    redirect,
    repeating,
    there,
    watching,
)
from lingua_bt.dialogue.faults import Fault, Faults
from lingua_bt.dialogue.forgetting import Lesson, Pending
from lingua_bt.dialogue.keeping import Keeper
from lingua_bt.dialogue.loosening import loosen
from lingua_bt.dialogue.named_tasks import read_named_tasks
from lingua_bt.dialogue.requests import GoalReader, RequestDesk, asking
from lingua_bt.dialogue.scoring import WorldScorer
from lingua_bt.dialogue.topic import acted_on, resolve_other, topic_of
from lingua_bt.dialogue.unknown_words import unknown_condition_word
from lingua_bt.dialogue.world_memory import WorldMemory
from lingua_bt.domains.base import Domain
from lingua_bt.errors import LinguaError, MethodFileError, StoreError
from lingua_bt.language.parser import ParseContext, Parser
from lingua_bt.memory.method import Method
from lingua_bt.memory.recursion import find_cycles
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore
from lingua_bt.text import clean_text
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.disambiguate import Disambiguate, Listener, YesNo
from lingua_bt.trees.learning import LearnMethod
from lingua_bt.trees.render import notation, unicode_tree
from lingua_bt.trees.resolution import install_planning
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.runtime import Runtime
from lingua_bt.trees.subtree import Subtree
from lingua_bt.world.grounding import Grounding, ground

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Line:
    """One line of the transcript: who said what (``H`` the person, ``R`` the robot)."""

    speaker: str
    text: str

    def __str__(self) -> str:
        return f"{self.speaker}: {self.text}"

    def to_dict(self) -> dict[str, str]:
        return {"speaker": self.speaker, "text": self.text}


@dataclass
class Session:
    """A conversation: domain + known methods + the Lingua root, with a transcript."""

    domain: Domain
    store: MethodStore | None = None
    parser: Parser = field(default_factory=Parser)
    transcript: list[Line] = field(default_factory=list)
    load_errors: list[MethodFileError] = field(default_factory=list)
    faults: Faults = field(default_factory=Faults)
    acknowledge: bool = True  # say "Done: ..." when a job succeeds (failures are always said)
    max_job_ticks: int | None = None  # stop a job busy this many ticks in a row, and say so

    def __post_init__(self) -> None:
        self.methods = MethodRegistry(self.domain.primitives())
        if self.store is not None:
            report = self.store.load(self.domain.primitives())
            for method in report.methods:
                self.methods.add(method)
            self.load_errors = report.errors
        self.keeper = Keeper(self.store, self.say)  # lessons a full or read-only disk refused
        self.runtime = Runtime(
            kb=self.domain.kb,
            methods=self.methods,
            clock=self.domain.clock,
            actions=self.domain.action,
            say=self.say,
        )
        hooks = self.runtime.hooks
        hooks["grounding"] = self._on_grounding
        hooks["unknown_task"] = self._on_unknown_task
        hooks["acted_on"] = self._acted_on
        hooks["arrange"] = self.domain.arrange
        hooks["stand_in"] = self.domain.stand_in
        hooks["ask"] = self._ask
        hooks["remember"] = self._remember
        hooks["outcome"] = self._finished  # each firing of a "whenever" trigger
        # unmet preconditions are repaired by planning, with the domain's planner if it has one
        install_planning(self.runtime, planner=self.domain.planner())
        self.root = LinguaRoot(
            on_finish=self._finished,
            on_crash=lambda job, err: self.faults.add(
                Fault(self.ticks, f"job {job.name}", _brief(err))
            ),
        )
        self.root.setup(runtime=self.runtime)
        self.inbox: deque[str] = deque()
        self.topic: f.Frame | None = None
        self.used: deque[str] = deque(maxlen=8)  # what "another one" leaves out besides the topic
        self.listeners: list[Listener] = []
        self.forgetting: Pending | None = None  # a "forget ..." waiting for yes or no
        self.last_instruction: f.Frame | None = None  # what "do it again" repeats
        self.last_place: there.Place | None = None  # what "there" is ("drive there")
        # a robot that takes goals (the café) turns each request into a job achieving its goal
        self.desk = (
            RequestDesk(self, GoalReader(self.domain, self.methods, self.parser))
            if self.domain.goal_vocabulary() is not None
            else None
        )
        self.ticks = 0
        self.world = WorldMemory(
            self.domain, self.runtime, self.store.directory if self.store else None
        )
        self.lessons = self.world.lessons  # what the person taught, for "forget that"
        problem = self.world.restore()  # the places and facts taught in earlier sessions
        if problem is not None:
            self.load_errors.append(problem)
        self.domain.add_directive(
            "save",
            self.keeper.directive(lambda: self.methods),
            "@save [DIR]: save what I was taught (again, or to DIR)",
        )
        for err in self.load_errors:
            self.say(err.message)

    @classmethod
    def open(cls, domain: Domain, methods_dir: Path | str | None) -> Session:
        return cls(domain, MethodStore(methods_dir) if methods_dir is not None else None)

    # --- talking ------------------------------------------------------------------------
    def say(self, text: str) -> None:
        """The robot says something (every robot sentence goes through here)."""
        self.transcript.append(Line("R", text))

    def hear(self, text: str) -> None:
        """The person says something; it is handled before the next tick. The text is cleaned
        first (no control characters, escapes or lone surrogates ever reach the transcript)."""
        text = clean_text(text)
        if not text:
            return
        self.transcript.append(Line("H", text))
        self.inbox.append(text)

    def directive(self, line: str) -> str | None:
        """Run an ``@directive`` between ticks; its note (if any) goes into the transcript.
        Raises ``UsageError`` for one the domain refuses."""
        note = self.domain.directive(clean_text(line))
        if note:
            self.transcript.append(Line("#", note))
        return note

    def said_since(self, index: int) -> list[str]:
        return [line.text for line in self.transcript[index:] if line.speaker == "R"]

    # --- running ------------------------------------------------------------------------
    def tick(self) -> None:
        """Handle queued utterances, then tick the tree once and advance the world one step.

        Never raises for a fault inside: a job that raises fails alone (``LinguaRoot``), an
        utterance whose handling raises is answered with an apology, and each fault is logged
        and kept in ``faults`` (``/api/health`` shows them)."""
        while self.inbox:
            text = self.inbox.popleft()
            try:
                self._handle(text)
            except Exception as err:  # a bug on one utterance must not stop the robot
                self._fault("handling an utterance", err)
                self.say(messages.turn_crashed(text, _brief(err)))
        try:
            self.root.tick_once()
        except Exception as err:  # the root isolates jobs; this is the last line of defence
            self._fault("ticking the tree", err)
            self.cancel_all()
            self.say(messages.job_crashed(_brief(err)))
        try:
            self.domain.step()
        except Exception as err:
            self._fault("stepping the world", err)
        self.ticks += 1
        self.world.after_tick()
        if self.max_job_ticks is not None:
            for job, streak in list(self.root.streak.items()):
                if streak >= self.max_job_ticks:
                    self.give_up(job, streak)

    @property
    def quiet(self) -> bool:
        """Nothing to do until the world or the person changes something: on the last tick no
        job ran and every waiting trigger looked and did not fire (or the robot waits for the
        person), with nothing more heard."""
        if self.inbox:
            return False
        if self.awaiting or not self.root.children:
            return True  # nothing left that could look at the world
        return self.root.idle and not self.root.busy

    def _fault(self, where: str, err: Exception) -> None:
        log.error("fault while %s at tick %d", where, self.ticks, exc_info=err)
        self.faults.add(Fault(self.ticks, where, _brief(err)))

    def run_until_idle(self, max_ticks: int = 100_000) -> int:
        """Tick until quiet (or ``max_ticks``); returns the ticks used."""
        used = 0
        while used < max_ticks:
            self.tick()
            used += 1
            if self.quiet:
                break
        return used

    def run_turn(self, max_ticks: int) -> int:
        """One line of a script: tick until quiet; work still busy after ``max_ticks`` ticks is
        stopped, and the robot says so."""
        used = self.run_until_idle(max_ticks)
        if not self.quiet:
            jobs = [j for j in self.root.children if not getattr(j, "waiting", False)]
            # a trigger firing again and again is waiting between firings: still say it stopped
            looking = [
                j for j in self.root.children if isinstance(j, Trigger) and not j.looked_already()
            ]
            for job in jobs or looking:
                self.give_up(job, used)
        return used

    def give_up(self, job: py_trees.behaviour.Behaviour, ticks: int) -> None:
        """Stop a job that has run too long (a "whenever" trigger only stops its current
        firing, and keeps waiting) and say what was stopped."""
        self.say(outcomes.gave_up(job, ticks))
        if isinstance(job, Trigger) and job.persistent:
            job.abandon()
            self.root.streak[job] = 0
        else:
            self.root.drop(job)

    @property
    def awaiting(self) -> bool:
        """Is the robot waiting for the person to answer (a question, a lesson, a confirmation)?"""
        if self.forgetting is not None:
            return True
        return bool(self.listeners) and self.listeners[-1].waiting_for_person

    @property
    def busy(self) -> bool:
        return not self.root.idle and not self.awaiting

    @property
    def state(self) -> str:
        """Turn state: normal, answering, lesson, confirming_lesson, forgetting."""
        if self.forgetting is not None:
            return "forgetting"
        top = self.listeners[-1] if self.listeners else None
        if isinstance(top, (Disambiguate, YesNo)):
            return "answering"
        if isinstance(top, LearnMethod):
            return "confirming_lesson" if top.mode == "confirming" else "lesson"
        return "normal"

    def tree_text(self) -> str:
        return unicode_tree(self.root)

    def tree_notation(self) -> str:
        return notation(self.root)

    # --- the Port that listening tree nodes use (called during a tick or between ticks) -------
    def listen(self, node: Listener) -> None:
        self.unlisten(node)
        self.listeners.append(node)

    def unlisten(self, node: Listener) -> None:
        self.listeners = [n for n in self.listeners if n is not node]

    def push(self, job: py_trees.behaviour.Behaviour) -> None:
        self.root.push(job, self.runtime)

    def can_learn(self, frame: f.Frame) -> bool:
        """Whether a task of a verb it does not know would become a lesson: every thing it is
        said of is in the world (one, or several to ask between), as ``_on_unknown_task``
        needs."""
        kb = self.domain.kb
        for task in (t for t in f.walk(frame) if isinstance(t, f.Task)):
            for arg in task.args:
                grounding = ground(arg, kb)
                if grounding.status != "ambiguous" and not grounding.chosen:
                    return False
        return True

    def resolved(self, frame: f.Frame) -> None:
        self.topic = frame

    def learning(self, label: str) -> bool:
        return any(isinstance(n, LearnMethod) and n.label == label for n in self.listeners)

    def learned(self, method: Method) -> bool:
        """A lesson ended with "yes": remember the method, on disk too when there is a store.

        False (and the robot says why) when the method would call itself for ever. A disk that
        refuses the write never loses the lesson: it stays in memory and is saved later."""
        types = [p.type for p in method.params]
        others = [
            m
            for m in self.methods
            if m.label != method.label or [p.type for p in m.params] != types
        ]
        for cycle in find_cycles([*others, method]):
            if method.label in cycle.labels:
                self.say(messages.recursive_lesson(method.words or method.label, str(cycle)))
                return False
        self.methods.add(method)
        self.lessons.add(Lesson("method", method.label, method.words))
        self.keeper.keep(method)
        return True

    @property
    def unsaved(self) -> dict[tuple[str, tuple[str, ...]], Method]:
        """Lessons the disk refused so far (known in memory, saved again later)."""
        return self.keeper.unsaved

    # --- hooks of primitives and of the Subtree ------------------------------------------------
    def _ask(self, question: str) -> YesNo:
        """A primitive asks the person yes or no ("Shall I move the kitchen here?")."""
        asked = YesNo(question, self)
        self.listen(asked)
        self.say(question)
        return asked

    def _remember(self, kind: str, key: str) -> None:
        """A primitive taught something about the world (a place was named): keep it."""
        if kind == "place":
            self.world.named(key)

    def _acted_on(self, subtree: Subtree, ids: list[str]) -> None:
        """The outermost task of a job grounded its arguments: "it" is now what it acts on."""
        node = subtree.parent
        while node is not None:
            if isinstance(node, (Subtree, LearnMethod, Disambiguate)):
                return  # a step of a method, not what the person asked for
            node = node.parent
        if ids and ids[0] in self.domain.kb:
            self.topic = acted_on(self.domain.kb, ids[0])
            self.used.append(ids[0])

    def _on_grounding(
        self, subtree: Subtree, index: int, grounding: Grounding
    ) -> py_trees.behaviour.Behaviour | None:
        if grounding.status == "none":
            return self._loosened(subtree, index)
        if grounding.status != "ambiguous":
            return None  # nothing there, or too few: the Subtree fails with the default message
        return Disambiguate(subtree.task, index, grounding, self)

    def _loosened(self, subtree: Subtree, index: int) -> py_trees.behaviour.Behaviour | None:
        """A description that matches nothing, loosened as the domain allows
        (``dialogue.loosening``): the robot says so, then uses what there is or asks which."""
        said = subtree.task.args[index]
        if isinstance(said, f.Anaphora) and said.resolved is not None:
            said = said.resolved  # "it", for the mug that was in the microwave
        if not isinstance(said, f.ObjectFrame):
            return None
        d = self.domain
        words = d.ignores_uncheckable_words
        kept = d.kind_words() if words else frozenset()
        found = loosen(said, d.kb, d.places_may_be_stale, words, kept)
        if found is None:
            return None
        loose = found.grounding
        if loose.status == "ok":
            loose = Grounding(loose.noun, loose.chosen, len(loose.chosen))
        return Disambiguate(subtree.task, index, loose, self, found.said)

    def _on_unknown_task(self, subtree: Subtree) -> py_trees.behaviour.Behaviour | None:
        if self.learning(subtree.task.name):
            return None  # asked to do what is being taught (recursion)
        groundings = [ground(a, self.domain.kb) for a in subtree.task.args]
        for index, grounding in enumerate(groundings):
            if grounding.status == "ambiguous":  # learn with the very object meant: ask first
                return Disambiguate(subtree.task, index, grounding, self)
        ids = [g.chosen for g in groundings]
        if not all(ids):
            return None  # arguments unusable: the Subtree fails with the default message
        return LearnMethod(subtree.task, ids, self)

    # --- understanding ------------------------------------------------------------------
    def current_topic(self) -> f.Frame | None:
        for node in reversed(self.listeners):
            if node.topic is not None:
                return node.topic
        return self.topic

    def _handle(self, text: str) -> None:
        # A robot that takes goals reads requests as ``lingua goal`` does, without the world's
        # scorer: the scorer's generic grounding prefers readings that drop the words it cannot
        # test ("a soft drink" read as "a drink"), and what is run must be what ``goal`` prints.
        if helping.is_help_request(text):  # never a verb to learn, nor a step of a lesson
            self.say(helping.capabilities(self.methods))
            return
        top = self.listeners[-1] if self.listeners else None
        asked = top.candidates if isinstance(top, Disambiguate) and top.asking else ()
        scorer = None if self.desk is not None else WorldScorer(self.methods, self.domain.kb, asked)
        context = ParseContext(
            topic=self.current_topic(),
            scorer=scorer,
            names=self.domain.nouns(),
            answering=bool(asked),
        )
        result = self.parser.parse(text, context)
        if result.frame is None:
            assert result.error is not None
            # a robot that takes requests asks for them again rather than drop them
            error = (
                result.error if self.desk is None else asking(result.error, messages.say_again())
            )
            self.say(error.message)
            return
        self.respond(result.frame)

    def respond(self, frame: f.Frame) -> None:
        """Act on one understood utterance (between ticks)."""
        frame = resolve_other(frame, self.current_topic(), self.domain.kb, tuple(self.used))
        placed = there.resolve(frame, self.last_place, self.methods)  # "drive there"
        if placed.unplaced:
            self.say(messages.where_is_there(placed.unplaced))
            return
        frame, self.last_place = placed.frame, placed.last
        unknown = unknown_condition_word(frame, self.parser.lexicon, self.domain.kb)
        if unknown is not None:  # "if the block is glorbish ...": never silently false
            self.say(messages.unknown_word(unknown))
            return
        frame = read_named_tasks(frame, self.methods, self.domain.kb)  # "do the rounds"
        frame = forgetting.permission(frame, self) or frame
        if isinstance(frame, f.Question):
            answer = explain.answer(frame, self)
            if self.desk is not None and not answer.rstrip().endswith("?"):
                answer = asking(LinguaError(answer), messages.anything_else()).message
            self.say(answer)
            return
        if self.forgetting is not None and self._confirm_forget(frame):
            return
        if isinstance(frame, f.Cancel):
            if not redirect.stop_doing(frame, self):  # "stop putting blocks in the bin"
                self._cancel()
            return
        if isinstance(frame, f.Forget):
            self._start_forget(frame)
            return
        if isinstance(frame, f.Permit):
            self.say(forgetting.permit(frame, self))
            return
        if self.listeners and self.listeners[-1].hear(frame):
            return
        if isinstance(frame, f.Courtesy):
            self.say(messages.welcome() if frame.kind == "thanks" else messages.greeting())
            return
        if self.desk is not None and self.desk.respond(frame):
            return
        if isinstance(frame, f.Terminal):
            self.say(messages.nothing_to_try())
            return
        if isinstance(frame, f.Correction):
            if not redirect.instead(frame, self):  # "actually, put it in the box"
                self.say(messages.nothing_to_correct())
            return
        if isinstance(frame, (f.Affirmative, f.Negative, f.ObjectFrame)):
            self.say(messages.nothing_pending())
            return
        if isinstance(frame, f.Redo):
            redone = repeating.again(self, frame)
            if redone is not None:
                self.run_frame(redone)
            return
        if not is_program(frame):
            self.say(f"I understood '{frame.type}', but there is nothing for me to do with it now.")
            return
        if self.run_frame(frame) and repeating.worth_repeating(frame):
            self.last_instruction = frame

    def run_frame(self, frame: f.Frame) -> bool:
        """Compile a program and start it as a new job; False (and the robot says why) when it
        does not compile or waits for what cannot happen here."""
        never = watching.unwatchable(frame, self.domain.kb)
        if never is not None:
            self.say(never)
            return False
        try:
            tree = compile_frame(frame)
        except LinguaError as err:
            self.say(err.message)
            return False
        self.topic = topic_of(frame) or self.topic
        self.push(tree)
        return True

    def _cancel(self) -> None:
        """Drop the innermost pending question or lesson ("never mind"), else stop everything."""
        if self.listeners:
            self.listeners[-1].cancel()
            return
        # Say what is being stopped before the jobs (and their running paths) are gone.
        activities = [explain.activity(job) for job in self.root.children]
        self.root.cancel_all()  # running work and waiting triggers alike
        self.say(messages.stopped_what(activities))

    def cancel_all(self) -> int:
        """Stop every job and forget every pending question (the "stop" button of interfaces)."""
        self.forgetting = None
        n = self.root.cancel_all()
        self.listeners.clear()
        return n

    def _start_forget(self, frame: f.Forget) -> None:
        asked = forgetting.forget(frame, self)
        if isinstance(asked, str):
            self.say(asked)
        else:
            self.forgetting = asked
            self.say(asked.question)

    def _confirm_forget(self, frame: f.Frame) -> bool:
        assert self.forgetting is not None
        pending, self.forgetting = self.forgetting, None
        if isinstance(frame, (f.Negative, f.Cancel)):
            self.say(pending.kept)
            return True
        if not isinstance(frame, f.Affirmative):
            return False  # the person moved on: the question lapses
        self.say(pending.forget())
        return True

    def forget_methods(self, words: str, methods: list[Method]) -> str:
        """Remove these methods (from disk too); returns what to say."""
        self.keeper.drop(methods)
        for label in sorted({m.label for m in methods}):
            remaining = [m for m in self.methods.remove(label) if m not in methods]
            for m in remaining:
                self.methods.add(m)
            if not remaining:
                self.lessons.drop("method", label)
            if self.store is not None:
                try:
                    self.store.remove(label, [m for m in methods if m.label == label])
                except StoreError as err:
                    self.say(messages.store_not_updated(err.message))
        return messages.forgot(words)

    def forget_place(self, name: str) -> str:
        self.world.forget_place(name)
        return messages.forgot_place(name.replace("_", " "))

    def _finished(self, job: py_trees.behaviour.Behaviour, status: Status) -> None:
        """A job (or one firing of a trigger) ended: say how, briefly."""
        if status == Status.SUCCESS and not self.acknowledge:
            return
        text = outcomes.acknowledgement(job, status, self.domain.kb)
        if text:
            self.say(text)

    def to_dict(self) -> dict[str, Any]:
        return {
            "state": self.state,
            "ticks": self.ticks,
            "transcript": [line.to_dict() for line in self.transcript],
        }


def _brief(err: BaseException) -> str:
    """``TypeError: ...`` on one short line, for the person and the health report."""
    text = " ".join(str(err).split())
    return f"{type(err).__name__}: {text}"[:200] if text else type(err).__name__
