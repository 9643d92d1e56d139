"""Dialogue scripts (``lingua run``): one turn per line, ``#`` comments, ``@`` directives.

After each line (an utterance or a directive) the session ticks until it is quiet: nothing runs,
and every waiting trigger has looked at the world as it is now and not fired (so a block spawned
by the last line is still put away), or the robot waits for the person. That is bounded by
``max_ticks`` per line: work still going then is stopped, and the robot says so. ``quiet`` keeps
the robot from acknowledging what went well ("Done: ..."); failures are always said. Scripts run
the same way from the CLI, the tests and the web viewer. When the script (or a chat) ends, ``close``
names every lesson still open, with the steps given so far: none of it is saved, and the robot
never lets that pass in silence.

Lines may end in CRLF and the file may start with a UTF-8 byte-order mark; a ``# comment`` may
follow a directive. A directive the domain refuses is reported with its line number through
``on_error`` and the script goes on (without ``on_error`` it raises, as a single typed line does).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

from lingua_bt import messages
from lingua_bt.dialogue.session import Line, Session
from lingua_bt.errors import LinguaError
from lingua_bt.trees.learning import LearnMethod
from lingua_bt.trees.naming import step_words


@dataclass(frozen=True)
class Turn:
    kind: str  # "say" | "directive"
    text: str
    line_no: int


def read_script(lines: Iterable[str]) -> Iterator[Turn]:
    for number, raw in enumerate(lines, 1):
        line = (raw.removeprefix("\ufeff") if number == 1 else raw).strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("@"):
            yield Turn("directive", line, number)
        else:
            text = line[2:].strip() if line[:2].upper() == "H:" else line
            yield Turn("say", text, number)


def run_script(
    session: Session,
    turns: Iterable[Turn],
    max_ticks: int = 20_000,
    quiet: bool = False,
    on_error: Callable[[Turn, LinguaError], None] | None = None,
) -> Iterator[Line]:
    """Play a script; yields each new transcript line as it happens."""
    if quiet:
        session.acknowledge = False
    seen = len(session.transcript)
    for turn in turns:
        if turn.kind == "directive":
            try:
                session.directive(turn.text)
            except LinguaError as err:
                if on_error is None:
                    raise
                on_error(turn, err)
                continue
        else:
            session.hear(turn.text)
        session.run_turn(max_ticks)
        yield from session.transcript[seen:]
        seen = len(session.transcript)


def close(session: Session) -> list[Line]:
    """The end of a script or a chat: what the robot says about the lessons left open (the
    outermost first), as transcript lines; they are then dropped."""
    seen = len(session.transcript)
    lessons = [node for node in session.listeners if isinstance(node, LearnMethod)]
    for node in lessons:
        steps = [step_words(step) for step in node.steps]
        session.say(messages.unfinished_lesson(node.words, steps))
    if lessons:
        session.cancel_all()  # the lesson's job ends with the session: the robot is left idle
    return session.transcript[seen:]
