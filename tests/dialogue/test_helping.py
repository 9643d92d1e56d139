"""'help' / 'what can you do?': what the robot knows, never a verb to learn nor a lesson's step."""

from __future__ import annotations

from talking import talk

from lingua_bt.dialogue.session import Session


def test_help_lists_the_tasks_and_the_taught_ones(example_session: Session) -> None:
    said = talk(example_session, "What can you do?")
    assert len(said) == 1 and said[0].startswith("I can "), said
    assert "pick up a block" in said[0] and "put a block in a container" in said[0]
    assert "You taught me" not in said[0]  # the shipped examples were not taught here
    said = talk(
        example_session,
        "@spawn block color=red on=table",
        "stow the block",
        "help",  # inside a lesson: an answer, not a step
        "put it in the bin",
        "try",
        "yes",
        "help me!",
    )
    assert said[0] == "How do I stow the block?"
    assert said[1].startswith("I can ")
    assert said[-2] == "OK, now I know how to stow the block."
    assert "You taught me: stow a block." in said[-1]
    assert example_session.domain.kb.holds("in", "block_1", "bin")
    assert example_session.root.idle and not example_session.awaiting
    method = next(m for m in example_session.methods if m.label == "stow")
    assert "help" not in str(method.body)
