"""Goal formulas: the spec's syntax read and written, normal forms, evaluation."""

from __future__ import annotations

import pytest

from lingua_bt.goals.formula import (
    MAX_BRANCHES,
    FormulaError,
    Or,
    branch_conditions,
    conj,
    dnf,
    dnf_branches,
    evaluate,
    parse,
)
from lingua_bt.memory.method import Condition


@pytest.mark.parametrize(
    "text, printed",
    [
        ("On_Chips_Table3", "On_Chips_Table3"),
        (
            "( Closed_Curtain | Active_AC ) & Holding_Milk",
            "(Closed_Curtain | Active_AC) & Holding_Milk",
        ),
        ("~Low_ACTemperature&RobotNear_Bar", "~Low_ACTemperature & RobotNear_Bar"),
        ("~(A_x | B_y)", "~(A_x | B_y)"),
        ("A_x | B_y & C_z", "A_x | (B_y & C_z)"),  # "&" binds tighter; printed explicitly
    ],
)
def test_goals_read_and_print_in_the_spec_syntax(text: str, printed: str) -> None:
    assert str(parse(text)) == printed
    assert parse(printed) == parse(text)


def test_an_atom_is_a_predicate_and_its_terms() -> None:
    atom = parse("On_Coffee_Table2")
    assert atom.condition == Condition("On", ("Coffee", "Table2"))  # type: ignore[union-attr]


@pytest.mark.parametrize(
    "bad", ["On_Coffee &", "(A_x", "A_x B_y", "Coffee", "A_x | | B_y", "A_x % B_y"]
)
def test_bad_goals_are_refused_with_a_sentence(bad: str) -> None:
    with pytest.raises(FormulaError) as err:
        parse(bad)
    assert err.value.message


def test_the_normal_form_keeps_the_order_of_the_alternatives_and_drops_contradictions() -> None:
    f = parse("(Exists_Coffee | Exists_Dessert) & ~Active_AC")
    assert [sorted(lit[0] for lit in b) for b in dnf_branches(f)] == [
        ["Active", "Exists"],
        ["Active", "Exists"],
    ]
    assert [next(t for p, t, _ in b if p == "Exists") for b in dnf_branches(f)] == [
        ("Coffee",),
        ("Dessert",),
    ]
    assert dnf(parse("Active_AC & ~Active_AC")) == frozenset()
    assert dnf(parse("~(A_x & B_y)")) == dnf(parse("~A_x | ~B_y"))


def test_a_branch_becomes_conditions_the_planner_takes() -> None:
    (branch,) = dnf_branches(parse("~Closed_Curtain & On_Cake_Table1"))
    assert [str(c) for c in branch_conditions(branch)] == [
        "not Closed(Curtain)",
        "On(Cake, Table1)",
    ]


def test_too_many_alternatives_are_refused() -> None:
    big = conj(Or((parse(f"A_{i}"), parse(f"B_{i}"))) for i in range(10))
    assert big is not None and MAX_BRANCHES < 2**10
    with pytest.raises(FormulaError):
        dnf(big)


def test_evaluation_asks_about_each_atom() -> None:
    true = {Condition("Active", ("AC",))}
    f = parse("(Closed_Curtain | Active_AC) & ~Holding_Milk")
    assert evaluate(f, lambda c: c in true)
    assert not evaluate(parse("Closed_Curtain"), lambda c: c in true)
