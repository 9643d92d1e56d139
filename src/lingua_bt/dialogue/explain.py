"""Explaining: the robot's answers to "how do you ...?", "what are you doing?" and "is it red?".

Answers are made from the same data the robot runs: a stored method's body frame is put into words
("To put a block away, I pick it up, then if it is red I put it in the bin, ..."), and the running
task is read off the tree (the outermost running Subtree is what the person asked for, the innermost
one what the arm is doing right now). Every sentence goes through ``messages``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.language.lexicon.inflect import gerund
from lingua_bt.memory.method import Method
from lingua_bt.trees.conditions import SENSING_VERBS, evaluate
from lingua_bt.trees.control import Trigger
from lingua_bt.trees.disambiguate import Disambiguate, YesNo
from lingua_bt.trees.learning import LearnMethod
from lingua_bt.trees.naming import task_words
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
    return messages.explain_method(title(method, task), describe(method.body, method))


def title(method: Method, task: f.Task) -> str:
    """The task with its parameters as kinds: "put a block away", "put a block in a container";
    a taught task without parameters in the person's words ("take a short break")."""
    if method.learned and method.words and not method.params:
        return method.words
    args = tuple(f.ObjectFrame(p.type, text=_a(p.type.replace("_", " "))) for p in method.params)
    return verb_phrase(
        f.Task(
            task.name if task.name == method.label else method.label, task.verb, task.particle, args
        ),
        method,
    )


def _a(noun: str) -> str:
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


def describe(frame: f.Frame, method: Method | None = None) -> str:
    """A body frame in words, the robot speaking in the first person."""
    match frame:
        case f.Sequence(children=children):
            return ", then ".join(describe(c, method) for c in children)
        case f.Selector(children=children):
            return " or ".join(describe(c, method) for c in children)
        case f.If(condition=cond, then=then, else_=other):
            out = f"if {condition(cond, method)} {describe(then, method)}"
            return out + (f", otherwise {describe(other, method)}" if other else "")
        case f.When(condition=cond, body=body, persistent=persistent):
            word = "whenever" if persistent else "when"
            return f"{word} {condition(cond, method)} {describe(body, method)}"
        case f.While(condition=cond, body=body):
            return f"while {condition(cond, method)} {describe(body, method)}"
        case f.Until(condition=cond, body=body):
            return f"{describe(body, method)} until {condition(cond, method)}"
        case f.Repeat(times=times, body=body):
            again = "again and again" if times is None else f"{times} times"
            return f"{describe(body, method)} {again}"
        case f.ForDuration(seconds=seconds, body=body):
            return f"{describe(body, method)} for {seconds:g} seconds"
        case f.Not(child=f.Task() as task):
            return f"I don't {verb_phrase(task, method)}"
        case f.Task():
            return f"I {verb_phrase(frame, method)}"
        case f.Statement(name=name, args=args, text=text):
            return f"I {verb_phrase(f.Task(name, 'be', None, args, text=text), method)}"
        case f.Frame():
            return str(frame)  # a condition or dialogue frame in a body: its notation
    raise TypeError(f"not a frame: {frame!r}")


def mention(frame: f.Frame, method: Method | None) -> str:
    """An argument as the robot says it: a lone parameter is "it", others "the <kind>"."""
    match frame:
        case f.Param(name=name, noun=noun):
            if method is not None and len(method.params) == 1:
                return "it"
            kind = (
                next((p.type for p in method.params if p.name == name), noun)
                if method is not None
                else noun
            )
            return f"the {kind.replace('_', ' ')}"
        case f.ObjectFrame(determiner="your", noun=noun):
            return f"my {noun}"
        case f.ObjectFrame(text=text, noun=noun):
            return text or f"the {noun}"
        case f.Anaphora(resolved=resolved, word=word):
            return mention(resolved, method) if resolved is not None else word
        case f.Ref(noun=noun):
            return f"the {noun}"
        case f.Agent():
            return "myself"
        case f.Speaker():
            return "you"
        case f.SetFrame(items=items, connective=connective):
            return f" {connective} ".join(mention(i, method) for i in items)
        case f.Frame():
            return str(frame)
    raise TypeError(f"not a frame: {frame!r}")


def verb_phrase(task: f.Task, method: Method | None = None) -> str:
    """ "pick it up", "move to the bin", "put the block in the container"; a task named by its
    words ("have a rest", ``dialogue.named_tasks``) in those words."""
    named = task.name != "_".join(filter(None, [task.verb, task.particle]))
    if named and not task.args and task.text:
        return task_words(task)
    parts = task.name.split("_")
    verb, rest = parts[0], parts[1:]
    particle = [rest.pop(0)] if task.particle and rest and rest[0] == task.particle else []
    args = [mention(a, method) for a in task.args]
    if not args:
        words = [verb, *particle, *rest]
    elif len(args) == 1 and rest:
        words = [verb, *particle, " ".join(rest), args[0]]
    else:
        words = [verb, args[0], *particle, " ".join(rest), *args[1:]]
    return " ".join(w for w in words if w)


def _subject(frame: f.Frame, method: Method | None) -> str:
    """A condition's subject as the robot says it: "I" for itself ("until I am at the garage")."""
    return "I" if isinstance(frame, f.Agent) else mention(frame, method)


def condition(frame: f.Frame, method: Method | None) -> str:
    match frame:
        case f.Not(child=child):
            return f"not ({condition(child, method)})"
        case f.Assertion(subject=subject, property={"adjective": adjective}, negated=negated):
            said = _subject(subject, method)
            return f"{said} {messages.be(said)}{' not' if negated else ''} {adjective}"
        case f.Assertion(subject=subject, property=prop, negated=negated):
            said = _subject(subject, method)
            where = f"{prop['preposition']} {mention(prop['object'], method)}"
            return f"{said} {messages.be(said)}{' not' if negated else ''} {where}"
        case f.Task(verb=verb) if verb in SENSING_VERBS:
            return f"I {verb_phrase(frame, method)}"
        case f.Frame():
            return str(frame)
    raise TypeError(f"not a frame: {frame!r}")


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
            return messages.waiting_for(condition(trigger.condition, None))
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
        return messages.waiting_phrase(condition(job.condition, None))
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
