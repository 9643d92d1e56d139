"""More constructs fixed against the VEIL failures (continued from test_constructs_clauses.py).

Each case states a rule of English with made-up sentences, next to a counter-example where the rule
must not fire.
"""

from __future__ import annotations

import pytest
from compact import tree

from lingua_bt.pipeline import parse_json


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "no need to V" is an instruction not to do it, like "do not V"
        ("no need to wash the cups", 'Not(Subtree("wash", "cup"))'),
        ("there's no need to move the chair", 'Not(Subtree("move", "chair"))'),
        ("you don't need to open the box", 'Not(Subtree("open", "box"))'),
        # counter-example: "you need to V" is the instruction itself
        ("you need to open the box", 'Subtree("open", "box")'),
    ],
)
def test_no_need_to_is_a_negated_instruction(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a sensing wrapper around a condition checks the condition, like "check if"
        ("look to see if the mug is empty", 'Assert("mug", "empty")'),
        ("check whether the stove is off", 'Assert("stove", "off")'),
        ("check to see if the lamp is on", 'Assert("lamp", "on")'),
        ("check to see where the plates are dirty", 'Assert("plate", "dirty")'),
        (
            "see if the door is open , then close it",
            'Sequence(Assert("door", "open"), Subtree("close", "door"))',
        ),
        # counter-examples: "look"/"see"/"check" with an object stay tasks
        ("check the stove", 'Subtree("check", "stove")'),
        ("look at the mug", 'Subtree("look_at", "mug")'),
    ],
)
def test_sensing_wrappers_check_a_condition(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "wait DURATION for X to V": the awaited event, bounded by the duration, read like
        # "wait for X to V for DURATION"
        (
            "wait ten minutes for the soup to cool",
            'ForDuration("600", Until(Assert("soup", "cooling"), Subtree("wait")))',
        ),
        (
            "wait a few minutes for the water to boil , then add the pasta",
            'Sequence(ForDuration("180", Until(Assert("water", "boiling"), Subtree("wait"))), '
            'Subtree("add", "pasta"))',
        ),
        # counter-examples: a plain duration, and "wait for" an object
        ("wait ten minutes", 'ForDuration("600", Subtree("wait"))'),
        ("wait for the bus", 'Subtree("wait_for", "bus")'),
    ],
)
def test_wait_with_a_duration_for_an_event(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_the_timed_wait_matches_the_duration_after_the_event() -> None:
    assert tree("wait ten minutes for the soup to cool") == tree(
        "wait for the soup to cool for ten minutes"
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # two phrases joined by "and"/"or": the second repeats the task with the other phrase
        (
            "set the vase near the window and near the door",
            'Sequence(Subtree("set_near", "vase", "window"), Subtree("set_near", "vase", "door"))',
        ),
        (
            "put the mug on the shelf or on the desk",
            'Selector(Subtree("put_on", "mug", "shelf"), Subtree("put_on", "mug", "desk"))',
        ),
        # the object keeps its own "of" phrase, not the first task's place
        (
            "pour the cup of tea into the bowl and into the sink",
            'Sequence(Subtree("pour_in", "tea", "bowl"), Subtree("pour_in", "tea", "sink"))',
        ),
        # a repeated particle with its object reads like the first clause
        (
            "turn on the lamp and on the radio",
            'Sequence(Subtree("turn_on", "lamp"), Subtree("turn_on", "radio"))',
        ),
        # counter-example: "and" before a verb starts an ordinary task
        (
            "put the mug on the shelf and wash it",
            'Sequence(Subtree("put_on", "mug", "shelf"), Subtree("wash", "mug"))',
        ),
    ],
)
def test_phrases_joined_by_and_repeat_the_task(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_phrase_alone_is_not_a_task() -> None:
    # gapping needs a task before it: a bare phrase stays an error, with a message
    out = parse_json("on the table")
    assert not out["ok"]
    assert out["error"]["message"].startswith("Sorry")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a free relative names a person by what they do, like "a person who"
        ("hand the towel to whoever needs it", 'Subtree("hand_to", "towel", "person")'),
        ("bring the bowl to whomever is eating", 'Subtree("bring_to", "bowl", "person")'),
        ("give the mug to who is thirsty", 'Subtree("give_to", "mug", "person")'),
        # ... and with its clause unsaid, still a person
        (
            "serve the tea to whoever , then sit",
            'Sequence(Subtree("serve_to", "tea", "person"), Subtree("sit"))',
        ),
        # counter-example: an ordinary relative clause keeps its noun
        ("give the mug to the man who wants it", 'Subtree("give_to", "mug", "man")'),
    ],
)
def test_free_relatives_name_a_person(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_free_relative_keeps_its_clause_as_a_relation() -> None:
    out = parse_json("give the mug to whoever wants it")
    person = out["frame"]["args"][1]
    assert [r["preposition"] for r in person["relations"]] == ["want"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a statement of what there is, before an instruction, only introduces its objects
        ("there is tea in the pot ; pour that", 'Subtree("pour", "tea")'),
        ("there are plates on the desk , wash them", 'Subtree("wash", "plate")'),
        (
            "there is a towel in the drawer , so bring it to me",
            'Subtree("bring_to", "towel", "me")',
        ),
        # counter-example: inside a condition "there is" is tested, not a scene
        (
            "if there is tea in the pot , pour it",
            'Selector(Inverter(Assert("tea", "in", "pot")), Subtree("pour", "tea"))',
        ),
    ],
)
def test_a_scene_before_an_instruction(text: str, expected: str) -> None:
    assert tree(text) == expected


def test_a_scene_is_only_at_the_start() -> None:
    # "once there is ..." is a condition; it must not become a scene that drops the condition
    out = parse_json("once there is steam and smoke , turn off the oven")
    assert not out["ok"] or "When" in str(out["tree"])


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # after "and", a WordNet noun compound outweighs a barely attested verb reading of its
        # first word ("to ginger": to spice up): the compound continues the list of objects
        (
            "bring the lemonade and ginger beer to the desk",
            'Sequence(Subtree("bring_to", "lemonade", "desk"), '
            'Subtree("bring_to", "ginger beer", "desk"))',
        ),
        (
            "put the cookies and ginger snaps in the jar",
            'Sequence(Subtree("put_in", "cookie", "jar"), Subtree("put_in", "ginger snap", "jar"))',
        ),
        (
            "grab the bowl or ginger ale",
            'Selector(Subtree("grab", "bowl"), Subtree("grab", "ginger ale"))',
        ),
        # counter-examples: a verb attested in use keeps its own clause, compound or not
        (
            "put the pot down and water plants",
            'Sequence(Subtree("put_down", "pot"), Subtree("water", "plant"))',
        ),
        (
            "open the door and jam the window",
            'Sequence(Subtree("open", "door"), Subtree("jam", "window"))',
        ),
    ],
)
def test_a_compound_continues_a_list_over_a_rare_verb(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "do not" goes to the tasks, inside what says when or for how long
        (
            "don't vacuum while the dog is asleep",
            'While(Assert("dog", "asleep"), Not(Subtree("vacuum")))',
        ),
        ("never open the gate for an hour", 'ForDuration("3600", Not(Subtree("open", "gate")))'),
        (
            "do not ring the bell when the baby sleeps",
            'When(Assert("baby", "sleeping"), Not(Subtree("ring", "bell")))',
        ),
        ("don't touch the lamp", 'Not(Subtree("touch", "lamp"))'),
    ],
)
def test_a_prohibition_is_of_the_tasks(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    "text", ["don't knock twice", "do not ring the bell forever", "never clap three times"]
)
def test_a_prohibited_count_is_refused_not_guessed(text: str) -> None:
    out = parse_json(text)
    assert not out["ok"] and out["tree"] is None
    assert "instead" in out["error"]["message"]


@pytest.mark.parametrize(
    "text",
    [
        "quit whatever you are doing",
        "quit whatever you're doing",
        "cancel all of it",
        "please halt everything",
        "abort your task",
        "stop doing that",
        "robot , cancel what you are doing",
    ],
)
def test_cancelling_what_is_running(text: str) -> None:
    out = parse_json(text)
    assert out["ok"] and out["tree"] is None
    assert out["frame"]["dialogue"] == "cancel"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a cancel verb with any other object is a task
        ("stop the blender", 'Subtree("stop", "blender")'),
        ("halt the conveyor", 'Subtree("halt", "conveyor")'),
        ("wash the cup and then stop", 'Sequence(Subtree("wash", "cup"), Subtree("stop"))'),
    ],
)
def test_a_cancel_verb_with_a_thing_is_a_task(text: str, expected: str) -> None:
    assert tree(text) == expected


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # "A by B-ing": the means are the steps, done first; B's pronouns mean A's things
        (
            "make a salad by chopping the lettuce",
            'Sequence(Subtree("chop", "lettuce"), Subtree("make", "salad"))',
        ),
        (
            "brew tea by pouring hot water into the pot",
            'Sequence(Subtree("pour_in", "water", "pot"), Subtree("brew", "tea"))',
        ),
        (
            "heat the soup by putting it in the microwave",
            'Sequence(Subtree("put_in", "soup", "microwave"), Subtree("heat", "soup"))',
        ),
        # a purpose is the step after the action (docs/notation.md says why)
        (
            "put the plate in the dishwasher to clean it",
            'Sequence(Subtree("put_in", "plate", "dishwasher"), Subtree("clean", "plate"))',
        ),
        (
            "go to the garden in order to water the roses",
            'Sequence(Subtree("go_to", "garden"), Subtree("water", "rose"))',
        ),
        # counter-example: "by" before a place is a preposition
        ("stand by the door", 'Subtree("stand_by", "door")'),
    ],
)
def test_means_and_purpose(text: str, expected: str) -> None:
    assert tree(text) == expected
