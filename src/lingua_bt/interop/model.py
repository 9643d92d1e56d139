"""The one registry of BehaviorTree.CPP node types lingua reads and writes.

Each ``NodeType`` says its XML tag, its BT.CPP kind, its ports, how many children it takes and what
its instance name carries (custom nodes only: see ``names``). This one table drives the exporter,
the importer's validation, the ``TreeNodesModel`` that Groot2 needs to open a file, the real-engine
binding (``engine`` registers a Python implementation for every custom type) and the mapping table
of ``docs/interop.md`` (a test checks that every type is documented there).

Built-in types are BT.CPP's own and are not declared in the model; custom types and the domain's
primitive leaves are. A primitive ``move_to(target: thing)`` is the leaf ``MoveTo`` whose port
``target`` defaults to the blackboard entry ``{target}``: exactly what the Python leaf reads, so a
C++ implementation that declares the same port behaves the same.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass

from lingua_bt.interop.names import port_of
from lingua_bt.memory.method import Method

FORMAT = "4"  # BTCPP_format
MAIN = "Main"  # the tree of an instruction (a method label is never capitalised)


@dataclass(frozen=True)
class Port:
    name: str
    doc: str = ""
    direction: str = "input_port"
    type: str = ""
    default: str | None = None
    required: bool = True


@dataclass(frozen=True)
class NodeType:
    id: str
    kind: str  # Action | Condition | Control | Decorator | SubTree
    doc: str
    ports: tuple[Port, ...] = ()
    children: tuple[int, int | None] = (0, 0)  # at least, at most (None: any number)
    builtin: bool = False  # part of BT.CPP itself: not declared in the TreeNodesModel
    carries: str = ""  # what the instance name holds (custom nodes), see ``names``

    @property
    def port_names(self) -> set[str]:
        return {p.name for p in self.ports}


def _builtin(id: str, kind: str, doc: str, *ports: Port, children=(1, None)) -> NodeType:  # type: ignore[no-untyped-def]
    return NodeType(id, kind, doc, ports, children, builtin=True)


def _custom(id: str, kind: str, carries: str, doc: str) -> NodeType:
    return NodeType(id, kind, doc, carries=carries)


NODE_TYPES: dict[str, NodeType] = {
    t.id: t
    for t in (
        _builtin("Sequence", "Control", "py_trees Sequence(memory=True): 'A and B'"),
        _builtin("ReactiveSequence", "Control", "py_trees Sequence(memory=False)"),
        _builtin("Fallback", "Control", "py_trees Selector(memory=True): 'A or B', if"),
        _builtin("ReactiveFallback", "Control", "'A until an event', watched every tick"),
        _builtin(
            "Inverter", "Decorator", "py_trees Inverter: the guard of 'if C A'", children=(1, 1)
        ),
        _builtin("ForceSuccess", "Decorator", "a job of the Lingua root", children=(1, 1)),
        _builtin(
            "Repeat",
            "Decorator",
            "Loop 'A n times' / 'repeatedly A' (-1); the loop of triggers, while and until",
            Port("num_cycles", "how many runs (-1: for ever)"),
            children=(1, 1),
        ),
        _builtin(
            "Parallel",
            "Control",
            "ForDuration: Deadline beside the repeated body",
            Port("success_count", "children that must succeed"),
            Port("failure_count", "children that may fail"),
        ),
        _builtin("AlwaysSuccess", "Action", "an empty Lingua root", children=(0, 0)),
        NodeType(
            "SubTree",
            "SubTree",
            "Subtree: a call of a method, ports = its parameters",
            builtin=True,
        ),
        _custom("Check", "Condition", "condition", "a condition on the world ('if it is red')"),
        _custom("Effects", "Condition", "atoms", "a method's effects: the work is skipped if true"),
        _custom("Holds", "Condition", "atoms", "ground atoms that must hold (no planning)"),
        _custom(
            "Preconditions",
            "Action",
            "atoms",
            "a method's preconditions; when unmet, plans and runs the plan (Resolution, Planner)",
        ),
        _custom(
            "WaitFor",
            "Action",
            "wait",
            "a trigger's condition: RUNNING until it holds of something new, whose id it writes",
        ),
        _custom("GiveUp", "Action", "pointer", "a trigger's body failed on this referent"),
        _custom("Deadline", "Action", "seconds", "RUNNING until that many seconds have passed"),
        _custom(
            "NextTick",
            "Action",
            "",
            "RUNNING once, then SUCCESS: ends each run of a loop (lingua runs a loop once a tick)",
        ),
        _custom("Tell", "Action", "condition", "a fact told to the robot ('the block is red')"),
        _custom("Prohibit", "Action", "task", "'do not A': A is refused from now on"),
        _custom("UnknownTask", "Action", "task", "a task no method is known for yet (fails)"),
    )
}

# A call that must do its work although the callee's effects hold (lingua's ``Subtree.redo``: the
# calls of a loop's body, "again") passes redo="true"; the callee's Effects skip reads it through
# BT.CPP's own precondition script, so a C++ implementation of Effects needs nothing more.
REDO = Port(
    "redo",
    "do the work although its effects hold (a call a loop repeats, or 'again')",
    type="bool",
    default="false",
    required=False,
)
REDO_SCRIPT = "redo==true"  # the Effects node's _failureIf: FAILURE, so the Fallback does the work


def skips_done_work(method: Method) -> bool:
    """A taught method whose effects already hold is skipped when called (docs/semantics.md)."""
    return method.primitive is None and bool(method.effects)


# Attributes BT.CPP accepts on any node that lingua has no meaning for: refused by name on import
SCRIPTED = frozenset(
    [
        "_skipIf",
        "_failureIf",
        "_successIf",
        "_while",
        "_onSuccess",
        "_onFailure",
        "_onHalted",
        "_post",
        "_autoremap",
    ]
)
IGNORED = ("_fullpath", "_uid", "_description")  # what Groot2 and BT.CPP's writer add


def leaf_id(primitive: str) -> str:
    """The leaf of a domain primitive: ``move_to`` is ``MoveTo`` (``...Action`` if that is taken
    by a node type of the registry)."""
    camel = "".join(part[:1].upper() + part[1:] for part in primitive.split("_") if part)
    return camel + "Action" if camel in NODE_TYPES else camel


def primitive_leaf(method: Method) -> NodeType:
    """The node type of a primitive method's domain action."""
    assert method.primitive is not None
    ports = tuple(
        Port(
            port_of(p.name),
            p.type,
            type=p.type,
            default="{" + port_of(p.name) + "}",
            required=False,
        )
        for p in method.params
    )
    return NodeType(leaf_id(method.primitive), "Action", method.doc, ports)


def tree_nodes_model(
    primitives: Iterable[Method], trees: Iterable[tuple[str, Method]]
) -> ET.Element:
    """The ``<TreeNodesModel>``: every custom node, every primitive leaf with its ports, and each
    method's tree with its parameters (``<SubTree>`` entries, which BT.CPP also reads: a call that
    leaves out a parameter is an error)."""
    model = ET.Element("TreeNodesModel")
    leaves = [t for t in NODE_TYPES.values() if not t.builtin and t.kind != "SubTree"]
    leaves += sorted(
        {primitive_leaf(m).id: primitive_leaf(m) for m in primitives}.values(), key=_id
    )
    for node in leaves:
        entry = ET.SubElement(model, node.kind, ID=node.id)
        for port in node.ports:
            _port(entry, port)
        _metadata(entry, {"description": node.doc, "name": node.carries})
    for tree_id, method in trees:
        entry = ET.SubElement(model, "SubTree", ID=tree_id)
        for param in method.params:
            _port(entry, Port(port_of(param.name), param.type, type=param.type))
        if skips_done_work(method):
            _port(entry, REDO)
        _metadata(
            entry,
            {
                "description": method.doc,
                "words": method.words,
                "learned": "true" if method.learned else "",
            },
        )
    return model


def _id(node: NodeType) -> str:
    return node.id


def _port(entry: ET.Element, port: Port) -> None:
    element = ET.SubElement(entry, port.direction, name=port.name)
    if port.type:
        element.set("type", port.type)
    if port.default is not None:
        element.set("default", port.default)
    if port.doc:
        element.text = port.doc


def _metadata(entry: ET.Element, fields: dict[str, str]) -> None:
    present = {k: v for k, v in fields.items() if v}
    if present:
        root = ET.SubElement(entry, "MetadataFields")
        for key, value in present.items():
            ET.SubElement(root, "Metadata", {key: value})
