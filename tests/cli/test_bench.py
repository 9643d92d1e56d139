"""The benchmark commands run, print their tables and write their files (no timing asserts)."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from lingua_bt.bench.veil import default_data_dir
from lingua_bt.interfaces.cli import main


def test_bench_planner_quick(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        main(
            ["bench", "planner", "--quick", "--no-compare", "--repeat", "1", "--out", str(tmp_path)]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "Planner: targets and growth" in out and "paper scale" in out
    rows = list(csv.DictReader((tmp_path / "planner.csv").open()))
    assert rows and all(int(r["plan_length"]) >= 1 for r in rows)


def test_bench_trees_quick(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "trees", "--quick", "--repeat", "1", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "compiled vs the same shape in plain py_trees" in out and "Waiting triggers" in out
    assert "the targets of issue 16" in out
    rows = list(csv.DictReader((tmp_path / "trees.csv").open()))
    groups = {r["group"] for r in rows}
    assert groups == {"shape", "triggers"}
    assert all(float(r["ours_us"]) > 0 and float(r["plain_us"]) > 0 for r in rows)
    assert any("idle" in r["case"] for r in rows) and any("moving" in r["case"] for r in rows)
    assert (tmp_path / "trees.png").stat().st_size > 0


def test_bench_trees_refuses_no_repeats(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "trees", "--repeat", "0"]) == 2
    assert "--repeat" in (err := capsys.readouterr().err) and "out of range" in err


@pytest.mark.skipif(
    not (default_data_dir() / "sentences.csv").is_file(),
    reason="the VEIL-500 corpus (../shared/data/veil500) is not beside the repo",
)
def test_bench_veil_sample(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "veil", "--limit", "25", "--seed", "3", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "VEIL-500 outcomes" in out and "not a correctness measure" in out
    # the figure that generalises leads, the partly tuned and the tuning sets follow
    assert out.index("fresh held-out") < out.index("older held-out") < out.index("tuning gold")
    rows = list(csv.DictReader((tmp_path / "veil_sentences.csv").open()))
    assert len(rows) == 25 and {r["outcome"] for r in rows} <= {"tree", "parse only", "failed"}
    summary = {
        r["measure"]: r["lingua_bt"] for r in csv.DictReader((tmp_path / "veil_summary.csv").open())
    }
    assert int(summary["heldout_fresh items"]) == 200 and int(summary["tuning items"]) == 340
    assert (tmp_path / "veil_heldout_fresh_mismatches.DO-NOT-READ-WHILE-FIXING.jsonl").is_file()


def test_bench_veil_names_a_missing_corpus(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", "veil", "--data", str(tmp_path / "nowhere")]) == 2
    assert "No VEIL-500 corpus" in capsys.readouterr().err


def test_bench_veil_names_a_missing_gold_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bench", "veil", "--gold", str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert "No VEIL gold sets" in err and "--gold DIR" in err
