"""The session: one conversation with one robot, and the single facade every interface drives.

The CLI, the web viewer, the demo and the tests all do the same thing: ``hear`` what the person says,
``tick`` (or ``run_until_idle``) and read what the robot ``said``. Utterances are queued and handled
between ticks, so a tree is never changed while it is being ticked.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

import py_trees
from py_trees.common import Status

from lingua_bt.dialogue.scoring import WorldScorer
from lingua_bt.dialogue.topic import topic_of
from lingua_bt.domains.base import Domain
from lingua_bt.errors import LinguaError, MethodFileError
from lingua_bt.language import frames as f
from lingua_bt.language.parser import ParseContext, Parser
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.memory.store import MethodStore
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.render import notation, unicode_tree
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.runtime import Runtime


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

    def __post_init__(self) -> None:
        self.methods = MethodRegistry(self.domain.primitives())
        if self.store is not None:
            report = self.store.load()
            for method in report.methods:
                self.methods.add(method)
            self.load_errors = report.errors
        self.runtime = Runtime(kb=self.domain.kb, methods=self.methods, clock=self.domain.clock,
                               actions=self.domain.action, say=self.say)
        self.root = LinguaRoot(on_finish=self._finished)
        self.root.setup(runtime=self.runtime)
        self.inbox: deque[str] = deque()
        self.topic: f.Frame | None = None
        self.ticks = 0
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
        """The person says something; it is handled before the next tick."""
        self.transcript.append(Line("H", text))
        self.inbox.append(text)

    def said_since(self, index: int) -> list[str]:
        return [line.text for line in self.transcript[index:] if line.speaker == "R"]

    # --- running ------------------------------------------------------------------------
    def tick(self) -> None:
        """Handle queued utterances, then tick the tree once and advance the world one step."""
        while self.inbox:
            self._handle(self.inbox.popleft())
        self.root.tick_once()
        self.domain.step()
        self.ticks += 1

    def run_until_idle(self, max_ticks: int = 100_000) -> int:
        """Tick until nothing runs but waiting triggers (or ``max_ticks``); returns ticks used."""
        used = 0
        while used < max_ticks:
            self.tick()
            used += 1
            if self.root.idle and not self.inbox:
                break
        return used

    @property
    def busy(self) -> bool:
        return not self.root.idle

    def tree_text(self) -> str:
        return unicode_tree(self.root)

    def tree_notation(self) -> str:
        return notation(self.root)

    # --- understanding ------------------------------------------------------------------
    def _handle(self, text: str) -> None:
        context = ParseContext(topic=self.topic, scorer=WorldScorer(self.methods, self.domain.kb))
        result = self.parser.parse(text, context)
        if result.frame is None:
            assert result.error is not None
            self.say(result.error.message)
            return
        self.respond(result.frame)

    def respond(self, frame: f.Frame) -> None:
        """Act on one understood utterance."""
        if isinstance(frame, f.Cancel):
            n = self.root.cancel_all()
            self.say("Stopped." if n else "I'm not doing anything.")
            return
        if not is_program(frame):
            self.say(f"I understood '{frame.type}', but there is nothing for me to do with it now.")
            return
        try:
            tree = compile_frame(frame)
        except LinguaError as err:
            self.say(err.message)
            return
        self.topic = topic_of(frame) or self.topic
        self.root.push(tree, self.runtime)

    def _finished(self, job: py_trees.behaviour.Behaviour, status: Status) -> None:
        if status == Status.FAILURE:
            self.say(failure_message(job) or "I couldn't do that.")


def failure_message(job: py_trees.behaviour.Behaviour) -> str:
    """The most specific message of a failed tree (the deepest failed node that has one)."""
    for node in job.iterate():  # children before parents
        if node.status == Status.FAILURE and node.feedback_message:
            return str(node.feedback_message)
    return ""
