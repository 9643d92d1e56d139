"""What unified-planning's PDDL reader made of the rules, kept on disk: the same rules, found again
by the text they were read from, and never a reason for loading to fail."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest

from lingua_bt.domains.household import rules_cache
from lingua_bt.domains.household.pddl_repair import repaired_text
from lingua_bt.domains.household.rules import Rule, fixed, parse_rules, read_rules


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    folder = tmp_path / "cache"
    monkeypatch.setenv(rules_cache.ENV_VARIABLE, str(folder))
    return folder


def test_the_cached_rules_are_the_readers(data: Path, cache: Path) -> None:
    text = (data / "domainKnowledge.pddl").read_text()
    repaired, _ = repaired_text(text)
    read = parse_rules(repaired)  # the reader itself, once in this test run
    rules_cache.save(repaired, [r.to_dict() for r in read.values()])
    assert read_rules(text) == read
    assert fixed(read_rules(text)) == fixed(read)
    (written,) = cache.iterdir()
    assert json.loads(written.read_text())["format"] == rules_cache.FORMAT


def test_another_text_is_another_entry(cache: Path) -> None:
    rules_cache.save("(define (domain a))", [])
    rules_cache.save("(define (domain b))", [])
    assert len(list(cache.iterdir())) == 2
    assert rules_cache.load("(define (domain a))") == []
    assert rules_cache.load("(define (domain c))") is None


def test_a_damaged_or_foreign_file_is_ignored(cache: Path) -> None:
    path = rules_cache.save("(define (domain a))", [])
    assert path is not None
    path.write_text("{not json")
    assert rules_cache.load("(define (domain a))") is None
    path.write_text(json.dumps({"format": rules_cache.FORMAT + 1, "rules": []}))
    assert rules_cache.load("(define (domain a))") is None


def test_a_cache_that_cannot_be_written_only_says_so(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture
) -> None:
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv(rules_cache.ENV_VARIABLE, str(blocker / "cache"))  # under a file
    with caplog.at_level(logging.WARNING):
        assert rules_cache.save("(define (domain a))", []) is None
    assert "could not keep the rules" in caplog.text


def test_a_rule_survives_the_round_trip(data: Path) -> None:
    rules = read_rules((data / "domainKnowledge.pddl").read_text())
    for rule in rules.values():
        assert Rule.from_dict(json.loads(json.dumps(rule.to_dict()))) == rule


def test_well_formed_json_with_broken_rules_reads_the_file_again(
    cache: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from lingua_bt.domains.household import rules as rules_module

    text = "(define (domain broken))"
    repaired, _ = repaired_text(text)
    for broken in ([{"name": "grasp"}], [{"name": "grasp", "params": 3, "precondition": 1}], [7]):
        rules_cache.save(repaired, broken)
        monkeypatch.setattr(rules_module, "parse_rules", lambda repaired: {})
        assert read_rules(text) == {}  # read again (not the broken "grasp"), and loading went on


def test_the_cache_is_the_users_not_the_packages(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(rules_cache.ENV_VARIABLE, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert rules_cache.cache_dir() == tmp_path / "xdg" / "lingua-bt"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert rules_cache.cache_dir() == tmp_path / "home" / ".cache" / "lingua-bt"
    package = Path(rules_cache.__file__).resolve().parents[3]  # src/ (the repository above it)
    assert package not in rules_cache.path_for("x").resolve().parents
