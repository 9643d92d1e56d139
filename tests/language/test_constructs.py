"""One test per construct fixed against the VEIL gold set (docs/notation.md conventions).

Each case is a construct, written with other words than the corpus sentences it came from.
"""

from __future__ import annotations

import pytest
from compact import tree

from lingua_bt import frames as F
from lingua_bt.language.parser import parse


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # an attested adjective before a noun modifies it (dropped), not a noun-noun compound
        ("heat the instant noodles", 'Subtree("heat", "noodle")'),
        ("light the front left burner", 'Subtree("light", "burner")'),
        # ... but a rarely-adjective word stays part of the compound, and WordNet compounds stay
        ("take the vanilla syrup", 'Subtree("take", "vanilla syrup")'),
        ("wipe the coffee table", 'Subtree("wipe", "coffee table")'),
    ],
)
def test_adjective_versus_noun_modifier(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a with-verb keeps its "with" phrase even when another PP could take it
        ("fill the bucket with water at the tap", 'Subtree("fill_with", "bucket", "water")'),
        # source and destination: the destination is the verb's, the source describes the object
        ("move the plates from the shelf into the box", 'Subtree("move_in", "plate", "box")'),
    ],
)
def test_attachment_of_with_and_of_sources(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("carry the tray over to the sofa", 'Subtree("carry_to", "tray", "sofa")'),
        ("take the rubbish outside", 'Subtree("take_outside", "rubbish")'),
        ("stack the plates together on the shelf", 'Subtree("stack_on", "plate", "shelf")'),
        ("put them in the box one at a time", 'Subtree("put_in", "them", "box")'),
    ],
)
def test_path_particles_and_manner_adjuncts(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_destination_after_an_earlier_object_is_not_a_phrasal_particle() -> None:
    assert tree("grab the kettle , rinse it , set on the stove") == (
        'Sequence(Subtree("grab", "kettle"), Subtree("rinse", "kettle"), '
        'Subtree("set_on", "kettle", "stove"))'
    )
    # a phrasal verb of a complete-object verb keeps its particle
    assert tree("put the pan in the oven and turn on the oven") == (
        'Sequence(Subtree("put_in", "pan", "oven"), Subtree("turn_on", "oven"))'
    )
    # with nothing named before, "put on" is the phrasal verb
    assert tree("put on the hat") == 'Subtree("put_on", "hat")'


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a clause-initial verb's "of" takes a whole list ("dispose of"), a noun's does not
        ("get rid of the cans and the jars", None),
        (
            "dispose of the cans and the jars",
            'Sequence(Subtree("dispose_of", "can"), Subtree("dispose_of", "jar"))',
        ),
        (
            "take a bag of nuts and a cup",
            'Sequence(Subtree("take", "nut"), Subtree("take", "cup"))',
        ),
        # "from inside" is a source
        ("lift the plate from inside the oven", 'Subtree("lift_from", "plate", "oven")'),
        # a fused phrasal verb at the start of a clause
        ("pickup the towels", 'Subtree("pick_up", "towel")'),
        # a stranded locative preposition at the end of a clause adds nothing
        (
            "open the oven , take the tray inside",
            'Sequence(Subtree("open", "oven"), Subtree("take", "tray"))',
        ),
        # serial "go"/"come" before a verb is not written
        ("go fetch the newspaper", 'Subtree("fetch", "newspaper")'),
        ("go to the door", 'Subtree("go_to", "door")'),
        # "A by B-ing": B first
        (
            "open the window by pushing the latch",
            'Sequence(Subtree("push", "latch"), Subtree("open", "window"))',
        ),
    ],
)
def test_prepositional_verbs_serial_verbs_and_means(text: str, expected: str | None) -> None:
    if expected is None:  # only that it parses to a tree
        assert tree(text)
    else:
        assert tree(text) == expected


def test_conjoined_subjects_and_purpose_clauses_build_one_check_per_item() -> None:
    from lingua_bt import frames as F
    from lingua_bt.language.parser import parse

    frame = parse("if the jar and the tin are empty , refill them").frame
    assert isinstance(frame, F.If)
    cond = frame.condition
    assert isinstance(cond, F.Sequence)
    assert [c.subject.noun for c in cond.children] == ["jar", "tin"]  # type: ignore[attr-defined]
    # "A so that C": the action, then the goal; a pronoun for a set checks each item
    frame = parse("push the boxes and crates so that they are by the door").frame
    assert isinstance(frame, F.Sequence)
    checks = [c for c in frame.children if isinstance(c, F.Assertion)]
    # each check keeps the pronoun it was said with, resolved to its own item
    assert all(isinstance(c.subject, F.Anaphora) for c in checks)
    assert [c.subject.resolved.noun for c in checks] == ["box", "crate"]  # type: ignore[attr-defined,union-attr]
    assert all(c.property["preposition"] == "by" for c in checks)
    # a plural subject's base-form verb is a condition too
    frame = parse("turn the lamps so the shades face the wall").frame
    assert isinstance(frame, F.Sequence)
    assert isinstance(frame.children[-1], F.Assertion)
    # "make sure" of a single subject stays one goal assertion
    frame = parse("make sure the lamp is next to the sofa").frame
    assert isinstance(frame, F.Assertion) and frame.property["preposition"] == "next_to"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # an aspect verb ("begin", "start") or "learn how to" wraps the task: only the task
        ("start washing the dishes", 'Subtree("wash", "dish")'),
        ("learn how to sit on the sofa", 'Subtree("sit_on", "sofa")'),
        ("start the blender", 'Subtree("start", "blender")'),  # still an ordinary verb
        # "in the middle of" is one preposition
        ("set the vase in the middle of the desk", 'Subtree("set_in_middle_of", "vase", "desk")'),
        # a WordNet compound whose first word is not a noun is adjective + noun: the head only
        ("eat the fried egg", 'Subtree("eat", "egg")'),
        # a gerund right before its noun is a noun modifier (a compound)
        ("wipe the dining table", 'Subtree("wipe", "dining table")'),
        ("put the mug on the serving tray", 'Subtree("put_on", "mug", "serving tray")'),
    ],
)
def test_wrappers_multiword_prepositions_and_modifiers(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a reduced passive relative describes its noun; a following PP is still the verb's
        (
            "put the jar filled with beans on the shelf",
            'Subtree("put_on", "jar", "shelf")',
        ),
        (
            "move the box marked with tape and the lamp to the door",
            'Sequence(Subtree("move_to", "box", "door"), Subtree("move_to", "lamp", "door"))',
        ),
        # "wait for X to V": wait until the event holds
        (
            "wait for the soup to cool",
            'Until(Assert("soup", "cooling"), Subtree("wait"))',
        ),
        ("wait for the bus", 'Subtree("wait_for", "bus")'),
        # a floating quantifier after a pronoun is not a second object
        (
            "take the plates and stack them all in the sink",
            'Sequence(Subtree("take", "plate"), Subtree("stack_in", "plate", "sink"))',
        ),
    ],
)
def test_reduced_relatives_awaited_events_and_floating_quantifiers(
    text: str, expected: str
) -> None:
    assert tree(text) == expected


def test_a_dialogue_word_is_not_outscored_by_a_task_reading() -> None:
    from lingua_bt import frames as F
    from lingua_bt.language.parser import ParseContext, parse

    def likes_tasks(frame: F.Frame) -> float:
        return 5.0 if isinstance(frame, F.Task) else 0.0

    assert isinstance(parse("stop", ParseContext(scorer=likes_tasks)).frame, F.Cancel)
    kettle = parse("stop the kettle", ParseContext(scorer=likes_tasks)).frame
    assert isinstance(kettle, F.Task) and kettle.verb == "stop"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a bare clause of a word that is a noun as much as a verb is one more list item
        (
            "throw out the milk and coke",
            'Sequence(Subtree("throw_out", "milk"), Subtree("throw_out", "coke"))',
        ),
        (
            "throw away the can and waste",
            'Sequence(Subtree("throw_away", "can"), Subtree("throw_away", "waste"))',
        ),
        # a destination verb wants its destination: the list runs on to it
        (
            "place the mugs , plates , and chip bowl on the shelf",
            'Sequence(Subtree("place_on", "mug", "shelf"), Subtree("place_on", "plate", "shelf"),'
            ' Subtree("place_on", "chip bowl", "shelf"))',
        ),
        # a clause-final word after a PP is a new task with its object unsaid
        (
            "pour the soup into the pot and boil",
            'Sequence(Subtree("pour_in", "soup", "pot"), Subtree("boil", "soup"))',
        ),
        (
            "set the bread on the tray and toast",
            'Sequence(Subtree("set_on", "bread", "tray"), Subtree("toast", "bread"))',
        ),
        # right-node raising: a bare transitive verb shares the next clause's object ...
        (
            "rinse and dry the glasses",
            'Sequence(Subtree("rinse", "glass"), Subtree("dry", "glass"))',
        ),
        # ... but waiting and control words take none
        (
            "wait and pick up the cup",
            'Sequence(Subtree("wait"), Subtree("pick_up", "cup"))',
        ),
        ("stop and pick up the cup", 'Sequence(Subtree("stop"), Subtree("pick_up", "cup"))'),
    ],
)
def test_noun_or_verb_after_and_and_shared_objects(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a distance before a place phrase refines the place and is dropped
        (
            "move the lamp 3 feet in front of the sofa",
            'Subtree("move_in_front_of", "lamp", "sofa")',
        ),
        ("push the chair two inches behind the desk", 'Subtree("push_behind", "chair", "desk")'),
        # a bound before a duration is dropped, the duration kept
        (
            "stir the soup for no more than 2 minutes",
            'ForDuration("120", Subtree("stir", "soup"))',
        ),
        ("bake the bread for at least 10 minutes", 'ForDuration("600", Subtree("bake", "bread"))'),
    ],
)
def test_distances_and_duration_bounds(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # an apparatus verb's pronoun is where the last clause put things ...
        (
            "put the bread in the toaster and start it",
            'Sequence(Subtree("put_in", "bread", "toaster"), Subtree("start", "toaster"))',
        ),
        # ... not a source, and other verbs keep the direct object
        (
            "take the book from the shelf and open it",
            'Sequence(Subtree("take_from", "book", "shelf"), Subtree("open", "book"))',
        ),
        (
            "put the cup on the table and fill it with water",
            'Sequence(Subtree("put_on", "cup", "table"), Subtree("fill_with", "cup", "water"))',
        ),
        # an amount ("three spoons of sugar") is "it" too
        (
            "put three spoons of sugar into the mug , then pour milk over it",
            'Sequence(Subtree("put_in", "sugar", "mug"), Subtree("pour_over", "milk", "sugar"))',
        ),
        # a bare "some"/"any" refers like a pronoun
        (
            "take the rice out of the bag and scoop some into the pot",
            'Sequence(Subtree("take_out_of", "rice", "bag"), Subtree("scoop_in", "rice", "pot"))',
        ),
        ("get some", 'Subtree("get", "some")'),
        # a bare "both" is the two objects the last clause named
        (
            "plug the lamp into the socket and switch both on",
            'Sequence(Subtree("plug_in", "lamp", "socket"), Subtree("switch_on", "lamp"),'
            ' Subtree("switch_on", "socket"))',
        ),
        (
            "pick up the cup and the plate and wash both",
            'Sequence(Subtree("pick_up", "cup"), Subtree("pick_up", "plate"),'
            ' Subtree("wash", "cup"), Subtree("wash", "plate"))',
        ),
        ("take both", 'Subtree("take", "both")'),
    ],
)
def test_pronouns_amounts_and_partitives(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "switched on" is the state "on"; other participles stay themselves
        ("make sure the lamp is switched on", 'Assert("lamp", "on")'),
        (
            "if the cup is picked up , put it down",
            'Selector(Inverter(Assert("cup", "picked")), Subtree("put_down", "cup"))',
        ),
        # a chain of modifiers after a determiner; a noun-noun compound stays
        ("switch off the back right lamp", 'Subtree("switch_off", "lamp")'),
        ("arrange the food on the center table", 'Subtree("arrange_on", "food", "center table")'),
        # a particle right after a verb that takes no destination is phrasal
        (
            "after the pasta is boiling , toggle off the left burner",
            'When(Assert("pasta", "boiling"), Subtree("toggle_off", "burner"))',
        ),
        # adjective + noun: the head alone, unless WordNet knows the whole as its own word
        ("fill the pot with hot water", 'Subtree("fill_with", "pot", "water")'),
        ("pour cold water into the glass", 'Subtree("pour_in", "water", "glass")'),
        ("grill the hot dog", 'Subtree("grill", "hot dog")'),
    ],
)
def test_states_modifier_chains_phrasal_particles_and_compounds(text: str, expected: str) -> None:
    assert tree(text) == expected


# --- yes/no questions and polite requests ----------------------------------------------------
def _frame(text: str) -> F.Frame:
    result = parse(text)
    assert result.frame is not None, result.error
    return result.frame


def test_inverted_copula_is_a_yes_no_question_about_the_assertion() -> None:
    for text, prop in [
        ("is the box red?", {"adjective": "red"}),
        ("are the cups full", {"adjective": "full"}),
    ]:
        q = _frame(text)
        assert isinstance(q, F.Question) and q.kind == "yesno"
        assert isinstance(q.task, F.Assertion) and not q.task.told and q.task.property == prop
    q = _frame("is the cup on the shelf?")
    assert isinstance(q, F.Question) and q.task.property["preposition"] == "on"  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("text", "noun", "adjectives"),
    [
        ("is there a yellow mug in the sink?", "mug", ("yellow",)),
        ("is there soup in the pot?", "soup", ()),
    ],
)
def test_is_there_asks_whether_the_thing_is_where_it_is_said(
    text: str, noun: str, adjectives: tuple[str, ...]
) -> None:
    """The existential "there" is the question's form: every word of the rest is its content."""
    q = _frame(text)
    assert isinstance(q, F.Question) and q.kind == "yesno", q
    assert isinstance(q.task, F.Assertion) and q.task.property["preposition"] == "in"
    assert (q.task.subject.noun, q.task.subject.adjectives) == (noun, adjectives)  # type: ignore[union-attr]


def test_do_you_see_asks_whether_the_sensing_task_succeeds() -> None:
    q = _frame("do you see a ball?")
    assert isinstance(q, F.Question) and q.kind == "yesno"
    assert isinstance(q.task, F.Task) and q.task.verb == "see"


def test_can_you_is_a_polite_request() -> None:
    task = _frame("can you pick up the ball?")
    assert isinstance(task, F.Task) and task.name == "pick_up"
    assert not isinstance(_frame("do the same to the cup"), F.Question)


def test_yes_no_questions_round_trip_through_the_contract() -> None:
    q = _frame("is the box red?")
    assert F.frame_from_dict(q.to_dict()) == q
    assert q.to_dict()["name"] == "ask_yes_no"
