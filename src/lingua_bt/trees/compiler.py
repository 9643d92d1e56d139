"""The compiler: frames to py_trees behaviours, following the paper's table.

===================  =============================================================
frame                behaviour
===================  =============================================================
sequence ("and")     ``Sequence`` (with memory: finished steps are not redone)
selector ("or")      ``Selector`` (with memory)
if C A               ``Selector(Inverter(Check(C)), A)``
if C A else B        ``Selector(Sequence(Check(C), A), B)``
task                 ``Subtree`` (a set argument: one Subtree per item)
do not A             ``Prohibit``
when / whenever      ``Trigger`` (one-shot / persistent)
while / until / n×   ``Loop``
for 30 minutes       ``ForDuration``
statement            ``Subtree`` of the statement's method ("is")
told assertion       ``Tell``
goal assertion       ``Check`` ("make sure the tv is on")
===================  =============================================================

Compiling is pure: nothing here touches a robot; nodes bind to one at ``setup``.
"""

from __future__ import annotations

import py_trees

from lingua_bt import frames as f
from lingua_bt.errors import Unparseable
from lingua_bt.trees.conditions import Check
from lingua_bt.trees.control import ForDuration, Loop, Prohibit, Tell, Trigger
from lingua_bt.trees.subtree import Subtree

Behaviour = py_trees.behaviour.Behaviour


def compile_frame(frame: f.Frame) -> Behaviour:
    """The behaviour tree of one program frame."""
    if isinstance(frame, f.Sequence):
        return _sequence([compile_frame(c) for c in frame.children])
    if isinstance(frame, f.Selector):
        return py_trees.composites.Selector(
            "Selector", memory=True, children=[compile_frame(c) for c in frame.children]
        )
    if isinstance(frame, f.If):
        return _conditional(frame)
    if isinstance(frame, f.Task):
        return _task(frame)
    if isinstance(frame, f.Statement):
        return Subtree(f.Task(frame.name, "be", None, frame.args, text=frame.text))
    if isinstance(frame, f.When):
        return Trigger(frame.condition, frame.body, frame.persistent)
    if isinstance(frame, f.While):
        return Loop(compile_frame(frame.body), "while", condition=frame.condition)
    if isinstance(frame, f.Until):
        return Loop(compile_frame(frame.body), "until", condition=frame.condition)
    if isinstance(frame, f.Repeat):
        return Loop(compile_frame(frame.body), "repeat", times=frame.times)
    if isinstance(frame, f.ForDuration):
        return ForDuration(compile_frame(frame.body), frame.seconds)
    if isinstance(frame, f.Assertion):
        # said as a fact, the robot believes it; as a goal ("make sure C"), it checks it
        return Tell(frame) if frame.told else Check(frame)
    if isinstance(frame, f.Not) and isinstance(frame.child, f.Task):
        return Prohibit(frame.child)
    raise Unparseable(f"I understood that, but it is not something I can do: {frame.type}.")


def is_program(frame: f.Frame) -> bool:
    """Whether a frame compiles to a tree (dialogue words, questions and bare objects do not)."""
    return not isinstance(
        frame,
        (
            f.ObjectFrame,
            f.Anaphora,
            f.Affirmative,
            f.Negative,
            f.Terminal,
            f.Question,
            f.Forget,
            f.Cancel,
            f.Courtesy,
            f.SetFrame,
            f.Agent,
            f.Speaker,
        ),
    )


def _sequence(children: list[Behaviour]) -> Behaviour:
    flat: list[Behaviour] = []
    for child in children:
        if type(child) is py_trees.composites.Sequence:
            for grandchild in child.children:
                grandchild.parent = None  # adopted by the flattened sequence
            flat.extend(child.children)
            child.children.clear()
        else:
            flat.append(child)
    if len(flat) == 1:
        return flat[0]
    return py_trees.composites.Sequence("Sequence", memory=True, children=flat)


def _conditional(frame: f.If) -> Behaviour:
    then = compile_frame(frame.then)
    if frame.else_ is None:
        guard = py_trees.decorators.Inverter("Inverter", child=Check(frame.condition))
        return py_trees.composites.Selector("Selector", memory=True, children=[guard, then])
    branch = py_trees.composites.Sequence(
        "Sequence", memory=True, children=[Check(frame.condition), then]
    )
    return py_trees.composites.Selector(
        "Selector", memory=True, children=[branch, compile_frame(frame.else_)]
    )


def _task(task: f.Task) -> Behaviour:
    if task.negated:
        return Prohibit(f.Task(task.name, task.verb, task.particle, task.args, text=task.text))
    for index, arg in enumerate(task.args):
        if isinstance(arg, f.Anaphora) and isinstance(arg.resolved, f.SetFrame):
            arg = arg.resolved  # "put them in the sink": them = the cups, plates and mugs
        if isinstance(arg, f.SetFrame):
            calls = []
            for item in arg.items:
                args = list(task.args)
                args[index] = item
                calls.append(
                    _task(
                        f.Task(
                            task.name,
                            task.verb,
                            task.particle,
                            tuple(args),
                            text=task.text,
                            adverbs=task.adverbs,
                        )
                    )
                )
            if arg.connective == "or":
                return py_trees.composites.Selector("Selector", memory=True, children=calls)
            return _sequence(calls)
    return Subtree(task)
