"""The café benchmark's scoring: goals compared by sympy's normal form, items read leniently."""

from __future__ import annotations

from pathlib import Path

import pytest

from lingua_bt.bench.cafe import Item, dnf_literals, execute, load_items, same_goal
from lingua_bt.dialogue.requests import GoalReader
from lingua_bt.errors import UsageError
from lingua_bt.goals.formula import dnf, parse


@pytest.mark.parametrize(
    "a, b, equal",
    [
        ("On_Chips_Table3", "On_Chips_Table3", True),
        (
            "Holding_Milk & (Closed_Curtain | Active_AC)",
            "(Active_AC & Holding_Milk) | (Closed_Curtain & Holding_Milk)",
            True,
        ),
        ("~(Active_AC | Closed_Curtain)", "~Active_AC & ~Closed_Curtain", True),
        ("RobotNear_Bar & ~Low_ACTemperature", "RobotNear_Bar", False),
        ("Exists_Water | Exists_Coffee", "Exists_Water & Exists_Coffee", False),
        (
            "On_Apple_ReadingNook | On_Banana_ReadingNook",
            "On_Banana_ReadingNook | On_Apple_ReadingNook",
            True,
        ),
    ],
)
def test_goals_are_equal_when_their_normal_forms_are(a: str, b: str, equal: bool) -> None:
    assert same_goal(a, b) is equal


@pytest.mark.parametrize(
    "goal",
    ["A_x", "~A_x & (B_y | C_z)", "(A_x | B_y) & (C_z | ~D_w)", "~(A_x & ~B_y) | C_z"],
)
def test_the_robots_own_normal_form_agrees_with_sympy(goal: str) -> None:
    ours = {
        frozenset(("~" if n else "") + "_".join((p, *t)) for p, t, n in branch)
        for branch in dnf(parse(goal))
    }
    assert ours == set(dnf_literals(goal))


def test_items_take_the_usual_field_names(tmp_path: Path) -> None:
    f = tmp_path / "set.jsonl"
    f.write_text(
        '{"id": "a", "text": "x", "goal": "A_b"}\n\n'
        '{"instruction": "y", "gold": null}\n'
        '{"request": "z", "goal": "C_d"}\n'
    )
    items = load_items(f)
    assert [(i.text, i.goal) for i in items] == [("x", "A_b"), ("y", None), ("z", "C_d")]
    f.write_text("not json\n")
    with pytest.raises(UsageError, match=r"set\.jsonl line 1"):
        load_items(f)


@pytest.mark.usefixtures("cafe_spec_path")
@pytest.mark.parametrize(
    "text, gold, right",
    [
        # said in a café where the condition it tests holds: the main clause is what is scored
        ("If the strip light is on, draw the blinds.", "Active_TubeLight & Closed_Curtain", True),
        ("Unless the blinds are drawn, put the AC on.", "~Closed_Curtain & Active_AC", True),
        # the condition made to hold is the robot's reading: a gold naming another fails
        ("If the strip light is on, draw the blinds.", "Active_HallLight & Closed_Curtain", False),
    ],
)
def test_a_conditional_is_executed_where_its_condition_holds(
    cafe_reader: GoalReader, cafe_spec_path: Path, text: str, gold: str, right: bool
) -> None:
    item = Item("x", text, gold)
    assert execute(item, cafe_spec_path, cafe_reader.parser, cafe_reader) is right
