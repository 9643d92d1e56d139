"""What each command imports: ``lingua --version`` no library stage, ``lingua parse`` only the
language stage and the tree compiler (start-up time: each command imports what it needs when it
runs). How long a cold start takes is measured by ``lingua bench coldstart``, not here."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

# Never needed to parse: the session and everything only a robot needs, the planner, the web
# stack, BehaviorTree.CPP, the benchmarks, rich (parse prints plain lines), lemminflect.
NOT_FOR_PARSING = (
    "lingua_bt.dialogue",
    "lingua_bt.domains",
    "lingua_bt.planning",
    "lingua_bt.interop",
    "lingua_bt.bench",
    "lingua_bt.memory.store",
    "lingua_bt.interfaces.web",
    "lingua_bt.interfaces.transcript",
    "rich",
    "starlette",
    "uvicorn",
    "behaviortreepy",
    "lemminflect",
    "numpy",
)
# Once the packaged configuration is cached (by the first parse), neither pydantic nor YAML is.
AFTER_THE_FIRST_PARSE = (*NOT_FOR_PARSING, "pydantic", "pydantic_core", "yaml")
# Not even the language stage: the version and the help are argparse alone.
NOT_FOR_HELP = (*NOT_FOR_PARSING, "lingua_bt.language", "lingua_bt.trees", "py_trees", "lark")


def modules_after(*argv: str, cache: Path | None = None) -> tuple[str, set[str]]:
    """Run ``lingua ARGV`` in a fresh interpreter (with ``cache`` as its cache directory); its
    output and the modules it imported."""
    code = (
        "import json, sys\n"
        "from lingua_bt.interfaces.cli import main\n"
        "try:\n"
        f"    main({list(argv)!r})\n"
        "except SystemExit:\n"  # --version and --help exit from argparse
        "    pass\n"
        "print('\\nMODULES ' + json.dumps(sorted(sys.modules)))\n"
    )
    env = {**os.environ, **({"XDG_CACHE_HOME": str(cache)} if cache else {})}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    out, _, modules = done.stdout.rpartition("\nMODULES ")
    return out, set(json.loads(modules))


def matching(modules: set[str], prefixes: tuple[str, ...]) -> list[str]:
    return sorted(m for m in modules if any(m == p or m.startswith(p + ".") for p in prefixes))


def test_parse_imports_only_the_language_stage_and_the_compiler() -> None:
    out, modules = modules_after("parse", "pick up the red block and put it in the bin")
    assert out.strip() == 'Sequence(Subtree("pick_up", "block"), Subtree("put_in", "block", "bin"))'
    assert matching(modules, NOT_FOR_PARSING) == []
    assert "lingua_bt.language.parser" in modules and "lingua_bt.trees.compiler" in modules


def test_a_parse_after_the_first_imports_no_pydantic_nor_yaml(tmp_path: Path) -> None:
    _, first = modules_after("parse", "open the door", cache=tmp_path)
    assert "pydantic" in first  # nothing cached yet: the packaged configuration is validated
    out, modules = modules_after("parse", "--json", "close the door", cache=tmp_path)
    assert json.loads(out)["ok"]
    assert matching(modules, AFTER_THE_FIRST_PARSE) == []


def test_parse_jsonl_imports_no_more() -> None:
    _, modules = modules_after("parse", "--jsonl", "/dev/null")
    assert matching(modules, NOT_FOR_PARSING) == []


@pytest.mark.parametrize("flag", ["--version", "--help"])
def test_version_and_help_import_no_library_stage(flag: str) -> None:
    out, modules = modules_after(flag)
    assert "lingua" in out
    assert matching(modules, NOT_FOR_HELP) == []
