"""Asking the robot for help: "help", "what can you do?".

Said alone, these are a request for what the robot knows and how to talk to it, never a verb to
learn ("How do I help?") nor a step of a lesson being taught: the answer lists the tasks it knows
(its own and the ones it was taught) as a person would ask for them, and how to teach a new one.
"""

from __future__ import annotations

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.memory.method import NAME_TYPE, Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.naming import task_words

HELP_REQUESTS = frozenset(
    {
        "help",
        "help me",
        "help please",
        "please help",
        "i need help",
        "what can you do",
        "what can you do for me",
        "what do you know",
        "what do you know how to do",
        "what are you able to do",
        "what tasks do you know",
    }
)

COPULAS = frozenset({"be", "is"})  # "this is the kitchen" names a place: a fact, not a task


def is_help_request(text: str) -> bool:
    """ "Help!", "What can you do?": the whole utterance asks for help."""
    return " ".join(text.lower().strip(" ?!.").split()) in HELP_REQUESTS


def capabilities(methods: MethodRegistry) -> str:
    """What the robot knows how to do, and how to teach it more."""
    tasks = [m for m in methods if m.label.split("_")[0] not in COPULAS]
    known = sorted({_said(m) for m in tasks if not m.learned}, key=str.lower)
    taught = sorted({_said(m) for m in tasks if m.learned}, key=str.lower)
    return messages.capabilities(known, taught)


def _said(method: Method) -> str:
    """A method as a person asks for it: put_in(x: block, y: container) -> "put a block in a
    container"."""
    args = tuple(f.ObjectFrame(p.type, text=_some(p.type)) for p in method.params)
    verb = method.label.split("_")[0]
    return task_words(f.Task(method.label, verb, None, args))


def _some(kind: str) -> str:
    if kind == NAME_TYPE:
        return "a place you named"
    if kind == "thing":
        return "something"
    return f"an {kind}" if kind[:1] in "aeiou" else f"a {kind}"
