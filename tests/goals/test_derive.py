"""Goals derived from frames through the methods' effects: the café's requests, sentence by
sentence (made up here, not from the benchmark sets), and a domain without a vocabulary."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from lingua_bt import messages
from lingua_bt.domains.bell import Bell
from lingua_bt.goals.derive import Deriver, GoalContext
from lingua_bt.language.parser import parse
from lingua_bt.memory.registry import MethodRegistry

pytestmark = pytest.mark.usefixtures("cafe_spec_path")
Goal = Callable[..., str]


@pytest.mark.parametrize(
    "text, expected",
    [
        # a method's effects, its arguments grounded against its typed parameters
        ("carry the cake over to table three", "On_Cake_Table3"),
        ("fetch me the newspaper", "Holding_Newspaper"),
        ("head to the merch zone", "RobotNear_MerchZone"),
        ("brew some coffee", "Exists_Coffee"),
        ("mop the floor", "IsClean_Floor"),
        ("switch the hall light on", "Active_HallLight"),
        ("pull the blinds", "Closed_Curtain"),
        ("turn the air conditioner up", "~Low_ACTemperature"),  # the AC stands for its control
        # structure: what holds at the end, choices, conditions, negations
        ("grab the tray and set it on bar 2", "On_Tray_Bar2"),
        ("take a banana or an orange to the lounge", "On_Banana_LoungeArea | On_Orange_LoungeArea"),
        (
            "if the hall light is off, put the tube light on",
            "~Active_HallLight & Active_TubeLight",
        ),
        ("do not turn off the strip light", "Active_TubeLight"),
        ("stay away from the merch zone", "~RobotNear_MerchZone"),
        ("switch off every light", "~Active_TubeLight & ~Active_HallLight"),
        ("turn on a light", "Active_TubeLight | Active_HallLight"),
        # conditions stated as goals
        ("make sure the blinds are open", "~Closed_Curtain"),
        ("check that every chair is neat", "IsClean_Chairs"),
        ("ensure that the cake is on the third table", "On_Cake_Table3"),
        # a place a thing is taken off or from: where it leaves, never where it goes
        ("please take the tray off table 3", "~On_Tray_Table3"),
        ("clear the mugs off the high seats", "~On_Mugs_HighSeats"),
        ("fetch the mug from bar 2", "Holding_Mug"),
        # an order: a noun phrase said for someone, with no "please"
        ("two sandwiches for the vip lounge", "On_Sandwiches_VIPLounge"),
        ("an apple or a banana for quiet table 7", "On_Apple_QuietTable7 | On_Banana_QuietTable7"),
        # closers of time that ask for nothing more
        ("wait by the entrance for the time being", "RobotNear_Entrance"),
        ("switch on the hall light when you are finished", "Active_HallLight"),
        ("could I trouble you for a banana?", "Holding_Banana"),
        # "A to P, or B": B another thing for P, or another place, by what it names
        (
            "put the mug on window table 6, or perhaps a teacup",
            "On_Mug_WindowTable6 | On_Teacup_WindowTable6",
        ),
        (
            "take the kettle to the second bar, or else the counter",
            "On_Kettle_Bar2 | On_Kettle_Bar",
        ),
        ("fetch me a glass, or else a mug", "Holding_Glass | Holding_Mug"),
        # "or else" before a verb is still the other branch of a condition
        (
            "if the hall light is on, open the curtain, or else close it",
            "(Active_HallLight & ~Closed_Curtain) | (~Active_HallLight & Closed_Curtain)",
        ),
        ("crank the aircon down a notch", "Low_ACTemperature"),
    ],
)
def test_a_request_asks_for_the_effects_of_its_method(
    goal_of: Goal, text: str, expected: str
) -> None:
    assert goal_of(text) == expected


def test_a_thing_wished_after_and_is_for_where_the_speaker_sits(goal_of: Goal) -> None:
    said = "we are at quiet table 9. may we have a kettle? and a teacup as well, thanks"
    assert goal_of(said) == "On_Kettle_QuietTable9 & On_Teacup_QuietTable9"


def test_where_the_speaker_sits_carries_over(goal_of: Goal) -> None:
    context = GoalContext()
    assert goal_of("we are at window table 6", context).startswith("! Noted")
    assert goal_of("bring us a cake", context) == "On_Cake_WindowTable6"
    assert goal_of("bring us a cake") == "Holding_Cake"  # a fresh context: no table known


def test_a_kind_of_thing_the_cafe_has_is_that_thing(goal_of: Goal) -> None:
    # WordNet: an espresso is a coffee, tea a drink (the café's "Drink"), crisps are chips
    assert goal_of("bring me an espresso") == "Holding_Coffee"
    assert goal_of("bring me a cup of tea") == "Holding_Drink"
    assert goal_of("put the crisps on the counter") == "On_Chips_Bar"


def test_a_phrase_of_place_on_the_object_is_the_destination(goal_of: Goal) -> None:
    # the parser reads "at the seventh table" as describing the water: the method needs a place
    assert goal_of("could you provide some spring water at the seventh table") == (
        "On_SpringWater_QuietTable7"
    )


ELSE = " " + messages.anything_else()


@pytest.mark.parametrize(
    "text, answer",
    [
        ("take the cake to the table", "! Which table do you mean: table 1, table 2 or table 3?"),
        ("it is dim in here", "! Shall I turn on a light?"),
        ("the chairs are filthy", "! Shall I clean the chairs?"),
        (
            "it is noisy in here",
            "! I'm sorry, that is not something I can change." + ELSE,
        ),
        (
            "juggle the oranges",
            "! I don't know how to juggle the oranges." + ELSE,
        ),
        (
            "bring me a cup of cocoa and a kipper",
            "! I can't bring that: there is no kipper here." + ELSE,
        ),
        ("thank you", "! You're welcome."),
        ("thanks, that was delicious", "! You're welcome."),
    ],
)
def test_no_goal_is_answered_with_a_reason_and_a_question(
    goal_of: Goal, text: str, answer: str
) -> None:
    assert goal_of(text) == answer


def test_a_domain_without_a_vocabulary_derives_by_method_labels() -> None:
    bell = Bell()
    methods = MethodRegistry(bell.primitives())
    frame = parse("ring the bell and unlock your brakes").frame
    assert frame is not None
    request = Deriver(methods, bell.kb).request(frame)
    assert str(request.goal) == "rung_bell & ~locked_brakes"


@pytest.mark.parametrize(
    "text, expected",
    [
        # two deliveries in one clause, the verb left out of the second (the grammar may read
        # the second thing as one of the first's places, or as a place of a place)
        (
            "carry the kettle to the high seats and the teacup to quiet table 9",
            "On_Kettle_HighSeats & On_Teacup_QuietTable9",
        ),
        (
            "pop the straws on bar 2 and the spoon on the coffee area",
            "On_Straw_Bar2 & On_Spoon_CoffeeStation",
        ),
        # "see to it that S" is "make sure S"
        ("please see to it that the strip light is off", "~Active_TubeLight"),
        # a noun of doing, wished for a place, is that doing to the place
        ("the floor could do with a scrub", "IsClean_Floor"),
        ("give table 1 a wipe, please", "IsClean_Table1"),
        ("table 3 could do with a water", "On_Water_Table3"),  # water is a thing here
    ],
)
def test_requests_said_in_other_words(goal_of: Goal, text: str, expected: str) -> None:
    assert goal_of(text) == expected


@pytest.mark.parametrize(
    "text, missing",
    [
        ("bring me a doughnut", "doughnut"),  # a kind of cake two steps down: not stocked
        ("a brioche for the lounge, please", "brioche"),
        ("could I get a bagel", "bagel"),
    ],
)
def test_a_kind_of_an_item_two_steps_down_is_a_thing_the_cafe_lacks(
    goal_of: Goal, text: str, missing: str
) -> None:
    assert goal_of(text) == f"! I can't bring that: there is no {missing} here." + ELSE


def test_a_fixed_thing_is_named_by_its_own_words_only(goal_of: Goal) -> None:
    # a latte (made to order) may be two steps down; a sofa is a seat, not the café's chairs;
    # the counter is the bar, which is no furniture to clean, not a table through WordNet
    assert goal_of("a latte for table 2") == "On_Coffee_Table2"
    assert goal_of("hoover the sofa").startswith("! I can't hoover that.")
    assert goal_of("wipe down the counter").startswith("! I can't wipe that.")


@pytest.mark.parametrize(
    "text, expected",
    [
        # "everything" and a kind of the spec's: each fixed thing the method takes
        ("could you turn everything off", "~Active_AC & ~Active_TubeLight & ~Active_HallLight"),
        ("switch every appliance on", "Active_AC & Active_TubeLight & Active_HallLight"),
        # standing in a place blocks it
        ("be careful not to obstruct the way in", "~RobotNear_Entrance"),
        # a precaution says why, no state to reach
        ("draw the blinds in case the sun comes out", "Closed_Curtain"),
        ("ensure the strip light is on just in case", "Active_TubeLight"),
        ("ensure there is water ready in case a customer asks", "Exists_Water"),
    ],
)
def test_universals_constraints_and_precautions(goal_of: Goal, text: str, expected: str) -> None:
    assert goal_of(text) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # "X for P, or perhaps Y": Y another thing for P, past the "me" of the wish
        (
            "a yogurt for quiet table 7, or maybe a banana",
            "On_Yogurt_QuietTable7 | On_Banana_QuietTable7",
        ),
        # a word read as another's plural ("cola" of "colon") is the word said, where only it
        # is a thing one serves
        ("may I have two colas", "Holding_Softdrink"),
        # an adverb inside "could do with"
        ("the chairs could definitely do with a clean", "IsClean_Chairs"),
    ],
)
def test_choices_plurals_and_wishes(goal_of: Goal, text: str, expected: str) -> None:
    assert goal_of(text) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # a thing alone in a turn that asks for more is wished too; a story is left out
        ("A banana. And an orange.", "Holding_Banana & Holding_Orange"),
        ("Someone slipped. Could you mop the floor?", "IsClean_Floor"),
        # "would you mind not V-ing", a tag question, persistence said in words
        ("would you mind not parking by the exit?", "~RobotNear_Exit"),
        ("sweep the floor, will you?", "IsClean_Floor"),
        ("keep the curtains shut all the time", "Closed_Curtain"),
        ("a few serviettes for bar 2", "On_Tissue_Bar2"),
    ],
)
def test_turns_of_orders_and_polite_forms(goal_of: Goal, text: str, expected: str) -> None:
    assert goal_of(text) == expected


def test_the_weathers_it_is_the_one_state_its_word_can_say(goal_of: Goal) -> None:
    assert goal_of("could you make it a little warmer in here?") == "~Low_ACTemperature"
    assert goal_of("make it colder, please") == "Low_ACTemperature"
    assert goal_of("make it tidier").startswith("! I don't know what 'it' refers to.")
