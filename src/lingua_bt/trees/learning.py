"""LearnMethod: the node that learns a new task from the person, the heart of the paper.

When a Subtree's task has no method, the session's ``unknown_task`` hook puts a ``LearnMethod`` node
where its expansion would go. The node is a small state machine driven by the person's frames
(handed to it between ticks by the session, see ``disambiguate.Port``):

``collecting``  it asked "How do I put the block away?"; each instruction is added as a step, not
                executed. Corrections edit the steps and say what changed: "no, ..." / "that's
                wrong, ..." replace the last step, "undo that" / "scratch that" drop it, "start
                again" drops them all. After a failed try they act on the step that failed, and a
                new step goes in front of it. "do it again" / "once more" / "do that twice
                more" is the last step given, once more (or twice), as a step of its own
                that runs although its effects hold;
``trying``      after "try" / "done" / "that's it" the steps not run yet run once, generalised and
                bound to this lesson's objects, in training mode (endless loops do one
                iteration). A step that fails ends the try there; the steps before it count as
                done, and the next "try" goes on from the failed step;
``confirming``  it asked "Did I finish the task?": "yes" stores the method, "no" (or another
                instruction) goes back to collecting.

Nested lessons happen only for steps that actually run. A step that uses another unknown task is
taught at once when it is the next step to run and reaches the task unconditionally (the paper's
"How do I pick it up?"); otherwise the task is taught when the try gets to it, in the world as it
is then, so a step under a condition that is false in the demonstration ("if it is red put it in
the bin", shown a blue block) is recorded, not run, and asks nothing. A step that would run the
task being taught is refused with an explanation (it could never finish).

The stored method comes from ``memory.generalise`` (parameters, types, step parameters) and
``memory.models`` (preconditions and effects by regression and progression over the steps'
declared models). While collecting, the node's child is the compiled lesson so far, shown by the
tree view but never ticked.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace

import py_trees
from py_trees.common import Status

from lingua_bt import frames as f
from lingua_bt import messages
from lingua_bt.errors import LinguaError
from lingua_bt.memory.generalise import generalise, lift_steps
from lingua_bt.memory.method import Method
from lingua_bt.memory.models import learned_model
from lingua_bt.memory.recursion import find_cycles
from lingua_bt.trees.compiler import compile_frame, is_program
from lingua_bt.trees.disambiguate import Port
from lingua_bt.trees.naming import phrase, step_words, task_words
from lingua_bt.trees.runtime import FollowsRunningChild, UsesRuntime, bind
from lingua_bt.trees.subtree import Subtree, bind_parameters

COLLECTING, TRYING, CONFIRMING, DONE, DROPPED = (
    "collecting",
    "trying",
    "confirming",
    "done",
    "dropped",
)


def lesson_task(task: f.Task) -> f.Task:
    """The task as a lesson is about it: one thing per argument (a lesson for "go to the garage,
    the office and the hallway" is taught on the garage; the others then use it), and the person's
    words kept only when they are in the base form ("going to the garage" is asked as "go to the
    garage")."""
    args = tuple(a.items[0] if isinstance(a, f.SetFrame) and a.items else a for a in task.args)
    base = task.text.split()[:1] == [task.verb] and args == task.args
    return replace(task, args=args, text=task.text if base else "")


class LearnMethod(FollowsRunningChild, UsesRuntime, py_trees.composites.Composite):
    """Learn the method of ``task`` (whose arguments grounded to ``arg_ids``) from the person."""

    def __init__(
        self, task: f.Task, arg_ids: list[tuple[str, ...]], port: Port, label: str | None = None
    ) -> None:
        task = lesson_task(task)
        super().__init__(name=f'Learn("{label or task.name}")')
        self.task, self.arg_ids, self.port = task, arg_ids, port
        self.label = label or task.name
        self.words = task_words(task)
        self.steps: list[f.Frame] = []
        self.ran = 0  # how many leading steps have run (in a try, or in a nested lesson's try)
        self.failed_at: int | None = None  # the step the last try failed at, until dealt with
        self.last_given: f.Frame | None = None  # the step the person gave last ("do it again")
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
        method = self.generalised()
        return {p.name: ids[0] for p, ids in zip(method.params, self.arg_ids, strict=True) if ids}

    def generalised(self) -> Method:
        return generalise(
            self.task, self.arg_ids, self.steps, self.rt.kb, self.label, words=self.words
        )

    # --- lifecycle ---------------------------------------------------------------------------
    def initialise(self) -> None:
        self.steps, self.ran, self.failed_at = [], 0, None
        self.last_given = None
        self.mode = COLLECTING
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
                self.ran, self.mode = len(self.steps), CONFIRMING
                self.rt.say(messages.did_i_finish())
            elif child.status == Status.FAILURE:
                self.end_try()
                self.failed(self.ran + _failed_index(child), _failure(child))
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
            if isinstance(frame, f.Correction) and frame.says_no and frame.step is not None:
                self.mode = COLLECTING  # "No, move home": not finished, and this is a next step
                self.add_step(frame.step)
                return True
            if not is_program(frame) and not isinstance(frame, (f.Correction, f.Redo)):
                self.rt.say(messages.yes_or_no(messages.did_i_finish()))
                return True
            self.mode = COLLECTING  # another instruction means "no, and also do this"
        if self.mode == TRYING and isinstance(frame, f.Correction):
            self.interrupt_try()
        if self.mode != COLLECTING:
            return False
        if isinstance(frame, f.Terminal):
            self.start_try()
        elif isinstance(frame, f.Correction):
            self.correct(frame)
        elif isinstance(frame, f.Redo):
            self.redo_step(frame.times)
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
        """A new step: at the end, or, after a failed try, just before the step that failed."""
        if not self.admit(frame):
            return
        at = len(self.steps) if self.failed_at is None else self.failed_at
        self.steps.insert(at, frame)
        self.last_given = frame
        if self.failed_at is not None:
            self.failed_at += 1
            self.rt.say(messages.step_before(step_words(frame), step_words(self.steps[at + 1])))
        self.show()
        self.ask_nested(at)

    def redo_step(self, times: int) -> None:
        """ "do it again" while collecting: the last step given, again, as the next step."""
        if self.last_given is None:
            self.rt.say(messages.no_step_to_redo(self.words))
            return
        self.rt.say(messages.redoing(step_words(self.last_given), times))
        self.add_step(f.redone(self.last_given, times))

    def correct(self, correction: f.Correction) -> None:
        """Edit the steps as the person says, and say what changed."""
        if correction.kind == "restart":
            self.steps, self.ran, self.failed_at = [], 0, None
            self.last_given = None
            self.show()
            self.rt.say(messages.start_again(self.words))
            return
        if not self.steps:
            self.rt.say(messages.no_steps_to_correct(self.words))
            return
        at = len(self.steps) - 1 if self.failed_at is None else self.failed_at
        old = step_words(self.steps[at])
        if correction.kind == "drop":
            del self.steps[at]
            self.last_given = None
            if at < self.ran:
                self.ran -= 1
            self.failed_at = None
            self.show()
            self.rt.say(messages.dropped_step(old))
            return
        assert correction.step is not None
        if not self.admit(correction.step):
            return
        self.steps[at] = correction.step
        self.last_given = correction.step
        self.ran, self.failed_at = min(self.ran, at), None
        self.show()
        self.rt.say(messages.replaced_step(old, step_words(correction.step)))
        self.ask_nested(at)

    def admit(self, frame: f.Frame) -> bool:
        """Can this be a step? It must compile, and must not run the task being taught (or one an
        outer lesson is teaching): that method would start itself again for ever."""
        try:
            compile_frame(frame)  # a step that cannot be compiled is refused now, not at "try"
        except LinguaError as err:
            self.rt.say(err.message)
            return False
        for task, _ in _action_tasks(frame):
            if self.resolved_label(task) == self.label or self.port.learning(task.name):
                self.rt.say(messages.recursive_step(step_words(frame), self.words))
                return False
        # through methods it knows: a step calling one that calls back what is being taught
        # (the store's own check, ``memory.recursion``, applied to the lesson as it would be)
        candidate = generalise(
            self.task, self.arg_ids, [*self.steps, frame], self.rt.kb, self.label, self.words
        )
        types = [p.type for p in candidate.params]
        others = [
            m
            for m in self.rt.methods
            if m.label != self.label or [p.type for p in m.params] != types
        ]
        for cycle in find_cycles([*others, candidate]):
            if self.label in cycle.labels:
                self.rt.say(messages.recursive_lesson(self.words, str(cycle)))
                return False
        return True

    def resolved_label(self, task: f.Task) -> str:
        probe = Subtree(task)
        probe.runtime = self.rt
        return probe.resolve_label(len(task.args)) or task.name

    def ask_nested(self, index: int) -> None:
        """Teach the unknown tasks of step ``index`` now if it is the next step to run and
        reaches them unconditionally; the others are taught when a try gets to them."""
        now: list[tuple[f.Task, bool]] = []
        later: list[tuple[f.Task, bool]] = []
        for task, certain in self.unknown_tasks(self.steps[index]):
            (now if certain and index == self.ran else later).append((task, certain))
        # Pushed in reverse so that the first unknown task is learned first (newest job runs).
        for task, _ in reversed(now):
            self.port.push(Subtree(lesson_task(task)))
        for task, certain in later:
            if certain:  # a conditional one may never run: say nothing about it
                self.rt.say(messages.ask_when_there(task_words(lesson_task(task))))

    def unknown_tasks(self, frame: f.Frame) -> list[tuple[f.Task, bool]]:
        """Tasks in a step that the robot does not know, each with whether the step certainly
        reaches it."""
        out: list[tuple[f.Task, bool]] = []
        for task, certain in _action_tasks(frame):
            if task.name == self.label or self.port.learning(task.name):
                continue
            probe = Subtree(task)
            probe.runtime = self.rt
            if probe.resolve_label(len(task.args)) is None and task.name not in (
                t.name for t, _ in out
            ):
                out.append((task, certain))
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
        if self.ran >= len(self.steps):
            self.ran = 0  # nothing new: try the whole lesson again
        binding = self.binding
        lifted = lift_steps(self.task, self.arg_ids, self.steps, self.rt.kb)
        nodes = [compile_frame(bind_parameters(s, binding, self.rt.kb)) for s in lifted[self.ran :]]
        self.remove_all_children()
        child = py_trees.composites.Sequence("Try", memory=True, children=nodes)
        self.add_child(child)
        bind(child, self.runtime)
        self.failed_at = None
        self.was_training, self.rt.training = self.rt.training, True
        self.mode = TRYING

    def end_try(self) -> None:
        self.rt.training = self.was_training

    def failed(self, index: int, why: str) -> None:
        """The try failed at step ``index``: the steps before it are done."""
        self.ran, self.failed_at, self.mode = index, index, COLLECTING
        step = step_words(self.steps[index]) if index < len(self.steps) else ""
        self.rt.say(messages.try_failed(why or "something went wrong.", step))

    def interrupt_try(self) -> None:
        """A correction while a try runs: stop at the running step, as if it had failed."""
        child = self.children[0]
        index = self.ran + _running_index(child)
        child.stop(Status.INVALID)
        self.end_try()
        self.ran, self.failed_at, self.mode = index, index, COLLECTING

    # --- storing ------------------------------------------------------------------------------
    def store(self) -> None:
        method = self.generalised()
        assert method.body is not None
        binding = self.binding
        bound = bind_parameters(method.body, binding, self.rt.kb)
        model = learned_model(
            method,
            binding,
            bound,
            self.rt.methods,
            self.rt.kb,
            self.rt.kb.facts(),
        )
        self.method = replace(
            method,
            preconditions=model.preconditions,
            effects=model.effects,
            conditional_effects=model.conditional_effects,
        )
        accepted = self.port.learned(self.method)  # False: refused, and the robot said why
        self.port.unlisten(self)
        if accepted:
            self.rt.say(messages.learned(self.words))
            for param, arg in zip(self.method.params, self.task.args, strict=True):
                if not _uses(self.method, param.name):  # the person named one thing, showed another
                    self.rt.say(messages.same_for_any(phrase(arg), param.type.replace("_", " ")))
        self.mode = DONE


def _action_tasks(frame: f.Frame, certain: bool = True) -> list[tuple[f.Task, bool]]:
    """The tasks a frame would run (not those it only tests as conditions), each with whether
    running the frame certainly reaches it (not only under a condition, or as an alternative)."""
    match frame:
        case f.Task(negated=True):
            return []
        case f.Task():
            return [(frame, certain)]
        case f.Sequence(children=children):
            return [t for c in children for t in _action_tasks(c, certain)]
        case f.Selector(children=children):  # the alternatives after the first may not run
            return [t for i, c in enumerate(children) for t in _action_tasks(c, certain and not i)]
        case f.If(then=then, else_=else_):
            branches = [then] if else_ is None else [then, else_]
            return [t for b in branches for t in _action_tasks(b, False)]
        case f.Repeat(body=body) | f.ForDuration(body=body):
            return _action_tasks(body, certain)
        case f.When(body=body) | f.While(body=body) | f.Until(body=body):
            return _action_tasks(body, False)
    return []


def _uses(method: Method, name: str) -> bool:
    """Does the method depend on its parameter: in a step, or in what it needs or achieves (put_in
    only opens the gripper over the bin, but what it puts in is the block it holds)?"""
    if any(name in step for step in method.step_parameters()):
        return True
    model = [*method.preconditions, *method.effects]
    model += [c for clause in method.conditional_effects for c in (*clause.when, *clause.effects)]
    return any(f"?{name}" in c.terms for c in model)


def _failed_index(node: py_trees.behaviour.Behaviour) -> int:
    """Which child of the try's sequence failed."""
    return next((i for i, c in enumerate(node.children) if c.status == Status.FAILURE), 0)


def _running_index(node: py_trees.behaviour.Behaviour) -> int:
    return next((i for i, c in enumerate(node.children) if c.status == Status.RUNNING), 0)


def _failure(node: py_trees.behaviour.Behaviour) -> str:
    for n in node.iterate():
        if n.status == Status.FAILURE and n.feedback_message:
            return str(n.feedback_message)
    return ""
