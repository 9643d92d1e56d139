"""The shipped dialogue scripts, read as turns; what Groot2 needs of a file."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from importlib import resources

from lingua_bt.dialogue.script import Turn, read_script
from lingua_bt.interop import model

EXAMPLES = resources.files("lingua_bt") / "examples"


def turns(domain: str, name: str) -> list[Turn]:
    text = (EXAMPLES / domain / "scripts" / name).read_text(encoding="utf-8")
    return list(read_script(text.splitlines()))


def undeclared(text: str) -> list[str]:
    """What Groot2 could not show from a file's ``TreeNodesModel``: a node that is neither
    BT.CPP's own nor declared, a called tree that is not declared or not in the file, an
    attribute of a declared node or call that is not one of its ports (empty: it opens)."""
    root = ET.fromstring(text)
    found = root.find("TreeNodesModel")
    entries = {e.get("ID"): e for e in found} if found is not None else {}
    builtin = {t.id: t for t in model.NODE_TYPES.values() if t.builtin}
    trees = {t.get("ID") for t in root.iter("BehaviorTree")}
    problems: list[str] = []
    for tree in root.iter("BehaviorTree"):
        for node in tree.iter():
            if node is tree:
                continue
            key = node.get("ID") if node.tag == "SubTree" else node.tag
            entry = entries.get(key)
            if node.tag == "SubTree" and (entry is None or key not in trees):
                problems.append(f"the call of {key} has no declared tree in the file")
                continue
            if node.tag in builtin and node.tag != "SubTree":
                known = builtin[node.tag].port_names
            elif entry is None:
                problems.append(f"<{node.tag}> is not declared")
                continue
            else:
                known = {p.get("name") for p in entry}
            attributes = set(node.attrib) - {"name", "ID", "_failureIf"}
            problems += [f"<{key}> has no port {a!r}" for a in sorted(attributes - known)]
    return problems
