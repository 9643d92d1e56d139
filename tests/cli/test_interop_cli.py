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
    assert code == 0 and out.count("<BehaviorTree ") == 8  # with the shared wait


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


def test_export_pddl_to_a_folder_and_to_stdout(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    empty = str(tmp_path / "m")
    out = tmp_path / "bell"
    code, said, _ = run_cli(
        capsys, "export", "--format", "pddl", "--domain", "bell", "--methods", empty,
        "--goal", "rung(bell)", "-o", str(out),
    )  # fmt: skip
    assert code == 0 and f"Wrote {out / 'domain.pddl'}, {out / 'problem.pddl'}." in said
    assert "(:action ring" in (out / "domain.pddl").read_text()
    assert "(:goal (rung bell))" in (out / "problem.pddl").read_text()
    code, said, err = run_cli(
        capsys, "export", "--format", "pddl", "--domain", "bell", "--methods", empty
    )
    assert code == 0 and said.count("(define ") == 1 and "no problem was written" in err


def test_export_pddl_after_a_script_with_the_taught_methods(
    store: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    script = tmp_path / "world.txt"
    script.write_text("@spawn block color=red on=table\nput the red block in the bin\n")
    code, out, err = run_cli(
        capsys, "export", "--format", "pddl", "--methods", str(store), "--world", str(script),
        "--goal", "holding(gripper, block_1); not in(block_1, bin)",
    )  # fmt: skip
    assert code == 0 and "R: Done: the red block is in the bin." in err  # the script, aside
    assert "(:action put_in" in out and "(:action pick_up" in out and "2 taught" in out
    assert "(in block_1 bin)" in out.split("(define (problem")[1]  # the world it left
    assert "(:goal (and (holding gripper block_1) (not (in block_1 bin))))" in out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--format", "pddl", "--goal", "ring the bell"], "is not a list of atoms"),
        (["--format", "pddl", "--goal", "in(block_9, bin)"], "there is no 'block_9'"),
        (["--format", "pddl", "--method", "put_in"], "writes all the domain's methods"),
        (["--format", "pddl", "--world", "missing.txt"], "can't read missing.txt"),
        (["--goal", "in(block_1, bin)", "--library"], "are for --format pddl"),
    ],
)
def test_export_pddl_problems_are_one_line(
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


def test_a_disk_fault_part_way_through_an_import_undoes_it(
    store: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The second method file the disk refuses: the first, already written, is taken back."""
    import errno

    from lingua_bt.memory import store as store_module

    exported = tmp_path / "both.xml"
    run_cli(capsys, "export", "--methods", str(store), "--method", "put_in", "-o", str(exported))
    text = exported.read_text()
    for old, new in (("put_in", "stow_in"), ("pick_up", "grab")):
        text = text.replace(f'"{old}"', f'"{new}"')
    (tmp_path / "stow.xml").write_text(text)
    before = {p.name: p.read_bytes() for p in store.glob("*.yaml")}
    real, calls = store_module.atomic_write, []

    def refuse_the_second(path: Path, data: bytes) -> None:
        calls.append(path)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, "No space left on device")
        real(path, data)

    monkeypatch.setattr(store_module, "atomic_write", refuse_the_second)
    code, out, _ = run_cli(capsys, "import", "--methods", str(store), str(tmp_path / "stow.xml"))
    assert code == 2 and "No space left on device" in out and "Nothing was imported" in out
    assert len(calls) == 2  # the first file was written, then taken back
    assert {p.name: p.read_bytes() for p in store.glob("*.yaml")} == before
