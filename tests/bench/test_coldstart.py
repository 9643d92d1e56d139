"""``lingua bench coldstart``: fresh processes timed, and what each lingua command imports."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from lingua_bt.bench import coldstart
from lingua_bt.interfaces.cli import main


def test_the_table_names_what_parse_loads_and_the_csv_has_every_row(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    every = coldstart.cases()
    chosen = [every[0], *(c for c in every if c.lingua and c.lingua[0] == "parse")][:2]
    chosen.append(next(c for c in every if c.inside and c.target_s == 0.05))  # the lexicon
    monkeypatch.setattr(coldstart, "cases", lambda: chosen)
    assert main(["bench", "coldstart", "--repeat", "1", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "Cold start" in out and "lingua parse" in out and "lexicon load" in out
    with (tmp_path / "coldstart.csv").open(encoding="utf-8") as fh:
        rows = {r["case"]: r for r in csv.DictReader(fh)}
    assert list(rows) == [c.name for c in chosen]
    parse = rows[chosen[1].name]
    assert parse["heavy"] == "" and int(parse["modules"]) > 50 and float(parse["fastest_s"]) > 0
    assert rows[chosen[0].name]["modules"] == ""  # the interpreter floor is no lingua command
    assert 0 < float(rows[chosen[2].name]["fastest_s"]) < 5


def test_the_heavy_stages_are_recognised_by_prefix() -> None:
    modules = ["lingua_bt.dialogue.session", "lingua_bt.planning", "lingua_bt.interfaces.webby"]
    assert coldstart.heavy_in(modules) == ("session", "planner")
