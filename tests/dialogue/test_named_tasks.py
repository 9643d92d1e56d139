"""Tasks named by their words ("take a break", "have a rest"): learned with the object as part of
the task, found again in the same words, after a restart and inside other lessons; a known kind
that is only absent keeps its answer. (``dialogue.named_tasks``)"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from talking import questions, talk

from lingua_bt import frames as f
from lingua_bt.dialogue.named_tasks import named_task, read_named_tasks
from lingua_bt.dialogue.script import read_script, run_script
from lingua_bt.dialogue.session import Session
from lingua_bt.domains.bell import Bell
from lingua_bt.domains.tabletop import Tabletop
from lingua_bt.language.parser import Parser
from lingua_bt.memory.method import Method, Parameter
from lingua_bt.memory.registry import MethodRegistry


@pytest.fixture(scope="module")
def parser() -> Parser:
    return Parser()


def task_of(parser: Parser, text: str) -> f.Task:
    frame = parser.parse(text).frame
    assert isinstance(frame, f.Task), frame
    return frame


@pytest.mark.parametrize(
    ("text", "label", "words"),
    [
        ("take a break", "take_break", "take a break"),
        ("have a short rest", "have_short_rest", "have a short rest"),
        ("polish the trophies", "polish_trophy", "polish the trophies"),  # verb unknown
        ("make some noise", "make_noise", "make some noise"),
    ],
)
def test_an_object_that_names_no_kind_becomes_part_of_the_task(
    parser: Parser, text: str, label: str, words: str
) -> None:
    world = Tabletop()
    named = named_task(task_of(parser, text), MethodRegistry(world.primitives()), world.kb)
    assert named is not None
    assert (named.name, named.args, named.text) == (label, (), words)


@pytest.mark.parametrize(
    "text",
    [
        "pick up the green block",  # a known kind, only absent
        "open the gripper",  # a known thing
        "polish the box",  # an unknown verb on a known thing: a lesson with a parameter
        "move to the garage",  # a known verb that is not light: "I can't see a garage."
        "go home",  # another name of a known thing
        "tidy up everything",  # any thing at all
        "walk to the gym",  # about a place, not "verb object"
        "make a playlist with loud songs",  # more than the object
        "make a cup of tea",  # an amount of something
    ],
)
def test_tasks_about_things_are_left_alone(parser: Parser, text: str) -> None:
    world = Tabletop()
    task = task_of(parser, text)
    assert named_task(task, MethodRegistry(world.primitives()), world.kb) is None


def test_a_light_verb_names_a_task_even_when_it_has_a_method(parser: Parser) -> None:
    world = Tabletop()
    registry = MethodRegistry(world.primitives())
    take = Method("take", (Parameter("x", "block"),), primitive="move_to")
    registry.add(take)
    named = named_task(task_of(parser, "take a nap"), registry, world.kb)
    assert named is not None and named.name == "take_nap"
    # a verb that is not light keeps its method (and its answer about what it cannot see)
    registry.add(Method("polish", (Parameter("x", "thing"),), primitive="move_to"))
    assert named_task(task_of(parser, "polish the trophy"), registry, world.kb) is None
    # ... unless the phrase was taught: then the same words find it
    registry.add(Method("polish_trophy", body=f.Sequence(()), learned=True))
    named = named_task(task_of(parser, "polish the trophy"), registry, world.kb)
    assert named is not None and named.name == "polish_trophy"


def test_a_kind_that_a_method_takes_is_a_kind_even_where_none_is(parser: Parser) -> None:
    world = Tabletop()
    registry = MethodRegistry(world.primitives())
    registry.add(Method("make", (Parameter("x", "ramen"),), primitive="move_to"))
    assert named_task(task_of(parser, "make the ramen"), registry, world.kb) is None
    named = named_task(task_of(parser, "make some noise"), registry, world.kb)
    assert named is not None and named.name == "make_noise"


def test_the_reading_reaches_tasks_inside_other_frames_but_not_conditions(parser: Parser) -> None:
    world = Bell()
    registry = MethodRegistry(world.primitives())
    frame = parser.parse("ring the bell and then take a break").frame
    assert frame is not None
    read = read_named_tasks(frame, registry, world.kb)
    names = [t.name for t in f.walk(read) if isinstance(t, f.Task)]
    assert names == ["ring", "take_break"]
    condition = parser.parse("when you hear a whistle ring the bell").frame
    assert condition is not None
    assert read_named_tasks(condition, registry, world.kb) == condition


def test_a_task_named_by_its_words_is_learned_without_a_parameter(tmp_path: Path) -> None:
    session = Session.open(Tabletop(), tmp_path)
    said = talk(session, "take a short break", "open the gripper", "move home", "try", "yes")
    assert said == [
        "How do I take a short break?",
        "Did I finish the task?",
        "OK, now I know how to take a short break.",
    ]
    doc = yaml.safe_load((tmp_path / "take_short_break.yaml").read_text())
    assert [m["params"] for m in doc["methods"]] == [[]]
    assert doc["methods"][0]["words"] == "take a short break"
    assert talk(session, "how do you take a short break?") == [
        "To take a short break, I open the gripper, then I move home."
    ]
    talk(session, "close the gripper")
    again = talk(session, "take a short break")
    assert not questions(again) and session.domain.kb.holds("open", "gripper")
    # inside another lesson the same words call the method: no question about it
    said = talk(session, "wipe the table", "take a short break", "close the gripper", "try")
    assert said == ["How do I wipe the table?", "Did I finish the task?"]
    talk(session, "yes")
    wipe = session.methods.overloads("wipe")[0]
    assert isinstance(wipe.body, f.Sequence)
    assert [t.name for t in wipe.body.children if isinstance(t, f.Task)] == [
        "take_short_break",
        "close",
    ]


def test_a_known_kind_that_is_absent_keeps_its_answer() -> None:
    session = Session(Tabletop())
    assert talk(session, "move to the green block") == [
        "I couldn't move to the green block: I can't see a green block."
    ]
    assert talk(session, "take the green block") == ["I don't know how to take the green block."]


# The same lessons as a dialogue script, end to end in the bell world: "finish the shift" is
# taught with a step "have a rest" that is itself taught when the try reaches it; after a restart
# both run in the same words, from another starting place, without a question.
TEACHING = """\
this is the porch
finish the shift
ring the bell
have a rest
try
drive to the porch
lock your brakes
try
yes
yes
forget how to have a rest
no
"""
AFTER_RESTART = """\
@place robot 3 3
finish the shift
unlock your brakes
have a rest
"""


def test_dialogue_script_teaches_and_reuses_tasks_named_by_their_words(tmp_path: Path) -> None:
    session = Session.open(Bell(), tmp_path)
    lines = [str(line) for line in run_script(session, read_script(TEACHING.splitlines()))]
    assert [line for line in lines if line.startswith("R:") and line.endswith("?")] == [
        "R: How do I finish the shift?",
        "R: How do I have a rest?",
        "R: Did I finish the task?",
        "R: Did I finish the task?",
        "R: I use it to finish the shift, which would stop working. "
        "Do you want me to forget how to have a rest anyway?",
    ]
    assert "R: OK, now I know how to have a rest." in lines
    assert "R: OK, now I know how to finish the shift." in lines
    assert sorted(p.name for p in tmp_path.glob("*.yaml")) == [
        "finish_shift.yaml",
        "have_rest.yaml",
    ]
    body = session.methods.overloads("finish_shift")[0].body
    assert isinstance(body, f.Sequence)
    assert [t.name for t in body.children if isinstance(t, f.Task)] == ["ring", "have_rest"]

    restarted = Session.open(Bell(), tmp_path)
    lines = [str(line) for line in run_script(restarted, read_script(AFTER_RESTART.splitlines()))]
    assert not [line for line in lines if line.endswith("?")]
    kb = restarted.domain.kb
    assert kb.holds("rung", "bell") and kb.holds("at", "robot", "porch")
    assert kb.holds("locked", "brakes")
    assert lines[-1] == "R: Done: I am at the porch and the brakes are locked."
    assert restarted.quiet and not restarted.root.children
