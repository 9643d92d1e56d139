"""Forgetting and permitting: "forget how to ...", "forget that", "forget the last lesson",
"forget that rule", "you can touch the red block now".

What the person taught is logged in order (``Lessons``): methods, named places and rules ("do not
touch the red block"), so "forget that" means the newest of them and "forget the last lesson" the
newest method. Forgetting a method or a place is asked first, and a method that others use is
named with them ("I use it to put a block away."), since they would stop working; a rule is lifted
at once. Everything here decides and words; the session does the asking and the removing.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.memory.method import Method
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.rules import ANY_TASK, Rule, fits
from lingua_bt.world.grounding import ground

if TYPE_CHECKING:
    from lingua_bt.dialogue.session import Session

PERMISSION = "may"  # the adverb the parser gives a task said as allowed ("you can touch it now")


@dataclass(frozen=True)
class Lesson:
    """One thing the person taught: a method (``key`` its label), a place or a rule."""

    kind: str  # method | place | rule
    key: object
    words: str


@dataclass
class Lessons:
    """What the person taught in this session, newest last."""

    items: list[Lesson] = field(default_factory=list)

    def add(self, lesson: Lesson) -> None:
        self.items = [i for i in self.items if (i.kind, i.key) != (lesson.kind, lesson.key)]
        self.items.append(lesson)

    def drop(self, kind: str, key: object) -> None:
        self.items = [i for i in self.items if (i.kind, i.key) != (kind, key)]

    def last(self, *kinds: str) -> Lesson | None:
        return next((i for i in reversed(self.items) if i.kind in kinds), None)


@dataclass(frozen=True)
class Pending:
    """A question before forgetting: "yes" runs ``forget`` (which says what it did)."""

    question: str
    forget: Callable[[], str]
    kept: str


def forget(frame: f.Forget, session: Session) -> Pending | str:
    """What "forget ..." asks, or (for a rule, or nothing to forget) what to say at once."""
    if frame.what == "how":
        assert frame.task is not None
        return _forget_task(frame.task, session)
    kinds = {"that": ("method", "place", "rule"), "lesson": ("method",), "rule": ("rule",)}
    lesson = session.lessons.last(*kinds[frame.what])
    if lesson is None:
        return messages.no_rule() if frame.what == "rule" else messages.nothing_taught()
    if lesson.kind == "rule":
        return lift(lesson.key, session)  # type: ignore[arg-type]
    if lesson.kind == "place":
        name = str(lesson.key)
        return Pending(
            messages.confirm_forget_place(lesson.words),
            lambda: session.forget_place(name),
            messages.kept_place(lesson.words),
        )
    methods = session.methods.overloads(str(lesson.key))
    return _confirm_methods(lesson.words, [m for m in methods if m.learned], session)


def _forget_task(task: f.Frame, session: Session) -> Pending | str:
    from lingua_bt.dialogue.explain import methods_for

    words = task_words(task) if isinstance(task, f.Task) else str(task)
    methods = methods_for(task, session)
    if not methods:
        return messages.unknown_task(words)
    if any(m.primitive is not None for m in methods):
        return messages.cannot_forget_builtin(words)
    return _confirm_methods(words, methods, session)


def _confirm_methods(words: str, methods: list[Method], session: Session) -> Pending | str:
    if not methods:
        return messages.nothing_taught()
    users = dependents({m.label for m in methods}, session.methods)
    question = messages.confirm_forget(words)
    if users:
        question = messages.confirm_forget_used(words, [m.words or _label_words(m) for m in users])
    return Pending(question, lambda: session.forget_methods(words, methods), messages.kept(words))


def dependents(labels: set[str], registry: MethodRegistry) -> list[Method]:
    """The other methods whose steps call one of ``labels`` (directly)."""
    out = []
    for method in registry:
        if method.body is None or method.label in labels:
            continue
        calls = {t.name for t in f.walk(method.body) if isinstance(t, f.Task)}
        if any(_reaches(name, label) for name in calls for label in labels):
            out.append(method)
    return out


def _reaches(name: str, label: str) -> bool:
    """A call named ``name`` runs ``label`` itself or its one prepositional extension ("move" is
    ``move_to``)."""
    return name == label or (
        label.startswith(name + "_") and label.count("_") == name.count("_") + 1
    )


def _label_words(method: Method) -> str:
    return method.label.replace("_", " ")


# --- rules -------------------------------------------------------------------------------------
def permission(frame: f.Frame, session: Session) -> f.Permit | None:
    """A task said as allowed ("you can touch the red block now") that a rule forbids: lifting
    the rule is what it means. Said of a task no rule forbids, it is an ordinary (polite)
    instruction, and this is None."""
    if isinstance(frame, f.Task) and PERMISSION in frame.adverbs and rules_against(frame, session):
        return f.Permit(frame)
    return None


def rules_against(task: f.Task, session: Session) -> list[Rule]:
    """The rules ("do not touch the red block") that this task would break: said in the same
    words, or forbidding a thing the task's words pick out now."""
    kb = session.domain.kb
    ids: set[str] = set()
    for arg in task.args:
        found = ground(arg, kb)
        ids |= set(found.chosen if found.ok else found.candidates)
    return [
        rule
        for rule in session.runtime.prohibited
        if rule.label in (task.name, ANY_TASK)
        and (rule.args == task.args or any(fits(kb, a, i) for a in rule.args for i in ids))
    ]


def permit(frame: f.Permit, session: Session) -> str:
    """ "you can touch the red block now": lift the rules the task breaks."""
    task = frame.task
    if not isinstance(task, f.Task):
        return messages.cannot_answer()
    rules = rules_against(task, session)
    if not rules:
        return messages.no_such_rule(task_words(task))
    for key in rules:
        lift(key, session)
    return messages.permitted(task_words(task))


def lift(rule: Rule, session: Session) -> str:
    words = session.runtime.prohibited.pop(rule, "")
    session.lessons.drop("rule", rule)
    return messages.rule_lifted(words)
