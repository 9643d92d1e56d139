"""Golden renderings of compiled trees (the compact notation and py_trees' unicode view).

Each case compiles a hand-built frame (so this layer is tested without the parser); the expected
renderings live in ``golden/compiler.txt``. Set ``LINGUA_UPDATE_GOLDEN=1`` to rewrite it after an
intended change, and review the diff.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from lingua_bt import frames as f
from lingua_bt.errors import Unparseable
from lingua_bt.trees.compiler import compile_frame
from lingua_bt.trees.render import notation, unicode_tree

GOLDEN = Path(__file__).parent / "golden" / "compiler.txt"


def the(noun: str, *adjectives: str) -> f.ObjectFrame:
    return f.ObjectFrame(noun, adjectives, "the")


def task(name: str, *args: f.Frame, particle: str | None = None) -> f.Task:
    return f.Task(name, name.split("_")[0], particle, args)


RED = f.Assertion(f.Anaphora("it"), {"adjective": "red"})
CASES: dict[str, f.Frame] = {
    "conjunction": f.Sequence(
        (
            task("pick_up", the("block"), particle="up"),
            task("put_in", f.Anaphora("it", the("block")), the("bin")),
        )
    ),
    "nested sequences flatten": f.Sequence(
        (
            f.Sequence((task("open", the("gripper")), task("close", the("gripper")))),
            task("move", the("home")),
        )
    ),
    "object set": task(
        "throw_out", f.SetFrame((the("bottle"), the("can"), the("chip"))), particle="out"
    ),
    "alternatives": task("get", f.SetFrame((the("cup"), the("mug")), "or")),
    "selector": f.Selector((task("open", the("door")), task("ring", the("bell")))),
    "if": f.If(RED, task("put_in", f.Anaphora("it"), the("bin"))),
    "if else": f.If(
        RED,
        task("put_in", f.Anaphora("it"), the("bin")),
        task("put_in", f.Anaphora("it"), the("box")),
    ),
    "when": f.When(
        task("see", f.ObjectFrame("block", determiner="a")),
        task("put_away", f.Anaphora("it"), particle="away"),
    ),
    "whenever": f.When(
        f.Assertion(the("water"), {"adjective": "boiling"}),
        task("turn_off", the("stove"), particle="off"),
        persistent=True,
    ),
    "until": f.Until(
        f.Assertion(the("bowl"), {"adjective": "full"}, negated=False),
        task("pour_in", the("water"), the("bowl")),
    ),
    "while not": f.While(
        f.Assertion(the("cup"), {"adjective": "full"}, negated=True),
        task("pour_in", the("water"), the("cup")),
    ),
    "repeat": f.Repeat(3, task("ring", the("bell"))),
    "forever": f.Repeat(
        None, f.Sequence((task("drive_to", the("kitchen")), task("drive_to", the("lounge"))))
    ),
    "duration": f.ForDuration(1800, task("patrol")),
    "negation": f.Task("touch", "touch", None, (the("block", "red"),), negated=True),
    "ditransitive": task("give", f.Speaker(), the("cup")),
    "relation condition": f.If(
        f.Assertion(the("block"), {"preposition": "on", "object": the("table")}),
        task("pick_up", the("block"), particle="up"),
    ),
    "told": f.Assertion(the("block"), {"adjective": "red"}, told=True),
    "statement": f.Statement("is", (f.ObjectFrame("this", determiner="this"), the("kitchen"))),
    "goal": f.Assertion(the("xbox"), {"preposition": "next_to", "object": the("tv")}),
    "conjoined condition": f.If(
        f.Sequence(
            (
                f.Assertion(f.Anaphora("it"), {"adjective": "disposable"}, negated=True),
                f.Assertion(f.Anaphora("it"), {"preposition": "on", "object": the("floor")}),
            )
        ),
        task("put_on", f.Anaphora("it"), the("table")),
    ),
}


def render_all() -> str:
    parts = []
    for name, frame in CASES.items():
        tree = compile_frame(frame)
        parts.append(f"## {name}\n{notation(tree)}\n{unicode_tree(tree).rstrip()}\n")
    return "\n".join(parts)


def test_golden_renderings() -> None:
    text = render_all()
    if os.environ.get("LINGUA_UPDATE_GOLDEN"):
        GOLDEN.write_text(text, encoding="utf-8")
    assert text == GOLDEN.read_text(encoding="utf-8")


def test_rendering_is_stable() -> None:
    assert render_all() == render_all()


def test_dialogue_words_do_not_compile() -> None:
    with pytest.raises(Unparseable):
        compile_frame(f.Affirmative())
