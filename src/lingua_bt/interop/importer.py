"""Import: a BehaviorTree.CPP v4 file (one drawn in Groot2, or one lingua wrote) becomes methods.

Every ``<BehaviorTree>`` but ``Main`` is a method: its parameters are the ports of its
``<SubTree>`` entry in the ``TreeNodesModel`` (or, without one, the ``{entries}`` it reads), its
root is read back through the patterns the exporter writes (``export``): effects, preconditions,
the primitive leaf or the body. The whole file is checked before anything is returned: the XML, the
format, every node against the registry (``model``: known tag, number of children, ports), every
name against the notation (``names``), every call against its callee's parameters, calls that go
round in a circle, and each method as a method file is checked (``Method.from_dict``, compiling its
body). The first problem is raised with its line; nothing is saved unless the whole file is good.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass, field, replace

from lingua_bt import frames as f
from lingua_bt.errors import LinguaError
from lingua_bt.interop import model
from lingua_bt.interop.checks import FileChecker, ImportProblem, parse_xml
from lingua_bt.interop.names import (
    NotationError,
    param_of,
    parse_arg,
    parse_atoms,
    parse_condition,
    parse_seconds,
    parse_task,
    parse_wait,
    pointer,
    port_of,
)
from lingua_bt.memory.method import Condition, Method, Parameter
from lingua_bt.memory.registry import MethodRegistry
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.control import condition_object

__all__ = ["ImportProblem", "Imported", "Importer", "import_file"]


@dataclass
class Imported:
    methods: list[Method] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)  # trees left out, and why


# --- the importer -------------------------------------------------------------------------------
@dataclass
class _Tree:
    id: str
    element: ET.Element
    params: tuple[Parameter, ...]
    meta: dict[str, str]


class Importer(FileChecker):
    """Reads one file against the methods already known (the domain's primitives, the store)."""

    def __init__(self, known: MethodRegistry, source: str = "the file") -> None:
        super().__init__(known, source)
        self.trees: dict[str, _Tree] = {}

    def read(self, text: str) -> Imported:
        root, self.lines = parse_xml(text, self.source)
        if root.tag != "root":
            raise self.problem(root, f"the top element is <{root.tag}>, not a BT.CPP <root>.")
        if root.get("BTCPP_format") != model.FORMAT:
            raise self.problem(
                root,
                f'this is not a BehaviorTree.CPP v4 file (BTCPP_format="{root.get("BTCPP_format")}"'
                '; I read BTCPP_format="4").',
            )
        ports, meta = self.model_entries(root)
        for element in root.findall("BehaviorTree"):
            tree_id = element.get("ID")
            if not tree_id:
                raise self.problem(element, "a <BehaviorTree> without an ID.")
            if tree_id in self.trees:
                raise self.problem(element, f"two trees are called {tree_id}.")
            if len(element) != 1:
                raise self.problem(element, f"the tree {tree_id} must have exactly one root node.")
            params = ports.get(tree_id) or self.inferred_params(element)
            self.trees[tree_id] = _Tree(tree_id, element, params, meta.get(tree_id, {}))
        for tree in self.trees.values():
            for node in tree.element.iter():
                self.check_node(node)
        self.refuse_cycles({t.id: t.element for t in self.trees.values()})
        out = Imported()
        for tree in self.trees.values():
            if tree.id == model.MAIN:
                out.notes.append(f"{model.MAIN} is an instruction, not a method: left out.")
                continue
            method = self.method(tree)
            if method.primitive is not None:
                out.notes.append(f"{tree.id}: the robot's own action, not stored.")
                continue
            self.refuse_shadowing(method, tree)
            out.methods.append(self.validated(method, tree))
        if not out.methods and not out.notes:
            raise self.problem(root, "there is no <BehaviorTree> in it.")
        return out

    # --- the model and the parameters ---------------------------------------------------
    def model_entries(
        self, root: ET.Element
    ) -> tuple[dict[str, tuple[Parameter, ...]], dict[str, dict[str, str]]]:
        ports: dict[str, tuple[Parameter, ...]] = {}
        meta: dict[str, dict[str, str]] = {}
        for entry in root.iterfind("TreeNodesModel/SubTree"):
            tree_id = entry.get("ID", "")
            params = []
            for port in entry:
                if port.tag == "input_port" and port.get("name") == model.REDO.name:
                    continue  # not a parameter: the effects skip's switch
                if port.tag in ("output_port", "inout_port"):
                    raise self.problem(port, f"{tree_id}: lingua methods only take input ports.")
                if port.tag == "input_port":
                    if not port.get("name"):
                        raise self.problem(port, f"{tree_id}: a port without a name.")
                    name = param_of(port.get("name", ""))
                    params.append(Parameter(name, port.get("type") or "thing"))
            ports[tree_id] = tuple(params)
            meta[tree_id] = {
                k: v for m in entry.iterfind("MetadataFields/Metadata") for k, v in m.items()
            }
        return ports, meta

    def inferred_params(self, tree: ET.Element) -> tuple[Parameter, ...]:
        """Without a model entry: the entries the tree reads, in order (triggers' own aside)."""
        own = {parse_wait(n.get("name", ""))[1] for n in tree.iter("WaitFor") if _readable_wait(n)}
        found: list[str] = []
        for node in tree.iter():
            values = [v for k, v in node.items() if k not in ("ID",)]
            for value in values:
                for key in _pointers(value):
                    if key not in own and key not in found:
                        found.append(key)
        return tuple(Parameter(param_of(k)) for k in found)

    # --- a tree to a method ------------------------------------------------------------------
    def method(self, tree: _Tree) -> Method:
        scope = _Scope(tree, {p.name for p in tree.params})
        node = tree.element[0]
        effects: tuple[Condition, ...] = ()
        preconditions: tuple[Condition, ...] = ()
        if (
            node.tag in ("Fallback", "ReactiveFallback")
            and len(node) == 2
            and node[0].tag == "Effects"
        ):
            effects = self.atoms(node[0], scope)
            node = node[1]
        steps = [node]
        if node.tag == "Sequence" and len(node) and node[0].tag == "Preconditions":
            preconditions = self.atoms(node[0], scope)
            steps = list(node)[1:]
        label = tree.id.partition(".")[0]
        common = {
            "label": label,
            "params": tree.params,
            "preconditions": preconditions,
            "effects": effects,
            "doc": tree.meta.get("description", ""),
            "learned": tree.meta.get("learned") == "true",
            "words": tree.meta.get("words", ""),
        }
        if len(steps) == 1 and steps[0].tag in self.leaves:
            return Method(primitive=self.primitive(steps[0], tree), **common)  # type: ignore[arg-type]
        if not steps:
            raise self.problem(node, f"the method {tree.id} has preconditions but no steps.")
        frames = tuple(self.frame(s, scope) for s in steps)
        body = frames[0] if len(frames) == 1 else f.Sequence(frames)
        return Method(body=body, **common)  # type: ignore[arg-type]

    def primitive(self, leaf: ET.Element, tree: _Tree) -> str:
        known = self.leaves[leaf.tag]
        assert known.primitive is not None
        if tuple(p.name for p in tree.params) != tuple(p.name for p in known.params):
            names = ", ".join(p.name for p in known.params) or "none"
            raise self.problem(
                leaf,
                f"the robot's action {known.primitive} takes {names}, not what {tree.id} declares.",
            )
        return known.primitive

    def atoms(self, node: ET.Element, scope: _Scope) -> tuple[Condition, ...]:
        try:
            atoms = parse_atoms(node.get("name", ""))
        except NotationError as err:
            raise self.problem(node, f"<{node.tag}> name: {err}.") from None
        for atom in atoms:
            for term in atom.terms:
                if term.startswith("?") and term[1:] not in scope.params:
                    raise self.problem(
                        node,
                        f"<{node.tag}> reads {{{term[1:]}}}: not a parameter of {scope.tree.id}.",
                    )
        return atoms

    def refuse_shadowing(self, method: Method, tree: _Tree) -> None:
        types = [p.type for p in method.params]
        for known in self.known.overloads(method.label):
            if known.primitive is not None and [p.type for p in known.params] == types:
                raise self.problem(
                    tree.element, f"{tree.id} would replace the robot's own action {known.label}."
                )

    def validated(self, method: Method, tree: _Tree) -> Method:
        """What a method file would say about it, and whether it compiles."""
        try:
            method = Method.from_dict(method.to_dict())
            if method.body is not None:
                compile_frame(method.body)
        except (KeyError, TypeError, ValueError) as err:
            raise self.problem(tree.element, f"the method {tree.id} is broken: {err}") from None
        except LinguaError as err:
            raise self.problem(tree.element, f"the method {tree.id}: {err.message}") from None
        return method

    # --- nodes to frames -----------------------------------------------------------------------
    def frame(self, node: ET.Element, scope: _Scope) -> f.Frame:
        reader = getattr(self, "read_" + node.tag, None)
        if reader is None:
            raise self.problem(node, f"<{node.tag}> can't stand here in a lingua method.")
        return reader(node, scope)  # type: ignore[no-any-return]

    def children(self, node: ET.Element, scope: _Scope) -> tuple[f.Frame, ...]:
        return tuple(self.frame(c, scope) for c in node)

    def read_Sequence(self, node: ET.Element, scope: _Scope) -> f.Frame:
        if len(node) == 2 and node[0].tag == "WaitFor":  # a one-shot trigger
            return self.trigger(node[0], node[1], scope, persistent=False)
        parts = self.children(node, scope)
        return parts[0] if len(parts) == 1 else f.Sequence(parts)

    def read_ReactiveFallback(self, node: ET.Element, scope: _Scope) -> f.Frame:
        """``ReactiveFallback(Check C, Repeat(-1, Sequence(A, NextTick)))``: A until the event C,
        watched on every tick."""
        kids = list(node)
        if not (
            len(kids) == 2
            and _is(kids[0], "Check")
            and _is(kids[1], "Repeat", 1)
            and kids[1].get("num_cycles") == "-1"
            and _runs(kids[1])
        ):
            raise self.problem(node, "<ReactiveFallback> stands only for 'A until an event'.")
        condition = self.condition(kids[0], scope)
        match condition:
            case f.Assertion(negated=False, event=False, property={"preposition": "at"}):
                # a place watched on every tick is an arrival ("until you reach the hallway")
                condition = replace(condition, event=True)
        return f.Until(condition, self.steps(_runs(kids[1]), scope.looping()))

    def read_Fallback(self, node: ET.Element, scope: _Scope) -> f.Frame:
        kids = list(node)
        if len(kids) == 2 and kids[0].tag == "Inverter" and _is(kids[0][0], "Check"):
            return f.If(self.condition(kids[0][0], scope), self.frame(kids[1], scope))
        if len(kids) == 2 and _is(kids[0], "Sequence", 2) and _is(kids[0][0], "Check"):
            then = self.frame(kids[0][1], scope)
            return f.If(self.condition(kids[0][0], scope), then, self.frame(kids[1], scope))
        loop = self.loop(kids, scope)
        if loop is not None:
            return loop
        return f.Selector(self.children(node, scope))

    def loop(self, kids: list[ET.Element], scope: _Scope) -> f.Frame | None:
        """``Fallback(Repeat(-1, Sequence(guard, body, NextTick)), after)``: while / until."""
        if not (len(kids) == 2 and _is(kids[0], "Repeat", 1) and kids[0].get("num_cycles") == "-1"):
            return None
        parts = _runs(kids[0])
        if len(parts) < 2:
            return None
        guard, after = parts[0], kids[1]
        if _is(guard, "Check") and _is(after, "Inverter", 1) and _is(after[0], "Check"):
            kind: type[f.While] | type[f.Until] = f.While
        elif _is(guard, "Inverter", 1) and _is(guard[0], "Check") and _is(after, "Check"):
            kind, guard = f.Until, guard[0]
        else:
            return None
        condition = self.condition(guard, scope)
        if self.condition(after if kind is f.Until else after[0], scope) != condition:
            raise self.problem(after, "a while/until loop must test the same condition twice.")
        return kind(condition, self.steps(parts[1:], scope.looping()))

    def steps(self, nodes: list[ET.Element], scope: _Scope) -> f.Frame:
        frames = tuple(self.frame(n, scope) for n in nodes)
        return frames[0] if len(frames) == 1 else f.Sequence(frames)

    def read_Repeat(self, node: ET.Element, scope: _Scope) -> f.Frame:
        times = self.integer(node, "num_cycles")
        parts = _runs(node)
        if (
            times == -1
            and len(parts) == 2
            and parts[0].tag == "WaitFor"
            and _is(parts[1], "Fallback", 2)
            and parts[1][1].tag == "GiveUp"
        ):
            return self.trigger(parts[0], parts[1][0], scope, persistent=True, give_up=parts[1][1])
        if times == 0 or times < -1:
            raise self.problem(node, "num_cycles must be a number of runs, or -1 for ever.")
        if not parts:
            raise self.problem(node, "a <Repeat> with nothing to repeat.")
        return f.Repeat(None if times == -1 else times, self.steps(parts, scope.looping()))

    def read_Parallel(self, node: ET.Element, scope: _Scope) -> f.Frame:
        kids = list(node)
        if (
            len(kids) == 2
            and kids[0].tag == "Deadline"
            and _is(kids[1], "Repeat", 1)
            and kids[1].get("num_cycles") == "-1"
            and self.integer(node, "success_count") == 1
            and self.integer(node, "failure_count") == 1
        ):
            try:
                seconds = parse_seconds(kids[0].get("name", ""))
            except NotationError as err:
                raise self.problem(kids[0], f"<Deadline> name: {err}.") from None
            return f.ForDuration(seconds, self.steps(_runs(kids[1]), scope.looping()))
        raise self.problem(
            node,
            "lingua reads <Parallel> only as 'for a while': Parallel(1, 1): Deadline, Repeat(-1).",
        )

    def read_Inverter(self, node: ET.Element, scope: _Scope) -> f.Frame:
        if _is(node[0], "Check"):
            inner = self.condition(node[0], scope)
            if isinstance(inner, (f.Assertion, f.Task)):
                return replace(inner, negated=not inner.negated)
        raise self.problem(
            node, "lingua reads <Inverter> only around a <Check> (the guard of an 'if')."
        )

    def read_Check(self, node: ET.Element, scope: _Scope) -> f.Frame:
        return self.condition(node, scope)

    def read_Tell(self, node: ET.Element, scope: _Scope) -> f.Frame:
        told = self.condition(node, scope, told=True)
        if not isinstance(told, f.Assertion):
            raise self.problem(node, "<Tell> tells a fact: Assert(subject, property).")
        return told

    def read_Prohibit(self, node: ET.Element, scope: _Scope) -> f.Frame:
        return f.Not(self.task(node, scope))

    def read_SubTree(self, node: ET.Element, scope: _Scope) -> f.Frame:
        callee_id = node.get("ID", "")
        params = self.callee_params(node, callee_id)
        ignored = ("ID", "name", model.REDO.name, *model.IGNORED)
        given = {k: v for k, v in node.items() if k not in ignored}
        for param in params:
            if param not in given:
                raise self.problem(
                    node, f"the call of {callee_id} leaves out its parameter {param!r}."
                )
        for key in given:
            if key not in params:
                raise self.problem(node, f"{callee_id} has no parameter {key!r}.")
        args = tuple(self.arg(node, given[p], scope) for p in params)
        label = callee_id.partition(".")[0]
        redo = node.get(model.REDO.name, "false")
        if redo not in ("true", "false"):
            raise self.problem(node, f'redo is "true" or "false", not {redo!r}.')
        again = ("again",) if redo == "true" and not scope.in_loop else ()  # a loop redoes anyway
        return f.Task(label, label.partition("_")[0], None, args, adverbs=again)

    def read_UnknownTask(self, node: ET.Element, scope: _Scope) -> f.Frame:
        task = self.task(node, scope)
        raise self.problem(node, f"the file calls {task.name}, which no method does.")

    # --- pieces -------------------------------------------------------------------------------
    def callee_params(self, node: ET.Element, callee_id: str) -> list[str]:
        if callee_id in self.trees:
            return [port_of(p.name) for p in self.trees[callee_id].params]
        label = callee_id.partition(".")[0]
        overloads = self.known.overloads(label)
        if not overloads:
            raise self.problem(
                node,
                f"the call of {callee_id!r}: no tree in the file, no method I know.",
            )
        return [port_of(p.name) for p in overloads[0].params]

    def trigger(
        self,
        wait: ET.Element,
        body: ET.Element,
        scope: _Scope,
        persistent: bool,
        give_up: ET.Element | None = None,
    ) -> f.Frame:
        try:
            condition, key = parse_wait(wait.get("name", ""))
        except NotationError as err:
            raise self.problem(wait, f"<WaitFor> name: {err}.") from None
        if give_up is not None and pointer(give_up.get("name", "")) != key:
            raise self.problem(give_up, f"<GiveUp> must name the trigger's own {{{key}}}.")
        condition = self.bound(condition, wait, scope)
        inner = _Scope(
            scope.tree,
            scope.params,
            {**scope.referents, key: self.referent(condition, wait, scope)},
        )
        return f.When(condition, self.frame(body, inner), persistent)

    def referent(self, condition: f.Frame, wait: ET.Element, scope: _Scope) -> f.Frame:
        """What a trigger's ``{key}`` reads as in its body, so that lingua binds it to this
        trigger's referent (``trees.control.compile_bound``): "it" for the outermost trigger;
        inside another trigger "it" is bound by the outer one as it fires, so a nested trigger's
        referent is what its condition is about (bound to the referent when it fires)."""
        if not scope.referents:
            return f.Anaphora("it")
        about = condition_object(condition)
        if about is None:
            raise self.problem(
                wait, "a trigger inside a trigger must wait for a condition about one thing."
            )
        return about

    def condition(self, node: ET.Element, scope: _Scope, told: bool = False) -> f.Frame:
        try:
            frame = parse_condition(node.get("name", ""), told)
        except NotationError as err:
            raise self.problem(node, f"<{node.tag}> name: {err}.") from None
        return self.bound(frame, node, scope)

    def task(self, node: ET.Element, scope: _Scope) -> f.Task:
        try:
            task = parse_task(node.get("name", ""))
        except NotationError as err:
            raise self.problem(node, f"<{node.tag}> name: {err}.") from None
        bound = self.bound(task, node, scope)
        assert isinstance(bound, f.Task)
        return bound

    def arg(self, node: ET.Element, value: str, scope: _Scope) -> f.Frame:
        return self.bound(parse_arg(value), node, scope)

    def bound(self, frame: f.Frame, node: ET.Element, scope: _Scope) -> f.Frame:
        """``{x}`` read as the parameter x, or as the pronoun of the trigger that writes it."""

        def bind(part: f.Frame) -> f.Frame:
            if not isinstance(part, f.Param):
                return part
            if part.name in scope.referents:
                return scope.referents[part.name]
            if part.name in scope.params:
                return part
            raise self.problem(node, f"{{{part.name}}} is not a parameter of {scope.tree.id}.")

        return f.map_frames(frame, bind)

    def integer(self, node: ET.Element, port: str) -> int:
        try:
            return int(node.get(port, ""))
        except ValueError:
            raise self.problem(node, f"<{node.tag}> {port} must be a whole number.") from None


@dataclass
class _Scope:
    tree: _Tree
    params: set[str]
    referents: dict[str, f.Frame] = field(default_factory=dict)  # trigger keys → their frames
    in_loop: bool = False  # in a loop's body, whose calls always do their work (``Subtree.redo``)

    def looping(self) -> _Scope:
        return replace(self, in_loop=True)


def _is(node: ET.Element, tag: str, children: int | None = None) -> bool:
    return node.tag == tag and (children is None or len(node) == children)


def _runs(repeat: ET.Element) -> list[ET.Element]:
    """What a Repeat repeats, without the NextTick that ends each run (optional in a drawn file)."""
    inner = repeat[0]
    if inner.tag != "Sequence" or "name" in inner.attrib:
        return [inner]
    kids = list(inner)
    return kids[:-1] if kids and kids[-1].tag == "NextTick" else kids


def _pointers(value: str) -> Iterator[str]:
    start = 0
    while (i := value.find("{", start)) >= 0:
        j = value.find("}", i)
        if j < 0:
            return
        key = pointer(value[i : j + 1])
        if key is not None:
            yield key
        start = j + 1


def _readable_wait(node: ET.Element) -> bool:
    try:
        parse_wait(node.get("name", ""))
    except NotationError:
        return False
    return True


def import_file(text: str, known: MethodRegistry, source: str = "the file") -> Imported:
    """The methods of a BT.CPP v4 file, checked (``ImportProblem`` on the first problem)."""
    return Importer(known, source).read(text)
