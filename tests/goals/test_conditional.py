"""Conditional requests: the condition is a test of the world, never a goal to achieve.

``lingua goal`` writes a conditional in the spec's syntax as the café demonstrations do (the
condition conjoined: ``C & A``); the robot that acts (``in_world``) tests the condition now and
asks only for the main clause's effects, or for nothing, saying why.
"""

from __future__ import annotations

import pytest

from lingua_bt import messages
from lingua_bt.dialogue.requests import GoalReader
from lingua_bt.goals.derive import GoalContext
from lingua_bt.language.parser import ParseContext

pytestmark = pytest.mark.usefixtures("cafe_spec_path")
ELSE = " " + messages.anything_else()


def acted(reader: GoalReader, text: str) -> str:
    """The goal the acting robot takes on, or "! " and what it says instead."""
    parsed = reader.parser.parse(text, ParseContext(names=reader.domain.nouns()))
    assert parsed.frame is not None, text
    result = reader.derive_frame(parsed.frame, GoalContext(), text, in_world=True)
    if result.goal is not None:
        return str(result.goal)
    return "! " + " ".join(result.said or (result.error.message,))  # type: ignore[union-attr]


@pytest.mark.parametrize(
    "text, expected",
    [
        (
            "unless the blinds are drawn, switch the strip light on",
            "~Closed_Curtain & Active_TubeLight",
        ),
        # ~C & C: what holds at the end
        ("if the chairs are messy, tidy them up", "IsClean_Chairs"),
        ("if the AC is running, shut the blinds", "Active_AC & Closed_Curtain"),
    ],
)
def test_lingua_goal_writes_the_condition_conjoined(goal_of, text: str, expected: str) -> None:  # type: ignore[no-untyped-def]
    assert goal_of(text) == expected


@pytest.mark.parametrize(
    "text, answer",
    [
        ("if it is raining, shut the blinds", "! I can't tell whether it is raining." + ELSE),
        ("pull the blinds unless it's windy", "! I can't tell whether it is windy." + ELSE),
        (
            "if the floor is slippery, mop it",
            "! I can't tell whether the floor is slippery." + ELSE,
        ),
    ],
)
def test_a_condition_the_world_cannot_check_is_said_never_made_a_goal(
    goal_of,
    text: str,
    answer: str,  # type: ignore[no-untyped-def]
) -> None:
    assert goal_of(text) == answer


def test_a_state_asked_for_that_the_world_cannot_say_is_still_refused_as_a_goal(
    goal_of,  # type: ignore[no-untyped-def]
) -> None:
    answer = goal_of("make sure the floor is slippery")
    assert answer.startswith("! I can't make the floor slippery.")


def test_the_acting_robot_tests_the_condition_in_the_world(cafe_reader: GoalReader) -> None:
    # the café starts with the hall light off and the curtain open
    light = acted(cafe_reader, "if the hall light is off, put the tube light on")
    assert light == "Active_TubeLight"
    assert acted(cafe_reader, "if the hall light is on, put the tube light on") == (
        "! The hall light isn't on, so I didn't put the tube light on."
    )
    assert acted(cafe_reader, "unless the blinds are open, switch the AC on") == (
        "! The blinds are open, so I didn't switch the ac on."
    )
    assert acted(cafe_reader, "if the hall light is on, open the curtain, or else close it") == (
        "Closed_Curtain"
    )
    assert acted(cafe_reader, "if it is sunny, shut the blinds").startswith(
        "! I can't tell whether it is sunny."
    )
