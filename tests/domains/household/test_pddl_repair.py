"""The syntactic repairs that let a strict reader (unified-planning's) read domainKnowledge.pddl,
which is never edited."""

from __future__ import annotations

from pathlib import Path

import pytest
from unified_planning.io import PDDLReader

from lingua_bt.domains.household.pddl_repair import (
    constants,
    flatten_effect,
    read_blocks,
    read_domain,
    repaired_text,
    split_actions,
    write,
)


def _parse(text: str, tmp_path: Path):  # type: ignore[no-untyped-def]
    path = tmp_path / "d.pddl"
    path.write_text(text)
    return PDDLReader().parse_problem(str(path))


def test_the_file_as_written_is_refused_by_a_strict_parser(data: Path, tmp_path: Path) -> None:
    with pytest.raises(Exception):  # noqa: B017 - the library raises several kinds
        _parse((data / "domainKnowledge.pddl").read_text(), tmp_path)


def test_the_repaired_file_parses_with_every_action(data: Path, tmp_path: Path) -> None:
    text, actions = repaired_text((data / "domainKnowledge.pddl").read_text())
    domain = _parse(text, tmp_path)
    names = {str(a.name) for a in domain.actions}
    assert len(names) == len(actions) == 52
    assert {"release", "moveto", "pour", "pour-into", "keep-in", "keep-on", "insert"} <= names


def test_a_stray_closer_does_not_end_the_domain() -> None:
    text = "(define (domain d) (:action a :effect (p))\n)) (:action b :effect (q)))"
    _, actions = read_domain(text)
    assert [a.name for a in actions] == ["a", "b"]
    assert write(read_blocks("(x (y)))) (z)")[1]) == "(z)"


def test_constants_are_every_term_that_is_no_variable() -> None:
    _, actions = read_domain(
        "(define (domain d) (:action a :parameters (?x) "
        ":precondition (and (Near Robot ?x) (not (= ?x Sink))) :effect (state ?x Water)))"
    )
    assert constants(actions) == ["Robot", "Sink", "Water"]


def test_an_overloaded_action_gets_a_name_per_arity() -> None:
    _, actions = read_domain(
        "(define (domain d) (:action pour :parameters (?x) :effect (p ?x))"
        "(:action pour :parameters (?x ?y) :effect (q ?x ?y)))"
    )
    assert [(a.name, len(a.parameters)) for a in split_actions(actions)] == [
        ("pour", 1),
        ("pour-into", 2),
    ]


def test_keep_becomes_one_action_per_relation() -> None:
    _, actions = read_domain(
        "(define (domain d) (:action keep :parameters (?x ?rel ?z) :effect (and (g ?x)"
        " (when (= ?rel In) (In ?x ?z)) (when (= ?rel On) (On ?x ?z)))))"
    )
    split = {a.name: write(a.effect) for a in split_actions(actions)}
    assert split["keep-in"] == "(and (g ?x) (In ?x ?z) (and))"
    assert split["keep-on"] == "(and (g ?x) (and) (On ?x ?z))"
    assert "keep-near" in split


def test_nested_conditions_are_gathered_onto_each_literal() -> None:
    effect = read_blocks(
        "(and (when (not (on ?m)) (and (on ?m) (forall (?o) (when (In ?o ?m) (hot ?o))))))"
    )[0]
    flat = [(v, [write(c) for c in cs], write(lit)) for v, cs, lit in flatten_effect(effect)]
    assert flat == [
        ([], ["(not (on ?m))"], "(on ?m)"),
        (["?o"], ["(not (on ?m))", "(In ?o ?m)"], "(hot ?o)"),
    ]


def test_an_action_without_precondition_gets_an_empty_one() -> None:
    _, actions = read_domain("(define (domain d) (:action moveto :parameters (?o) :effect (n ?o)))")
    assert actions[0].precondition == ["and"]
