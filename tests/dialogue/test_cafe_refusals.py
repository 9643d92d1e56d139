"""A café request that names a thing with "no" asks for it NOT to be so, never for the thing."""

from __future__ import annotations

import pytest
from test_cafe_dialogue import holds, play  # type: ignore[import-not-found]

pytestmark = pytest.mark.usefixtures("cafe_spec_path")


@pytest.mark.parametrize(
    ("said", "atom"),
    [
        ("no tea for table 1 please", "On_Drink_Table1"),
        ("please, no more cake on table 3", "On_Cake_Table3"),
        ("no sandwiches for table 2, thank you", "On_Sandwiches_Table2"),
    ],
)
def test_no_thing_is_a_goal_that_it_is_not_there(said: str, atom: str) -> None:
    session, lines = play([said])
    assert holds(session, "~" + atom)
    assert lines[-1].startswith("R: That's already the case: the ")
    assert " is not on the table " in lines[-1] or " are not on the table " in lines[-1]
    assert session.root.idle and not session.awaiting


def test_but_no_thing_after_an_order_is_kept_and_said() -> None:
    session, lines = play(["take a sandwich to table 2 but no cake"])
    assert holds(session, "On_Sandwiches_Table2", "~On_Cake_Table2")
    assert (
        lines[-1]
        == "R: Done: the cake is not on the table 2 and the sandwiches are on the table 2."
    )
    assert session.root.idle and not session.awaiting


def test_no_thing_already_there_is_taken_away() -> None:
    session, lines = play(["@state On_Chips_Table3", "please, no more chips on table 3"])
    assert holds(session, "~On_Chips_Table3")
    assert lines[-1] == "R: Done: the chips are not on the table 3."
    assert session.root.idle and not session.awaiting
