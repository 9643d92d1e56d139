"""``lingua export``, ``lingua import`` and ``lingua run --btlog``, in-process."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from lingua_bt.interfaces.cli import main

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_METHODS = REPO / "src" / "lingua_bt" / "examples" / "tabletop" / "methods"
RING = REPO / "src" / "lingua_bt" / "examples" / "bell" / "scripts" / "ring.txt"


def run_cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def store(tmp_path: Path) -> Path:
    directory = tmp_path / "methods"
    shutil.copytree(EXAMPLE_METHODS, directory)
    return directory


def test_export_a_method_to_a_file(
    store: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "put_in.xml"
    code, said, _ = run_cli(
        capsys, "export", "--methods", str(store), "--method", "put_in", "-o", str(out)
    )
    assert code == 0 and f"Wrote {out}" in said
    text = out.read_text()
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n<root BTCPP_format="4">')
    assert '<BehaviorTree ID="put_in">' in text and '<BehaviorTree ID="pick_up">' in text


def test_export_an_instruction_and_the_library(
    store: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run_cli(
        capsys, "export", "--methods", str(store), "put the red block in the bin"
    )
    assert code == 0 and 'main_tree_to_execute="Main"' in out
    assert '<SubTree ID="put_in" x="the red block" y="the bin" />' in out
    code, out, _ = run_cli(capsys, "export", "--methods", str(store), "--library")
    assert code == 0 and out.count("<BehaviorTree ") == 7


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["dance"], "I don't know how to dance yet"),
        (["--method", "dance"], "no method 'dance'"),
        ([], "give one of --method NAME, --library or an instruction"),
        (["--library", "--method", "put_in"], "give one of"),
        (["the red block"], "is not something to do"),
    ],
)
def test_export_problems_are_one_line(
    args: list[str], message: str, store: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run_cli(capsys, "export", "--methods", str(store), *args)
    assert code == 2 and message in err and err.count("\n") == 1


def test_import_a_file_into_the_store(
    store: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    exported = tmp_path / "put_in.xml"
    run_cli(capsys, "export", "--methods", str(store), "--method", "put_in", "-o", str(exported))
    text = exported.read_text().replace('"put_in"', '"put_into"')
    (tmp_path / "put_into.xml").write_text(text)
    code, out, _ = run_cli(
        capsys, "import", "--methods", str(store), str(tmp_path / "put_into.xml")
    )
    assert code == 0 and "Imported 2 method(s)" in out and "put_into(x: block, y: container)" in out
    assert (store / "put_into.yaml").is_file()
    code, out, _ = run_cli(capsys, "export", "--methods", str(store), "--method", "put_into")
    assert code == 0 and out == text


def test_a_bad_file_imports_nothing(
    store: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = sorted(p.name for p in store.iterdir())
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<root BTCPP_format="4">\n<BehaviorTree ID="good"><SubTree ID="stop"/></BehaviorTree>\n'
        '<BehaviorTree ID="bad"><Dance/></BehaviorTree>\n</root>\n'
    )
    code, out, _ = run_cli(capsys, "import", "--methods", str(store), str(bad))
    assert (
        code == 2
        and "bad.xml line 3: unknown node <Dance>" in out
        and "Nothing was imported" in out
    )
    assert sorted(p.name for p in store.iterdir()) == before
    code, _, err = run_cli(capsys, "import", "--methods", str(store), str(tmp_path / "missing.xml"))
    assert code == 2 and "can't read" in err


def test_run_records_a_btlog_of_the_bt_cpp_replay(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = tmp_path / "ring.btlog"
    code, out, _ = run_cli(
        capsys,
        "run",
        "--domain",
        "bell",
        "--methods",
        str(tmp_path / "m"),
        str(RING),
        "--btlog",
        str(log),
    )
    assert code == 0 and "R: I need to get to the bell first" in out
    plan = tmp_path / "ring.plan1.btlog"
    assert "BT.CPP replay: 1 job(s) ticked 33 times;" in out
    assert str(log) in out and str(plan) in out.replace("\n", "")
    assert "It ended in the same world as lingua." in out
    assert log.read_bytes().startswith(b"BTCPP4-FileLogger2")


def test_imported_methods_sort_the_blocks(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The documented lesson, imported into an empty store, is what the robot then uses."""
    store = tmp_path / "empty"
    lesson = REPO / "docs" / "put_away.btcpp.xml"
    code, out, _ = run_cli(capsys, "import", "--methods", str(store), str(lesson))
    assert code == 0 and "Imported 3 method(s)" in out
    script = REPO / "src" / "lingua_bt" / "examples" / "tabletop" / "scripts" / "sort_again.txt"
    state = tmp_path / "state.json"
    code, out, _ = run_cli(
        capsys, "run", "--methods", str(store), str(script), "--state-json", str(state)
    )
    assert code == 0 and "How do I" not in out
    facts = json.loads(state.read_text())["relations"]
    assert sum(1 for r in facts if r[0] == "in") == 4
