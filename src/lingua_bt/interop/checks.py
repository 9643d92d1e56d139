"""The checks of a BehaviorTree.CPP file that need no meaning: XML, node types, children, ports.

``parse_xml`` keeps the line each element starts on (the standard library's parser forgets it), so
every problem can say where it is. ``FileChecker`` checks each node against the registry of node
types (``model``): a known tag (a BT.CPP node lingua reads, a custom node, or one of the robot's
primitive leaves), the number of children its kind takes, no unknown port, every required port,
a name for a node that carries its data in one, no BT.CPP scripting, and trees that do not call
each other in a circle. The importer builds on it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from xml.parsers import expat

from lingua_bt.errors import LinguaError
from lingua_bt.interop import model
from lingua_bt.memory.registry import MethodRegistry


class ImportProblem(LinguaError):
    """A file that is not a set of methods lingua can use (with the line, where known)."""

    kind = "Import"


def parse_xml(text: str, source: str = "the file") -> tuple[ET.Element, dict[ET.Element, int]]:
    """The element tree of ``text`` and the line each element starts on."""
    builder = ET.TreeBuilder()
    lines: dict[ET.Element, int] = {}
    parser = expat.ParserCreate()

    def start(tag: str, attrs: dict[str, str]) -> None:
        lines[builder.start(tag, attrs)] = parser.CurrentLineNumber

    parser.StartElementHandler = start
    parser.EndElementHandler = builder.end
    parser.CharacterDataHandler = builder.data
    try:
        parser.Parse(text, True)
    except expat.ExpatError as err:
        raise ImportProblem(
            f"{source} is not well-formed XML: {expat.ErrorString(err.code)} "
            f"at line {err.lineno}, column {err.offset + 1}."
        ) from None
    return builder.close(), lines


class FileChecker:
    """Structural checks of one file, against the robot's primitives."""

    def __init__(self, known: MethodRegistry, source: str = "the file") -> None:
        self.known, self.source = known, source
        self.lines: dict[ET.Element, int] = {}
        self.leaves = {model.leaf_id(m.primitive): m for m in known if m.primitive is not None}

    def problem(self, element: ET.Element | None, message: str) -> ImportProblem:
        line = self.lines.get(element) if element is not None else None
        where = f"{self.source} line {line}" if line else self.source
        return ImportProblem(f"{where}: {message}", line=line)

    def check_node(self, node: ET.Element) -> None:
        if node.tag == "BehaviorTree":
            return
        kind = self.node_type(node)
        low, high = kind.children
        if len(node) < low or (high is not None and len(node) > high):
            wanted = (
                f"{low}" if low == high else f"at least {low}" if high is None else f"{low}-{high}"
            )
            raise self.problem(node, f"<{node.tag}> takes {wanted} child node(s), not {len(node)}.")
        redo = _redo_script(node)
        for attr in node.attrib:
            if attr in model.SCRIPTED and attr != redo:
                raise self.problem(
                    node, f"<{node.tag}> uses {attr}: BT.CPP scripts mean nothing to lingua."
                )
        if node.tag == "SubTree":
            return  # checked against the callee in ``read_SubTree``
        # a primitive leaf reads its parameters from the blackboard: its ports stay unset
        allowed = {"name", *model.IGNORED, redo}
        allowed |= set() if node.tag in self.leaves else kind.port_names
        for attr in node.attrib:
            if attr not in allowed:
                raise self.problem(node, f"<{node.tag}> has no port {attr!r}.")
        for port in kind.ports:
            if port.required and port.name not in node.attrib:
                raise self.problem(node, f"<{node.tag}> is missing its port {port.name!r}.")
        if kind.carries and not node.get("name"):
            raise self.problem(
                node, f"<{node.tag}> needs a name: its {kind.carries} (see docs/interop.md)."
            )

    def node_type(self, node: ET.Element) -> model.NodeType:
        tag = node.tag
        if tag in ("Action", "Condition", "Control", "Decorator"):
            raise self.problem(node, f'write <{node.get("ID")}/> rather than <{tag} ID="...">.')
        if tag in model.NODE_TYPES:
            return model.NODE_TYPES[tag]
        if tag in self.leaves:
            return model.primitive_leaf(self.leaves[tag])
        raise self.problem(
            node,
            f"unknown node <{tag}>: neither a BT.CPP node lingua reads nor an action of the robot.",
        )

    def refuse_cycles(self, trees: dict[str, ET.Element]) -> None:
        """Trees that call each other in a circle (BT.CPP would build them for ever)."""
        state: dict[str, str] = {}

        def visit(tree_id: str, path: list[str]) -> None:
            state[tree_id] = "open"
            for call in trees[tree_id].iter("SubTree"):
                callee = call.get("ID", "")
                if callee not in trees:
                    continue
                if state.get(callee) == "open":
                    cycle = " → ".join([*path[path.index(callee) :], callee])
                    raise self.problem(call, f"the trees call each other in a circle ({cycle}).")
                if callee not in state:
                    visit(callee, [*path, callee])
            state[tree_id] = "done"

        for tree_id in trees:
            if tree_id not in state:
                visit(tree_id, [tree_id])


def _redo_script(node: ET.Element) -> str:
    """``_failureIf`` when it is the one script lingua writes (an Effects skip a call's
    redo="true" turns off, ``model.REDO_SCRIPT``), else ""."""
    script = node.get("_failureIf", "").replace(" ", "")
    return "_failureIf" if node.tag == "Effects" and script == model.REDO_SCRIPT else ""
