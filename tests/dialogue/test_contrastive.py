"""'Another one' and 'the other one': descriptions that leave out the thing just used."""

from __future__ import annotations

from talking import questions, talk

from lingua_bt import frames as f
from lingua_bt.dialogue.session import Session
from lingua_bt.language.parser import parse

THREE_RED = ("@spawn block color=red on=table",) * 3


def placed(session: Session, place: str) -> set[str]:
    kb = session.domain.kb
    return {b for b in ("block_1", "block_2", "block_3") if kb.holds("in", b, place)}


def test_another_one_is_one_more_of_the_kind_not_the_one_used(example_session: Session) -> None:
    session = example_session
    said = talk(session, *THREE_RED, "put a red block in the box", "now put another one in the box")
    assert questions(said) == []
    assert len(placed(session, "box")) == 2


def test_another_described_block_leaves_out_every_block_just_used(
    example_session: Session,
) -> None:
    """The third block, not one taken back out of the box."""
    session = example_session
    talk(session, *THREE_RED, "put a red block in the box", "put another one in the box")
    said = talk(session, "put another red block in the bin")
    assert questions(said) == []
    assert len(placed(session, "box")) == 2 and len(placed(session, "bin")) == 1


def test_the_other_one_after_two_steps_is_the_block_not_touched(
    example_session: Session,
) -> None:
    session = example_session
    talk(session, "@spawn block color=green on=table", "@spawn block color=yellow on=table")
    said = talk(
        session, "pick up the yellow block", "put it in the bin", "put the other one in the box"
    )
    assert questions(said) == []
    assert placed(session, "bin") == {"block_2"} and placed(session, "box") == {"block_1"}


def test_another_one_with_nothing_before_says_it_cannot_tell(example_session: Session) -> None:
    session = example_session
    said = talk(session, "@spawn block color=red on=table", "put another one in the box")
    assert any("'another one'" in line and "refers to" in line for line in said)
    assert not any(line.startswith("How do I") for line in said)  # no lesson about "one"
    assert placed(session, "box") == set()


def test_another_one_in_the_same_sentence_takes_the_noun_before() -> None:
    frame = parse("set a cup on the shelf and another one on the tray").frame
    assert frame is not None
    nouns = [n.noun for n in f.walk(frame) if isinstance(n, f.ObjectFrame)]
    assert nouns.count("cup") == 2 and "one" not in nouns


def test_a_self_repair_is_done_as_mended(example_session: Session) -> None:
    session = example_session
    talk(session, "@spawn block color=red on=table", "@spawn block color=blue on=table")
    said = talk(session, "put the blue block in the box, no wait, in the bin")
    assert questions(said) == []
    assert placed(session, "bin") == {"block_2"} and placed(session, "box") == set()


def test_a_quantifier_taken_for_a_thing_is_not_called_a_thing(example_session: Session) -> None:
    """No "I can't see an all": the robot names the word it could not take for things."""
    session = example_session
    blue = ("@spawn block color=blue on=table",) * 3
    said = talk(session, *blue, "put all but one of the blue blocks in the bin")
    assert any("'all'" in line for line in said) and not any("an all" in line for line in said)
    assert placed(session, "bin") == set()
