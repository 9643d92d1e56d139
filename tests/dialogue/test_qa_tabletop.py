"""QA dialogues on the tabletop: realistic follow-ups after the first task is done."""

from __future__ import annotations

from talking import talk

from lingua_bt.dialogue.session import Session


def test_second_block_in_the_bin_can_be_taken_out_again(example_session: Session) -> None:
    """Blocks dropped in the same container settle side by side, so the arm takes the one named."""
    session = example_session
    talk(
        session,
        "@spawn block color=red on=table",
        "@spawn block color=green on=table",
        "put the green block in the bin",
        "put the red block in the bin",
    )
    kb = session.domain.kb
    assert kb.holds("in", "block_1", "bin") and kb.holds("in", "block_2", "bin")
    talk(session, "put the green block in the box")
    assert kb.holds("in", "block_2", "box")
    assert kb.holds("in", "block_1", "bin")


def test_do_not_touch_forbids_every_task_on_that_block(example_session: Session) -> None:
    """ "touch" is no task the robot knows: it means leave that block alone, whatever the task."""
    session = example_session
    said = talk(
        session,
        "@spawn block color=red on=table",
        "@spawn block color=blue on=table",
        "do not touch the red block",
    )
    assert said == ["OK, I won't touch the red block."]
    said = talk(session, "pick up the red block")
    assert said == ["I couldn't pick up the red block: you told me not to touch the red block."]
    assert not session.domain.kb.holds("holding", "gripper", "block_1")
    talk(session, "put the blue block in the box")
    assert session.domain.kb.holds("in", "block_2", "box")
