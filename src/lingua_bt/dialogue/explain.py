"""Explaining: the robot's answers to "how do you ...?", "what are you doing?" and "is it red?".

Answers are made from the same data the robot runs: a stored method's body frame is put into words
("To put a block away, I pick it up, then if it is red I put it in the bin, ..."), and the running
task is read off the tree (the outermost running Subtree is what the person asked for, the innermost
one what the arm is doing right now). Every sentence goes through ``messages``.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.frames.words import Words
from lingua_bt.language.lexicon.inflect import gerund
from lingua_bt.memory.method import Method
from lingua_bt.trees.conditions import SENSING_VERBS, evaluate
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.disambiguate import Disambiguate, YesNo
from lingua_bt.trees.learning import LearnMethod
from lingua_bt.trees.naming import PERSON, task_words
from lingua_bt.trees.subtree import Subtree
from lingua_bt.world.grounding import ground

if TYPE_CHECKING:
    from lingua_bt.dialogue.session import Session


def answer(question: f.Question, session: Session) -> str:
    if question.kind == "how" and isinstance(question.task, f.Task):
        return explain_task(question.task, session)
    if question.kind == "what_doing":
        return what_doing(session)
    if question.kind == "yesno" and question.task is not None:
        return yes_or_no(question.task, session)
    return messages.cannot_answer()


def yes_or_no(condition: f.Frame, session: Session) -> str:
    """ "is the block red?": the condition tested against the world, as the trees test it."""
    if isinstance(condition, f.Assertion):
        subject = ground(condition.subject, session.domain.kb)
        if not subject.candidates and subject.unresolved is None:
            return messages.cannot_see(subject.noun)
    outcome = evaluate(condition, session.domain.kb)
    if outcome.why and not outcome.holds:
        return outcome.why  # "I can't see a ball.", "I don't know what 'it' refers to."
    return messages.yes() if outcome.holds else messages.no()


# --- "how do you ...?" --------------------------------------------------------------------------
def methods_for(task: f.Frame, session: Session) -> list[Method]:
    """The methods a task names: the overload its arguments select, else all of its label's."""
    if not isinstance(task, f.Task):
        return []
    probe = Subtree(task)
    probe.runtime = session.runtime
    label = probe.resolve_label(len(task.args))
    if label is None:
        return []
    kb = session.domain.kb
    groundings = [ground(a, kb) for a in task.args]
    if all(g.candidates for g in groundings):
        types = [kb[g.candidates[0]].type for g in groundings]
        chosen = session.methods.lookup(label, types, kb.types)
        if chosen is not None:
            return [chosen]
    return [m for m in session.methods.overloads(label) if len(m.params) == len(task.args)]


def explain_task(task: f.Task, session: Session) -> str:
    words = task_words(task)
    methods = methods_for(task, session)
    if not methods:
        return messages.unknown_task(words)
    method = methods[0]
    if method.body is None:
        return messages.explain_primitive(words, method.doc)
    return messages.explain_method(title(method, task), robot_words(method).step(method.body))


def title(method: Method, task: f.Task) -> str:
    """The task with its parameters as kinds: "put a block away", "put a block in a container";
    a taught task without parameters in the person's words ("take a short break")."""
    if method.learned and method.words and not method.params:
        return method.words
    args = tuple(f.ObjectFrame(p.type, text=_a(p.type.replace("_", " "))) for p in method.params)
    name = task.name if task.name == method.label else method.label
    return robot_words(method).verb(f.Task(name, task.verb, task.particle, args))


def _a(noun: str) -> str:
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


ROBOT = Words(
    steps={
        **PERSON.steps,
        "task": "I {task}",
        "negated_task": "I {task}",
        "statement": "I {task}",
        "and": ", then ",
        "not_task": "I don't {task}",
        "not": None,  # no words of its own for these: said as the frame's text
        "assertion": None,
        "while": "while {condition} {body}",
        "repeat": ("{body} {times} times", "{body} again and again"),
    },
    conditions={"not": "not ({condition})", "task": "I {task}", "and": " and ", "or": " or "},
    things={
        "object": ("my {yours}", "{text}", "the {noun}"),
        "anaphora": ("{resolved}", "{word}", ""),
        "agent": "myself",
        "speaker": "you",
        "param": ("{sole}", "the {kind}"),  # a lone parameter is "it", others "the <kind>"
        "ref": "the {kind}",
    },
    task=("{named}", "{words}"),  # a task named by its words ("have a rest") in those words
    be=messages.be,
    gerund=gerund,
    senses=SENSING_VERBS,
    agent_subject="I",  # "until I am at the garage", never "until myself is ..."
)


def robot_words(method: Method | None) -> Words:
    """The robot's words, in the first person, saying the body of ``method`` (its parameters by
    their kinds)."""
    if method is None:
        return ROBOT
    return replace(ROBOT, params={p.name: p.type for p in method.params})


# --- "what are you doing?" ----------------------------------------------------------------------
def what_doing(session: Session) -> str:
    if session.listeners:
        top = session.listeners[-1]
        if isinstance(top, LearnMethod) and top.waiting_for_person:
            return messages.learning_now(top.words)
        if isinstance(top, Disambiguate) and top.asking:
            return messages.waiting_for_answer(top.asking)
        if isinstance(top, YesNo) and top.answer is None:
            return messages.waiting_for_answer(top.text)
    job = next(
        (
            c
            for c in session.root.children
            if c.status == Status.RUNNING and not getattr(c, "waiting", False)
        ),
        None,
    )
    if job is None:
        trigger = next((c for c in session.root.children if isinstance(c, Trigger)), None)
        if trigger is not None:
            return messages.waiting_for(ROBOT.condition(trigger.condition))
        return messages.doing_nothing()
    running = [n for n in _running_path(job) if isinstance(n, Subtree)]
    if not running:
        return messages.doing(gerund_phrase(job.name))
    outer, inner = running[0], running[-1]
    return messages.doing(
        gerund_phrase(task_words(outer.task)), gerund_phrase(task_words(inner.task))
    )


def activity(job: py_trees.behaviour.Behaviour) -> str:
    """What one job of the Lingua root is about, as a gerund phrase ("putting the red block in the
    box", "waiting until I see a blue block"), for saying what "stop" stopped."""
    if isinstance(job, Trigger) and job.waiting:
        return messages.waiting_phrase(ROBOT.condition(job.condition))
    running = [n for n in _running_path(job) if isinstance(n, Subtree)]
    outer = running[0] if running else _first_subtree(job)
    if outer is not None:
        return gerund_phrase(task_words(outer.task))
    return gerund_phrase(job.name)


def _first_subtree(node: py_trees.behaviour.Behaviour) -> Subtree | None:
    """The outermost Subtree under ``node`` (breadth first), if any."""
    queue = [node]
    while queue:
        current = queue.pop(0)
        if isinstance(current, Subtree):
            return current
        queue.extend(current.children)
    return None


def _running_path(
    node: py_trees.behaviour.Behaviour | None,
) -> list[py_trees.behaviour.Behaviour]:
    path = []
    while node is not None and node.status == Status.RUNNING:
        path.append(node)
        node = next((c for c in node.children if c.status == Status.RUNNING), None)
    return path


def gerund_phrase(words: str) -> str:
    verb, _, rest = words.partition(" ")
    return f"{gerund(verb)} {rest}".strip()
