"""The layering of the package, checked: dependencies point one way.

    errors, text < frames < language < messages < world < memory < planning, execution < goals
    < trees < domains, pipeline < dialogue < interop < bench < interfaces

A module may import its own package and any package of a lower layer, never a higher one; the
language stage knows nothing of py_trees; nothing imports ``interfaces``. ``interop``
(BehaviorTree.CPP files) reads trees, memory and domains and replays dialogue scripts; only the
bench and the interfaces use it.

Inside ``language`` the stages are layered the same way:

    data, config < lexicon < syntax < semantics < interpretation < requests < parser

``goals`` (goal formulas, and their derivation from frames through the methods' effects) reads
frames, the world and the methods; the trees run goals (``Achieve``), and knows nothing of them
itself. ``requests`` (a turn of polite sentences unwrapped to instructions) is text-level work the
parser does before and around each sentence's parse.

``frames`` imports nothing of the project but itself: ``frames.words`` is the one walk that puts
frames into words, and the parts that say frames (``trees.naming``: the person's words and the
notation; ``dialogue.explain``: the robot's; ``pipeline``: the trees inside a frame's notation)
give it only their vocabulary and hooks.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "lingua_bt"
LAYERS = {
    "errors": 0,
    "text": 0.25,
    "frames": 0.5,
    "language": 1,
    "messages": 1.5,
    "world": 2,
    "memory": 3,
    "planning": 4,
    "execution": 4,
    "goals": 4.5,
    "trees": 5,
    "domains": 6,
    "pipeline": 6,
    "dialogue": 7,
    "interop": 7.5,
    "bench": 8,
    "interfaces": 9,
    "examples": 0,
}


# The stages of the language package (``language/<stage>/`` or ``language/<stage>.py``).
LANGUAGE_LAYERS = {
    "data": 0,
    "config": 0,
    "lexicon": 1,
    "syntax": 2,
    "semantics": 3,
    "interpretation": 4,
    "requests": 4.5,
    "parser": 5,
}


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module)
    return found


def part(module: str) -> str | None:
    bits = module.split(".")
    return bits[1] if bits[0] == "lingua_bt" and len(bits) > 1 else None


def modules() -> list[tuple[str, Path]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        if rel.parts == ("__init__.py",):
            continue
        out.append((rel.parts[0].removesuffix(".py"), path))
    return out


def test_every_top_level_part_has_a_layer() -> None:
    assert {name for name, _ in modules()} <= set(LAYERS)


def test_dependencies_point_one_way() -> None:
    bad = []
    for name, path in modules():
        for imported in imports(path):
            other = part(imported)
            if other is None or other == name:
                continue
            if other not in LAYERS:
                bad.append(f"{path.relative_to(PACKAGE)} imports unknown part {imported}")
            elif LAYERS[other] > LAYERS[name] or (LAYERS[other] == LAYERS[name] and other != name):
                bad.append(f"{path.relative_to(PACKAGE)} ({name}) imports {imported}")
    assert not bad, "\n".join(bad)


def test_language_knows_nothing_of_py_trees() -> None:
    for name, path in modules():
        if name in ("text", "frames", "language", "world", "memory", "planning", "goals"):
            assert not any(i.startswith("py_trees") for i in imports(path)), path


def test_frames_import_nothing_of_the_project_but_themselves() -> None:
    for name, path in modules():
        if name == "frames":
            assert {part(i) for i in imports(path)} <= {None, "frames"}, path


def stage(module: str) -> str | None:
    """The language stage a dotted module name belongs to (None outside ``language``)."""
    bits = module.split(".")
    if bits[:2] != ["lingua_bt", "language"] or len(bits) < 3:
        return None
    return bits[2]


def test_every_language_module_has_a_stage() -> None:
    found = set()
    for path in sorted((PACKAGE / "language").rglob("*.py")):
        rel = path.relative_to(PACKAGE / "language")
        if rel.parts != ("__init__.py",):
            found.add(rel.parts[0].removesuffix(".py"))
    assert found <= set(LANGUAGE_LAYERS), found - set(LANGUAGE_LAYERS)


def test_language_stages_point_one_way() -> None:
    bad = []
    for path in sorted((PACKAGE / "language").rglob("*.py")):
        rel = path.relative_to(PACKAGE / "language")
        if rel.parts == ("__init__.py",):
            continue
        own = rel.parts[0].removesuffix(".py")
        for imported in imports(path):
            other = stage(imported)
            if other is None or other == own:
                continue
            if other not in LANGUAGE_LAYERS:
                bad.append(f"language/{rel} imports unknown stage {imported}")
            elif LANGUAGE_LAYERS[other] >= LANGUAGE_LAYERS[own]:
                bad.append(f"language/{rel} ({own}) imports {imported}")
    assert not bad, "\n".join(bad)


def test_nothing_outside_language_reaches_into_its_internals() -> None:
    """Other packages use the parser, the lexicon and the configuration, not the stages' insides."""
    public = {"parser", "config", "lexicon"}
    bad = []
    for name, path in modules():
        if name == "language":
            continue
        for imported in imports(path):
            other = stage(imported)
            if other is not None and other not in public:
                bad.append(f"{path.relative_to(PACKAGE)} imports {imported}")
    assert not bad, "\n".join(bad)
