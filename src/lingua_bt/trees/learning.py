"""LearnMethod: the node that learns a new task from the person, the heart of the paper.

When a Subtree's task has no method, the session's ``unknown_task`` hook puts a ``LearnMethod`` node
where its expansion would go. The node is a small state machine driven by the person's frames
(handed to it between ticks by the session, see ``disambiguate.Port``):

``collecting``  it asked "How do I put the block away?"; each instruction is added as a step, not
                executed. A step that uses another unknown task starts a nested lesson at once
                (a new job on the Lingua root, whose own LearnMethod listens on top of this one);
``trying``      after "try" / "done" / "that's it" the steps not tried yet run once, generalised
                and bound to this lesson's objects, in training mode (endless loops do one
                iteration);
``confirming``  it asked "Did I finish the task?": "yes" stores the method, "no" (or another
                instruction) goes back to collecting.

The stored method comes from ``memory.generalise`` (parameters, types, step parameters), with its
effects inferred from what changed in the world between the first try and the last, and its
preconditions from its leading steps. While collecting, the node's child is the compiled lesson so
far, shown by the tree view but never ticked.
"""

from __future__ import annotations

from collections.abc import Iterator

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.errors import LinguaError
from lingua_bt.memory.generalise import (
    consumed_facts,
    generalise,
    infer_effects,
    infer_preconditions,
)
from lingua_bt.memory.method import Method
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.disambiguate import Port
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.runtime import FollowsRunningChild, UsesRuntime, bind
from lingua_bt.trees.subtree import Subtree, bind_parameters
from lingua_bt.world.kb import Fact

COLLECTING, TRYING, CONFIRMING, DONE, DROPPED = (
    "collecting",
    "trying",
    "confirming",
    "done",
    "dropped",
)


class LearnMethod(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Learn the method of ``task`` (whose arguments grounded to ``arg_ids``) from the person."""

    def __init__(
        self, task: f.Task, arg_ids: list[tuple[str, ...]], port: Port, label: str | None = None
    ) -> None:
        super().__init__(name=f'Learn("{label or task.name}")')
        self.task, self.arg_ids, self.port = task, arg_ids, port
        self.label = label or task.name
        self.words = task_words(task)
        self.steps: list[f.Frame] = []
        self.tried = 0  # steps already run by earlier tries
        self.before: list[Fact] | None = None
        self.mode = COLLECTING
        self.was_training = False
        self.method: Method | None = None

    def notation(self) -> str:
        from lingua_bt.trees.render import notation

        inner = "".join(", " + notation(c) for c in self.children)
        return f'Learn("{self.label}"{inner})'

    @property
    def waiting_for_person(self) -> bool:
        return self.mode in (COLLECTING, CONFIRMING)

    @property
    def topic(self) -> f.Frame | None:
        """What "it" means in the steps: the lesson's first argument."""
        return self.task.args[0] if self.task.args else None

    @property
    def binding(self) -> dict[str, str]:
        assert self.method is not None or self.arg_ids is not None
        method = self.generalised()
        return {p.name: ids[0] for p, ids in zip(method.params, self.arg_ids, strict=True) if ids}

    def generalised(self) -> Method:
        return generalise(self.task, self.arg_ids, self.steps, self.rt.kb, self.label)

    # --- lifecycle ---------------------------------------------------------------------------
    def initialise(self) -> None:
        self.steps, self.tried, self.before, self.mode = [], 0, None, COLLECTING
        self.remove_all_children()
        self.port.listen(self)
        self.rt.say(messages.how_do_i(self.words))

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        if self.mode == DONE:
            self.stop(Status.SUCCESS)
        elif self.mode == DROPPED:
            self.feedback_message = messages.dropped(f"learn how to {self.words}")
            self.stop(Status.FAILURE)
        elif self.mode == TRYING:
            child = self.children[0]
            self.current_child = child
            yield from child.tick()
            if child.status == Status.SUCCESS:
                self.end_try()
                self.mode = CONFIRMING
                self.rt.say(messages.did_i_finish())
            elif child.status == Status.FAILURE:
                self.end_try()
                self.mode = COLLECTING
                self.rt.say(messages.try_failed(_failure(child) or "something went wrong."))
            self.status = Status.RUNNING
        else:
            self.status = Status.RUNNING
        yield self

    def terminate(self, new_status: Status) -> None:
        if self.mode == TRYING:
            self.end_try()
        if new_status == Status.INVALID:
            for child in self.children:
                child.stop(Status.INVALID)
        self.port.unlisten(self)

    # --- the person's frames (between ticks) -------------------------------------------------
    def hear(self, frame: f.Frame) -> bool:
        if self.mode == CONFIRMING:
            if isinstance(frame, f.Affirmative):
                self.store()
                return True
            if isinstance(frame, f.Negative):
                self.mode = COLLECTING
                self.rt.say(messages.what_else())
                return True
            if not is_program(frame):
                self.rt.say(messages.yes_or_no(messages.did_i_finish()))
                return True
            self.mode = COLLECTING  # another instruction means "no, and also do this"
        if self.mode != COLLECTING:
            return False
        if isinstance(frame, f.Terminal):
            self.start_try()
        elif is_program(frame):
            self.add_step(frame)
        else:
            self.rt.say(messages.step_needed())
        return True

    def cancel(self) -> None:
        if self.mode == TRYING:
            self.end_try()
            for child in self.children:
                child.stop(Status.INVALID)
        self.mode = DROPPED
        self.port.unlisten(self)

    # --- collecting ---------------------------------------------------------------------------
    def add_step(self, frame: f.Frame) -> None:
        try:
            compile_frame(frame)  # a step that cannot be compiled is refused now, not at "try"
        except LinguaError as err:
            self.rt.say(err.message)
            return
        self.steps.append(frame)
        self.show()
        # Pushed in reverse so that the first unknown task is learned first (newest job runs).
        for task in reversed(self.unknown_tasks(frame)):
            self.port.push(Subtree(task))

    def unknown_tasks(self, frame: f.Frame) -> list[f.Task]:
        """Tasks in a step that the robot does not know (so it asks how, now)."""
        out: list[f.Task] = []
        for task in _action_tasks(frame):
            if task.name == self.label or self.port.learning(task.name):
                continue
            probe = Subtree(task)
            probe.runtime = self.rt
            if probe.resolve_label(len(task.args)) is None and task.name not in (
                t.name for t in out
            ):
                out.append(task)
        return out

    def show(self) -> None:
        """Make the child the lesson so far (bound to this lesson's objects), for the tree view."""
        self.remove_all_children()
        try:
            body = bind_parameters(
                self.generalised().body or f.Sequence(()), self.binding, self.rt.kb
            )
            self.add_child(compile_frame(body))
        except LinguaError:
            pass

    # --- trying -------------------------------------------------------------------------------
    def start_try(self) -> None:
        if not self.steps:
            self.rt.say(messages.no_steps_yet(self.words))
            return
        if self.tried >= len(self.steps):
            self.tried = 0  # nothing new: try the whole lesson again
        if self.before is None:
            self.before = self.rt.kb.facts()
        method = self.generalised()
        assert method.body is not None
        bound = bind_parameters(method.body, self.binding, self.rt.kb)
        steps = bound.children if isinstance(bound, f.Sequence) else (bound,)
        new = steps[self.tried :]
        self.remove_all_children()
        child = compile_frame(new[0] if len(new) == 1 else f.Sequence(tuple(new)))
        self.add_child(child)
        bind(child, self.runtime)
        self.tried = len(self.steps)
        self.was_training, self.rt.training = self.rt.training, True
        self.mode = TRYING

    def end_try(self) -> None:
        self.rt.training = self.was_training

    # --- storing ------------------------------------------------------------------------------
    def store(self) -> None:
        method = self.generalised()
        assert method.body is not None
        binding = self.binding
        effects = infer_effects(
            self.before or [], self.rt.kb.facts(), binding, method.body, self.rt.kb
        )
        bound = bind_parameters(method.body, binding, self.rt.kb)
        preconditions = infer_preconditions(bound, binding, self.rt.methods, self.rt.kb)
        preconditions += tuple(c for c in consumed_facts(effects) if c not in preconditions)
        self.method = Method(
            method.label,
            method.params,
            preconditions,
            effects,
            method.body,
            doc=method.doc,
            learned=True,
            words=method.words,
        )
        accepted = self.port.learned(self.method)  # False: refused, and the robot said why
        self.port.unlisten(self)
        if accepted:
            self.rt.say(messages.learned(self.words))
        self.mode = DONE


def _action_tasks(frame: f.Frame) -> list[f.Task]:
    """The tasks a frame would run (not those it only tests as conditions)."""
    if isinstance(frame, f.Task):
        return [] if frame.negated else [frame]
    if isinstance(frame, (f.Sequence, f.Selector)):
        return [t for c in frame.children for t in _action_tasks(c)]
    if isinstance(frame, f.If):
        return _action_tasks(frame.then) + (_action_tasks(frame.else_) if frame.else_ else [])
    if isinstance(frame, (f.When, f.While, f.Until, f.Repeat, f.ForDuration)):
        return _action_tasks(frame.body)
    return []


def _failure(node: py_trees.behaviour.Behaviour) -> str:
    for n in node.iterate():
        if n.status == Status.FAILURE and n.feedback_message:
            return str(n.feedback_message)
    return ""
