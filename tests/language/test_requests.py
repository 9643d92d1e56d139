"""Requests as people make them (``language/requests``): each class of wrapping, tested on
sentences made up here, read into the frames (and tree notation) of the plain instruction."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from lingua_bt import frames as F
from lingua_bt.language.parser import ParseContext, parse
from lingua_bt.pipeline import parse_json

SCHEMA_PATH = Path(__file__).resolve().parents[3] / "shared" / "docs" / "frames.schema.json"


def tree(text: str) -> str:
    out = parse_json(text)
    assert out["ok"], (text, out["error"])
    return out["tree"] or json.dumps(out["frame"])


@pytest.mark.parametrize(
    "polite, plain",
    [
        ("could you please pick up the cup?", "pick up the cup"),
        ("would you be so kind as to open the window?", "open the window"),
        ("I was wondering if you could water the plants.", "water the plants"),
        ("I'd be grateful if you could fold the towels", "fold the towels"),
        ("kindly remember to feed the cat", "feed the cat"),
        ("would you mind closing the door?", "close the door"),
        ("do you mind turning the radio off", "turn the radio off"),
        ("Hey, um, wash the mug, thanks!", "wash the mug"),
        ("Excuse me. Could you dry the plates, if you can?", "dry the plates"),
        ("is it possible for you to sweep the porch?", "sweep the porch"),
        # closers inside a sentence, before "and" / "then"
        ("rinse the jug a little and dry it", "rinse the jug and dry it"),
        (
            "grab the lamp, if you can, and put it on the desk",
            "grab the lamp and put it on the desk",
        ),
        ("water the plants please and then feed the cat", "water the plants and then feed the cat"),
        ("fold the towels when you are done", "fold the towels"),
    ],
)
def test_politeness_around_an_instruction_is_no_part_of_it(polite: str, plain: str) -> None:
    assert tree(polite) == tree(plain)


@pytest.mark.parametrize(
    "said, meant",
    [
        ("avoid touching the vase", "do not touch the vase"),
        ("try not to wake the baby", "do not wake the baby"),
        ("please try to avoid slamming the door", "do not slam the door"),
        ("make sure not to drop the glass", "do not drop the glass"),
        ("pick up the box, but be careful not to shake it", "pick up the box and do not shake it"),
    ],
)
def test_constraints_are_negated_instructions(said: str, meant: str) -> None:
    assert tree(said) == tree(meant)


@pytest.mark.parametrize(
    "said", ["stop doing it", "please stop doing that", "stop doing this, thanks"]
)
def test_stopping_what_the_robot_is_doing_is_a_cancel_not_a_constraint(said: str) -> None:
    """The unwrapping leaves "stop" to the grammar: with what the robot is doing as its object
    (``current_activity``) it cancels that work."""
    out = parse_json(said)
    assert out["ok"] and out["tree"] is None and out["frame"]["dialogue"] == "cancel"


@pytest.mark.parametrize(
    "said",
    ["wipe the desk , so that the mugs are out of the way", "so that the rug is dry , open it"],
)
def test_an_opener_that_begins_a_connective_is_not_dropped(said: str) -> None:
    """ "so" opens a request as a discourse word, but "so that" is a purpose: the unwrapping
    leaves it to the grammar, which reads or refuses it, never reads the request without it."""
    out = parse_json(said)
    assert not out["ok"] and "'so'" in out["error"]["message"]


@pytest.mark.parametrize(
    "said, meant",
    [
        ("either wipe the desk or dust the shelf", "wipe the desk or dust the shelf"),
        ("fetch the stapler, or perhaps the tape", "fetch the stapler or the tape"),
        ("can you either open the door or ring the bell?", "open the door or ring the bell"),
    ],
)
def test_choices_keep_only_their_alternatives(said: str, meant: str) -> None:
    assert tree(said) == tree(meant)


@pytest.mark.parametrize(
    "wish, meant",
    [
        ("I'd like a towel", "bring me a towel"),
        ("can I have the remote, please?", "bring me the remote"),
        ("we'd love a blanket on the sofa", "bring me a blanket on the sofa"),
        ("I'd like the window open", "make sure the window is open"),
        (
            "I want the heater on and the door closed",
            "ensure the heater is on and ensure the door is closed",
        ),
        ("I'd like it painted by Monday", "paint it by monday"),
        ("I'd like the parcel delivered to the porch", "deliver the parcel to the porch"),
        ("keep the gate shut", "make sure the gate is shut"),
        ("just the newspaper, please", "bring me the newspaper"),
    ],
)
def test_wishes_are_requests_to_bring_or_to_make_so(wish: str, meant: str) -> None:
    assert tree(wish) == tree(meant)


@pytest.mark.parametrize(
    "said, noun, label",
    [
        ("go to room number three", "room", "3"),
        ("go to room no. 3", "room", "3"),
        ("go to room3", "room", "3"),
        ("go to the third room", "room", "3"),
        ("go to the 2nd shelf by the door", "shelf", "2"),
    ],
)
def test_numbered_names_keep_their_number(said: str, noun: str, label: str) -> None:
    frame = parse(said).frame
    assert isinstance(frame, F.Task), said
    place = frame.args[-1]
    assert isinstance(place, F.ObjectFrame) and (place.noun, place.label) == (noun, label)


def test_a_turn_of_sentences_is_one_sequence_with_the_topic_carried() -> None:
    frame = parse("Please wash the teapot. Then put it on the shelf. Thank you!").frame
    assert tree("Please wash the teapot. Then put it on the shelf. Thank you!") == (
        'Sequence(Subtree("wash", "teapot"), Subtree("put_on", "teapot", "shelf"))'
    )
    assert isinstance(frame, F.Sequence)
    # "it" in the second sentence is the teapot of the first, not the topic given from outside
    before = parse("put it away. then wash it.", ParseContext(topic=F.ObjectFrame("cup"))).frame
    assert tree("put it away. then wash it.") == tree("put it away and then wash it")
    assert isinstance(before, F.Sequence)


def test_a_question_inside_a_turn_of_requests_is_a_request() -> None:
    assert tree("Good evening. Could you dim the lamp? And close the blinds.") == tree(
        "dim the lamp and close the blinds"
    )


def test_a_told_fact_before_a_request_does_not_swallow_it() -> None:
    frame = parse("It's freezing in here, please shut the window.").frame
    assert isinstance(frame, F.Sequence)
    assert isinstance(frame.children[-1], F.Task) and frame.children[-1].name == "shut"


def test_a_condition_of_alternatives() -> None:
    frame = parse("If the kettle is empty or the tap is on, fill the jug.").frame
    assert isinstance(frame, F.If) and isinstance(frame.condition, F.Selector)
    assert [c.property for c in frame.condition.children] == [  # type: ignore[attr-defined]
        {"adjective": "empty"},
        {"adjective": "on"},
    ]


def test_courtesy_alone_is_a_frame_of_its_own() -> None:
    assert parse("Thanks a lot!").frame == F.Courtesy("thanks")
    assert parse("Hello there.").frame == F.Courtesy("greeting")
    assert parse("ok").frame == F.Affirmative()  # an answer, not courtesy


@pytest.mark.parametrize(
    ("text", "kind", "word"),
    [
        # (an unknown verb with an object, "blorfify the teapot", is a task to be taught)
        ("Hello. Could you blorfify?", "UnknownWord", "blorfify"),
        ("Hello there. Could you bring the teapot to the?", "Unparseable", "the"),
    ],
)
def test_an_error_in_a_rewritten_sentence_points_at_the_original_words(
    text: str, kind: str, word: str
) -> None:
    out = parse_json(text)
    assert not out["ok"] and out["error"]["kind"] == kind
    at = text.rindex(word)  # in the turn as said, not in the unwrapped sentence
    assert out["error"]["span"] == [at, at + len(word)]


def test_a_plain_sentence_is_parsed_as_before() -> None:
    # nothing to unwrap: the same frame as the grammar alone gives (no politeness, one sentence)
    assert tree("pick up the red block and put it in the bin") == (
        'Sequence(Subtree("pick_up", "block"), Subtree("put_in", "block", "bin"))'
    )


@pytest.mark.parametrize(
    "text", ["Hi! Could you water the plants? Thanks.", "avoid the stairs", "go to room 3"]
)
def test_request_frames_keep_the_contract(text: str) -> None:
    if not SCHEMA_PATH.is_file():
        pytest.skip("shared/docs/frames.schema.json is not beside the repository")
    jsonschema.validate(parse_json(text), json.loads(SCHEMA_PATH.read_text()))


@pytest.mark.parametrize(
    "said, meant",
    [
        ("ensure there's soup ready", "ensure the soup is ready"),
        (
            "check that there are towels folded and the door is shut",
            "check that the towels are folded and the door is shut",
        ),
    ],
)
def test_there_is_a_thing_in_a_state_is_the_thing_in_it(said: str, meant: str) -> None:
    assert tree(said) == tree(meant)


@pytest.mark.parametrize(
    ("text_speak", "spelled"),
    [
        ("could u open the drawer", "could you open the drawer"),
        ("can u put ur cup on the shelf", "can you put your cup on the shelf"),
        ("u should wipe the table", "you should wipe the table"),
    ],
)
def test_text_speak_u_is_you(text_speak: str, spelled: str) -> None:
    said, meant = parse_json(text_speak), parse_json(spelled)
    assert said["ok"] and said["tree"] == meant["tree"]
