"""Repeating the last instruction: "do it again", "once more", "repeat that", "do it twice more".

The person's last instruction is the last top-level program they gave (a job on the Lingua root:
"ring the bell", "put a block in the bin and move home", "patrol until you reach the hallway"),
not a question, an answer, a told fact, a name for a place or a step of a lesson. Asked to repeat
it, the robot says what it does again ("Again: ring the bell.") and runs the whole instruction
once more (``times`` more), as a redo: every call in it acts although its effects already hold,
exactly as "ring the bell again" does. With no instruction yet, it says so.

While a lesson collects steps, "do it again" means the last step given (``LearnMethod``): it is
added once more as a step of the lesson, never a rerun of the task being taught. While a lesson
is being tried, the robot asks to be told again when it is listening.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.trees.learning import LearnMethod
from lingua_bt.trees.naming import step_words

if TYPE_CHECKING:
    from lingua_bt.dialogue.session import Session


def worth_repeating(frame: f.Frame) -> bool:
    """Is this program an instruction to do something (not a fact told or a place named)?"""
    if isinstance(frame, (f.Statement, f.Assertion)):
        return False
    return any(isinstance(x, f.Task) and x.verb != "be" for x in f.walk(frame))


def again(session: Session, redo: f.Redo) -> f.Frame | None:
    """What to run for "do it again" (None: nothing; the robot has said why)."""
    lesson = next((n for n in reversed(session.listeners) if isinstance(n, LearnMethod)), None)
    if lesson is not None:  # collecting steps, it took the redo itself; so it is being tried
        session.say(messages.redo_while_trying(lesson.words))
        return None
    last = session.last_instruction
    if last is None:
        session.say(messages.nothing_to_redo())
        return None
    session.say(messages.redoing(step_words(last), redo.times))
    return f.redone(last, redo.times)
