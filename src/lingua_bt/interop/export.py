"""Export: methods, instructions and the running tree as a BehaviorTree.CPP v4 file.

Every method is one ``<BehaviorTree>`` whose root is what a ``Subtree`` expands to::

    Fallback                              decided once, when the call starts (docs/semantics.md)
      Effects "in({x}, {y})"              skip the work when its effects already hold, unless
                                          the call says redo="true" (a loop's body, "again")
      Sequence
        Preconditions "empty(gripper)"    check, and plan when unmet
        ...body...                        the compiled body, or the primitive's leaf

and every call of a task is a ``<SubTree ID="label" param="value"/>`` whose ports are the callee's
parameters: ``{x}`` passes the caller's own parameter, any other value is a description the leaves
ground when they start. The tree of an instruction is ``Main``; every method it calls, directly or
not, comes with it, and a ``TreeNodesModel`` declares every node so Groot2 opens the file.

Nodes are exported from the compiled py_trees tree, one function per node class (``node``): the
mapping and its fine print are in ``docs/interop.md``. A Subtree or a Trigger is exported as what
it calls, never as its run-time expansion, so the file is the program, not a snapshot of its state.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import singledispatchmethod

import py_trees

from lingua_bt import frames as f
from lingua_bt.errors import LinguaError
from lingua_bt.interop import model
from lingua_bt.interop.names import (
    format_arg,
    format_atoms,
    format_condition,
    format_task,
    format_wait,
    port_of,
)
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.conditions import SENSING_VERBS, Check, evaluate, is_event
from lingua_bt.trees.control import Prohibit, Tell, Trigger, compile_bound
from lingua_bt.trees.loops import ForDuration, Loop
from lingua_bt.trees.make_true import MakeTrue
from lingua_bt.trees.naming import task_words
from lingua_bt.trees.root import LinguaRoot
from lingua_bt.trees.subtree import Subtree
from lingua_bt.world.kb import KnowledgeBase

Behaviour = py_trees.behaviour.Behaviour


WAITING = "waiting"  # the name of a trigger's NextTick


class ExportError(LinguaError):
    """Something that has no BehaviorTree.CPP form (a recursive method, an unknown task)."""

    kind = "Export"


@dataclass
class _Scope:
    params: dict[str, Parameter] = field(default_factory=dict)
    triggers: int = 0  # triggers around this point: each writes its referent to its own key


class Exporter:
    """Collects BehaviorTrees (methods and an instruction) into one BT.CPP v4 document.

    ``strict``: a task with no method is an error (the CLI); otherwise it becomes an
    ``UnknownTask`` leaf that fails when ticked (the viewer's download of a running lesson).
    """

    def __init__(self, methods: MethodRegistry, kb: KnowledgeBase, strict: bool = True) -> None:
        self.methods, self.kb, self.strict = methods, kb, strict
        self.trees: dict[str, ET.Element] = {}
        self.exported: dict[str, Method] = {}
        self._calling: list[str] = []  # trees being exported, to refuse recursion

    # --- what goes in --------------------------------------------------------------------
    def method(self, method: Method) -> str:
        """Add a method's tree (and those of every method it calls); returns its tree ID."""
        tree_id = self.tree_id(method)
        if tree_id in self.trees:
            return tree_id
        if tree_id in self._calling:
            cycle = " → ".join([*self._calling[self._calling.index(tree_id) :], tree_id])
            raise ExportError(
                f"{method.label} calls itself ({cycle}): BehaviorTree.CPP cannot build a tree "
                "that contains itself, so it cannot be exported."
            )
        self._calling.append(tree_id)
        try:
            root = self.method_root(method)
        finally:
            self._calling.pop()
        self.trees[tree_id] = _tree(tree_id, root)
        self.exported[tree_id] = method
        return tree_id

    def instruction(self, node: Behaviour, tree_id: str = model.MAIN) -> str:
        """Add the tree of an instruction (or of the running Lingua root) as ``tree_id``."""
        self.trees[tree_id] = _tree(tree_id, self.node(node, _Scope()))
        return tree_id

    def document(self, main: str | None = None) -> ET.Element:
        root = ET.Element("root", BTCPP_format=model.FORMAT)
        if main is not None:
            root.set("main_tree_to_execute", main)
        for tree_id in sorted(self.trees, key=lambda t: (t != main, t)):
            root.append(self.trees[tree_id])
        primitives = [m for m in self.methods if m.primitive is not None]
        trees = sorted(self.exported.items())
        root.append(model.tree_nodes_model(primitives, trees))
        return root

    def tree_id(self, method: Method) -> str:
        """The label, or label.type.type when the label has several overloads."""
        if len(self.methods.overloads(method.label)) <= 1:
            return method.label
        return ".".join([method.label, *(p.type for p in method.params)])

    # --- methods -------------------------------------------------------------------------
    def method_root(self, method: Method) -> ET.Element:
        scope = _Scope({p.name: p for p in method.params})
        if method.primitive is not None:
            body = ET.Element(model.leaf_id(method.primitive))
        else:
            assert method.body is not None
            body = self.node(compile_frame(method.body), scope)
        work = body
        if method.preconditions:
            steps = list(body) if _plain(body, "Sequence") else [body]
            work = _element("Sequence", None, _atoms("Preconditions", method.preconditions), *steps)
        if model.skips_done_work(method):  # a primitive acts whenever it is called
            effects = _atoms("Effects", method.effects)
            effects.set("_failureIf", model.REDO_SCRIPT)  # a call that repeats the work
            return _element("Fallback", None, effects, work)
        return work

    def call(self, task: f.Task, scope: _Scope, redo: bool = False) -> ET.Element:
        """``<SubTree ID="put_in" x="{x}" y="the bin"/>``, bound to the overload that fits;
        ``redo="true"`` when the call does its work although its effects hold."""
        label = self.methods.resolve(task.name, len(task.args))
        if label is None:
            if self.strict:
                raise ExportError(
                    f"I don't know how to {task_words(task)} yet, so I can't export it: "
                    "teach me first."
                )
            return ET.Element("UnknownTask", name=format_task(task))
        method = self.overload(label, task.args, scope)
        element = ET.Element("SubTree", ID=self.method(method))
        for param, arg in zip(method.params, task.args, strict=True):
            element.set(port_of(param.name), format_arg(arg))
        if redo and model.skips_done_work(method):
            element.set(model.REDO.name, "true")
        return element

    def overload(self, label: str, args: tuple[f.Frame, ...], scope: _Scope) -> Method:
        overloads = [m for m in self.methods.overloads(label) if len(m.params) == len(args)]
        types: list[str | None] = []
        for arg in args:
            if isinstance(arg, f.Param) and arg.name in scope.params:
                types.append(scope.params[arg.name].type)
            elif isinstance(arg, f.Ref) and len(arg.ids) == 1 and arg.ids[0] in self.kb:
                types.append(self.kb[arg.ids[0]].type)
            else:
                types.append(None)  # a description: its type is only known when it is grounded
        chosen = self.methods.lookup(label, types, self.kb.types)
        return chosen or overloads[0]

    # --- nodes ---------------------------------------------------------------------------
    @singledispatchmethod
    def node(self, node: Behaviour, scope: _Scope) -> ET.Element:
        raise ExportError(f"A {type(node).__name__} node has no BehaviorTree.CPP form.")

    @node.register
    def _(self, node: py_trees.composites.Sequence, scope: _Scope) -> ET.Element:
        tag = "Sequence" if node.memory else "ReactiveSequence"
        return _element(tag, None, *(self.node(c, scope) for c in node.children))

    @node.register
    def _(self, node: py_trees.composites.Selector, scope: _Scope) -> ET.Element:
        tag = "Fallback" if node.memory else "ReactiveFallback"
        return _element(tag, None, *(self.node(c, scope) for c in node.children))

    @node.register
    def _(self, node: py_trees.decorators.Inverter, scope: _Scope) -> ET.Element:
        return _element("Inverter", None, self.node(node.decorated, scope))

    @node.register
    def _(self, node: Check, scope: _Scope) -> ET.Element:
        return _check(node.condition)

    @node.register
    def _(self, node: MakeTrue, scope: _Scope) -> ET.Element:
        # "make sure C": the exported tree checks C (a BehaviorTree.CPP engine has no planner)
        return _check(node.assertion)

    @node.register
    def _(self, node: Subtree, scope: _Scope) -> ET.Element:
        return self.call(node.task, scope, node.redo)

    @node.register
    def _(self, node: Trigger, scope: _Scope) -> ET.Element:
        key = "it" if scope.triggers == 0 else f"it_{scope.triggers + 1}"
        inner = _Scope(scope.params, scope.triggers + 1)
        body = self.node(compile_bound(node.body, node.condition, "{" + key + "}"), inner)
        wait = ET.Element("WaitFor", name=format_wait(node.condition, key))
        if not node.persistent:
            return _element("Sequence", "When", wait, body)
        recover = _element("Fallback", None, body, ET.Element("GiveUp", name="{" + key + "}"))
        return _runs(-1, "Whenever", wait, recover, pause=WAITING)

    @node.register
    def _(self, node: Loop, scope: _Scope) -> ET.Element:
        body = self.node(node.decorated, scope)
        if node.kind == "repeat":
            return _runs(node.times if node.times is not None else -1, None, body)
        assert node.condition is not None
        if node.kind == "until" and self.only_events(node.condition):
            # watched on every tick, ending the loop (halting a run under way) when it happens
            return _element(
                "ReactiveFallback", "Until", _check(node.condition), _runs(-1, None, body)
            )
        check = _check(node.condition)
        guard, after = (
            (check, _element("Inverter", None, _check(node.condition)))
            if node.kind == "while"
            else (_element("Inverter", None, check), _check(node.condition))
        )
        return _element("Fallback", node.kind.capitalize(), _runs(-1, None, guard, body), after)

    def only_events(self, condition: f.Frame) -> bool:
        """Is the condition one event the world can report ("you reach the hallway", "a block
        appears"), nothing else? Its ``until`` is reactive, as lingua's."""
        match condition:
            case f.Task(verb=verb, negated=False) if verb not in SENSING_VERBS:
                pass
            case f.Assertion(negated=False) if is_event(condition, self.kb):
                pass
            case f.Assertion(negated=False, event=True, property={"preposition": "at"}):
                pass  # an arrival ("until you reach the hallway"): lingua halts the run too
            case _:
                return False
        return evaluate(condition, self.kb, self.kb.events.cursor).testable

    @node.register
    def _(self, node: ForDuration, scope: _Scope) -> ET.Element:
        both = ET.Element("Parallel", name="ForDuration", success_count="1", failure_count="1")
        both.append(ET.Element("Deadline", name=f"{node.seconds:g}"))
        both.append(_runs(-1, None, self.node(node.decorated, scope)))
        return both

    @node.register
    def _(self, node: Prohibit, scope: _Scope) -> ET.Element:
        return ET.Element("Prohibit", name=format_task(node.task))

    @node.register
    def _(self, node: Tell, scope: _Scope) -> ET.Element:
        return ET.Element("Tell", name=format_condition(node.assertion))

    @node.register
    def _(self, node: LinguaRoot, scope: _Scope) -> ET.Element:
        # BT.CPP has no job queue: the jobs run in the order the root would finish them (newest
        # first), a failed one does not stop the others, and waiting triggers come last.
        jobs = sorted(node.children, key=lambda j: isinstance(j, Trigger))
        if not jobs:
            return ET.Element("AlwaysSuccess", name="Lingua")
        wrapped = [_element("ForceSuccess", None, self.node(j, scope)) for j in jobs]
        return _element("Sequence", "Lingua", *wrapped)


# --- elements ----------------------------------------------------------------------------------
def _element(tag: str, name: str | None, *children: ET.Element) -> ET.Element:
    element = ET.Element(tag)
    if name is not None:
        element.set("name", name)
    element.extend(children)
    return element


def _tree(tree_id: str, root: ET.Element) -> ET.Element:
    tree = ET.Element("BehaviorTree", ID=tree_id)
    tree.append(root)
    return tree


def _plain(element: ET.Element, tag: str) -> bool:
    return element.tag == tag and "name" not in element.attrib


def _atoms(tag: str, atoms: Iterable[object]) -> ET.Element:
    return ET.Element(tag, name=format_atoms(list(atoms)))  # type: ignore[arg-type]


def _check(condition: f.Frame) -> ET.Element:
    return ET.Element("Check", name=format_condition(condition))


def _runs(times: int, name: str | None, *steps: ET.Element, pause: str = "") -> ET.Element:
    """``Repeat(times, Sequence(steps..., NextTick))``: one run ends per tick at most, as in
    lingua's loops (BT.CPP's Repeat would start the next run in the same tick). A trigger's
    pause is ``waiting``: between firings a trigger is idle (``LinguaRoot.idle``)."""
    element = ET.Element("Repeat")
    if name is not None:
        element.set("name", name)
    element.set("num_cycles", str(times))
    next_tick = ET.Element("NextTick", name=pause) if pause else ET.Element("NextTick")
    element.append(_element("Sequence", None, *steps, next_tick))
    return element


def to_text(document: ET.Element) -> str:
    """The file: indented, with the XML declaration, ending in a newline."""
    ET.indent(document, space="  ")
    body = ET.tostring(document, encoding="unicode")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + body + "\n"


def export_methods(
    methods: MethodRegistry, kb: KnowledgeBase, chosen: Iterable[Method] | None = None
) -> str:
    """A file with the given methods (default: every method known) and all they call."""
    exporter = Exporter(methods, kb)
    for method in chosen if chosen is not None else methods:
        exporter.method(method)
    return to_text(exporter.document())


def export_tree(
    node: Behaviour, methods: MethodRegistry, kb: KnowledgeBase, strict: bool = True
) -> str:
    """A file whose ``Main`` tree is ``node`` (an instruction, or the Lingua root)."""
    exporter = Exporter(methods, kb, strict)
    main = exporter.instruction(node)
    return to_text(exporter.document(main))
