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
while / until / n×   ``Loop`` (one loop: "keep A-ing until C" is ``Until``)
for 30 minutes       ``ForDuration``
statement            ``Subtree`` of the statement's method ("is")
told assertion       ``Tell``
test assertion       ``Check`` ("check whether the tv is on")
goal assertion       ``MakeTrue`` ("make sure the tv is on": checked, else planned true)
===================  =============================================================

Compiling is pure: nothing here touches a robot; nodes bind to one at ``setup``.
"""

from __future__ import annotations

import py_trees

from lingua_bt import frames as f
from lingua_bt.errors import Unparseable
from lingua_bt.trees.conditions import Check, check_condition
from lingua_bt.trees.control import Prohibit, Tell, Trigger
from lingua_bt.trees.loops import ForDuration, Loop
from lingua_bt.trees.make_true import MakeTrue
from lingua_bt.trees.subtree import Subtree

Behaviour = py_trees.behaviour.Behaviour


def compile_frame(frame: f.Frame) -> Behaviour:
    """The behaviour tree of one program frame."""
    match frame:
        case f.Sequence(children=children):
            return _sequence([compile_frame(c) for c in children])
        case f.Selector(children=children):
            return py_trees.composites.Selector(
                "Selector", memory=True, children=[compile_frame(c) for c in children]
            )
        case f.If():
            return _conditional(frame)
        case f.Task():
            return _task(frame)
        case f.Statement(name=name, args=args, text=text):
            return Subtree(f.Task(name, "be", None, args, text=text))
        case f.When(condition=condition, body=body, persistent=persistent):
            check_condition(condition)
            return Trigger(condition, body, persistent)
        case f.While(condition=condition, body=body):
            check_condition(condition)
            return Loop(compile_frame(body), "while", condition=condition, body=body)
        case f.Until(condition=condition, body=body):
            check_condition(condition)
            return Loop(compile_frame(_one_loop(body)), "until", condition=condition)
        case f.Repeat(times=None, body=f.Until() | f.While() | f.ForDuration() as bounded):
            return compile_frame(bounded)  # "keep A-ing until C": the until loop is the loop
        case f.Repeat(times=times, body=body):
            return Loop(compile_frame(body), "repeat", times=times)
        case f.ForDuration(seconds=seconds, body=body):
            return ForDuration(compile_frame(_one_loop(body)), seconds)
        case f.Assertion(told=True):
            return Tell(frame)  # said as a fact, the robot believes it
        case f.Assertion(goal=True):
            return MakeTrue(frame)  # "make sure C": checked, made true when it is not
        case f.Assertion():
            return Check(frame)  # "check whether C"
        case f.Not(child=f.Task() as task):
            return Prohibit(task)
        case _:  # dialogue words, bare objects, questions: nothing to run
            raise Unparseable(f"I understood that, but it is not something I can do: {frame.type}.")


def _one_loop(body: f.Frame) -> f.Frame:
    """The body of an until or duration loop without an endless loop of its own: "keep driving
    to the kitchen until the bell rings" and "continue ringing for a minute" are one loop."""
    match body:
        case f.Repeat(times=None, body=inner):
            return inner
        case _:
            return body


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
            f.Correction,
            f.Permit,
            f.Redo,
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
    check_condition(frame.condition)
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
